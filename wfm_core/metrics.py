"""Scores of simulated against measured force: R^2 in three windows (the stretch, the
hold, the whole stimulation) and force enhancement. One module, used by the library,
the nodes and the bag analysis alike. Times in s, forces in N.
"""

from __future__ import annotations

import math

import numpy as np

from wfm_core.protocols import Trial

# Force "just before deactivation" is the mean over this span before the stimulation
# ends: long enough to average the recording noise out, short against the hold.
BEFORE_DEACTIVATION_S = 0.1
# Passive force enhancement is read this long after deactivation, once the active
# force has decayed (deactivation time constants are 0.1-0.2 s).
AFTER_DEACTIVATION_S = 2.0
# Passive force enhancement is also read at the record's end (about 5 s after
# deactivation in Herzog & Leonard's records), where it shows how slowly it fades; a
# kept fraction is only formed above this early enhancement [N] (the records' noise is
# about 0.05 N).
MIN_ENHANCEMENT_N = 0.2


def r_squared(measured: np.ndarray, simulated: np.ndarray) -> float:
    """Coefficient of determination 1 - SS_res / SS_tot of `simulated` against `measured`.

    NaN when fewer than two samples or when the measured force is constant (R^2 is
    undefined there, and a number would mislead)."""
    measured = np.asarray(measured, dtype=float)
    simulated = np.asarray(simulated, dtype=float)
    if measured.shape != simulated.shape:
        raise ValueError(f"measured {measured.shape} and simulated {simulated.shape} differ in shape")
    if measured.size < 2:
        return math.nan
    ss_tot = float(np.sum((measured - measured.mean()) ** 2))
    if ss_tot == 0.0:
        return math.nan
    return 1.0 - float(np.sum((measured - simulated) ** 2)) / ss_tot


def rmse(measured: np.ndarray, simulated: np.ndarray) -> float:
    """Root-mean-square difference [N]; NaN for no samples."""
    measured, simulated = np.asarray(measured, dtype=float), np.asarray(simulated, dtype=float)
    if measured.shape != simulated.shape:
        raise ValueError(f"measured {measured.shape} and simulated {simulated.shape} differ in shape")
    return float(np.sqrt(np.mean((measured - simulated) ** 2))) if measured.size else math.nan


def hold_scores(time: np.ndarray, measured: np.ndarray, simulated: np.ndarray, trial: Trial) -> dict[str, float]:
    """The hold window's RMSE [N] and its R^2 with the simulation's mean offset in the
    window removed: whether the shape of the force's fall in the hold is right, whatever
    the level (NaN where the trial has no hold)."""
    window = trial_windows(trial)["hold"]
    if window is None:
        return {"hold_rmse_N": math.nan, "r2_hold_offset_removed": math.nan}
    mask = in_window(time, window)
    m, s = measured[mask], simulated[mask]
    shifted = s + (np.mean(m - s) if m.size else 0.0)
    return {"hold_rmse_N": rmse(m, s), "r2_hold_offset_removed": r_squared(m, shifted)}


def trial_windows(trial: Trial) -> dict[str, tuple[float, float] | None]:
    """The scoring windows [s] of a trial: `stretch` (the ramps), `hold` (end of the
    last ramp to deactivation) and `stimulated` (the stimulation). None where a trial
    has no such window (an isometric trial has no stretch; a passive one no hold)."""
    windows: dict[str, tuple[float, float] | None] = {"stretch": None, "hold": None, "stimulated": None}
    stim = trial.stimulation
    if stim is not None:
        windows["stimulated"] = (stim.on, stim.off)
    if trial.ramps:
        intervals = trial.ramp_intervals()
        start, end = intervals[0][0], intervals[-1][1]
        windows["stretch"] = (start, end)
        if stim is not None and end < stim.off:
            windows["hold"] = (end, stim.off)
    return windows


def in_window(time: np.ndarray, window: tuple[float, float]) -> np.ndarray:
    return (time >= window[0]) & (time < window[1])


def windowed_r_squared(time: np.ndarray, measured: np.ndarray, simulated: np.ndarray,
                       trial: Trial) -> dict[str, float]:
    """R^2 in each window of `trial_windows` (NaN where the window does not exist)."""
    out = {}
    for name, window in trial_windows(trial).items():
        if window is None:
            out[f"r2_{name}"] = math.nan
            continue
        mask = in_window(time, window)
        out[f"r2_{name}"] = r_squared(measured[mask], simulated[mask])
    return out


def force_before_deactivation(time: np.ndarray, force: np.ndarray, trial: Trial) -> float:
    """Mean force [N] over the BEFORE_DEACTIVATION_S before the stimulation ends."""
    if trial.stimulation is None:
        raise ValueError(f"trial {trial.id} is not stimulated: it has no deactivation")
    off = trial.stimulation.off
    mask = in_window(time, (off - BEFORE_DEACTIVATION_S, off))
    if not mask.any():
        raise ValueError(f"trial {trial.id}: no samples in the {BEFORE_DEACTIVATION_S} s before deactivation")
    return float(np.mean(force[mask]))


def force_enhancement(time: np.ndarray, force: np.ndarray, trial: Trial,
                      iso_time: np.ndarray, iso_force: np.ndarray, iso_trial: Trial) -> float:
    """Residual force enhancement [N]: force just before deactivation after the stretch
    minus the isometric force at the same final length, just before its deactivation."""
    return force_before_deactivation(time, force, trial) - force_before_deactivation(iso_time, iso_force, iso_trial)


def passive_reading_time(time: np.ndarray, trial: Trial, delay: float = AFTER_DEACTIVATION_S) -> float:
    """When the remaining passive force is read [s]: `delay` after deactivation, or 0.1 s
    before the trial's end, whichever is first."""
    off = trial.stimulation.off if trial.stimulation is not None else 0.0
    return min(off + delay, float(time[-1]) - BEFORE_DEACTIVATION_S)


def end_reading_time(*times: np.ndarray) -> float:
    """When a force is read at the record's end [s]: the start of the last
    BEFORE_DEACTIVATION_S that every given record covers (a stretch and its passive
    partner may end apart)."""
    return min(float(t[-1]) for t in times) - BEFORE_DEACTIVATION_S


def kept_fraction(early: float | None, late: float | None) -> float | None:
    """late / early: the share of an enhancement read early (2 s after deactivation)
    that is left late (at the record's end); None when either is missing or the early
    one is below MIN_ENHANCEMENT_N (a ratio of noise)."""
    if early is None or late is None or not (math.isfinite(early) and math.isfinite(late)) \
            or abs(early) < MIN_ENHANCEMENT_N:
        return None
    return late / early


def mean_force_from(time: np.ndarray, force: np.ndarray, start: float) -> float:
    """Mean force [N] over the BEFORE_DEACTIVATION_S starting at `start` [s]."""
    mask = in_window(time, (start, start + BEFORE_DEACTIVATION_S))
    if not mask.any():
        raise ValueError(f"no samples in [{start:g}, {start + BEFORE_DEACTIVATION_S:g}) s")
    return float(np.mean(force[mask]))


def force_after_deactivation(time: np.ndarray, force: np.ndarray, trial: Trial) -> float:
    """The passive force [N] that remains after deactivation (at `passive_reading_time`)."""
    return mean_force_from(time, force, passive_reading_time(time, trial))
