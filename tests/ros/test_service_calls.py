"""`wfm_ros.runtime.services.call`: an answer lost on the way back (the service had not
yet matched the client's response reader) is asked for again, within the caller's time."""

from __future__ import annotations

import time

import pytest

pytest.importorskip("rclpy")
from wfm_ros.runtime.services import call  # noqa: E402


class LosingClient:
    """A client whose first `lost` requests are answered into the void: each call
    waits out its timeout and returns None, as rclpy's does when no answer comes."""

    def __init__(self, lost: int):
        self.lost = lost
        self.timeouts: list[float] = []

    def call(self, request, timeout_sec: float):
        self.timeouts.append(timeout_sec)
        if len(self.timeouts) <= self.lost:
            time.sleep(timeout_sec)
            return None
        return ("answer", request)


def test_a_lost_answer_is_asked_for_again():
    client = LosingClient(lost=2)
    assert call(client, "req", timeout_s=5.0, attempt_s=0.05) == ("answer", "req")
    assert client.timeouts == [0.05, 0.05, 0.05]


def test_no_answer_within_the_time_is_none_and_no_attempt_outlasts_it():
    client = LosingClient(lost=10**6)
    start = time.monotonic()
    assert call(client, "req", timeout_s=0.25, attempt_s=0.1) is None
    took = time.monotonic() - start
    assert 0.25 <= took < 0.25 + 0.2  # the last attempt is cut to what is left
    assert all(t <= 0.1 for t in client.timeouts) and len(client.timeouts) >= 3


@pytest.mark.parametrize(("timeout_s", "attempt_s"), [(0.0, 1.0), (1.0, 0.0), (float("nan"), 1.0),
                                                      (1.0, float("nan")), (-1.0, 1.0)])
def test_a_timeout_that_is_no_time_is_refused(timeout_s, attempt_s):
    with pytest.raises(ValueError, match="must be > 0"):
        call(LosingClient(lost=0), "req", timeout_s, attempt_s)
