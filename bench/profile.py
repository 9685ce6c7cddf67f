"""Where the time goes: the profiling figures docs/performance.md points to.

  evaluations  residual evaluations per step of each model's solves (the physics run
               uncompiled, NUMBA_DISABLE_JIT=1, to count calls: the same source)
  dispatch     one compiled step of one muscle: through model.step, and the physics'
               loop called directly (the numba dispatch alone)
  node         muscle_node in-process, no DDS: a 1000-muscle tick and inputs callback,
               and, for one input-stepped muscle, callback start to the `force` publish
  memory       peak resident memory after rclpy, after importing numba, after loading
               the compiled physics; and one full garbage collection before gc.freeze

Each prints one JSON line per figure. Run: bash scripts/bench.sh bench/profile.py WHAT
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CAT = ROOT / "config" / "parameter_sets" / "herzog_leonard2002_cat_soleus.yaml"
FITTED = ROOT / "config" / "parameter_sets" / "fitted" / "wfm-exp_parallel.yaml"
VARIANTS = [("wfm-exp", "parallel"), ("wfm-exp", "literal"), ("hill", None), ("series-titin", None)]


def emit(**figure) -> None:
    print(json.dumps(figure), flush=True)


def oscillation(model, steps, started, n=1):
    """The bench_step inputs: full activation, 3 mm at 2 Hz around the reference length;
    started() is called once the equilibrium is found (its steps are not counted)."""
    import numpy as np

    ref = model.p["reference_length"] + np.zeros(n)
    state = model.initial_state(1.0, ref)
    started()
    for k in range(steps):
        state = model.step(state, np.ones(n), ref + 3e-3 * np.sin(2 * np.pi * 2.0 * k * 1e-3), 1e-3)


# The residuals each model's step evaluates (series-titin: eq. 4's balance, evaluated
# once per iteration of the 2-D Newton and of the nested solves).
RESIDUALS = {"wfm-exp": ("_parallel_residual", "_literal_residual"), "hill": ("_residual",),
             "series-titin": ("_titin_balance",)}


def evaluations() -> None:
    if os.environ.get("NUMBA_DISABLE_JIT") != "1":  # counting calls needs the uncompiled physics
        subprocess.run([sys.executable, "-m", "bench.profile", "evaluations"], cwd=ROOT, check=True,
                       env={**os.environ, "NUMBA_DISABLE_JIT": "1"})
        return
    from wfm_core.models import make_model
    from wfm_core.parameters import load_parameter_set

    count = [0]

    def reset():
        count[0] = 0

    def counting(function):
        def counted(*args):
            count[0] += 1
            return function(*args)
        return counted

    params = load_parameter_set(CAT)
    steps = 300
    for kind, topology in VARIANTS:
        model = make_model(kind, params, topology=topology)
        originals = {name: getattr(model.physics, name) for name in RESIDUALS[kind]}
        for name, function in originals.items():
            setattr(model.physics, name, counting(function))
        oscillation(model, steps, reset)
        for name, function in originals.items():
            setattr(model.physics, name, function)
        emit(figure="residual_evaluations_per_step", model=kind, topology=topology, value=count[0] / steps)


def dispatch() -> None:
    import numpy as np

    from wfm_core.models import make_model
    from wfm_core.parameters import load_parameter_set

    model = make_model("wfm-exp", load_parameter_set(CAT))
    state = model.initial_state(1.0, np.full(1, 0.0733))
    a, length = np.ones(1), np.full(1, 0.0733)
    out = np.empty_like(state)
    decay = model._decay_for(1e-3)
    for label, call in (("model.step", lambda: model.step(state, a, length, 1e-3)),
                        ("physics loop called directly", lambda: model.physics.step(
                            state, a, length, 1e-3, model.records, decay, model.variant, out))):
        for _ in range(1000):
            call()
        times = []
        for _ in range(20000):
            t0 = time.perf_counter()
            call()
            times.append(time.perf_counter() - t0)
        emit(figure="one_muscle_step_us", path=label, median_us=float(np.median(times)) * 1e6)


def node() -> None:
    import array

    import numpy as np
    import rclpy
    from rclpy.context import Context
    from rclpy.parameter import Parameter
    from std_msgs.msg import Float64, Float64MultiArray

    from wfm_ros.muscle_node import MuscleNode

    context = Context()
    rclpy.init(context=context)
    n = 1000
    big = MuscleNode(context=context, parameter_overrides=[
        Parameter("muscles", value=[f"m{i}" for i in range(n)]), Parameter("per_muscle_topics", value=False)])
    values = array.array("d")
    values.frombytes(np.concatenate([np.ones(n), np.full(n, 0.0733)]).tobytes())
    msg = Float64MultiArray(data=values)
    for _ in range(200):
        big._on_inputs(msg)
        big._on_tick()
    for label, call in (("tick", big._on_tick), ("inputs_callback", lambda: big._on_inputs(msg))):
        t0 = time.perf_counter()
        for _ in range(2000):
            call()
        emit(figure="node_1000_muscles_us", part=label, mean_us=(time.perf_counter() - t0) / 2000 * 1e6)
    model = big.muscles.model
    state = big.muscles.state
    for label, call in (("model step", lambda: model.step(state, np.ones(n), np.full(n, 0.0733), 1e-3)),
                        ("outputs", lambda: model.outputs(state, np.full(n, 0.0733)))):
        t0 = time.perf_counter()
        for _ in range(2000):
            call()
        emit(figure="node_1000_muscles_us", part=label, mean_us=(time.perf_counter() - t0) / 2000 * 1e6)
    one = MuscleNode(node_name="one", context=context, parameter_overrides=[
        Parameter("step_on", value="input"), Parameter("aggregate_topics", value=False)])
    force_pub = one.outputs.scalars[0]["force"]
    marks = []
    publish = force_pub.publish
    force_pub.publish = lambda m: (marks.append(time.perf_counter()), publish(m))
    callback = one._scalar_callback("activation", 0)
    starts = []
    for k in range(3000):
        starts.append(time.perf_counter())
        callback(Float64(data=(k % 997 + 1) / 1000))
    emit(figure="input_stepped_callback_to_force_publish_us",
         median_us=float(np.median(np.array(marks[-2000:]) - np.array(starts[-2000:]))) * 1e6)
    big.destroy_node()
    one.destroy_node()
    rclpy.shutdown(context=context)


def memory() -> None:
    import gc

    def peak_mib() -> float:
        return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024

    import numpy as np

    import wfm_ros.muscle_node  # noqa: F401  (rclpy and the node module; no numba yet)
    emit(figure="peak_rss_mib", stage="rclpy and the node module", value=peak_mib())
    import numba  # noqa: F401
    emit(figure="peak_rss_mib", stage="numba imported", value=peak_mib())
    from wfm_core.models import make_model
    from wfm_core.parameters import load_parameter_set

    model = make_model("wfm-exp", load_parameter_set(FITTED))
    state = model.initial_state(1.0, np.full(1000, 0.0733))
    model.outputs(state, 0.0733)
    emit(figure="peak_rss_mib", stage="physics loaded, 1000 muscles", value=peak_mib())
    t0 = time.perf_counter()
    gc.collect()
    emit(figure="full_gc_ms", objects=len(gc.get_objects()), value=(time.perf_counter() - t0) * 1e3)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("what", choices=["evaluations", "dispatch", "node", "memory"])
    {"evaluations": evaluations, "dispatch": dispatch, "node": node, "memory": memory}[parser.parse_args().what]()


if __name__ == "__main__":
    main()
