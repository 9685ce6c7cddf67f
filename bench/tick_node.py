"""tick_node: the floor for the rate and jitter benchmark. The muscle node's tick thread
(wfm_ros.stepping.ticker.Ticker, same period and scheduling) with nothing in the tick but a
stamp and one publication: an empty `states` record, stamped as the muscle node stamps
its samples. What it shows is the machine's and rclpy's jitter, not the model's."""

from __future__ import annotations

import sys

from rclpy.node import Node
from sensor_msgs.msg import PointCloud2

from wfm_ros.runtime.node_process import run_node
from wfm_ros.runtime.qos import QOS
from wfm_ros.stepping.ticker import Ticker


class TickNode(Node):
    def __init__(self, **kwargs):
        super().__init__("tick_node", **kwargs)
        self.declare_parameter("rate_hz", 1000.0)
        self.declare_parameter("tick_priority", 0)
        self._pub = self.create_publisher(PointCloud2, "states", QOS)
        self._msg = PointCloud2()
        self._ticker = Ticker(1.0 / self.get_parameter("rate_hz").value, self._tick, lambda exc: None, "tick",
                              priority=self.get_parameter("tick_priority").value)
        self._ticker.start()

    def _tick(self) -> None:
        self._msg.header.stamp = self.get_clock().now().to_msg()
        self._pub.publish(self._msg)

    def destroy_node(self) -> None:
        self._ticker.stop()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node("tick_node", TickNode, args)


if __name__ == "__main__":
    sys.exit(main())
