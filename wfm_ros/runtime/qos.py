"""The QoS profiles the nodes use, chosen on purpose.

QOS          reliable, keep the last 100: inputs and outputs in real time, where the
             latest value matters and a slow reader must not hold the node back.
REPLAY_QOS   reliable, keep all: a replay's samples, records, clock and trial markers
             (sim time), every one of which a recording needs. A reader that falls
             behind holds the writer back instead of losing messages; the replay is
             paced by the muscle node's answers anyway (ramp_protocol_node).

And how the muscle node finds subscribers that asked for a QoS it cannot serve.
"""

from __future__ import annotations

from rclpy.event_handler import PublisherEventCallbacks
from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSCompatibility, QoSProfile, ReliabilityPolicy, qos_check_compatible

QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
REPLAY_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE)

# The muscle node's publishers carry no QoS event handlers: each handler is one more
# entity the executor walks at every wake-up, and the latency of an input-stepped node
# is mostly such wake-ups. Incompatible subscribers are found by polling instead
# (SubscriberQosCheck).
NO_EVENT_HANDLERS = PublisherEventCallbacks(use_default_callbacks=False)
QOS_CHECKS_PER_PERIOD = 16  # published topics whose subscribers one check looks at


class SubscriberQosCheck:
    """Subscribers of a node's topics whose QoS cannot match the publisher's (they get
    nothing): those the graph lists on a topic but the publisher has not matched, at two
    checks running (discovery matches a new subscriber a moment after listing it). Each
    is warned about with the reason. QOS_CHECKS_PER_PERIOD topics per call, in turn, so
    thousands of per-muscle topics cost a bounded time per call."""

    def __init__(self, node: Node):
        self._node = node
        self._cursor = 0  # next publisher to check
        self._incompatible: dict[str, int] = {}  # topic -> incompatible subscribers, last check
        self._unmatched: dict[str, int] = {}  # topic -> listed but unmatched subscribers, last check

    def check(self, publishers: list) -> int:
        """Check the next topics of `publishers`; returns the count of incompatible
        subscribers over every topic checked so far."""
        if not publishers:
            return 0
        start = self._cursor % len(publishers)
        self._cursor = start + QOS_CHECKS_PER_PERIOD
        for pub in (publishers + publishers)[start:start + min(QOS_CHECKS_PER_PERIOD, len(publishers))]:
            topic = pub.topic_name
            unmatched = max(0, self._node.count_subscribers(topic) - pub.get_subscription_count())
            confirmed = min(unmatched, self._unmatched.get(topic, 0))
            self._unmatched[topic] = unmatched
            self._incompatible[topic] = confirmed
            if confirmed:
                self._warn(pub)
        return sum(self._incompatible.values())

    def _warn(self, pub) -> None:
        """The rare path: which subscriber, and why (the graph's endpoint details)."""
        node = self._node
        me = (node.get_name(), node.get_namespace())
        # Our own offer as the graph reports it: the graph spells defaults (deadline,
        # lease) as explicit infinities, and a profile must be compared to its like.
        offered = [i.qos_profile for i in node.get_publishers_info_by_topic(pub.topic_name)
                   if (i.node_name, i.node_namespace) == me]
        for info in node.get_subscriptions_info_by_topic(pub.topic_name):
            verdict, reason = qos_check_compatible(offered[0], info.qos_profile) if offered else (None, "")
            if verdict == QoSCompatibility.ERROR:
                node.get_logger().warning(
                    f"{pub.topic_name}: subscriber {info.node_namespace.rstrip('/')}/{info.node_name} requests "
                    f"incompatible QoS and gets nothing: {reason}", throttle_duration_sec=10.0)


def publisher(node: Node, msg_type, topic: str, qos=QOS):
    """A publisher of `node` with the nodes' event handlers (NO_EVENT_HANDLERS)."""
    return node.create_publisher(msg_type, topic, qos, event_callbacks=NO_EVENT_HANDLERS)
