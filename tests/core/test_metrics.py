"""Metrics on hand-made series with known answers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wfm_core.metrics import (
    force_after_deactivation,
    force_enhancement,
    hold_scores,
    r_squared,
    rmse,
    trial_windows,
    windowed_r_squared,
)
from wfm_core.protocols import Ramp, Stimulation, Trial

STRETCH = Trial("s", "active_stretch", 10.0, 0.0, Stimulation(1.0, 8.0, 1.0), (Ramp(3.0, 3e-3, 9e-3),))
ISO = Trial("i", "isometric", 10.0, 9e-3, Stimulation(1.0, 8.0, 1.0), ())


def test_r_squared_known_values():
    y = np.array([1.0, 2.0, 3.0, 4.0])
    assert r_squared(y, y) == 1.0
    assert r_squared(y, np.full(4, y.mean())) == 0.0  # predicting the mean explains nothing
    # SS_res = 4 * 0.25 = 1, SS_tot = 5 -> 0.8
    assert r_squared(y, y + 0.5) == pytest.approx(0.8)
    assert r_squared(y, -y) < 0.0  # worse than the mean is negative, not clipped
    assert math.isnan(r_squared(np.ones(5), np.ones(5)))
    with pytest.raises(ValueError, match="differ in shape"):
        r_squared(y, y[:3])


def test_windows_of_a_stretch_and_an_isometric_trial():
    w = trial_windows(STRETCH)
    assert w["stretch"] == pytest.approx((3.0, 6.0))
    assert w["hold"] == pytest.approx((6.0, 8.0))
    assert w["stimulated"] == (1.0, 8.0)
    assert trial_windows(ISO) == {"stretch": None, "hold": None, "stimulated": (1.0, 8.0)}


def test_windowed_r_squared_scores_each_window_separately():
    t = np.arange(0, 10, 0.01)
    measured = np.sin(t)
    simulated = measured.copy()
    simulated[(t >= 6.0) & (t < 8.0)] += 10.0  # wrong only in the hold
    scores = windowed_r_squared(t, measured, simulated, STRETCH)
    assert scores["r2_stretch"] == 1.0
    assert scores["r2_hold"] < -10
    assert scores["r2_stimulated"] < 1.0
    assert math.isnan(windowed_r_squared(t, measured, measured, ISO)["r2_hold"])


def test_force_enhancement_of_step_series():
    t = np.arange(0, 10, 0.01)
    stretched = np.where((t > 1) & (t < 8), 30.0, 5.0)
    iso = np.where((t > 1) & (t < 8), 26.0, 4.0)
    assert force_enhancement(t, stretched, STRETCH, t, iso, ISO) == pytest.approx(4.0)
    assert force_after_deactivation(t, stretched, STRETCH) == pytest.approx(5.0)  # read at 10 s - 0.1 s
    with pytest.raises(ValueError, match="not stimulated"):
        force_enhancement(t, stretched, Trial("p", "passive_stretch", 10, 0, None, STRETCH.ramps), t, iso, ISO)


def test_hold_scores_separate_level_from_shape():
    """A simulation that is the measured hold force plus 0.5 N: RMSE 0.5 N, plain hold R^2
    poor, offset-removed R^2 exact. A flat simulation at the right mean: offset removed
    it still scores 0 (the fall in the hold is missing)."""
    t = np.arange(0.0, 10.0, 0.01)
    measured = 20.0 + np.where(t > 4.0, 3.0 * np.exp(-(t - 4.0)), 0.0)
    hold = (t >= 4.0) & (t < 8.0)
    shifted = hold_scores(t, measured, measured + 0.5, STRETCH)
    assert shifted["hold_rmse_N"] == pytest.approx(0.5, abs=1e-12)
    assert shifted["r2_hold_offset_removed"] == pytest.approx(1.0, abs=1e-12)
    assert windowed_r_squared(t, measured, measured + 0.5, STRETCH)["r2_hold"] < 0.5
    flat = np.full_like(measured, np.mean(measured[hold]))
    assert hold_scores(t, measured, flat, STRETCH)["r2_hold_offset_removed"] == pytest.approx(0.0, abs=1e-12)
    assert all(math.isnan(v) for v in hold_scores(t, measured, measured, ISO).values())  # no hold
    assert rmse(np.array([1.0, 2.0]), np.array([1.0, 4.0])) == pytest.approx(math.sqrt(2.0))
    with pytest.raises(ValueError, match="differ in shape"):
        rmse(np.zeros(2), np.zeros(3))
