"""Cost of one real-time step (dt = 1 ms) per muscle-step, for every model (compiled
kernels and the numpy reference), N = 1, 100, 1000, 10000 muscles, next to OpenSim 4.6
(Millard2012EquilibriumMuscle) and MuJoCo (<muscle> actuators) stepped the same way:
one call per 1 ms step with new inputs each step, during a 2 Hz, 3 mm length oscillation
at full activation; only the step call is timed.

Measured side by side in one run, in interleaved rounds (this is a shared 2-vCPU VM;
interleaving keeps slow spells from landing on one engine): each figure is the median
over rounds of the median step time in a round. Ratios are against wfm-exp (parallel,
compiled) at the same N. Prints a table and one JSON line per figure.

Run: bash scripts/bench.sh bench/bench_step.py   (installs OpenSim and MuJoCo on first use)
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "config" / "parameter_sets" / "herzog_leonard2002_cat_soleus.yaml"
# (kind, WFM topology, WFM CE law): None takes the set's own (the cat set's CE law is
# force_velocity); the damper row shows what the force-velocity CE costs.
MODELS = [("wfm-exp", "parallel", None), ("wfm-exp", "parallel", "damper"), ("wfm-exp", "literal", None),
          ("wfm-linear", "parallel", None), ("series-titin", None, None), ("hill", None, None)]
BASELINE = "wfm-exp (parallel)"
DT = 1e-3  # s
AMPLITUDE, FREQUENCY = 3e-3, 2.0  # m, Hz
# The "C figure" of the issue: a C implementation of a three-state WFM-like implicit
# step, about 30 ns per muscle-step on this machine (quoted, not measured here).
C_FIGURE_NS = 30.0
ENGINES = ("numpy", "mujoco", "opensim")


def length_at(k: int, base: np.ndarray) -> np.ndarray:
    return base + AMPLITUDE * np.sin(2 * np.pi * FREQUENCY * k * DT)


@dataclass
class Entry:
    name: str
    n: int
    step: Callable[[int], None]  # step(k): the k-th step, inputs set outside the timed call
    prepare: Callable[[int], None] = lambda k: None


def our_model(kind: str, topology: str | None, ce_law: str | None, n: int, compiled: bool) -> Entry:
    os.environ["WFM_KERNELS"] = "compiled" if compiled else "numpy"
    pset = load_parameter_set(PARAMS)
    if ce_law is not None:
        pset = pset.with_options(wfm_ce_law=ce_law)
    model = make_model(kind, pset, topology=topology)
    base = model.p["reference_length"] + np.linspace(-2e-3, 2e-3, n)
    holder = {"state": model.initial_state(1.0, base), "length": base}
    activation = np.ones(n)

    def prepare(k):
        holder["length"] = length_at(k, base)

    def step(k):
        holder["state"] = model.step(holder["state"], activation, holder["length"], DT)

    name = f"{kind} ({topology}{f', {ce_law} CE' if ce_law else ''})" if topology else kind
    return Entry(name if compiled else f"{name} numpy", n, step, prepare)


def opensim_entry(n: int) -> Entry:
    """n Millard2012EquilibriumMuscles (cat soleus size), each from ground to a body on a
    prescribed slider (the length), excitation 1 by a PrescribedController; one
    Manager.integrate per 1 ms step, default integrator (Runge-Kutta-Merson)."""
    import opensim as osim

    osim.Logger.setLevelString("error")
    p = load_parameter_set(PARAMS)
    model = osim.Model()
    model.setGravity(osim.Vec3(0, 0, 0))
    controller = osim.PrescribedController()
    ref = p.si("reference_length")
    for i in range(n):
        body = osim.Body(f"b{i}", 0.01, osim.Vec3(0), osim.Inertia(1e-6))
        model.addBody(body)
        joint = osim.SliderJoint(f"j{i}", model.getGround(), osim.Vec3(0), osim.Vec3(0), body, osim.Vec3(0),
                                 osim.Vec3(0))
        coord = joint.updCoordinate()
        coord.setName(f"q{i}")
        coord.setPrescribedFunction(osim.Sine(AMPLITUDE, 2 * np.pi * FREQUENCY, 0.0, ref))
        coord.setDefaultIsPrescribed(True)
        model.addJoint(joint)
        muscle = osim.Millard2012EquilibriumMuscle(
            f"m{i}", p.si("max_isometric_force"), p.si("optimal_fiber_length"), p.si("tendon_slack_length"),
            p.si("pennation_angle_at_optimal"))
        muscle.addNewPathPoint("origin", model.getGround(), osim.Vec3(0, 0, 0))
        muscle.addNewPathPoint("insertion", body, osim.Vec3(0, 0, 0))
        model.addForce(muscle)
        controller.addActuator(muscle)
        controller.prescribeControlForActuator(f"m{i}", osim.Constant(1.0))
    model.addController(controller)
    state = model.initSystem()
    model.equilibrateMuscles(state)
    manager = osim.Manager(model)
    state.setTime(0.0)
    manager.initialize(state)

    keep_alive = (model, controller, state)  # the Manager holds raw pointers into these

    def step(k, _owned=keep_alive):
        manager.integrate((k + 1) * DT)

    return Entry("OpenSim Millard2012", n, step)


def mujoco_entry(n: int) -> Entry:
    """n <muscle> actuators, each on its own slide joint; qpos and qvel set to the length
    and its rate before each mj_step (outside the timing)."""
    import mujoco

    p = load_parameter_set(PARAMS)
    ref = p.si("reference_length")
    bodies = "".join(f'<body name="b{i}"><joint name="j{i}" type="slide" axis="1 0 0"/>'
                     f'<geom type="sphere" size="0.01" mass="0.01" contype="0" conaffinity="0"/></body>'
                     for i in range(n))
    muscles = "".join(f'<muscle name="m{i}" joint="j{i}" force="{p.si("max_isometric_force")}" '
                      f'lengthrange="{ref - 0.01} {ref + 0.01}" ctrllimited="true" ctrlrange="0 1"/>'
                      for i in range(n))
    xml = (f'<mujoco><option timestep="{DT}" gravity="0 0 0"/><worldbody>{bodies}</worldbody>'
           f"<actuator>{muscles}</actuator></mujoco>")
    model = mujoco.MjModel.from_xml_string(xml)
    data = mujoco.MjData(model)
    data.ctrl[:] = 1.0
    base = np.full(n, ref)

    def prepare(k):
        data.qpos[:] = length_at(k, base)
        data.qvel[:] = AMPLITUDE * 2 * np.pi * FREQUENCY * np.cos(2 * np.pi * FREQUENCY * k * DT)

    def step(k):
        mujoco.mj_step(model, data)

    return Entry(f"MuJoCo {mujoco.__version__} muscle", n, step, prepare)


def median_step(entry: Entry, seconds: float, min_steps: int, start: int) -> tuple[float, int]:
    samples = []
    k = start
    t_end = time.perf_counter() + seconds
    while time.perf_counter() < t_end or len(samples) < min_steps:
        entry.prepare(k)
        t0 = time.perf_counter()
        entry.step(k)
        samples.append(time.perf_counter() - t0)
        k += 1
    return float(np.median(samples)), k


def versions() -> dict[str, str]:
    import numba

    out = {"python": platform.python_version(), "numpy": np.__version__, "numba": numba.__version__}
    for name in ("opensim", "mujoco"):
        try:
            module = __import__(name)
            out[name] = str(getattr(module, "__version__", "?"))
        except ImportError:
            out[name] = "not installed"
    return out


def cpu_model() -> str:
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.machine()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--sizes", type=int, nargs="+", default=[1, 100, 1000, 10000])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=0.2, help="time per figure per round [s]")
    parser.add_argument("--opensim-max", type=int, default=100,
                        help="largest N for OpenSim (its step grows faster than N: 35 ms at 100)")
    parser.add_argument("--numpy-max", type=int, default=10000, help="largest N for the numpy reference path")
    parser.add_argument("--engines", nargs="+", choices=ENGINES, default=list(ENGINES),
                        help="what to measure besides the compiled models (always measured: the ratios' baseline)")
    args = parser.parse_args()

    entries: list[Entry] = []
    for n in args.sizes:
        for kind, topology, ce_law in MODELS:
            entries.append(our_model(kind, topology, ce_law, n, compiled=True))
        if "numpy" in args.engines and n <= args.numpy_max:
            for kind, topology, ce_law in MODELS:
                entries.append(our_model(kind, topology, ce_law, n, compiled=False))
        if "mujoco" in args.engines:
            entries.append(mujoco_entry(n))
        if "opensim" in args.engines and n <= args.opensim_max:
            entries.append(opensim_entry(n))
    os.environ.pop("WFM_KERNELS", None)

    counters = {id(e): 0 for e in entries}
    rounds: dict[tuple[str, int], list[float]] = {}
    for e in entries:  # warm-up: compiled code loaded, caches filled
        counters[id(e)] = median_step(e, 0.02, 3, 0)[1]
    for _ in range(args.rounds):
        for e in entries:
            seconds, counters[id(e)] = median_step(e, args.seconds, 3, counters[id(e)])
            rounds.setdefault((e.name, e.n), []).append(seconds)
    figures = {key: float(np.median(v)) for key, v in rounds.items()}

    names = list(dict.fromkeys(e.name for e in entries))
    print(f"# bench_step {time.strftime('%Y-%m-%d')}, {cpu_model()}, {os.cpu_count()} CPUs, "
          + ", ".join(f"{k} {v}" for k, v in versions().items()))
    print(f"# ns per muscle-step (x ratio to {BASELINE} at the same N); median of {args.rounds} rounds")
    print("| model | " + " | ".join(f"N={n}" for n in args.sizes) + " |")
    print("|---|" + "---|" * len(args.sizes))
    for name in names:
        cells = []
        for n in args.sizes:
            if (name, n) not in figures:
                cells.append("not run")
                continue
            per = figures[(name, n)] / n * 1e9
            cells.append(f"{per:,.0f} (x{figures[(name, n)] / figures[(BASELINE, n)]:.2f})")
        print(f"| {name} | " + " | ".join(cells) + " |")
    for (name, n), seconds in figures.items():
        print(json.dumps({"bench": "step", "engine": name, "n_muscles": n, "step_s": seconds,
                          "per_muscle_step_ns": seconds / n * 1e9,
                          "ratio_to_wfm_exp": seconds / figures[(BASELINE, n)],
                          "rounds_s": rounds[(name, n)]}))
    if 1000 in args.sizes:
        base = figures[(BASELINE, 1000)] / 1000 * 1e9
        print(json.dumps({"bench": "step_summary", "wfm_exp_ns_at_1000": base,
                          "x_c_figure": base / C_FIGURE_NS,
                          **{f"{name}_x_wfm_exp_at_1000": figures[(name, 1000)] / figures[(BASELINE, 1000)]
                             for name in names if (name, 1000) in figures}}))


if __name__ == "__main__":
    main()
