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
    end_reading_time,
    force_before_deactivation,
    force_enhancement,
    hold_scores,
    kept_fraction,
    mean_force_from,
    passive_reading_time,
    windowed_r_squared,
)
from wfm_core.models.base import MuscleModel
from wfm_core.protocols import Protocol, Stimulation, Trial

WINDOWS = ("r2_stretch", "r2_hold", "r2_stimulated")
# Per-trial figures summarised over the trials: their mean (errors: of the absolute
# value) and their worst (the lowest R^2, the largest RMSE or absolute error).
SCORES = (*WINDOWS, "r2_hold_offset_removed", "hold_rmse_N", "fe_error_N", "pfe_error_N", "pfe_end_error_N")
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
    the experiments were described by, from that protocol's trials; a passive-subtracted
    record's run also carries its passive run (PASSIVE_RUN, `compared_force`)."""
    ref = float(np.mean(model.p["reference_length"]))
    if protocol is not None:
        inputs: list[TrialInputs] = [(e.trial, *trial_inputs(e.trial, ref, dt))
                                     for e in with_protocol_trials(experiments, protocol)]
    else:
        inputs = [experiment_inputs(e, ref, dt) for e in experiments]
    for exp, (_trial, _t, _a, length, _v) in zip(experiments, inputs):
        check_lengths(model, length, f"{exp.file}: trial {exp.trial.id}")
    # A passive-subtracted record is compared with total force minus the same muscle's
    # force unstimulated on the same length record: that run goes beside the others.
    subtracted = [i for i, e in enumerate(experiments) if e.measured.passive_subtracted]
    passive = [(trial, t, np.zeros_like(a), length, v) for trial, t, a, length, v in (inputs[i] for i in subtracted)]
    runs = run_inputs(model, inputs + passive)
    for i, passive_run in zip(subtracted, runs[len(inputs):]):
        runs[i].outputs[PASSIVE_RUN] = passive_run.outputs["total_force"]
    return runs[:len(inputs)]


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
        simulated.append(np.interp(t, run.time, compared_force(exp, run)))
    return evaluate_forces(model_name, experiments, simulated, scored)


# The output a run of a passive-subtracted record carries beside its total force: the
# total force of the same muscle, unstimulated, on the same length record [N].
PASSIVE_RUN = "passive_run_force"


def compared_force(exp: Experiment, run: TrialRun) -> np.ndarray:
    """What a run is compared with the record by [N]: its total force, less its passive
    run's where the record is passive-subtracted (`simulate_experiments` adds it)."""
    if not exp.measured.passive_subtracted:
        return run.outputs["total_force"]
    if PASSIVE_RUN not in run.outputs:
        raise ValueError(f"{exp.file}: trial {exp.trial.id}: the record is passive-subtracted, and this run has no "
                         "passive run on the same length record to subtract (wfm evaluate simulates one)")
    return run.outputs["total_force"] - run.outputs[PASSIVE_RUN]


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
        row.update({f"{kind}_{source}_N": None for kind in ("fe", "pfe", "pfe_end")
                    for source in ("measured", "simulated")})
        if exp.trial.kind == "active_stretch":
            j = partner(exp, experiments, "isometric")
            k = partner(exp, experiments, "passive_stretch")
            # A record that reads 0 N at rest without saying why cannot be read against a
            # total-force reference; one declared passive-subtracted can, against another
            # declared so (both then hold the active force and its enhancement alone).
            subtracted = exp.measured.passive_subtracted
            unusable = set()
            for index in (i, j, k):
                if index is None:
                    continue
                other = experiments[index].measured
                if not other.passive_subtracted and other.zeroed_baseline:
                    warnings.warn(f"{other.file}: trial {experiments[index].trial.id}: its force at rest is exactly "
                                  "0 N (passive force subtracted? declare it with '# wfm.force: passive_subtracted'); "
                                  "force enhancement against it is left out", ZeroedBaseline, stacklevel=2)
                    unusable.add(index)
                elif other.passive_subtracted != subtracted:
                    warnings.warn(f"{other.file}: trial {experiments[index].trial.id}: passive-subtracted and total "
                                  f"force records cannot be compared; force enhancement of {exp.trial.id} against "
                                  "it is left out", ZeroedBaseline, stacklevel=2)
                    unusable.add(index)
            if i in unusable:  # a stretch without a usable baseline has no enhancement to read
                j = k = None
            j, k = (None if index in unusable else index for index in (j, k))
            if j is not None:
                tj, ref_trial = experiments[j].measured.time - experiments[j].measured.time[0], experiments[j].trial
                row["fe_measured_N"] = force_enhancement(t, measured, exp.trial, tj, experiments[j].measured.force,
                                                         ref_trial)
                row["fe_simulated_N"] = _none_if_nan(force_enhancement(t, simulated[i], exp.trial, tj, simulated[j],
                                                                       ref_trial))
            at = passive_reading_time(t, exp.trial)
            if k is not None:
                # Passive force enhancement: after deactivation, above the passive stretch
                # read at the same moment, 2 s after deactivation and at the end both
                # records cover.
                tk = experiments[k].measured.time - experiments[k].measured.time[0]
                for kind, when in (("pfe", at), ("pfe_end", end_reading_time(t, tk))):
                    row[f"{kind}_measured_N"] = mean_force_from(t, measured, when) - mean_force_from(
                        tk, experiments[k].measured.force, when)
                    row[f"{kind}_simulated_N"] = _none_if_nan(mean_force_from(t, simulated[i], when)
                                                              - mean_force_from(tk, simulated[k], when))
            elif subtracted and i not in unusable:
                # With the passive force taken out, what remains after deactivation is the
                # enhancement itself.
                for kind, when in (("pfe", at), ("pfe_end", end_reading_time(t))):
                    row[f"{kind}_measured_N"] = mean_force_from(t, measured, when)
                    row[f"{kind}_simulated_N"] = _none_if_nan(mean_force_from(t, simulated[i], when))
        for source in ("measured", "simulated"):
            row[f"pfe_kept_{source}"] = kept_fraction(row[f"pfe_{source}_N"], row[f"pfe_end_{source}_N"])
        for kind in ("fe", "pfe", "pfe_end"):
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


def events(exp: Experiment) -> list[tuple[float, str]]:
    """A trial's events [s] in order (start, stimulation onset, each ramp's start and
    end, deactivation, end: those the trial has), each with what it starts: "ramp" for a
    ramp's start, "event" otherwise."""
    marks = [(0.0, "event")]
    stim = exp.trial.stimulation
    if stim is not None:
        marks.append((stim.on, "event"))
    for ramp_start, ramp_end in exp.trial.ramp_intervals() if exp.trial.ramps else ():
        marks += [(ramp_start, "ramp"), (ramp_end, "event")]
    if stim is not None:
        marks.append((stim.off, "event"))
    marks.append((float(exp.measured.time[-1] - exp.measured.time[0]), "event"))
    return sorted(marks)


def warp(t: np.ndarray, own: list[tuple[float, str]], theirs: list[tuple[float, str]]) -> np.ndarray:
    """Times in the other trace that correspond to times t [s] of this one, event by
    event. A ramp maps linearly onto the other's ramp (start to start, end to end: the
    same stretch, however long it took). Any other span is timed from the event that
    began it, as what follows an event (the rise after stimulation onset, the fall after a
    ramp or after deactivation) runs on its own clock: t - a + b, held at the other's next
    event when this span is the longer."""
    out = np.empty_like(t)
    for k, ((a0, what), (b0, _)) in enumerate(zip(own, theirs)):
        a1 = own[k + 1][0] if k + 1 < len(own) else np.inf
        b1 = theirs[k + 1][0] if k + 1 < len(theirs) else np.inf
        span = (t >= a0) & (t < a1) if k + 1 < len(own) else t >= a0
        if what == "ramp":
            out[span] = b0 + (t[span] - a0) * (b1 - b0) / (a1 - a0)
        else:
            out[span] = np.minimum(b0 + (t[span] - a0), b1)
    return out


def same_trial(a: Experiment, b: Experiment) -> bool:
    """The same condition: kind, start and final length within SAME_LENGTH_M."""
    return (a.trial.kind == b.trial.kind
            and abs(a.trial.start_length_change - b.trial.start_length_change) <= SAME_LENGTH_M
            and abs(a.trial.final_length_change - b.trial.final_length_change) <= SAME_LENGTH_M)


# A trace recorded at a stretch speed more than this many times the scored trial's (or
# less than its inverse) predicts it by extrapolation in speed, not as a ceiling.
SPEED_RATIO_LIMIT = 1.5


def speed_ratio(a: Experiment, b: Experiment) -> float:
    """b's stretch speed over a's (1 for trials without a ramp)."""
    va, vb = a.trial.stretch_speed, b.trial.stretch_speed
    return 1.0 if va == 0.0 and vb == 0.0 else (vb / va if va > 0.0 else math.inf)


def isometric_strength(experiments: list[Experiment]) -> dict[float, float]:
    """Each stimulated isometric trial's force just before deactivation [N], by its
    length change [m]: what a session's strength is read from."""
    out = {}
    for e in experiments:
        if e.trial.kind == "isometric" and e.trial.stimulation is not None:
            t = e.measured.time - e.measured.time[0]
            out[e.trial.final_length_change] = force_before_deactivation(t, e.measured.force, e.trial)
    return out


def strength_ratio(scored: list[Experiment], other: list[Experiment], what: str) -> float:
    """How much stronger the scored session is than the other: the sum of its isometric
    forces over the other's, at the lengths both sessions have an isometric trial at (one
    number per pair of sessions, as `--calibrate-strength` refits one strength per file).
    No shared length is an error naming the files."""
    mine, theirs = isometric_strength(scored), isometric_strength(other)
    pairs = [(f, g) for length, f in mine.items() for other_length, g in theirs.items()
             if abs(length - other_length) <= SAME_LENGTH_M]
    if not pairs:
        raise ValueError(f"{what}: no stimulated isometric trial at a length both sessions have; the strength "
                         "cannot be calibrated")
    return sum(f for f, _ in pairs) / sum(g for _, g in pairs)


def warped_trace(exp: Experiment, other: Experiment) -> np.ndarray | None:
    """`other`'s measured force [N] on `exp`'s times, its events (`events`: stimulation
    onset, ramp start and end, deactivation) put on `exp`'s (`warp`); None when the
    events do not pair up."""
    t = exp.measured.time - exp.measured.time[0]
    own, theirs = events(exp), events(other)
    if ([kind for _, kind in own] != [kind for _, kind in theirs]
            or (np.diff([x for x, _ in own]) <= 0.0).any() or (np.diff([x for x, _ in theirs]) <= 0.0).any()):
        return None
    t_other = other.measured.time - other.measured.time[0]
    return np.interp(warp(t, own, theirs), t_other, other.measured.force)


def recordings_baseline(experiments: list[Experiment], pool: list[Experiment], *, strength_scaled: bool = False,
                        across_speeds: bool = False) -> list[np.ndarray]:
    """The best predictor the recordings alone give: for each experiment, the mean of
    the same trial's measured force [N] in the other sessions (`pool`, other files),
    each warped onto the experiment's events (`warped_trace`) and, with
    `strength_scaled`, multiplied by the two sessions' strength ratio (`strength_ratio`,
    the calibration a model is given); NaN where no other session has the trial.

    Scored like a model (`evaluate_forces`), it is the ceiling a model of one muscle can
    be held to: how far the muscle differs from itself between sessions. A trace at a
    stretch speed beyond SPEED_RATIO_LIMIT of the trial's predicts it by extrapolation,
    not as a ceiling: refused (naming the trials) unless `across_speeds`."""
    files = {e.file: [x for x in experiments if x.file == e.file] for e in experiments}
    sessions = {o.file: [x for x in pool if x.file == o.file] for o in pool}
    out = []
    for exp in experiments:
        t = exp.measured.time - exp.measured.time[0]
        others = [o for o in pool if o.file != exp.file and same_trial(exp, o)]
        traces = []
        for o in others:
            ratio = speed_ratio(exp, o)
            if not across_speeds and not 1.0 / SPEED_RATIO_LIMIT <= ratio <= SPEED_RATIO_LIMIT:
                raise ValueError(f"{o.file}: trial {o.trial.id} was stretched at {o.trial.stretch_speed * 1e3:.3g} "
                                 f"mm/s, {ratio:.3g} times trial {exp.trial.id}'s {exp.trial.stretch_speed * 1e3:.3g} "
                                 "mm/s: a prediction across speeds is extrapolation, not a ceiling (--across-speeds "
                                 "scores it as such)")
            trace = warped_trace(exp, o)
            if trace is None:
                continue
            if strength_scaled:
                trace = trace * strength_ratio(files[exp.file], sessions[o.file], f"{exp.file} and {o.file}")
            traces.append(trace)
        out.append(np.mean(traces, axis=0) if traces else np.full(t.shape, math.nan))
    return out


def amplitude_interpolation(experiments: list[Experiment], scored: list[int]) -> list[np.ndarray]:
    """The data-alone predictor of a left-out stretch amplitude: each scored active
    stretch predicted by the same session's stretches to the same final length at the
    same speed (within SPEED_RATIO_LIMIT) whose amplitudes bracket its own, warped onto
    its events and mixed linearly in amplitude (6 mm from 3 and 9 mm: half of each).
    Every other trial is its own measured force (it was not left out: a model fitted
    without the scored stretches saw it too). NaN for a scored stretch no pair brackets.
    Scored with `evaluate_forces(..., scored)`, it is the ceiling of a leave-one-
    amplitude-out fit."""
    out = [e.measured.force.astype(float) for e in experiments]
    held = set(scored)
    for i in scored:
        exp = experiments[i]
        amplitude = stretch_amplitude_mm(exp)
        if amplitude is None:
            raise ValueError(f"{exp.file}: trial {exp.trial.id} is not an active stretch")
        peers = [(a, o) for o, a in ((o, stretch_amplitude_mm(o)) for j, o in enumerate(experiments) if j not in held)
                 if a is not None and o.file == exp.file
                 and abs(o.trial.final_length_change - exp.trial.final_length_change) <= SAME_LENGTH_M
                 and 1.0 / SPEED_RATIO_LIMIT <= speed_ratio(exp, o) <= SPEED_RATIO_LIMIT]
        below = [p for p in peers if p[0] < amplitude]
        above = [p for p in peers if p[0] > amplitude]
        if not below or not above:
            out[i] = np.full(exp.measured.time.shape, math.nan)
            continue
        (a_lo, lo), (a_hi, hi) = max(below, key=lambda p: p[0]), min(above, key=lambda p: p[0])
        lo_trace, hi_trace = warped_trace(exp, lo), warped_trace(exp, hi)
        if lo_trace is None or hi_trace is None:
            out[i] = np.full(exp.measured.time.shape, math.nan)
            continue
        w = (amplitude - a_lo) / (a_hi - a_lo)
        out[i] = (1.0 - w) * lo_trace + w * hi_trace
    return out


def format_table(result: dict) -> str:
    """The evaluation as a fixed-width text table (PFE 2 s after deactivation, and at
    the record's end)."""
    def f(x, spec):
        width = int(spec.split(".")[0])
        return f"{'-':>{width}}" if x is None else format(x, spec)
    lines = [f"model: {result['model']}",
             f"{'trial':<8} {'kind':<16} {'speed':>7} {'R2 stretch':>10} {'R2 hold':>8} {'R2 stim':>8} "
             f"{'FE meas':>8} {'FE sim':>8} {'PFE meas':>9} {'PFE sim':>8} {'end meas':>9} {'end sim':>8}",
             f"{'':<8} {'':<16} {'[mm/s]':>7} {'':>10} {'':>8} {'':>8} {'[N]':>8} {'[N]':>8} {'[N]':>9} {'[N]':>8} "
             f"{'[N]':>9} {'[N]':>8}"]
    for r in result["trials"]:
        lines.append(f"{r['trial']:<8} {r['kind']:<16} {r['speed_mm_s']:>7.2f} {f(r['r2_stretch'], '10.3f')} "
                     f"{f(r['r2_hold'], '8.3f')} {f(r['r2_stimulated'], '8.3f')} {f(r['fe_measured_N'], '8.2f')} "
                     f"{f(r['fe_simulated_N'], '8.2f')} {f(r['pfe_measured_N'], '9.2f')} "
                     f"{f(r['pfe_simulated_N'], '8.2f')} {f(r.get('pfe_end_measured_N'), '9.2f')} "
                     f"{f(r.get('pfe_end_simulated_N'), '8.2f')}")
    m = result["mean"]
    lines.append(f"{'mean':<8} {'':<16} {'':>7} {f(m['r2_stretch'], '10.3f')} {f(m['r2_hold'], '8.3f')} "
                 f"{f(m['r2_stimulated'], '8.3f')}")
    for label, figures in (("mean", m), ("worst", result.get("worst"))):
        if figures and "hold_rmse_N" in figures:
            lines.append(f"{label} over trials: hold R^2 offset removed "
                         f"{f(figures['r2_hold_offset_removed'], '6.3f')}, "
                         f"hold RMSE {f(figures['hold_rmse_N'], '5.2f')} N, "
                         f"|FE error| {f(figures['fe_error_N'], '5.2f')} N, "
                         f"|PFE error| {f(figures['pfe_error_N'], '5.2f')} N (at the end "
                         f"{f(figures.get('pfe_end_error_N'), '5.2f')} N)")
    return "\n".join(lines)
