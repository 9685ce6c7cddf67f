"""Every node process refuses to start DDS unless the network rule holds (wfm_ros.network),
and says what is missing in one line."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

from tests.helpers import ROOT
from wfm_ros.network import OPEN_NETWORK, network_problems

GOOD = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST", "ROS_DOMAIN_ID": "61",
        "FASTRTPS_DEFAULT_PROFILES_FILE": str(ROOT / "config" / "dds" / "loopback_only.xml")}


def test_the_rule_holds_with_the_project_environment():
    assert network_problems(GOOD) == []


@pytest.mark.parametrize("change", [
    {"ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET"}, {"ROS_DOMAIN_ID": ""},
    {"FASTRTPS_DEFAULT_PROFILES_FILE": ""}, {"FASTRTPS_DEFAULT_PROFILES_FILE": "/nonexistent.xml"},
])
def test_each_missing_setting_is_named(change):
    problems = network_problems({**GOOD, **change})
    assert len(problems) == 1 and next(iter(change)) in problems[0]


def test_opening_the_network_is_deliberate():
    assert network_problems({OPEN_NETWORK: "1"}) == []


@pytest.mark.parametrize("node", ["muscle_node", "ramp_protocol_node", "recorder_node"])
def test_a_node_process_refuses_to_start_outside_the_rule(node):
    env = {k: v for k, v in os.environ.items() if k != "FASTRTPS_DEFAULT_PROFILES_FILE"}
    result = subprocess.run([sys.executable, "-m", f"wfm_ros.{node}"], env=env, capture_output=True, text=True,
                            timeout=60, cwd=ROOT)
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "refusing to start DDS" in lines[0] and "FASTRTPS_DEFAULT_PROFILES_FILE" in lines[0]
