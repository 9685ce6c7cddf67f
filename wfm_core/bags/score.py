"""A replay's bag scored against the recordings (`wfm bag-eval`) and its forces
tabulated (`wfm bag-info --forces`), the same metrics as `wfm evaluate`
(wfm_core.evaluation). A trial is scored only when the bag holds it whole: a gap (the
muscle node restarted), damage (a corrupt chunk, a cut) in its time range, a missing
sample or a non-finite force leaves it out, with the reason."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from wfm_core.bags.layout import MARKER_TOPIC, BagError
from wfm_core.bags.reader import BagScan, _markers, before_gap, read_bag, recorded_model, series_of, within_trial

FORCE_COLUMNS = ("force", "titin_force", "ce_force")


@dataclass
class TrialCheck:
    marker: dict[str, Any]
    problems: list[str] = field(default_factory=list)

    @property
    def whole(self) -> bool:
        return not self.problems


def check_trials(found: BagScan, series: dict[str, np.ndarray], sample_rate_hz: float | None = None
                 ) -> list[TrialCheck]:
    """Each marked trial and what keeps it from being whole: a missing marker, a gap,
    damage in its time range, samples sent again, fewer samples than the replay sent
    (its end marker's `samples`, or the grid's count in an older bag), fewer than two,
    a non-finite force. A trial is whole only when all its samples are there."""
    checks = []
    for marker in _markers(found):
        check = TrialCheck(marker)
        if "start_s" not in marker or "end_s" not in marker:
            check.problems.append("its start or end marker is missing (the replay stopped, or the bag is "
                                  "damaged there)")
            checks.append(check)
            continue
        start, end = marker["start_s"], marker["end_s"]
        for gap in marker.get("gaps_s", []):
            check.problems.append(f"gap at {gap:.3f} s (muscle node restarted)")
        for damage in found.damage:
            if damage.overlaps(start, end):
                check.problems.append(f"damaged bag: {damage}")
        inside = within_trial(series["time"], marker)
        resent = int(within_trial(series.get("resent_time", np.empty(0)), marker).sum())
        if resent:
            check.problems.append(f"{resent} sample(s) recorded again after a restart (the first record of each "
                                  "kept, the repeats left out)")
        expected = marker.get("samples")
        if not isinstance(expected, int) or isinstance(expected, bool) or expected < 1:
            expected = None  # a marker of an older replay: the samples' grid says how many
            if sample_rate_hz and _on_a_grid(series["time"][inside], sample_rate_hz):
                expected = int(round((end - start) * sample_rate_hz)) + 1
        if expected is not None and inside.sum() != expected:
            check.problems.append(f"{int(inside.sum())} of {expected} samples recorded")
        elif inside.sum() < 2:
            check.problems.append(f"{int(inside.sum())} sample(s) recorded")
        for column in FORCE_COLUMNS:
            bad = inside & ~np.isfinite(series[column])
            if bad.any():
                check.problems.append(f"non-finite {column} from {series['time'][bad][0]:.3f} s "
                                      f"({int(bad.sum())} samples)")
        checks.append(check)
    return checks


def _on_a_grid(time: np.ndarray, rate_hz: float) -> bool:
    """Whether most sample intervals are exactly 1/rate (a replay), not a real-time
    node's timer ticks, whose intervals scatter."""
    steps = np.diff(time)
    return steps.size > 0 and float(np.median(np.abs(steps - 1.0 / rate_hz))) < 1e-6


def _sample_rate(series: dict[str, np.ndarray]) -> float | None:
    steps = np.diff(series["time"])
    steps = steps[steps > 0]
    return float(round(1.0 / np.median(steps))) if steps.size else None


def score_bag(bag: str | Path, data: list[str], topic: str = "/states", muscle: int = 0,
              stim_on: float | None = None, stim_off: float | None = None):
    """(result as `evaluate` gives it plus "bag" and "not_scored", experiments, runs)."""
    from wfm_core.driver import TrialRun
    from wfm_core.evaluation import evaluate, load_experiments

    found = read_bag(bag, require_whole=True)
    if not any(c.topic == MARKER_TOPIC for c in found.scan.channels.values()):
        raise BagError(f"{bag}: no trials marked on {MARKER_TOPIC}")
    series = series_of(found, topic, muscle)
    checks = {c.marker["trial"]: c for c in check_trials(found, series, _sample_rate(series))}
    if not checks:
        raise BagError(f"{bag}: no complete trials marked on {MARKER_TOPIC}")
    experiments, runs, not_scored = [], [], []
    for exp in load_experiments(data, stim_on, stim_off):
        check = checks.get(exp.trial.id)
        if check is None:
            if found.damage:  # perhaps in the bag, but not in what could be read of it
                not_scored.append({"trial": exp.trial.id, "reasons": [
                    "not in the readable part of the bag: " + "; ".join(str(d) for d in found.damage)]})
            continue
        if not check.whole:
            not_scored.append({"trial": exp.trial.id, "reasons": check.problems})
            continue
        marker = check.marker
        inside = within_trial(series["time"], marker)
        t = series["time"][inside] - marker["start_s"]
        cols = {k: v[inside] for k, v in series.items() if k != "resent_time"}
        outputs = {"total_force": cols["force"], "titin_force": cols["titin_force"], "ce_force": cols["ce_force"]}
        runs.append(TrialRun(exp.trial, t, cols["activation"], cols["length"], np.gradient(cols["length"], t),
                             outputs, np.empty((t.size, 0))))
        experiments.append(exp)
    if not experiments:
        why = "; ".join(f"{n['trial']}: {', '.join(n['reasons'])}" for n in not_scored)
        if not why:
            why = f"none of its trials ({', '.join(checks)}) is in the data files"
        raise BagError(f"{bag}: no trial to score ({why})")
    result = evaluate(recorded_model(bag) or "unknown model", experiments, runs)
    result["bag"] = str(bag)
    result["not_scored"] = not_scored
    return result, experiments, runs


def forces_table(bag: str | Path, topic: str = "/states", muscle: int = 0) -> list[dict[str, Any]]:
    """Per marked trial: speed, the force at its start and end, the peaks of total and
    titin force, over the samples before any gap, and what is wrong with it."""
    found = read_bag(bag, require_whole=True)
    series = series_of(found, topic, muscle)
    rows = []
    for check in check_trials(found, series, _sample_rate(series)):
        marker = check.marker
        if "start_s" not in marker or "end_s" not in marker:
            rows.append({"trial": marker["trial"], "speed_mm_s": marker.get("speed_mm_s", float("nan")),
                         "start_N": None, "peak_N": None, "end_N": None, "peak_titin_N": None,
                         "problems": check.problems})
            continue
        usable = before_gap(series["time"], marker) & np.isfinite(series["force"])
        force, titin = series["force"][usable], series["titin_force"][usable]
        rows.append({"trial": marker["trial"], "speed_mm_s": marker.get("speed_mm_s", float("nan")),
                     "start_N": force[0] if force.size else None, "peak_N": force.max() if force.size else None,
                     "end_N": force[-1] if force.size else None,
                     "peak_titin_N": titin.max() if titin.size else None, "problems": check.problems})
    return rows


def trial_report(bag: str | Path, topic: str = "/states") -> tuple[list[str], list[tuple[str, list[str]]]]:
    """(trials recorded whole, [(trial, problems)] of the others) of a bag, whole or
    not (a recorder that stopped on a full disk leaves no metadata)."""
    found = read_bag(bag)
    try:
        series = series_of(found, topic)
    except BagError:
        series = {"time": np.empty(0), **{c: np.empty(0) for c in FORCE_COLUMNS}}
    whole, incomplete = [], []
    for check in check_trials(found, series, _sample_rate(series) if series["time"].size > 1 else None):
        if check.whole:
            whole.append(check.marker["trial"])
        else:
            incomplete.append((check.marker["trial"], check.problems))
    return whole, incomplete
