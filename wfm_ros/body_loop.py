"""Close a body's loop over ROS, launch-free: `body_node` (MuJoCo, real time),
`muscle_node` (our muscles, scaled to the body's actuators) and `joint_controller` (PID
on one joint) as three processes; the joint's trajectory is recorded from
`joint_states` and written as CSV. With `--lockstep` the body keeps its own time and
steps as fast as the controller and the muscles answer (body_node `lockstep` and
`lockstep_commands`, muscle_node with use_sim_time): `--seconds` is then body time,
and the run says how many times real time it went.

  python -m wfm_ros.body_loop --model wfm-exp --params parameter_sets/fitted/wfm-exp_parallel.yaml \\
      --start-deg 60 --target-deg 100 --seconds 6 --out runs/elbow_loop.csv

The defaults are MyoSuite's one-dof elbow with its three flexors and three extensors;
`--body`, `--keyframe`, `--joint`, `--flexors` and `--extensors` choose others, checked
against the body before any node starts (the legs: `--body osl --keyframe stand --joint
knee_angle_l --passive body ...`, docs/bodies.md: the cat soleus's passive curve, drawn
to a human thigh's scale, bears kN at standing).
The nodes die with this process, DDS stays on this machine (wfm_ros.runtime.network.confine).
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wfm_ros.runtime.child_processes import NodeOutput, params_file_for, start_node, stop_process
from wfm_ros.runtime.network import confine, refusal

FLEXORS = ["BIClong", "BICshort", "BRA"]
EXTENSORS = ["TRIlong", "TRIlat", "TRImed"]


@dataclass
class LoopResult:
    time: np.ndarray  # s since the first forces moved the body (wall clock; lockstep: body time)
    position: np.ndarray  # the joint's position [rad or m]
    start_s: float  # wall time from the start to the first joint_states with forces applied
    wall_s: float  # wall time the loop ran after that
    lockstep: bool = False
    lowest_force: float = math.nan  # N: the least total force muscle_node published for any muscle (< 0: a push)
    highest_force: float = math.nan  # N: the greatest

    @property
    def real_time_factor(self) -> float:
        """Body seconds per wall second over the run (1 in real time, by construction)."""
        return float(self.time[-1] / self.wall_s) if self.lockstep and self.time.size and self.wall_s > 0 else 1.0

    def settled(self, target: float, last_s: float = 1.0) -> tuple[float, float]:
        """Mean error and spread (max - min) of the position over the last `last_s` s."""
        tail = self.position[self.time >= self.time[-1] - last_s]
        return float(np.mean(tail) - target), float(np.ptp(tail))


def check_loop(path: Path, model, joint: str, flexors: list[str], extensors: list[str],
               keyframe: str | None = None) -> None:
    """The loop's joint, muscle groups and keyframe exist in the compiled body `model`
    (from `path`), each muscle once: a ValueError in one line naming what is missing and
    what the body has, before any node starts."""
    from wfm_core.bodies.mujoco_body import body_muscles

    keys = [model.key(i).name for i in range(model.nkey)]
    if keyframe is not None and keyframe not in keys:
        raise ValueError(f"--keyframe: {path.name} has no keyframe named {keyframe!r} (it has "
                         f"{', '.join(keys) if keys else 'none'})")
    joints = [model.joint(i).name for i in range(model.njnt)]
    if joint not in joints:
        raise ValueError(f"--joint: {path.name} has no joint named {joint!r} (it has {len(joints)}: "
                         f"{', '.join(joints[:12])}{', ...' if len(joints) > 12 else ''})")
    if not flexors or not extensors:
        raise ValueError("--flexors and --extensors: each group needs at least one muscle")
    twice = sorted(set(flexors) & set(extensors))
    if twice:
        raise ValueError(f"--flexors and --extensors: {', '.join(twice)} in both groups")
    body_muscles(model, path, [*flexors, *extensors])  # each an actuator, a muscle, named once


class _JointWatch:
    """What the loop hears: the joint's position from `joint_states` (from the first
    change on, the forces having moved the body; stamped with body time in lockstep,
    wall time otherwise) and the extremes of the muscle forces on `muscle_states`."""

    def __init__(self, joint: str, lockstep: bool):
        self.joint, self.lockstep = joint, lockstep
        self.samples: list[tuple[float, float]] = []
        self.moving = threading.Event()
        self._held: float | None = None
        self.lowest, self.highest = math.inf, -math.inf

    def on_joints(self, msg) -> None:
        try:
            position = float(msg.position[list(msg.name).index(self.joint)])
        except (ValueError, IndexError):
            return
        if not self.moving.is_set():
            if self._held is None or position == self._held:
                self._held = position  # held still until the first forces (wait_for_forces)
                return
            self.moving.set()
        stamp = msg.header.stamp
        self.samples.append((stamp.sec + 1e-9 * stamp.nanosec if self.lockstep else time.monotonic(), position))

    def on_forces(self, msg) -> None:
        if msg.effort:
            self.lowest = min(self.lowest, min(msg.effort))
            self.highest = max(self.highest, max(msg.effort))


def _loop_parameters(model: str, params: str, body: str, joint: str, flexors: list[str], extensors: list[str],
                     start: float, target: float, gains: tuple[float, float, float], rate_hz: float, lockstep: bool,
                     lockstep_commands: bool, exchange_every: int, keyframe: str | None,
                     passive: str) -> dict[str, dict[str, object]]:
    """The three nodes' parameters (ROS 2 parameter file layout, by node name)."""
    kp, kd, baseline = gains
    muscles = [*flexors, *extensors]
    return {
        "body_node": {"body": body, "muscles": muscles, "initial_joints": [joint], "initial_positions": [start],
                      "lockstep": lockstep, "lockstep_commands": lockstep and lockstep_commands,
                      "exchange_every": exchange_every, "keyframe": keyframe or ""},
        "muscle_node": {"model": model, "parameter_set": params, "body": body, "muscles": muscles,
                        "rate_hz": rate_hz, "per_muscle_topics": False, "use_sim_time": lockstep,
                        "body_passive": passive},
        "joint_controller": {"joint": joint, "target": target, "flexors": flexors, "extensors": extensors,
                             "kp": kp, "kd": kd, "baseline": baseline},
    }


def _raise_if_a_node_died(nodes: dict[str, NodeOutput]) -> None:
    for name, out in nodes.items():
        if out.proc.poll() is not None:
            raise RuntimeError(f"{name} exited with {out.proc.returncode}: {out.last_error()}")


def _run_nodes(nodes: dict[str, NodeOutput], watch: _JointWatch, seconds: float,
               timeout_s: float) -> tuple[float, float]:
    """Wait for the first forces to move the body, then run for `seconds` (wall time;
    body time in lockstep): (when it moved, wall seconds it ran) by time.monotonic()."""
    deadline = time.monotonic() + timeout_s
    while not watch.moving.wait(0.05):
        _raise_if_a_node_died(nodes)
        if time.monotonic() > deadline:
            raise RuntimeError(f"the body did not move within {timeout_s:g} s (no muscle forces)")
    moved_at = time.monotonic()
    first = watch.samples[0][0] if watch.lockstep and watch.samples else moved_at

    def done() -> bool:
        if not watch.lockstep:
            return time.monotonic() >= moved_at + seconds
        if time.monotonic() > moved_at + timeout_s:
            raise RuntimeError(f"the body's time did not reach {seconds:g} s within {timeout_s:g} s")
        return bool(watch.samples) and watch.samples[-1][0] >= first + seconds

    while not done():
        _raise_if_a_node_died(nodes)
        time.sleep(0.01 if watch.lockstep else 0.05)
    return moved_at, time.monotonic() - moved_at


def body_loop(model: str, params: str, *, body: str = "myoelbow", joint: str = "r_elbow_flex",
              flexors: list[str] | None = None, extensors: list[str] | None = None, start: float = 1.0472,
              target: float = 1.5708, seconds: float = 6.0, kp: float = 2.0, kd: float = 0.2,
              baseline: float = 0.05, log_path: str | None = None, timeout_s: float = 120.0,
              lockstep: bool = False, lockstep_commands: bool = True, exchange_every: int = 1,
              keyframe: str | None = None, passive: str = "set") -> LoopResult:
    """Run the loop for `seconds` s of forces applied (wall time; with `lockstep`, body
    time); the body starts from `keyframe` (None: its reference posture) with the joint
    at `start`, and the controller's target is `target` (rad or m). In lockstep the body
    also waits for each step's controller command unless `lockstep_commands` is False
    (the controller then runs behind, on its own), and exchanges with the muscles every
    `exchange_every` steps (body_node)."""
    problems, _ = confine()
    if problems:
        raise RuntimeError(refusal("body_loop", problems))
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from sensor_msgs.msg import JointState

    from wfm_core.bodies.mujoco_body import load_body_model

    flexors, extensors = flexors or FLEXORS, extensors or EXTENSORS
    body_path, reference = load_body_model(body, "--body")
    check_loop(body_path, reference, joint, flexors, extensors, keyframe)
    params_file = params_file_for(_loop_parameters(
        model, params, body, joint, flexors, extensors, start, target, (kp, kd, baseline),
        1.0 / float(reference.opt.timestep), lockstep, lockstep_commands, exchange_every, keyframe, passive))
    log = open(log_path, "w") if log_path else None  # noqa: SIM115
    nodes: dict[str, NodeOutput] = {}
    watch = _JointWatch(joint, lockstep)
    context = Context()  # its own: a caller's default context is left alone
    rclpy.init(context=context)
    listener = rclpy.create_node("body_loop_listener", context=context)
    began = time.monotonic()
    listener.create_subscription(JointState, "joint_states", watch.on_joints, 100)
    listener.create_subscription(JointState, "muscle_states", watch.on_forces, 100)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(listener)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        for name, module in (("body_node", "wfm_ros.body_node"), ("muscle_node", "wfm_ros.muscle_node"),
                             ("joint_controller", "wfm_ros.joint_controller")):
            nodes[name] = start_node(module, name, params_file, log)
        moved_at, wall = _run_nodes(nodes, watch, seconds, timeout_s)
    finally:
        for name in reversed(list(nodes)):
            stop_process(nodes[name].proc)
        executor.shutdown()
        spinner.join(timeout=5.0)
        listener.destroy_node()
        rclpy.try_shutdown(context=context)
        if log is not None:
            log.close()
        os.unlink(params_file)
    data = np.array(watch.samples) if watch.samples else np.empty((0, 2))
    first = data[0, 0] if lockstep and data.size else moved_at
    lowest, highest = (v if math.isfinite(v) else math.nan for v in (watch.lowest, watch.highest))
    return LoopResult(data[:, 0] - first, data[:, 1], moved_at - began, wall, lockstep, lowest, highest)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m wfm_ros.body_loop", description=__doc__.split("\n\n")[0])
    from wfm_ros.runtime.settings import DEFAULT_MODEL, DEFAULT_PARAMETER_SET

    parser.add_argument("--model", default=DEFAULT_MODEL, help="muscle model (default: the product's default)")
    parser.add_argument("--params", default=DEFAULT_PARAMETER_SET,
                        help="parameter set (a path, or one relative to config/; default: the product's default)")
    parser.add_argument("--body", default="myoelbow", help="MJCF file or MyoSuite model name")
    parser.add_argument("--keyframe", help="start from this MJCF keyframe (default: the reference posture)")
    parser.add_argument("--joint", default="r_elbow_flex", help="the joint the controller drives")
    parser.add_argument("--passive", choices=("set", "body"), default="set",
                        help="the muscles' passive curve: the set's, scaled (default), or each actuator's own "
                             "MuJoCo curve fitted (muscle_node body_passive)")
    parser.add_argument("--flexors", nargs="+", default=FLEXORS, metavar="ACTUATOR",
                        help="muscles that raise the joint's angle (default: the elbow's %(default)s)")
    parser.add_argument("--extensors", nargs="+", default=EXTENSORS, metavar="ACTUATOR",
                        help="muscles that lower it (default: the elbow's %(default)s)")
    parser.add_argument("--start-deg", type=float, default=60.0, help="the joint's starting angle [deg]")
    parser.add_argument("--target-deg", type=float, default=90.0, help="the controller's target [deg]")
    parser.add_argument("--seconds", type=float, default=6.0,
                        help="how long the loop runs [s] (wall time; with --lockstep, body time)")
    parser.add_argument("--lockstep", action="store_true",
                        help="the body keeps its own time and steps as fast as the muscles answer (/clock from "
                             "body_node, muscle_node with use_sim_time), not in real time")
    parser.add_argument("--exchange-every", type=int, default=1, metavar="K",
                        help="lockstep: exchange with the controller and the muscles every K MuJoCo steps, the "
                             "forces held over them (default 1: every step)")
    parser.add_argument("--out", help="CSV of time_s and the joint's position in rad")
    parser.add_argument("--log", help="the nodes' output (default: none kept)")
    args = parser.parse_args(argv)
    if not (math.isfinite(args.seconds) and 0.0 < args.seconds <= 3600.0):
        parser.error("--seconds: expected a number of seconds in (0, 3600]")
    if not 1 <= args.exchange_every <= 1000 or (args.exchange_every > 1 and not args.lockstep):
        parser.error("--exchange-every: 1 to 1000 steps, and only with --lockstep")
    try:
        result = body_loop(args.model, args.params, body=args.body, joint=args.joint, flexors=args.flexors,
                           extensors=args.extensors, start=math.radians(args.start_deg),
                           target=math.radians(args.target_deg),
                           seconds=args.seconds, log_path=args.log, lockstep=args.lockstep,
                           exchange_every=args.exchange_every, keyframe=args.keyframe, passive=args.passive)
    except RuntimeError as exc:
        print(f"body_loop: {exc}", file=sys.stderr)
        return 1
    except ValueError as exc:  # a body or muscle that is not there (BodyModelError), in one line
        print(f"body_loop: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("body_loop: interrupted; the nodes were stopped", file=sys.stderr)
        return 130
    if result.time.size == 0:
        print("body_loop: no joint_states recorded", file=sys.stderr)
        return 1
    error, spread = result.settled(math.radians(args.target_deg))
    print(f"{args.joint}: {args.start_deg:g} deg -> target {args.target_deg:g} deg; over the last second "
          f"{math.degrees(error):+.2f} deg from it, {math.degrees(spread):.2f} deg spread ({result.time.size} "
          f"samples in {args.seconds:g} s{' of body time' if args.lockstep else ''}; the loop took "
          f"{result.start_s:.1f} s to start); muscle forces from {result.lowest_force:.3g} to "
          f"{result.highest_force:.3g} N")
    if args.lockstep:
        print(f"lockstep: {result.time[-1]:.3f} s of body time in {result.wall_s:.3f} s, "
              f"{result.real_time_factor:.1f}x real time")
    if args.out:
        from wfm_core.atomic import atomic_write

        Path(args.out).parent.mkdir(parents=True, exist_ok=True)
        with atomic_write(args.out) as fh:
            fh.write(f"# wfm.body_loop: {args.body}, {args.model} ({args.params}), target {args.target_deg:g} deg\n")
            fh.write(f"time_s,{args.joint}_rad\n")
            for t, q in zip(result.time, result.position):
                fh.write(f"{t:.6f},{q:.9g}\n")
        print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
