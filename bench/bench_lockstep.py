"""The body loop over ROS in lockstep (python -m wfm_ros.body_loop --lockstep): how many
seconds of body time it runs per second of wall time, on MyoSuite's elbow (2 ms steps,
six of our muscles in one muscle_node, joint_controller; 60 to 90 deg) or with `--body
leg` its legs (`osl` from `stand`, 1 ms steps, the left knee's ten muscles ours: the
hamstrings and gastrocnemii flex it, the vasti and rectus femoris extend it; 11.5 to 20
deg while the unheld body falls onto the floor; each actuator's own passive curve), in
one run:

  controller in lockstep   the body waits for each step's controller command, then for
                           the muscles' answer (two round trips a step: the default)
  muscles only             the body waits for the muscles' answer alone; the
                           controller runs behind on its own
  exchange every 5 steps   as the first, the forces held over 5 steps (10 ms) per
                           exchange (`--exchange-every 5`)

Beside each: where the joint settled (mean error from the target and spread over the
last second), what the speed costs the loop.

Real time is 1x by construction. Rows alternate over rounds (a shared 2-vCPU VM:
interleaving keeps slow spells from landing on one row); each figure is the median over
rounds with the spread (min-max). The load average is printed with the figures.

Run: bash scripts/bench.sh bench/bench_lockstep.py [--body elbow|leg] [--rounds 5] [--seconds 4]
"""

from __future__ import annotations

import argparse
import json
import math
import os

import numpy as np

from wfm_core.resources import DEFAULT_MODEL, DEFAULT_PARAMETER_SET
from wfm_ros.body_loop import body_loop

# name: (the body waits for the controller's command, MuJoCo steps per exchange)
CONFIGS = {"controller in lockstep": (True, 1), "muscles only": (False, 1), "exchange every 5 steps": (True, 5)}
# body_loop's arguments per body; start and target in degrees
BODIES = {
    "elbow": {"body": "myoelbow", "joint": "r_elbow_flex", "start": 60.0, "target": 90.0,
              "model": "wfm-exp", "params": "parameter_sets/fitted/wfm-exp_parallel.yaml"},
    # The product's default muscle, whose series element is a tendon: the papers' linear
    # spring pushes when the falling knee shortens the vasti faster than their CE follows.
    "leg": {"body": "osl", "keyframe": "stand", "joint": "knee_angle_l", "start": 11.5, "target": 20.0,
            "flexors": ["bflh_l", "bfsh_l", "semimem_l", "semiten_l", "gaslat_l", "gasmed_l"],
            "extensors": ["vasmed_l", "vaslat_l", "vasint_l", "recfem_l"], "passive": "body",
            "model": DEFAULT_MODEL, "params": DEFAULT_PARAMETER_SET},
}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--seconds", type=float, default=4.0, help="body time per run [s]")
    parser.add_argument("--model", help="muscle model (default: the body's in BODIES)")
    parser.add_argument("--params", help="parameter set (default: the body's in BODIES)")
    parser.add_argument("--json", action="store_true", help="the figures as JSON lines")
    parser.add_argument("--body", choices=sorted(BODIES), default="elbow")
    args = parser.parse_args(argv)
    if args.rounds < 1 or not (math.isfinite(args.seconds) and args.seconds > 0):
        parser.error("--rounds >= 1 and --seconds > 0")
    loop = dict(BODIES[args.body])
    start, target = loop.pop("start"), loop.pop("target")
    body_model, body_params = loop.pop("model"), loop.pop("params")
    model, params = args.model or body_model, args.params or body_params
    step_ms = {"elbow": 2.0, "leg": 1.0}[args.body]
    factors: dict[str, list[float]] = {name: [] for name in CONFIGS}
    settled: dict[str, list[tuple[float, float]]] = {name: [] for name in CONFIGS}
    load_before = os.getloadavg()
    for r in range(args.rounds):
        order = list(CONFIGS) if r % 2 == 0 else list(CONFIGS)[::-1]
        for name in order:
            commands, every = CONFIGS[name]
            result = body_loop(model, params, **loop, start=math.radians(start), target=math.radians(target),
                               seconds=args.seconds, lockstep=True, lockstep_commands=commands,
                               exchange_every=every)
            factors[name].append(result.real_time_factor)
            settled[name].append(tuple(math.degrees(x) for x in result.settled(math.radians(target))))
    load_after = os.getloadavg()
    print(f"load average {load_before[0]:.2f} before, {load_after[0]:.2f} after; {args.rounds} rounds of "
          f"{args.seconds:g} s of body time, {loop['body']} ({loop['joint']}, {start:g} to {target:g} deg), "
          f"{model} ({params})")
    print(f"{'config':<24} {'x real time (median)':>21} {'spread':>13} {f'wall ms per {step_ms:g} ms step':>22} "
          f"{'error [deg]':>12} {'spread [deg]':>13}")
    for name, values in factors.items():
        v = np.asarray(values)
        med = float(np.median(v))
        error, sway = np.median(np.asarray(settled[name]), axis=0)
        print(f"{name:<24} {med:>21.2f} {v.min():>6.2f}-{v.max():<6.2f} {step_ms / med:>22.2f} {error:>+12.2f} "
              f"{sway:>13.2f}")
        if args.json:
            print(json.dumps({"figure": "lockstep_real_time_factor", "body": args.body, "config": name, "median": med,
                              "min": float(v.min()), "max": float(v.max()), "rounds": args.rounds,
                              "error_deg": float(error), "spread_deg": float(sway)}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
