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
import math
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
from wfm_core.models.wfm import HOLD_MECHANISMS, STIFFENING_ELEMENTS, hold_mechanisms
from wfm_core.parameters import Parameter, ParameterSet, load_parameter_set
from wfm_core.protocols import Protocol
from wfm_core.safe_io import InputFileError, read_text
from wfm_core.units import from_si

TITIN_SPRING = ("titin_exp_force_scale", "titin_exp_rate", "titin_linear_stiffness")
# The chosen form fitted measured first (`wfm fit --measured-first`): a candidate, and a
# column of the table of where each parameter comes from.
MEASURED_FIRST = "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_tendon_measured_first"
# The damped form with Hill's curvature free, fitted jointly to the ramps and Kirsch 1994
# Fig. 12 at weight 2 (scripts/validate.sh's sixth spec field), and its ramp-only fit.
DAMPED_CURVATURE = ("wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_per_session"
                    "_fitted_fv_curvature")
JOINT_DAMPED = {f"{DAMPED_CURVATURE}_impedance_w2": DAMPED_CURVATURE}
# The hold mechanisms scored as candidates (options.wfm_hold_mechanism), alone and
# combined, each beside the same model without it (scripts/validate.sh fits them all).
CANDIDATES = {
    **{f"wfm-exp_parallel_{m}": "wfm-exp_parallel" for m in ("titin_slip", "titin_activation", "ce_memory",
                                                             "nonuniformity")},
    **{f"wfm-linear_parallel_{m}": "wfm-linear_parallel" for m in ("ce_memory", "nonuniformity")},
    **{f"{base}_ce_memory_and_nonuniformity": base for base in ("wfm-exp_parallel", "wfm-linear_parallel")},
    # titin_slip changes no held-out score of the plain model by more than noise
    # (docs/validation.md): combined with ce_memory on exponential titin only.
    "wfm-exp_parallel_ce_memory_and_titin_slip": "wfm-exp_parallel",
    # A slow pool of bound titin, for how long PFE lasts: alone, and added to the
    # linear ce_memory set (compared with it).
    "wfm-linear_parallel_titin_slow_pool": "wfm-linear_parallel",
    "wfm-linear_parallel_ce_memory_and_titin_slow_pool": "wfm-linear_parallel_ce_memory",
    # The chosen set with a tendon for a series element, which never pushes.
    "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_tendon": "wfm-linear_parallel_ce_memory_and_titin_slow_pool",
    # Titin's force sharing the stretch memory's capacity, for FE that saturates with
    # amplitude; compared with the memory alone (whose set has the papers' spring: a
    # tendon changes nothing the ramps load, 0.002 N RMS on the slow-pool sets).
    "wfm-linear_parallel_ce_memory_and_shared_capacity_and_tendon": "wfm-linear_parallel_ce_memory",
    # Titin winding up its slack as the CE shortens, on the slow-pool set with a tendon
    # (where titin bound at onset was slack while active), with and without the shared
    # capacity, which acts only where titin bears force while active.
    "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_titin_winding_and_tendon":
        "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_tendon",
    "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_shared_capacity_and_titin_winding_and_tendon":
        "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_tendon",
    # The chosen form with its sessions fitted as sessions (`fit --per-session`) and a
    # scored session calibrated on its isometric trials (`evaluate --calibrate-session`).
    "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_tendon_per_session":
        "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_tendon",
    # The same, measured first: what the isometric and passive trials decide fitted to
    # them alone and held while the stretches decide the mechanism (`fit --measured-first`).
    MEASURED_FIRST: "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_tendon_per_session",
    # The same with a series element that stiffens with its force as Kirsch's muscle
    # does (its toe from Kirsch 1994 Fig. 12, its linear region the tendon's own).
    "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_stiffening_tendon_per_session":
        "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_tendon_per_session",
    # The same with a Kelvin-Voigt element in series with that tendon: compliant to slow
    # changes of force, stiff to Kirsch's fast perturbations.
    "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_viscoelastic_tendon_per_session":
        "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_stiffening_tendon_per_session",
    # The same with a damper across the stiffening tendon, its time constant Kirsch's
    # B / K: the muscle's damping and a gain that rises with frequency.
    "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_per_session":
        "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_viscoelastic_tendon_per_session",
    # The same with Hill's curvature fitted (control-start --free fv_curvature): a CE that
    # resists the start of shortening more keeps Kirsch's K with the damper.
    DAMPED_CURVATURE: "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_per_session",
    # The same fitted jointly to the ramps and Kirsch 1994 Fig. 12 (K and B at 1-11 N,
    # weight 2), each of its fits from the ramp-only fit of the same data.
    **JOINT_DAMPED,
    # The series-titin model with PEVK binding through the same pipeline.
    "series-titin_pevk_binding_measured_first": "series-titin_pevk_binding",
}
TITIN_UNUSED_WITHOUT_SPRING = ("titin_release_time_constant",)
# Parameters a candidate may free that the starting set holds, each with why its value is
# not taken as given and what its bounds stand for (written into its source).
FREEABLE = {
    "fv_curvature": "held at 0.25 in the starting set, derived from OpenSim's isometric slope 5, not measured in "
                    "cat soleus; freed: the force-velocity relation is steeper near isometric than Hill's hyperbola "
                    "(Edman 1988's second hyperbola above about 0.8 of the isometric force; Alcazar et al. 2019). "
                    "Bounds: curvature 0.05 (slope 21 at isometric) to 1 (slope 2)",
}


def control_start(pset: ParameterSet, ce_law: str | None = None, titin_off: bool = False,
                  hold_mechanism: str | None = None, series_titin_variant: str | None = None,
                  series_element: str | None = None, free: tuple[str, ...] = ()) -> ParameterSet:
    """`pset` with only the asked-for change (ValueError when none is asked for); `free`
    names FREEABLE parameters to fit as well."""
    changes = []
    unknown = [name for name in free if name not in FREEABLE]
    if unknown:
        raise ValueError(f"--free: {', '.join(unknown)}: not one of {', '.join(FREEABLE)}")
    if free:
        params = dict(pset.parameters)
        for name in free:
            params[name] = replace(params[name], fit=True, source=f"{params[name].source}; {FREEABLE[name]}")
        pset = replace(pset, parameters=MappingProxyType(params))
        changes.append(f"{', '.join(free)} fitted")
    if series_element:
        pset = pset.with_options(wfm_series_element=series_element)
        changes.append(f"options.wfm_series_element = {series_element}")
    if series_element in STIFFENING_ELEMENTS:
        pset = _tendon_stiffness_held(pset)
        changes.append("series_stiffness held at the tendon's own")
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


def _tendon_stiffness_held(pset: ParameterSet) -> ParameterSet:
    """`pset` with series_stiffness, the most a stiffening series element reaches, held
    at the tendon's own stiffness, f_o / (tendon strain at f_o x tendon slack length),
    from the set's tendon data (its source)."""
    stiffness = pset.si("max_isometric_force") / (pset.si("tendon_strain_at_one_norm_force")
                                                  * pset.si("tendon_slack_length"))
    params = dict(pset.parameters)
    old = params["series_stiffness"]
    params["series_stiffness"] = replace(
        old, value=stiffness, lower=min(old.lower, stiffness), upper=max(old.upper, stiffness), fit=False,
        source="derived: the tendon's stiffness, max_isometric_force / (tendon_strain_at_one_norm_force x "
               f"tendon_slack_length), from {pset['tendon_strain_at_one_norm_force'].source}; the stiffening "
               f"series element's linear region ({', '.join(STIFFENING_ELEMENTS)})")
    return replace(pset, parameters=MappingProxyType(params))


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
          "wfm-exp_literal", "series-titin", "series-titin_pevk_binding", "hill", *CANDIDATES]


def _read_json(path: Path):
    """A results file scripts/validate.sh wrote, refused in one line naming it when it is
    not a regular file (a FIFO would block), too large, or not JSON."""
    try:
        return json.loads(read_text(path, MAX_RESULTS_BYTES))
    except json.JSONDecodeError as exc:
        raise InputFileError(f"{path}: not JSON ({exc.msg}, line {exc.lineno})") from None


def _load(path: Path) -> dict | None:
    return _read_json(path) if path.exists() else None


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


# The targets held out: (key, in `mean` or `worst`, limit, whether higher is better).
# PFE is held to its target 2 s after deactivation and at the record's end alike.
TARGETS = (("r2_stimulated", "mean", 0.97, True), ("r2_hold", "mean", 0.9, True),
           ("hold_rmse_N", "mean", 0.5, False), ("fe_error_N", "worst", 0.5, False),
           ("pfe_error_N", "worst", 0.8, False), ("pfe_end_error_N", "worst", 0.8, False))


def _shortfalls(result: dict) -> list[float]:
    """Each target's value against its limit, 1 at the limit and lower when better: an
    error over its limit, or an R^2's unexplained share (1 - R^2) over the limit's.
    A target the result has no value for is left out."""
    out = []
    for key, which, limit, higher in TARGETS:
        value = result[which].get(key)
        if value is not None:
            out.append((1.0 - value) / (1.0 - limit) if higher else value / limit)
    return out


def targets_met(result: dict) -> int:
    """How many of the TARGETS a `wfm evaluate --json` result meets."""
    return sum(1 for ratio in _shortfalls(result) if ratio <= 1.0)


def held_out_score(result: dict) -> float:
    """The continuous score of a `wfm evaluate --json` result: the mean over the TARGETS
    of value against limit (_shortfalls). 1 or less on average; a model that meets every
    target scores 1 or less, and a miss by a hair costs a hair, not a whole target."""
    ratios = _shortfalls(result)
    return float(np.mean(ratios)) if ratios else math.nan


def hold_table(results: Path, emit: Callable[..., None]) -> None:
    """Held out by speed, per direction, as fitted and with the scored session's
    strength calibrated: the stimulated score, the hold window's error and shape, the
    worst force enhancement errors and how many TARGETS are met, of every model and of
    the recordings-alone predictor (the other session's traces, across speeds)."""
    emit(f"| model | fit / score | {SCORE_HEADER} |")
    emit("|---|---|" + "---|" * SCORE_COLUMNS)
    calibrated = {label: p.replace(".json", "_calibrated.json") for label, p in RECORDINGS_ALONE.items()}
    rows = [("recordings alone (across speeds)", RECORDINGS_ALONE, ""),
            ("recordings alone (across speeds)", calibrated, ", strength calibrated")]
    for name in MODELS:
        rows += [(name, {label: p.format(name=name) for label, p in LOSO.items()}, ""),
                 (name, {label: p.format(name=name) for label, p in CALIBRATED.items()}, ", calibrated")]
    for name, patterns, how in rows:
        for label, pattern in patterns.items():
            r = _load(results / "loso" / pattern)
            if r is not None and "worst" in r:
                emit(f"| {name} | {label}{how} | {_score_cells(r)} |")
    emit()


GAINS = (("r2_stimulated", "mean", "stimulated R^2"), ("r2_hold", "mean", "hold R^2"),
         ("r2_hold_offset_removed", "mean", "hold R^2, offset removed"), ("hold_rmse_N", "mean", "hold RMSE [N]"),
         ("fe_error_N", "worst", "max abs FE error [N]"), ("pfe_error_N", "worst", "max abs PFE error [N]"),
         ("pfe_end_error_N", "worst", "max abs PFE error at the end [N]"))


def _fitted(p: Parameter, at_bounds: dict[str, str]) -> str:
    """A fitted value in its file's unit, flagged where its fit ended on a bound."""
    unit = "" if p.unit == "1" else f" {p.unit}"
    return f"{p.name} {from_si(p.value, p.unit, p.quantity):.4g}{unit}" + (
        f" (at its {at_bounds[p.name]} bound)" if p.name in at_bounds else "")


def candidates_table(results: Path, fitted_dir: Path, emit: Callable[..., None]) -> None:
    """Each hold mechanism (CANDIDATES) against the same model without it, in-sample,
    held out by speed and by amplitude: every score as the candidate minus the control,
    and the mechanism's fitted parameters (in-sample fit)."""
    emit("| candidate | fit / score | " + " | ".join(f"{label} (change)" for *_, label in GAINS) + " |")
    emit("|---|---|" + "---|" * len(GAINS))
    fitted_values = []
    for name, control_name in CANDIDATES.items():
        control = {**_runs(results, control_name), **_loao_runs(results, control_name)}
        for label, r in {**_runs(results, name), **_loao_runs(results, name)}.items():
            base = control.get(label)
            if base is None:
                continue
            cells = []
            for key, which, _ in GAINS:
                value, before = r[which].get(key), base[which].get(key)
                cells.append("-" if value is None or before is None else f"{value:.3f} ({value - before:+.3f})")
            emit(f"| {name} | {label} | " + " | ".join(cells) + " |")
        path = fitted_dir / f"{name}.yaml"
        if path.exists():
            pset = load_parameter_set(path)
            at_bounds = _at_bounds(pset)
            option = pset.options.get("wfm_hold_mechanism", "none")
            specs = [spec for m in hold_mechanisms(option, str(path)) for spec in HOLD_MECHANISMS[m][1]]
            if specs:  # a candidate that is not a hold mechanism (a pipeline, a variant) has none
                fitted_values.append(f"{name}: " + ", ".join(_fitted(pset[spec.name], at_bounds) for spec in specs))
    emit()
    for line in fitted_values:
        emit(f"- {line}")
    emit()


# ---- convergence, leave-one-amplitude-out, the choice of model ------------------------------
LEFT_OUT_MM = 6  # the stretch amplitude the interpolation check leaves out (scripts/validate.sh)
_LOAO_FILE = f"{{name}}_without-{LEFT_OUT_MM}mm_on-{LEFT_OUT_MM}mm"
LOAO = {f"without {LEFT_OUT_MM} mm, score {LEFT_OUT_MM} mm": f"{_LOAO_FILE}.json",
        f"without {LEFT_OUT_MM} mm, score {LEFT_OUT_MM} mm, calibrated": f"{_LOAO_FILE}_calibrated.json"}
LOAO_CEILING = f"recordings-alone_on-{LEFT_OUT_MM}mm.json"


def _loao_runs(results: Path, name: str) -> dict[str, dict]:
    runs = {label: _load(results / "loao" / pattern.format(name=name)) for label, pattern in LOAO.items()}
    return {label: r for label, r in runs.items() if r is not None}


def fit_files(results: Path, fitted_dir: Path, name: str) -> dict[str, Path]:
    """Every fitted set of one model in the study: in-sample, each held-out speed, the
    held-out amplitude."""
    return {"in-sample": fitted_dir / f"{name}.yaml",
            "fit 3 mm/s": results / "loso" / f"{name}_fit-3mm_s.yaml",
            "fit 27 mm/s": results / "loso" / f"{name}_fit-27mm_s.yaml",
            f"without {LEFT_OUT_MM} mm": results / "loao" / f"{name}_without-{LEFT_OUT_MM}mm.yaml"}


def _at_bounds(pset: ParameterSet) -> dict[str, str]:
    """The fitted set's free parameters that sit on a bound (wfm_core.fitting.AT_BOUND,
    within 1 % of the range), judged from the values: the same rule for every committed
    fit, whenever its convergence record was written."""
    from wfm_core.fitting import bounds_reached
    from wfm_core.models import make_model

    fitted = pset.extra["fitted"]
    model = make_model(fitted["model"], pset, topology=fitted.get("topology"))
    return bounds_reached(pset, pset.free_parameters(model.required_parameters))


def convergence_table(results: Path, fitted_dir: Path, emit: Callable[..., None]) -> None:
    """How every fit of the study ended (`fitted.convergence` of each set)."""
    emit("| model | fit | converged | starts converged | starts at the best cost | first-order optimality | "
         "at a bound |")
    emit("|---|---|---|---|---|---|---|")
    for name in dict.fromkeys([*MODELS, *JOINT_FITS]):  # a joint candidate is in both
        for label, path in fit_files(results, fitted_dir, name).items():
            if not path.exists():
                continue
            c = load_parameter_set(path).extra["fitted"].get("convergence")
            if c is None:
                emit(f"| {name} | {label} | not recorded | - | - | - | - |")
                continue
            bounds = ", ".join(f"{n} ({side})" for n, side in _at_bounds(load_parameter_set(path)).items()) or "none"
            emit(f"| {name} | {label} | {'yes' if c.get('converged') else 'NO'} | {c.get('starts_converged', '-')} "
                 f"of {c.get('starts', 1)} | {c.get('starts_at_best', '-')} | {c.get('first_order_optimality', 0):.3g}"
                 f" | {bounds} |")
    emit()


def _score_cells(r: dict) -> str:
    m, w = r["mean"], r["worst"]
    return (f"{_f(m['r2_stimulated'])} | {_f(m['r2_hold'])} | {_f(m['r2_hold_offset_removed'])} | "
            f"{_f(m['hold_rmse_N'], '.2f')} ({_f(w['hold_rmse_N'], '.2f')}) | {_f(w['fe_error_N'], '.2f')} | "
            f"{_f(w['pfe_error_N'], '.2f')} | {_f(w.get('pfe_end_error_N'), '.2f')} | {held_out_score(r):.2f} | "
            f"{targets_met(r)} of {len(TARGETS)}")


SCORE_HEADER = ("stimulated R^2 | hold R^2 | hold R^2, offset removed | hold RMSE [N] (worst) | max abs FE error [N] "
                "| max abs PFE error [N]: 2 s | at the end | score (mean value / target) | targets met")
SCORE_COLUMNS = SCORE_HEADER.count("|") + 1


def loao_table(results: Path, emit: Callable[..., None]) -> None:
    """The interpolation check: fitted without the LEFT_OUT_MM stretches of both
    sessions, scored on them (as fitted and with each session's strength calibrated),
    beside the same-session interpolation of the recordings."""
    emit(f"| model | fit / score | {SCORE_HEADER} |")
    emit("|---|---|" + "---|" * SCORE_COLUMNS)
    ceiling = _load(results / "loao" / LOAO_CEILING)
    if ceiling is not None:
        emit(f"| recordings alone (3 and 9 mm interpolated, same session) | score {LEFT_OUT_MM} mm | "
             f"{_score_cells(ceiling)} |")
    for name in MODELS:
        for label, r in _loao_runs(results, name).items():
            emit(f"| {name} | {label} | {_score_cells(r)} |")
    emit()


# The held-out scores a model is chosen by: the amplitude left out and both speeds left
# out, each with the scored session's strength calibrated (the ceilings have it too).
CHOICE = {"amplitude": ("loao", f"{_LOAO_FILE}_calibrated.json"),
          "27 mm/s": ("loso", "{name}_fit-3mm_s_on-27mm_s_calibrated.json"),
          "3 mm/s": ("loso", "{name}_fit-27mm_s_on-3mm_s_calibrated.json")}
REFERENCE_MODEL = "wfm-exp_parallel"  # whose residual blocks set the information criterion's sample count


def information_criterion(fitted_dir: Path, data_dir: Path) -> tuple[dict[str, tuple[int, float]], float]:
    """Per model: its free parameters k and AIC = n_eff ln(RSS / n) + 2 k of its in-sample
    fit, n the force samples, n_eff the independent residual blocks of REFERENCE_MODEL's
    fit (the samples are autocorrelated: counting each as independent would reward every
    extra parameter); and n_eff."""
    from wfm_core.uncertainty import PointFit, Problem, effective_samples, simulated_forces

    experiments = load_experiments([str(f) for f in sorted(data_dir.glob("dataHerzogLeonard2002Figure7*.csv"))])
    n = sum(e.measured.force.size for e in experiments)
    reference = fitted_dir / f"{REFERENCE_MODEL}.yaml"
    pset = load_parameter_set(reference)
    problem = Problem(pset.extra["fitted"]["model"], pset, experiments, pset.extra["fitted"]["topology"],
                      REALTIME_DT, 1)
    forces = simulated_forces(problem, pset)
    residuals = [e.measured.force - f for e, f in zip(experiments, forces)]
    n_eff = effective_samples(PointFit(pset, forces, residuals, 0.0, 0.0))
    out = {}
    for name in dict.fromkeys([*MODELS, *JOINT_FITS]):  # a joint candidate is in both
        path = fitted_dir / f"{name}.yaml"
        if not path.exists():
            continue
        fitted = load_parameter_set(path)
        kind, topology = fitted.extra["fitted"]["model"], fitted.extra["fitted"]["topology"]
        from wfm_core.models import make_model

        k = len(fitted.free_parameters(make_model(kind, fitted, topology=topology).required_parameters))
        sessions = fitted.extra["fitted"].get("sessions") or {}
        if sessions:  # each per-session parameter is one value per session
            k += (len(sessions) - 1) * len(next(iter(sessions.values())))
        rss = n * fitted.extra["fitted"]["rms_residual_N"] ** 2
        out[name] = (k, n_eff * float(np.log(rss / n)) + 2 * k)
    return out, n_eff


def never_pushes(pset: ParameterSet) -> bool:
    """Whether the fitted set's model keeps a muscle's tension >= 0 whatever it is given:
    not the parallel WFM whose series element is the papers' spring, which pushes once
    compressed (docs/models.md; tests/core/models/test_invariants.py)."""
    from wfm_core.models import make_model

    fitted = pset.extra["fitted"]
    return not make_model(fitted["model"], pset, topology=fitted.get("topology")).can_push


def kirsch_forces_met(results: Path, name: str) -> tuple[int, int] | None:
    """(forces of Kirsch et al. 1994 Fig. 12 at which the set's K is within
    IMPEDANCE_TOLERANCE of his, forces compared) from its `wfm impedance-summary` result
    (results/impedance/NAME.json), a force the set cannot make counting as missed; None
    without one."""
    path = results / "impedance" / f"{name}.json"
    if not path.exists():
        return None
    try:
        summary = _read_json(path)
        _check_figures(summary)
        compared = [r for r in summary["fig12"] if r["kirsch_K_N_per_mm"] is not None]
        met = sum("unreached" not in r and abs(r["K_N_per_mm"] / r["kirsch_K_N_per_mm"] - 1.0) <= IMPEDANCE_TOLERANCE
                  for r in compared)
    except (KeyError, TypeError, ValueError, ZeroDivisionError) as exc:
        raise InputFileError(f"{path}: not a `wfm impedance-summary` result ({exc!r})") from None
    return met, len(compared)


def choice_table(results: Path, fitted_dir: Path, data_dir: Path, emit: Callable[..., None]) -> list[str]:
    """Every model ranked: those that never push first (never_pushes), then those whose K
    is within IMPEDANCE_TOLERANCE of Kirsch's at every force of his Fig. 12
    (kirsch_forces_met): a product default must keep the invariant and meet Kirsch's
    stiffness; each group by its held-out score (held_out_score, the mean over the CHOICE
    checks), then by the TARGETS met there (summed), then by the information criterion.
    Returns the names, best first."""
    aic, n_eff = information_criterion(fitted_dir, data_dir)
    rows = []
    for name in MODELS:
        loaded = {label: _load(results / folder / pattern.format(name=name))
                  for label, (folder, pattern) in CHOICE.items()}
        scores = {label: r for label, r in loaded.items() if r is not None}
        if len(scores) < len(CHOICE) or name not in aic:
            continue
        met = sum(targets_met(r) for r in scores.values())
        rmse = float(np.mean([r["mean"]["hold_rmse_N"] for r in scores.values()]))
        score = float(np.mean([held_out_score(r) for r in scores.values()]))
        kirsch = kirsch_forces_met(results, name)
        rows.append((name, met, rmse, *aic[name], scores, score,
                     never_pushes(load_parameter_set(fitted_dir / f"{name}.yaml")), kirsch))
    if not rows:
        emit("(no model has all its held-out scores: run scripts/validate.sh)")
        emit()
        return []
    best_aic = min(r[4] for r in rows)
    rows.sort(key=lambda r: (not r[7], not (r[8] and r[8][0] == r[8][1]), r[6], -r[1], r[4]))
    emit(f"| rank | model | never pushes | K within 25 % of Kirsch's Fig. 12 | held-out score | "
         f"targets met held out (of {len(TARGETS) * len(CHOICE)}) | "
         "mean hold RMSE held out [N] | " + " | ".join(f"targets met: {label}" for label in CHOICE)
         + f" | free parameters | AIC - best (n_eff {n_eff:.0f}) |")
    emit("|---|---|---|---|---|---|---|" + "---|" * len(CHOICE) + "---|---|")
    for rank, (name, met, rmse, k, value, scores, score, safe, kirsch) in enumerate(rows, start=1):
        forces = "-" if kirsch is None else f"{kirsch[0]} of {kirsch[1]}"
        emit(f"| {rank} | {name} | {'yes' if safe else 'no'} | {forces} | {score:.2f} | {met} | {rmse:.2f} | "
             + " | ".join(str(targets_met(scores[label])) for label in CHOICE) + f" | {k} | {value - best_aic:.1f} |")
    emit()
    return [r[0] for r in rows]


PFE_READ_S = (2.0, 4.5)  # after deactivation: where PFE is scored, and near the records' end [s]


def pfe_decay_table(fitted_dir: Path, data_dir: Path, names: list[str], emit: Callable[..., None]) -> None:
    """How fast passive force enhancement fades after deactivation: PFE (the stretch's
    force above the passive stretch's) at each of PFE_READ_S after deactivation,
    measured and as each in-sample set simulates it (a per-session set with each
    session's own values), and the share still there at the last."""
    from wfm_core.fitting import simulate_by_session

    experiments = load_experiments([str(f) for f in sorted(data_dir.glob("dataHerzogLeonard2002Figure7*.csv"))])
    forces: dict[str, list[np.ndarray]] = {"measured": [e.measured.force for e in experiments]}
    for name in names:
        path = fitted_dir / f"{name}.yaml"
        if path.exists():
            pset = load_parameter_set(path)
            runs = simulate_by_session(pset.extra["fitted"]["model"], pset, experiments,
                                       topology=pset.extra["fitted"]["topology"])
            forces[name] = [np.interp(e.measured.time - e.measured.time[0], r.time, r.outputs["total_force"])
                            for e, r in zip(experiments, runs)]
    cells = " | ".join(f"{who}: PFE at {PFE_READ_S[0]:g} s / {PFE_READ_S[1]:g} s [N] (kept)" for who in forces)
    emit(f"| trial | {cells} |")
    emit("|---|" + "---|" * len(forces))
    for i, e in enumerate(experiments):
        k = partner(e, experiments, "passive_stretch") if e.trial.kind == "active_stretch" else None
        if k is None or e.trial.stimulation is None:
            continue
        t, tk = e.measured.time - e.measured.time[0], experiments[k].measured.time - experiments[k].measured.time[0]
        row = []
        for series in forces.values():
            pfe = [mean_force_from(t, series[i], e.trial.stimulation.off + x)
                   - mean_force_from(tk, series[k], e.trial.stimulation.off + x) for x in PFE_READ_S]
            kept = f"{pfe[1] / pfe[0]:.0%}" if abs(pfe[0]) > 0.2 else "-"
            row.append(f"{pfe[0]:.2f} / {pfe[1]:.2f} ({kept})")
        emit(f"| {e.trial.id} | " + " | ".join(row) + " |")
    emit()


def parameter_sources_table(fitted_dir: Path, names: list[str], emit: Callable[..., None]) -> None:
    """Per parameter the in-sample sets of `names` use: each set's value (in its file's
    unit), where it comes from (`Parameter.source_kind`) and, for a fitted one at a bound
    (within 1 % of its range), which."""
    sets = {n: load_parameter_set(fitted_dir / f"{n}.yaml") for n in names if (fitted_dir / f"{n}.yaml").exists()}
    if not sets:
        return
    from wfm_core.models import make_model

    used: dict[str, None] = {}
    for pset in sets.values():
        fitted = pset.extra["fitted"]
        used.update(dict.fromkeys(make_model(fitted["model"], pset, topology=fitted.get("topology"))
                                  .required_parameters))
    bounds = {n: _at_bounds(pset) for n, pset in sets.items()}
    emit("| parameter | " + " | ".join(f"{n}: value | source" for n in sets) + " |")
    emit("|---|" + "---|---|" * len(sets))
    for key in used:
        cells = []
        for n, pset in sets.items():
            if key not in pset.parameters:
                cells += ["-", "-"]
                continue
            p = pset[key]
            unit = "" if p.unit == "1" else f" {p.unit}"
            side = bounds[n].get(key)
            cells += [f"{from_si(p.value, p.unit, p.quantity):.4g}{unit}",
                      p.source_kind + (f" (at its {side} bound)" if side else "")]
        emit(f"| {key} | " + " | ".join(cells) + " |")
    emit()


# The sets fitted jointly to the ramps and Kirsch 1994 Fig. 12 (scripts/validate.sh),
# each beside its ramp-only fit; the target is K and B within 25 %.
JOINT_FITS = {"series-titin_impedance": "series-titin",
              "series-titin_pevk_binding_impedance_w4": "series-titin_pevk_binding",
              **JOINT_DAMPED}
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


MAX_RESULTS_BYTES = 64 * 2**20  # the largest results file, a bootstrap's, is 0.15 MB


def _ratio_range(values: list[float]) -> str:
    return "-" if not values else f"{min(values):.2f}-{max(values):.2f}"


def impedance_table(results: Path, order: list[str], emit: Callable[..., None]) -> None:
    """Per fitted set (`wfm impedance-summary`'s results/impedance/SET.json, in `order`
    first): K and B against Kirsch Fig. 12 over its forces, K's fall with amplitude per
    band, and the gain against Fig. 3 per band."""
    files = {f.stem: f for f in sorted((results / "impedance").glob("*.json"))}
    if not files:
        return
    emit("| parameter set | K within 25 % of Fig. 12 | K / Kirsch | B / Kirsch | K(1.6 mm) / K(0.4 mm) at 15, 35, "
         "90 Hz | Fig. 3 gain / Kirsch, 15 Hz band | 90 Hz band |")
    emit("|---|---|---|---|---|---|---|")
    for name in [n for n in order if n in files] + [n for n in files if n not in order]:
        summary = _read_json(files[name])
        try:
            cells = _impedance_cells(summary)
        except (KeyError, TypeError, ValueError, ZeroDivisionError) as exc:
            raise InputFileError(f"{files[name]}: not a `wfm impedance-summary` result ({exc!r})") from None
        emit(f"| {name} | " + " | ".join(cells) + " |")
    emit()


def _check_figures(summary: dict) -> None:
    """KeyError, TypeError or ValueError unless `summary` has an impedance summary's rows,
    every figure in them a finite number (or None where Kirsch has no point)."""
    rows = summary["fig12"] + (summary["amplitude"] or []) + (summary["fig3"] or [])
    for row in rows:
        for key, value in row.items():
            values = value if isinstance(value, list) else [value]
            if key != "unreached" and not all(v is None or math.isfinite(v) for v in values):
                raise ValueError(f"{key} {value!r}")


def _impedance_cells(summary: dict) -> list[str]:
    """The impedance table's cells after the set's name; KeyError, TypeError or
    ValueError for a summary that is not one, or a figure that is not a finite number."""
    _check_figures(summary)
    compared = [r for r in summary["fig12"] if r["kirsch_K_N_per_mm"] is not None]
    held = [r for r in compared if "unreached" not in r]
    k = [r["K_N_per_mm"] / r["kirsch_K_N_per_mm"] for r in held]
    b = [r["B_Ns_per_mm"] / r["kirsch_B_Ns_per_mm"] for r in held if r["kirsch_B_Ns_per_mm"]]
    within = sum(abs(x - 1.0) <= IMPEDANCE_TOLERANCE for x in k)
    missing = len(compared) - len(held)
    cells = [f"{within} of {len(compared)}" + (f" ({missing} not reached)" if missing else ""),
             _ratio_range(k), _ratio_range(b)]
    if summary["amplitude"] is None:
        return cells + ["- (5 N not reached)", "-", "-"]
    last = {row["bandwidth_hz"]: row["K_over_first"] for row in summary["amplitude"]}  # each band's largest
    cells.append(" / ".join(f"{last[band]:.2f}" for band in sorted(last)))
    return cells + [_ratio_range([g / kg for g, kg in zip(row["gain_N_per_mm"], row["kirsch_gain_N_per_mm"])])
                    for row in summary["fig3"]]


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


# The head of docs/validation/tables.md (`wfm validation-tables --out`).
TABLES_PREAMBLE = """# Validation tables

Every table of the validation study, from the committed results, as `.venv/bin/wfm
validation-tables --out docs/validation/tables.md` writes them (a test checks that this
file is what it writes); docs/validation.md says what they show.

"""


def _score_tables(results: dict[str, dict[str, dict]], emit: Callable[..., None]) -> None:
    """The tables of every fit's scores: mean R^2 per window, FE and PFE per stretch
    in-sample, the FE errors held out by speed."""
    emit("### Mean R^2 of every fit, in-sample and held out by speed")
    emit()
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
        emit(f"### {label} after each stretch, in-sample")
        emit()
        emit(f"| trial | speed [mm/s] | {label} measured [N] | " + " | ".join(f"{n} [N]" for n in names) + " |")
        emit("|---|---|---|" + "---|" * len(names))
        for k in stretches:
            t = first[k]
            sims = " | ".join(_f(rows[n][k][f"{key}_simulated_N"], ".2f") for n in names)
            emit(f"| {k} | {t['speed_mm_s']:.1f} | {_f(t[f'{key}_measured_N'], '.2f')} | {sims} |")
    # Force enhancement on the held-out speed.
    emit()
    emit("### FE errors held out by speed")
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


def print_tables(results_dir: Path, data_dir: Path, fitted_dir: Path, out: TextIO | None = None) -> None:
    """Every table, in the order of docs/validation.md; FileNotFoundError when
    `results_dir` holds no results."""
    emit = functools.partial(print, file=out or sys.stdout)  # stdout as it is at the call
    results = {name: _runs(Path(results_dir), name) for name in MODELS}
    if not any(results.values()):
        raise FileNotFoundError(f"no results in {results_dir}: run scripts/validate.sh")
    _score_tables(results, emit)
    results_dir, fitted_dir, data_dir = Path(results_dir), Path(fitted_dir), Path(data_dir)
    for title, table in (
            ("Held out by speed: as fitted, strength calibrated, on the fit's own session",
             lambda: session_table(results_dir, emit)),
            ("Held out by speed, against the targets, beside the recordings",
             lambda: hold_table(results_dir, emit)),
            (f"Held out by amplitude: fitted without the {LEFT_OUT_MM} mm stretches, scored on them",
             lambda: loao_table(results_dir, emit)),
            ("How every fit ended", lambda: convergence_table(results_dir, fitted_dir, emit)),
            ("Each candidate mechanism against the same model without it",
             lambda: candidates_table(results_dir, fitted_dir, emit))):
        emit(f"### {title}")
        emit()
        table()
    emit("### The choice of model")
    emit()
    ranked = choice_table(results_dir, fitted_dir, data_dir, emit)
    emit("### How fast passive force enhancement fades")
    emit()
    pfe_decay_table(fitted_dir, data_dir, list(dict.fromkeys([*ranked[:3], "wfm-exp_parallel", "wfm-linear_parallel"])),
                    emit)
    emit("### Where each parameter comes from")
    emit()
    parameter_sources_table(fitted_dir, [n for n in ranked[:1] + [MEASURED_FIRST] if n], emit)
    emit("### Sets fitted to impedance and ramps together")
    emit()
    joint_fit_table(results_dir, fitted_dir, emit)
    emit("### Impedance of every fitted set")
    emit()
    impedance_table(results_dir, ranked, emit)
    for bootstrap in sorted((results_dir / "uncertainty").glob("bootstrap_*.json")):
        name = bootstrap.stem.removeprefix("bootstrap_")
        if name in MODELS and (results_dir / "loso" / f"{name}_fit-3mm_s.yaml").exists():
            emit(f"### The bootstrap of {name} against its single-session fits")
            emit()
            bootstrap_session_table(bootstrap, results_dir / "loso", name, emit)
    emit("### What the recordings show of themselves")
    emit()
    reproducibility(data_dir, emit)


def bootstrap_session_table(bootstrap: Path, loso_dir: Path, name: str, emit: Callable[..., None]) -> None:
    """Each fitted parameter's both-session point and bootstrap interval beside the values
    the same model takes fitted to one session alone (the leave-one-speed-out fits): the
    bootstrap resamples residuals within the sessions, so a single-session value outside
    the interval is a difference between sessions larger than the recordings' noise."""
    summary = _read_json(bootstrap)["summary"]
    sessions = {label: load_parameter_set(loso_dir / f"{name}_fit-{mm}mm_s.yaml") for label, mm in
                (("3 mm/s session alone", 3), ("27 mm/s session alone", 27))}
    emit(f"| parameter | unit | both sessions | 95 % interval ({summary['replicates']} replicates) | "
         + " | ".join(sessions) + " |")
    emit("|---|---|---|---|" + "---|" * len(sessions))
    outside = total = 0
    for parameter, entry in summary["parameters"].items():
        cells = []
        for pset in sessions.values():
            value = pset.si(parameter)
            # An end reached to within the fit's floating-point precision (a value on a
            # bound, the replicates' percentile a hair inside it) counts as inside.
            out = not (entry["low"] <= value <= entry["high"] or math.isclose(value, entry["low"], rel_tol=1e-9)
                       or math.isclose(value, entry["high"], rel_tol=1e-9))
            outside += out
            total += 1
            cells.append(f"{value:.4g}{' (outside)' if out else ''}")
        emit(f"| `{parameter}` | {entry['unit']} | {entry['point']:.4g} | {entry['low']:.4g} to {entry['high']:.4g} | "
             + " | ".join(cells) + " |")
    emit()
    if "not_converged" in summary:
        missed = summary["not_converged"]
        refits = (f"{summary['replicates'] - len(missed)} of {summary['replicates']} refits converged"
                  + (f" (not: replicates {', '.join(str(i) for i in missed)})" if missed else ""))
    else:
        refits = "whether the refits converged is not recorded (an older run)"
    emit(f"- {outside} of {total} single-session values fall outside the both-session intervals; {refits}")
    emit()


def reproducibility(data_dir: Path, emit: Callable[..., None]) -> None:
    """How far the same muscle differs from itself between the two files (sessions): the
    isometric force before deactivation at the same length, 3 mm/s file minus 27 mm/s
    file, and within a file (`within_session_repeats`); and the hold-window R^2 that the
    measured record itself would score if it were off by the larger between-session
    difference, or by the mean within-session one (R^2 = 1 - offset^2 / variance of the
    hold force): how much of a hold R^2 an offset of that size costs."""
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
    within = float(np.mean([abs(d) for d in repeats]))
    emit(f"| trial | hold force s.d. [N] | hold R^2 of the record offset by {between:.2f} N (between sessions) "
          f"| offset by {within:.2f} N (within a session, the mean of its {len(repeats)} repeats) |")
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
