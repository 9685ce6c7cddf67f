"""The impedance part of a joint fit's Jacobian, batched against one vector at a time,
measured side by side in one run.

A joint fit (`wfm fit --impedance-targets`) measures K and B under Kirsch et al. 1994's
perturbation at each target force for every parameter vector of every finite-difference
Jacobian. `ImpedanceObjective.measure` runs all vectors and forces as one batch of
muscles; the baseline calls it once per vector (as the objective did before it was
batched). Both give the same numbers to the bit (checked here, and in
tests/core/test_joint_fit.py). The set: the damped form with Hill's curvature fitted,
its sessions as sessions (the vectors of one Jacobian: the set's own and one step in
each of its search coordinates), at the fit's default five forces.

Run: bash scripts/bench.sh bench/bench_joint.py [--rounds 5]
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import numpy as np

from wfm_core.evaluation import load_experiments
from wfm_core.fitting import (
    JACOBIAN_STEP,
    SESSION_PARAMETERS,
    BatchedSimulator,
    ImpedanceObjective,
    search_labels,
    split_label,
)
from wfm_core.impedance import kirsch_targets
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set

ROOT = Path(__file__).resolve().parents[1]
SET = (ROOT / "config" / "parameter_sets" / "fitted" /
       "wfm-linear_parallel_ce_memory_and_titin_slow_pool_and_damped_viscoelastic_tendon_per_session"
       "_fitted_fv_curvature.yaml")
DATA = ROOT / "data" / "herzog_leonard_2002"
FORCES_N = (1.0, 3.0, 5.0, 9.0, 11.0)  # `wfm fit --impedance-forces`' default


def jacobian_rows(sim: BatchedSimulator, params) -> np.ndarray:
    x0 = np.array([c.to_unit(params.si(split_label(n)[0])) for n, c in zip(sim.names, sim.coords)])
    steps = np.where(x0 + JACOBIAN_STEP <= 1.0, JACOBIAN_STEP, -JACOBIAN_STEP)
    return np.vstack([x0] + [x0 + np.eye(x0.size)[i] * steps[i] for i in range(x0.size)])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--vectors", type=int, default=0, help="the first N vectors of the Jacobian only (0: all)")
    args = ap.parse_args()
    params = load_parameter_set(SET)
    files = [str(DATA / "dataHerzogLeonard2002Figure7A.csv"), str(DATA / "dataHerzogLeonard2002Figure7C.csv")]
    experiments = [e for e in load_experiments(files) if e.trial.id in ("7A/44", "7C/60")]
    model = make_model("wfm-linear", params)
    names = search_labels(params.free_parameters(model.required_parameters), SESSION_PARAMETERS, experiments)
    sim = BatchedSimulator("wfm-linear", params, names, experiments, None, 1e-3)
    objective = ImpedanceObjective(sim, kirsch_targets(ROOT / "data" / "kirsch_1994", FORCES_N), 1.0)
    rows = jacobian_rows(sim, params)
    rows = rows[:args.vectors] if args.vectors > 0 else rows
    objective.measure(rows[:2])  # compile and warm both paths' caches before timing
    batched, alone = [], []
    for _ in range(args.rounds):
        t0 = time.perf_counter()
        together = objective.measure(rows)
        batched.append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        each = [objective.measure(rows[i:i + 1]) for i in range(rows.shape[0])]
        alone.append(time.perf_counter() - t0)
    for part in range(3):
        if not np.array_equal(together[part], np.vstack([e[part] for e in each])):
            raise SystemExit("batched and one-at-a-time impedances differ: a bug")
    b, a = np.array(batched), np.array(alone)
    print(f"impedance part of one Jacobian: {rows.shape[0]} parameter vectors x {len(FORCES_N)} forces, "
          f"{args.rounds} rounds, load average {os.getloadavg()[0]:.2f} at the end")
    print(f"  one vector at a time  median {np.median(a):6.2f} s  (min {a.min():.2f}, max {a.max():.2f})")
    print(f"  batched               median {np.median(b):6.2f} s  (min {b.min():.2f}, max {b.max():.2f})")
    print(f"  batched / one at a time  {np.median(b) / np.median(a):.2f}x; the same numbers to the bit")


if __name__ == "__main__":
    main()
