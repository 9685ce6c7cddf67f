"""Sensitivity sweep (LeMoyne et al. 2014, Fig. 3, generalised): the mean R^2 over
trials as one parameter varies with the others fixed, its optimum, and the range
beyond which the simulation becomes unreliable or unphysical, detected per value:

* unreliable: the step-doubling estimate max |F(2 dt) - F(dt)| exceeds
  UNRELIABLE_FRACTION of f_o (the fixed step no longer resolves the dynamics). For a
  first-order step this difference estimates F(dt)'s own error (F(dt) - F(dt/2) would
  estimate half of it), and the doubled step costs half a run rather than two;
* unphysical: any force is non-finite or exceeds UNPHYSICAL_MULTIPLE x f_o.

All values run in one vectorised simulation (one muscle per value and trial).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TextIO

import numpy as np

from wfm_core.driver import REALTIME_DT
from wfm_core.evaluation import Experiment
from wfm_core.fitting import BatchedSimulator, Coordinate
from wfm_core.metrics import windowed_r_squared
from wfm_core.models import make_model
from wfm_core.parameters import SCHEMA, ParameterFileError, ParameterSet
from wfm_core.progress import progress as progress_bar
from wfm_core.units import SI_UNIT, to_si

UNRELIABLE_FRACTION = 0.05
UNPHYSICAL_MULTIPLE = 10.0


@dataclass(frozen=True)
class SweepResult:
    param: str
    unit: str  # the file unit of `values`
    values: np.ndarray  # in `unit`
    mean_r2: np.ndarray  # NaN where invalid
    valid: np.ndarray  # bool
    reasons: list[str]  # "" where valid
    window: str

    @property
    def optimum(self) -> tuple[float, float] | None:
        """(value in `unit`, mean R^2) of the best valid value; None if none is valid."""
        if not self.valid.any():
            return None
        scores = np.where(self.valid, self.mean_r2, -np.inf)
        i = int(np.argmax(scores))
        return float(self.values[i]), float(self.mean_r2[i])

    @property
    def valid_range(self) -> tuple[float, float] | None:
        """The contiguous valid range around the optimum, in `unit`."""
        if not self.valid.any():
            return None
        i = int(np.argmax(np.where(self.valid, self.mean_r2, -np.inf)))
        lo = hi = i
        while lo > 0 and self.valid[lo - 1]:
            lo -= 1
        while hi < self.valid.size - 1 and self.valid[hi + 1]:
            hi += 1
        return float(self.values[lo]), float(self.values[hi])


# The values are simulated this many at a time, for a progress bar with an ETA (each
# value's muscles are independent of the others: the chunking changes no number).
PROGRESS_STEPS = 10


def sweep(kind: str, params: ParameterSet, name: str, values_in_unit: np.ndarray,
          experiments: list[Experiment], *, topology: str | None = None, window: str = "stretch",
          dt: float = REALTIME_DT, progress: TextIO | None = None) -> SweepResult:
    """Mean R^2 (in `window`: stretch, hold or stimulated) over the experiments that have
    that window, for each value of parameter `name` (given in its file unit).
    `progress`: a stream for a bar with an ETA over the values, or None."""
    known = make_model(kind, params, topology=topology).required_parameters
    if name not in known:
        what = "unknown parameter" if name not in SCHEMA else f"model {kind!r} does not use parameter"
        raise ValueError(f"--param: {what} {name!r}; known: {', '.join(sorted(known))}")
    if name not in params.parameters:
        raise ParameterFileError(f"{params.source_path}: parameters.{name}: missing")
    param = params[name]
    values_si = np.array([to_si(v, param.unit, param.quantity) for v in values_in_unit])
    spec = SCHEMA[name]
    low_ok = values_si >= spec.physical_min if spec.allow_equal_min else values_si > spec.physical_min
    if not (np.isfinite(values_si).all() and low_ok.all() and (values_si <= spec.physical_max).all()):
        raise ValueError(f"--from/--to: every value of {name} must lie in its physical range "
                         f"(> {spec.physical_min:g} {SI_UNIT[spec.quantity]})")
    # The sweep may leave the declared bounds: the point is to find where things break.
    coord = Coordinate(replace(param, lower=min(param.lower, values_si.min()), upper=max(param.upper, values_si.max())))
    sim = BatchedSimulator(kind, params, [name], experiments, topology, dt)
    sim.coords = [coord]
    x = np.array([[coord.to_unit(v)] for v in values_si])
    chunks = np.array_split(np.arange(len(x)), min(PROGRESS_STEPS, len(x)))
    parts = []
    with progress_bar(len(x), f"sweep {name}", "value", enabled=progress is not None, stream=progress) as bar:
        for rows in chunks:
            parts.append((sim.forces(x[rows]), sim.forces(x[rows], dt=2 * dt)))
            bar.update(rows.size)
    forces = np.concatenate([f for f, _ in parts])
    doubled = np.concatenate([d for _, d in parts])
    f_max = params.si("max_isometric_force")
    reasons = []
    scores = np.full(len(values_si), math.nan)
    for k in range(len(values_si)):
        if not (np.isfinite(forces[k]).all() and np.isfinite(doubled[k]).all()):
            reasons.append("non-finite force")
        elif np.abs(forces[k]).max() > UNPHYSICAL_MULTIPLE * f_max:
            reasons.append(f"force above {UNPHYSICAL_MULTIPLE:g} f_o")
        elif np.abs(doubled[k] - forces[k]).max() > UNRELIABLE_FRACTION * f_max:
            reasons.append(f"step-doubling error above {UNRELIABLE_FRACTION:.0%} of f_o")
        else:
            reasons.append("")
            r2 = []
            for exp, force in zip(experiments, sim.split(forces[k])):
                t = exp.measured.time - exp.measured.time[0]
                value = windowed_r_squared(t, exp.measured.force, force, exp.trial)[f"r2_{window}"]
                if not math.isnan(value):
                    r2.append(value)
            scores[k] = float(np.mean(r2)) if r2 else math.nan
    valid = np.array([r == "" for r in reasons])
    return SweepResult(name, param.unit, np.asarray(values_in_unit, dtype=float), scores, valid, reasons, window)


@dataclass(frozen=True)
class ProfileAnova:
    groups: list[np.ndarray]  # each profile's valid mean R^2 values
    statistic: float  # F
    pvalue: float


def load_profile(path: str | Path) -> dict:
    """A sweep profile written by `wfm sweep --json`, read through the bounded reader
    and checked field by field; an error names the file and the field, never its
    content."""
    import json

    from wfm_core.safe_io import read_text, shown

    text = read_text(path)
    try:
        doc = json.loads(text, parse_constant=lambda name: math.nan)
    except json.JSONDecodeError as exc:
        raise ValueError(f"{path}: not JSON ({exc.msg}, line {exc.lineno})") from None
    except ValueError:  # an integer literal longer than Python converts
        raise ValueError(f"{path}: not JSON that can be read (a number too long to convert)") from None
    if not isinstance(doc, dict):
        raise ValueError(f"{path}: not a sweep profile (a JSON object written by `wfm sweep --json`)")
    for key in ("model", "param"):
        if not isinstance(doc.get(key), str):
            raise ValueError(f"{path}: {key}: expected a string")
    values, r2 = doc.get("values"), doc.get("mean_r2")
    if not (isinstance(values, list) and isinstance(r2, list) and len(values) == len(r2) and values):
        raise ValueError(f"{path}: values, mean_r2: expected two lists of the same length")
    for name, items, nullable in (("values", values, False), ("mean_r2", r2, True)):
        for i, x in enumerate(items):
            if x is None and nullable:
                continue
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not _finite(x):
                raise ValueError(f"{path}: {name}[{i}]: expected a finite number{' or null' if nullable else ''}, "
                                 f"got {shown(x)}")
    doc["source_path"] = str(path)
    return doc


def _finite(x: int | float) -> bool:
    try:
        return math.isfinite(float(x))  # an integer of 400 digits has no float
    except OverflowError:
        return False


def anova_of_profiles(docs: list[dict]) -> ProfileAnova:
    """One-way ANOVA of the valid mean R^2 values of sweep profiles (`load_profile`):
    whether the models' sensitivity profiles differ (LeMoyne et al. 2014, Fig. 3)."""
    from scipy.stats import f_oneway

    if len(docs) < 2:
        raise ValueError("an ANOVA needs at least two profiles")
    groups = [np.array([x for x in d["mean_r2"] if x is not None], dtype=float) for d in docs]
    for d, g in zip(docs, groups):
        if g.size < 2:
            raise ValueError(f"{d.get('source_path', 'a profile')}: mean_r2: needs at least two valid values")
    stat = f_oneway(*groups)
    return ProfileAnova(groups, float(stat.statistic), float(stat.pvalue))
