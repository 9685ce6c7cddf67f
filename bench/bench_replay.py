"""Replay speed through ROS: simulated seconds per wall second for the Herzog & Leonard
(2002) Fig. 7 protocol (twelve trials, 166.7 s of trial time), replayed through the
three nodes and recorded to a bag exactly as the main job does (wfm_ros.replay), in one
run, side by side:

  lockstep      one sample per message and one message in flight: every 1 ms sample
                waits for the muscle node's record before the next goes out;
  batched       the replay's defaults: samples_per_message samples per message, up to
                messages_in_flight messages ahead of the muscle's answer.

Speed counts from the first trial's start to the protocol's end (node start-up is
reported apart). Every bag is checked whole: each trial's samples all recorded once.
Prints a table and one JSON line per configuration.

Run: bash scripts/bench.sh bench/bench_replay.py [--lockstep-trials 7A/50 ...]
"""

from __future__ import annotations

import argparse
import json
import platform
import tempfile
import time
from pathlib import Path

from wfm_core import bags
from wfm_core.protocols import load_protocol
from wfm_ros.replay import replay
from wfm_ros.runtime.paths import resolve_config

MODEL, PARAMS = "wfm-exp", "parameter_sets/fitted/wfm-exp_parallel.yaml"
PROTOCOL = "protocols/herzog_leonard_2002_fig7.yaml"
CONFIGS = {"lockstep": (1, 1), "batched": (100, 4)}  # (samples per message, messages in flight)


def check_whole(bag: Path, trials: list[str], protocol_path: str = PROTOCOL) -> int:
    """Samples recorded; raises unless every replayed trial has all its samples, once."""
    protocol = load_protocol(resolve_config(protocol_path))
    series = bags.state_series(bag, "/states")
    markers = {m["trial"]: m for m in bags.trial_markers(bag)}
    total = 0
    for trial_id in trials:
        trial = protocol.trial(trial_id)
        expected = int(round(trial.duration * protocol.sample_rate)) + 1
        got = int(bags.within_trial(series["time"], markers[trial_id]).sum())
        if got != expected:
            raise RuntimeError(f"{bag}: trial {trial_id}: {got} samples recorded, {expected} expected")
        total += got
    return total


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lockstep-trials", nargs="+",
                        help="replay only these trials in lockstep (default: all; it takes minutes)")
    parser.add_argument("--trials", nargs="+", help="replay only these trials batched (default: all)")
    parser.add_argument("--protocol", default=PROTOCOL,
                        help=f"protocol to replay (default {PROTOCOL}; config/ paths resolve as the nodes' do)")
    args = parser.parse_args()
    print(f"# bench_replay {time.strftime('%Y-%m-%d')}, {platform.machine()}, python {platform.python_version()}")
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench_replay_") as tmp:
        for name, (per_message, in_flight) in CONFIGS.items():
            trials = args.lockstep_trials if name == "lockstep" else args.trials
            result = replay(MODEL, PARAMS, args.protocol, str(Path(tmp) / name), trials, timeout_s=7200.0,
                            samples_per_message=per_message, messages_in_flight=in_flight)
            samples = check_whole(result.bag, result.trials, args.protocol)
            figure = {"bench": "replay", "config": name, "samples_per_message": per_message,
                      "messages_in_flight": in_flight, "trials": len(result.trials), "samples": samples,
                      "trial_seconds": round(result.trial_seconds, 3), "replay_s": round(result.replay_s, 3),
                      "total_s": round(result.total_s, 3), "speed_x_real_time": round(result.speed, 2)}
            rows.append(figure)
            print(json.dumps(figure), flush=True)
    base = next(r for r in rows if r["config"] == "lockstep")
    print("\n| configuration | trials | simulated [s] | replay [s] | x real time | x lockstep | with start-up [s] |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        print(f"| {r['config']} ({r['samples_per_message']} per message, {r['messages_in_flight']} in flight) | "
              f"{r['trials']} | {r['trial_seconds']:.1f} | {r['replay_s']:.2f} | {r['speed_x_real_time']:.2f} | "
              f"{r['speed_x_real_time'] / base['speed_x_real_time']:.1f} | {r['total_s']:.1f} |")


if __name__ == "__main__":
    main()
