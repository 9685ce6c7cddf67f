"""Keeping rclpy's own sim-time clock alive through a hostile /clock."""

from __future__ import annotations

from rclpy.node import Node
from rosgraph_msgs.msg import Clock as ClockMsg

from wfm_ros.stepping.stamps import stamp_ns


def guard_time_source(node: Node) -> None:
    """rclpy's own /clock subscription (use_sim_time) converts each message with
    Time.from_msg, which raises on negative seconds: one such /clock would end the
    process from inside rclpy. What is not a time is dropped before it gets there (the
    node's own /clock handler counts it)."""
    sub = getattr(node._time_source, "_clock_sub", None)
    if sub is None or getattr(sub.callback, "guards_time_source", False):
        return
    deliver = sub.callback

    def callback(msg: ClockMsg) -> None:
        if stamp_ns(msg.clock.sec, msg.clock.nanosec) is not None:
            deliver(msg)

    callback.guards_time_source = True  # type: ignore[attr-defined]
    sub.callback = callback
