"""wfm uncertainty's engine, measured side by side in one run: a bootstrap of --n fits
(default 200) as a serial loop in this process, then on a LocalCluster of 1 and of 2
worker processes (wfm_core.uncertainty.run_job, Dask distributed), the same job each
time; plus the scheduling overhead per task (the same number of empty tasks on 2
workers). Checks that the three give the same intervals, and prints the expected wall
time on a 64-core cluster with its arithmetic.

The problem: wfm-exp (parallel) with titin_exp_rate and ce_damping free (the rest of
the cat soleus set held), fitted to the Herzog & Leonard 7A session, --max-evals 20.
Run: bash scripts/bench.sh bench/bench_uncertainty.py [--n 200]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time
from pathlib import Path

import yaml

from wfm_core import uncertainty as u
from wfm_core.cluster import connect, warm_model
from wfm_core.evaluation import load_experiments
from wfm_core.parameters import parameter_set_from_document
from wfm_core.resources import CAT_SOLEUS_SET, HERZOG_LEONARD_FILES

FREE = ("titin_exp_rate", "ce_damping")
CAT = CAT_SOLEUS_SET
SESSION = HERZOG_LEONARD_FILES[0]  # 7A


def empty_task(index: int) -> dict:
    return {"index": index}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--n", type=int, default=200, help="bootstrap fits per configuration")
    parser.add_argument("--max-evals", type=int, default=20)
    args = parser.parse_args()
    doc = yaml.safe_load(CAT.read_text())
    for name, entry in doc["parameters"].items():
        entry["fit"] = name in FREE
    params = parameter_set_from_document(doc, str(CAT))
    problem = u.Problem("wfm-exp", params, load_experiments([str(SESSION)]), "parallel", 1e-3, args.max_evals)
    point = u.point_fit(problem)
    folder = Path(tempfile.mkdtemp(prefix="bench_uncertainty_"))
    rows, summaries = [], {}

    def job():
        return u.plan(problem, point, "bootstrap", args.n, 0, [], 0, {"bench": "uncertainty", "n": args.n})

    for label, workers in (("serial loop, this process", None), ("LocalCluster, 1 worker", 1),
                           ("LocalCluster, 2 workers", 2)):
        client = None if workers is None else connect(
            None, workers, warm=lambda: warm_model("wfm-exp", params, "parallel"))
        try:
            j = job()
            t0 = time.perf_counter()
            u.run_job(j, client, folder / f"{workers}.json", stream=None)
            wall = time.perf_counter() - t0
        finally:
            if client is not None:
                client.close()
        summaries[label] = u.summarise(problem, point, j, "bootstrap")
        rows.append({"figure": "bootstrap_wall_time", "configuration": label, "fits": args.n, "wall_s": wall})
    serial = rows[0]["wall_s"]
    for r in rows:
        r["speed_up"] = serial / r["wall_s"]
    same = all(s == summaries[rows[0]["configuration"]] for s in summaries.values())

    client = connect(None, 2)
    try:
        t0 = time.perf_counter()
        futures = [client.submit(empty_task, i, pure=False) for i in range(args.n)]
        client.gather(futures)
        overhead = (time.perf_counter() - t0) / args.n
    finally:
        client.close()
    per_fit = serial / args.n
    cores = 64
    rounds = -(-args.n // cores)
    # Rounds of fits in parallel, plus every task's scheduling overhead taken as serial
    # (the scheduler handles tasks one by one): an upper estimate.
    expected = rounds * per_fit + overhead * args.n

    print(f"# wfm uncertainty bench, {time.strftime('%Y-%m-%d')}, {platform.machine()}, {os.cpu_count()} CPUs, "
          f"Python {platform.python_version()}; {args.n} fits of {', '.join(FREE)} (budget {args.max_evals})")
    print("| configuration | wall time | speed-up over the serial loop |\n|---|---|---|")
    for r in rows:
        print(f"| {r['configuration']} | {r['wall_s']:.1f} s | {r['speed_up']:.2f}x |")
    print(f"\nsame intervals in all three: {same}")
    print(f"scheduling overhead per task (2 workers, empty tasks): {overhead * 1e3:.2f} ms")
    print(f"expected on {cores} cores: ceil({args.n} / {cores}) = {rounds} rounds x {per_fit:.2f} s a fit + "
          f"{args.n} tasks x {overhead * 1e3:.2f} ms of scheduling = {expected:.1f} s, plus the workers' start "
          "(each compiles or loads the physics once)")
    for r in rows:
        print(json.dumps(r))
    print(json.dumps({"figure": "task_overhead", "workers": 2, "overhead_ms": overhead * 1e3}))
    print(json.dumps({"figure": "expected_64_cores", "wall_s": expected, "same_intervals": same}))


if __name__ == "__main__":
    main()
