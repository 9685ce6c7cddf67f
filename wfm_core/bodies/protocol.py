"""What a run of a body does, as data: the muscles' commanded activations, external
loads on joints, and the posture it starts from.

A body protocol file (YAML, `config/bodies/*.yaml`)::

    name: elbow_eccentric
    description: ...
    model: myoelbow                          # optional: a MyoSuite name or an MJCF path
    driven_muscles: [BIClong, BICshort, BRA] # optional: the actuators our muscles drive
                                             # (default all; the others stay MuJoCo's)
    duration: {value: 3.0, unit: s}
    keyframe: stand                          # optional: start from this MJCF keyframe
    initial_positions:                       # one-dof joints; others as in the MJCF
                                             # (or the keyframe)
      r_elbow_flex: {value: 80, unit: deg}
    activation:                              # piecewise linear in time, held after
      time: {values: [0.0, 0.3, 3.0], unit: s}
      muscles:                               # MuJoCo actuator names; others 0
        BIClong: [0.0, 0.4, 0.4]
    joint_loads:                             # external torques (hinge) or forces (slide)
      time: {values: [0.0, 1.0, 1.05, 3.0], unit: s}
      unit: N*m                              # N for slide joints
      joints:
        r_elbow_flex: [0.0, 0.0, -6.0, -6.0]

or a CSV of activations alone: a `time_s` column and one column per muscle, named as
its actuator, `#` lines being comments; the run lasts until the last time.
"""

from __future__ import annotations

import csv
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from wfm_core.protocols import MAX_TRIAL_DURATION_S, ProtocolFileError, _Reader
from wfm_core.safe_io import MAX_RECORDING_BYTES, InputFileError, describe, load_yaml, read_text, shown
from wfm_core.units import UNITS, UnitError, to_si

# A load of more than a mega-newton (metre) on a human joint is a typo.
MAX_JOINT_LOAD = 1e6
MAX_NAME_CHARS = 200  # a keyframe's name
MAX_KNOTS = 1_000_000
LOAD_UNITS = {"N*m": ("torque", 1.0), "N": ("force", 1.0)}


@dataclass(frozen=True)
class Schedule:
    """Values per name, piecewise linear between knots in time [s], held outside them."""

    time: np.ndarray
    values: Mapping[str, np.ndarray]

    def at(self, t: float, names: Sequence[str]) -> np.ndarray:
        """The value of each of `names` at time t (0 for a name the schedule leaves out)."""
        return np.array([float(np.interp(t, self.time, self.values[n])) if n in self.values else 0.0
                         for n in names])

    def table(self, t: float) -> dict[str, float]:
        return {n: float(np.interp(t, self.time, v)) for n, v in self.values.items()}

    def sampler(self, names: Sequence[str]) -> Callable[[float], np.ndarray]:
        """`at` for fixed `names`, at a few microseconds a call however many there are
        (a body run samples it at every step)."""
        table = np.array([self.values[n] if n in self.values else np.zeros(self.time.size) for n in names]).T
        time = self.time
        last = time.size - 1

        def at(t: float) -> np.ndarray:
            if t <= time[0]:
                return table[0].copy()
            if t >= time[last]:
                return table[last].copy()
            i = int(np.searchsorted(time, t, side="right")) - 1
            w = (t - time[i]) / (time[i + 1] - time[i])
            return table[i] + w * (table[i + 1] - table[i])

        return at


EMPTY = Schedule(np.array([0.0]), {})


@dataclass(frozen=True)
class BodyProtocol:
    name: str
    description: str
    duration: float  # s
    activation: Schedule  # commanded activation, 1
    joint_loads: Schedule = EMPTY  # N*m (hinge) or N (slide)
    load_unit: str = "N*m"
    initial_positions: Mapping[str, tuple[float, str]] = field(default_factory=dict)  # SI value, quantity
    model: str | None = None
    driven_muscles: tuple[str, ...] | None = None
    source: str = ""
    keyframe: str | None = None  # the MJCF keyframe the run starts from (None: the model's reference posture)

    def check_names(self, muscles: Sequence[str], joints: Sequence[str], hinge: Mapping[str, bool]) -> None:
        """Refuse a protocol that names a muscle or joint the body does not have, or gives
        a joint a quantity its type does not take."""
        where = self.source or self.name
        for name in self.activation.values:
            if name not in muscles:
                raise ProtocolFileError(f"{where}: activation.muscles.{shown(name, quote=False)}: the body has no "
                                        f"muscle of that name (it has {', '.join(muscles[:8])}"
                                        f"{', ...' if len(muscles) > 8 else ''})")
        for section, names in (("initial_positions", self.initial_positions), ("joint_loads.joints",
                                                                                self.joint_loads.values)):
            for name in names:
                if name not in joints:
                    raise ProtocolFileError(f"{where}: {section}.{shown(name, quote=False)}: the body has no hinge "
                                            "or slide joint of that name")
        for name, (_, quantity) in self.initial_positions.items():
            if (quantity == "angle") != hinge[name]:
                raise ProtocolFileError(f"{where}: initial_positions.{name}: a {'hinge' if hinge[name] else 'slide'} "
                                        f"joint takes {'an angle' if hinge[name] else 'a length'}")
        for name in self.joint_loads.values:
            if (self.load_unit == "N*m") != hinge[name]:
                raise ProtocolFileError(f"{where}: joint_loads.joints.{name}: a {'hinge' if hinge[name] else 'slide'}"
                                        f" joint takes a load in {'N*m' if hinge[name] else 'N'}")


def load_body_protocol(path: str | Path) -> BodyProtocol:
    """A body protocol from YAML, or activations alone from CSV (module docstring)."""
    where = str(path)
    try:
        if Path(path).suffix.lower() == ".csv":
            return _from_csv(read_text(path, MAX_RECORDING_BYTES), where)
        doc = load_yaml(path)
    except InputFileError as exc:
        raise ProtocolFileError(str(exc)) from None
    return body_protocol_from_document(doc, where)


def _from_csv(text: str, where: str) -> BodyProtocol:
    # (line number in the file, fields) of every line that is neither blank nor a comment
    lines = [(number, [cell.strip() for cell in fields])
             for number, fields in enumerate(csv.reader(text.splitlines()), start=1)
             if fields and any(c.strip() for c in fields) and not fields[0].lstrip().startswith("#")]
    if len(lines) < 2:
        raise ProtocolFileError(f"{where}: expected a header (time_s, then muscle names) and at least one row")
    at, header = lines[0]
    if header[0] != "time_s" or len(header) < 2:
        raise ProtocolFileError(f"{where}: line {at}: the first column must be time_s, then one column per muscle")
    if len(set(header)) != len(header):
        raise ProtocolFileError(f"{where}: line {at}: a column is named twice")
    if len(lines) - 1 > MAX_KNOTS:
        raise ProtocolFileError(f"{where}: more than {MAX_KNOTS} rows")
    rows = []
    for number, cells in lines[1:]:
        if len(cells) != len(header):
            raise ProtocolFileError(f"{where}: line {number}: {len(cells)} fields, the header has {len(header)}")
        try:
            rows.append([float(c) for c in cells])
        except ValueError:
            raise ProtocolFileError(f"{where}: line {number}: a field that is not a number") from None
    table = np.array(rows)
    time = table[:, 0]
    _check_times(time, f"{where}: time_s", ProtocolFileError)
    muscles = {}
    for k, name in enumerate(header[1:], start=1):
        muscles[name] = _activations(table[:, k], f"{where}: column {shown(name)}")
    return BodyProtocol(name=Path(where).stem, description=f"activations from {where}",
                        duration=max(float(time[-1]), 0.0), activation=Schedule(time, muscles), source=where)


def _check_times(time: np.ndarray, loc: str, error: type[Exception]) -> None:
    if time.size < 1 or not np.all(np.isfinite(time)):
        raise error(f"{loc}: expected finite times [s]")
    if np.any(time < 0.0) or np.any(time > MAX_TRIAL_DURATION_S):
        raise error(f"{loc}: times must lie in [0, {MAX_TRIAL_DURATION_S:g}] s")
    if np.any(np.diff(time) <= 0.0):
        raise error(f"{loc}: times must increase strictly")


def _activations(values: np.ndarray, loc: str) -> np.ndarray:
    if not (np.all(np.isfinite(values)) and np.all((values >= 0.0) & (values <= 1.0))):
        raise ProtocolFileError(f"{loc}: activations must be numbers in [0, 1]")
    return values


def body_protocol_from_document(doc: Any, where: str) -> BodyProtocol:
    r = _Reader(where)
    top = {"name", "description", "model", "driven_muscles", "duration", "keyframe", "initial_positions",
           "activation", "joint_loads"}
    doc = r.mapping(doc, "", top, {"name", "duration", "activation"})
    if not isinstance(doc["name"], str):
        raise r.fail("name", f"expected a string, got {describe(doc['name'])}")
    model = doc.get("model")
    if model is not None and not isinstance(model, str):
        raise r.fail("model", f"expected a MyoSuite model name or an MJCF path, got {describe(model)}")
    if isinstance(model, str) and model.lower().endswith(".xml") and not Path(model).is_absolute():
        model = str(Path(where).parent / model)  # a path is relative to the protocol file
    driven = doc.get("driven_muscles")
    if driven is not None and not (isinstance(driven, list) and driven and all(isinstance(n, str) for n in driven)):
        raise r.fail("driven_muscles", "expected a list of actuator names")
    duration = r.quantity(doc["duration"], "duration", "time", positive=True, at_most=MAX_TRIAL_DURATION_S)
    keyframe = doc.get("keyframe")
    if keyframe is not None and not (isinstance(keyframe, str) and 0 < len(keyframe) <= MAX_NAME_CHARS):
        raise r.fail("keyframe", f"expected the name of one of the model's keyframes, got {describe(keyframe)}")
    positions: dict[str, tuple[float, str]] = {}
    initial = doc.get("initial_positions") or {}
    if not isinstance(initial, dict):
        raise r.fail("initial_positions", "expected a mapping of joint names to {value, unit}")
    for name, entry in initial.items():
        loc = f"initial_positions.{shown(name, quote=False)}"
        if not isinstance(name, str):
            raise r.fail(loc, "expected a joint name")
        unit = entry.get("unit") if isinstance(entry, dict) else None
        quantity = "angle" if unit in UNITS["angle"] else "length"
        positions[name] = (r.quantity(entry, loc, quantity, at_most=1e3), quantity)
    activation = _schedule(r, doc["activation"], "activation", "muscles")
    for name, values in activation.values.items():
        _activations(values, f"{where}: activation.muscles.{name}")
    loads, unit = EMPTY, "N*m"
    if doc.get("joint_loads") is not None:
        section = r.mapping(doc["joint_loads"], "joint_loads", {"time", "unit", "joints"}, {"time", "unit", "joints"})
        unit = section["unit"]
        if unit not in LOAD_UNITS:
            raise r.fail("joint_loads.unit", f"{shown(unit)}: use 'N*m' (hinge joints) or 'N' (slide joints)")
        loads = _schedule(r, section, "joint_loads", "joints")
        for name, values in loads.values.items():
            if not np.all(np.abs(values) <= MAX_JOINT_LOAD):
                raise r.fail(f"joint_loads.joints.{name}", f"loads must be at most {MAX_JOINT_LOAD:g} {unit} in size")
    description = doc.get("description", "")
    return BodyProtocol(name=doc["name"], description=str(description), duration=duration, activation=activation,
                        joint_loads=loads, load_unit=unit, initial_positions=positions, model=model,
                        driven_muscles=tuple(driven) if driven else None, source=where, keyframe=keyframe)


def _schedule(r: _Reader, doc: Any, loc: str, names_key: str) -> Schedule:
    allowed = {"time", names_key} | ({"unit"} if loc == "joint_loads" else set())
    doc = r.mapping(doc, loc, allowed, {"time", names_key})
    times = r.mapping(doc["time"], f"{loc}.time", {"values", "unit"}, {"values", "unit"})
    raw = times["values"]
    if not isinstance(raw, list) or not raw or len(raw) > MAX_KNOTS:
        raise r.fail(f"{loc}.time.values", f"expected a list of 1 to {MAX_KNOTS} times")
    if not isinstance(times["unit"], str):
        raise r.fail(f"{loc}.time.unit", f"expected a unit string, got {describe(times['unit'])}")
    try:
        time = np.array([to_si(_number(r, x, f"{loc}.time.values"), times["unit"], "time") for x in raw])
    except UnitError as exc:
        raise r.fail(f"{loc}.time.unit", str(exc)) from None
    _check_times(time, f"{r.where}: {loc}.time.values", ProtocolFileError)
    named = doc[names_key]
    if not isinstance(named, dict) or not named:
        raise r.fail(f"{loc}.{names_key}", "expected a mapping of names to lists of values, one per time")
    values = {}
    for name, series in named.items():
        where = f"{loc}.{names_key}.{shown(name, quote=False)}"
        if not isinstance(name, str):
            raise r.fail(where, "expected a name")
        if not isinstance(series, list) or len(series) != time.size:
            raise r.fail(where, f"expected a list of {time.size} values, one per time")
        values[name] = np.array([_number(r, x, where) for x in series])
    return Schedule(time, values)


def _number(r: _Reader, x: Any, loc: str) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise r.fail(loc, f"expected a number, got {describe(x)}")
    try:
        value = float(x)
    except OverflowError:
        value = math.inf
    if not math.isfinite(value):
        raise r.fail(loc, "expected a finite number")
    return value
