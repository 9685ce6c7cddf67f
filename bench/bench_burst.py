"""muscle_node's step rate under input bursts, beside its rate with no burst, in one run:
a timer-stepped node (1 muscle, 1 kHz) while another process floods one input at a time
for a few seconds: `activation` at 10 kHz and 20 kHz, the aggregate `inputs` and
`inputs_stamped` at 10 kHz, and 20 publishers of `activation` at 5 kHz in all. The rate
is counted from the node's `state` records (their stamps) during each burst; the node's
own /diagnostics give what it took in and what it estimates DDS dropped before it.

Run: bash scripts/bench.sh bench/bench_burst.py [--seconds 3]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import struct
import subprocess
import sys
import threading
import time

import numpy as np

from wfm_ros.runtime.network import confine, refusal  # noqa: E402

_problems, _ = confine()  # this process starts DDS too: on this machine only, as the nodes
if _problems:
    sys.exit(refusal("bench_burst", _problems))

import rclpy  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from rclpy.context import Context  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.node import Node  # noqa: E402
from sensor_msgs.msg import PointCloud2  # noqa: E402

from bench.bench_node import ROOT, start, stop  # noqa: E402
from wfm_ros.runtime.qos import QOS  # noqa: E402

BURSTER = r"""
import array, sys, time
import numpy as np
import rclpy
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Float64, Float64MultiArray
from wfm_ros.runtime.messages import fill_state_record, new_state_record
from wfm_core.bags.records import INPUT_COLUMNS
kind, rate, seconds, publishers = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), int(sys.argv[4])
rclpy.init()
node = Node("burster")
qos = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
if kind == "inputs":
    pubs = [node.create_publisher(Float64MultiArray, "inputs", qos) for _ in range(publishers)]
elif kind == "inputs_stamped":
    pubs = [node.create_publisher(PointCloud2, "inputs_stamped", qos) for _ in range(publishers)]
    record = new_state_record("burster", INPUT_COLUMNS)
else:
    pubs = [node.create_publisher(Float64, kind, qos) for _ in range(publishers)]
deadline = time.monotonic() + 30
while any(p.get_subscription_count() < 1 for p in pubs) and time.monotonic() < deadline:
    time.sleep(0.01)
print("ready", flush=True)
sys.stdin.readline()
period = 1.0 / rate
n = int(rate * seconds)
t0 = time.perf_counter()
for k in range(n):
    value = 0.2 + 0.6 * ((k % 100) / 100.0)
    pub = pubs[k % len(pubs)]
    if kind == "inputs":
        pub.publish(Float64MultiArray(data=array.array("d", [value, 0.0722])))
    elif kind == "inputs_stamped":
        now = node.get_clock().now().to_msg()
        pub.publish(fill_state_record(record, now, {"activation": np.array([value]), "length": np.array([0.0722])},
                                      INPUT_COLUMNS))
    else:
        pub.publish(Float64(data=value if kind == "activation" else 0.0722))
    if k % 10 == 9:
        delay = t0 + (k + 1) * period - time.perf_counter()
        if delay > 0:
            time.sleep(delay)
print(f"{n} {time.perf_counter() - t0:.4f}", flush=True)
node.destroy_node()
rclpy.shutdown()
"""

BURSTS = [("activation", 10_000, 1), ("activation", 20_000, 1), ("inputs", 10_000, 1),
          ("inputs_stamped", 10_000, 1), ("activation", 5_000, 20)]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seconds", type=float, default=3.0, help="length of each burst [s]")
    parser.add_argument("--repeats", type=int, default=3, help="runs of each burst, interleaved (median shown)")
    args = parser.parse_args()
    context = Context()
    rclpy.init(context=context)
    probe = Node("burst_probe", context=context)
    stamps: list[float] = []
    diags: list[dict[str, str]] = []
    lock = threading.Lock()

    def on_state(raw: bytes) -> None:
        sec, nanosec = struct.unpack_from("<iI", raw, 4)
        with lock:
            stamps.append(sec + nanosec * 1e-9)

    probe.create_subscription(PointCloud2, "state", on_state, QOS, raw=True)
    probe.create_subscription(DiagnosticArray, "/diagnostics", lambda m: diags.append(
        {kv.key: kv.value for s in m.status for kv in s.values}), 10)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(probe)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    node = start("wfm_ros.muscle_node", {"diagnostics_period_s": 0.25})
    rows = []
    try:
        deadline = time.monotonic() + 60
        while len(stamps) < 500:
            if time.monotonic() > deadline:
                raise RuntimeError("no records from muscle_node")
            time.sleep(0.01)

        def rate_over(seconds: float) -> float:
            with lock:
                first = len(stamps)
            time.sleep(seconds)
            with lock:
                window = np.asarray(stamps[first:])
            return (window.size - 1) / (window[-1] - window[0])

        idle = rate_over(args.seconds)
        rows.append({"bench": "burst", "input": "none", "rate_hz": round(idle, 1), "ratio_to_idle": 1.0})
        for kind, rate, publishers in [b for _ in range(args.repeats) for b in BURSTS]:
            burster = subprocess.Popen([sys.executable, "-c", BURSTER, kind, str(rate), str(args.seconds),
                                        str(publishers)], cwd=ROOT, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                       text=True)
            assert burster.stdout.readline().strip() == "ready"
            before = dict(diags[-1]) if diags else {}
            burster.stdin.write("go\n")
            burster.stdin.flush()
            time.sleep(0.2)  # the burst under way
            achieved = rate_over(args.seconds - 0.4)
            sent, took = burster.stdout.readline().split()
            burster.wait(timeout=30)
            time.sleep(0.6)  # the node's next diagnostics
            after = dict(diags[-1])

            def delta(key: str, after=after, before=before) -> int:
                return int(after.get(key, 0)) - int(before.get(key, 0))

            rows.append({"bench": "burst", "input": f"{kind} x{publishers}" if publishers > 1 else kind,
                         "burst_hz": rate, "sent": int(sent), "burst_s": float(took),
                         "rate_hz": round(achieved, 1), "ratio_to_idle": round(achieved / idle, 3),
                         "messages_taken": delta("input_messages_taken"),
                         "dropped_estimate": delta("input_messages_dropped_estimate")})
            time.sleep(0.5)
    finally:
        stop(node)
        executor.shutdown()
        spinner.join()
        probe.destroy_node()
        rclpy.shutdown(context=context)
    print(f"# bench_burst {time.strftime('%Y-%m-%d')}, {platform.machine()}, {os.cpu_count()} CPUs, "
          f"median of {args.repeats} runs (worst in brackets)")
    print("| burst | node's step rate | x idle | messages the node took | dropped before it (estimate) |")
    print("|---|---|---|---|---|")
    print(f"| none | {rows[0]['rate_hz']:.1f} Hz | 1.00 | - | - |")
    for kind, rate, publishers in BURSTS:
        name = f"{kind} x{publishers}" if publishers > 1 else kind
        runs = [r for r in rows if r["input"] == name and r.get("burst_hz") == rate]
        med = {k: float(np.median([r[k] for r in runs])) for k in ("rate_hz", "ratio_to_idle", "messages_taken",
                                                                     "dropped_estimate")}
        worst = min(r["ratio_to_idle"] for r in runs)
        print(f"| {name} at {rate / 1000:g} kHz | {med['rate_hz']:.1f} Hz | {med['ratio_to_idle']:.2f} ({worst:.2f}) | "
              f"{med['messages_taken']:.0f} | {med['dropped_estimate']:.0f} |")
    for r in rows:
        print(json.dumps(r))


if __name__ == "__main__":
    main()
