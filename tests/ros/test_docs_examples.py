"""docs/ros.md's controller, run as a reader would run it: against `muscle_node
--ros-args -p step_on:=input` it must print the force the docs quote and exit cleanly."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import ROOT
from tests.helpers.docs import python_block, run_example
from tests.helpers.ros import require_local_discovery

pytest.importorskip("rclpy")


def test_the_controller_of_docs_ros_prints_the_force_the_docs_quote_and_exits_cleanly():
    require_local_discovery()
    text = (ROOT / "docs" / "ros.md").read_text()
    quoted = re.search(r"it prints `force after\s+0\.9 s at full activation: ([\d.]+) N`", text)
    assert quoted, "docs/ros.md no longer quotes the controller's output"
    node = subprocess.Popen([str(Path(sys.executable).parent / "muscle_node"), "--ros-args", "-p", "step_on:=input"],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        result = run_example(python_block("ros.md", "### A controller's exchange with the node"))
    finally:
        node.terminate()
        node_log = node.communicate(timeout=30)[0]
    assert result.returncode == 0, result.stderr[-2000:] + node_log[-2000:]
    assert "terminate called" not in result.stderr, result.stderr
    assert result.stdout.strip() == f"force after 0.9 s at full activation: {quoted.group(1)} N", result.stdout
