"""The body loop over ROS in lockstep (python -m wfm_ros.body_loop --lockstep): how many
seconds of body time it runs per second of wall time, MyoSuite's elbow (2 ms steps, six
of our muscles in one muscle_node, joint_controller), in one run:

  controller in lockstep   the body waits for each step's controller command, then for
                           the muscles' answer (two round trips a step: the default)
  muscles only             the body waits for the muscles' answer alone; the
                           controller runs behind on its own
  exchange every 5 steps   as the first, the forces held over 5 steps (10 ms) per
                           exchange (`--exchange-every 5`)

Beside each: where the elbow settled (mean error from the 90 deg target and spread
over the last second, from 60 deg), what the speed costs the loop.

Real time is 1x by construction. Rows alternate over rounds (a shared 2-vCPU VM:
interleaving keeps slow spells from landing on one row); each figure is the median over
rounds with the spread (min-max). The load average is printed with the figures.

Run: bash scripts/bench.sh bench/bench_lockstep.py [--rounds 5] [--seconds 4]
"""

from __future__ import annotations

import argparse
import json
import math
import os

import numpy as np

from wfm_ros.body_loop import body_loop

# name: (the body waits for the controller's command, MuJoCo steps per exchange)
CONFIGS = {"controller in lockstep": (True, 1), "muscles only": (False, 1), "exchange every 5 steps": (True, 5)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=4.0, help="body time per run [s]")
    parser.add_argument("--model", default="wfm-exp")
    parser.add_argument("--params", default="parameter_sets/fitted/wfm-exp_parallel.yaml")
    parser.add_argument("--json", action="store_true", help="the figures as JSON lines")
    args = parser.parse_args(argv)
    if args.rounds < 1 or not (math.isfinite(args.seconds) and args.seconds > 0):
        parser.error("--rounds >= 1 and --seconds > 0")
    factors: dict[str, list[float]] = {name: [] for name in CONFIGS}
    settled: dict[str, list[tuple[float, float]]] = {name: [] for name in CONFIGS}
    load_before = os.getloadavg()
    for r in range(args.rounds):
        order = list(CONFIGS) if r % 2 == 0 else list(CONFIGS)[::-1]
        for name in order:
            commands, every = CONFIGS[name]
            result = body_loop(args.model, args.params, start=math.radians(60.0), target=math.radians(90.0),
                               seconds=args.seconds, lockstep=True, lockstep_commands=commands,
                               exchange_every=every)
            factors[name].append(result.real_time_factor)
            settled[name].append(tuple(math.degrees(x) for x in result.settled(math.radians(90.0))))
    load_after = os.getloadavg()
    print(f"load average {load_before[0]:.2f} before, {load_after[0]:.2f} after; {args.rounds} rounds of "
          f"{args.seconds:g} s of body time, myoelbow, {args.model} ({args.params})")
    print(f"{'config':<24} {'x real time (median)':>21} {'spread':>13} {'wall ms per 2 ms step':>22} "
          f"{'error [deg]':>12} {'spread [deg]':>13}")
    for name, values in factors.items():
        v = np.asarray(values)
        med = float(np.median(v))
        error, sway = np.median(np.asarray(settled[name]), axis=0)
        print(f"{name:<24} {med:>21.2f} {v.min():>6.2f}-{v.max():<6.2f} {2.0 / med:>22.2f} {error:>+12.2f} "
              f"{sway:>13.2f}")
        if args.json:
            print(json.dumps({"figure": "lockstep_real_time_factor", "config": name, "median": med,
                              "min": float(v.min()), "max": float(v.max()), "rounds": args.rounds,
                              "error_deg": float(error), "spread_deg": float(sway)}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
