"""The network rule (wfm_ros.runtime.network): with nothing set a node confines DDS itself and
says so; a profile of the user's own is taken only when it confines DDS as the shipped
one does; a profile that would not (any existing file that is no such profile, a
transport on every interface, a peer on the LAN) is refused in one line."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest

from tests.helpers import ROOT
from tests.helpers.ros import require_local_discovery
from wfm_ros.runtime.network import OPEN_NETWORK, SHIPPED_PROFILE, confine, network_problems, profile_problems

GOOD = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST", "ROS_DOMAIN_ID": "61",
        "FASTRTPS_DEFAULT_PROFILES_FILE": str(SHIPPED_PROFILE)}


def test_the_rule_holds_with_the_project_environment_and_the_shipped_profile_passes_its_check():
    assert network_problems(GOOD) == [] and profile_problems(str(SHIPPED_PROFILE)) == []


def test_with_nothing_set_the_shipped_profile_and_localhost_discovery_are_applied():
    env: dict[str, str] = {}
    problems, said = confine(env)
    assert problems == []
    assert env == {"FASTRTPS_DEFAULT_PROFILES_FILE": str(SHIPPED_PROFILE), "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    assert "domain 0" in said and OPEN_NETWORK in said  # the user's domain, and how to open it
    assert "ROS_DOMAIN_ID" not in env
    own = {"ROS_DOMAIN_ID": "7", "ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET"}
    assert confine(own)[0] == [] and own["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "SUBNET"  # theirs: transports confine


def _profile(tmp_path, participant_rtps: str, descriptors: str = "", default: str = "true"):
    path = tmp_path / "profile.xml"
    path.write_text(f"""<?xml version="1.0"?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <transport_descriptors>{descriptors}</transport_descriptors>
  <participant profile_name="p" is_default_profile="{default}"><rtps>{participant_rtps}</rtps></participant>
</profiles></dds>""")
    return str(path)


UDP = ("<transport_descriptor><transport_id>udp</transport_id><type>UDPv4</type>"
       "<interfaceWhiteList>{}</interfaceWhiteList></transport_descriptor>")
SHM = "<transport_descriptor><transport_id>shm</transport_id><type>SHM</type></transport_descriptor>"
OWN = "<userTransports><transport_id>shm</transport_id><transport_id>udp</transport_id></userTransports>"


def test_a_users_profile_that_confines_dds_is_taken(tmp_path):
    path = _profile(tmp_path, OWN + "<useBuiltinTransports>false</useBuiltinTransports>",
                    SHM + UDP.format("<address>127.0.0.1</address>"))
    assert profile_problems(path) == []
    env = {"FASTRTPS_DEFAULT_PROFILES_FILE": path}
    problems, said = confine(env)
    assert problems == [] and said.startswith("DDS kept on this machine: discovery on localhost, domain 0.")
    assert env["FASTRTPS_DEFAULT_PROFILES_FILE"] == path


@pytest.mark.parametrize(("rtps", "descriptors", "default", "reason"), [
    (OWN, SHM + UDP.format("<address>127.0.0.1</address>"), "true", "useBuiltinTransports>false"),
    (OWN + "<useBuiltinTransports>false</useBuiltinTransports>", SHM + UDP.format(""), "true",
     "not bound to loopback addresses only"),
    (OWN + "<useBuiltinTransports>false</useBuiltinTransports>", SHM + UDP.format("<address>192.168.1.5</address>"),
     "true", "not bound to loopback addresses only"),
    (OWN + "<useBuiltinTransports>false</useBuiltinTransports><builtin><initialPeersList><locator><udpv4>"
     "<address>10.0.0.9</address></udpv4></locator></initialPeersList></builtin>",
     SHM + UDP.format("<address>127.0.0.1</address>"), "true", "'10.0.0.9', not on this machine"),
    (OWN + "<useBuiltinTransports>false</useBuiltinTransports>", SHM + UDP.format("<address>127.0.0.1</address>"),
     "false", "no default participant profile"),
    ("<useBuiltinTransports>false</useBuiltinTransports>", SHM, "true", "names no <userTransports>"),
])
def test_a_profile_that_would_let_dds_out_is_refused_with_its_reason(tmp_path, rtps, descriptors, default, reason):
    problems = profile_problems(_profile(tmp_path, rtps, descriptors, default))
    assert problems and any(reason in p for p in problems), problems


@pytest.mark.parametrize("path", ["/etc/hostname", "/dev/zero", "/nonexistent.xml", "fifo"])
def test_a_file_that_is_no_profile_is_refused_at_once(tmp_path, path):
    if path == "fifo":
        path = str(tmp_path / "fifo")
        os.mkfifo(path)
    start = time.monotonic()
    problems = network_problems({"FASTRTPS_DEFAULT_PROFILES_FILE": path})
    assert problems and time.monotonic() - start < 1.0  # not read without end, not blocked on a FIFO
    assert all(path in p for p in problems)


@pytest.mark.parametrize("change", [{"ROS_DOMAIN_ID": "abc"}, {"ROS_DOMAIN_ID": "400"},
                                    {"RMW_IMPLEMENTATION": "rmw_cyclonedds_cpp"}])
def test_settings_it_cannot_confine_are_refused(change):
    problems = network_problems(change)
    assert len(problems) == 1 and next(iter(change)) in problems[0]


def test_opening_the_network_is_deliberate():
    env = {OPEN_NETWORK: "1", "FASTRTPS_DEFAULT_PROFILES_FILE": "/etc/hostname"}
    assert confine(env) == ([], None) and env["FASTRTPS_DEFAULT_PROFILES_FILE"] == "/etc/hostname"


@pytest.mark.parametrize("node", ["muscle_node", "ramp_protocol_node", "recorder_node"])
def test_a_node_process_refuses_a_profile_that_does_not_confine_dds(node):
    require_local_discovery()  # the environment the refusal is tested from
    env = {**os.environ, "FASTRTPS_DEFAULT_PROFILES_FILE": "/etc/hostname"}
    result = subprocess.run([sys.executable, "-m", f"wfm_ros.{node}"], env=env, capture_output=True, text=True,
                            timeout=60, cwd=ROOT)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "refusing to start DDS" in lines[0] and "/etc/hostname" in lines[0]


def _variant(text: str, case: str) -> str:
    """The shipped profile changed as one of the nine that passed the XML check while
    Fast DDS rejected them (and fell back to UDP on every interface)."""
    rtps = "<rtps>"
    changes = {
        "default_TRUE": lambda t: t.replace('is_default_profile="true"', 'is_default_profile="TRUE"'),
        "duplicate_transport_id": lambda t: t.replace("<transport_id>wfm_udp_loopback</transport_id>\n        <type>",
                                                      "<transport_id>wfm_shm</transport_id>\n        <type>"),
        "two_useBuiltinTransports": lambda t: t.replace(
            "<useBuiltinTransports>false</useBuiltinTransports>",
            "<useBuiltinTransports>false</useBuiltinTransports><useBuiltinTransports>false</useBuiltinTransports>"),
        "spaced_FALSE": lambda t: t.replace("<useBuiltinTransports>false<", "<useBuiltinTransports> FALSE <"),
        "unknown_element": lambda t: t.replace(rtps, rtps + "<wfm_unknown>1</wfm_unknown>", 1),
        "prefixed_profiles": lambda t: t.replace("<profiles>", '<x:profiles xmlns:x="http://www.eprosima.com/'
                                                 'XMLSchemas/fastRTPS_Profiles">').replace("</profiles>",
                                                                                            "</x:profiles>"),
        "whitelist_localhost": lambda t: t.replace("<address>127.0.0.1</address>", "<address>localhost</address>"),
        "two_rtps": lambda t: t.replace("</rtps>", "</rtps><rtps></rtps>", 1),
        "entity_false": lambda t: t.replace('<?xml version="1.0" encoding="UTF-8"?>',
                                            '<?xml version="1.0" encoding="UTF-8"?>\n<!DOCTYPE dds [<!ENTITY no '
                                            '"false">]>').replace("<useBuiltinTransports>false<",
                                                                  "<useBuiltinTransports>&no;<"),
    }
    changed = changes[case](text)
    assert changed != text, case
    return changed


NINE = ["default_TRUE", "duplicate_transport_id", "two_useBuiltinTransports", "spaced_FALSE", "unknown_element",
        "prefixed_profiles", "whitelist_localhost", "two_rtps", "entity_false"]


@pytest.mark.parametrize("case", NINE)
def test_a_profile_fast_dds_rejects_never_leaves_a_node_receiving_off_loopback(tmp_path, case):
    """A node started in a plain shell with the profile either refuses to start, in one
    line, or runs receiving on loopback only: read from its sockets (/proc/PID/net/udp
    and its descriptors) once it says it started, not judged from the XML. With the XML
    check alone, the unknown-element profile let a peer on the LAN read 4,057 /force
    messages in 10 s."""
    import threading

    from wfm_ros.runtime.network import receiving_off_loopback

    require_local_discovery()
    profile = tmp_path / "profile.xml"
    profile.write_text(_variant(SHIPPED_PROFILE.read_text(), case))
    env = {k: v for k, v in os.environ.items() if k not in ("FASTRTPS_DEFAULT_PROFILES_FILE",
                                                            "ROS_AUTOMATIC_DISCOVERY_RANGE")}
    env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(profile)
    proc = subprocess.Popen([sys.executable, "-m", "wfm_ros.muscle_node"], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.PIPE, text=True, cwd=ROOT)
    lines: list[str] = []
    started = threading.Event()

    def read() -> None:
        for line in proc.stderr:
            lines.append(line)
            if "started" in line:
                started.set()

    reader = threading.Thread(target=read, daemon=True)
    reader.start()
    try:
        deadline = time.monotonic() + 30.0
        while proc.poll() is None and not started.is_set() and time.monotonic() < deadline:
            started.wait(0.1)
        if started.is_set() and proc.poll() is None:
            assert receiving_off_loopback(int(env.get("ROS_DOMAIN_ID") or 0), str(proc.pid)) == []
        else:
            assert proc.wait(timeout=10) == 2
    finally:
        proc.terminate()
        proc.wait(timeout=20)
        reader.join(timeout=5)
    if not started.is_set():
        said = [line for line in lines if line.strip()]
        assert len(said) == 1 and ("refusing to start DDS" in said[0] or "DDS receives off loopback" in said[0]), \
            said
