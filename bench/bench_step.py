"""Cost of one real-time step (dt = 1 ms) per muscle, for every model, N = 1, 100, 1000.

Measured side by side in one run; ratios are against wfm-exp (parallel) at the same N.
Prints a table and one JSON line per figure. Run: .venv/bin/python bench/bench_step.py
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np

from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set

ROOT = Path(__file__).resolve().parents[1]
PARAMS = ROOT / "config" / "parameter_sets" / "herzog_leonard2002_cat_soleus.yaml"
VARIANTS = [("wfm-exp", "parallel"), ("wfm-exp", "literal"), ("wfm-linear", "parallel"),
            ("series-titin", None), ("hill", None)]
DT = 1e-3


def time_steps(model, n: int, min_seconds: float) -> float:
    """Median wall time [s] of one step of n muscles, during an active stretch-shorten cycle."""
    ref = model.p["reference_length"]
    lengths = ref + np.linspace(-2e-3, 2e-3, n)
    state = model.initial_state(1.0, lengths)
    activation = np.ones(n)
    samples = []
    t_end = time.perf_counter() + min_seconds
    k = 0
    while time.perf_counter() < t_end or len(samples) < 20:
        length = lengths + 3e-3 * np.sin(2 * np.pi * 2.0 * k * DT)  # 2 Hz, 3 mm: ramps both ways
        t0 = time.perf_counter()
        state = model.step(state, activation, length, DT)
        samples.append(time.perf_counter() - t0)
        k += 1
    assert np.isfinite(state).all()
    return float(np.median(samples))


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--sizes", type=int, nargs="+", default=[1, 100, 1000])
    parser.add_argument("--seconds", type=float, default=1.0, help="time per measurement [s]")
    args = parser.parse_args()
    params = load_parameter_set(PARAMS)
    results = {}
    for n in args.sizes:
        for kind, topology in VARIANTS:
            model = make_model(kind, params, topology=topology)
            results[(kind, topology, n)] = time_steps(model, n, args.seconds)
    print(f"# {platform.processor() or platform.machine()}, {platform.python_version()}, numpy {np.__version__}")
    print(f"{'model':<22}" + "".join(f"{'N=' + str(n):>26}" for n in args.sizes))
    for kind, topology in VARIANTS:
        name = f"{kind} ({topology})" if topology else kind
        cells = []
        for n in args.sizes:
            per = results[(kind, topology, n)] / n * 1e6
            base = results[("wfm-exp", "parallel", n)] / n * 1e6
            cells.append(f"{per:11.2f} us/muscle x{per / base:5.2f}")
        print(f"{name:<22}" + "".join(f"{c:>26}" for c in cells))
    for (kind, topology, n), seconds in results.items():
        print(json.dumps({"bench": "step", "model": kind, "topology": topology, "n_muscles": n,
                          "step_s": seconds, "per_muscle_step_us": seconds / n * 1e6,
                          "ratio_to_wfm_exp": seconds / results[("wfm-exp", "parallel", n)]}))


if __name__ == "__main__":
    main()
