"""A gymnasium task (wfm_core.envs: the elbow pose task, or with --task leg the legs'
standing task) with our titin muscles against the same task with MuJoCo's own
muscles, in one run: environment steps per second (each step 10 MuJoCo steps: 20 ms
simulated for the elbow, 10 ms for the legs) for one environment and for a
synchronous vector of N (gymnasium's SyncVectorEnv: one process, environments stepped
in turn), random actions from a fixed seed, episodes reset as they end.

Rows are interleaved over rounds (a shared 2-vCPU VM: interleaving keeps slow spells
from landing on one row); each figure is the median over rounds with the spread
(min-max), and the ratio against MuJoCo's muscles at the same N. The load average is
printed with the figures.

Run: bash scripts/bench.sh bench/bench_env.py [--task elbow|leg] [--envs 1 16] [--steps 300] [--rounds 5]
"""

from __future__ import annotations

import argparse
import json
import os
import time

import gymnasium as gym
import numpy as np

import wfm_core.envs  # noqa: F401  (registers the wfm/ ids)

TASKS = {"elbow": {"titin": "wfm/ElbowPose-v0", "mujoco": "wfm/ElbowPoseMuJoCo-v0"},
         "leg": {"titin": "wfm/LegStand-v0", "mujoco": "wfm/LegStandMuJoCo-v0"}}


def steps_per_second(env_id: str, n: int, steps: int, seed: int = 0) -> float:
    """Vector steps of `n` environments per second times n: environment steps per second."""
    envs = gym.make_vec(env_id, num_envs=n, vectorization_mode="sync")
    rng = np.random.default_rng(seed)
    envs.reset(seed=seed)
    space = envs.single_action_space
    actions = rng.uniform(space.low, space.high, (steps, n, space.shape[0]))
    envs.step(actions[0])  # warm: the first step loads compiled code
    t0 = time.perf_counter()
    for k in range(1, steps):
        envs.step(actions[k])  # an ended episode resets itself (autoreset)
    elapsed = time.perf_counter() - t0
    envs.close()
    return (steps - 1) * n / elapsed


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--task", choices=sorted(TASKS), default="elbow")
    parser.add_argument("--envs", type=int, nargs="+", default=[1, 16], help="vector sizes")
    parser.add_argument("--steps", type=int, default=300, help="vector steps timed per round")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--json", action="store_true", help="the figures as JSON on the last line")
    args = parser.parse_args(argv)
    if args.steps < 2 or args.rounds < 1 or min(args.envs) < 1:
        parser.error("--steps >= 2, --rounds >= 1 and every --envs >= 1")
    ids = TASKS[args.task]
    samples: dict[tuple[str, int], list[float]] = {(m, n): [] for n in args.envs for m in ids}
    load_before = os.getloadavg()
    for r in range(args.rounds):
        order = list(samples)
        for key in order if r % 2 == 0 else order[::-1]:
            samples[key].append(steps_per_second(ids[key[0]], key[1], args.steps, seed=r))
    load_after = os.getloadavg()
    simulated_ms = {"elbow": 20, "leg": 10}[args.task]
    print(f"{args.task} ({ids['titin']}): load average {load_before[0]:.2f} before, {load_after[0]:.2f} after; "
          f"{args.rounds} rounds of {args.steps} vector steps; an env step is 10 MuJoCo steps ({simulated_ms} ms "
          "simulated)")
    print(f"{'muscles':<8} {'envs':>5} {'env steps/s (median)':>21} {'spread':>17} {'vs MuJoCo muscles':>18}")
    figures = {}
    for n in args.envs:
        base = float(np.median(samples["mujoco", n]))
        for m in ids:
            v = np.asarray(samples[m, n])
            med = float(np.median(v))
            figures[f"{m}_{n}"] = med
            print(f"{m:<8} {n:>5} {med:>21.0f} {v.min():>8.0f}-{v.max():<8.0f} {med / base:>17.2f}x")
    if args.json:
        print(json.dumps(figures))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
