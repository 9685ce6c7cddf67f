"""A muscle's architecture in a body: its peak isometric force, optimal fibre length,
tendon slack length and pennation, read from a MuJoCo model's muscle actuators or an
OpenSim model's muscles. These four numbers are all a parameter set needs to become
that muscle (wfm_core.bodies.scaling).

MuJoCo's muscle (engine_util_misc.c, mju_muscleGain) has no fibre or tendon of its own:
it maps the actuator length l onto a normalised length

    L = range[0] + (l - lengthrange[0]) / L0,   L0 = (lengthrange[1] - lengthrange[0]) / (range[1] - range[0])

and the velocity v onto V = v / (L0 vmax), with peak force `force` at L = 1, V = 0.
So L0 is the muscle's optimal length in metres, and the actuator length at L = 0 is its
tendon, rigid: slack length lengthrange[0] - range[0] L0. MuJoCo's muscle has no
pennation: the architecture read from it has none.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from wfm_core.safe_io import InputFileError, read_bytes, shown

# An .osim file of a whole-body model is a few MB; a generous cap still refuses anything
# that is not one before it costs memory.
MAX_OSIM_BYTES = 64 * 1024 * 1024
# OpenSim's muscle classes that carry the four architecture properties (every one of
# them derives from OpenSim::Muscle, whose properties these are).
OSIM_MUSCLE_CLASSES = ("Millard2012EquilibriumMuscle", "Millard2012AccelerationMuscle", "Thelen2003Muscle",
                       "DeGrooteFregly2016Muscle", "RigidTendonMuscle")
# The properties, and the value OpenSim gives one a file leaves out (OpenSim::Muscle's
# constructor: 1000 N, 0.1 m, 0.2 m, 0 rad).
OSIM_DEFAULTS = {"max_isometric_force": 1000.0, "optimal_fiber_length": 0.1, "tendon_slack_length": 0.2,
                 "pennation_angle_at_optimal": 0.0}


class BodyModelError(ValueError):
    """A body model (MJCF or .osim) that cannot be used; the message names the file, the
    element and the reason."""


# The strongest muscle a body may give a muscle model [N]: a hundred times a human
# quadriceps'. Beyond it a number is a typo or an attack, and its forces would reach
# MuJoCo's limit on a control (1e10), where MuJoCo discards them as unstable.
MAX_MUSCLE_FORCE_N = 1e6


@dataclass(frozen=True)
class MuscleArchitecture:
    """One muscle's architecture, SI: what a parameter set is scaled to."""

    name: str
    max_isometric_force: float  # N
    optimal_fiber_length: float  # m
    tendon_slack_length: float  # m
    pennation_angle_at_optimal: float  # rad
    source: str  # where the numbers came from (file and element)

    def __post_init__(self) -> None:
        checks = (("max_isometric_force", self.max_isometric_force, "N"),
                  ("optimal_fiber_length", self.optimal_fiber_length, "m"))
        for field_name, value, unit in checks:
            if not (math.isfinite(value) and value > 0.0):
                raise BodyModelError(f"{self.source}: {field_name} must be a positive number of {unit}, "
                                     f"got {value!r}")
        if self.max_isometric_force > MAX_MUSCLE_FORCE_N:
            raise BodyModelError(f"{self.source}: max_isometric_force {self.max_isometric_force:.3g} N is beyond "
                                 f"{MAX_MUSCLE_FORCE_N:.0e} N, no muscle's")
        if not (math.isfinite(self.tendon_slack_length) and self.tendon_slack_length >= 0.0):
            raise BodyModelError(f"{self.source}: tendon_slack_length must be a number of m >= 0, "
                                 f"got {self.tendon_slack_length!r}")
        if not (math.isfinite(self.pennation_angle_at_optimal) and 0.0 <= self.pennation_angle_at_optimal < 1.2):
            raise BodyModelError(f"{self.source}: pennation_angle_at_optimal must lie in [0, 1.2) rad, "
                                 f"got {self.pennation_angle_at_optimal!r}")


# ---- MuJoCo ---------------------------------------------------------------------------
def is_mujoco_muscle(model: Any, actuator: int) -> bool:
    """Whether actuator `actuator` of a compiled MjModel is a MuJoCo muscle (its dynamics,
    gain and bias are all of the muscle type, as <muscle> makes them)."""
    import mujoco

    return (int(model.actuator_dyntype[actuator]) == int(mujoco.mjtDyn.mjDYN_MUSCLE)
            and int(model.actuator_gaintype[actuator]) == int(mujoco.mjtGain.mjGAIN_MUSCLE)
            and int(model.actuator_biastype[actuator]) == int(mujoco.mjtBias.mjBIAS_MUSCLE))


def actuator_name(model: Any, actuator: int) -> str:
    import mujoco

    return mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_ACTUATOR, actuator) or f"actuator {actuator}"


def mujoco_muscle_architecture(model: Any, actuator: int, where: str) -> MuscleArchitecture:
    """The architecture MuJoCo's own muscle normalisation gives actuator `actuator` of a
    compiled MjModel (module docstring). `force` < 0 means MuJoCo's default, scale / acc0."""
    name = actuator_name(model, actuator)
    loc = f"{where}: actuator {name!r}"
    if not is_mujoco_muscle(model, actuator):
        raise BodyModelError(f"{loc}: not a muscle (its dynamics, gain and bias are not MuJoCo's muscle type)")
    prm = model.actuator_gainprm[actuator]
    range_lo, range_hi, force, scale = (float(x) for x in prm[:4])
    length_lo, length_hi = (float(x) for x in model.actuator_lengthrange[actuator])
    if not (math.isfinite(range_lo) and math.isfinite(range_hi) and 0.0 < range_lo < range_hi):
        raise BodyModelError(f"{loc}: range [{range_lo:g}, {range_hi:g}] is not an operating range of "
                             "normalised lengths (0 < lower < upper)")
    if not (math.isfinite(length_lo) and math.isfinite(length_hi) and length_lo < length_hi):
        raise BodyModelError(f"{loc}: lengthrange [{length_lo:g}, {length_hi:g}] m is empty (the compiler "
                             "could not find the actuator's length range: give lengthrange in the MJCF)")
    if force < 0.0:
        force = scale / max(float(model.actuator_acc0[actuator]), 1e-15)
    optimal = (length_hi - length_lo) / (range_hi - range_lo)
    return MuscleArchitecture(name, force, optimal, length_lo - range_lo * optimal, 0.0,
                              source=f"{loc} (MuJoCo muscle normalisation)")


# ---- OpenSim --------------------------------------------------------------------------
def read_osim_muscles(path: str | Path, names: Sequence[str] | None = None) -> list[MuscleArchitecture]:
    """The architecture of every muscle (OSIM_MUSCLE_CLASSES) in an OpenSim model file,
    in file order, or of `names` only (each must be there). A property a muscle leaves
    out has OpenSim's default (OSIM_DEFAULTS), as OpenSim reads it; the source says so."""
    import defusedxml.ElementTree as SafeET  # entity expansion and external entities refused

    where = str(path)
    try:
        data = read_bytes(path, MAX_OSIM_BYTES)
        root = SafeET.fromstring(data)
    except InputFileError as exc:
        raise BodyModelError(str(exc)) from None
    except Exception as exc:  # ParseError, and defusedxml's refusals of entities and DTDs
        raise BodyModelError(f"{where}: not a readable OpenSim model ({type(exc).__name__}: "
                             f"{shown(str(exc)[:200], quote=False)})") from None
    if root.tag != "OpenSimDocument":
        raise BodyModelError(f"{where}: not an OpenSim model (its root element is not OpenSimDocument)")
    found: list[MuscleArchitecture] = []
    for element in root.iter():
        if element.tag not in OSIM_MUSCLE_CLASSES:
            continue
        name = element.get("name") or ""
        loc = f"{where}: {element.tag} {shown(name)}"
        values: dict[str, float] = {}
        defaulted = []
        for prop, default in OSIM_DEFAULTS.items():
            child = element.find(prop)
            if child is None or child.text is None or not child.text.strip():
                values[prop] = default
                defaulted.append(prop)
                continue
            try:
                values[prop] = float(child.text.strip())
            except ValueError:
                raise BodyModelError(f"{loc}: {prop}: expected a number, got {shown(child.text.strip()[:40])}") \
                    from None
        note = f" (OpenSim's default {', '.join(defaulted)})" if defaulted else ""
        found.append(MuscleArchitecture(name, source=loc + note, **values))
    if not found:
        raise BodyModelError(f"{where}: no muscles (none of {', '.join(OSIM_MUSCLE_CLASSES)})")
    if names is None:
        return found
    by_name = {m.name: m for m in found}
    missing = [n for n in names if n not in by_name]
    if missing:
        raise BodyModelError(f"{where}: no muscle named {shown(missing[0])} (it has {len(found)}: "
                             f"{', '.join(sorted(by_name)[:8])}{', ...' if len(by_name) > 8 else ''})")
    return [by_name[n] for n in names]
