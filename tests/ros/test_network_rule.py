"""The network rule (wfm_ros.network): with nothing set a node confines DDS itself and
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
from wfm_ros.network import OPEN_NETWORK, SHIPPED_PROFILE, confine, network_problems, profile_problems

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
