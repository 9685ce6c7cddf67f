"""Randomly malformed messages, every field of every input (hypothesis, a fixed seed):
the muscle node's input handlers, real time and sim time, the parameter services of
every node, and the recorder's record handling. Each case goes to the node's own
callback (thousands of cases in seconds); a second test sends a few hundred of them
over DDS to node processes. Whatever comes, the nodes stay up and every output they
hold is finite."""

from __future__ import annotations

import math
import subprocess
import sys

import numpy as np
import pytest

from tests.helpers import ROOT
from tests.helpers.ros import ros_context, spinning, wait_for_subscribers, wait_until

pytest.importorskip("rclpy")
hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, given, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402
from rcl_interfaces.msg import Parameter as ParameterMsg  # noqa: E402
from rcl_interfaces.msg import ParameterValue  # noqa: E402
from rcl_interfaces.srv import SetParameters, SetParametersAtomically  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from rclpy.serialization import serialize_message  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402
from sensor_msgs.msg import PointCloud2, PointField  # noqa: E402
from std_msgs.msg import Float64, Float64MultiArray  # noqa: E402

from wfm_ros.muscle_node import MuscleNode  # noqa: E402
from wfm_ros.runtime.qos import QOS, REPLAY_QOS  # noqa: E402
from wfm_ros.runtime.services import call  # noqa: E402

FUZZ = settings(max_examples=1500, derandomize=True, deadline=None, database=None,
                suppress_health_check=list(HealthCheck))

# Numbers as they come over the wire: ordinary ones, the edges of float64, NaN and inf.
WILD_FLOATS = st.one_of(st.floats(allow_nan=True, allow_infinity=True, width=64),
                        st.sampled_from([0.0, -0.0, 1e-300, -1e300, 1e300, 0.0733, 0.5, 1.0]))
INT32 = st.integers(-2**31, 2**31 - 1)
UINT32 = st.integers(0, 2**32 - 1)
FIELD_NAMES = st.sampled_from(["activation", "length", "time_offset", "reset", "force", "x", ""])


@st.composite
def point_clouds(draw) -> PointCloud2:
    """A PointCloud2 with any header, fields, shape and bytes: mostly near a real
    inputs_stamped record, some far from it."""
    n_fields = draw(st.integers(0, 6))
    fields = [PointField(name=draw(FIELD_NAMES), offset=draw(st.integers(0, 64)),
                         datatype=draw(st.sampled_from([8, 7, 1, 0, 9, 255])), count=draw(st.integers(0, 3)))
              for _ in range(n_fields)]
    height, width = draw(st.integers(0, 40)), draw(st.integers(0, 3))
    point_step = draw(st.sampled_from([0, 8, 16, 32, 8 * max(n_fields, 1), 1000]))
    if draw(st.booleans()):
        values = draw(st.lists(WILD_FLOATS, min_size=0, max_size=160))
        data = np.asarray(values, dtype="<f8").tobytes()
    else:
        data = draw(st.binary(max_size=400))
    msg = PointCloud2(fields=fields, height=height, width=width, point_step=point_step,
                      row_step=point_step * width, is_bigendian=draw(st.booleans()), is_dense=draw(st.booleans()))
    msg.data = list(data)
    msg.header.stamp.sec = draw(INT32)
    msg.header.stamp.nanosec = draw(UINT32)
    return msg


def _random_cloud(rng: np.random.Generator) -> PointCloud2:
    """An inputs_stamped-shaped record with random shape, stamp and (often wild) values."""
    names = ["activation", "length", "time_offset", "reset"][: int(rng.integers(0, 5))]
    fields = [PointField(name=n, offset=8 * i, datatype=int(rng.choice([8, 7, 9])), count=1)
              for i, n in enumerate(names)]
    height, width = int(rng.integers(0, 4)), int(rng.integers(0, 3))
    values = rng.choice([1e300, -1e300, np.nan, np.inf, 0.0, 0.5, 0.0733, -1.0], size=height * width * len(names))
    msg = PointCloud2(fields=fields, height=height, width=width, point_step=8 * len(names),
                      row_step=8 * len(names) * width, is_bigendian=False, is_dense=True)
    msg.data = list(values.astype("<f8").tobytes())
    msg.header.stamp.sec = int(rng.integers(-2**31, 2**31 - 1))
    msg.header.stamp.nanosec = int(rng.integers(0, 2**32 - 1))
    return msg


def _finite(node: MuscleNode) -> bool:
    return all(np.isfinite(v).all() for v in node.snapshot().values())


@pytest.fixture(scope="module")
def nodes():
    """A real-time node stepped by its tick thread and a sim-time one, in one context."""
    with ros_context() as ctx:
        real = MuscleNode(node_name="fuzz_real", context=ctx)
        sim = MuscleNode(node_name="fuzz_sim", context=ctx, namespace="sim",
                         parameter_overrides=[Parameter("use_sim_time", value=True)])
        yield real, sim
        real.destroy_node()
        sim.destroy_node()


@FUZZ
@given(value=WILD_FLOATS, quantity=st.sampled_from(["activation", "length"]))
def test_scalar_inputs(nodes, value, quantity):
    for node in nodes:
        node._scalar_callback(quantity, 0)(Float64(data=value))
        node._on_tick()
        assert _finite(node)


@FUZZ
@given(values=st.lists(WILD_FLOATS, max_size=8))
def test_aggregate_inputs(nodes, values):
    for node in nodes:
        node._on_inputs(Float64MultiArray(data=values))
        node._on_tick()
        assert _finite(node)


@FUZZ
@given(msg=point_clouds())
def test_stamped_inputs(nodes, msg):
    for node in nodes:
        node._on_stamped_inputs(msg)
        node._on_tick()
        assert _finite(node)


@FUZZ
@given(sec=INT32, nanosec=UINT32)
def test_clock(nodes, sec, nanosec):
    _, sim = nodes
    msg = Clock()
    msg.clock.sec, msg.clock.nanosec = sec, nanosec
    sim._on_clock(msg)
    assert _finite(sim)


PARAMETER_NAMES = st.sampled_from(["rate_hz", "input_timeout_s", "max_isometric_force", "titin_exp_rate",
                                   "use_sim_time", "model", "muscles", "nonexistent", "", "a" * 300, "é/x.y"])


@st.composite
def parameter_messages(draw) -> ParameterMsg:
    value = ParameterValue(type=draw(st.integers(0, 255)))
    value.bool_value = draw(st.booleans())
    value.integer_value = draw(st.integers(-2**63, 2**63 - 1))
    value.double_value = draw(WILD_FLOATS)
    value.string_value = draw(st.text(max_size=40))
    value.double_array_value = draw(st.lists(WILD_FLOATS, max_size=3))
    value.string_array_value = draw(st.lists(st.text(max_size=10), max_size=3))
    return ParameterMsg(name=draw(PARAMETER_NAMES), value=value)


def _service(node: Node, srv_type):
    return next(s for s in node.services if s.srv_type is srv_type)


@FUZZ
@given(params=st.lists(parameter_messages(), min_size=1, max_size=3))
def test_parameter_services(nodes, params):
    for node in nodes:
        one = _service(node, SetParameters)
        reply = one.callback(SetParameters.Request(parameters=params), SetParameters.Response())
        assert len(reply.results) == len(params)
        atomic = _service(node, SetParametersAtomically)
        reply = atomic.callback(SetParametersAtomically.Request(parameters=params),
                                SetParametersAtomically.Response())
        assert isinstance(reply.result.successful, bool)
        node._on_tick()
        assert _finite(node)


@pytest.fixture(scope="module")
def recorder(tmp_path_factory):
    from wfm_ros.recorder_node import RecorderNode

    bag = tmp_path_factory.mktemp("fuzz") / "bag"
    with ros_context() as ctx:
        node = RecorderNode(context=ctx, parameter_overrides=[
            Parameter("output", value=str(bag)), Parameter("topics", value=["/states"]),
            Parameter("joint_states_from", value="/states")])
        from wfm_ros.recorder_node import JOINT_STATE_TYPE, TopicInfo  # noqa: F401 - the recorder's own types

        node.writer.add_topic(node._topic_info("/states", "sensor_msgs/msg/PointCloud2", []))
        for derived in ("/muscle_states", "/muscle_forces", "/muscle_activation"):
            node.writer.add_topic(node._topic_info(derived, "sensor_msgs/msg/JointState", []))
        yield node, bag
        node.finish()
        node.destroy_node()


@FUZZ
@given(msg=point_clouds())
def test_recorder_records(recorder, msg):
    node, _ = recorder
    node._writer_for("/states")(bytes(serialize_message(msg)))
    assert node.failure is None


def test_the_recorder_still_finalises_after_the_fuzz(recorder):
    from wfm_core import bags

    node, bag = recorder
    node.finish()
    found = bags.read_bag(bag, require_whole=True)
    assert len(found.scan.messages) > 100 and not found.damage


def test_malformed_messages_over_dds_leave_node_processes_up_with_finite_outputs():
    """A few hundred of the same cases published to a muscle_node process (every input
    topic) and its parameter service: it stays up, its forces stay finite."""
    node = subprocess.Popen([sys.executable, "-m", "wfm_ros.muscle_node", "--ros-args", "-r", "__ns:=/dds_fuzz"],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    rng = np.random.default_rng(20261218)
    try:
        with ros_context() as ctx:
            sender = Node("dds_fuzzer", context=ctx)
            forces: list[float] = []
            heard = sender.create_subscription(Float64, "/dds_fuzz/force", lambda m: forces.append(m.data), QOS)
            pubs = {"activation": sender.create_publisher(Float64, "/dds_fuzz/activation", QOS),
                    "length": sender.create_publisher(Float64, "/dds_fuzz/length", QOS),
                    "inputs": sender.create_publisher(Float64MultiArray, "/dds_fuzz/inputs", QOS),
                    "stamped": sender.create_publisher(PointCloud2, "/dds_fuzz/inputs_stamped", REPLAY_QOS)}
            with spinning(ctx, sender):
                for pub in pubs.values():
                    wait_for_subscribers(pub, timeout=30)
                wait_until(lambda: heard.get_publisher_count() > 0, timeout=30, what="the node's /force matched")
                for k in range(300):
                    wild = [1e300, -1e300, math.nan, math.inf, -math.inf, 0.0, -1.0, 2.0, 0.0733][k % 9]
                    pubs["activation"].publish(Float64(data=wild))
                    pubs["length"].publish(Float64(data=[wild, 0.0733][k % 2]))
                    pubs["inputs"].publish(Float64MultiArray(data=list(rng.normal(0, 1e3, k % 5))))
                    pubs["stamped"].publish(_random_cloud(rng))
                client = sender.create_client(SetParameters, "/dds_fuzz/muscle_node/set_parameters")
                assert client.wait_for_service(timeout_sec=20)
                for k in range(20):
                    request = SetParameters.Request(parameters=[ParameterMsg(
                        name="input_timeout_s", value=ParameterValue(type=k * 13 % 256, double_value=1e300))])
                    assert call(client, request, 10.0) is not None
                forces.clear()
                pubs["activation"].publish(Float64(data=0.5))
                try:
                    wait_until(lambda: len(forces) > 10, what="forces after the fuzz")
                except AssertionError as exc:  # say what the node said (its output is read only at the end)
                    node.terminate()
                    out, _ = node.communicate(timeout=20)
                    raise AssertionError(f"{exc}; node exit {node.returncode}, heard {len(forces)}; its output: "
                                         f"{out[-3000:]}") from None
                assert all(math.isfinite(f) for f in forces)
                assert node.poll() is None
    finally:
        node.terminate()
        out, _ = node.communicate(timeout=20)
    assert "Traceback" not in out, out[-3000:]
