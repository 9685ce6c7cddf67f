"""body_node under forces MuJoCo cannot apply: a force beyond MuJoCo's limit (1e10 N) is
refused and counted; forces that drive the body unstable (1e8 N on every muscle, which
threw the elbow to -4320 rad and had MuJoCo reset it unannounced) are said on
/diagnostics at level ERROR with a count, and stepping goes on."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.ros import ros_context, spinning, wait_for_subscribers, wait_until

pytest.importorskip("mujoco")

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402

from wfm_ros.body_node import BodyNode  # noqa: E402
from wfm_ros.runtime.qos import QOS  # noqa: E402


def test_forces_beyond_what_mujoco_applies_are_refused_and_instability_is_an_error():
    with ros_context() as ctx:
        node = BodyNode(context=ctx, parameter_overrides=[Parameter("diagnostics_period_s", value=0.1)])
        peer = Node("forces", context=ctx)
        statuses: list[DiagnosticStatus] = []
        peer.create_subscription(DiagnosticArray, "/diagnostics", lambda m: statuses.extend(m.status), 10)
        pub = peer.create_publisher(JointState, "muscle_states", QOS)
        names = list(node.muscle_names)

        def send(force: float) -> None:
            pub.publish(JointState(name=names, effort=[force] * len(names)))

        with spinning(ctx, node, peer):
            wait_for_subscribers(pub)
            wait_until(lambda: statuses, what="the body's diagnostics")
            refused = node.forces.refused
            wait_until(lambda: (send(1e12), node.forces.refused > refused)[1], what="a 1e12 N force refused")
            assert not np.any(np.abs(node.forces.values) > 1e10)  # never taken
            assert node.instabilities == 0
            wait_until(lambda: (send(1e8), node.instabilities > 0)[1], timeout=10.0,
                       what="MuJoCo's instability counted")
            wait_until(lambda: any(s.level == DiagnosticStatus.ERROR and "unstable" in s.message
                                   for s in statuses), what="an ERROR on /diagnostics")
            error = next(s for s in statuses if s.level == DiagnosticStatus.ERROR)
            counts = {kv.key: kv.value for kv in error.values}
            assert int(counts["unstable_steps"]) >= 1 and int(counts["refused_messages"]) >= 1
            stepped = node.body.mj_data.time
            send(0.0)
            wait_until(lambda: node.body.mj_data.time > stepped + 0.05, what="stepping on")


def _stamp(msg) -> int:
    return msg.header.stamp.sec * 1_000_000_000 + msg.header.stamp.nanosec


def test_in_lockstep_the_body_waits_for_each_steps_answer_and_asks_again():
    """No muscle node: the body publishes its lengths at time 0 and waits, held still,
    asking again every response_timeout_s; a peer that answers each lengths message
    with forces stamped alike moves it one step per answer, /clock at each step's
    time."""
    from rosgraph_msgs.msg import Clock as ClockMsg

    with ros_context() as ctx:
        node = BodyNode(context=ctx, parameter_overrides=[Parameter("lockstep", value=True),
                                                          Parameter("response_timeout_s", value=0.05)])
        peer = Node("answers", context=ctx)
        names = list(node.muscle_names)
        clock: list[int] = []
        answers = peer.create_publisher(JointState, "muscle_states", QOS)
        answering = {"on": False}

        def answer(msg: JointState) -> None:
            if answering["on"]:
                answers.publish(JointState(header=msg.header, name=names, effort=[10.0] * len(names)))

        peer.create_subscription(JointState, "muscle_lengths", answer, QOS)
        peer.create_subscription(ClockMsg, "/clock", lambda m: clock.append(m.clock.sec * 10**9 + m.clock.nanosec),
                                 QOS)
        with spinning(ctx, node, peer):
            wait_for_subscribers(answers)
            wait_until(lambda: node.asked_again >= 3, what="the lengths asked for again")
            assert node.body.mj_data.time == 0.0  # held still while nobody answers
            answering["on"] = True
            wait_until(lambda: node.body.mj_data.time >= 0.1, what="stepping on the answers")
        steps = np.diff(np.unique(clock))
        assert steps.size >= 40 and np.all(steps == int(round(node.body.dt * 1e9)))  # every step's time, once


def test_lockstep_couples_each_step_to_its_own_lengths():
    """body_node in lockstep with muscle_node (use_sim_time, the body's muscles): every
    muscle_states answer carries, as the lengths its step used, the very lengths the body
    published with the same stamp, so each step's force comes from that step's lengths
    (as `wfm body` couples them), and the muscles at activation 0.3 pull (>= 0 N)."""
    from wfm_ros.muscle_node import MuscleNode

    with ros_context() as ctx:
        body = BodyNode(context=ctx, parameter_overrides=[Parameter("lockstep", value=True)])
        names = list(body.muscle_names)
        muscles = MuscleNode(context=ctx, parameter_overrides=[
            Parameter("use_sim_time", value=True), Parameter("body", value="myoelbow"),
            Parameter("muscles", value=names), Parameter("rate_hz", value=1.0 / body.body.dt),
            Parameter("per_muscle_topics", value=False)])
        probe = Node("probe", context=ctx)
        sent: dict[int, list[float]] = {}
        used: dict[int, list[float]] = {}
        forces: list[float] = []
        probe.create_subscription(JointState, "muscle_lengths", lambda m: sent.setdefault(_stamp(m), list(m.position)),
                                  QOS)

        def on_states(msg: JointState) -> None:
            used[_stamp(msg)] = list(msg.position)
            forces.extend(msg.effort)

        probe.create_subscription(JointState, "muscle_states", on_states, QOS)
        command = probe.create_publisher(JointState, "muscle_activation_commands", QOS)
        with spinning(ctx, body, muscles, probe):
            wait_for_subscribers(command)
            command.publish(JointState(name=names, position=[0.3] * len(names)))
            wait_until(lambda: body.body.mj_data.time >= 0.2, what="0.2 s of body time")
        both = sorted(set(sent) & set(used))
        assert len(both) >= 50
        for stamp in both:
            assert used[stamp] == pytest.approx(sent[stamp], abs=1e-12), stamp
        assert min(forces) >= 0.0 and max(forces) > 1.0
