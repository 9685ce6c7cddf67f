"""One message from any process on the domain must not kill a node, stall it or lock
honest senders out (issue "No message kills a node"): each node process is sent what
once ended or stalled it, and must answer, keep stepping and finalise its bag."""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from tests.helpers import ROOT
from tests.helpers.ros import ros_context, spinning, wait_for_subscribers, wait_until

rclpy = pytest.importorskip("rclpy")
from builtin_interfaces.msg import Time  # noqa: E402
from rcl_interfaces.msg import Parameter as ParameterMsg  # noqa: E402
from rcl_interfaces.msg import ParameterValue  # noqa: E402
from rcl_interfaces.srv import SetParameters, SetParametersAtomically  # noqa: E402
from rclpy.duration import Duration  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from sensor_msgs.msg import JointState, PointCloud2  # noqa: E402
from std_msgs.msg import Header  # noqa: E402

from wfm_core.bags.records import INPUT_COLUMNS, RESET, TIME_OFFSET, decode_samples  # noqa: E402
from wfm_ros.muscle_node import MuscleNode  # noqa: E402
from wfm_ros.runtime.messages import BATCH_COLUMNS, fill_state_record, new_state_record  # noqa: E402
from wfm_ros.runtime.qos import QOS, REPLAY_QOS  # noqa: E402
from wfm_ros.runtime.services import call  # noqa: E402


def _start(module: str, *params: str, namespace: str) -> subprocess.Popen:
    args = [sys.executable, "-m", module, "--ros-args", "-r", f"__ns:=/{namespace}"]
    for p in params:
        args += ["-p", p]
    return subprocess.Popen(args, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)


def _stop(proc: subprocess.Popen, timeout: float = 15.0) -> tuple[int, str]:
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
    try:
        out, _ = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        out, _ = proc.communicate()
    return proc.returncode, out


def _call(node: Node, srv_type, name: str, request, timeout: float = 20.0):
    client = node.create_client(srv_type, name)
    assert client.wait_for_service(timeout_sec=timeout), f"{name} never appeared"
    response = call(client, request, timeout)
    node.destroy_client(client)
    assert response is not None, f"{name}: no answer within {timeout} s"
    return response


def _hostile_parameter(name: str) -> ParameterMsg:
    return ParameterMsg(name=name, value=ParameterValue(type=255))


@pytest.mark.parametrize(("module", "node_name", "params", "good"), [
    ("wfm_ros.muscle_node", "muscle_node", (), ("input_timeout_s", 0.7)),
    ("wfm_ros.recorder_node", "bag_recorder", ("output:={bag}",), ("flush_period_s", 0.4)),
    ("wfm_ros.ramp_protocol_node", "ramp_protocol_node", ("expected_subscribers:=5",), None),
])
def test_a_parameter_value_of_no_type_is_refused_and_the_node_goes_on(tmp_path, module, node_name, params, good):
    """SetParameters and SetParametersAtomically with ParameterValue.type 255: refused
    with the reason (before, "255 is not a valid Parameter.Type" ended the process), and
    the node answers the next request."""
    ns = f"hostile_{node_name}"
    proc = _start(module, *(p.format(bag=tmp_path / "bag") for p in params), namespace=ns)
    try:
        with ros_context() as ctx:
            client = Node("hostile_client", context=ctx)
            with spinning(ctx, client):
                service = f"/{ns}/{node_name}"
                answer = _call(client, SetParameters, f"{service}/set_parameters",
                               SetParameters.Request(parameters=[_hostile_parameter("rate_hz")]))
                assert len(answer.results) == 1 and not answer.results[0].successful
                assert "255" in answer.results[0].reason
                atomic = _call(client, SetParametersAtomically, f"{service}/set_parameters_atomically",
                               SetParametersAtomically.Request(parameters=[_hostile_parameter("x")]))
                assert not atomic.result.successful
                assert proc.poll() is None
                if good is not None:
                    name, value = good
                    ok = _call(client, SetParameters, f"{service}/set_parameters", SetParameters.Request(
                        parameters=[Parameter(name, value=value).to_parameter_msg()]))
                    assert ok.results[0].successful, ok.results[0].reason
    finally:
        code, out = _stop(proc)
    assert "Traceback" not in out, out[-2000:]


def _batch(stamp: Time, offsets: np.ndarray) -> PointCloud2:
    """A one-muscle batch state record whose samples lie at `offsets` [s] from `stamp`."""
    n = offsets.size
    columns = {name: np.ones((n, 1)) for name in BATCH_COLUMNS}
    columns[TIME_OFFSET] = offsets.reshape(n, 1)
    return fill_state_record(new_state_record("test", BATCH_COLUMNS), stamp, columns, BATCH_COLUMNS)


def test_the_recorder_records_hostile_records_and_finalises_its_bag(tmp_path):
    """/states records with a time offset of 1e300, NaN, and a header of -2^31 seconds:
    the recorder records them as they came, makes no JointState of them, counts them,
    goes on recording, and finalises the bag at SIGTERM (before, OverflowError,
    ValueError and struct.error ended it with the bag unfinished)."""
    from wfm_core import bags

    bag = tmp_path / "hostile"
    proc = _start("wfm_ros.recorder_node", f"output:={bag}", "topics:=[/hostile/states]",
                  "joint_states_from:=/hostile/states", namespace="hostile")
    try:
        with ros_context() as ctx:
            sender = Node("hostile_sender", context=ctx)
            pub = sender.create_publisher(PointCloud2, "/hostile/states", REPLAY_QOS)
            with spinning(ctx, sender):
                wait_for_subscribers(pub, timeout=30)
                good = _batch(Time(sec=10, nanosec=0), np.array([-0.002, -0.001, 0.0]))
                pub.publish(good)
                for stamp, offsets in ((Time(sec=11), np.array([-1e300, 0.0])),
                                       (Time(sec=12), np.array([math.nan, 0.0])),
                                       (Time(sec=-2**31), np.array([-0.001, 0.0]))):
                    pub.publish(_batch(stamp, offsets))
                pub.publish(_batch(Time(sec=13, nanosec=0), np.array([-0.001, 0.0])))
                time.sleep(1.0)  # the recorder's subscription takes them (no answer to wait on)
                assert proc.poll() is None
    finally:
        code, out = _stop(proc)
    assert code == 0 and "Traceback" not in out, out[-2000:]
    assert "no JointState made of it" in out
    found = bags.read_bag(bag, require_whole=True)  # metadata.yaml written: finalised
    topics = {found.scan.channels[m.channel_id].topic for m in found.scan.messages}
    counts = {t: sum(found.scan.channels[m.channel_id].topic == t for m in found.scan.messages) for t in topics}
    assert counts["/hostile/states"] == 5  # every record as it came
    assert counts["/muscle_states"] == 3 + 2  # JointStates of the two good records' samples


def test_the_recorder_stops_within_two_seconds_while_traffic_flows(tmp_path):
    """SIGTERM with /states arriving without a pause: the drain stops after
    DRAIN_LIMIT_S and the bag is finalised (before, it waited for 50 ms of silence that
    never came)."""
    bag = tmp_path / "busy"
    proc = _start("wfm_ros.recorder_node", f"output:={bag}", "topics:=[/busy/states]", namespace="busy")
    try:
        with ros_context() as ctx:
            sender = Node("busy_sender", context=ctx)
            pub = sender.create_publisher(PointCloud2, "/busy/states", REPLAY_QOS)
            wait_for_subscribers(pub, timeout=30)
            t_end = time.monotonic() + 1.0
            k = 0
            while time.monotonic() < t_end:
                pub.publish(_batch(Time(sec=1, nanosec=k * 1_000_000), np.array([0.0])))
                k += 1
                time.sleep(0.001)
            proc.send_signal(signal.SIGTERM)
            signalled = time.monotonic()
            record = _batch(Time(sec=2), np.array([0.0]))
            while proc.poll() is None and time.monotonic() - signalled < 10.0:
                pub.publish(record)  # back to back: never 50 ms of silence
            took = time.monotonic() - signalled
    finally:
        code, out = _stop(proc)
    assert took < 2.0, f"the recorder took {took:.2f} s to stop"
    assert code == 0 and (bag / "metadata.yaml").exists(), out[-2000:]


def test_a_backlog_left_when_the_writers_are_gone_is_recorded_whole(tmp_path):
    """A writer far ahead of the recorder (batch records of 100 samples, each written
    with its 300 JointState messages) leaves, then SIGTERM: with `stop_drain_s` 15 (what
    a replay gives its recorder) the bag holds every record, past the default 1 s
    (before, the drain stopped after 1 s and the tail of a replay was lost)."""
    from wfm_core.bags.layout import read_metadata

    bag = tmp_path / "behind"
    proc = _start("wfm_ros.recorder_node", f"output:={bag}", "topics:=[/behind/states]",
                  "joint_states_from:=/behind/states", "stop_drain_s:=15.0", namespace="behind")
    records, samples = 1500, 100
    offsets = (np.arange(samples) - (samples - 1)) * 1e-3
    try:
        with ros_context() as ctx:
            sender = Node("behind_sender", context=ctx)
            pub = sender.create_publisher(PointCloud2, "/behind/states", REPLAY_QOS)
            wait_for_subscribers(pub, timeout=30)
            for k in range(records):
                pub.publish(_batch(Time(sec=1 + k // 10, nanosec=(k % 10) * 100_000_000), offsets))
            assert pub.wait_for_all_acked(Duration(seconds=30))  # all in the recorder's queue
        # The sender's participant is gone (its context shut down): no writer is left.
        proc.send_signal(signal.SIGTERM)
    finally:
        code, out = _stop(proc)
    assert code == 0 and "Traceback" not in out, out[-2000:]
    assert "still queued at the stop" in out  # it was behind: the drain did the rest
    counts = {t["topic_metadata"]["name"]: t["message_count"]
              for t in read_metadata(bag)["topics_with_message_count"]}
    assert counts["/behind/states"] == records and counts["/muscle_states"] == records * samples, (counts, out[-1500:])


def _stamped(stamp_ns: int, offsets: np.ndarray, activation: float = 0.5, length: float = 0.0733) -> PointCloud2:
    n = offsets.size
    columns = {"activation": np.full((n, 1), activation), "length": np.full((n, 1), length),
               TIME_OFFSET: offsets.reshape(n, 1), RESET: np.zeros((n, 1))}
    names = (*INPUT_COLUMNS, TIME_OFFSET, RESET)
    stamp = Time(sec=stamp_ns // 1_000_000_000, nanosec=stamp_ns % 1_000_000_000)
    return fill_state_record(new_state_record("test", names), stamp, columns, names)


def test_a_sim_time_node_refuses_stamped_inputs_it_cannot_step_and_stays_prompt():
    """Sim time: a time offset of -1e300 (before, OverflowError ended the node) and
    10,000 samples 10 s apart (before, minutes of stepping with no diagnostics) are each
    refused at once; the next honest message steps the node."""
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, parameter_overrides=[Parameter("use_sim_time", value=True),
                                                             Parameter("per_muscle_topics", value=False)])
        sender = Node("stamped_sender", context=ctx)
        pub = sender.create_publisher(PointCloud2, "inputs_stamped", REPLAY_QOS)
        records = []
        sender.create_subscription(PointCloud2, "states", records.append, REPLAY_QOS)
        with spinning(ctx, node, sender):
            wait_for_subscribers(pub)
            start_ns = 5_000_000_000
            pub.publish(_stamped(start_ns, np.array([0.0])))  # model time starts here
            wait_until(lambda: records, what="the first record")
            malformed = node.malformed_messages
            began = time.monotonic()
            pub.publish(_stamped(start_ns + 1_000_000, np.array([-1e300, 0.0])))
            pub.publish(_stamped(start_ns + 1_000_000, -10.0 * np.arange(10_000)[::-1]))
            wait_until(lambda: node.malformed_messages == malformed + 2, what="both refused")
            assert time.monotonic() - began < 5.0
            count = len(records)
            pub.publish(_stamped(start_ns + 3_000_000, np.array([-0.001, 0.0]), activation=0.25))
            wait_until(lambda: len(records) > count, what="the next honest message stepped")
            _, columns = decode_samples(records[-1])
            assert float(columns["activation"][-1, 0]) == 0.25


def test_a_stamp_from_the_future_does_not_lock_honest_senders_out():
    """Real time: one message stamped 0.95 s ahead of the node's clock (within its lead)
    is taken as stamped now; an honest message right after it is applied at once (before,
    it was refused as out of order until the clock passed the future stamp)."""
    with ros_context() as ctx:
        node = MuscleNode(context=ctx)
        sender = Node("future_sender", context=ctx)
        pub = sender.create_publisher(PointCloud2, "inputs_stamped", QOS)
        with spinning(ctx, node, sender):
            wait_for_subscribers(pub, 2)
            now = node.get_clock().now().nanoseconds
            pub.publish(_stamped(now + 950_000_000, np.array([0.0]), activation=0.9))
            wait_until(lambda: node.snapshot()["activation"][0] == 0.9, what="the future message applied")
            began = time.monotonic()
            pub.publish(_stamped(node.get_clock().now().nanoseconds, np.array([0.0]), activation=0.2))
            wait_until(lambda: node.snapshot()["activation"][0] == 0.2, timeout=0.8,
                       what="the honest message applied before the future stamp's time")
            assert time.monotonic() - began < 0.8
            assert node.stamps.counts.out_of_order_inputs == 0


def test_a_fifo_parameter_set_is_refused_and_sigterm_still_works(tmp_path):
    """parameter_set naming a FIFO: refused at once in one line (before, the node blocked
    opening it and ignored SIGTERM)."""
    fifo = tmp_path / "set.yaml"
    os.mkfifo(fifo)
    began = time.monotonic()
    result = subprocess.run([sys.executable, "-m", "wfm_ros.muscle_node", "--ros-args", "-p",
                             f"parameter_set:={fifo}"], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and "not a regular file (a FIFO)" in result.stderr, result.stderr
    assert time.monotonic() - began < 30.0


@pytest.mark.parametrize("node", ["muscle_node", "body_node"])
def test_a_body_that_includes_a_fifo_is_refused_by_the_nodes_as_by_wfm_body(tmp_path, node):
    """`body` naming an MJCF whose include is a FIFO: one line naming the file, exit 2
    (the nodes hung opening it, as `wfm body` did: tests/core/cli/test_hostile_bodies.py)."""
    pytest.importorskip("mujoco")
    os.mkfifo(tmp_path / "part.xml")
    body = tmp_path / "body.xml"
    body.write_text('<mujoco><include file="part.xml"/><worldbody/></mujoco>')
    result = subprocess.run([sys.executable, "-m", f"wfm_ros.{node}", "--ros-args", "-p", f"body:={body}"],
                            cwd=ROOT, capture_output=True, text=True, timeout=60)
    lines = [line for line in result.stderr.splitlines() if "DDS kept" not in line and line.strip()]
    assert result.returncode == 2 and len(lines) == 1, result.stderr
    assert f"{body}: <include file='part.xml'>" in lines[0] and "not a regular file (a FIFO)" in lines[0]


@pytest.mark.parametrize(("module", "args", "needle"), [
    ("wfm_ros.muscle_node", ["--foo"], "unknown argument '--foo': parameters go after --ros-args"),
    ("wfm_ros.muscle_node", ["--ros-args", "--params-file", "{bad_yaml}"], "not YAML: expected ',' or ']'"),
    ("wfm_ros.body_node", ["--ros-args", "-p", "body:=/nowhere/body.xml"], "body /nowhere/body.xml: no such file"),
    ("wfm_ros.body_loop", ["--body", "nosuch"], "'nosuch': neither an MJCF file nor a MyoSuite model"),
])
def test_small_mistakes_are_one_line_naming_what_was_given(tmp_path, module, args, needle):
    """An argument outside --ros-args (ignored silently before), a parameters file that
    is not YAML (rcl's two-line parser trace before), a missing body named as the node
    calls it (`body`, not `--mjcf`), a body_loop body that is not there (18 lines of
    traceback before)."""
    bad_yaml = tmp_path / "params.yaml"
    bad_yaml.write_text("muscle_node:\n  ros__parameters:\n    rate_hz: [1, 2\n")
    args = [a.format(bad_yaml=bad_yaml) for a in args]
    result = subprocess.run([sys.executable, "-m", module, *args], cwd=ROOT, capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 2, result.stderr
    lines = [line for line in result.stderr.splitlines() if "DDS kept" not in line and line.strip()]
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in result.stderr, result.stderr


@pytest.mark.parametrize(("args", "needle"), [
    (["-p", "muscles:=[with space]"], "is not a ROS name token"),
    (["-p", "muscles:=[a, 'b/c']"], "is not a ROS name token"),
    (["--foo"], "unknown ROS arguments"),
])
def test_bad_names_and_arguments_are_one_line(args, needle):
    result = subprocess.run([sys.executable, "-m", "wfm_ros.muscle_node", "--ros-args", *args], cwd=ROOT,
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2, result.stderr
    lines = [line for line in result.stderr.splitlines() if "DDS kept" not in line and line.strip()]
    assert len(lines) == 1 and needle in lines[0] and "Traceback" not in result.stderr, result.stderr


def test_a_sim_time_node_steps_on_stamped_lengths_and_refuses_a_stamp_that_is_not_a_time():
    """Sim time with a body's muscles: muscle_lengths stamped with a time step the model
    to it and are answered with that stamp; a stamp of negative seconds is refused and
    counted (no answer, no step), and the node answers the next honest one."""
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, parameter_overrides=[
            Parameter("use_sim_time", value=True), Parameter("body", value="myoelbow"),
            Parameter("muscles", value=["BIClong"]), Parameter("rate_hz", value=500.0),
            Parameter("per_muscle_topics", value=False)])
        sender = Node("lengths_sender", context=ctx)
        pub = sender.create_publisher(JointState, "muscle_lengths", QOS)
        answers: list[JointState] = []
        sender.create_subscription(JointState, "muscle_states", answers.append, QOS)
        length = float(node.muscles.model.p["reference_length"][0])

        def send(sec: int, nanosec: int) -> None:
            pub.publish(JointState(header=Header(stamp=Time(sec=sec, nanosec=nanosec)), name=["BIClong"],
                                   position=[length]))

        with spinning(ctx, node, sender):
            wait_for_subscribers(pub)
            wait_until(lambda: (send(1, 0), answers)[1], what="the first answer")
            assert (answers[-1].header.stamp.sec, answers[-1].header.stamp.nanosec) == (1, 0)
            invalid = node.stamps.counts.invalid_stamps
            send(-5, 0)
            wait_until(lambda: node.stamps.counts.invalid_stamps == invalid + 1, what="the bad stamp counted")
            send(1, 10_000_000)  # 10 ms on: five steps of 2 ms
            wait_until(lambda: any((a.header.stamp.sec, a.header.stamp.nanosec) == (1, 10_000_000) for a in answers),
                       what="the next honest answer")
            assert {(a.header.stamp.sec, a.header.stamp.nanosec) for a in answers} == {(1, 0), (1, 10_000_000)}
            assert node.muscles.model_time == pytest.approx(1.01)
