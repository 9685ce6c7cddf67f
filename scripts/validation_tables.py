"""Print the validation tables of docs/validation.md from what scripts/validate.sh wrote
(docs/validation/in-sample_*.json and docs/validation/loso/*_on-*.json, each the JSON
of `wfm evaluate --json`), and the reproducibility of the recordings themselves, which
bounds what any model can score in the hold window.
Run: .venv/bin/python scripts/validation_tables.py"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from wfm_core.evaluation import load_experiments, partner  # noqa: E402
from wfm_core.metrics import (  # noqa: E402
    force_before_deactivation,
    in_window,
    mean_force_from,
    r_squared,
    trial_windows,
)

OUT = ROOT / "docs" / "validation"
DATA = ROOT / "data" / "herzog_leonard_2002"
MODELS = ["wfm-exp_parallel", "wfm-exp_parallel_damper", "wfm-linear_parallel", "wfm-linear_parallel_no-titin",
          "wfm-exp_literal", "series-titin", "hill"]
WINDOWS = ("r2_stretch", "r2_hold", "r2_stimulated")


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


def _runs(name: str, patterns: dict[str, str] = LOSO, in_sample: bool = True) -> dict[str, dict]:
    runs = {"in-sample (both speeds)": _load(OUT / f"in-sample_{name}.json")} if in_sample else {}
    runs.update({label: _load(OUT / "loso" / pattern.format(name=name)) for label, pattern in patterns.items()})
    return {label: r for label, r in runs.items() if r is not None}


def session_table() -> None:
    """Per held-out direction: the held-out score as fitted, with the strength calibrated
    to the scored session, and the same fit on its own session (what one parameter set
    reaches on the session it was fitted to)."""
    print("| model | fit / score | stimulated: held out | calibrated | fit's own session | "
          "hold: held out | calibrated | fit's own session |")
    print("|---|---|---|---|---|---|---|---|")
    for name in MODELS:
        runs = [_runs(name, patterns, in_sample=False) for patterns in (LOSO, CALIBRATED, SAME_SESSION)]
        for label in LOSO:
            if not all(label in r for r in runs):
                continue
            cells = [_f(r[label]["mean"][key]) for key in ("r2_stimulated", "r2_hold") for r in runs]
            print(f"| {name} | {label} | " + " | ".join(cells) + " |")
    print()


def main() -> int:
    results = {name: _runs(name) for name in MODELS}
    if not any(results.values()):
        print("no results in docs/validation: run scripts/validate.sh", file=sys.stderr)
        return 1
    print("| model | fit / score | mean R^2 stretch | mean R^2 hold | mean R^2 stimulated |")
    print("|---|---|---|---|---|")
    for name, runs in results.items():
        for label, result in runs.items():
            m = result["mean"]
            print(f"| {name} | {label} | {_f(m['r2_stretch'])} | {_f(m['r2_hold'])} | {_f(m['r2_stimulated'])} |")
    # Force enhancement, in-sample: one row per active stretch, one column per model.
    names = [n for n in MODELS if "in-sample (both speeds)" in results[n]]
    rows = {n: {t["trial"]: t for t in results[n]["in-sample (both speeds)"]["trials"]} for n in names}
    first = rows[names[0]]
    stretches = [k for k, t in first.items() if t["fe_measured_N"] is not None]
    for key, label in (("fe", "FE"), ("pfe", "PFE")):
        print()
        print(f"| trial | speed [mm/s] | {label} measured [N] | " + " | ".join(f"{n} [N]" for n in names) + " |")
        print("|---|---|---|" + "---|" * len(names))
        for k in stretches:
            t = first[k]
            sims = " | ".join(_f(rows[n][k][f"{key}_simulated_N"], ".2f") for n in names)
            print(f"| {k} | {t['speed_mm_s']:.1f} | {_f(t[f'{key}_measured_N'], '.2f')} | {sims} |")
    # Force enhancement on the held-out speed: the target is within 2 N of measured.
    print()
    print("| model | fit / score | max abs FE error [N] | mean abs FE error [N] |")
    print("|---|---|---|---|")
    for name, runs in results.items():
        for label, result in runs.items():
            if label not in LOSO:
                continue
            errors = [abs(t["fe_simulated_N"] - t["fe_measured_N"]) for t in result["trials"]
                      if t["fe_measured_N"] is not None and t["fe_simulated_N"] is not None]
            if errors:
                print(f"| {name} | {label} | {max(errors):.2f} | {sum(errors) / len(errors):.2f} |")
    print()
    session_table()
    reproducibility()
    return 0


def reproducibility() -> None:
    """How far the same muscle differs from itself between the two files (sessions): the
    isometric force before deactivation at the same length, 3 mm/s file minus 27 mm/s
    file; and the hold-window R^2 that the measured record itself would score if it were
    off by that much (R^2 = 1 - offset^2 / variance of the hold force)."""
    files = sorted(DATA.glob("dataHerzogLeonard2002Figure7*.csv"))
    if len(files) < 2:
        print(f"(reproducibility: no Herzog & Leonard files in {DATA})")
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
    print("| isometric at [mm] | " + " | ".join(f"{Path(f).stem[-2:]} [N]" for f in files[:2]) + " | difference [N] |")
    print("|---|---|---|---|")
    for mm, d in offsets.items():
        print(f"| {mm} | {slow[mm]:.2f} | {fast[mm]:.2f} | {d:+.2f} |")
    print()
    repeats = within_session_repeats(experiments)
    between = max(abs(d) for d in offsets.values())
    within = max(abs(d) for d in repeats)
    print(f"| trial | hold force s.d. [N] | hold R^2 of the record offset by {between:.2f} N (between sessions) "
          f"| offset by {within:.2f} N (within a session) |")
    print("|---|---|---|---|")
    scores = []
    for e in experiments:
        window = trial_windows(e.trial)["hold"]
        if window is None:
            continue
        t = e.measured.time - e.measured.time[0]
        hold = e.measured.force[in_window(t, window)]
        scores.append((r_squared(hold, hold + between), r_squared(hold, hold + within)))
        print(f"| {e.trial.id} | {np.std(hold):.2f} | {scores[-1][0]:.2f} | {scores[-1][1]:.2f} |")
    mean = np.mean(scores, axis=0)
    print(f"| mean | | {mean[0]:.2f} | {mean[1]:.2f} |")
    print()
    what_the_stretches_show(experiments)


REPEAT_SPAN_S = 0.2  # the span before a ramp over which a repeat's isometric force is compared [s]


def within_session_repeats(experiments) -> list[float]:
    """The same condition twice in one file: an active stretch, before its ramp, is an
    isometric contraction at its start length; where the file holds an isometric trial at
    that length, compare the two over the REPEAT_SPAN_S before the ramp, at the same time
    after stimulation onset. Prints the table; returns the differences [N]."""
    print("| file | stretch trial | isometric trial | length [mm] | time after stimulation onset [s] | "
          "stretch trial [N] | isometric trial [N] | difference [N] |")
    print("|---|---|---|---|---|---|---|---|")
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
        print(f"| {Path(e.file).stem[-2:]} | {e.trial.id} | {iso.trial.id} | {length_mm:.1f} | "
              f"{after_onset:.2f} | {forces[0]:.2f} | {forces[1]:.2f} | {differences[-1]:+.2f} |")
    print()
    return differences


RELAXATION_READ_S = 5.0  # how long after a passive ramp its relaxed force is read [s]


def what_the_stretches_show(experiments) -> None:
    """Two facts the model choices rest on, from the records alone: how much force a
    passive stretch loses while held (the force just after the ramp, 0.1 s mean, against
    RELAXATION_READ_S later), and how much an active stretch's force at its end exceeds
    the isometric force at the final length, per speed."""
    print(f"| passive trial | speed [mm/s] | force after the ramp [N] | {RELAXATION_READ_S:g} s later [N] | lost |")
    print("|---|---|---|---|---|")
    for e in experiments:
        if e.trial.kind != "passive_stretch":
            continue
        t = e.measured.time - e.measured.time[0]
        end = e.trial.ramp_intervals()[-1][1]
        peak, later = mean_force_from(t, e.measured.force, end), mean_force_from(t, e.measured.force,
                                                                                  end + RELAXATION_READ_S)
        print(f"| {e.trial.id} | {e.trial.stretch_speed * 1e3:.1f} | {peak:.2f} | {later:.2f} | "
              f"{1 - later / peak:.0%} |")
    print()
    print("| active stretch | speed [mm/s] | stretch [mm] | force at the ramp's end minus isometric [N] |")
    print("|---|---|---|---|")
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
        print(f"| {e.trial.id} | {e.trial.stretch_speed * 1e3:.1f} | {stretch_mm:.1f} | {at_end:.2f} |")


if __name__ == "__main__":
    sys.exit(main())
