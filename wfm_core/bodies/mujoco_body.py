"""A MuJoCo body whose muscle actuators are our muscles.

Each muscle actuator of the MJCF model (MuJoCo's <muscle>) becomes one muscle of a
`MuscleModel`, the parameter set scaled to it (wfm_core.bodies.scaling). The actuator
itself is turned into a plain force actuator (MjsActuator.set_to_motor: gain 1, no bias,
no activation state, no control or force limits), so that MuJoCo applies exactly the
force we give it along the actuator's tendon: ctrl = -total force (MuJoCo's actuator
force is negative when it pulls).

Each step of the body (`step`):

    mj_step1   positions and velocities: every actuator's length at time t
    our step   the muscles' state at t, from their state at t - dt and the length at t
               (implicit, as the muscle node's step), and their forces at t
    mj_step2   the forces applied, accelerations, integration to t + dt

so the force MuJoCo applies at t is the muscle's force at the length MuJoCo has at t,
with no lag (MuJoCo's documented split for controls that depend on the state; it holds
for the Euler and implicit integrators, which every MyoSuite model uses; RK4 is refused).
The muscles' activation dynamics are the models' own; the actuator velocity MuJoCo
reports is recorded, while the models take velocity from their length history, as they
do in a dish.

With `native=True` the body keeps MuJoCo's own muscles, driven by the same commanded
activation (MuJoCo's `ctrl`, its excitation): the comparison run.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from wfm_core.bodies.architecture import (
    BodyModelError,
    MuscleArchitecture,
    actuator_name,
    is_mujoco_muscle,
    mujoco_muscle_architecture,
)
from wfm_core.bodies.mjcf_files import check_mjcf_files
from wfm_core.bodies.scaling import per_muscle_overrides
from wfm_core.models import MuscleModel, make_model
from wfm_core.parameters import ParameterSet
from wfm_core.physics.jit import jit
from wfm_core.safe_io import InputFileError, check_regular, shown

# An MJCF file with its includes is a few MB at most; MuJoCo reads it itself.
MAX_MJCF_BYTES = 64 * 1024 * 1024
# MuJoCo's warnings that the simulation went unstable: it then discards the control
# (a value beyond its limit of 1e10, mjMAXVAL) or resets the body to its initial state,
# and goes on. A step that raises any of them is refused (BodyInstability).
INSTABILITY_WARNINGS = ("mjWARN_BADQPOS", "mjWARN_BADQVEL", "mjWARN_BADQACC", "mjWARN_BADCTRL")
MUJOCO_MAX_VALUE = 1e10


class BodyInstability(RuntimeError):
    """MuJoCo found the body unstable in a step (INSTABILITY_WARNINGS); the message says
    which warning and when."""


# How far a limited joint may pass its range before the body counts as unstable [rad or
# m]: MuJoCo's soft limits let a joint pass its range a little under load; a joint that
# passes it by this much has been driven through it.
JOINT_RANGE_SLACK = 0.5


class InstabilityWatch:
    """Counts of MuJoCo's instability warnings in an MjData, and what is new since the
    last look; and the limited one-dof joints, which a body driven through its limits
    leaves far behind without MuJoCo saying so (an elbow at -14235 deg under a 1e6 N m
    load). A quiet step costs one compiled call on live views of MjData's warning counts
    and positions (`_quiet`); the message is built only when something is new."""

    def __init__(self, data: Any, model: Any):
        import mujoco

        self._data = data
        self._index = np.array([int(getattr(mujoco.mjtWarning, name)) for name in INSTABILITY_WARNINGS])
        # Views into MjData's own buffers, which live as long as it does: read in place.
        self._numbers = data.warning.number
        self._positions = data.qpos
        self._seen = np.zeros(self._index.size, dtype=np.int64)
        self.rearm()
        one_dof = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
        limited = [j for j in range(model.njnt) if int(model.jnt_type[j]) in one_dof and bool(model.jnt_limited[j])]
        self._joints = [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_JOINT, j) for j in limited]
        self._qpos = np.array([int(model.jnt_qposadr[j]) for j in limited], dtype=np.int64)
        self._low = np.array([model.jnt_range[j][0] for j in limited], dtype=float) - JOINT_RANGE_SLACK
        self._high = np.array([model.jnt_range[j][1] for j in limited], dtype=float) + JOINT_RANGE_SLACK

    def counts(self) -> tuple[int, ...]:
        return tuple(int(self._numbers[i]) for i in self._index)

    def rearm(self) -> None:
        """Count from MuJoCo's counts as they are now (after a reset, which clears them)."""
        self._seen[:] = self._numbers[self._index]

    def news(self) -> str | None:
        """Which warnings MuJoCo raised since the last call, or which joint is far past
        its range (None: neither), with the time."""
        if _quiet(self._numbers, self._index, self._seen, self._positions, self._qpos, self._low, self._high):
            return None
        now, seen = self.counts(), tuple(int(n) for n in self._seen)
        if now == seen:
            q = self._positions[self._qpos]
            outside = (q < self._low) | (q > self._high)
            if not outside.any():  # a NaN position: MuJoCo's own warning says it
                return None
            k = int(np.argmax(outside))
            lo, hi = self._low[k] + JOINT_RANGE_SLACK, self._high[k] - JOINT_RANGE_SLACK
            return (f"the body went unstable at t = {float(self._data.time):.4f} s: joint "
                    f"{self._joints[k]} at {q[k]:.4g}, beyond its range [{lo:.4g}, {hi:.4g}] (rad or m) "
                    f"by more than {JOINT_RANGE_SLACK}")
        raised = [name.removeprefix("mjWARN_") for name, a, b in zip(INSTABILITY_WARNINGS, seen, now) if b > a]
        self.rearm()
        return (f"MuJoCo found the body unstable at t = {float(self._data.time):.4f} s ({', '.join(raised)}: a "
                f"control beyond {MUJOCO_MAX_VALUE:.0e} is discarded, non-finite positions, velocities or "
                "accelerations reset the body)")


@jit
def _quiet(numbers: np.ndarray, index: np.ndarray, seen: np.ndarray, qpos: np.ndarray, joints: np.ndarray,
           low: np.ndarray, high: np.ndarray) -> bool:
    """No warning count has moved from `seen` and every limited joint is within its
    widened range (a NaN position is not)."""
    for k in range(index.size):
        if numbers[index[k]] != seen[k]:
            return False
    for k in range(joints.size):
        q = qpos[joints[k]]
        if not (low[k] <= q <= high[k]):
            return False
    return True


def myosim_models() -> dict[str, Path]:
    """The MyoSuite models the myo-sim package ships, by its own short names."""
    import myo_sim

    return {name: myo_sim.MODELS_DIR / rel for name, rel, _ in myo_sim._FRAGMENT_CATALOG
            if (myo_sim.MODELS_DIR / rel).is_file()}


def resolve_mjcf(name_or_path: str | Path, named: str = "--mjcf") -> Path:
    """An MJCF path, or a MyoSuite model named as myo-sim names it ('myoelbow', 'osl',
    ...). A path that is neither is an error listing the names; `named` is what the
    caller calls it (the CLI's --mjcf, a node's `body` parameter)."""
    text = str(name_or_path)
    path = Path(text)
    if path.suffix.lower() == ".xml" or path.exists():
        try:
            check_regular(path, f"{named} {text}")
        except InputFileError as exc:
            raise BodyModelError(str(exc)) from None
        if path.stat().st_size > MAX_MJCF_BYTES:
            raise BodyModelError(f"{text}: larger than {MAX_MJCF_BYTES // 2**20} MiB; not an MJCF model")
        return path
    models = myosim_models()
    if text in models:
        return models[text]
    raise BodyModelError(f"{shown(text)}: neither an MJCF file nor a MyoSuite model (myo-sim has "
                         f"{', '.join(sorted(models))})")


@dataclass(frozen=True)
class BodyMuscle:
    """One of the body's muscles: its actuator and its architecture."""

    actuator: int
    architecture: MuscleArchitecture

    @property
    def name(self) -> str:
        return self.architecture.name


def _load_spec(path: Path) -> Any:
    """The model's spec, once every file it names is checked (wfm_core.bodies.mjcf_files)."""
    import mujoco

    check_mjcf_files(path)
    try:
        return mujoco.MjSpec.from_file(str(path))
    except Exception as exc:  # MuJoCo's parser raises ValueError with its own message
        raise BodyModelError(f"{path}: MuJoCo cannot read it: {mujoco_message(exc)}") from None


def mujoco_message(exc: Exception) -> str:
    """MuJoCo's own error text on one line: printable ASCII, at most 240 characters (it
    names the element, attribute, file and line; the file's text is never in it)."""
    text = " ".join("".join(c if " " <= c <= "~" else " " for c in str(exc)).split())
    return (text[:240] + " ...") if len(text) > 240 else (text or type(exc).__name__)


# The floor a free-standing body gets when nothing in its MJCF is under its feet:
# MyoSuite's scene floor (myo-sim models/scene/myosuite_scene.xml: a plane at z = 0,
# 7 m by 7 m, contype and conaffinity 1, condim 3). The legs (`osl`) have only an
# invisible heightfield, `terrain`, whose surface lies 1 m below their feet until a
# MyoSuite environment fills it; from `stand` they fell onto it.
FLOOR_NAME = "wfm_floor"
# Ground further below the body's lowest point than this [m], in its reference posture,
# is not what it stands on.
GROUND_REACH_M = 0.25


def _compile(spec: Any, path: Path) -> Any:
    """The compiled model; a body that stands free (its root a free joint) with no ground
    under its feet (`needs_floor`) first gets the floor (FLOOR_NAME) added to `spec`."""
    import mujoco

    def compiled() -> Any:
        try:
            return spec.compile()
        except Exception as exc:
            raise BodyModelError(f"{path}: MuJoCo cannot compile it: {mujoco_message(exc)}") from None

    model = compiled()
    if needs_floor(model):
        floor = spec.worldbody.add_geom()
        floor.name, floor.type = FLOOR_NAME, mujoco.mjtGeom.mjGEOM_PLANE
        floor.size = [7.0, 7.0, 0.1]
        floor.contype, floor.conaffinity, floor.condim = 1, 1, 3
        model = compiled()
    if not (math.isfinite(model.opt.timestep) and model.opt.timestep > 0.0):
        raise BodyModelError(f"{path}: <option timestep>: {model.opt.timestep!r} s; a positive number is needed")
    return model


def needs_floor(model: Any) -> bool:
    """Whether a compiled body stands free (its first joint a free joint) and has no
    ground under it: no plane, and no heightfield whose highest point reaches within
    GROUND_REACH_M of the body's lowest point in its reference posture."""
    import mujoco

    if model.njnt == 0 or model.jnt_type[0] != mujoco.mjtJoint.mjJNT_FREE:
        return False
    kinds = model.geom_type
    if np.any(kinds == mujoco.mjtGeom.mjGEOM_PLANE):
        return False
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    solid = (kinds != mujoco.mjtGeom.mjGEOM_HFIELD)
    if not np.any(solid):
        return False
    lowest = float(np.min(data.geom_xpos[solid, 2] - model.geom_rbound[solid]))
    for g in np.flatnonzero(kinds == mujoco.mjtGeom.mjGEOM_HFIELD):
        field = int(model.geom_dataid[g])
        start = int(model.hfield_adr[field])
        heights = model.hfield_data[start:start + int(model.hfield_nrow[field] * model.hfield_ncol[field])]
        top = float(data.geom_xpos[g, 2]) + float(model.hfield_size[field, 2]) * float(heights.max(initial=0.0))
        if top >= lowest - GROUND_REACH_M:
            return False
    return True


def load_body_model(mjcf: str | Path, named: str = "--mjcf") -> tuple[Path, Any]:
    """The MJCF path (or MyoSuite name) resolved, and the model compiled as it is
    (`named`: resolve_mjcf)."""
    path = resolve_mjcf(mjcf, named)
    return path, _compile(_load_spec(path), path)


def body_muscles(model: Any, path: Path, names: Sequence[str] | None = None
                 ) -> tuple[tuple[BodyMuscle, ...], dict[str, str]]:
    """The muscle actuators of a compiled MuJoCo model that a muscle model can drive:
    `names` (each must be a muscle with a physical architecture), or every muscle whose
    MuJoCo normalisation is a physical architecture. The second value lists the muscles
    left to MuJoCo, with why: MyoSuite's gluteus maximus 3 has an "optimal length" longer
    than its whole path, so a negative tendon."""
    muscles = [i for i in range(model.nu) if is_mujoco_muscle(model, i)]
    if not muscles:
        raise BodyModelError(f"{path}: no muscle actuators (MuJoCo <muscle>); nothing for a muscle model to drive")
    if names is not None:
        by_name = {actuator_name(model, i): i for i in range(model.nu)}
        chosen = []
        for name in names:
            if name not in by_name:
                raise BodyModelError(f"{path}: no actuator named {shown(name)}")
            if by_name[name] not in muscles:
                raise BodyModelError(f"{path}: actuator {shown(name)} is not a muscle")
            chosen.append(by_name[name])
        if len(set(chosen)) != len(chosen):
            raise BodyModelError(f"{path}: a muscle is named twice")
        muscles = chosen
    found: list[BodyMuscle] = []
    left: dict[str, str] = {}
    for i in muscles:
        try:
            found.append(BodyMuscle(i, mujoco_muscle_architecture(model, i, str(path))))
        except BodyModelError as exc:
            if names is not None:
                raise
            left[actuator_name(model, i)] = str(exc).split(": ", 2)[-1]
    if not found:
        raise BodyModelError(f"{path}: no muscle actuator has an architecture a muscle model can take")
    return tuple(found), left


def body_muscle_values(model: Any, muscles: Sequence[BodyMuscle], model_kind: str, params: ParameterSet,
                       topology: str | None = None, passive: str = "set") -> dict[str, np.ndarray]:
    """Every parameter `model_kind` reads, one value per muscle: `params` scaled to each
    muscle's architecture, and with `passive` = "body" the passive curve fitted to each
    actuator's own (what `make_model(..., overrides=...)` takes)."""
    base = make_model(model_kind, params, topology=topology)
    values = per_muscle_overrides(params, [m.architecture for m in muscles], base.required_parameters)
    if passive == "body":
        from wfm_core.bodies.native import PASSIVE_CURVE, matching_passive_values

        fitted = [matching_passive_values(model, m.actuator, params) for m in muscles]
        for name in PASSIVE_CURVE:
            values[name] = np.array([f[name] for f in fitted])
    elif passive != "set":
        raise ValueError(f"passive must be 'set' or 'body', not {passive!r}")
    return values


class StepForces(Mapping[str, np.ndarray]):
    """One body step's muscle forces [N] by output name: rows of an array of their own,
    each made when asked for, where a dict would make every row at every step
    (docs/performance.md, "A body")."""

    __slots__ = ("_rows", "_values")

    def __init__(self, rows: Mapping[str, int], values: np.ndarray):
        self._rows, self._values = rows, values

    def __getitem__(self, name: str) -> np.ndarray:
        return self._values[self._rows[name]]

    def __iter__(self) -> Iterator[str]:
        return iter(self._rows)

    def __len__(self) -> int:
        return len(self._rows)


class MuJoCoBody:
    """A compiled MuJoCo model, its data, and the muscles that drive its muscle actuators.

    `muscle_names`: the actuators to drive (MuJoCo's actuator names); default every
    muscle actuator whose MuJoCo normalisation is a physical architecture (the others
    are listed in `left_to_mujoco`, with the reason: `body_muscles`). Other actuators (a prosthesis'
    motors, muscles left to MuJoCo) keep MuJoCo's own dynamics and take `ctrl` from the
    caller. `lock_joints`: joints removed from the model (their
    bodies welded to their parents at the joint's reference position), for tests and
    isometric experiments in a body. `overrides`: parameters (SI, one value per muscle)
    that replace the scaled ones. `passive`: "set" (the parameter set's passive curve,
    scaled) or "body" (each muscle's passive curve fitted to its MuJoCo actuator's, for
    sets whose passive curve was fitted to lengths the body's muscles go far beyond).
    """

    def __init__(self, mjcf: str | Path, model_kind: str | None, params: ParameterSet | None, *,
                 topology: str | None = None,
                 muscle_names: Sequence[str] | None = None, native: bool = False,
                 lock_joints: Sequence[str] = (), overrides: Mapping[str, np.ndarray] | None = None,
                 passive: str = "set", named: str = "--mjcf"):
        import mujoco

        self.path = resolve_mjcf(mjcf, named)
        self.native = native
        spec = _load_spec(self.path)
        for joint in lock_joints:
            try:
                spec.delete(spec.joint(joint))
            except Exception:
                raise BodyModelError(f"{self.path}: no joint named {shown(joint)} to lock") from None
        if lock_joints:
            for key in list(spec.keys):  # keyframes hold qpos of the removed joints
                spec.delete(key)
        reference = _compile(spec, self.path)
        if int(reference.opt.integrator) == int(mujoco.mjtIntegrator.mjINT_RK4):
            raise BodyModelError(f"{self.path}: the RK4 integrator cannot take forces that depend on the state "
                                 "within a step (mj_step1/mj_step2); use Euler or implicitfast")
        self.muscles, self.left_to_mujoco = body_muscles(reference, self.path, muscle_names)
        if native:
            self.mj_model = reference
        else:
            for muscle in self.muscles:
                actuator = spec.actuator(muscle.name)
                actuator.set_to_motor()  # gain 1, no bias, no dynamics; gear and tendon kept
                actuator.ctrllimited = mujoco.mjtLimited.mjLIMITED_FALSE
                actuator.forcelimited = mujoco.mjtLimited.mjLIMITED_FALSE
                actuator.actlimited = mujoco.mjtLimited.mjLIMITED_FALSE
            self.mj_model = _compile(spec, self.path)
        self.mj_data = mujoco.MjData(self.mj_model)
        self.instability = InstabilityWatch(self.mj_data, self.mj_model)
        self.actuators = np.array([m.actuator for m in self.muscles], dtype=int)
        self._shape = (len(self.muscles),)
        # A slice where the driven actuators are consecutive (the common case): a view,
        # where an index array would copy at every step.
        first = int(self.actuators[0])
        consecutive = np.array_equal(self.actuators, np.arange(first, first + len(self.actuators)))
        self._index: slice | np.ndarray = slice(first, first + len(self.actuators)) if consecutive else self.actuators
        # ... and views of the driven actuators' ctrl and length made once: MjData's arrays
        # stay where they are, so the views stay valid, and no step pays for making them.
        self._ctrl = self.mj_data.ctrl[self._index] if consecutive else None
        self._length = self.mj_data.actuator_length[self._index] if consecutive else None
        self._step1, self._step2 = mujoco.mj_step1, mujoco.mj_step2
        self.dt = float(self.mj_model.opt.timestep)
        self.time = 0.0
        if model_kind is None or params is None:  # forces from elsewhere (wfm_ros.body_node): ctrl = -force
            self.muscle_model: MuscleModel | None = None
            self.state = np.zeros((0, len(self.muscles)))
            return
        values = body_muscle_values(reference, self.muscles, model_kind, params, topology, passive)
        for name, value in (overrides or {}).items():
            if name not in values:
                raise KeyError(f"model {model_kind!r} has no parameter {name!r}")
            values[name] = np.broadcast_to(np.asarray(value, dtype=float), (len(self.muscles),)).copy()
        self.muscle_model = make_model(model_kind, params, topology=topology, overrides=values)
        self.state = np.zeros((self.muscle_model.n_states, len(self.muscles)))
        # The step writes the next state into a second array and swaps the two, and the
        # forces into one of their own: no allocation in the loop (`step`).
        self._spare = np.zeros_like(self.state)
        self._forces = np.zeros((len(self.muscle_model.output_names), len(self.muscles)))
        self._rows = {name: i for i, name in enumerate(self.muscle_model.output_names)}
        self._total_row = self._rows["total_force"]
        self._muscle_step = self.muscle_model.stepper(len(self.muscles), self.dt)

    # ---- names ------------------------------------------------------------------------
    @property
    def muscle_names(self) -> tuple[str, ...]:
        return tuple(m.name for m in self.muscles)

    def joint_names(self) -> tuple[str, ...]:
        """The body's one-dof joints (hinge, slide), whose positions a run records."""
        import mujoco

        one_dof = (int(mujoco.mjtJoint.mjJNT_HINGE), int(mujoco.mjtJoint.mjJNT_SLIDE))
        return tuple(mujoco.mj_id2name(self.mj_model, mujoco.mjtObj.mjOBJ_JOINT, j)
                     for j in range(self.mj_model.njnt) if int(self.mj_model.jnt_type[j]) in one_dof)

    def joint_address(self, name: str) -> tuple[int, int]:
        """(qpos address, dof address) of a one-dof joint."""
        import mujoco

        j = mujoco.mj_name2id(self.mj_model, mujoco.mjtObj.mjOBJ_JOINT, name)
        if j < 0 or name not in self.joint_names():
            names = self.joint_names()
            listed = ", ".join(names[:10]) + (", ..." if len(names) > 10 else "")
            raise BodyModelError(f"{self.path}: no hinge or slide joint named {shown(name)} (it has {listed})")
        return int(self.mj_model.jnt_qposadr[j]), int(self.mj_model.jnt_dofadr[j])

    def joint_is_hinge(self, name: str) -> bool:
        import mujoco

        j = mujoco.mj_name2id(self.mj_model, mujoco.mjtObj.mjOBJ_JOINT, name)
        return int(self.mj_model.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_HINGE)

    # ---- state ------------------------------------------------------------------------
    def reset(self, positions: Mapping[str, float] | None = None, activation: np.ndarray | float = 0.0,
              keyframe: str | None = None) -> None:
        """MuJoCo's initial state (or `keyframe`), the one-dof joints in `positions` (rad
        or m) set, at rest; the muscles at equilibrium at those lengths and `activation`."""
        import mujoco

        m, d = self.mj_model, self.mj_data
        if keyframe is not None:
            k = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_KEY, keyframe)
            if k < 0:
                raise BodyModelError(f"{self.path}: no keyframe named {shown(keyframe)}")
            mujoco.mj_resetDataKeyframe(m, d, k)
        else:
            mujoco.mj_resetData(m, d)
        for name, value in (positions or {}).items():
            if not math.isfinite(value):
                raise ValueError(f"initial position of {name}: not a finite number")
            d.qpos[self.joint_address(name)[0]] = value
        d.qvel[:] = 0.0
        mujoco.mj_forward(m, d)
        self.instability.rearm()  # a reset clears MuJoCo's counts
        a = self.check_activation(activation)
        length = d.actuator_length[self.actuators].copy()
        if self.native:
            d.act[m.actuator_actadr[self.actuators]] = a
        elif self.muscle_model is not None:
            self.state = self.muscle_model.initial_state(a, length)
        self.time = float(d.time)

    def check_activation(self, activation: np.ndarray | float) -> np.ndarray:
        """Commanded activation, one per muscle, in [0, 1]; anything else is an error."""
        a = activation
        if not (type(a) is np.ndarray and a.shape == self._shape and a.dtype == np.float64):
            a = np.ascontiguousarray(np.broadcast_to(np.asarray(activation, dtype=float), self._shape))
        if not _all_in_unit_interval(a):
            raise ValueError("activation must be finite and within [0, 1] for every muscle")
        return a

    def step(self, activation: np.ndarray | float) -> Mapping[str, np.ndarray]:
        """Advance the body by one MuJoCo timestep with the muscles' commanded activation;
        returns the muscles' forces [N] at the step's start (what was applied during it),
        arrays of their own. `state` is replaced by the next state's array (two arrays
        are swapped): copy it to keep a step's state."""
        m, d, index = self.mj_model, self.mj_data, self._index
        a = self.check_activation(activation)
        if self.native:
            d.ctrl[index] = a
            self._step1(m, d)
            self._step2(m, d)
            out: Mapping[str, np.ndarray] = {"total_force": -d.actuator_force[index]}
        else:
            if self.muscle_model is None:
                raise RuntimeError("this body has no muscle model: its forces come from elsewhere (ctrl = -force)")
            self._step1(m, d)
            length = self._length if self._length is not None else d.actuator_length[index]
            state = self.state
            if not (type(state) is np.ndarray and state.dtype == np.float64 and state.flags.c_contiguous):
                state = np.ascontiguousarray(state, dtype=float)  # a state set from outside
            if self._spare.shape != state.shape or self._spare is state:
                self._spare = np.empty_like(state)
            forces, following = self._forces, self._spare
            self._muscle_step(state, a, length, following, forces)
            self.state, self._spare = following, state
            if self._ctrl is not None:
                np.negative(forces[self._total_row], out=self._ctrl)  # MuJoCo pulls with negative force
            else:
                d.ctrl[index] = -forces[self._total_row]
            self._step2(m, d)
            out = StepForces(self._rows, forces.copy())
        self.time = d.time
        news = self.instability.news()
        if news is not None:
            raise BodyInstability(news)
        return out

    def lengths(self) -> np.ndarray:
        """Each muscle's actuator (musculotendon) length [m] at the current positions."""
        return self.mj_data.actuator_length[self.actuators].copy()

    def velocities(self) -> np.ndarray:
        return self.mj_data.actuator_velocity[self.actuators].copy()


@jit
def _all_in_unit_interval(values: np.ndarray) -> bool:
    """Every value within [0, 1] (NaN is not): one pass, where min() and max() are two
    reductions of a few microseconds each at every body step."""
    for x in values:
        if not (0.0 <= x <= 1.0):
            return False
    return True
