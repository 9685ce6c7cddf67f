"""How input messages reach the muscle node, and what it learns about the ones it lost.

Latest value wins (real time, timer stepping): the input subscriptions belong to a node
of their own that no executor spins, with a history of one message; each tick takes
what is there. However fast inputs arrive, DDS keeps only the newest, and the node
pays a small fixed cost per input topic per tick, not one callback per message: a
10 kHz burst adds no work to the step. It still takes CPU: on two vCPUs, with the
burster on one and DDS receiving the burst on the other, the tick slows to about
400 Hz while the burst lasts (tests/ros/test_node_faults.py prints it).

Every message taken is counted, and the ones DDS dropped before the node took them
(superseded in the one-message history, or lost) are estimated from the publisher's
sequence numbers: a jump from 7 to 12 means four never reached the node. A topic with
several publishers interleaves their numbers, so its estimate is left out and the topic
counted in `topics_with_several_publishers` instead.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from rclpy.node import Node
from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.qos_overriding_options import QoSOverridingOptions
from rclpy.serialization import deserialize_message

LATEST_ONLY = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.BEST_EFFORT)
# Takes per subscription per drain, at most: with a history of one there is one message
# at a time; the bound only keeps a drain from looping if a publisher outpaces it.
# Messages are taken serialised and only the newest is deserialised.
TAKES_PER_DRAIN = 8


@dataclass
class SequenceGaps:
    """Messages lost before the node took them, from the publication sequence numbers
    (`message_info` of each message taken), per topic.

    Numbers that fail to rise on a topic mean a second publisher (or a restarted one):
    the topic is flagged at once and its estimate stops there. The graph's publisher
    count, given each diagnostics period, flags a topic too, and clears the flag after a
    whole period with one publisher and no numbers going back; the count then restarts."""

    taken: int = 0
    dropped: int = 0
    last: dict[str, int] = field(default_factory=dict)
    several_publishers: set[str] = field(default_factory=set)
    _went_back: set[str] = field(default_factory=set)

    def seen(self, topic: str, info: dict | None) -> None:
        self.taken += 1
        sequence = (info or {}).get("publication_sequence_number")
        if not sequence:  # absent, or 0: the RMW gives no sequence numbers
            return
        last = self.last.get(topic)
        self.last[topic] = sequence
        if last is None or topic in self.several_publishers:
            return
        if sequence <= last:
            self.several_publishers.add(topic)
            self._went_back.add(topic)
        else:
            self.dropped += sequence - last - 1

    def publishers(self, topic: str, count: int) -> None:
        """Tell how many publishers a topic has now (the diagnostics timer asks the graph)."""
        if count > 1:
            self.several_publishers.add(topic)
        elif topic in self._went_back:
            self._went_back.discard(topic)  # one more period to show it is alone
        elif topic in self.several_publishers:
            self.several_publishers.discard(topic)
            self.last.pop(topic, None)


class PolledInputs:
    """Input subscriptions on a node of their own (`owner`'s context), taken on demand."""

    def __init__(self, owner: Node, name: str):
        self.node = Node(name, context=owner.context, namespace=owner.get_namespace(),
                         start_parameter_services=False, enable_rosout=False)
        self._subs: list[tuple[object, Callable]] = []
        self.gaps = SequenceGaps()

    def subscribe(self, msg_type, topic: str, handler: Callable[[object], None]) -> None:
        # The callback is never called (no executor spins this node); `drain` takes.
        sub = self.node.create_subscription(msg_type, topic, lambda msg: None, LATEST_ONLY, raw=True)
        self._subs.append((sub, handler))

    @property
    def topics(self) -> list[str]:
        return [sub.topic_name for sub, _ in self._subs]

    def drain(self) -> None:
        """Hand each subscription's newest message, if a new one came, to its handler."""
        for sub, handler in self._subs:
            latest = None
            for _ in range(TAKES_PER_DRAIN):
                with sub.handle:
                    taken = sub.handle.take_message(sub.msg_type, sub.raw)
                if taken is None:
                    break
                latest = taken
                self.gaps.seen(sub.topic_name, taken[1])
            if latest is not None:
                handler(deserialize_message(latest[0], sub.msg_type))

    def destroy(self) -> None:
        self.node.destroy_node()


def copy_of(qos: QoSProfile) -> QoSProfile:
    """A new profile with the same policies (QoSProfile holds durations that do not
    deep-copy)."""
    return QoSProfile(**{slot.lstrip("_"): getattr(qos, slot.lstrip("_")) for slot in QoSProfile.__slots__})


class Intake:
    """A node's inputs: polled (PolledInputs, latest value wins) when `polled`, else a
    callback for each message on `owner` itself (sim time and input stepping need every
    one). Either way every message is counted in `gaps`."""

    def __init__(self, owner: Node, polled: bool):
        self._owner = owner
        self._polled = PolledInputs(owner, f"{owner.get_name()}_intake") if polled else None
        self.gaps = self._polled.gaps if self._polled is not None else SequenceGaps()

    def subscribe(self, msg_type, topic: str, handler: Callable[[object], None], qos: QoSProfile,
                  polled: bool = True, overridable: bool = False) -> None:
        """`polled=False` makes this topic a callback even on a polled intake. A callback
        topic that is `overridable` takes its history, depth and reliability from the
        standard `qos_overrides.<topic>.subscription.*` parameters when they are given
        (e.g. reliability best_effort, to hear a REP 2003 sensor-data publisher); the
        polled topics are best effort already, so they hear either kind."""
        if polled and self._polled is not None:
            self._polled.subscribe(msg_type, topic, handler)
            return
        gaps = self.gaps

        def counted(msg, info) -> None:
            gaps.seen(topic, info)
            handler(msg)

        options = QoSOverridingOptions.with_default_policies() if overridable else None
        # rclpy writes the overrides into the profile it is given: a copy, so that the
        # shared profiles (wfm_ros.qos) stay what they say for every later endpoint.
        profile = copy_of(qos) if overridable else qos
        self._owner.create_subscription(msg_type, topic, counted, profile, qos_overriding_options=options)

    def drain(self) -> None:
        """Polled topics: hand each one's newest message to its handler (no-op otherwise)."""
        if self._polled is not None:
            self._polled.drain()

    def count_publishers(self) -> None:
        """Tell `gaps` the graph's publisher count of each polled topic and each topic a
        message came on (the callback topics that never had one cost nothing)."""
        for topic in {*self.gaps.last, *(self._polled.topics if self._polled is not None else [])}:
            self.gaps.publishers(topic, self._owner.count_publishers(topic))

    def destroy(self) -> None:
        if self._polled is not None:
            self._polled.destroy()
