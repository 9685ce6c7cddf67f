"""The network rule (docs/ros.md, "Network"): no ROS test may start DDS unless discovery stays on
this machine, in a domain of our own; inside the test namespace only loopback exists."""

from __future__ import annotations

import os
import re
import subprocess
import sys
import time
from pathlib import Path

import pytest

from tests.helpers import ROOT

TESTS = ROOT / "tests"
# Ways a test could start DDS: an rclpy context or node, or a process that runs a node.
STARTS_ROS = re.compile(r"rclpy\.init|Node\(|(wfm_ros|bench)\.(muscle|ramp_protocol|recorder|echo)_node|replay\(")
GUARDED = re.compile(r"ros_context\(|require_local_discovery\(")


def test_every_ros_test_goes_through_the_guard():
    offenders = []
    for path in sorted(TESTS.rglob("test_*.py")):
        if path.name == Path(__file__).name:
            continue
        text = path.read_text()
        if STARTS_ROS.search(text) and not GUARDED.search(text):
            offenders.append(path.name)
    assert not offenders, f"ROS tests without ros_context/require_local_discovery: {offenders}"


@pytest.mark.parametrize("unset", ["ROS_AUTOMATIC_DISCOVERY_RANGE", "ROS_DOMAIN_ID", "FASTRTPS_DEFAULT_PROFILES_FILE"])
def test_a_ros_test_fails_without_local_discovery(tmp_path, unset):
    probe = tmp_path / "test_probe.py"
    probe.write_text("from tests.helpers.ros import ros_context\n\n"
                     "def test_probe():\n    with ros_context():\n        pass\n")
    env = {k: v for k, v in os.environ.items() if k != unset}
    if unset == "ROS_AUTOMATIC_DISCOVERY_RANGE":
        env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "SUBNET"
    result = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", str(probe),
                             "--rootdir", str(ROOT)], cwd=ROOT, env=env, capture_output=True, text=True)
    assert result.returncode == 1, result.stdout
    assert unset in result.stdout


def test_discovery_settings_of_this_run():
    assert os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE") == "LOCALHOST"
    assert os.environ.get("ROS_DOMAIN_ID", "").isdigit()
    assert Path(os.environ["FASTRTPS_DEFAULT_PROFILES_FILE"]).resolve() == DDS_PROFILE.resolve()


@pytest.mark.skipif(os.environ.get("WFM_NETNS") != "loopback-only", reason="not run inside the test namespace")
def test_the_namespace_has_only_loopback():
    # /proc/net/dev is per network namespace (/sys/class/net would show the host's).
    lines = Path("/proc/net/dev").read_text().splitlines()[2:]
    interfaces = sorted(line.split(":")[0].strip() for line in lines)
    assert interfaces == ["lo"], interfaces


# ---- the shipped Fast DDS profile: nothing on the LAN can reach a node ---------------------
# Two network namespaces joined by a veth pair stand for this machine and a host on its
# LAN: the node runs in one with the project's environment (scripts/env.sh), a peer in
# the other names the node's address as a static peer (ROS_STATIC_PEERS), the way a LAN
# host could. Needs root and iproute2 (the CI machine has both).
DDS_PROFILE = ROOT / "config" / "dds" / "loopback_only.xml"
HOST_IP, PEER_IP = "10.231.77.1", "10.231.77.2"
LAN_TEST_DOMAIN = 66
PEER = """
import sys, time
import rclpy
rclpy.init()
node = rclpy.create_node("lan_peer")
start = time.monotonic()
while time.monotonic() - start < float(sys.argv[1]):
    rclpy.spin_once(node, timeout_sec=0.05)
    if node.count_publishers("/force"):
        print(f"found {time.monotonic() - start:.2f}")
        break
else:
    print("not found")
"""


def _can_make_namespaces() -> bool:
    if os.geteuid() != 0:
        return False
    probe = subprocess.run(["ip", "netns", "list"], capture_output=True)
    return probe.returncode == 0


@pytest.fixture
def lan(tmp_path):
    """Namespaces `host` and `peer` joined by a veth pair; yields their names."""
    if not _can_make_namespaces():
        pytest.skip("needs root and iproute2 to make network namespaces")
    tag = f"wfm{os.getpid() % 100000}"
    host, peer = f"{tag}h", f"{tag}p"
    commands = [
        ["ip", "netns", "add", host], ["ip", "netns", "add", peer],
        ["ip", "link", "add", f"{tag}a", "type", "veth", "peer", "name", f"{tag}b"],
        ["ip", "link", "set", f"{tag}a", "netns", host], ["ip", "link", "set", f"{tag}b", "netns", peer],
        ["ip", "-n", host, "addr", "add", f"{HOST_IP}/24", "dev", f"{tag}a"],
        ["ip", "-n", peer, "addr", "add", f"{PEER_IP}/24", "dev", f"{tag}b"],
    ] + [["ip", "-n", ns, "link", "set", dev, "up"] for ns, dev in
         ((host, "lo"), (peer, "lo"), (host, f"{tag}a"), (peer, f"{tag}b"))]
    try:
        for command in commands:
            subprocess.run(command, check=True, capture_output=True)
        yield host, peer
    finally:
        for ns in (host, peer):
            subprocess.run(["ip", "netns", "delete", ns], capture_output=True)


def _ros_env(profile: Path | None, **extra: str) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if k not in ("FASTRTPS_DEFAULT_PROFILES_FILE", "ROS_STATIC_PEERS")}
    env.update(ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST", ROS_DOMAIN_ID=str(LAN_TEST_DOMAIN), **extra)
    if profile is not None:
        env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(profile)
    else:
        env["WFM_OPEN_NETWORK"] = "1"  # the node's own guard would refuse otherwise
    return env


def _node_sockets(namespace: str, pid: int) -> list[tuple[str, int]]:
    """(address, port) of every UDP socket process `pid` holds, as `ss` lists them."""
    out = subprocess.run(["ip", "netns", "exec", namespace, "ss", "-uanpH"], capture_output=True, text=True,
                         check=True).stdout
    sockets = []
    for line in out.splitlines():
        if f"pid={pid}," in line:
            address, _, port = line.split()[3].rpartition(":")
            sockets.append((address.strip("[]"), int(port)))
    return sockets


def _rtps_ports(domain: int, participants: int = 120) -> set[int]:
    """The ports an RTPS participant receives on (RTPS 2.2 sec. 9.6.1.1, Fast DDS defaults)."""
    base = 7400 + 250 * domain
    return {base, base + 1} | {base + offset + 2 * pid for pid in range(participants) for offset in (10, 11)}


# A shell with no ROS settings at all: what a user who never sourced anything has.
PLAIN_ENV = {"PATH": "/usr/bin:/bin", "HOME": os.environ.get("HOME", "/root")}


def _run_node_and_peer(host: str, peer: str, profile: Path | None | str, tmp_path: Path, wait_s: float):
    """Start muscle_node in `host` (`profile`: a profile file, None for no confinement at
    all, "plain" for a plain shell's environment), wait until it serves, read its
    sockets, and run the LAN peer for `wait_s`; returns (sockets, what the peer printed)."""
    log = (tmp_path / "node.log").open("w")
    env = PLAIN_ENV if profile == "plain" else _ros_env(profile if isinstance(profile, Path) else None)
    node = subprocess.Popen(["ip", "netns", "exec", host, sys.executable, "-m", "wfm_ros.muscle_node"],
                            env=env, stdout=log, stderr=subprocess.STDOUT, cwd=ROOT)
    try:
        deadline = time.monotonic() + 60.0
        while "muscle(s) at" not in (tmp_path / "node.log").read_text():
            assert node.poll() is None and time.monotonic() < deadline, (tmp_path / "node.log").read_text()
            time.sleep(0.05)
        python_pid = int(subprocess.run(["pgrep", "-P", str(node.pid)], capture_output=True, text=True).stdout
                         or node.pid)
        sockets = _node_sockets(host, python_pid) or _node_sockets(host, node.pid)
        found = subprocess.run(["ip", "netns", "exec", peer, sys.executable, "-c", PEER, str(wait_s)],
                               env=_ros_env(None, ROS_STATIC_PEERS=HOST_IP), capture_output=True, text=True,
                               timeout=wait_s + 60.0, cwd=ROOT)
        assert found.returncode == 0, found.stderr
        return sockets, found.stdout.strip()
    finally:
        node.terminate()
        node.wait(timeout=20.0)
        log.close()


def test_without_the_profile_a_lan_peer_reaches_the_node(lan, tmp_path):
    """The control: what the profile prevents does happen without it."""
    host, peer = lan
    sockets, found = _run_node_and_peer(host, peer, None, tmp_path, wait_s=20.0)
    assert found.startswith("found"), found
    receiving = [s for s in sockets if s[1] in _rtps_ports(LAN_TEST_DOMAIN)]
    assert receiving and all(address in ("0.0.0.0", "*") for address, _ in receiving), sockets


def test_with_the_profile_nothing_on_the_lan_reaches_the_node(lan, tmp_path):
    host, peer = lan
    # Without the profile the peer finds the node in well under 5 s (the control above).
    sockets, found = _run_node_and_peer(host, peer, DDS_PROFILE, tmp_path, wait_s=15.0)
    assert found == "not found"
    receiving = [s for s in sockets if s[1] in _rtps_ports(LAN_TEST_DOMAIN)]
    assert receiving, sockets
    assert all(address == "127.0.0.1" for address, _ in receiving), sockets
    # What else the process holds are the send-only sockets that rmw_fastrtps's own UDP
    # transport opens under LOCALHOST (ephemeral ports, never read by Fast DDS): no
    # participant or user traffic is received on them.
    others = [s for s in sockets if s[1] not in _rtps_ports(LAN_TEST_DOMAIN) and s[0] != "127.0.0.1"]
    assert all(port >= 32768 for _, port in others), others


CONTROLLER = """
import sys, time
import rclpy
from std_msgs.msg import Float64
rclpy.init()
node = rclpy.create_node("plain_controller")
got = []
node.create_subscription(Float64, "force", lambda m: got.append(m.data), 10)
activation = node.create_publisher(Float64, "activation", 10)
end = time.monotonic() + float(sys.argv[1])
while time.monotonic() < end and not got:
    activation.publish(Float64(data=1.0))
    rclpy.spin_once(node, timeout_sec=0.01)
print(f"force {got[-1]:.4f}" if got else "no force")
"""


def test_a_node_from_a_plain_shell_serves_a_plain_controller_and_nothing_on_the_lan(lan, tmp_path):
    """No env.sh, no variables: the node confines DDS itself (shipped profile, localhost
    discovery, domain 0), says so, serves a controller started from another plain shell,
    is bound to loopback only, and a LAN peer that names it finds nothing."""
    host, peer = lan
    log = (tmp_path / "node.log")
    sockets, found = _run_node_and_peer(host, peer, "plain", tmp_path, wait_s=15.0)
    assert found == "not found"
    assert "DDS kept on this machine" in log.read_text()
    receiving = [s for s in sockets if s[1] in _rtps_ports(0)]
    assert receiving and all(address == "127.0.0.1" for address, _ in receiving), sockets
    node = subprocess.Popen(["ip", "netns", "exec", host, sys.executable, "-m", "wfm_ros.muscle_node"],
                            env=PLAIN_ENV, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT)
    try:
        served = subprocess.run(["ip", "netns", "exec", host, sys.executable, "-c", CONTROLLER, "30"],
                                env=PLAIN_ENV, capture_output=True, text=True, timeout=90, cwd=ROOT)
        assert served.stdout.startswith("force "), served.stdout + served.stderr
    finally:
        node.terminate()
        node.wait(timeout=20.0)


def test_a_profile_that_does_not_confine_dds_starts_nothing_a_lan_peer_could_hear(lan, tmp_path):
    """Any existing file as the profile (Fast DDS would fall back to UDP on every
    interface): the node refuses before DDS starts, so the peer hears nothing."""
    host, peer = lan
    env = _ros_env(Path("/etc/hostname"))
    node = subprocess.run(["ip", "netns", "exec", host, sys.executable, "-m", "wfm_ros.muscle_node"], env=env,
                          capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert node.returncode == 2 and "refusing to start DDS" in node.stderr
