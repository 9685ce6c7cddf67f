"""The private APIs the product leans on (numba's cache internals, rclpy's private
exception types) each sit behind one module that says which version it was tested
with; the versions pinned in requirements.lock are those, so that a bump of either pin
fails here until the private use is checked again."""

from __future__ import annotations

import re
import subprocess

import pytest

from tests.helpers import ROOT

LOCK = (ROOT / "requirements.lock").read_text()


def _pinned(package: str) -> str:
    found = re.search(rf"^{re.escape(package)}==([^\s;]+)", LOCK, re.MULTILINE)
    assert found, f"{package} is not pinned in requirements.lock"
    return found.group(1)


def test_the_pinned_numba_is_the_one_the_physics_cache_was_tested_with():
    import numba

    from wfm_core.physics.jit import TESTED_NUMBA

    assert _pinned("numba") in TESTED_NUMBA and numba.__version__ in TESTED_NUMBA


def test_the_pinned_rclpy_is_the_one_its_private_exceptions_were_tested_with():
    pytest.importorskip("rclpy")
    from wfm_ros.runtime import rclpy_private

    assert _pinned("ros-jazzy-rclpy") in rclpy_private.TESTED_RCLPY
    assert rclpy_private.FOUND and rclpy_private.version_note() is None
    from rclpy._rclpy_pybind11 import RCLError

    assert rclpy_private.RCLError is RCLError


def test_only_the_shims_touch_the_private_modules():
    """No other module imports rclpy._rclpy_pybind11 or numba's caching internals."""
    hits = subprocess.run(["git", "grep", "--untracked", "-l", "-E", r"_rclpy_pybind11|numba\.core\.caching", "--",
                           "wfm_core", "wfm_ros", "bench"], cwd=ROOT, capture_output=True, text=True)
    assert hits.returncode in (0, 1), hits.stderr
    assert sorted(hits.stdout.split()) == ["wfm_core/physics/jit.py", "wfm_ros/runtime/rclpy_private.py"]
