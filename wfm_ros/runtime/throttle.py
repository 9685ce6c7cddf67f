"""Log lines at most once a period, at no cost in between.

rclpy's own throttling (`throttle_duration_sec`) decides after it has found the caller's
frame and module (inspect, realpath: milliseconds a call, docs/reliability.md): a flood of bad
inputs, each refused with a throttled warning, cost the tick thread its deadlines. A
`Throttle` decides on a monotonic clock first, and calls the logger only when it speaks.
"""

from __future__ import annotations

import time
from collections.abc import Callable


class Throttle:
    """`emit(text)` at most once per `period_s`; the calls in between are counted and
    said with the next line ("12 more like it since")."""

    def __init__(self, emit: Callable[[str], object], period_s: float = 1.0):
        self._emit, self.period_s = emit, period_s
        self._last = -float("inf")
        self.suppressed = 0

    def __call__(self, text: str) -> None:
        now = time.monotonic()
        if now - self._last < self.period_s:
            self.suppressed += 1
            return
        self._last = now
        more = f" ({self.suppressed} more like it since the last)" if self.suppressed else ""
        self.suppressed = 0
        self._emit(text + more)
