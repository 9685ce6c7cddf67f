"""A fixed-rate tick in a thread of its own, on absolute deadlines (no ROS here:
unit-testable).

Why not an rclpy timer: a timer's callback waits its turn in the executor behind every
input, service and parameter callback, and rclpy's wait loop costs tens of microseconds
of Python per turn; at 1 kHz with a thousand muscles that is the difference between
holding the rate and not. Here the k-th tick is due at start + k * period whatever the
previous ticks took, so lateness does not accumulate: a tick that runs late is followed
at once by the next one due. Only a stall of more than MAX_LATE_TICKS periods (a
suspended process, a debugger) gives up the missed ticks: the deadlines are re-based,
and the ticks given up are counted. With a `priority` the thread runs under SCHED_FIFO,
as real-time control loops do (ros2_control's thread_priority).
"""

from __future__ import annotations

import os
import sys
import threading
import time
from collections.abc import Callable

MAX_LATE_TICKS = 10
# How long a thread that wants the GIL waits for the one holding it, at most [s]. The
# interpreter's default, 5 ms, would let any callback of the executor thread delay a
# 1 ms tick by five periods.
GIL_SWITCH_INTERVAL_S = 2e-4


class Ticker:
    """Calls `tick()` every `period_s` [s] from its own thread between `start()` and
    `stop()`. If `tick` raises, ticking stops and `on_error(exc)` is called (from the
    tick thread); `failure` keeps the exception."""

    def __init__(self, period_s: float, tick: Callable[[], None], on_error: Callable[[BaseException], None],
                 name: str = "tick", clock: Callable[[], float] = time.monotonic,
                 sleep: Callable[[float], None] = time.sleep, priority: int = 0):
        if not period_s > 0.0:
            raise ValueError(f"period_s must be positive [s], got {period_s!r}")
        if not 0 <= priority <= 99:
            raise ValueError(f"priority must be 0 (normal scheduling) or 1-99 (SCHED_FIFO), got {priority!r}")
        self.period_s, self.priority = period_s, priority
        self.priority_refused: str | None = None  # why the real-time priority was not granted
        self._tick, self._on_error, self._name = tick, on_error, name
        self._clock, self._sleep = clock, sleep  # injectable: the schedule is tested on a fake clock
        self._stopping = threading.Event()
        self._thread: threading.Thread | None = None
        self.ticks = 0
        self.skipped = 0  # ticks given up after a stall (deadlines re-based)
        self.failure: BaseException | None = None

    @property
    def running(self) -> bool:
        return self._thread is not None and self._thread.is_alive()

    def start(self) -> None:
        if self.running:
            return
        if sys.getswitchinterval() > GIL_SWITCH_INTERVAL_S:
            sys.setswitchinterval(GIL_SWITCH_INTERVAL_S)
        self._stopping.clear()
        self.failure = None
        self._thread = threading.Thread(target=self._run, name=self._name, daemon=True)
        self._thread.start()

    def stop(self, timeout_s: float = 5.0) -> None:
        """Stop ticking and wait for the thread (a tick under way finishes first)."""
        self._stopping.set()
        thread, self._thread = self._thread, None
        if thread is not None and thread is not threading.current_thread():
            thread.join(timeout_s)
            if thread.is_alive():
                raise RuntimeError(f"{self._name}: the tick thread did not stop within {timeout_s} s")

    def _run(self) -> None:
        if self.priority:
            # Real-time scheduling for this thread alone (Linux: pid 0 is the calling
            # thread): a tick that is due preempts every normal thread on its core.
            # It needs root or an rtprio limit; without, ticking goes on at normal
            # priority and the reason is kept.
            try:
                os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(self.priority))
            except (OSError, AttributeError) as exc:
                self.priority_refused = str(exc)
        period, clock = self.period_s, self._clock
        due = clock() + period
        while not self._stopping.is_set():
            delay = due - clock()
            if delay > 0.0:
                self._sleep(delay)  # clock_nanosleep: tens of microseconds late, not milliseconds
                if self._stopping.is_set():
                    break
            elif -delay > MAX_LATE_TICKS * period:
                missed = int(-delay // period)
                self.skipped += missed
                due += missed * period
            try:
                self._tick()
            except BaseException as exc:  # noqa: BLE001 - reported, and ticking stops
                self.failure = exc
                self._on_error(exc)
                return
            self.ticks += 1
            due += period
