"""rclpy's exception types that only its private extension module exports, behind one
door: `rclpy._rclpy_pybind11` is not rclpy's public API and may move in any release.

RCLError (an rcl call failed: a context already shut down, a --ros-args rcl cannot
parse) and UnknownROSArgsError (an argument rcl does not know) are what the nodes catch
to stop cleanly and to say a bad argument in one line (wfm_ros.runtime.node_process,
wfm_ros.managed_muscle_node). Tested against TESTED_RCLPY (requirements.lock); another
rclpy version that still has them works as well (`version_note` says it is untested),
and one that lacks them gets stand-ins no rclpy call raises, so a bad argument or a
shutdown race then ends in rclpy's own traceback instead of a line: never silently
something else.
"""

from __future__ import annotations

from importlib import metadata

TESTED_RCLPY = ("7.1.6",)  # ros-jazzy-rclpy, as requirements.lock pins it


def rclpy_version() -> str | None:
    try:
        return metadata.version("ros-jazzy-rclpy")
    except metadata.PackageNotFoundError:  # rclpy from a ROS install, not from the wheels
        return None


def version_note() -> str | None:
    """None on a tested rclpy; otherwise what the node should say once at start."""
    version = rclpy_version()
    if version is None or version in TESTED_RCLPY:
        return None
    return (f"rclpy {version} is not one this package was tested with ({', '.join(TESTED_RCLPY)}): "
            "its private exception types are used as found")


try:
    from rclpy._rclpy_pybind11 import RCLError, UnknownROSArgsError
    FOUND = True
except ImportError:  # a later rclpy moved them: stand-ins that nothing raises
    FOUND = False

    class RCLError(RuntimeError):  # type: ignore[no-redef]
        """Stand-in: this rclpy has no rclpy._rclpy_pybind11.RCLError."""

    class UnknownROSArgsError(RuntimeError):  # type: ignore[no-redef]
        """Stand-in: this rclpy has no rclpy._rclpy_pybind11.UnknownROSArgsError."""


__all__ = ["FOUND", "RCLError", "TESTED_RCLPY", "UnknownROSArgsError", "rclpy_version", "version_note"]
