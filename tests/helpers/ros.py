"""What every ROS test needs: the network rule enforced, a private rclpy Context, an
executor spinning in a thread (shut down and joined before any node is destroyed; its
death fails the test), and waits with timeouts instead of fixed sleeps. A test never
destroys an entity of a node that thread spins (ros2/rclpy#1284: the executor can raise
InvalidHandle and stop); it makes such entities on a node nobody spins."""

from __future__ import annotations

import os
import threading
import time
from collections.abc import Callable
from contextlib import contextmanager

import numpy as np
import pytest

rclpy = pytest.importorskip("rclpy")
from rclpy.context import Context  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402

from wfm_core.bags.records import decode_record, stamp_seconds  # noqa: E402

DISCOVERY_TIMEOUT_S = 10.0


def require_local_discovery() -> None:
    """The network rule (docs/ros.md, "Network"): never start DDS unless discovery stays on this machine."""
    if os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE") != "LOCALHOST":
        pytest.fail("ROS_AUTOMATIC_DISCOVERY_RANGE must be LOCALHOST for ROS tests (source scripts/env.sh)")
    if not os.environ.get("ROS_DOMAIN_ID", "").isdigit():
        pytest.fail("ROS_DOMAIN_ID must be set to this project's own domain for ROS tests")
    if not os.environ.get("FASTRTPS_DEFAULT_PROFILES_FILE"):
        pytest.fail("FASTRTPS_DEFAULT_PROFILES_FILE must name the loopback-only DDS profile (source scripts/env.sh)")


def wait_until(predicate: Callable[[], bool], timeout: float = DISCOVERY_TIMEOUT_S, what: str = "condition") -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError(f"timed out after {timeout} s waiting for {what}")
        time.sleep(0.002)


def wait_for_subscribers(publisher, count: int = 1, timeout: float = DISCOVERY_TIMEOUT_S) -> None:
    wait_until(lambda: publisher.get_subscription_count() >= count, timeout, f"{count} subscriber(s) of "
               f"{publisher.topic_name}")


def wait_for_publishers(subscription, node, count: int = 1, timeout: float = DISCOVERY_TIMEOUT_S) -> None:
    wait_until(lambda: node.count_publishers(subscription.topic_name) >= count, timeout,
               f"{count} publisher(s) of {subscription.topic_name}")


@contextmanager
def ros_context():
    require_local_discovery()
    context = Context()
    rclpy.init(context=context)
    try:
        yield context
    finally:
        rclpy.try_shutdown(context=context)


@contextmanager
def spinning(context, *nodes):
    """Spin `nodes` in a background executor; on exit stop and join its thread, then
    shut it down, then destroy the nodes. (Executor.shutdown from another thread does
    not wait for a spin under way: it destroys the guard conditions the spinning
    thread may be waiting on.)"""
    executor = SingleThreadedExecutor(context=context)
    for node in nodes:
        executor.add_node(node)
    stop = threading.Event()
    died: list[BaseException] = []

    def spin() -> None:
        try:
            while not stop.is_set() and context.ok():
                executor.spin_once(timeout_sec=0.05)
        except BaseException as error:  # said at exit: a test whose callbacks stopped fails for it
            died.append(error)

    thread = threading.Thread(target=spin, daemon=True)
    thread.start()
    try:
        yield executor
    finally:
        stop.set()
        thread.join(timeout=5.0)
        executor.shutdown(timeout_sec=5.0)
        for node in nodes:
            node.destroy_node()
        if died:
            raise AssertionError(f"the test's executor thread died: {died[0]!r}") from died[0]


def decode_state(msg) -> dict[str, np.ndarray]:
    return decode_record(msg)


def stamp_s(msg) -> float:
    return stamp_seconds(msg.header.stamp)
