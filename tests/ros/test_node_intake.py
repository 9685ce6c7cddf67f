"""How inputs reach muscle_node in real time (wfm_ros.stepping.intake): the newest value wins,
every message taken is counted, and the ones lost before the node took them are
estimated from sequence numbers, never inflated by a second publisher."""

from __future__ import annotations

import pytest

from tests.helpers.ros import ros_context, spinning, wait_for_subscribers, wait_until

rclpy = pytest.importorskip("rclpy")
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy, qos_profile_sensor_data  # noqa: E402
from std_msgs.msg import Float64  # noqa: E402

from wfm_ros.muscle_node import MuscleNode  # noqa: E402
from wfm_ros.runtime.qos import REPLAY_QOS  # noqa: E402
from wfm_ros.stepping.intake import SequenceGaps  # noqa: E402

QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
BURST = 3000  # messages published back to back, far faster than the 1 kHz tick


def info(sequence: int) -> dict:
    return {"publication_sequence_number": sequence}


def test_sequence_gaps_count_what_was_skipped():
    gaps = SequenceGaps()
    for s in (1, 2, 7, 8, 12):
        gaps.seen("/a", info(s))
    assert gaps.taken == 5 and gaps.dropped == 4 + 3
    gaps.seen("/b", info(40))  # a topic's first message: nothing known before it
    gaps.seen("/b", None)  # an RMW that gives no sequence numbers: counted, not estimated
    assert gaps.taken == 7 and gaps.dropped == 7


def test_a_second_publisher_is_flagged_as_soon_as_numbers_go_back():
    gaps = SequenceGaps()
    for s in (1, 2, 5):
        gaps.seen("/a", info(s))
    assert gaps.dropped == 2
    for s in (1, 6, 2, 40, 3):  # a second publisher's numbers interleaved: not estimated
        gaps.seen("/a", info(s))
    assert gaps.dropped == 2 and gaps.several_publishers == {"/a"}
    gaps.publishers("/a", 1)  # the graph says one publisher, but numbers went back this period
    assert gaps.several_publishers == {"/a"}
    gaps.publishers("/a", 1)  # a whole period alone: the estimate starts again
    assert gaps.several_publishers == set()
    for s in (50, 53):
        gaps.seen("/a", info(s))
    assert gaps.dropped == 2 + 2


def test_the_graph_flags_a_topic_with_several_publishers():
    gaps = SequenceGaps()
    gaps.publishers("/a", 2)
    for s in (1, 9, 30):
        gaps.seen("/a", info(s))
    assert gaps.dropped == 0 and gaps.several_publishers == {"/a"}
    gaps.publishers("/a", 1)
    assert gaps.several_publishers == set()


def test_a_burst_coalesces_the_newest_value_wins_and_every_message_is_accounted_for():
    with ros_context() as ctx:
        node = MuscleNode(context=ctx)
        pub_node = Node("burst", context=ctx)
        pub = pub_node.create_publisher(Float64, "activation", QOS)
        with spinning(ctx, node, pub_node):
            wait_for_subscribers(pub)
            gaps = node.intake.gaps
            pub.publish(Float64(data=0.1))
            wait_until(lambda: gaps.taken == 1, what="the first message taken")
            steps = node.stats.total_steps
            for k in range(BURST - 1):
                pub.publish(Float64(data=0.2 + 0.5 * k / BURST))
            pub.publish(Float64(data=0.9))
            wait_until(lambda: node.snapshot()["activation"][0] == 0.9, what="the burst's last value")
            wait_until(lambda: gaps.taken + gaps.dropped == BURST + 1, what="every message taken or estimated")
            assert gaps.dropped > 0  # DDS kept only the newest while the tick was away
            assert gaps.taken < BURST / 2  # coalesced: far fewer handled than sent
            assert node.stats.total_steps > steps  # the clock kept stepping through the burst
    assert not gaps.several_publishers


def test_two_publishers_on_one_input_are_reported_in_diagnostics():
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, parameter_overrides=[Parameter("diagnostics_period_s", value=0.05)])
        pubs_node = Node("two_publishers", context=ctx)
        pubs = [pubs_node.create_publisher(Float64, "activation", QOS) for _ in range(2)]
        reports: list[dict[str, str]] = []
        pubs_node.create_subscription(DiagnosticArray, "/diagnostics", lambda m: reports.append(
            {kv.key: kv.value for kv in m.status[0].values}), 10)
        with spinning(ctx, node, pubs_node):
            for pub in pubs:
                wait_for_subscribers(pub)
            wait_until(lambda: node.intake.gaps.several_publishers == {"/activation"},
                       what="the diagnostics timer sees both publishers in the graph")
            for k in range(200):
                pubs[k % 2].publish(Float64(data=0.3))
            wait_until(lambda: node.snapshot()["activation"][0] == 0.3, what="the inputs taken")
            wait_until(lambda: reports and int(reports[-1]["input_messages_taken"]) >= 1,
                       what="a report after the inputs")
            assert reports[-1]["topics_with_several_publishers"] == "1"
            assert reports[-1]["input_messages_dropped_estimate"] == "0"  # interleaved numbers: no estimate


def test_a_best_effort_publisher_drives_the_node_in_real_time():
    """Sensor-data QoS (REP 2003: best effort) on an input matches the intake, as a
    reliable publisher does."""
    with ros_context() as ctx:
        node = MuscleNode(context=ctx)
        pub_node = Node("sensor", context=ctx)
        pub = pub_node.create_publisher(Float64, "activation", qos_profile_sensor_data)
        with spinning(ctx, node, pub_node):
            wait_for_subscribers(pub)

            def delivered() -> bool:
                pub.publish(Float64(data=0.45))  # best effort: offered until one is taken
                return node.snapshot()["activation"][0] == 0.45
            wait_until(delivered, what="a best-effort value taken")


@pytest.mark.parametrize("override", [None, "best_effort"])
def test_a_qos_override_lets_a_sensor_data_publisher_step_a_sim_time_node(override):
    """Sim time takes every stamped input, reliably by default; the standard
    qos_overrides parameter makes the subscription best effort, and a REP 2003
    sensor-data publisher then steps the node."""
    import numpy as np
    from sensor_msgs.msg import PointCloud2

    from tests.helpers.ros import decode_state
    from wfm_core.bags.records import INPUT_COLUMNS
    from wfm_ros.runtime.messages import fill_state_record, new_state_record

    params = [Parameter("use_sim_time", value=True)]
    if override:
        params.append(Parameter("qos_overrides./inputs_stamped.subscription.reliability", value=override))
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, parameter_overrides=params)
        sensor = Node("sensor_replay", context=ctx)
        pub = sensor.create_publisher(PointCloud2, "inputs_stamped", qos_profile_sensor_data)
        records = []
        sensor.create_subscription(PointCloud2, "states", lambda m: records.append(decode_state(m)), QOS)
        # The node's own subscription, not the graph's view (which may still list a node
        # of the test before).
        (sub,) = [x for x in node.subscriptions if x.topic_name == "/inputs_stamped"]
        wanted = ReliabilityPolicy.BEST_EFFORT if override else ReliabilityPolicy.RELIABLE
        assert sub.qos_profile.reliability == wanted
        # The override is this subscription's only: rclpy writes it into the profile it is
        # handed, and the node hands it a copy of the shared one.
        assert REPLAY_QOS.reliability == ReliabilityPolicy.RELIABLE
        if not override:  # a reliable subscription does not match a best-effort publisher (DDS)
            sensor.destroy_node()
            node.destroy_node()
            return
        ref = float(node.muscles.model.p["reference_length"])
        msg = new_state_record("sensor", INPUT_COLUMNS)
        with spinning(ctx, node, sensor):
            wait_for_subscribers(pub)
            wait_until(lambda: sensor.count_publishers("/states") >= 1, what="the node's states publisher")
            # Best effort may lose a message while the match settles: one sample (1 ms on)
            # every 50 ms until the node's record of one comes back.
            for k in range(1, 200):
                cols = {"activation": np.array([0.5]), "length": np.array([ref])}
                fill_state_record(msg, msg.header.stamp, cols, INPUT_COLUMNS)
                msg.header.stamp.sec, msg.header.stamp.nanosec = 1, k * 1_000_000
                pub.publish(msg)
                try:
                    wait_until(lambda: records, 0.05, "a record of the best-effort input")
                    break
                except AssertionError:
                    continue
        assert records and records[-1]["activation"][0] == 0.5


def test_a_reliable_controllers_first_message_reaches_a_timer_stepped_node_in_another_process():
    """Each fresh reliable publisher, its first message sent as soon as its writer counts
    the node's two readers (discovery is not symmetric: the node's readers may not have
    matched the writer yet), is answered by a state record that used it. With best-effort
    readers alone that first message was dropped (bench_node: "no answer from
    muscle_node"); sent when the writer counted one reader, it was lost about once in
    170 runs (the one it counted was the best-effort twin)."""
    import subprocess
    import sys

    from sensor_msgs.msg import PointCloud2

    from wfm_core.bags.records import decode_record

    node = subprocess.Popen([sys.executable, "-m", "wfm_ros.muscle_node", "--ros-args", "-r", "__ns:=/first",
                             "-p", "aggregate_topics:=false"], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                            text=True)
    try:
        with ros_context() as ctx:
            probe = Node("first_message_probe", context=ctx)
            used: list[float] = []
            probe.create_subscription(PointCloud2, "/first/state",
                                      lambda m: used.append(float(decode_record(m)["activation"][0])), QOS)
            # The publishers live on a node no executor spins: destroying an entity of a
            # node another thread spins can kill that thread (ros2/rclpy#1284), and the
            # probe would then hear nothing more.
            controller = Node("first_message_controller", context=ctx)
            with spinning(ctx, probe):
                wait_until(lambda: probe.count_publishers("/first/state") > 0 and used, timeout=30,
                           what="the node's first state records")
                for attempt, value in enumerate((0.125, 0.25, 0.375)):
                    pub = controller.create_publisher(Float64, "/first/activation", QOS)
                    # The writer has matched both of the node's readers: the reliable one
                    # is what keeps the first message, and a writer that counts only the
                    # best-effort twin sends it best effort (the docs' controller waits so).
                    wait_for_subscribers(pub, 2)
                    pub.publish(Float64(data=value))  # once
                    wait_until(lambda value=value: value in used, timeout=3.0,
                               what=f"a state record that used the first message of publisher {attempt + 1}")
                    controller.destroy_publisher(pub)
            controller.destroy_node()
    finally:
        node.terminate()
        node.wait(timeout=10)


def test_an_input_stepped_node_steps_once_for_each_message_of_either_kind_of_publisher():
    """step_on=input: a reliable publisher's message (heard by both readers) is one step,
    not two; a sensor-data (best-effort) publisher drives the node with no overrides."""
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, parameter_overrides=[Parameter("step_on", value="input")])
        pub_node = Node("either", context=ctx)
        reliable = pub_node.create_publisher(Float64, "activation", QOS)
        sensor = pub_node.create_publisher(Float64, "activation", qos_profile_sensor_data)
        with spinning(ctx, node, pub_node):
            wait_for_subscribers(reliable, 2)  # the reliable reader and its best-effort twin
            wait_for_subscribers(sensor, 1)
            steps = node.stats.total_steps
            for k in range(20):
                reliable.publish(Float64(data=0.01 * (k + 1)))
                wait_until(lambda k=k: node.snapshot()["activation"][0] == 0.01 * (k + 1), timeout=3.0,
                           what=f"reliable message {k + 1} stepped")
            wait_until(lambda: node.intake.gaps.taken >= 20, what="the messages counted")
            assert node.stats.total_steps - steps == 20  # once each, though each came twice

            def delivered() -> bool:
                sensor.publish(Float64(data=0.6))  # best effort: offered until one is taken
                return node.snapshot()["activation"][0] == 0.6
            wait_until(delivered, what="a best-effort value stepped")
