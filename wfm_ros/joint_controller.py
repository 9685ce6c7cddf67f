"""joint_controller: a PID controller (proportional, integral, derivative) from one
joint's angle to muscle activations, the example that closes a body's loop
(wfm_ros.body_node, muscle_node).

    joint_controller --ros-args -p joint:=r_elbow_flex -p target:=1.57 \\
        -p "flexors:=[BIClong, BICshort, BRA]" -p "extensors:=[TRIlong, TRIlat, TRImed]"

On each `joint_states` message (sensor_msgs/JointState, as body_node publishes it) the
error e = target - position [rad or m], its integral I (over the messages' stamps, held
within what saturates the muscles: no wind-up) and the velocity v give

    u = kp e + ki I - kd v
    flexors:   a = clip(baseline + u, 0, 1)
    extensors: a = clip(baseline - u, 0, 1)

(`flexors` move the joint towards larger positions), published at once on
`muscle_activation_commands` (JointState: name = muscle, position = activation), what
muscle_node takes as its activations by name. `baseline` is co-contraction: it
stiffens the joint, as people do when holding a load.
"""

from __future__ import annotations

import math
import sys

from rclpy.node import Node
from rclpy.parameter import Parameter
from sensor_msgs.msg import JointState

from wfm_ros.runtime.node_process import run_node
from wfm_ros.runtime.qos import QOS, publisher
from wfm_ros.runtime.services import guard_services
from wfm_ros.runtime.settings import declare_once, descriptor, string_list_parameter, warn_unknown_parameters


class JointController(Node):
    def __init__(self, node_name: str = "joint_controller", **kwargs):
        super().__init__(node_name, **kwargs)
        ro = {"read_only": True}
        declare_once(self, "joint", "r_elbow_flex", descriptor("the joint controlled (a name in joint_states)", **ro))
        declare_once(self, "flexors", Parameter.Type.STRING_ARRAY, descriptor(
            "muscles that move the joint towards larger positions", **ro))
        declare_once(self, "extensors", Parameter.Type.STRING_ARRAY, descriptor(
            "muscles that move it towards smaller positions", **ro))
        declare_once(self, "target", 1.5708, descriptor("target position [rad or m]", lower=-1e3, upper=1e3))
        declare_once(self, "kp", 2.0, descriptor("activation per unit of position error [1/rad or 1/m]",
                                                 lower=0.0, upper=1e6))
        declare_once(self, "ki", 4.0, descriptor("activation per unit of integrated error [1/(rad s) or 1/(m s)] "
                                                 "(gravity and loads need it: a PD alone holds below target)",
                                                 lower=0.0, upper=1e6))
        declare_once(self, "kd", 0.2, descriptor("activation per unit of velocity [s/rad or s/m]",
                                                 lower=0.0, upper=1e6))
        declare_once(self, "baseline", 0.05, descriptor("co-contraction: every muscle's activation at zero error",
                                                        lower=0.0, upper=1.0))
        self.joint = self.get_parameter("joint").value
        flexors, extensors = string_list_parameter(self, "flexors"), string_list_parameter(self, "extensors")
        if not flexors and not extensors:
            raise ValueError("flexors, extensors: name at least one muscle")
        if set(flexors) & set(extensors):
            raise ValueError("a muscle cannot be both a flexor and an extensor")
        self.flexors, self.extensors = flexors, extensors
        self._command = JointState(name=[*flexors, *extensors])
        self._pub = publisher(self, JointState, "muscle_activation_commands")
        self.create_subscription(JointState, "joint_states", self._on_joint_states, QOS)
        self.missing_joint = 0
        self._integral = 0.0
        self._last_stamp: float | None = None
        guard_services(self)
        warn_unknown_parameters(self)
        self.get_logger().info(f"PID on {self.joint}: {len(flexors)} flexors, {len(extensors)} extensors")

    def _on_joint_states(self, msg: JointState) -> None:
        try:
            k = list(msg.name).index(self.joint)
            position, velocity = float(msg.position[k]), float(msg.velocity[k]) if len(msg.velocity) > k else 0.0
        except (ValueError, IndexError):
            self.missing_joint += 1  # a message without our joint: nothing to control on
            return
        if not (math.isfinite(position) and math.isfinite(velocity)):
            return
        get = self.get_parameter
        error = get("target").value - position
        stamp = msg.header.stamp.sec + 1e-9 * msg.header.stamp.nanosec
        dt = 0.0 if self._last_stamp is None else min(max(stamp - self._last_stamp, 0.0), 0.1)
        self._last_stamp = stamp
        ki = get("ki").value
        if ki > 0.0:  # the integral's share of the drive is held within [-1, 1]: no wind-up
            self._integral = min(max(self._integral + error * dt, -1.0 / ki), 1.0 / ki)
        drive = get("kp").value * error + ki * self._integral - get("kd").value * velocity
        base = get("baseline").value
        flex = min(max(base + drive, 0.0), 1.0)
        ext = min(max(base - drive, 0.0), 1.0)
        self._command.header.stamp = msg.header.stamp
        self._command.position = [flex] * len(self.flexors) + [ext] * len(self.extensors)
        self._pub.publish(self._command)


def main(args: list[str] | None = None) -> int:
    """Console script and `ros2 run wfm_ros joint_controller` entry point."""
    return run_node("joint_controller", JointController, args, usage=__doc__)


__all__ = ["JointController", "main"]

if __name__ == "__main__":
    sys.exit(main())
