"""muscle_node through ROS 2, measured side by side in one run:

1. activation-to-force latency: a controller publishes an activation value and waits for
   its answer on `force`; the same round trip through a bare rclpy echo node
   (`bench/echo_node.py`) is the floor. Median and p99, and the ratio. The muscle node
   runs with step_on=input (each activation message is one step, answered at once); a
   timer-stepped node (step_on=timer) is measured too, on the first state record that
   used the activation, which waits for the next tick (half a period on average).
2. achieved step rate and period jitter at 1 kHz for N muscles (aggregate `inputs` in at
   1 kHz, aggregate `states` out), from the records' stamps; the node's own step time
   (/diagnostics) and its peak resident memory (VmHWM); the largest size again with the
   JointState topics on, for their cost, and with the tick thread under SCHED_FIFO; and
   the floor: the same tick thread with no model in it (`bench/tick_node.py`).

Nodes run as separate processes (the controller would otherwise share their GIL), with
discovery on localhost in a domain of the bench's own. Prints a table and one JSON line
per figure. Run: bash scripts/bench.sh bench/bench_node.py   (or, with scripts/env.sh
sourced, .venv/bin/python bench/bench_node.py)
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wfm_ros.runtime.network import confine, refusal  # noqa: E402

_problems, _ = confine()  # this process starts DDS too: on this machine only, as the nodes
if _problems:
    sys.exit(refusal("bench_node", _problems))

import rclpy  # noqa: E402
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from rclpy.context import Context  # noqa: E402
from rclpy.executors import SingleThreadedExecutor  # noqa: E402
from rclpy.node import Node  # noqa: E402
from sensor_msgs.msg import PointCloud2  # noqa: E402
from std_msgs.msg import Float64, Float64MultiArray  # noqa: E402

from wfm_core.bags.records import decode_record  # noqa: E402
from wfm_ros.runtime.qos import QOS  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def start(module: str, params: dict | None = None, namespace: str | None = None) -> subprocess.Popen:
    args = [sys.executable, "-m", module, "--ros-args"]
    if namespace:
        args += ["-r", f"__ns:=/{namespace}"]
    if params:
        f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
        lines = ["/**:", "  ros__parameters:"]
        lines += [f"    {k}: {json.dumps(v)}" for k, v in params.items()]
        f.write("\n".join(lines) + "\n")
        f.close()
        args += ["--params-file", f.name]
    return subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)


def stop(proc: subprocess.Popen) -> None:
    proc.send_signal(signal.SIGTERM)
    try:
        proc.wait(timeout=10)
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()


def memory_mib(pid: int, key: str = "VmHWM") -> float:
    """A process's memory figure from /proc/<pid>/status [MiB]: VmHWM (peak resident)
    or VmRSS (resident now)."""
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(f"{key}:"):
            return int(line.split()[1]) / 1024.0
    return float("nan")


def wait(predicate, timeout: float, what: str) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise RuntimeError(f"timed out waiting for {what}")
        time.sleep(0.001)


class Probe:
    """The controller side, spinning in a thread of the bench process. Its entities are
    destroyed only while that thread waits (`destroy`): destroying one of a node another
    thread spins can make the executor raise InvalidHandle and stop (ros2/rclpy#1284),
    and every later part of the bench would hear nothing."""

    def __init__(self, context):
        self.node = Node("bench_probe", context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self._stop = threading.Event()
        self._spin_lock = threading.Lock()
        self.thread = threading.Thread(target=self._spin, daemon=True)
        self.thread.start()

    def _spin(self) -> None:
        while not self._stop.is_set():
            with self._spin_lock:
                self.executor.spin_once(timeout_sec=0.01)
            time.sleep(0)  # let a waiting `destroy` take the lock

    def destroy(self, *entities) -> None:
        with self._spin_lock:
            for entity in entities:
                (self.node.destroy_publisher if hasattr(entity, "publish") else self.node.destroy_subscription)(entity)

    def close(self) -> None:
        self._stop.set()
        self.thread.join()
        self.executor.shutdown()
        self.node.destroy_node()


@dataclass
class Target:
    """A node under test, in its own namespace: where to send an activation, where its
    answer comes, and how to tell the answer."""

    name: str
    namespace: str
    response_topic: str
    answers: Callable[[object, float], bool]


# How long the probe waits for an answer before it counts the sample as missed [s], and
# the round trips before the timed ones.
ANSWER_TIMEOUT_S = 2.0
WARM_UP = 20


def latency(probe: Probe, targets: list[Target], samples: int) -> tuple[dict[str, np.ndarray], dict[str, int]]:
    """Round-trip times [s] from publishing an activation to each target's answer, and
    per target the samples that got no answer within ANSWER_TIMEOUT_S (a miss is
    counted and reported, never the end of the bench). Samples alternate between the
    targets (order reversed every other round), so a slow spell of this shared machine
    lands on all of them alike."""
    got = threading.Event()
    expected = [None]
    pubs, subs = [], []
    for target in targets:
        pubs.append(probe.node.create_publisher(Float64, f"/{target.namespace}/activation", QOS))
        msg_type = PointCloud2 if target.response_topic == "state" else Float64

        def on_response(msg, answers=target.answers):
            if answers(msg, expected[0]):
                got.set()

        subs.append(probe.node.create_subscription(msg_type, f"/{target.namespace}/{target.response_topic}",
                                                   on_response, QOS))
    for pub, target in zip(pubs, targets):
        wait(lambda pub=pub, target=target: pub.get_subscription_count() > 0 and probe.node.count_publishers(
            f"/{target.namespace}/{target.response_topic}") > 0, 30, target.name)
    times: dict[str, list[float]] = {target.name: [] for target in targets}
    missed = {target.name: 0 for target in targets}
    rng = np.random.default_rng(0)
    for k in range(samples + WARM_UP):
        order = list(zip(pubs, targets))
        for pub, target in order if k % 2 == 0 else order[::-1]:
            expected[0] = (k % 997 + 1) / 1000.0  # distinct activations in (0, 1]
            got.clear()
            t0 = time.perf_counter()
            pub.publish(Float64(data=expected[0]))
            if not got.wait(ANSWER_TIMEOUT_S):
                missed[target.name] += 1
            elif k >= WARM_UP:  # warm-up excluded
                times[target.name].append(time.perf_counter() - t0)
            time.sleep(0.002 + 0.001 * rng.random())  # de-phase from a node's timer
    probe.destroy(*pubs, *subs)
    return {name: np.asarray(v) for name, v in times.items()}, missed


def carries(msg, activation) -> bool:
    """A state record that used this activation (a timer-stepped node's answer)."""
    return float(decode_record(msg)["activation"][0]) == activation


def echoes(msg, activation) -> bool:
    return msg.data == activation


def any_message(msg, activation) -> bool:
    """An input-stepped node publishes nothing but answers: the first force is the one."""
    return True


def rate_and_jitter(probe: Probe, n: int, seconds: float, joint_states: bool = False,
                    priority: int = 0) -> dict[str, float]:
    """n = 0: the floor, bench/tick_node.py (the same tick thread, no model)."""
    # The JointState topics (for plotting tools) are off unless asked for: a controller
    # of hundreds of muscles reads `states`. The last table rows measure what they cost
    # and what a real-time priority of the tick thread gains.
    if n == 0:
        proc = start("bench.tick_node", {"tick_priority": priority})
    else:
        proc = start("wfm_ros.muscle_node", {"muscles": [f"m{i}" for i in range(n)], "per_muscle_topics": False,
                                             "joint_state_topics": joint_states, "tick_priority": priority,
                                             "diagnostics_period_s": 0.5})
    try:
        stamps, arrivals, diags = [], [], []
        inputs = probe.node.create_publisher(Float64MultiArray, "inputs", QOS)
        # Raw: only the stamp is needed, and deserialising 40 kB records at 1 kHz in the
        # probe would take CPU the node under test shares.
        sub = probe.node.create_subscription(
            PointCloud2, "states",
            lambda raw: (stamps.append(cdr_header_stamp(raw)), arrivals.append(time.perf_counter())), QOS,
            raw=True)
        dsub = probe.node.create_subscription(DiagnosticArray, "/diagnostics", diags.append, 10)
        # (the floor, n = 0, takes no inputs; the probe publishes them all the same: the same load)
        wait(lambda: (n == 0 or inputs.get_subscription_count() > 0) and len(stamps) > 100, 60,
             f"node with {n} muscles")
        ref = 0.0733
        data = np.concatenate([np.ones(n), np.full(n, ref)])
        t_end = time.perf_counter() + seconds + 1.0
        k = 0
        t_next = time.perf_counter()
        first = None
        while time.perf_counter() < t_end:
            data[n:] = ref + 2e-3 * np.sin(2 * np.pi * 2.0 * k * 1e-3)
            inputs.publish(Float64MultiArray(data=data.tolist() if n < 10 else as_float64_array(data)))
            k += 1
            if first is None and time.perf_counter() > t_end - seconds:
                first = len(stamps)
            t_next += 1e-3
            delay = t_next - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
        window = np.asarray(stamps[first:])
        periods = np.diff(window)
        step_us = [float(kv.value) for d in diags[-3:] for s in d.status for kv in s.values
                   if kv.key == "step_time_mean_us"]
        rss = memory_mib(proc.pid, "VmHWM")
        probe.destroy(sub, dsub, inputs)
        return {
            "rate_hz": len(periods) / (window[-1] - window[0]),
            "jitter_p99_ms": float(np.percentile(np.abs(periods - 1e-3), 99)) * 1e3,
            "arrival_jitter_p99_ms": float(np.percentile(np.abs(np.diff(arrivals[first:]) - 1e-3), 99)) * 1e3,
            "step_time_us": float(np.mean(step_us)) if step_us else float("nan"),
            "peak_rss_mib": rss,
        }
    finally:
        stop(proc)


def cdr_header_stamp(raw: bytes) -> float:
    """header.stamp [s] of a serialised message that starts with a std_msgs/Header: after
    the 4-byte CDR encapsulation, int32 sec and uint32 nanosec (little-endian here)."""
    sec, nanosec = struct.unpack_from("<iI", raw, 4)
    return sec + nanosec * 1e-9


def as_float64_array(x: np.ndarray):
    import array

    a = array.array("d")
    a.frombytes(np.ascontiguousarray(x, dtype=float).tobytes())
    return a


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--samples", type=int, default=300, help="latency round trips per node")
    parser.add_argument("--sizes", type=int, nargs="+", default=[1, 100, 1000])
    parser.add_argument("--seconds", type=float, default=5.0, help="rate/jitter window per size [s]")
    parser.add_argument("--repeats", type=int, default=3, help="rate/jitter runs per size")
    parser.add_argument("--tick-priority", type=int, default=50,
                        help="SCHED_FIFO priority for one more row at the largest size (0: no such row)")
    args = parser.parse_args()
    context = Context()
    rclpy.init(context=context)
    probe = Probe(context)
    results = []
    try:
        # The echo and the input-stepped muscle node are idle between samples, so they
        # run side by side; the timer-stepped node ticks at 1 kHz and would load the
        # machine under the others, so it is measured alone, after them.
        echo = start("bench.echo_node", namespace="echo")
        muscle = start("wfm_ros.muscle_node", {"aggregate_topics": False, "step_on": "input"}, namespace="muscle")
        try:
            side_by_side, missed = latency(probe, [Target("echo_node", "echo", "force", echoes),
                                                   Target("muscle_node (step_on=input)", "muscle", "force",
                                                          any_message)], args.samples)
        finally:
            stop(echo)
            stop(muscle)
        timed = start("wfm_ros.muscle_node", {"aggregate_topics": False, "step_on": "timer"}, namespace="timed")
        try:
            alone, missed_alone = latency(probe, [Target("muscle_node (step_on=timer)", "timed", "state", carries)],
                                          args.samples)
        finally:
            stop(timed)
        missed.update(missed_alone)
        floor = side_by_side["echo_node"]
        for name, t in {**side_by_side, **alone}.items():
            answered = t.size > 0 and floor.size > 0
            results.append({"figure": "activation_to_force_latency", "node": name, "samples": int(t.size),
                            "missed": missed[name],
                            "median_ms": float(np.median(t)) * 1e3 if t.size else float("nan"),
                            "p99_ms": float(np.percentile(t, 99)) * 1e3 if t.size else float("nan"),
                            "ratio_to_echo": float(np.median(t) / np.median(floor)) if answered else float("nan")})
        # Each size several times, sizes interleaved: a run on this shared machine varies
        # (p99 jitter by up to 2x from run to run), so the table gives the median run and
        # the worst.
        largest = max(args.sizes)
        variants = ([(0, False, 0)] + [(n, False, 0) for n in args.sizes] + [(largest, True, 0)]
                    + ([(largest, False, args.tick_priority)] if args.tick_priority else []))
        for repeat in range(args.repeats):
            for n, joint_states, priority in variants:
                results.append({"figure": "rate_at_1khz_run", "muscles": n, "joint_states": joint_states,
                                "tick_priority": priority, "repeat": repeat,
                                **rate_and_jitter(probe, n, args.seconds, joint_states, priority)})
        for n, joint_states, priority in variants:
            runs = [r for r in results if r["figure"] == "rate_at_1khz_run" and r["muscles"] == n
                    and r["joint_states"] == joint_states and r["tick_priority"] == priority]
            summary = {key: float(np.median([r[key] for r in runs])) for key in runs[0]
                       if key not in ("figure", "muscles", "joint_states", "tick_priority", "repeat")}
            summary["jitter_p99_ms_worst_run"] = max(r["jitter_p99_ms"] for r in runs)
            summary["rate_hz_worst_run"] = min(r["rate_hz"] for r in runs)
            results.append({"figure": "rate_at_1khz", "muscles": n, "joint_states": joint_states,
                            "tick_priority": priority, "runs": len(runs), **summary})
    finally:
        probe.close()
        rclpy.shutdown(context=context)

    print(f"# muscle_node bench, {time.strftime('%Y-%m-%d')}, {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} CPUs, Python {platform.python_version()}")
    print(f"| latency | median | p99 | x echo | no answer within {ANSWER_TIMEOUT_S:g} s |\n|---|---|---|---|---|")
    for r in results:
        if r["figure"] == "activation_to_force_latency":
            print(f"| {r['node']} | {r['median_ms']:.3f} ms | {r['p99_ms']:.3f} ms | {r['ratio_to_echo']:.2f} | "
                  f"{r['missed']} of {args.samples + WARM_UP} |")
    print(f"\nmedian of {args.repeats} runs (worst run in brackets):")
    print("| muscles | rate | period jitter p99 | arrival jitter p99 | tick time | peak RSS |")
    print("|---|---|---|---|---|---|")
    for r in results:
        if r["figure"] == "rate_at_1khz":
            label = ("0 (bench/tick_node.py: the tick thread alone, the floor)" if r["muscles"] == 0 else
                     f"{r['muscles']}" + (" + JointState topics" if r["joint_states"] else "")
                     + (f", tick_priority {r['tick_priority']}" if r["tick_priority"] else ""))
            print(f"| {label} | {r['rate_hz']:.1f} Hz ({r['rate_hz_worst_run']:.1f}) | "
                  f"{r['jitter_p99_ms']:.3f} ms ({r['jitter_p99_ms_worst_run']:.3f}) | "
                  f"{r['arrival_jitter_p99_ms']:.3f} ms | {r['step_time_us']:.0f} us | {r['peak_rss_mib']:.0f} MiB |")
    for r in results:
        print(json.dumps(r))


if __name__ == "__main__":
    main()
