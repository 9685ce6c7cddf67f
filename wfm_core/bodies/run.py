"""A run of a body protocol on a `MuJoCoBody`, recorded step by step, and its CSV.

Every MuJoCo step is recorded: time, each one-dof joint's position, and each muscle's
length, velocity, commanded activation and forces; for a body that stands free (its
root a free joint: MyoSuite's legs), the root's height, and when it fell. An interrupt
(Ctrl-C) ends the run at the last whole step and keeps what was recorded:
`BodyRun.interrupted_at` says where it stopped, and the CSV says so in its header.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wfm_core.bodies.mujoco_body import BodyInstability, MuJoCoBody
from wfm_core.bodies.protocol import BodyProtocol
from wfm_core.driver import sample_count
from wfm_core.parameters import ParameterSet
from wfm_core.progress import progress

# Outputs a run records for each muscle ("total_force" alone for MuJoCo's own muscles).
RECORDED_FORCES = ("titin_force", "ce_force", "total_force")
# A free-standing body has fallen once its root (a person's pelvis) is below this share
# of its starting height: half a standing pelvis' height is sitting on the ground or
# lying, below any squat a standing task asks for.
FALLEN_HEIGHT_SHARE = 0.5


@dataclass
class BodyRun:
    time: np.ndarray  # (T,) s
    joint_names: tuple[str, ...]
    joint_units: tuple[str, ...]  # "rad" (hinge) or "m" (slide)
    joints: np.ndarray  # (T, J) joint positions
    muscle_names: tuple[str, ...]
    length: np.ndarray  # (T, N) musculotendon (actuator) length, m
    velocity: np.ndarray  # (T, N) m/s, lengthening positive
    activation: np.ndarray  # (T, N) commanded activation, 1
    forces: dict[str, np.ndarray]  # (T, N) N
    interrupted_at: float | None = None  # s, when Ctrl-C ended the run early
    unstable: str | None = None  # why MuJoCo's instability ended the run early (BodyInstability)
    # (T, 7) a free-standing body's root pose: position [m], then orientation (unit
    # quaternion w, x, y, z); None for a body fixed to the world
    root_pose: np.ndarray | None = None

    @property
    def root_height(self) -> np.ndarray | None:
        """(T,) m, the root's height above the world's origin (its free joint's z)."""
        return None if self.root_pose is None else self.root_pose[:, 2]

    @property
    def fell_at(self) -> float | None:
        """When a free-standing body's root first dropped below FALLEN_HEIGHT_SHARE of its
        starting height [s]; None if it never did, or has no free root."""
        if self.root_height is None or not self.root_height.size:
            return None
        below = np.flatnonzero(self.root_height < FALLEN_HEIGHT_SHARE * self.root_height[0])
        return float(self.time[below[0]]) if below.size else None

    def muscle(self, name: str) -> int:
        return self.muscle_names.index(name)

    def joint(self, name: str) -> np.ndarray:
        return self.joints[:, self.joint_names.index(name)]


def empty_run(like: BodyRun) -> BodyRun:
    """A run with no steps and `like`'s columns (one that never started)."""
    def none(a: np.ndarray) -> np.ndarray:
        return a[:0]

    return BodyRun(none(like.time), like.joint_names, like.joint_units, none(like.joints), like.muscle_names,
                   none(like.length), none(like.velocity), none(like.activation),
                   {k: none(v) for k, v in like.forces.items()}, interrupted_at=like.interrupted_at,
                   root_pose=None if like.root_pose is None else none(like.root_pose))


def run_body(body: MuJoCoBody, protocol: BodyProtocol, *,
             on_step: Callable[[int, int], None] | None = None) -> BodyRun:
    """Reset the body to the protocol's starting posture (its keyframe, then its initial
    positions; muscles at equilibrium at the first activation), then step it for the
    protocol's duration."""
    muscles, joints = body.muscle_names, body.joint_names()
    hinge = {j: body.joint_is_hinge(j) for j in joints}
    protocol.check_names(muscles, joints, hinge)
    steps = sample_count(protocol.duration, body.dt, "body protocol") - 1
    qpos_of = [body.joint_address(j)[0] for j in joints]
    loaded = list(protocol.joint_loads.values)
    load_dofs = [body.joint_address(j)[1] for j in loaded]
    activation_at, loads_at = protocol.activation.sampler(muscles), protocol.joint_loads.sampler(loaded)
    forces = ("total_force",) if body.native else RECORDED_FORCES
    n, rows = len(muscles), steps + 1
    record = {k: np.full((rows, n), np.nan) for k in ("length", "velocity", "activation", *forces)}
    time, joint_pos = np.full(rows, np.nan), np.full((rows, len(joints)), np.nan)
    root = free_root_address(body)
    pose = None if root is None else np.full((rows, 7), np.nan)
    d = body.mj_data
    done, interrupted, unstable = 0, None, None
    try:  # a Ctrl-C from here on, even in the reset, ends an interrupted run of what was done
        body.reset({name: value for name, (value, _) in protocol.initial_positions.items()},
                   protocol.activation.at(0.0, muscles), keyframe=protocol.keyframe)
        for k in range(rows):
            t = body.time
            activation = activation_at(t)
            if load_dofs:
                d.qfrc_applied[load_dofs] = loads_at(t)
            joint_pos[k] = d.qpos[qpos_of]
            if pose is not None and root is not None:
                pose[k] = d.qpos[root:root + 7]
            time[k] = t
            out = body.step(activation)
            record["length"][k] = body.lengths()
            record["velocity"][k] = body.velocities()
            record["activation"][k] = activation
            for name in forces:
                record[name][k] = out[name]
            done = k + 1
            if on_step is not None:
                on_step(done, rows)
    except KeyboardInterrupt:
        interrupted = float(time[done - 1]) if done else 0.0
    except BodyInstability as exc:
        # The step that went unstable is not recorded: MuJoCo discarded its control or
        # reset the body, so its forces were never applied.
        unstable = str(exc)
    keep = slice(0, done)
    return BodyRun(time=time[keep], joint_names=joints,
                   joint_units=tuple("rad" if hinge[j] else "m" for j in joints), joints=joint_pos[keep],
                   muscle_names=muscles, length=record["length"][keep], velocity=record["velocity"][keep],
                   activation=record["activation"][keep], forces={k: record[k][keep] for k in forces},
                   interrupted_at=interrupted, unstable=unstable, root_pose=None if pose is None else pose[keep])


@dataclass(frozen=True)
class Variant:
    """One run of a body protocol: its label, its parameter set, and whether MuJoCo's
    own muscles drive the body instead of the set's model."""

    label: str
    params: ParameterSet
    native: bool = False


def run_variants(mjcf: str | Path, model_kind: str, variants: Sequence[Variant], protocol: BodyProtocol, *,
                 topology: str | None = None, muscle_names: Sequence[str] | None = None, passive: str = "set",
                 on_start: Callable[[Variant, MuJoCoBody, int], None] | None = None,
                 on_end: Callable[[Variant, BodyRun], None] | None = None) -> tuple[list[BodyRun], list[MuJoCoBody]]:
    """Each variant run in turn on a body of its own built from `mjcf`, with a progress
    bar on stderr; `on_start` hears each body and its step count before its run,
    `on_end` each run. A run that was interrupted or went unstable is the last. Returns
    the runs and their bodies (`wfm body` writes the first, and any beside it)."""
    runs: list[BodyRun] = []
    bodies: list[MuJoCoBody] = []
    for variant in variants:
        body = MuJoCoBody(mjcf, model_kind, variant.params, topology=topology, muscle_names=muscle_names,
                          native=variant.native, passive=passive)
        steps = int(round(protocol.duration / body.dt)) + 1
        if on_start is not None:
            on_start(variant, body, steps)
        with progress(steps, f"body {variant.label}", "step") as bar:
            run = run_body(body, protocol, on_step=lambda done, total: bar.update(1))
        runs.append(run)
        bodies.append(body)
        if on_end is not None:
            on_end(variant, run)
        if run.interrupted_at is not None or run.unstable is not None:
            break
    return runs, bodies


def free_root_address(body: MuJoCoBody) -> int | None:
    """Where in qpos the pose of a body that stands free begins (x, y, z, then its
    quaternion): its first joint a free joint on a child of the world. None for a body
    fixed to the world (an arm)."""
    import mujoco

    m = body.mj_model
    if m.njnt == 0 or m.jnt_type[0] != mujoco.mjtJoint.mjJNT_FREE or m.body_parentid[m.jnt_bodyid[0]] != 0:
        return None
    return int(m.jnt_qposadr[0])


def csv_columns(run: BodyRun) -> list[tuple[str, np.ndarray]]:
    columns = [("time_s", run.time)]
    if run.root_height is not None:
        columns.append(("root_height_m", run.root_height))
    columns += [(f"{j}_{u}", run.joints[:, i]) for i, (j, u) in enumerate(zip(run.joint_names, run.joint_units))]
    for i, name in enumerate(run.muscle_names):
        columns += [(f"{name}_length_m", run.length[:, i]), (f"{name}_velocity_m_per_s", run.velocity[:, i]),
                    (f"{name}_activation", run.activation[:, i])]
        columns += [(f"{name}_{force}_N", run.forces[force][:, i]) for force in run.forces]
    return columns


def write_body_csv(run: BodyRun, path: str | Path, header: dict[str, str]) -> None:
    """The run as CSV: '# wfm.body.KEY: VALUE' lines, then one column per quantity."""
    columns = csv_columns(run)
    data = np.column_stack([c for _, c in columns]) if run.time.size else np.empty((0, len(columns)))
    notes = dict(header)
    if run.interrupted_at is not None:
        notes["interrupted_at_s"] = f"{run.interrupted_at:.6g} (the run was stopped; every step until then is here)"
    if run.unstable is not None:
        notes["unstable"] = f"{run.unstable}; every step before it is here"
    if run.fell_at is not None and run.root_height is not None:
        notes["fell_at_s"] = (f"{run.fell_at:.6g} (the root below {FALLEN_HEIGHT_SHARE:g} of its starting height, "
                              f"{run.root_height[0]:.4g} m)")
    with open(path, "w", encoding="utf-8") as fh:
        for key, value in notes.items():
            fh.write(f"# wfm.body.{key}: {value}\n")
        fh.write(",".join(name for name, _ in columns) + "\n")
        np.savetxt(fh, data, delimiter=",", fmt="%.9g")


def summary(run: BodyRun) -> str:
    if not run.time.size:
        return "no steps"
    parts = [f"{run.time[-1]:.3g} s"]
    for i, (j, unit) in enumerate(zip(run.joint_names[:3], run.joint_units)):
        end = run.joints[-1, i]
        parts.append(f"{j} ends at {math.degrees(end):.1f} deg" if unit == "rad" else f"{j} ends at {end:.4g} m")
    peak = run.forces["total_force"].max(axis=0)
    top = int(np.argmax(peak))
    parts.append(f"peak force {peak[top]:.4g} N ({run.muscle_names[top]})")
    if run.root_height is not None:
        fell = run.fell_at
        parts.append(f"root from {run.root_height[0]:.3g} m to {run.root_height[-1]:.3g} m"
                     + (f": it fell at {fell:.3g} s" if fell is not None else ", standing"))
    return ", ".join(parts)
