"""Soak: muscle_node at 1 kHz with 100 muscles (aggregate inputs in at 1 kHz, aggregate
states out) for 10 minutes. Reports, per 30 s window: achieved rate, p99 period jitter
(from the records' stamps), ticks missed (gaps in the stamps) and the node's resident
memory; then start vs end, with memory growth (target: flat within 5 %).

Run: bash scripts/bench.sh bench/soak_node.py [--minutes 10] [--muscles 100]
"""

from __future__ import annotations

import argparse
import json
import time

import numpy as np
import rclpy
from rclpy.context import Context
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Float64MultiArray

from bench.bench_node import Probe, as_float64_array, cdr_header_stamp, memory_mib, start, stop, wait
from wfm_ros.runtime.qos import QOS


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--minutes", type=float, default=10.0)
    parser.add_argument("--muscles", type=int, default=100)
    parser.add_argument("--window", type=float, default=30.0, help="report window [s]")
    args = parser.parse_args()
    n = args.muscles
    context = Context()
    rclpy.init(context=context)
    probe = Probe(context)
    proc = start("wfm_ros.muscle_node", {"muscles": [f"m{i}" for i in range(n)], "per_muscle_topics": False})
    stamps: list[float] = []
    probe.node.create_subscription(PointCloud2, "states", lambda raw: stamps.append(cdr_header_stamp(raw)), QOS,
                                   raw=True)
    inputs = probe.node.create_publisher(Float64MultiArray, "inputs", QOS)
    windows = []
    try:
        wait(lambda: inputs.get_subscription_count() > 0 and len(stamps) > 100, 60, "node")
        data = np.concatenate([np.ones(n), np.full(n, 0.0733)])
        t_start = time.perf_counter()
        t_next = t_start
        next_report = t_start + args.window
        k = 0
        mark = len(stamps)
        while time.perf_counter() - t_start < args.minutes * 60:
            data[n:] = 0.0733 + 2e-3 * np.sin(2 * np.pi * 2.0 * k * 1e-3)
            inputs.publish(Float64MultiArray(data=as_float64_array(data)))
            k += 1
            t_next += 1e-3
            now = time.perf_counter()
            if now >= next_report:
                window = np.asarray(stamps[mark:])
                mark = len(stamps)
                periods = np.diff(window)
                # Stamps are the node's tick times: a gap of k periods is k - 1 ticks missed.
                missed = int(np.sum(np.round(periods / 1e-3)) - periods.size) if periods.size else 0
                row = {"t_s": round(now - t_start, 1), "rate_hz": periods.size / (window[-1] - window[0]),
                       "jitter_p99_ms": float(np.percentile(np.abs(periods - 1e-3), 99)) * 1e3,
                       "ticks_missed": missed, "rss_mib": memory_mib(proc.pid, "VmRSS")}
                windows.append(row)
                print(json.dumps(row), flush=True)
                next_report += args.window
            delay = t_next - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
    finally:
        stop(proc)
        probe.close()
        rclpy.shutdown(context=context)
    first, last = windows[0], windows[-1]
    growth = (last["rss_mib"] - first["rss_mib"]) / first["rss_mib"] * 100
    print(f"\n# soak: {n} muscles at 1 kHz for {args.minutes:g} min, {time.strftime('%Y-%m-%d')}")
    print("| window | rate | jitter p99 | ticks missed | RSS |\n|---|---|---|---|---|")
    for name, w in (("first", first), ("last", last)):
        print(f"| {name} ({w['t_s']:.0f} s) | {w['rate_hz']:.1f} Hz | {w['jitter_p99_ms']:.3f} ms | "
              f"{w['ticks_missed']} | {w['rss_mib']:.1f} MiB |")
    print(f"memory growth first -> last window: {growth:+.2f} %")
    print(json.dumps({"figure": "soak", "muscles": n, "minutes": args.minutes, "first": first, "last": last,
                      "rss_growth_percent": growth}))


if __name__ == "__main__":
    main()
