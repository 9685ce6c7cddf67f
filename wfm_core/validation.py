"""The validation study's own code (scripts/validate.sh runs it; docs/validation.md
shows what it printed):

control_start      a variant of a starting parameter set for the study's controls and
                   candidates: the WFM's CE law changed, a hold mechanism or a
                   series-titin variant chosen, or titin switched off (every titin
                   spring constant held at its lower bound and not fitted, titin's
                   release time not fitted: at its bounds the spring carries at most
                   about 0.01 N over a 9 mm stretch), to show what titin, or the
                   mechanism, adds to the scores.
print_tables       the tables of docs/validation.md from what scripts/validate.sh wrote
                   (in-sample_*.json and loso/*_on-*.json, each the JSON of `wfm evaluate
                   --json`; the joint impedance fits' from their fitted sets), and the
                   reproducibility of the recordings themselves, which bounds what any
                   model can score in the hold window.

hold_predictions   what each fitted model predicts for force enhancement over a hold
                   longer than the recordings' 5 s: trial 7A/50 (0 -> 9 mm at 3 mm/s)
                   and its isometric reference 7A/44 with their stimulation extended.

Commands: `wfm control-start`, `wfm validation-tables`, `wfm hold-prediction`.
"""

from __future__ import annotations

import functools
import json
import sys
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from types import MappingProxyType
from typing import TextIO

import numpy as np

from wfm_core.driver import REALTIME_DT, run_protocol
from wfm_core.evaluation import load_experiments, partner
from wfm_core.metrics import (
    BEFORE_DEACTIVATION_S,
    force_before_deactivation,
    in_window,
    mean_force_from,
    r_squared,
    trial_windows,
)
from wfm_core.models.base import MuscleModel
from wfm_core.models.wfm import HOLD_MECHANISMS
from wfm_core.parameters import Parameter, ParameterSet, load_parameter_set
from wfm_core.protocols import Protocol
from wfm_core.units import from_si

TITIN_SPRING = ("titin_exp_force_scale", "titin_exp_rate", "titin_linear_stiffness")
# The hold mechanisms scored as candidates (options.wfm_hold_mechanism), on wfm-exp parallel.
HOLD_CANDIDATES = ("titin_slip", "titin_activation", "ce_memory", "nonuniformity")
TITIN_UNUSED_WITHOUT_SPRING = ("titin_release_time_constant",)


def control_start(pset: ParameterSet, ce_law: str | None = None, titin_off: bool = False,
                  hold_mechanism: str | None = None, series_titin_variant: str | None = None) -> ParameterSet:
    """`pset` with only the asked-for change (ValueError when none is asked for)."""
    changes = []
    if ce_law:
        pset = pset.with_options(wfm_ce_law=ce_law)
        changes.append(f"options.wfm_ce_law = {ce_law}")
    if hold_mechanism:
        pset = pset.with_options(wfm_hold_mechanism=hold_mechanism)
        changes.append(f"options.wfm_hold_mechanism = {hold_mechanism}")
    if series_titin_variant:
        pset = pset.with_options(series_titin_variant=series_titin_variant)
        changes.append(f"options.series_titin_variant = {series_titin_variant}")
    if titin_off:
        params = dict(pset.parameters)
        for name in TITIN_SPRING:
            params[name] = replace(params[name], value=params[name].lower, fit=False,
                                   source="validation control: titin switched off (its lower bound)")
        for name in TITIN_UNUSED_WITHOUT_SPRING:
            params[name] = replace(params[name], fit=False,
                                   source="validation control: not fitted (titin switched off)")
        pset = replace(pset, parameters=MappingProxyType(params))
        changes.append("titin switched off")
    if not changes:
        raise ValueError("nothing to change: give a CE law and/or titin off")
    return replace(pset, name=f"{pset.name}_variant",
                   description=f"{pset.description.strip()} Variant for the validation controls: "
                               f"{'; '.join(changes)} (wfm control-start).")


# The 9 mm stretch at 3 mm/s, the isometric trial at its end, the passive stretch beside it.
HOLD_TRIALS = ("7A/50", "7A/44", "7A/49")


def hold_predictions(model: MuscleModel, protocol: Protocol, hold_s: float, times_s: tuple[float, ...],
                     dt: float = REALTIME_DT) -> dict[str, list[float]]:
    """FE [N] (stretch minus isometric force, both still stimulated) at `times_s` after
    the ramp's end, with the stimulation of HOLD_TRIALS extended to `hold_s` after it,
    and PFE [N] (the stretch's force above the passive stretch's, as `wfm evaluate`
    reads it) 2 s after deactivation."""
    if not times_s or max(times_s) > hold_s or min(times_s) <= 0.0:
        raise ValueError(f"times must lie in (0, {hold_s:g}] s after the ramp")
    stretch, iso, passive = (protocol.trial(t) for t in HOLD_TRIALS)
    ramp_end = stretch.ramp_intervals()[-1][1]
    off = ramp_end + hold_s
    trials = [replace(t, duration=off + 3.0, stimulation=replace(t.stimulation, off=off) if t.stimulation else None)
              for t in (stretch, iso, passive)]
    runs = {r.trial.id: r for r in run_protocol(model, replace(protocol, trials=tuple(trials)), dt=dt)}
    t = runs[stretch.id].time
    force = {k: r.outputs["total_force"] for k, r in runs.items()}

    def mean_at(k: str, at: float) -> float:
        return mean_force_from(t, force[k], at - BEFORE_DEACTIVATION_S)

    fe = [mean_at(stretch.id, ramp_end + x) - mean_at(iso.id, ramp_end + x) for x in times_s]
    pfe = mean_force_from(t, force[stretch.id], off + 2.0) - mean_force_from(t, force[passive.id], off + 2.0)
    return {"fe_N": fe, "pfe_N": [pfe]}


# ---- the tables ------------------------------------------------------------------------
MODELS = ["wfm-exp_parallel", "wfm-exp_parallel_damper", "wfm-linear_parallel", "wfm-linear_parallel_no-titin",
          "wfm-exp_literal", "series-titin", "series-titin_pevk_binding", "hill",
          *(f"wfm-exp_parallel_{m}" for m in HOLD_CANDIDATES)]


def _load(path: Path) -> dict | None:
    return json.loads(path.read_text()) if path.exists() else None


def _f(x, spec=".3f") -> str:
    return "-" if x is None else format(x, spec)


# Held out: the scored speed (file) was not fitted.
LOSO = {"fit 3 mm/s, score 27 mm/s": "{name}_fit-3mm_s_on-27mm_s.json",
        "fit 27 mm/s, score 3 mm/s": "{name}_fit-27mm_s_on-3mm_s.json"}
# The same held-out fits, with max_isometric_force alone first refitted to the scored
# file's isometric trials (`wfm evaluate --calibrate-strength`); and scored on the very
# file (session) they were fitted to.
CALIBRATED = {label: pattern.replace(".json", "_calibrated.json") for label, pattern in LOSO.items()}
SAME_SESSION = {"fit 3 mm/s, score 27 mm/s": "{name}_fit-3mm_s_on-3mm_s.json",
                "fit 27 mm/s, score 3 mm/s": "{name}_fit-27mm_s_on-27mm_s.json"}


def _runs(results: Path, name: str, patterns: dict[str, str] = LOSO, in_sample: bool = True) -> dict[str, dict]:
    runs = {"in-sample (both speeds)": _load(results / f"in-sample_{name}.json")} if in_sample else {}
    runs.update({label: _load(results / "loso" / pattern.format(name=name)) for label, pattern in patterns.items()})
    return {label: r for label, r in runs.items() if r is not None}


# The recordings-alone predictor of each held-out file (`wfm baseline`), beside the fits.
RECORDINGS_ALONE = {"fit 3 mm/s, score 27 mm/s": "recordings-alone_on-27mm_s.json",
                    "fit 27 mm/s, score 3 mm/s": "recordings-alone_on-3mm_s.json"}


# The targets (issue "Hold-window dynamics"): (key in `mean` or `worst`, which, test).
TARGETS = (("r2_stimulated", "mean", lambda x: x >= 0.97), ("r2_hold", "mean", lambda x: x >= 0.9),
           ("hold_rmse_N", "mean", lambda x: x <= 0.5), ("fe_error_N", "worst", lambda x: x <= 0.5),
           ("pfe_error_N", "worst", lambda x: x <= 0.8))


def targets_met(result: dict) -> int:
    """How many of the TARGETS a `wfm evaluate --json` result meets."""
    return sum(1 for key, which, ok in TARGETS if result[which].get(key) is not None and ok(result[which][key]))


def hold_table(results: Path, emit: Callable[..., None]) -> None:
    """Held out, per direction: the stimulated score, the hold window's error and shape,
    the worst force enhancement errors and how many TARGETS are met, of every model and
    of the recordings-alone predictor."""
    emit("| model | fit / score | stimulated R^2 | hold R^2 | hold R^2, offset removed | hold RMSE [N] (worst) | "
         "max abs FE error [N] | max abs PFE error [N] | targets met |")
    emit("|---|---|---|---|---|---|---|---|---|")
    rows = [(name, _runs(results, name, in_sample=False)) for name in MODELS]
    rows.append(("recordings alone", {label: r for label, pattern in RECORDINGS_ALONE.items()
                                      if (r := _load(results / "loso" / pattern)) is not None}))
    for name, runs in rows:
        for label in LOSO:
            r = runs.get(label)
            if r is None or "worst" not in r:
                continue
            m, w = r["mean"], r["worst"]
            emit(f"| {name} | {label} | {_f(m['r2_stimulated'])} | {_f(m['r2_hold'])} | "
                 f"{_f(m['r2_hold_offset_removed'])} | {_f(m['hold_rmse_N'], '.2f')} ({_f(w['hold_rmse_N'], '.2f')}) "
                 f"| {_f(w['fe_error_N'], '.2f')} | {_f(w['pfe_error_N'], '.2f')} | {targets_met(r)} of "
                 f"{len(TARGETS)} |")
    emit()


# What a candidate is compared with: the same model without a hold mechanism.
CANDIDATE_CONTROL = "wfm-exp_parallel"
GAINS = (("r2_stimulated", "mean", "stimulated R^2"), ("r2_hold", "mean", "hold R^2"),
         ("r2_hold_offset_removed", "mean", "hold R^2, offset removed"), ("hold_rmse_N", "mean", "hold RMSE [N]"),
         ("fe_error_N", "worst", "max abs FE error [N]"), ("pfe_error_N", "worst", "max abs PFE error [N]"))


def _fitted(p: Parameter) -> str:
    """A fitted value in its file's unit, flagged where it sits at a bound (within 0.1 %
    of the bounds' span: the data pushed it there)."""
    at_bound = min(p.value - p.lower, p.upper - p.value) <= 1e-3 * (p.upper - p.lower)
    unit = "" if p.unit == "1" else f" {p.unit}"
    return f"{p.name} {from_si(p.value, p.unit, p.quantity):.4g}{unit}" + (" (at a bound)" if at_bound else "")


def candidates_table(results: Path, fitted_dir: Path, emit: Callable[..., None]) -> None:
    """Each hold mechanism against its control (CANDIDATE_CONTROL), in-sample and held
    out: every score as the candidate minus the control, and the mechanism's fitted
    parameters (in-sample fit)."""
    control = _runs(results, CANDIDATE_CONTROL)
    emit("| mechanism | fit / score | " + " | ".join(f"{label} (change)" for *_, label in GAINS) + " |")
    emit("|---|---|" + "---|" * len(GAINS))
    fitted_values = []
    for mechanism in HOLD_CANDIDATES:
        name = f"{CANDIDATE_CONTROL}_{mechanism}"
        for label, r in _runs(results, name).items():
            base = control.get(label)
            if base is None:
                continue
            cells = []
            for key, which, _ in GAINS:
                value, before = r[which].get(key), base[which].get(key)
                cells.append("-" if value is None or before is None else f"{value:.3f} ({value - before:+.3f})")
            emit(f"| {mechanism} | {label} | " + " | ".join(cells) + " |")
        path = fitted_dir / f"{name}.yaml"
        if path.exists():
            pset = load_parameter_set(path)
            fitted_values.append(f"{mechanism}: " + ", ".join(_fitted(pset[spec.name])
                                                              for spec in HOLD_MECHANISMS[mechanism][1]))
    emit()
    for line in fitted_values:
        emit(f"- {line}")
    emit()


# The series-titin sets fitted jointly to the ramps and Kirsch 1994 Fig. 12 (scripts/
# validate.sh), each beside its ramp-only fit; the target is K and B within 25 %.
JOINT_FITS = {"series-titin_impedance": "series-titin",
              "series-titin_pevk_binding_impedance": "series-titin_pevk_binding",
              "series-titin_pevk_binding_impedance_w4": "series-titin_pevk_binding"}
IMPEDANCE_TOLERANCE = 0.25


def joint_fit_table(results: Path, fitted_dir: Path, emit: Callable[..., None]) -> None:
    """Per joint fit and target force: K and B against Kirsch's, and the in-sample ramp
    scores beside the ramp-only fit's."""
    present = {name: load_parameter_set(fitted_dir / f"{name}.yaml").extra["fitted"]["impedance"]
               for name in JOINT_FITS if (fitted_dir / f"{name}.yaml").exists()}
    if not present:
        return
    emit("| parameter set | force [N] | K [N/mm] | Kirsch K [N/mm] | K / Kirsch | B [N s/mm] | Kirsch B [N s/mm] | "
         "B / Kirsch |")
    emit("|---|---|---|---|---|---|---|---|")
    for name, i in present.items():
        for f, k, kt, b, bt in zip(i["forces_N"], i["stiffness_N_per_mm"], i["stiffness_target_N_per_mm"],
                                   i["damping_Ns_per_mm"], i["damping_target_Ns_per_mm"]):
            emit(f"| {name} | {f:g} | {k:.3f} | {kt:.3f} | {k / kt:.2f} | {b:.4f} | {bt:.4f} | {b / bt:.2f} |")
    emit()
    emit("| parameter set | K within 25 % | B within 25 % | in-sample stimulated R^2 | hold R^2 | "
         "ramp-only fit: stimulated R^2 | hold R^2 |")
    emit("|---|---|---|---|---|---|---|")
    for name, i in present.items():
        alone = JOINT_FITS[name]
        within = [sum(abs(m / t - 1.0) <= IMPEDANCE_TOLERANCE for m, t in zip(i[key], i[target]))
                  for key, target in (("stiffness_N_per_mm", "stiffness_target_N_per_mm"),
                                      ("damping_Ns_per_mm", "damping_target_Ns_per_mm"))]
        joint, ramps = _load(results / f"in-sample_{name}.json"), _load(results / f"in-sample_{alone}.json")
        cells = [_f(r["mean"][key]) if r else "-" for r in (joint, ramps) for key in ("r2_stimulated", "r2_hold")]
        n = len(i["forces_N"])
        emit(f"| {name} | {within[0]} of {n} | {within[1]} of {n} | " + " | ".join(cells) + " |")
    emit()


def session_table(results: Path, emit: Callable[..., None]) -> None:
    """Per held-out direction: the held-out score as fitted, with the strength calibrated
    to the scored session, and the same fit on its own session (what one parameter set
    reaches on the session it was fitted to)."""
    emit("| model | fit / score | stimulated: held out | calibrated | fit's own session | "
          "hold: held out | calibrated | fit's own session |")
    emit("|---|---|---|---|---|---|---|---|")
    for name in MODELS:
        runs = [_runs(results, name, patterns, in_sample=False) for patterns in (LOSO, CALIBRATED, SAME_SESSION)]
        for label in LOSO:
            if not all(label in r for r in runs):
                continue
            cells = [_f(r[label]["mean"][key]) for key in ("r2_stimulated", "r2_hold") for r in runs]
            emit(f"| {name} | {label} | " + " | ".join(cells) + " |")
    emit()


def print_tables(results_dir: Path, data_dir: Path, fitted_dir: Path, out: TextIO | None = None) -> None:
    """Every table, in the order of docs/validation.md; FileNotFoundError when
    `results_dir` holds no results."""
    emit = functools.partial(print, file=out or sys.stdout)  # stdout as it is at the call
    results = {name: _runs(Path(results_dir), name) for name in MODELS}
    if not any(results.values()):
        raise FileNotFoundError(f"no results in {results_dir}: run scripts/validate.sh")
    emit("| model | fit / score | mean R^2 stretch | mean R^2 hold | mean R^2 stimulated |")
    emit("|---|---|---|---|---|")
    for name, runs in results.items():
        for label, result in runs.items():
            m = result["mean"]
            emit(f"| {name} | {label} | {_f(m['r2_stretch'])} | {_f(m['r2_hold'])} | {_f(m['r2_stimulated'])} |")
    # Force enhancement, in-sample: one row per active stretch, one column per model.
    names = [n for n in MODELS if "in-sample (both speeds)" in results[n]]
    rows = {n: {t["trial"]: t for t in results[n]["in-sample (both speeds)"]["trials"]} for n in names}
    first = rows[names[0]]
    stretches = [k for k, t in first.items() if t["fe_measured_N"] is not None]
    for key, label in (("fe", "FE"), ("pfe", "PFE")):
        emit()
        emit(f"| trial | speed [mm/s] | {label} measured [N] | " + " | ".join(f"{n} [N]" for n in names) + " |")
        emit("|---|---|---|" + "---|" * len(names))
        for k in stretches:
            t = first[k]
            sims = " | ".join(_f(rows[n][k][f"{key}_simulated_N"], ".2f") for n in names)
            emit(f"| {k} | {t['speed_mm_s']:.1f} | {_f(t[f'{key}_measured_N'], '.2f')} | {sims} |")
    # Force enhancement on the held-out speed: the target is within 2 N of measured.
    emit()
    emit("| model | fit / score | max abs FE error [N] | mean abs FE error [N] |")
    emit("|---|---|---|---|")
    for name, runs in results.items():
        for label, result in runs.items():
            if label not in LOSO:
                continue
            errors = [abs(t["fe_simulated_N"] - t["fe_measured_N"]) for t in result["trials"]
                      if t["fe_measured_N"] is not None and t["fe_simulated_N"] is not None]
            if errors:
                emit(f"| {name} | {label} | {max(errors):.2f} | {sum(errors) / len(errors):.2f} |")
    emit()
    session_table(Path(results_dir), emit)
    hold_table(Path(results_dir), emit)
    candidates_table(Path(results_dir), Path(fitted_dir), emit)
    joint_fit_table(Path(results_dir), Path(fitted_dir), emit)
    reproducibility(Path(data_dir), emit)


def reproducibility(data_dir: Path, emit: Callable[..., None]) -> None:
    """How far the same muscle differs from itself between the two files (sessions): the
    isometric force before deactivation at the same length, 3 mm/s file minus 27 mm/s
    file; and the hold-window R^2 that the measured record itself would score if it were
    off by that much (R^2 = 1 - offset^2 / variance of the hold force)."""
    files = sorted(data_dir.glob("dataHerzogLeonard2002Figure7*.csv"))
    if len(files) < 2:
        emit(f"(reproducibility: no Herzog & Leonard files in {data_dir})")
        return
    experiments = load_experiments([str(f) for f in files])
    by_file: dict[str, dict[float, float]] = {}
    for e in experiments:
        if e.trial.kind == "isometric":
            t = e.measured.time - e.measured.time[0]
            length_mm = round(e.trial.final_length_change * 1e3)
            by_file.setdefault(e.file, {})[length_mm] = force_before_deactivation(t, e.measured.force, e.trial)
    slow, fast = (by_file[str(f)] for f in files[:2])
    offsets = {mm: slow[mm] - fast[mm] for mm in sorted(slow) if mm in fast}
    emit("| isometric at [mm] | " + " | ".join(f"{Path(f).stem[-2:]} [N]" for f in files[:2]) + " | difference [N] |")
    emit("|---|---|---|---|")
    for mm, d in offsets.items():
        emit(f"| {mm} | {slow[mm]:.2f} | {fast[mm]:.2f} | {d:+.2f} |")
    emit()
    repeats = within_session_repeats(experiments, emit)
    between = max(abs(d) for d in offsets.values())
    within = max(abs(d) for d in repeats)
    emit(f"| trial | hold force s.d. [N] | hold R^2 of the record offset by {between:.2f} N (between sessions) "
          f"| offset by {within:.2f} N (within a session) |")
    emit("|---|---|---|---|")
    scores = []
    for e in experiments:
        window = trial_windows(e.trial)["hold"]
        if window is None:
            continue
        t = e.measured.time - e.measured.time[0]
        hold = e.measured.force[in_window(t, window)]
        scores.append((r_squared(hold, hold + between), r_squared(hold, hold + within)))
        emit(f"| {e.trial.id} | {np.std(hold):.2f} | {scores[-1][0]:.2f} | {scores[-1][1]:.2f} |")
    mean = np.mean(scores, axis=0)
    emit(f"| mean | | {mean[0]:.2f} | {mean[1]:.2f} |")
    emit()
    what_the_stretches_show(experiments, emit)


REPEAT_SPAN_S = 0.2  # the span before a ramp over which a repeat's isometric force is compared [s]


def within_session_repeats(experiments, emit: Callable[..., None]) -> list[float]:
    """The same condition twice in one file: an active stretch, before its ramp, is an
    isometric contraction at its start length; where the file holds an isometric trial at
    that length, compare the two over the REPEAT_SPAN_S before the ramp, at the same time
    after stimulation onset. Prints the table; returns the differences [N]."""
    emit("| file | stretch trial | isometric trial | length [mm] | time after stimulation onset [s] | "
          "stretch trial [N] | isometric trial [N] | difference [N] |")
    emit("|---|---|---|---|---|---|---|---|")
    differences = []
    for e in experiments:
        if e.trial.kind != "active_stretch" or e.trial.stimulation is None:
            continue
        j = partner(e, experiments, "isometric", e.trial.start_length_change)
        if j is None or experiments[j].trial.stimulation is None:
            continue
        iso = experiments[j]
        after_onset = e.trial.ramp_intervals()[0][0] - REPEAT_SPAN_S - e.trial.stimulation.on
        forces = []
        for x in (e, iso):
            t = x.measured.time - x.measured.time[0]
            start = x.trial.stimulation.on + after_onset
            forces.append(float(np.mean(x.measured.force[in_window(t, (start, start + REPEAT_SPAN_S))])))
        differences.append(forces[0] - forces[1])
        length_mm = round(e.trial.start_length_change * 1e3, 1) + 0.0  # + 0.0: no "-0.0"
        emit(f"| {Path(e.file).stem[-2:]} | {e.trial.id} | {iso.trial.id} | {length_mm:.1f} | "
              f"{after_onset:.2f} | {forces[0]:.2f} | {forces[1]:.2f} | {differences[-1]:+.2f} |")
    emit()
    return differences


RELAXATION_READ_S = 5.0  # how long after a passive ramp its relaxed force is read [s]


def what_the_stretches_show(experiments, emit: Callable[..., None]) -> None:
    """Two facts the model choices rest on, from the records alone: how much force a
    passive stretch loses while held (the force just after the ramp, 0.1 s mean, against
    RELAXATION_READ_S later), and how much an active stretch's force at its end exceeds
    the isometric force at the final length, per speed."""
    emit(f"| passive trial | speed [mm/s] | force after the ramp [N] | {RELAXATION_READ_S:g} s later [N] | lost |")
    emit("|---|---|---|---|---|")
    for e in experiments:
        if e.trial.kind != "passive_stretch":
            continue
        t = e.measured.time - e.measured.time[0]
        end = e.trial.ramp_intervals()[-1][1]
        peak, later = mean_force_from(t, e.measured.force, end), mean_force_from(t, e.measured.force,
                                                                                  end + RELAXATION_READ_S)
        emit(f"| {e.trial.id} | {e.trial.stretch_speed * 1e3:.1f} | {peak:.2f} | {later:.2f} | "
              f"{1 - later / peak:.0%} |")
    emit()
    emit("| active stretch | speed [mm/s] | stretch [mm] | force at the ramp's end minus isometric [N] |")
    emit("|---|---|---|---|")
    for e in experiments:
        if e.trial.kind != "active_stretch":
            continue
        j = partner(e, experiments, "isometric")
        if j is None:
            continue
        iso = experiments[j]
        t, t_iso = e.measured.time - e.measured.time[0], iso.measured.time - iso.measured.time[0]
        end = e.trial.ramp_intervals()[-1][1]
        at_end = mean_force_from(t, e.measured.force, end - 0.1) - mean_force_from(t_iso, iso.measured.force,
                                                                                    end - 0.1)
        stretch_mm = (e.trial.final_length_change - e.trial.start_length_change) * 1e3
        emit(f"| {e.trial.id} | {e.trial.stretch_speed * 1e3:.1f} | {stretch_mm:.1f} | {at_end:.2f} |")
