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
from wfm_ros.qos import QOS  # noqa: E402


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
