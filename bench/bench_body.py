"""A body stepped with our muscles against the same body with MuJoCo's own muscles, in
one run: the step time of the whole body (MyoSuite's 56-actuator leg with an Open
Source Leg prosthesis by default: 52 muscles ours, its two gluteus maximus 3 left to
MuJoCo, docs/bodies.md), in-process; and, over ROS, the loop of body_node and
muscle_node at the body's rate in real time, with the body node's period jitter.

In-process rows, in interleaved rounds (a shared 2-vCPU VM: interleaving keeps slow
spells from landing on one row), each the median over rounds of a round's median
step time, with the spread (min-max of the round medians); ratios against MuJoCo's
own muscles measured in the same run:

  mj_step, MuJoCo muscles      the model as MyoSuite ships it, MuJoCo's own step
  MuJoCoBody, MuJoCo muscles   the same through wfm_core's body (mj_step1, mj_step2)
  MuJoCoBody, <model>          our muscles (the set scaled to each actuator), coupled

The ROS row runs body_node + muscle_node (no controller: constant activation 0.05
from a publisher) for --ros-seconds and reads the body node's /diagnostics: achieved
rate, p99 period jitter, mean step time. The load average is printed with the figures.

Run: bash scripts/bench.sh bench/bench_body.py [--body osl] [--rounds 7] [--ros-seconds 10]
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np

from wfm_core.bodies.mujoco_body import MuJoCoBody
from wfm_core.parameters import load_parameter_set
from wfm_ros.runtime.paths import resolve_config

ACTIVATION = 0.05  # every muscle, a low tone: the leg is not controlled


def in_process_rows(body_name: str, model: str, params: str, keyframe: str | None, rounds: int,
                    steps: int) -> list[dict]:
    import mujoco

    pset = load_parameter_set(resolve_config(params))
    ours = MuJoCoBody(body_name, model, pset, passive="body")
    native = MuJoCoBody(body_name, model, pset, native=True, muscle_names=list(ours.muscle_names))
    bare_model = native.mj_model
    bare_data = mujoco.MjData(bare_model)
    a = np.full(len(ours.muscles), ACTIVATION)

    def reset() -> None:
        for body in (ours, native):
            body.reset(keyframe=keyframe, activation=ACTIVATION)
        if keyframe is not None:
            mujoco.mj_resetDataKeyframe(bare_model, bare_data, mujoco.mj_name2id(bare_model, mujoco.mjtObj.mjOBJ_KEY,
                                                                                 keyframe))
        else:
            mujoco.mj_resetData(bare_model, bare_data)
        bare_data.ctrl[native.actuators] = ACTIVATION

    def bare_step() -> None:
        mujoco.mj_step(bare_model, bare_data)

    rows = {"mj_step, MuJoCo muscles": bare_step, "MuJoCoBody, MuJoCo muscles": lambda: native.step(a),
            f"MuJoCoBody, {model}": lambda: ours.step(a)}
    timings: dict[str, list[float]] = {name: [] for name in rows}
    for r in range(rounds + 1):  # the first round warms up (code loaded, caches filled)
        reset()
        for name, step in rows.items():
            times = np.empty(steps)
            for k in range(steps):
                t0 = time.perf_counter()
                step()
                times[k] = time.perf_counter() - t0
            if r:
                timings[name].append(float(np.median(times)))
    base = float(np.median(timings["mj_step, MuJoCo muscles"]))
    out = []
    for name, medians in timings.items():
        median = float(np.median(medians))
        out.append({"bench": "body", "row": name, "body": body_name, "muscles_ours": len(ours.muscles),
                    "step_us": median * 1e6, "spread_us": [min(medians) * 1e6, max(medians) * 1e6],
                    "ratio_to_mujoco": median / base, "rounds": rounds, "steps_per_round": steps,
                    "dt_s": ours.dt})
    return out


def ros_row(body_name: str, model: str, params: str, seconds: float) -> dict:
    """body_node + muscle_node for `seconds`, the body node's figures from /diagnostics."""
    import rclpy
    from diagnostic_msgs.msg import DiagnosticArray
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from sensor_msgs.msg import JointState

    from wfm_core.bodies.mujoco_body import body_muscles, load_body_model
    from wfm_ros.runtime.child_processes import params_file_for, start_node, stop_process
    from wfm_ros.runtime.network import confine, refusal

    problems, _ = confine()
    if problems:
        raise SystemExit(refusal("bench_body", problems))
    path, reference = load_body_model(body_name)
    muscles = [m.name for m in body_muscles(reference, path)[0]]
    rate_hz = 1.0 / float(reference.opt.timestep)
    params_file = params_file_for({
        "body_node": {"body": body_name, "muscles": muscles, "diagnostics_period_s": 1.0},
        "muscle_node": {"model": model, "parameter_set": params, "body": body_name, "muscles": muscles,
                        "rate_hz": rate_hz, "per_muscle_topics": False, "body_passive": "body"}})
    context = Context()
    rclpy.init(context=context)
    node = rclpy.create_node("bench_body", context=context)
    last: dict[str, dict[str, str]] = {}

    def on_diagnostics(msg: DiagnosticArray) -> None:
        for status in msg.status:
            kind = "body" if status.name.endswith(": body") else "muscle" if "muscle model" in status.name else None
            if kind:
                last[kind] = {kv.key: kv.value for kv in status.values}

    node.create_subscription(DiagnosticArray, "/diagnostics", on_diagnostics, 10)
    command = node.create_publisher(JointState, "muscle_activation_commands", 10)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(node)
    nodes = {}
    try:
        for name, module in (("body_node", "wfm_ros.body_node"), ("muscle_node", "wfm_ros.muscle_node")):
            nodes[name] = start_node(module, name, params_file, None)
        deadline = time.monotonic() + 120.0
        while not ("body" in last and float(last["body"].get("muscle_force_age_s", -1)) >= 0.0):
            executor.spin_once(timeout_sec=0.1)
            command.publish(JointState(name=muscles, position=[ACTIVATION] * len(muscles)))
            if time.monotonic() > deadline or any(n.proc.poll() is not None for n in nodes.values()):
                raise SystemExit("bench_body: the loop did not start: "
                                 + "; ".join(f"{k}: {v.last_error()}" for k, v in nodes.items()))
        last.clear()
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            executor.spin_once(timeout_sec=0.1)
        figures = dict(last.get("body", {}))
        muscle = dict(last.get("muscle", {}))
    finally:
        for name in reversed(list(nodes)):
            stop_process(nodes[name].proc)
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=context)
        os.unlink(params_file)
    return {"bench": "body_ros", "body": body_name, "muscles": len(muscles), "nominal_rate_hz": rate_hz,
            "rate_hz": float(figures.get("rate_hz", "nan")),
            "period_jitter_p99_ms": float(figures.get("period_jitter_p99_ms", "nan")),
            "step_time_mean_us": float(figures.get("step_time_mean_us", "nan")),
            "muscle_node_rate_hz": float(muscle.get("rate_hz", "nan")),
            "muscle_node_jitter_p99_ms": float(muscle.get("period_jitter_p99_ms", "nan")),
            "window_s": seconds}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--body", default="osl", help="MyoSuite model name or MJCF file (default: the leg)")
    parser.add_argument("--keyframe", default="stand", help="starting keyframe (empty: the reference posture)")
    parser.add_argument("--model", default="wfm-exp")
    parser.add_argument("--params", default="parameter_sets/fitted/wfm-exp_parallel.yaml")
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--steps", type=int, default=1000, help="steps per row per round")
    parser.add_argument("--ros-seconds", type=float, default=10.0, help="0: no ROS row")
    args = parser.parse_args()
    load = os.getloadavg()
    print(f"# bench_body {time.strftime('%Y-%m-%d %H:%M')}, {os.cpu_count()} CPUs, load average "
          f"{load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    rows = in_process_rows(args.body, args.model, args.params, args.keyframe or None, args.rounds, args.steps)
    print(f"# {args.body}: {rows[0]['muscles_ours']} muscles ours, dt {rows[0]['dt_s'] * 1e3:g} ms; median of "
          f"{args.rounds} rounds of {args.steps} steps (spread: min-max of the round medians)")
    print("| row | step [us] | spread [us] | x MuJoCo's own step |")
    print("|---|---|---|---|")
    for r in rows:
        print(f"| {r['row']} | {r['step_us']:.0f} | {r['spread_us'][0]:.0f}-{r['spread_us'][1]:.0f} | "
              f"{r['ratio_to_mujoco']:.2f} |")
    for r in rows:
        print(json.dumps(r))
    if args.ros_seconds > 0:
        ros = ros_row(args.body, args.model, args.params, args.ros_seconds)
        print(f"# over ROS, {ros['window_s']:g} s: body_node at {ros['rate_hz']:.1f} of {ros['nominal_rate_hz']:g} Hz, "
              f"p99 period jitter {ros['period_jitter_p99_ms']:.3f} ms, mean step {ros['step_time_mean_us']:.0f} us; "
              f"muscle_node at {ros['muscle_node_rate_hz']:.1f} Hz, "
              f"p99 jitter {ros['muscle_node_jitter_p99_ms']:.3f} ms")
        print(json.dumps(ros))
    load = os.getloadavg()
    print(f"# load average after: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")


if __name__ == "__main__":
    main()
