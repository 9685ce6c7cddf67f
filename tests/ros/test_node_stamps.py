"""Hostile or malformed stamps and records: refused and counted, never a crash, never
the reference for what comes next; parameters the node cannot honour at run time are
refused with the reason; and a fuzz of random bytes, field layouts and stamps through
a live node, which stays up and publishes nothing non-finite."""

from __future__ import annotations

import time

import numpy as np
import pytest

from tests.helpers.ros import decode_state, ros_context, spinning, stamp_s, wait_for_subscribers, wait_until
from wfm_ros.stepping.stamps import ACCEPT, NS_PER_S, RESTART, StampGate, stamp_ns

rclpy = pytest.importorskip("rclpy")
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402
from sensor_msgs.msg import PointCloud2, PointField  # noqa: E402
from std_srvs.srv import Trigger  # noqa: E402

from wfm_core.bags.records import INPUT_COLUMNS  # noqa: E402
from wfm_ros.muscle_node import MuscleNode  # noqa: E402
from wfm_ros.runtime.messages import fill_state_record, new_state_record  # noqa: E402
from wfm_ros.runtime.services import call  # noqa: E402

QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
INT32_MAX = 2**31 - 1


# ---- the rules, without ROS ---------------------------------------------------------------
def test_only_times_are_stamps():
    assert stamp_ns(0, 0) == 0
    assert stamp_ns(INT32_MAX, NS_PER_S - 1) == INT32_MAX * NS_PER_S + NS_PER_S - 1
    assert stamp_ns(-1, 0) is None
    assert stamp_ns(1, NS_PER_S) is None
    assert stamp_ns(1, -1) is None


def test_real_time_refuses_the_future_and_the_late_and_forgets_on_reset():
    gate = StampGate(1.0)
    now = 1_000 * NS_PER_S
    assert gate.real_time(now, now) == ACCEPT
    assert gate.real_time(INT32_MAX * NS_PER_S, now) != ACCEPT  # far future: refused...
    assert gate.real_time(now + NS_PER_S // 2, now) == ACCEPT  # ...and not the reference
    # A stamp ahead of the node's clock is applied at the clock's time, so an honest
    # sender at the node's clock is not locked out by it...
    assert gate.real_time(now, now) == ACCEPT
    assert gate.real_time(now - 1, now) != ACCEPT  # ...while an older stamp is out of order
    assert gate.real_time(None, now) != ACCEPT
    gate.reset()
    assert gate.real_time(now, now) == ACCEPT  # history forgotten
    assert gate.counts.as_dict() == {"invalid_stamps": 1, "stamps_far_from_clock": 1, "out_of_order_inputs": 1,
                                     "timeline_restarts": 0}


def test_sim_time_refuses_stamps_far_from_the_clock_and_restarts_on_time_going_back():
    gate = StampGate(10.0)
    assert gate.sim_time(5 * NS_PER_S, 0) == ACCEPT  # no clock yet: nothing to compare with
    assert gate.sim_time(6 * NS_PER_S, 5 * NS_PER_S) == ACCEPT
    assert gate.sim_time(INT32_MAX * NS_PER_S, 6 * NS_PER_S) != ACCEPT
    assert gate.sim_time(0, 50 * NS_PER_S) != ACCEPT  # far behind the clock: refused, no restart
    assert gate.sim_time(2 * NS_PER_S, 1 * NS_PER_S) == RESTART  # the driver set the clock back
    assert gate.counts.stamps_far_from_clock == 2 and gate.counts.timeline_restarts == 1


# ---- through a live node --------------------------------------------------------------------
class Driver:
    """Publishes raw records, stamps and clocks at a node; keeps the records it publishes."""

    def __init__(self, context):
        self.node = Node("stamp_driver", context=context)
        self.inputs = self.node.create_publisher(PointCloud2, "inputs_stamped", QOS)
        self.clock = self.node.create_publisher(Clock, "/clock", QOS)
        self.records: list[tuple[float, dict]] = []
        self.node.create_subscription(PointCloud2, "states", lambda m: self.records.append(
            (stamp_s(m), decode_state(m))), QOS)
        self.reset = self.node.create_client(Trigger, "/muscle_node/reset")
        self._msg = new_state_record("driver", INPUT_COLUMNS)

    def send(self, sec: int, nanosec: int, activation: float, length: float) -> None:
        cols = {"activation": np.array([activation]), "length": np.array([length])}
        msg = fill_state_record(self._msg, self._msg.header.stamp, cols, INPUT_COLUMNS)
        msg.header.stamp.sec, msg.header.stamp.nanosec = sec, nanosec
        self.inputs.publish(msg)

    def send_clock(self, sec: int, nanosec: int = 0) -> None:
        msg = Clock()
        msg.clock.sec, msg.clock.nanosec = sec, nanosec
        self.clock.publish(msg)


def now_sec_ns(node) -> tuple[int, int]:
    return divmod(node.get_clock().now().nanoseconds, NS_PER_S)


def test_real_time_node_survives_hostile_stamps_and_reset_clears_the_history():
    with ros_context() as ctx:
        node = MuscleNode(context=ctx)
        drive = Driver(ctx)
        ref = node.muscles.model.p["reference_length"]
        with spinning(ctx, node, drive.node):
            wait_for_subscribers(drive.inputs)
            counts = node.stamps.counts
            # In real time the tick takes the newest input: each hostile one is sent after
            # the one before was seen, so none supersedes another.
            drive.send(-1, 0, 0.9, ref)  # not a time: used to end the process
            wait_until(lambda: counts.invalid_stamps == 1, what="negative stamp refused")
            drive.send(INT32_MAX, 0, 0.9, ref)  # far future: used to block every later input
            wait_until(lambda: counts.stamps_far_from_clock == 1, what="far-future stamp refused")
            drive.send(5, NS_PER_S + 3, 0.9, ref)  # nanoseconds out of range
            wait_until(lambda: counts.invalid_stamps == 2, what="nanoseconds out of range refused")
            sec, ns = now_sec_ns(node)
            drive.send(sec, ns, 0.4, ref)
            wait_until(lambda: node.snapshot()["activation"][0] == 0.4, what="an honest input after hostile ones")
            assert counts.invalid_stamps == 2 and counts.stamps_far_from_clock == 1
            assert node.snapshot()["activation"][0] == 0.4
            drive.send(sec, ns + 500_000, 0.5, ref)  # half a millisecond later: the new reference
            wait_until(lambda: node.snapshot()["activation"][0] == 0.5, what="next input")
            drive.send(sec, ns, 0.6, ref)  # older: refused
            wait_until(lambda: counts.out_of_order_inputs == 1, what="the late input refused")
            assert call(drive.reset, Trigger.Request(), 10.0).success
            drive.send(sec, ns, 0.6, ref)  # after ~/reset the history is gone
            wait_until(lambda: node.snapshot()["activation"][0] == 0.6, what="input after reset")
            assert counts.out_of_order_inputs == 1


def test_sim_time_node_survives_negative_clock_and_stamps():
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, parameter_overrides=[Parameter("use_sim_time", value=True)])
        drive = Driver(ctx)
        ref = node.muscles.model.p["reference_length"]
        with spinning(ctx, node, drive.node):
            wait_for_subscribers(drive.clock, 2)  # the node's own /clock and rclpy's time source
            wait_for_subscribers(drive.inputs)
            drive.send_clock(-1)  # used to raise inside rclpy's time source and end the process
            # Seen by the node's handler, so by rclpy's time source in the same executor pass.
            wait_until(lambda: node.stamps.counts.invalid_stamps == 1, what="the negative /clock refused")
            drive.send(-1, 0, 0.9, ref)
            drive.send_clock(1)
            drive.send(1, 1_000_000, 0.3, ref)
            wait_until(lambda: any(t == pytest.approx(1.001) for t, _ in drive.records), what="record at 1.001 s")
            drive.send(INT32_MAX, 0, 0.9, ref)  # far from the clock: refused, not a new timeline
            drive.send(1, 2_000_000, 0.3, ref)
            wait_until(lambda: any(t == pytest.approx(1.002) for t, _ in drive.records), what="record at 1.002 s")
            counts = node.stamps.counts
            assert counts.invalid_stamps == 2 and counts.stamps_far_from_clock == 1
            assert all(t < 2.0 for t, _ in drive.records)


def test_use_sim_time_cannot_be_switched_at_run_time():
    with ros_context() as ctx:
        node = MuscleNode(context=ctx)
        drive = Driver(ctx)
        with spinning(ctx, node, drive.node):
            result = node.set_parameters([Parameter("use_sim_time", value=True)])[0]
            assert not result.successful and "restart the node" in result.reason
            assert node.get_parameter("use_sim_time").value is False
            assert not node._time_source.ros_time_is_active
            wait_until(lambda: len(drive.records) > 5, what="records after the refused change")
            assert drive.records[-1][0] > 1e9  # still stamped with the wall clock


def random_record(rng: np.random.Generator, stamp: tuple[int, int]) -> PointCloud2:
    """A PointCloud2 with random fields, layout, sizes and bytes (sometimes a valid one
    with random values)."""
    msg = PointCloud2()
    msg.header.stamp.sec, msg.header.stamp.nanosec = stamp
    n_fields = int(rng.integers(0, 4))
    names = ["activation", "length", "x", ""]
    msg.fields = [PointField(name=str(rng.choice(names)), offset=int(rng.integers(0, 40)),
                             datatype=int(rng.integers(0, 10)), count=int(rng.integers(0, 3)))
                  for _ in range(n_fields)]
    msg.width, msg.height = int(rng.integers(0, 3)), int(rng.integers(0, 3))
    msg.point_step = int(rng.choice([0, 8, 16, 24, int(rng.integers(0, 64))]))
    msg.row_step = int(rng.integers(0, 64))
    msg.is_bigendian = bool(rng.random() < 0.2)
    size = msg.width * msg.point_step if rng.random() < 0.7 else int(rng.integers(0, 80))
    msg.data = rng.integers(0, 256, size, dtype=np.uint8).tobytes()
    if rng.random() < 0.3:  # a well-formed record with hostile values
        values = rng.choice([np.nan, np.inf, -np.inf, -1.0, 0.0, 1e308, 0.5, 7.0], 2)
        msg = fill_state_record(new_state_record("fuzz", INPUT_COLUMNS), msg.header.stamp,
                                {"activation": values[:1], "length": values[1:]}, INPUT_COLUMNS)
    return msg


def random_stamp(rng: np.random.Generator, now_s: int) -> tuple[int, int]:
    sec = int(rng.choice([-1, -(2**31), 0, INT32_MAX, now_s, now_s + int(rng.integers(-5, 5)),
                          int(rng.integers(-(2**31), 2**31))]))
    nanosec = int(rng.choice([0, NS_PER_S - 1, NS_PER_S, 2**32 - 1, int(rng.integers(0, 2**32))]))
    return sec, nanosec


@pytest.mark.parametrize("sim_time", [False, True], ids=["real_time", "sim_time"])
def test_fuzz_random_records_and_stamps_through_a_live_node(sim_time):
    rng = np.random.default_rng(20261216 + sim_time)
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, parameter_overrides=[Parameter("use_sim_time", value=sim_time)])
        drive = Driver(ctx)
        ref = node.muscles.model.p["reference_length"]
        with spinning(ctx, node, drive.node):
            wait_for_subscribers(drive.inputs)
            if sim_time:
                wait_for_subscribers(drive.clock, 2)
            now_s = int(time.time())
            for _ in range(600):
                drive.inputs.publish(random_record(rng, random_stamp(rng, now_s)))
                if sim_time and rng.random() < 0.3:
                    drive.send_clock(*random_stamp(rng, now_s))
            for pub in (drive.inputs, drive.clock):
                assert pub.wait_for_all_acked(rclpy.duration.Duration(seconds=10.0))
            # Still up and answering: an honest input takes effect. Fuzzed messages may
            # still wait in the node's queue (acked is not yet taken), and one stamped up
            # to max_stamp_lead_s ahead makes an honest input stamped now look late
            # (real time): ~/reset forgets it, so reset and send until the queue is drained.
            deadline = time.monotonic() + 30.0
            while node.snapshot()["activation"][0] != 0.25:
                assert time.monotonic() < deadline, "no honest input took effect after the fuzz"
                if sim_time:
                    drive.send_clock(100)
                    drive.send(100, 1_000_000, 0.25, ref)
                else:
                    assert call(drive.reset, Trigger.Request(), 10.0).success
                    drive.send(*now_sec_ns(node), 0.25, ref)
                try:
                    wait_until(lambda: node.snapshot()["activation"][0] == 0.25, 0.5, "the honest input")
                except AssertionError:
                    continue
            records = list(drive.records)
    assert records
    for _, cols in records:
        for name, values in cols.items():
            assert np.isfinite(values).all(), name
