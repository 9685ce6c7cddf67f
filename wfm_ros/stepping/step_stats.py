"""Achieved step rate, period jitter and step time of a node, for /diagnostics (no ROS
here: unit-testable)."""

from __future__ import annotations

from collections import deque

import numpy as np

STATS_WINDOW = 2000  # ticks kept for rate, jitter and step-time figures
# A timer-stepped node below this share of its nominal rate is reported (WARN): its
# model time falls behind the wall clock.
MIN_RATE_SHARE = 0.95


class StepStats:
    """Achieved rate, period jitter and step time over the last STATS_WINDOW ticks.
    Times are seconds on one monotonic clock; `nominal_period_s` is 1/rate_hz."""

    def __init__(self, nominal_period_s: float):
        self.nominal = nominal_period_s
        self.ticks: deque[float] = deque(maxlen=STATS_WINDOW)
        self.step_times: deque[float] = deque(maxlen=STATS_WINDOW)
        self.total_steps = 0
        self.overruns = 0  # ticks that took longer than the model time they stepped through

    def record(self, tick_s: float, step_s: float, steps: int = 1) -> None:
        self.ticks.append(tick_s)
        self.step_times.append(step_s)
        self.total_steps += steps
        if step_s > self.nominal * steps:
            self.overruns += 1

    def shortfall(self) -> str | None:
        """The problem to report when the achieved rate over the window is below
        MIN_RATE_SHARE of the nominal one (None otherwise, or with too few ticks)."""
        if len(self.ticks) < STATS_WINDOW // 4:
            return None
        rate = (len(self.ticks) - 1) / (self.ticks[-1] - self.ticks[0])
        nominal = 1.0 / self.nominal
        if rate >= MIN_RATE_SHARE * nominal:
            return None
        return f"stepping at {rate:.0f} Hz of {nominal:g} Hz ({self.overruns} overruns so far)"

    def summary(self) -> dict[str, float]:
        out = {"steps": float(self.total_steps), "overruns": float(self.overruns)}
        if len(self.ticks) >= 2:
            periods = np.diff(np.asarray(self.ticks))
            out["rate_hz"] = (len(periods)) / (self.ticks[-1] - self.ticks[0])
            out["period_jitter_p99_ms"] = float(np.percentile(np.abs(periods - self.nominal), 99)) * 1e3
        if self.step_times:
            st = np.asarray(self.step_times)
            out["step_time_mean_us"] = float(st.mean()) * 1e6
            out["step_time_max_us"] = float(st.max()) * 1e6
        return out
