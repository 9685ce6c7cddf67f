"""`import wfm_core` must not import rclpy, mcap or message packages."""

import subprocess
import sys


def test_core_does_not_import_ros():
    code = (
        "import sys, wfm_core, wfm_core.cli, wfm_core.reference, wfm_core.experiments, wfm_core.plotting\n"
        "bad = [m for m in sys.modules if m.split('.')[0] in "
        "('rclpy', 'mcap', 'mcap_ros2', 'std_msgs', 'rosbags', 'builtin_interfaces')]\n"
        "print(bad); sys.exit(1 if bad else 0)"
    )
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
