"""The tests' own executor thread: if it dies, the test that used it fails and says why
(a dead thread otherwise shows only as a later wait that times out, far from its cause)."""

import pytest

pytest.importorskip("rclpy")
from rclpy.node import Node  # noqa: E402

from tests.helpers.ros import ros_context, spinning, wait_until  # noqa: E402


def test_a_callback_that_raises_fails_the_test_with_its_error():
    calls = []

    def broken() -> None:
        calls.append(1)
        raise ValueError("a broken callback")

    with ros_context() as ctx:
        node = Node("spinning_helper", context=ctx)
        node.create_timer(0.01, broken)
        with pytest.raises(AssertionError, match="executor thread died: ValueError") as failure:
            with spinning(ctx, node):
                wait_until(lambda: calls, timeout=10, what="the timer's first call")
        assert isinstance(failure.value.__cause__, ValueError)
