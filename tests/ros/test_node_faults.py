"""muscle_node under abuse: input bursts at 10 kHz, out-of-order stamps, its controller
killed, and itself killed and restarted in the middle of a replay."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

from tests.helpers.ros import decode_state, ros_context, spinning, stamp_s, wait_for_subscribers, wait_until

rclpy = pytest.importorskip("rclpy")
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from rclpy.time import Time  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402
from sensor_msgs.msg import PointCloud2  # noqa: E402
from std_msgs.msg import Float64, String  # noqa: E402

from wfm_core.bags.records import INPUT_COLUMNS  # noqa: E402
from wfm_ros.muscle_node import MuscleNode  # noqa: E402
from wfm_ros.runtime.messages import fill_state_record, new_state_record  # noqa: E402

QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)


class Listener:
    def __init__(self, context, name="fault_listener"):
        self.node = Node(name, context=context)
        self.forces: list[float] = []
        self.records: list[tuple[float, dict]] = []
        self.diagnostics: list[dict[str, str]] = []
        self.node.create_subscription(Float64, "force", lambda m: self.forces.append(m.data), QOS)
        self.node.create_subscription(PointCloud2, "states", lambda m: self.records.append(
            (stamp_s(m), decode_state(m))), QOS)
        self.node.create_subscription(DiagnosticArray, "/diagnostics", self._on_diag, 10)

    def _on_diag(self, msg):
        for s in msg.status:
            self.diagnostics.append({kv.key: kv.value for kv in s.values} | {"_message": s.message})


BURSTER = """
import math, sys, time
import rclpy
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from std_msgs.msg import Float64
rclpy.init()
node = Node("burster")
pub = node.create_publisher(Float64, "activation", QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE))
deadline = time.monotonic() + 30
while pub.get_subscription_count() < 1 and time.monotonic() < deadline:
    time.sleep(0.01)
values = [math.nan, math.inf, 7.0, -1.0] * 2500
t0 = time.perf_counter()
for k, v in enumerate(values):  # 10 kHz, ten per millisecond
    pub.publish(Float64(data=v))
    if k % 10 == 9:
        time.sleep(max(0.0, t0 + (k + 1) * 1e-4 - time.perf_counter()))
print(f"{t0:.6f} {time.perf_counter():.6f}")  # the burst's start and end (CLOCK_MONOTONIC, as the node's)
time.sleep(0.5)
pub.publish(Float64(data=0.3))
time.sleep(1.0)
node.destroy_node()
rclpy.shutdown()
"""


# The share of the burst's ticks that find a message depends on the cores left to the
# node's receive thread: beside the other ROS tests' worker it fell to 0.37 (one run at
# load 1.9, with the burster and that worker on two cores), alone it is 0.75-1.0.
@pytest.mark.realtime
def test_a_10_khz_burst_of_bad_inputs_does_not_stop_the_node():
    """10,000 bad activations in one second (NaN, inf, 7, -1) from another process: every
    one the node takes is rejected or clamped and counted, the node keeps stepping, the
    next good value takes effect, and the ones DDS dropped before the node took them
    (each tick takes the newest: wfm_ros.stepping.intake) are estimated, so that taken and dropped
    account for the whole burst."""
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, parameter_overrides=[Parameter("diagnostics_period_s", value=0.25)])
        listen = Listener(ctx)
        with spinning(ctx, node, listen.node):
            wait_until(lambda: len(listen.diagnostics) >= 2, what="diagnostics")
            steps_before = node.stats.total_steps
            t_start = time.perf_counter()
            burster = subprocess.run([sys.executable, "-c", BURSTER], capture_output=True, text=True, timeout=60)
            assert burster.returncode == 0, burster.stderr
            wait_until(lambda: node.snapshot()["activation"][0] == 0.3, 20.0, "the good value after the burst")
            elapsed = time.perf_counter() - t_start
            steps = node.stats.total_steps - steps_before
            counts = node.muscles.guard.counts
            received = node.muscles.values_offered - 1  # the good value after the burst
            gaps = node.intake.gaps
            diag = listen.diagnostics[-1]
            ticks = np.asarray(node.stats.ticks)  # each tick's start (perf_counter: CLOCK_MONOTONIC)
    burst_start, burst_end = (float(x) for x in burster.stdout.split())
    burst_s = burst_end - burst_start
    ticks_in_burst = int(((ticks > burst_start) & (ticks < burst_end)).sum())
    print(f"burst: 10000 sent in {burst_s:.2f} s, {received} received; rejected {counts.rejected_nonfinite}, "
          f"clamped {counts.clamped_activation}; {steps} steps in {elapsed:.2f} s "
          f"({steps / elapsed:.0f} Hz, burster start-up included), {ticks_in_burst} ticks during the burst; "
          f"{gaps.dropped} estimated dropped")
    assert gaps.taken >= received + 1  # two taken in one tick: only the newer is handled
    # Only the messages before the first one taken (within the first tick) go uncounted.
    assert 9_900 <= gaps.taken + gaps.dropped <= 10_001
    # Each tick during the burst takes the newest message, however few ticks a loaded
    # machine leaves the node (about 400 a second here, with the burster on one of two
    # cores): the messages handled follow the ticks of the burst. A tick finds none when
    # DDS delivered nothing since the last one; on these two cores its receive thread is
    # starved too: shares of 0.75 to 1.0 of the ticks were seen. Half is the bound: a
    # node whose callbacks or queue stood in the way would handle a small fraction.
    assert ticks_in_burst > 20 and received >= 0.5 * ticks_in_burst
    assert counts.rejected_nonfinite + counts.clamped_activation == received
    assert steps / elapsed > 500.0  # kept stepping throughout (the rate is the benchmark's business)
    assert all(np.isfinite(listen.forces))
    assert all(np.isfinite(col).all() for _, rec in listen.records for col in rec.values())
    assert int(diag["rejected_nonfinite"]) <= counts.rejected_nonfinite


def test_out_of_order_stamped_inputs_are_dropped_and_counted():
    with ros_context() as ctx:
        node = MuscleNode(context=ctx)
        listen = Listener(ctx)
        pub = listen.node.create_publisher(PointCloud2, "inputs_stamped", QOS)
        msg = new_state_record("test", INPUT_COLUMNS)
        ref = node.muscles.model.p["reference_length"]

        def send(stamp_s_: float, activation: float) -> None:
            cols = {"activation": np.array([activation]), "length": np.array([ref])}
            pub.publish(fill_state_record(msg, Time(nanoseconds=int(stamp_s_ * 1e9)).to_msg(), cols, INPUT_COLUMNS))

        with spinning(ctx, node, listen.node):
            wait_for_subscribers(pub)
            send(2.0, 0.6)
            wait_until(lambda: node.snapshot()["activation"][0] == 0.6, what="first stamped input")
            send(1.0, 0.2)  # older: dropped
            wait_until(lambda: node.stamps.counts.out_of_order_inputs == 1, what="older input refused")
            assert node.snapshot()["activation"][0] == 0.6
            send(2.5, 0.8)
            wait_until(lambda: node.snapshot()["activation"][0] == 0.8, what="newer stamped input")
            assert node.stamps.counts.out_of_order_inputs == 1


def test_a_killed_controller_shows_as_stale_input(tmp_path):
    """The protocol node killed mid-replay (real time): the muscle node keeps the last
    inputs and reports them stale on /diagnostics."""
    params = tmp_path / "ramp.yaml"
    params.write_text(yaml.safe_dump({"ramp_protocol_node": {"ros__parameters": {
        "protocol": "protocols/herzog_leonard_2002_fig7.yaml", "trials": ["7A/50"],
        "reset_between_trials": False}}}))
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, parameter_overrides=[Parameter("diagnostics_period_s", value=0.1),
                                                            Parameter("input_timeout_s", value=0.3)])
        listen = Listener(ctx)
        with spinning(ctx, node, listen.node):
            ramp = subprocess.Popen([sys.executable, "-m", "wfm_ros.ramp_protocol_node", "--ros-args",
                                     "--params-file", str(params)], stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL)
            try:
                wait_until(lambda: node.muscles.values_offered > 200, 30.0, "the replay to run")
                wait_until(lambda: listen.diagnostics and listen.diagnostics[-1]["stale_inputs"] == "0",
                           what="fresh inputs")
                ramp.send_signal(signal.SIGKILL)
                ramp.wait(timeout=10)
                held = node.snapshot()
                wait_until(lambda: listen.diagnostics[-1]["stale_inputs"] == "2", 5.0, "stale report")
                assert "stale" in listen.diagnostics[-1]["_message"]
                assert node.snapshot()["length"][0] == held["length"][0]  # last value kept
                steps = node.stats.total_steps
                wait_until(lambda: node.stats.total_steps > steps + 100, what="stepping on")
            finally:
                if ramp.poll() is None:
                    ramp.kill()


def test_muscle_node_killed_and_restarted_mid_replay(tmp_path):
    """SIGKILL of muscle_node during a lockstep replay, then a restart from the same
    parameters: the replay notices the gap (a marker), waits, and goes on to the end."""
    params = tmp_path / "nodes.yaml"
    params.write_text(yaml.safe_dump({
        "muscle_node": {"ros__parameters": {"use_sim_time": True}},
        "ramp_protocol_node": {"ros__parameters": {
            "protocol": "protocols/herzog_leonard_2002_fig7.yaml", "trials": ["7A/50"], "drive_clock": True,
            "response_timeout_s": 1.0, "expected_subscribers": 2,
            # Small batches, one in flight: the 15 s trial then takes seconds of wall time
            # (at the defaults it replays in a third of a second, before a kill could land).
            "samples_per_message": 10, "messages_in_flight": 1}},
    }))

    def start_muscle():
        return subprocess.Popen([sys.executable, "-m", "wfm_ros.muscle_node", "--ros-args", "--params-file",
                                 str(params)], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

    markers: list[dict] = []
    with ros_context() as ctx:
        listen = Node("marker_listener", context=ctx)
        listen.create_subscription(String, "/trial_marker", lambda m: markers.append(json.loads(m.data)), QOS)
        # Listening like a recorder, so the replay waits for this node before it starts:
        # the replay's /clock publisher has matched this subscription before the first
        # batch (the muscle node's records may reach a late-matched listener later).
        listen.create_subscription(PointCloud2, "states", lambda m: None, QOS)
        listen.create_subscription(PointCloud2, "inputs_stamped", lambda m: None, QOS)
        clocks: list[float] = []
        listen.create_subscription(Clock, "/clock", lambda m: clocks.append(m.clock.sec + m.clock.nanosec * 1e-9),
                                   QOS)
        with spinning(ctx, listen):
            muscle = start_muscle()
            ramp = subprocess.Popen([sys.executable, "-m", "wfm_ros.ramp_protocol_node", "--ros-args",
                                     "--params-file", str(params)], stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, text=True)
            try:
                # 200 batches: 2 s of 15. A replay that ends early says why on its output.
                wait_until(lambda: len(clocks) > 200 or ramp.poll() is not None, 60.0, "the replay to run")
                assert ramp.poll() is None, ramp.communicate()[0]
                muscle.send_signal(signal.SIGKILL)
                muscle.wait(timeout=10)
                killed_at = clocks[-1]
                wait_until(lambda: any(m["event"] == "gap" for m in markers), 20.0, "the gap marker")
                muscle = start_muscle()
                out, _ = ramp.communicate(timeout=240)
                assert ramp.returncode == 0, out
            finally:
                for p in (muscle, ramp):
                    if p.poll() is None:
                        p.send_signal(signal.SIGTERM)
                        p.wait(timeout=10)
    gap = next(m for m in markers if m["event"] == "gap")
    # The gap is the first batch left unanswered: at most the one in flight (10 samples,
    # 10 ms) before the last clock seen.
    assert gap["trial"] == "7A/50" and gap["time_s"] >= killed_at - 0.010 - 1e-9
    assert [m["event"] for m in markers] == ["start", "gap", "end"]
    # The replay reached the end of the trial (its own marker: this listener may match the
    # restarted node's publisher only after the last records went out).
    end = markers[-1]
    assert end["time_s"] - markers[0]["time_s"] == pytest.approx(14.99, abs=1e-6)
