"""Start-up, measured side by side in one run:

1. first force: a controller (this process) already listening on `force`; `muscle_node`
   is exec'd, and the time from the exec to the first force it receives is measured,
   with the node's own breakdown (its log line "started ... after exec: imports, DDS,
   the node"): where the time goes. The baselines in the same run: a bare Python
   interpreter (`python -c pass`), and a bare rclpy node that publishes a Float64 as
   soon as it can (the floor any rclpy node pays: interpreter, rclpy, DDS discovery).
   Target: first force <= 1.0 s after exec with a warm cache.
2. the main job's replay: the Herzog & Leonard Fig. 7 protocol (twelve trials, 166.7 s of
   trial time) through the three nodes, recorded: the whole call's wall time with
   start-up and shutdown, and its parts (until the first trial starts, the replay, the
   stop). Target: >= 20x real time counted with its start-up (<= 8.3 s).

Medians of --repeats runs with their spread (min-max), and the machine's load average
before and after. Run: bash scripts/bench.sh bench/bench_startup.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import re
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

from wfm_ros.runtime.network import confine, refusal

_problems, _ = confine()  # this process starts DDS too: on this machine only, as the nodes
if _problems:
    sys.exit(refusal("bench_startup", _problems))

import rclpy  # noqa: E402
from rclpy.context import Context  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.node import Node  # noqa: E402
from std_msgs.msg import Float64  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
STARTED = re.compile(r"started ([0-9.]+) s after exec: imports ([0-9.]+) s, DDS ([0-9.]+) s, the node ([0-9.]+) s")
BARE_NODE = """
import rclpy
from std_msgs.msg import Float64
rclpy.init()
node = rclpy.create_node("bare")
pub = node.create_publisher(Float64, "force", 10)
while rclpy.ok():
    pub.publish(Float64(data=1.0))
    rclpy.spin_once(node, timeout_sec=0.001)
"""


class Listener:
    """A controller already listening on `force` when a node is started."""

    def __init__(self, context):
        self.node = Node("startup_probe", context=context)
        self.first = threading.Event()
        self.at: float | None = None
        self.node.create_subscription(Float64, "force", self._on_force, 10)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.thread = threading.Thread(target=self.executor.spin, daemon=True)
        self.thread.start()

    def _on_force(self, msg) -> None:
        if self.at is None:
            self.at = time.perf_counter()
            self.first.set()

    def reset(self) -> None:
        self.at = None
        self.first.clear()

    def close(self) -> None:
        self.executor.shutdown()
        self.thread.join()
        self.node.destroy_node()


def first_force(listener: Listener, args: list[str], timeout: float = 60.0) -> tuple[float, str]:
    """Seconds from exec to the first force the listener receives, and the process's output."""
    listener.reset()
    t0 = time.perf_counter()
    proc = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    got = listener.first.wait(timeout)
    took = (listener.at - t0) if got and listener.at is not None else float("nan")
    proc.terminate()
    out, _ = proc.communicate(timeout=20)
    return took, out


MAIN_PROTOCOL = "protocols/herzog_leonard_2002_fig7.yaml"


def interpreter_start() -> float:
    t0 = time.perf_counter()
    subprocess.run([sys.executable, "-c", "pass"], check=True)
    return time.perf_counter() - t0


def replay_once(tmp: Path, k: int, protocol: str) -> dict:
    from wfm_ros.replay import replay
    from wfm_ros.runtime.settings import DEFAULT_MODEL, DEFAULT_PARAMETER_SET

    result = replay(DEFAULT_MODEL, DEFAULT_PARAMETER_SET, protocol, str(tmp / f"bag{k}"), timeout_s=600)
    return {"trial_s": result.trial_seconds, "total_s": result.total_s, "replay_s": result.replay_s,
            "speed_with_startup": result.trial_seconds / result.total_s, "speed_replaying": result.speed}


def spread(values: list[float]) -> str:
    v = np.asarray(values, dtype=float)
    return f"{np.median(v):.3f} ({v.min():.3f}-{v.max():.3f})"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=5, help="node starts per kind, and replays")
    parser.add_argument("--replays", type=int, help="replays of the main job (default: --repeats; 0: none)")
    parser.add_argument("--protocol", default=MAIN_PROTOCOL, help="the replayed protocol (default: the main job's)")
    args = parser.parse_args()
    load_before = os.getloadavg()
    context = Context()
    rclpy.init(context=context)
    listener = Listener(context)
    rows: dict[str, list] = {"interpreter": [], "bare rclpy node": [], "muscle_node": []}
    parts: list[tuple[float, ...]] = []
    try:
        # One start first so that numba's cache and the OS's file cache are warm.
        first_force(listener, [sys.executable, "-m", "wfm_ros.muscle_node"])
        for _ in range(args.repeats):  # interleaved: a slow spell lands on each kind alike
            rows["interpreter"].append(interpreter_start())
            rows["bare rclpy node"].append(first_force(listener, [sys.executable, "-c", BARE_NODE])[0])
            took, out = first_force(listener, [sys.executable, "-m", "wfm_ros.muscle_node"])
            rows["muscle_node"].append(took)
            match = STARTED.search(out)
            if match:
                parts.append(tuple(float(x) for x in match.groups()))
    finally:
        listener.close()
        rclpy.shutdown(context=context)
    replays = []
    with tempfile.TemporaryDirectory(prefix="bench_startup_") as tmp:
        for k in range(args.repeats if args.replays is None else args.replays):
            replays.append(replay_once(Path(tmp), k, args.protocol))
    load_after = os.getloadavg()

    print(f"# bench_startup {time.strftime('%Y-%m-%d')}, {platform.machine()}, {os.cpu_count()} CPUs, "
          f"Python {platform.python_version()}; load average {load_before[0]:.2f} before, {load_after[0]:.2f} after; "
          f"median (min-max) of {args.repeats} runs")
    print("| from exec to the first force a listening controller receives | seconds | x bare rclpy node |")
    print("|---|---|---|")
    floor = float(np.median(rows["bare rclpy node"]))
    for name, values in rows.items():
        print(f"| {name} | {spread(values)} | {np.median(values) / floor:.2f} |")
    if parts:
        p = np.asarray(parts)
        print(f"\nmuscle_node's own breakdown (median): {np.median(p[:, 0]):.3f} s to the node built and stepping "
              f"= imports {np.median(p[:, 1]):.3f} s + DDS {np.median(p[:, 2]):.3f} s + the node (parameter set, "
              f"model, compiled code loaded, topics, its first log line) {np.median(p[:, 3]):.3f} s; the first force "
              "goes out at its first tick, once DDS has matched the listener")
    if replays:
        print(f"\n| replay of {args.protocol} ({replays[0]['trial_s']:.1f} s of trials) | wall with start-up [s] | "
              "replaying [s] | x real time with start-up | x real time replaying |\n|---|---|---|---|---|")
        print(f"| {len(replays)} runs | {spread([r['total_s'] for r in replays])} | "
              f"{spread([r['replay_s'] for r in replays])} | {spread([r['speed_with_startup'] for r in replays])} | "
              f"{spread([r['speed_replaying'] for r in replays])} |")
    for name, values in rows.items():
        print(json.dumps({"figure": "first_force_s", "process": name, "median": float(np.median(values)),
                          "min": float(np.min(values)), "max": float(np.max(values))}))
    if parts:
        print(json.dumps({"figure": "muscle_node_breakdown_s", **{k: float(np.median(np.asarray(parts)[:, i]))
                          for i, k in enumerate(("serving", "imports", "dds", "node"))}}))
    for r in replays:
        print(json.dumps({"figure": "replay", **r}))
    print(json.dumps({"figure": "load_average", "before": load_before[0], "after": load_after[0]}))


if __name__ == "__main__":
    main()
