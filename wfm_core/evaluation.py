"""Score a model against measured experiments (Herzog & Leonard format): simulate each
measured trial from its own length record and derived stimulation window, then R^2 in
the three windows and force enhancement, measured vs simulated (wfm_core.metrics)."""

from __future__ import annotations

import math
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np

from wfm_core.driver import REALTIME_DT, TrialInputs, TrialRun, check_lengths, run_inputs, sample_count, trial_inputs
from wfm_core.experiments import MeasuredTrial, describe_trial, load_herzog_leonard, smoothed_length_change
from wfm_core.metrics import (
    force_enhancement,
    hold_scores,
    mean_force_from,
    passive_reading_time,
    windowed_r_squared,
)
from wfm_core.models.base import MuscleModel
from wfm_core.protocols import Protocol, Stimulation, Trial

WINDOWS = ("r2_stretch", "r2_hold", "r2_stimulated")
# Per-trial figures summarised over the trials: their mean (errors: of the absolute
# value) and their worst (the lowest R^2, the largest RMSE or absolute error).
SCORES = (*WINDOWS, "r2_hold_offset_removed", "hold_rmse_N", "fe_error_N", "pfe_error_N")
LOWER_IS_WORSE = {"r2_stretch", "r2_hold", "r2_stimulated", "r2_hold_offset_removed"}




class ZeroedBaseline(UserWarning):
    """A recording whose force at rest reads exactly 0 N (its passive force subtracted)."""


# An isometric (or passive) trial is the reference of a stretch that ends within this
# distance of its length.
SAME_LENGTH_M = 0.5e-3


@dataclass(frozen=True)
class Experiment:
    """One measured trial and the protocol derived from it."""

    file: str
    measured: MeasuredTrial
    trial: Trial


def file_label(path: str | Path) -> str:
    return Path(path).stem.replace("dataHerzogLeonard2002Figure", "")


def load_experiments(paths: list[str], stim_on: float | None = None, stim_off: float | None = None
                     ) -> list[Experiment]:
    """Every trial of every file; `stim_on`/`stim_off` [s] override the derived window of
    stimulated trials."""
    experiments = []
    for path in paths:
        for m in load_herzog_leonard(path):
            trial = describe_trial(m, file_label(path))
            if trial.stimulation is not None and (stim_on is not None or stim_off is not None):
                on = trial.stimulation.on if stim_on is None else stim_on
                off = trial.stimulation.off if stim_off is None else stim_off
                if not 0 <= on < off <= trial.duration:
                    raise ValueError(f"{path}: --stim-on/--stim-off: need 0 <= on < off <= {trial.duration:g} s")
                trial = replace(trial, stimulation=Stimulation(on, off, trial.stimulation.activation))
            experiments.append(Experiment(str(path), m, trial))
    return experiments


def stretch_amplitude_mm(exp: Experiment) -> float | None:
    """An active stretch's amplitude [mm] (final minus starting length); None for any
    other trial."""
    if exp.trial.kind != "active_stretch":
        return None
    return (exp.trial.final_length_change - exp.trial.start_length_change) * 1e3


def _amplitude_matches(exp: Experiment, amplitudes_mm: list[float]) -> bool:
    amplitude = stretch_amplitude_mm(exp)
    return amplitude is not None and any(abs(amplitude - a) <= SAME_LENGTH_M * 1e3 for a in amplitudes_mm)


def select_experiments(experiments: list[Experiment], exclude_stretch_mm: Sequence[float] = ()) -> list[Experiment]:
    """The experiments without the active stretches of the amplitudes [mm] given (within
    SAME_LENGTH_M): what a leave-one-amplitude-out fit sees. An amplitude no stretch has
    is an error naming it."""
    for amplitude in exclude_stretch_mm:
        if not any(_amplitude_matches(e, [amplitude]) for e in experiments):
            raise ValueError(f"--leave-out-stretch {amplitude:g}: no active stretch of {amplitude:g} mm in the data")
    kept = [e for e in experiments if not _amplitude_matches(e, list(exclude_stretch_mm))]
    if not kept:
        raise ValueError("--leave-out-stretch: no trial would be left to fit")
    return kept


def stretch_indices(experiments: list[Experiment], amplitudes_mm: list[float]) -> list[int]:
    """Indices of the active stretches of these amplitudes [mm] (`evaluate
    --score-stretch`); an amplitude no stretch has is an error naming it."""
    for amplitude in amplitudes_mm:
        if not any(_amplitude_matches(e, [amplitude]) for e in experiments):
            raise ValueError(f"--score-stretch {amplitude:g}: no active stretch of {amplitude:g} mm in the data")
    return [i for i, e in enumerate(experiments) if _amplitude_matches(e, amplitudes_mm)]


def measured_length_change(exp: Experiment, t: np.ndarray) -> np.ndarray:
    """The length change [m] that drives the model at trial times t [s]: the measured
    record, low-passed (experiments.LENGTH_CUTOFF_HZ) and interpolated. Evaluation and
    fitting both use this, so a fit optimises what the evaluation scores."""
    m = exp.measured
    return np.interp(t + m.time[0], m.time, smoothed_length_change(m))


def experiment_inputs(exp: Experiment, reference_length: float, dt: float) -> TrialInputs:
    """Model inputs on a dt grid: the measured length change (`measured_length_change`),
    the derived stimulation window as commanded activation."""
    t = np.arange(sample_count(exp.trial.duration, dt, f"{exp.file}: trial {exp.trial.id}")) * dt
    change = measured_length_change(exp, t)
    return exp.trial, t, exp.trial.activation(t), reference_length + change, np.gradient(change, t)


def with_protocol_trials(experiments: list[Experiment], protocol: Protocol) -> list[Experiment]:
    """The experiments with each trial replaced by the protocol's trial of the same id, so
    the model is driven by the protocol (idealised ramps) instead of the measured length
    record: what a replay of that protocol through ROS gives. Trials the protocol lacks
    are an error naming them."""
    ids = {t.id for t in protocol.trials}
    missing = [e.trial.id for e in experiments if e.trial.id not in ids]
    if missing:
        raise ValueError(f"{protocol.source_path}: trials: no trial {', '.join(missing)} (from the data files)")
    return [replace(e, trial=protocol.trial(e.trial.id)) for e in experiments]


def simulate_experiments(model: MuscleModel, experiments: list[Experiment], dt: float = REALTIME_DT,
                         protocol: Protocol | None = None) -> list[TrialRun]:
    """Simulate each experiment from its measured length record, or, given the protocol
    the experiments were described by, from that protocol's trials."""
    ref = float(np.mean(model.p["reference_length"]))
    if protocol is not None:
        inputs: list[TrialInputs] = [(e.trial, *trial_inputs(e.trial, ref, dt))
                                     for e in with_protocol_trials(experiments, protocol)]
    else:
        inputs = [experiment_inputs(e, ref, dt) for e in experiments]
    for exp, (_trial, _t, _a, length, _v) in zip(experiments, inputs):
        check_lengths(model, length, f"{exp.file}: trial {exp.trial.id}")
    return run_inputs(model, inputs)


def partner(exp: Experiment, experiments: list[Experiment], kind: str, length_change: float | None = None
            ) -> int | None:
    """Index of the trial of `kind` in the same file that ends within SAME_LENGTH_M of
    `length_change` [m] (default: `exp`'s final length, so its isometric or passive
    reference), or None."""
    at = exp.trial.final_length_change if length_change is None else length_change
    for i, other in enumerate(experiments):
        if other is exp or other.file != exp.file or other.trial.kind != kind:
            continue
        if abs(other.trial.final_length_change - at) <= SAME_LENGTH_M:
            return i
    return None


def _none_if_nan(x: float) -> float | None:
    return None if x is None or (isinstance(x, float) and math.isnan(x)) else float(x)


def evaluate(model_name: str, experiments: list[Experiment], runs: list[TrialRun],
             scored: list[int] | None = None) -> dict:
    """The evaluation as one JSON-ready object (NaN as None): per trial, mean and worst;
    only the experiments of index `scored` when given (the others are simulated as
    their references: an isometric or passive partner)."""
    simulated = []
    for exp, run in zip(experiments, runs):
        t = exp.measured.time - exp.measured.time[0]
        simulated.append(np.interp(t, run.time, run.outputs["total_force"]))
    return evaluate_forces(model_name, experiments, simulated, scored)


def evaluate_forces(model_name: str, experiments: list[Experiment], simulated: list[np.ndarray],
                    scored: list[int] | None = None) -> dict:
    """`evaluate` of forces [N] given on each experiment's own sample times (a NaN trace
    scores None), of the experiments of index `scored` (default all)."""
    rows: list[dict[str, Any]] = []
    for i, exp in enumerate(experiments):
        if scored is not None and i not in scored:
            continue
        t = exp.measured.time - exp.measured.time[0]
        measured = exp.measured.force
        row: dict[str, Any] = {"file": exp.file, "trial": exp.trial.id, "kind": exp.trial.kind,
               "speed_mm_s": round(exp.trial.stretch_speed * 1e3, 3)}
        row.update({k: _none_if_nan(v) for k, v in windowed_r_squared(t, measured, simulated[i], exp.trial).items()})
        row.update({k: _none_if_nan(v) for k, v in hold_scores(t, measured, simulated[i], exp.trial).items()})
        row.update({"fe_measured_N": None, "fe_simulated_N": None, "pfe_measured_N": None, "pfe_simulated_N": None})
        if exp.trial.kind == "active_stretch":
            j = partner(exp, experiments, "isometric")
            k = partner(exp, experiments, "passive_stretch")
            zeroed = {index for index in (i, j, k) if index is not None and experiments[index].measured.zeroed_baseline}
            for index in sorted(zeroed):
                warnings.warn(f"{experiments[index].file}: trial {experiments[index].trial.id}: its force at "
                              "rest is exactly 0 N (passive force subtracted?); force enhancement against it "
                              "is left out", ZeroedBaseline, stacklevel=2)
            # A zeroed stretch has no enhancement to read; a zeroed reference gives none.
            if i in zeroed:
                j = k = None
            j, k = (None if index in zeroed else index for index in (j, k))
            if j is not None:
                tj, ref_trial = experiments[j].measured.time - experiments[j].measured.time[0], experiments[j].trial
                row["fe_measured_N"] = force_enhancement(t, measured, exp.trial, tj, experiments[j].measured.force,
                                                         ref_trial)
                row["fe_simulated_N"] = _none_if_nan(force_enhancement(t, simulated[i], exp.trial, tj, simulated[j],
                                                                       ref_trial))
            if k is not None:
                # Passive force enhancement: after deactivation, above the passive stretch
                # read at the same moment.
                tk = experiments[k].measured.time - experiments[k].measured.time[0]
                at = passive_reading_time(t, exp.trial)
                row["pfe_measured_N"] = mean_force_from(t, measured, at) - mean_force_from(
                    tk, experiments[k].measured.force, at)
                row["pfe_simulated_N"] = _none_if_nan(mean_force_from(t, simulated[i], at)
                                                      - mean_force_from(tk, simulated[k], at))
        for kind in ("fe", "pfe"):
            sim, meas = row[f"{kind}_simulated_N"], row[f"{kind}_measured_N"]
            row[f"{kind}_error_N"] = None if sim is None or meas is None else _none_if_nan(float(sim) - float(meas))
        rows.append(row)
    mean: dict[str, float | None] = {}
    worst: dict[str, float | None] = {}
    for key in SCORES:
        values = [float(r[key]) for r in rows if r[key] is not None and math.isfinite(r[key])]
        if key.endswith("_error_N"):
            values = [abs(v) for v in values]
        mean[key] = float(np.mean(values)) if values else None
        worst[key] = (min(values) if key in LOWER_IS_WORSE else max(values)) if values else None
    return {"model": model_name, "trials": rows, "mean": mean, "worst": worst}


def landmarks(exp: Experiment) -> np.ndarray:
    """A trial's events [s] in order: start, stimulation onset, each ramp's start and
    end, deactivation, end (those the trial has)."""
    events = [0.0]
    stim = exp.trial.stimulation
    if stim is not None:
        events.append(stim.on)
    if exp.trial.ramps:
        events += [x for interval in exp.trial.ramp_intervals() for x in interval]
    if stim is not None:
        events.append(stim.off)
    events.append(float(exp.measured.time[-1] - exp.measured.time[0]))
    return np.sort(np.asarray(events))


def same_trial(a: Experiment, b: Experiment) -> bool:
    """The same condition: kind, start and final length within SAME_LENGTH_M."""
    return (a.trial.kind == b.trial.kind
            and abs(a.trial.start_length_change - b.trial.start_length_change) <= SAME_LENGTH_M
            and abs(a.trial.final_length_change - b.trial.final_length_change) <= SAME_LENGTH_M)


def recordings_baseline(experiments: list[Experiment], pool: list[Experiment]) -> list[np.ndarray]:
    """The best predictor the recordings alone give: for each experiment, the mean of
    the same trial's measured force [N] in the other sessions (`pool`, other files),
    each on a time axis warped piecewise linearly so that its events (`landmarks`:
    stimulation onset, ramp start and end, deactivation) fall on the experiment's, and
    sampled at the experiment's times; NaN where no other session has the trial. Scored
    like a model (`evaluate_forces`), it is the ceiling a model of one muscle can be
    held to: how far the muscle differs from itself between sessions."""
    out = []
    for exp in experiments:
        t = exp.measured.time - exp.measured.time[0]
        others = [o for o in pool if o.file != exp.file and same_trial(exp, o)]
        if not others:
            out.append(np.full(t.shape, math.nan))
            continue
        traces = []
        own = landmarks(exp)
        for o in others:
            theirs = landmarks(o)
            if theirs.shape != own.shape or (np.diff(own) <= 0.0).any() or (np.diff(theirs) <= 0.0).any():
                continue  # events that do not pair up: no warp
            t_other = o.measured.time - o.measured.time[0]
            traces.append(np.interp(np.interp(t, own, theirs), t_other, o.measured.force))
        out.append(np.mean(traces, axis=0) if traces else np.full(t.shape, math.nan))
    return out


def format_table(result: dict) -> str:
    """The evaluation as a fixed-width text table."""
    def f(x, spec):
        width = int(spec.split(".")[0])
        return f"{'-':>{width}}" if x is None else format(x, spec)
    lines = [f"model: {result['model']}",
             f"{'trial':<8} {'kind':<16} {'speed':>7} {'R2 stretch':>10} {'R2 hold':>8} {'R2 stim':>8} "
             f"{'FE meas':>8} {'FE sim':>8} {'PFE meas':>9} {'PFE sim':>8}",
             f"{'':<8} {'':<16} {'[mm/s]':>7} {'':>10} {'':>8} {'':>8} {'[N]':>8} {'[N]':>8} {'[N]':>9} {'[N]':>8}"]
    for r in result["trials"]:
        lines.append(f"{r['trial']:<8} {r['kind']:<16} {r['speed_mm_s']:>7.2f} {f(r['r2_stretch'], '10.3f')} "
                     f"{f(r['r2_hold'], '8.3f')} {f(r['r2_stimulated'], '8.3f')} {f(r['fe_measured_N'], '8.2f')} "
                     f"{f(r['fe_simulated_N'], '8.2f')} {f(r['pfe_measured_N'], '9.2f')} "
                     f"{f(r['pfe_simulated_N'], '8.2f')}")
    m = result["mean"]
    lines.append(f"{'mean':<8} {'':<16} {'':>7} {f(m['r2_stretch'], '10.3f')} {f(m['r2_hold'], '8.3f')} "
                 f"{f(m['r2_stimulated'], '8.3f')}")
    for label, figures in (("mean", m), ("worst", result.get("worst"))):
        if figures and "hold_rmse_N" in figures:
            lines.append(f"{label} over trials: hold R^2 offset removed "
                         f"{f(figures['r2_hold_offset_removed'], '6.3f')}, "
                         f"hold RMSE {f(figures['hold_rmse_N'], '5.2f')} N, "
                         f"|FE error| {f(figures['fe_error_N'], '5.2f')} N, "
                         f"|PFE error| {f(figures['pfe_error_N'], '5.2f')} N")
    return "\n".join(lines)
