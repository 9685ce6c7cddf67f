"""The tick thread's schedule (wfm_ros.stepping.ticker), on a fake clock: absolute deadlines, a
late tick caught up at once, a stall given up and counted, a failure reported."""

from __future__ import annotations

import os
import threading

import pytest

from wfm_ros.stepping.ticker import MAX_LATE_TICKS, Ticker


class FakeTime:
    """A clock that moves only when the ticker sleeps or a tick does work."""

    def __init__(self):
        self.now = 0.0

    def clock(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.now += seconds


def run_ticks(work_s, n_ticks: int, period_s: float = 1.0):
    """Run a Ticker on a fake clock until `n_ticks` ticks; tick k does `work_s(k)` of
    work. Returns the start time of each tick and the ticker."""
    fake, starts, done = FakeTime(), [], threading.Event()
    ticker = None

    def tick() -> None:
        starts.append(fake.now)
        fake.now += work_s(len(starts) - 1)
        if len(starts) == n_ticks:
            ticker.stop()  # from the tick thread: sets the flag, does not join
            done.set()

    ticker = Ticker(period_s, tick, lambda exc: done.set(), clock=fake.clock, sleep=fake.sleep)
    ticker.start()
    assert done.wait(10.0), "the ticker did not reach the ticks asked for"
    return starts, ticker


def test_ticks_fall_on_absolute_deadlines_and_late_ones_are_caught_up():
    # Every 4th tick overruns by 1.5 periods; deadlines are start + (k + 1) periods.
    starts, ticker = run_ticks(lambda k: 2.5 if k % 4 == 0 else 0.25, 400)
    ends = [s + (2.5 if k % 4 == 0 else 0.25) for k, s in enumerate(starts)]
    for k, start in enumerate(starts):
        due = k + 1.0
        assert start >= due
        if k == 0 or ends[k - 1] <= due:
            assert start == due  # on time whenever the previous tick left room
        else:
            assert start == ends[k - 1]  # late: at once, no sleep
    # No drift: tick 399 is on its deadline, 400 periods after the start. A ticker that
    # slept one period after each tick would be 400 + 100 * 2.5 + ... periods in.
    assert starts[-1] == 400.0
    assert ticker.skipped == 0


def test_a_stall_gives_up_the_missed_ticks_counts_them_and_keeps_the_grid():
    stall = 50.0
    starts, ticker = run_ticks(lambda k: stall if k == 10 else 0.0, 30)
    assert starts[:11] == [k + 1.0 for k in range(11)]
    resumed = starts[11]
    assert resumed == 11.0 + stall  # at once after the stall
    assert ticker.skipped == int(stall - 1.0)  # the deadlines that passed during the stall
    assert starts[12:] == [resumed + k for k in range(1, 30 - 11)]  # one period apart again


def test_a_late_tick_within_the_limit_is_not_skipped():
    starts, ticker = run_ticks(lambda k: MAX_LATE_TICKS * 1.0 if k == 3 else 0.0, 20)
    assert ticker.skipped == 0
    assert len(starts) == 20 and starts[-1] == 20.0  # every deadline had its tick


def test_a_tick_that_raises_stops_the_ticker_and_is_reported():
    errors, reported = [], threading.Event()

    def tick() -> None:
        raise RuntimeError("boom")

    def on_error(exc: BaseException) -> None:
        errors.append(exc)
        reported.set()

    ticker = Ticker(1e-3, tick, on_error)
    ticker.start()
    assert reported.wait(5.0)
    ticker.stop()
    assert isinstance(ticker.failure, RuntimeError) and errors == [ticker.failure]
    assert not ticker.running and ticker.ticks == 0


def test_stop_joins_the_thread_and_no_tick_follows():
    count = []
    ticker = Ticker(1e-3, lambda: count.append(1), lambda exc: None)
    ticker.start()
    threading.Event().wait(0.02)
    ticker.stop()
    after_stop = len(count)
    threading.Event().wait(0.02)
    assert not ticker.running and len(count) == after_stop == ticker.ticks


def test_a_period_must_be_positive():
    with pytest.raises(ValueError, match="period_s must be positive"):
        Ticker(0.0, lambda: None, lambda exc: None)


def test_a_priority_runs_the_tick_thread_under_sched_fifo_or_says_why_not():
    policies, done = [], threading.Event()

    def tick() -> None:
        policies.append(os.sched_getscheduler(0))
        done.set()

    ticker = Ticker(1e-3, tick, lambda exc: done.set(), priority=10)
    ticker.start()
    assert done.wait(5.0)
    ticker.stop()
    if ticker.priority_refused is None:
        assert policies[0] == os.SCHED_FIFO
    else:  # no permission here: ticking went on at normal priority
        assert policies[0] == os.SCHED_OTHER and os.geteuid() != 0
    with pytest.raises(ValueError, match="priority must be 0"):
        Ticker(1e-3, lambda: None, lambda exc: None, priority=100)
