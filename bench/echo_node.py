"""echo_node: the floor for latency benchmarks. Republishes each std_msgs/Float64 it gets
on `activation` on `force` at once, with the same QoS the muscle node uses."""

from __future__ import annotations

import sys

from rclpy.node import Node
from std_msgs.msg import Float64

from wfm_ros.runtime.node_process import run_node
from wfm_ros.runtime.qos import QOS


class EchoNode(Node):
    def __init__(self, **kwargs):
        super().__init__("echo_node", **kwargs)
        self._pub = self.create_publisher(Float64, "force", QOS)
        self.create_subscription(Float64, "activation", self._pub.publish, QOS)


def main(args: list[str] | None = None) -> int:
    return run_node("echo_node", EchoNode, args)


if __name__ == "__main__":
    sys.exit(main())
