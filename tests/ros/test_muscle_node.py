"""muscle_node in-process (private Context): forces against the wfm_core driver, the
parameter file, rejected changes, bad inputs, services, several muscles."""

from __future__ import annotations

import math
import subprocess
import sys
import threading
import time
from pathlib import Path

import numpy as np
import pytest

from tests.helpers.ros import (
    decode_state,
    require_local_discovery,
    ros_context,
    spinning,
    stamp_s,
    wait_for_subscribers,
    wait_until,
)

rclpy = pytest.importorskip("rclpy")
from diagnostic_msgs.msg import DiagnosticArray  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from rclpy.qos import QoSProfile, ReliabilityPolicy  # noqa: E402
from rosgraph_msgs.msg import Clock  # noqa: E402
from sensor_msgs.msg import PointCloud2  # noqa: E402
from std_msgs.msg import Float64, Float64MultiArray  # noqa: E402
from std_srvs.srv import SetBool, Trigger  # noqa: E402

from tests.helpers import CONFIG, modules_loaded_by  # noqa: E402
from wfm_core.driver import simulate  # noqa: E402
from wfm_core.models import make_model  # noqa: E402
from wfm_core.parameters import load_parameter_set  # noqa: E402
from wfm_ros.muscle_node import MuscleNode  # noqa: E402
from wfm_ros.runtime.services import call  # noqa: E402
from wfm_ros.runtime.settings import DEFAULT_MODEL, DEFAULT_PARAMETER_SET  # noqa: E402

QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE)
FITTED = CONFIG / DEFAULT_PARAMETER_SET
# The node runs the same implicit step on the same inputs as the driver: the forces agree
# to rounding, so the tolerance is rounding-sized, not model-error-sized.
FORCE_TOLERANCE_N = 1e-9


class Controller:
    """A test controller node: publishes inputs, records every state record it gets."""

    def __init__(self, context, prefix: str = "", clock: bool = False):
        name = "test_controller" + ("_" + prefix.strip("/") if prefix else "")
        self.node = Node(name, context=context)
        self.activation = self.node.create_publisher(Float64, prefix + "activation", QOS)
        self.length = self.node.create_publisher(Float64, prefix + "length", QOS)
        self.clock = self.node.create_publisher(Clock, "/clock", QOS) if clock else None
        self.records: list[tuple[float, dict[str, np.ndarray]]] = []
        self.forces: list[float] = []
        self._lock = threading.Lock()
        self.outputs_heard = (self.node.create_subscription(PointCloud2, prefix + "state", self._on_state, QOS),
                              self.node.create_subscription(Float64, prefix + "force",
                                                            lambda m: self.forces.append(m.data), QOS))
        self.diagnostics: list[DiagnosticArray] = []
        self.node.create_subscription(DiagnosticArray, "/diagnostics", self.diagnostics.append, 10)

    def _on_state(self, msg: PointCloud2) -> None:
        with self._lock:
            self.records.append((stamp_s(msg), decode_state(msg)))

    def wait_connected(self) -> None:
        for pub in (self.activation, self.length) + ((self.clock,) if self.clock else ()):
            wait_for_subscribers(pub)

    def wait_hearing(self) -> None:
        """Until this controller's readers of state and force have matched the node's
        writers. Discovery is not symmetric: a writer that counts the reader may send
        before the reader knows the writer, and what the writer's history (the node's
        QoS keeps 100) no longer holds when the reader matches is lost to it."""
        for sub in self.outputs_heard:
            wait_until(lambda sub=sub: sub.get_publisher_count() > 0, what=f"a publisher matched on {sub.topic_name}")

    def send(self, activation: float | None = None, length: float | None = None) -> None:
        if activation is not None:
            self.activation.publish(Float64(data=float(activation)))
        if length is not None:
            self.length.publish(Float64(data=float(length)))

    def tick(self, t: float) -> None:
        """Sim-time lockstep: inputs acknowledged, then the clock, then wait for the record."""
        for pub in (self.activation, self.length):
            assert pub.wait_for_all_acked(rclpy.duration.Duration(seconds=5.0))
        n = len(self.records)
        msg = Clock()
        msg.clock.sec, msg.clock.nanosec = int(t), int(round((t - int(t)) * 1e9))
        self.clock.publish(msg)
        wait_until(lambda: len(self.records) > n, 5.0, f"state record at t = {t}")

    def last_diagnostic(self) -> dict[str, str]:
        status = self.diagnostics[-1].status[0]
        return {kv.key: kv.value for kv in status.values} | {"_level": status.level, "_message": status.message}


def _node(context, **overrides):
    params = [Parameter(k, value=v) for k, v in overrides.items()]
    return MuscleNode(context=context, parameter_overrides=params)


def _driver_forces(activation, length, dt, params_path=FITTED, kind=DEFAULT_MODEL):
    model = make_model(kind, load_parameter_set(params_path))
    t = np.arange(len(activation)) * dt
    return simulate(model, t, np.asarray(activation), np.asarray(length)).outputs


def _inputs(n_steps: int, dt: float, reference_length: float):
    """An activation step at 0.1 s and a 5 mm length ramp at 20 mm/s from 0.25 s."""
    t = np.arange(n_steps) * dt
    activation = np.where(t >= 0.1, 1.0, 0.0)
    length = reference_length + np.clip((t - 0.25) * 0.020, 0.0, 0.005)
    return activation, length


def test_a_clock_step_uses_the_inputs_acknowledged_before_the_clock():
    """Sim-time lockstep: the step a /clock message makes uses the inputs the node's
    readers acknowledged before it, whether or not their callbacks have run. Nothing
    spins the node here, so no input callback runs: the clock's handler is called
    directly (a callback handed the inputs after the clock's made that step with the
    last length, one step in 500 under load)."""
    ref = load_parameter_set(FITTED).si("reference_length")
    with ros_context() as ctx:
        node = _node(ctx, use_sim_time=True)
        ctl = Controller(ctx, clock=True)
        try:
            ctl.wait_connected()
            for k, length in enumerate((ref, ref + 0.002, ref + 0.004)):
                ctl.send(0.5, length)
                for pub in (ctl.activation, ctl.length):
                    assert pub.wait_for_all_acked(rclpy.duration.Duration(seconds=5.0))
                clock = Clock()
                clock.clock.nanosec = k * 1_000_000
                node._on_clock(clock)
                columns = node.muscles.columns()
                assert columns["length"][0] == length and columns["activation"][0] == 0.5
        finally:
            ctl.node.destroy_node()
            node.destroy_node()


def test_sim_time_replay_matches_the_driver():
    ref = load_parameter_set(FITTED).si("reference_length")
    dt = 1e-3
    activation, length = _inputs(500, dt, ref)
    with ros_context() as ctx:
        node = _node(ctx, use_sim_time=True)
        ctl = Controller(ctx, clock=True)
        with spinning(ctx, node, ctl.node):
            ctl.wait_connected()
            for k in range(len(activation)):
                ctl.send(activation[k], length[k])
                ctl.tick(k * dt)
    stamps = np.array([s for s, _ in ctl.records])
    np.testing.assert_allclose(stamps, np.arange(len(activation)) * dt, atol=1e-9)
    rec = {k: np.concatenate([r[k] for _, r in ctl.records]) for k in ctl.records[0][1]}
    np.testing.assert_array_equal(rec["activation"], activation)
    np.testing.assert_array_equal(rec["length"], length)
    expected = _driver_forces(activation, length, dt)
    for column, output in (("force", "total_force"), ("titin_force", "titin_force"), ("ce_force", "ce_force")):
        np.testing.assert_allclose(rec[column], expected[output][:, 0], rtol=0, atol=FORCE_TOLERANCE_N)
    assert rec["force"][-1] > 10.0  # activated and stretched: the comparison is not of zeros


def test_real_time_stepping_matches_the_driver_on_the_inputs_it_used():
    ref = load_parameter_set(FITTED).si("reference_length")
    with ros_context() as ctx:
        node = _node(ctx)
        # The tick thread steps from construction on: held until the controller hears
        # the records, so that every step's record reaches it. The steps before the pause
        # (at rest, at the reference length: the equilibrium the driver starts from)
        # reached no one: tens of them when this is the process's first node, whose
        # first log line takes ~40 ms.
        node.set_paused(True)
        unheard = node.stats.total_steps
        ctl = Controller(ctx)
        with spinning(ctx, node, ctl.node):
            ctl.wait_connected()
            wait_for_subscribers(node.outputs.states[0])
            wait_for_subscribers(node.outputs.scalars[0]["force"])
            ctl.wait_hearing()
            # The first length a muscle hears settles it there: the reference length,
            # taken at the first tick and heard before any activation, settles it where
            # it is, as the driver starts.
            ctl.send(length=ref)
            node.set_paused(False)
            wait_until(lambda: bool(node.muscles.guard.heard_length.all()), what="the first length")
            wait_until(lambda: len(ctl.records) > 10, what="first records")
            ctl.send(1.0)
            wait_until(lambda: len(ctl.records) > 300, what="activation to rise")
            for k in range(100):  # a 5 mm ramp in 100 messages
                ctl.send(length=ref + 5e-5 * (k + 1))
                n = len(ctl.records)
                wait_until(lambda n=n: len(ctl.records) > n, what="a step")
            # A hold of 200 steps after the last message, counted from there: an absolute
            # count can already be passed when the ramp's loop ran slowly, and then the
            # pause came before the node had read the last length.
            n = len(ctl.records)
            wait_until(lambda: len(ctl.records) > n + 200, what="the hold")
            node.set_paused(True)  # stop stepping; then every step's record must arrive
            wait_until(lambda: len(ctl.records) == node.stats.total_steps - unheard == len(ctl.forces), 5.0,
                       "the last records (a step's record and force each)")
            total_steps = node.stats.total_steps - unheard
    rec = {k: np.concatenate([r[k] for _, r in ctl.records]) for k in ctl.records[0][1]}
    assert len(ctl.records) == total_steps  # nothing lost between node and controller
    assert math.isclose(rec["length"][-1], ref + 5e-3, rel_tol=1e-12)
    # The driver starts from the same equilibrium (activation 0, reference length).
    activation = np.concatenate([[0.0], rec["activation"]])
    length = np.concatenate([[ref], rec["length"]])
    expected = _driver_forces(activation, length, 1e-3)
    np.testing.assert_allclose(rec["force"], expected["total_force"][1:, 0], rtol=0, atol=FORCE_TOLERANCE_N)
    np.testing.assert_allclose(rec["titin_force"], expected["titin_force"][1:, 0], rtol=0, atol=FORCE_TOLERANCE_N)
    assert len(ctl.forces) == total_steps
    np.testing.assert_array_equal(np.asarray(ctl.forces), rec["force"])


def test_input_triggered_stepping_steps_once_per_activation_message():
    """step_on=input: each activation message is one step of 1/rate_hz s, answered at once;
    nothing steps between messages; the forces are the driver's on the same inputs."""
    ref = load_parameter_set(FITTED).si("reference_length")
    activation = np.concatenate([np.zeros(5), np.linspace(0.1, 1.0, 40), np.ones(55)])
    with ros_context() as ctx:
        node = _node(ctx, step_on="input")
        ctl = Controller(ctx)
        with spinning(ctx, node, ctl.node):
            ctl.wait_connected()
            for k, a in enumerate(activation):
                ctl.send(activation=a)
                wait_until(lambda k=k: len(ctl.forces) > k and len(ctl.records) > k, what=f"the answer to {k}")
            idle = len(ctl.records)
            stop = threading.Event()
            stop.wait(0.05)  # 50 timer periods at 1 kHz: an input-stepped node publishes nothing
            assert len(ctl.records) == idle == len(activation) == node.stats.total_steps
    rec = {k: np.concatenate([r[k] for _, r in ctl.records]) for k in ctl.records[0][1]}
    np.testing.assert_array_equal(rec["activation"], activation)
    expected = _driver_forces(np.concatenate([[0.0], activation]), np.full(activation.size + 1, ref), 1e-3)
    np.testing.assert_allclose(rec["force"], expected["total_force"][1:, 0], rtol=0, atol=FORCE_TOLERANCE_N)
    np.testing.assert_array_equal(np.asarray(ctl.forces), rec["force"])
    assert rec["force"][-1] > rec["force"][0] + 2.0  # it did activate: not a comparison of resting forces


def test_an_incompatible_subscriber_is_reported():
    """The publishers carry no QoS event handlers (latency); the diagnostics timer finds
    a subscriber whose QoS cannot match and reports it."""
    from rclpy.qos import DurabilityPolicy

    with ros_context() as ctx:
        node = _node(ctx, diagnostics_period_s=0.1)
        ctl = Controller(ctx)
        wants_history = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                                   durability=DurabilityPolicy.TRANSIENT_LOCAL)
        with spinning(ctx, node, ctl.node):
            wait_until(lambda: ctl.diagnostics, what="diagnostics")
            assert ctl.last_diagnostic()["incompatible_subscribers"] == "0"
            ctl.node.create_subscription(Float64, "force", lambda m: None, wants_history)
            wait_until(lambda: ctl.last_diagnostic()["incompatible_subscribers"] == "1", 10.0,
                       "the incompatible subscriber to be reported")


@pytest.mark.parametrize(("overrides", "message"), [
    ({"step_on": "clock"}, "step_on: 'clock' is not one of timer, input"),
    ({"step_on": "input", "use_sim_time": True}, "real-time mode"),
    ({"step_on": "input", "muscles": ["a", "b"], "aggregate_topics": False}, "set aggregate_topics to true"),
])
def test_bad_stepping_settings_refuse_to_start(overrides, message):
    """Refused in construction, and the half-made node is gone from the graph: left
    there, a later node of the same name in the process was read through it."""
    with ros_context() as ctx:
        observer = Node("refusal_observer", context=ctx)
        params = [Parameter(k, value=v) for k, v in overrides.items()]
        with pytest.raises(rclpy.exceptions.ParameterException, match=message):
            # A name of its own: other processes' muscle_nodes (and the ghosts of killed
            # ones, until their lease ends) are in the graph too.
            MuscleNode("refused_muscle_node", context=ctx, parameter_overrides=params)
        wait_until(lambda: "refusal_observer" in observer.get_node_names(), what="the observer in the graph")
        wait_until(lambda: "refused_muscle_node" not in observer.get_node_names(), what="the refused node gone")
        observer.destroy_node()


def test_parameter_file_configures_the_node(tmp_path):
    yaml_file = tmp_path / "muscle.yaml"
    yaml_file.write_text(
        "muscle_node:\n  ros__parameters:\n"
        "    model: wfm-linear\n"
        "    parameter_set: parameter_sets/fitted/wfm-linear_parallel.yaml\n"
        "    muscles: [soleus, gastrocnemius]\n"
        "    rate_hz: 500.0\n"
        "    max_isometric_force: 25.0\n"
    )
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, cli_args=["--ros-args", "--params-file", str(yaml_file)])
        try:
            assert node.muscles.model.kind == "wfm-linear"
            assert node.get_parameter("max_isometric_force").value == 25.0
            assert node.muscles.model.p["max_isometric_force"] == 25.0
            assert node.settings.muscle_names == ["soleus", "gastrocnemius"]
            assert node.muscles.dt == pytest.approx(2e-3)
            # The node's own publishers, not the ROS graph: the graph finds a node by its
            # name, and an earlier test's `muscle_node` (its context gone, its participant
            # not yet dropped from DDS's view) could answer for this one (a fresh clone's
            # CI timed out waiting 10 s for these three topics in the graph).
            wanted = {"/soleus/force", "/gastrocnemius/titin_force", "/states"}
            assert wanted <= {pub.topic_name for pub in node.publishers}
            descriptor = node.describe_parameter("max_isometric_force")
            assert "[N]" in descriptor.description
            assert descriptor.floating_point_range[0].from_value == pytest.approx(5.0)
        finally:
            node.destroy_node()


def test_the_shipped_node_configuration_loads():
    with ros_context() as ctx:
        node = MuscleNode(context=ctx, cli_args=["--ros-args", "--params-file",
                                                 str(CONFIG / "nodes" / "muscle_node.yaml")])
        try:
            assert node.settings.muscle_names == ["soleus"] and node.muscles.model.kind == DEFAULT_MODEL
            # In real time the inputs belong to the node's intake node (wfm_ros.stepping.intake); the
            # graph fills in shortly after the readers are made.
            wanted = {"/soleus/activation", "/soleus/length", "/inputs", "/inputs_stamped"}
            wait_until(lambda: wanted <= {name for owner in (node.get_name(), f"{node.get_name()}_intake")
                                          for name, _ in node.get_subscriber_names_and_types_by_node(owner, "/")},
                       timeout=10.0, what="the node's subscriptions in the graph")
        finally:
            node.destroy_node()


@pytest.mark.parametrize("executable", ["muscle_node", "ramp_protocol_node", "bag_recorder"])
def test_a_missing_params_file_is_one_line_and_exit_2(tmp_path, executable):
    """rcl raises with a traceback on a --params-file it cannot open: the nodes say which
    file, in one line, before starting anything."""
    require_local_discovery()
    missing = tmp_path / "nowhere.yaml"
    result = subprocess.run([str(Path(sys.executable).parent / executable), "--ros-args", "--params-file",
                             str(missing)], capture_output=True, text=True, timeout=60)
    assert result.returncode == 2
    assert result.stderr.strip() == f"{executable}: --params-file {missing}: no such file"


def test_out_of_range_parameter_in_the_file_refuses_to_start(tmp_path):
    yaml_file = tmp_path / "bad.yaml"
    yaml_file.write_text("muscle_node:\n  ros__parameters:\n    max_isometric_force: 1000.0\n")
    with ros_context() as ctx, pytest.raises(rclpy.exceptions.InvalidParameterValueException):
        MuscleNode(context=ctx, cli_args=["--ros-args", "--params-file", str(yaml_file)])


def test_rejected_parameter_changes_leave_the_state_untouched():
    with ros_context() as ctx:
        node = _node(ctx)
        node.set_paused(True)  # the tick thread must not step between the checks below
        try:
            node.muscles.guard.offer("activation", 1.0, 0.0)
            node.muscles.advance(50)
            state, model = node.muscles.state.copy(), node.muscles.model
            for change in (Parameter("max_isometric_force", value=1e6),
                           Parameter("ce_damping", value=-1.0),
                           Parameter("model", value="hill"),
                           Parameter("rate_hz", value=10.0)):
                result = node.set_parameters([change])[0]
                assert not result.successful, change.name
                assert result.reason
                assert node.muscles.model is model
                np.testing.assert_array_equal(node.muscles.state, state)
            assert node.get_parameter("model").value == DEFAULT_MODEL
            # An accepted change takes effect from the next step and keeps the state.
            f_o = node.get_parameter("max_isometric_force").value
            result = node.set_parameters([Parameter("max_isometric_force", value=f_o * 1.2)])[0]
            assert result.successful
            np.testing.assert_array_equal(node.muscles.state, state)
            assert node.muscles.model.p["max_isometric_force"] == pytest.approx(f_o * 1.2)
            # Applied only once every check has passed: another on-set callback's veto
            # leaves the model as it was (checked in on-set, applied in post-set).
            from rcl_interfaces.msg import SetParametersResult

            # rclpy runs the newest on-set callback first: the veto is put behind the node's own.
            ours = node._on_set_parameters_callbacks[0]
            node.remove_on_set_parameters_callback(ours)
            node.add_on_set_parameters_callback(lambda ps: SetParametersResult(successful=False, reason="vetoed"))
            node.add_on_set_parameters_callback(ours)
            model = node.muscles.model
            result = node.set_parameters([Parameter("max_isometric_force", value=f_o)])[0]
            assert not result.successful and node.muscles.model is model
            assert node.muscles.model.p["max_isometric_force"] == pytest.approx(f_o * 1.2)
        finally:
            node.destroy_node()


def test_parameter_service_rejects_with_the_reason():
    from rcl_interfaces.srv import SetParameters

    with ros_context() as ctx:
        node = _node(ctx)
        client_node = Node("param_client", context=ctx)
        client = client_node.create_client(SetParameters, "/muscle_node/set_parameters")
        with spinning(ctx, node, client_node):
            assert client.wait_for_service(timeout_sec=10.0)
            request = SetParameters.Request(parameters=[Parameter("reference_length", value=5.0).to_parameter_msg()])
            response = call(client, request, 10.0)
            assert response is not None
            assert not response.results[0].successful
            assert "reference_length" in response.results[0].reason or "range" in response.results[0].reason


def test_bad_inputs_are_refused_counted_and_never_published():
    ref = load_parameter_set(FITTED).si("reference_length")
    with ros_context() as ctx:
        node = _node(ctx, input_timeout_s=0.2, diagnostics_period_s=0.05)
        ctl = Controller(ctx)
        with spinning(ctx, node, ctl.node):
            ctl.wait_connected()
            ctl.send(0.5, ref)
            wait_until(lambda: node.snapshot()["activation"][0] == 0.5, what="a good input")
            counts = node.muscles.guard.counts
            # The tick takes the newest value of each input: one bad value at a time, each
            # seen before the next is sent.
            for k, bad_activation in enumerate((math.nan, math.inf, -math.inf), start=1):
                ctl.send(activation=bad_activation)
                wait_until(lambda k=k: counts.rejected_nonfinite == k, what=f"activation {bad_activation} refused")
            for k, bad_length in enumerate((math.nan, math.inf, 0.0, -0.01), start=1):
                ctl.send(length=bad_length)
                wait_until(lambda k=k: counts.rejected_nonfinite + counts.rejected_length == 3 + k,
                           what=f"length {bad_length} refused")
            assert counts.rejected_nonfinite == 5 and counts.rejected_length == 2
            snap = node.snapshot()
            assert snap["activation"][0] == 0.5 and snap["length"][0] == ref  # last good values kept
            ctl.send(activation=7.0)
            wait_until(lambda: counts.clamped_activation == 1, what="activation clamp")
            assert node.snapshot()["activation"][0] == 1.0
            ctl.send(activation=-3.0)
            wait_until(lambda: counts.clamped_activation == 2, what="activation clamp")
            assert node.snapshot()["activation"][0] == 0.0
            ctl.send(length=1e300)
            wait_until(lambda: counts.clamped_length == 1, what="length clamp")
            n = len(ctl.records)
            wait_until(lambda: len(ctl.records) > n + 100, what="steps at the clamped length")
            # Nothing sent for longer than the timeout: stale, reported, last values kept.
            wait_until(lambda: ctl.diagnostics and int(ctl.last_diagnostic().get("stale_inputs", 0)) == 2,
                       what="stale report")
            diag = ctl.last_diagnostic()
    assert int(diag["rejected_nonfinite"]) == 5
    assert int(diag["rejected_length"]) == 2
    assert int(diag["clamped_activation"]) == 2
    assert int(diag["clamped_length"]) == 1
    assert int(diag["stale_events"]) >= 2
    assert diag["_message"].startswith("2 stale input(s)")
    for _, rec in ctl.records:
        for column in rec.values():
            assert np.isfinite(column).all()
    assert np.isfinite(ctl.forces).all()


def test_reset_and_pause_services():
    with ros_context() as ctx:
        node = _node(ctx)
        ctl = Controller(ctx)
        reset = ctl.node.create_client(Trigger, "/muscle_node/reset")
        pause = ctl.node.create_client(SetBool, "/muscle_node/pause")
        with spinning(ctx, node, ctl.node):
            ctl.wait_connected()
            assert reset.wait_for_service(timeout_sec=10.0) and pause.wait_for_service(timeout_sec=10.0)
            ctl.send(1.0)
            wait_until(lambda: ctl.forces and ctl.forces[-1] > 10.0, what="active force")
            response = call(pause, SetBool.Request(data=True), 10.0)
            assert response.success and response.message == "paused"
            steps = node.stats.total_steps
            n = len(ctl.forces)
            wait_until(lambda: len(ctl.forces) == n and node.stats.total_steps == steps, 1.0, "quiet")
            threading.Event().wait(0.2)
            assert node.stats.total_steps == steps  # paused: no steps, nothing published
            assert call(pause, SetBool.Request(data=False), 10.0).success
            wait_until(lambda: node.stats.total_steps > steps + 20, what="stepping again")
            ctl.send(length=load_parameter_set(FITTED).si("reference_length") + 0.004)
            wait_until(lambda: node.snapshot()["length"][0] > load_parameter_set(FITTED).si("reference_length"),
                       what="new length")
            assert call(pause, SetBool.Request(data=True), 10.0).success
            response = call(reset, Trigger.Request(), 10.0)
            assert response.success
            # Reset: the equilibrium under the inputs held (activation 1, stretched by 4 mm).
            snap = node.snapshot()
            model = make_model(DEFAULT_MODEL, load_parameter_set(FITTED))
            state = model.initial_state(snap["activation"], snap["length"])
            np.testing.assert_allclose(node.muscles.state, state, rtol=0, atol=1e-15)
            expected = model.outputs(state, snap["length"])["total_force"]
            assert snap["force"][0] == pytest.approx(expected[0], abs=1e-12)


def test_the_joint_state_topics_carry_each_tick_as_the_states_record_does():
    """muscle_states, muscle_forces and muscle_activation (sensor_msgs/JointState), named
    by muscle, hold the numbers of the `states` record of the same stamp."""
    from sensor_msgs.msg import JointState

    ref = load_parameter_set(FITTED).si("reference_length")
    with ros_context() as ctx:
        node = _node(ctx, muscles=["left", "right"], per_muscle_topics=False)
        listener = Node("joint_state_listener", context=ctx)
        records, joint = {}, {"muscle_states": {}, "muscle_forces": {}, "muscle_activation": {}}
        listener.create_subscription(PointCloud2, "states", lambda m: records.setdefault(stamp_s(m), decode_state(m)),
                                     QOS)
        for topic, got in joint.items():
            listener.create_subscription(JointState, topic, lambda m, got=got: got.setdefault(stamp_s(m), m), QOS)
        inputs = listener.create_publisher(Float64MultiArray, "inputs", QOS)
        with spinning(ctx, node, listener):
            wait_for_subscribers(inputs)
            inputs.publish(Float64MultiArray(data=[1.0, 0.3, ref + 0.002, ref]))
            wait_until(lambda: any(r["activation"].tolist() == [1.0, 0.3] and r["force"][0] > 5.0
                                   for r in list(records.values())), what="records of the input")
            node.set_paused(True)
            # The newest record's stamp: its messages are the last published, never
            # pushed out of a history by later ones.
            wait_until(lambda: records and max(records) in joint["muscle_activation"], what="the last record")
            stamp = max(records)
            wait_until(lambda: all(stamp in got for got in joint.values()), what="its JointState messages")
    r = records[stamp]
    assert r["activation"].tolist() == [1.0, 0.3]
    states, forces, activation = (joint[t][stamp] for t in ("muscle_states", "muscle_forces", "muscle_activation"))
    assert list(states.name) == ["left", "right"] and list(activation.name) == ["left", "right"]
    assert list(forces.name) == ["left/titin", "left/ce", "right/titin", "right/ce"]
    assert list(states.position) == r["length"].tolist() and list(states.effort) == r["force"].tolist()
    assert list(forces.effort) == [r["titin_force"][0], r["ce_force"][0], r["titin_force"][1], r["ce_force"][1]]
    assert list(activation.position) == [1.0, 0.3]


def test_two_muscles_in_one_node_step_independently():
    ref = load_parameter_set(FITTED).si("reference_length")
    with ros_context() as ctx:
        node = _node(ctx, muscles=["left", "right"])
        left, right = Controller(ctx, "left/"), Controller(ctx, "right/")
        aggregate = []
        agg_node = Node("aggregate_listener", context=ctx)
        agg_node.create_subscription(PointCloud2, "states", lambda m: aggregate.append(decode_state(m)), QOS)
        inputs = agg_node.create_publisher(Float64MultiArray, "inputs", QOS)
        with spinning(ctx, node, left.node, right.node, agg_node):
            left.wait_connected()
            right.wait_connected()
            wait_for_subscribers(inputs)
            # Publishers matched is not enough: each controller's own force subscription
            # may join later than the node's subscriptions to its inputs.
            wait_until(lambda: left.forces and right.forces, what="both force topics flowing")
            left.send(1.0, ref + 0.003)
            wait_until(lambda: left.forces and left.forces[-1] > 10.0, what="left active")
            assert right.forces[-1] < 1.0
            # The listener's queue may still hold records from before the input (its
            # callbacks share the executor with two 1 kHz controllers): wait for the
            # record that carries it, then check that it carries nothing else.
            wait_until(lambda: aggregate and aggregate[-1]["activation"].tolist() == [1.0, 0.0],
                       what="aggregate record of the left input")
            assert aggregate[-1]["length"].tolist() == [ref + 0.003, ref]
            # One aggregate message sets both muscles.
            inputs.publish(Float64MultiArray(data=[0.0, 1.0, ref, ref + 0.002]))
            wait_until(lambda: aggregate[-1]["activation"].tolist() == [0.0, 1.0], what="aggregate input")
            wait_until(lambda: right.forces[-1] > 10.0, what="right active")
            inputs.publish(Float64MultiArray(data=[1.0, 1.0, ref]))  # wrong size: dropped, counted
            wait_until(lambda: node.malformed_messages == 1, what="malformed aggregate counted")
            assert aggregate[-1]["length"].tolist() == [ref, ref + 0.002]


def test_a_params_file_as_ros_users_write_it(tmp_path):
    """`rate_hz: 500` (a whole number) is taken as 500.0; a misspelt parameter and a
    misspelt node key are each warned about with the nearest valid name (rclpy and rcl
    ignored them silently)."""
    params = tmp_path / "node.yaml"
    params.write_text("/**:\n  ros__parameters:\n    rate_hz: 500\n    rte_hz: 400.0\n"
                      "muscle_nod:\n  ros__parameters:\n    rate_hz: 300.0\n")
    node = subprocess.Popen([sys.executable, "-m", "wfm_ros.muscle_node", "--ros-args", "--params-file", str(params)],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    lines = []
    try:
        deadline = time.monotonic() + 60
        while not any("muscle_nod" in line and "not it" in line for line in lines):
            assert time.monotonic() < deadline and node.poll() is None, "".join(lines)
            lines.append(node.stdout.readline())
    finally:
        node.terminate()
        node.wait(timeout=20)
    text = "".join(lines)
    assert "muscle(s) at 500 Hz" in text
    assert "parameter 'rte_hz' given but not one of this node's: ignored (did you mean 'rate_hz'?)" in text


def test_help_prints_usage_and_starts_no_node():
    result = subprocess.run([sys.executable, "-m", "wfm_ros.muscle_node", "--help"], capture_output=True, text=True,
                            timeout=60)
    assert result.returncode == 0 and result.stdout.startswith("usage: muscle_node [--ros-args")
    assert "Topics" in result.stdout and "DDS kept" not in result.stdout + result.stderr


def test_joint_states_carry_no_spatial_frame():
    from sensor_msgs.msg import JointState

    with ros_context() as ctx:
        node = _node(ctx)
        listener = Node("frames", context=ctx)
        got: list = []
        listener.create_subscription(JointState, "muscle_states", got.append, 10)
        with spinning(ctx, node, listener):
            wait_until(lambda: got, what="a JointState")
    assert got[-1].header.frame_id == ""  # REP 105: a muscle's length and forces are not spatial


def test_a_node_that_only_needs_the_record_layout_does_not_load_the_bag_library():
    """The muscle node's start-up (its first force) does not pay for the mcap reader and
    writer: `wfm_core.bags` loads each name from its module on first use."""
    loaded = modules_loaded_by("wfm_ros.muscle_node", ("mcap", "wfm_core.bags.reader", "wfm_core.bags.writer",
                                                       "wfm_core.bags.recover"))
    assert not loaded, loaded
