"""Refusals are said once a second at no cost in between (wfm_ros.runtime.throttle), and a
timer-stepped node that falls short of its rate says so (wfm_ros.stepping.step_stats): a NaN
flood used to cost the tick thread 3 ms per refused value in rclpy's own throttling,
and /diagnostics stayed OK at 713 Hz with 5,438 overruns."""

from __future__ import annotations

import time

import numpy as np
import pytest

pytest.importorskip("rclpy")

from wfm_ros.runtime.throttle import Throttle  # noqa: E402
from wfm_ros.stepping.step_stats import MIN_RATE_SHARE, STATS_WINDOW, StepStats  # noqa: E402


def test_a_throttle_speaks_once_a_period_and_counts_the_rest():
    said: list[str] = []
    say = Throttle(said.append, period_s=0.2)
    start = time.perf_counter()
    for k in range(10_000):
        say(f"value {k} refused")
    per_call_us = (time.perf_counter() - start) / 10_000 * 1e6
    assert said == ["value 0 refused"]
    assert per_call_us < 50  # a clock read and a comparison, not a frame walk
    time.sleep(0.21)
    say("again")
    assert said[-1] == "again (9999 more like it since the last)"


def test_a_flood_of_refused_values_calls_the_logger_once(cat_params):
    """A MuscleBank offered 2,000 NaN activations logs one line (the rest counted)."""
    from wfm_core.models import make_model
    from wfm_ros.muscle.bank import MuscleBank

    said: list[str] = []
    model = make_model("wfm-exp", cat_params)
    bank = MuscleBank(model, 1, 1e-3, 0.5, time.monotonic(), Throttle(said.append))
    for _ in range(2000):
        bank.offer("activation", float("nan"), 0, time.monotonic())
        bank.advance(1)
    assert len(said) == 1 and "activation" in said[0]
    assert np.isfinite(bank.columns()["force"]).all()


@pytest.mark.parametrize(("rate_hz", "warned"), [(1000.0, False), (990.0, False), (713.0, True)])
def test_a_rate_below_its_share_of_nominal_is_a_problem(rate_hz, warned):
    stats = StepStats(1e-3)
    for k in range(STATS_WINDOW):
        stats.record(k / rate_hz, 1e-4)
    problem = stats.shortfall()
    assert (problem is not None) == warned == (rate_hz < MIN_RATE_SHARE * 1000.0)
    if warned:
        assert problem.startswith("stepping at 713 Hz of 1000 Hz")
