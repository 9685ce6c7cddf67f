"""Experiment protocols as data: trials of stimulation windows and isovelocity ramps.

A protocol file (YAML, `config/protocols/*.yaml`)::

    name: herzog_leonard_2002_fig7
    description: ...
    source: ...
    sample_rate: {value: 1000, unit: Hz}          # replay rate of the ROS protocol node
    rest_between_trials: {value: 2.0, unit: s}
    trials:
      - id: 7A/50
        kind: active_stretch       # isometric | active_stretch | passive_stretch | active_/passive_shortening
        duration: {value: 15.0, unit: s}
        start_length_change: {value: 0.0, unit: mm}
        stimulation: {start: {value: 0.95, unit: s}, end: {value: 9.9, unit: s}, activation: 1.0}
        ramps:
          - {start: {value: 2.2, unit: s}, velocity: {value: 3.0, unit: mm/s},
             end_length_change: {value: 9.0, unit: mm}}

Lengths are changes relative to the parameter set's `reference_length`, so one protocol
runs on any muscle. A trial's kind must agree with what it contains (an isometric trial
has no ramp, a passive one no stimulation, a stretch ramps up, a shortening ramps down).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from wfm_core.safe_io import InputFileError, describe, load_yaml, shown
from wfm_core.units import UnitError, to_si

TRIAL_KINDS = ("isometric", "active_stretch", "passive_stretch", "active_shortening", "passive_shortening")
# Physical sense, checked at load: a trial of at most a day, a length change of at most
# 1 m either way, a replay rate of at most 1 MHz. (What a model accepts is checked when
# it runs: wfm_core.driver.)
MAX_TRIAL_DURATION_S = 86400.0
MAX_LENGTH_CHANGE_M = 1.0
MAX_SAMPLE_RATE_HZ = 1e6


class ProtocolFileError(ValueError):
    """A protocol file that cannot be used; the message names the file and the field."""


@dataclass(frozen=True)
class Stimulation:
    on: float  # s
    off: float  # s
    activation: float  # commanded activation while on, dimensionless in (0, 1]


@dataclass(frozen=True)
class Ramp:
    start: float  # s
    velocity: float  # m/s, lengthening positive
    end_length_change: float  # m

    def duration_from(self, length_change: float) -> float:
        return (self.end_length_change - length_change) / self.velocity


@dataclass(frozen=True)
class Trial:
    id: str
    kind: str
    duration: float  # s
    start_length_change: float  # m
    stimulation: Stimulation | None
    ramps: tuple[Ramp, ...]

    def activation(self, t: np.ndarray) -> np.ndarray:
        """Commanded activation [1] at times t [s] (a step on [on, off))."""
        t = np.asarray(t, dtype=float)
        if self.stimulation is None:
            return np.zeros_like(t)
        s = self.stimulation
        return np.where((t >= s.on) & (t < s.off), s.activation, 0.0)

    def ramp_intervals(self) -> list[tuple[float, float]]:
        """(start, end) [s] of every ramp, in order."""
        intervals, level = [], self.start_length_change
        for ramp in self.ramps:
            intervals.append((ramp.start, ramp.start + ramp.duration_from(level)))
            level = ramp.end_length_change
        return intervals

    @property
    def final_length_change(self) -> float:
        """Length change [m] after the last ramp (the start level if there is none)."""
        return self.ramps[-1].end_length_change if self.ramps else self.start_length_change

    def _knots(self) -> tuple[np.ndarray, np.ndarray]:
        times, values = [0.0], [self.start_length_change]
        level = self.start_length_change
        for ramp, (start, end) in zip(self.ramps, self.ramp_intervals()):
            times += [start, end]
            values += [level, ramp.end_length_change]
            level = ramp.end_length_change
        times.append(max(self.duration, times[-1]))
        values.append(level)
        return np.array(times), np.array(values)

    def length_change(self, t: np.ndarray) -> np.ndarray:
        """Length change [m] relative to the reference length at times t [s]."""
        times, values = self._knots()
        return np.interp(np.asarray(t, dtype=float), times, values)

    def velocity(self, t: np.ndarray) -> np.ndarray:
        """Lengthening velocity [m/s] at times t [s] (0 outside ramps)."""
        t = np.asarray(t, dtype=float)
        v = np.zeros_like(t)
        for ramp, (start, end) in zip(self.ramps, self.ramp_intervals()):
            v = np.where((t >= start) & (t < end), ramp.velocity, v)
        return v

    @property
    def stretch_speed(self) -> float:
        """Speed [m/s] of the first ramp, 0 for an isometric trial."""
        return abs(self.ramps[0].velocity) if self.ramps else 0.0


@dataclass(frozen=True)
class Protocol:
    name: str
    description: str
    source: str
    source_path: str
    sample_rate: float  # Hz
    rest_between_trials: float  # s
    trials: tuple[Trial, ...]

    def trial(self, trial_id: str) -> Trial:
        for t in self.trials:
            if t.id == trial_id:
                return t
        raise KeyError(f"{self.source_path}: no trial {trial_id!r}")


def load_protocol(path: str | Path) -> Protocol:
    """Load and validate a protocol file; every problem names the file and the field."""
    try:
        doc = load_yaml(path)
    except InputFileError as exc:
        raise ProtocolFileError(str(exc)) from None
    return protocol_from_document(doc, str(path))


def protocol_from_document(doc: Any, where: str) -> Protocol:
    r = _Reader(where)
    if not isinstance(doc, dict) or not {"name", "sample_rate", "trials"} & set(doc):
        raise ProtocolFileError(f"{where}: not a protocol (expected a mapping with 'name', 'sample_rate', "
                                "'rest_between_trials' and 'trials')")
    doc = r.mapping(doc, "", {"name", "description", "source", "sample_rate", "rest_between_trials", "trials"},
                    required={"name", "sample_rate", "rest_between_trials", "trials"})
    sample_rate = r.quantity(doc["sample_rate"], "sample_rate", "frequency", positive=True,
                             at_most=MAX_SAMPLE_RATE_HZ)
    rest = r.quantity(doc["rest_between_trials"], "rest_between_trials", "time", nonnegative=True,
                      at_most=MAX_TRIAL_DURATION_S)
    for key in ("name", "description", "source"):
        if key in doc and not isinstance(doc[key], str):
            raise ProtocolFileError(f"{where}: {key}: expected a string, got {describe(doc[key])}")
    trials_doc = doc["trials"]
    if not isinstance(trials_doc, list) or not trials_doc:
        raise ProtocolFileError(f"{where}: trials: expected a non-empty list")
    trials = tuple(r.trial(t, f"trials[{i}]") for i, t in enumerate(trials_doc))
    ids = [t.id for t in trials]
    dupes = sorted({i for i in ids if ids.count(i) > 1})
    if dupes:
        raise ProtocolFileError(f"{where}: trials: duplicate id {shown(dupes[0])}")
    return Protocol(str(doc["name"]), str(doc.get("description", "")), str(doc.get("source", "")),
                    where, sample_rate, rest, trials)


class _Reader:
    def __init__(self, where: str):
        self.where = where

    def fail(self, loc: str, msg: str) -> ProtocolFileError:
        return ProtocolFileError(f"{self.where}: {loc}: {msg}")

    def mapping(self, doc: Any, loc: str, allowed: set[str], required: set[str]) -> dict:
        if not isinstance(doc, dict):
            raise self.fail(loc or "document", "expected a mapping")
        for key in doc:
            if isinstance(key, bool):
                raise self.fail(f"{loc}.{key}" if loc else str(key),
                                "a key read as a boolean (YAML 1.1 reads bare on/off/yes/no so); quote it")
            if key not in allowed:
                raise self.fail(f"{loc}.{shown(key, quote=False)}" if loc else shown(key, quote=False),
                                f"unknown field (known: {', '.join(sorted(allowed))})")
        for key in sorted(required):
            if key not in doc:
                raise self.fail(f"{loc}.{key}" if loc else key, "missing")
        return doc

    def quantity(self, doc: Any, loc: str, quantity: str, *, positive=False, nonnegative=False,
                 at_most: float | None = None) -> float:
        """The SI value of {value, unit}; `at_most` bounds its magnitude (SI)."""
        doc = self.mapping(doc, loc, {"value", "unit"}, {"value", "unit"})
        value = doc["value"]
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not _finite(value):
            raise self.fail(f"{loc}.value", f"expected a finite number, got {describe(value)}")
        if not isinstance(doc["unit"], str):
            raise self.fail(f"{loc}.unit", f"expected a unit string, got {describe(doc['unit'])}")
        try:
            si = to_si(value, doc["unit"], quantity)
        except UnitError as exc:
            raise self.fail(f"{loc}.unit", str(exc)) from None
        if positive and not si > 0:
            raise self.fail(f"{loc}.value", "must be positive")
        if nonnegative and not si >= 0:
            raise self.fail(f"{loc}.value", "must not be negative")
        if at_most is not None and not abs(si) <= at_most:
            raise self.fail(f"{loc}.value", f"its magnitude must be at most {at_most:g} (SI units)")
        return si

    def trial(self, doc: Any, loc: str) -> Trial:
        doc = self.mapping(doc, loc, {"id", "kind", "duration", "start_length_change", "stimulation", "ramps"},
                           {"id", "kind", "duration", "start_length_change", "stimulation", "ramps"})
        kind = doc["kind"]
        if not isinstance(kind, str) or kind not in TRIAL_KINDS:
            raise self.fail(f"{loc}.kind", f"{shown(kind)} is not one of {', '.join(TRIAL_KINDS)}")
        trial_id = doc["id"]
        if isinstance(trial_id, bool) or not isinstance(trial_id, (str, int)):
            raise self.fail(f"{loc}.id", f"expected a string, got {describe(trial_id)}")
        duration = self.quantity(doc["duration"], f"{loc}.duration", "time", positive=True,
                                 at_most=MAX_TRIAL_DURATION_S)
        start = self.quantity(doc["start_length_change"], f"{loc}.start_length_change", "length",
                              at_most=MAX_LENGTH_CHANGE_M)
        stim = None
        if doc["stimulation"] is not None:
            # YAML 1.1 reads bare `on`/`off` keys as booleans, hence `start`/`end`.
            s = self.mapping(doc["stimulation"], f"{loc}.stimulation", {"start", "end", "activation"},
                             {"start", "end", "activation"})
            on = self.quantity(s["start"], f"{loc}.stimulation.start", "time", nonnegative=True)
            off = self.quantity(s["end"], f"{loc}.stimulation.end", "time", nonnegative=True)
            act = s["activation"]
            if isinstance(act, bool) or not isinstance(act, (int, float)) or not _finite(act) or not 0.0 < act <= 1.0:
                raise self.fail(f"{loc}.stimulation.activation", "expected a number in (0, 1]")
            if not on < off <= duration:
                raise self.fail(f"{loc}.stimulation", "needs start < end <= duration")
            stim = Stimulation(on, off, float(act))
        ramps_doc = doc["ramps"]
        if not isinstance(ramps_doc, list):
            raise self.fail(f"{loc}.ramps", "expected a list (empty for none)")
        ramps = []
        level, free_from = start, 0.0
        for j, rd in enumerate(ramps_doc):
            rl = f"{loc}.ramps[{j}]"
            rd = self.mapping(rd, rl, {"start", "velocity", "end_length_change"},
                              {"start", "velocity", "end_length_change"})
            ramp = Ramp(self.quantity(rd["start"], f"{rl}.start", "time", nonnegative=True),
                        self.quantity(rd["velocity"], f"{rl}.velocity", "velocity"),
                        self.quantity(rd["end_length_change"], f"{rl}.end_length_change", "length",
                                      at_most=MAX_LENGTH_CHANGE_M))
            if ramp.velocity == 0.0 or (ramp.end_length_change - level) * ramp.velocity <= 0.0:
                raise self.fail(f"{rl}.velocity", "must be non-zero and point towards end_length_change")
            if ramp.start < free_from:
                raise self.fail(f"{rl}.start", "overlaps the previous ramp")
            free_from = ramp.start + ramp.duration_from(level)
            if free_from > duration:
                raise self.fail(f"{rl}", "ends after the trial's duration")
            level = ramp.end_length_change
            ramps.append(ramp)
        self._check_kind(loc, kind, stim, ramps)
        return Trial(str(trial_id), kind, duration, start, stim, tuple(ramps))

    def _check_kind(self, loc, kind, stim, ramps) -> None:
        if kind == "isometric" and ramps:
            raise self.fail(f"{loc}.kind", "an isometric trial has no ramps")
        if kind != "isometric" and not ramps:
            raise self.fail(f"{loc}.ramps", f"a {kind} trial needs a ramp")
        if kind.startswith("passive") and stim is not None:
            raise self.fail(f"{loc}.stimulation", "a passive trial has no stimulation")
        if kind in ("active_stretch", "active_shortening") and stim is None:
            raise self.fail(f"{loc}.stimulation", f"an {kind} trial needs a stimulation")
        if kind in ("active_stretch", "passive_stretch") and any(r.velocity < 0 for r in ramps):
            raise self.fail(f"{loc}.ramps", "a stretch ramps up (positive velocity)")
        if kind.endswith("shortening") and any(r.velocity > 0 for r in ramps):
            raise self.fail(f"{loc}.ramps", "a shortening ramps down (negative velocity)")


def _q(value: float, unit: str) -> dict:
    return {"value": float(f"{value:.10g}"), "unit": unit}


def trial_document(trial: Trial) -> dict:
    """The YAML form of a trial (mm, mm/s, s), as `load_protocol` reads it."""
    stim = None
    if trial.stimulation is not None:
        s = trial.stimulation
        stim = {"start": _q(s.on, "s"), "end": _q(s.off, "s"), "activation": s.activation}
    return {
        "id": trial.id,
        "kind": trial.kind,
        "duration": _q(trial.duration, "s"),
        "start_length_change": _q(trial.start_length_change * 1e3, "mm"),
        "stimulation": stim,
        "ramps": [
            {"start": _q(r.start, "s"), "velocity": _q(r.velocity * 1e3, "mm/s"),
             "end_length_change": _q(r.end_length_change * 1e3, "mm")}
            for r in trial.ramps
        ],
    }


def _finite(x: int | float) -> bool:
    """Whether a number from a file is finite as a float (an integer of 400 digits is not)."""
    try:
        return math.isfinite(float(x))
    except OverflowError:
        return False
