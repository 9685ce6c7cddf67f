"""The network rule (DEVELOPERS.md): no ROS test may start DDS unless discovery stays on
this machine, in a domain of our own; inside the test namespace only loopback exists."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT

TESTS = ROOT / "tests"
# Ways a test could start DDS: an rclpy context or node, or a process that runs a node.
STARTS_ROS = re.compile(r"rclpy\.init|Node\(|wfm_ros\.(muscle|ramp_protocol|recorder|echo)_node|replay\(")
GUARDED = re.compile(r"ros_context\(|require_local_discovery\(")


def test_every_ros_test_goes_through_the_guard():
    offenders = []
    for path in sorted(TESTS.glob("test_*.py")):
        if path.name == Path(__file__).name:
            continue
        text = path.read_text()
        if STARTS_ROS.search(text) and not GUARDED.search(text):
            offenders.append(path.name)
    assert not offenders, f"ROS tests without ros_context/require_local_discovery: {offenders}"


@pytest.mark.parametrize("unset", ["ROS_AUTOMATIC_DISCOVERY_RANGE", "ROS_DOMAIN_ID"])
def test_a_ros_test_fails_without_local_discovery(tmp_path, unset):
    probe = tmp_path / "test_probe.py"
    probe.write_text("from tests.ros_support import ros_context\n\n"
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


@pytest.mark.skipif(os.environ.get("WFM_NETNS") != "loopback-only", reason="not run inside the test namespace")
def test_the_namespace_has_only_loopback():
    # /proc/net/dev is per network namespace (/sys/class/net would show the host's).
    lines = Path("/proc/net/dev").read_text().splitlines()[2:]
    interfaces = sorted(line.split(":")[0].strip() for line in lines)
    assert interfaces == ["lo"], interfaces
