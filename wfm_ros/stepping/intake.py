"""How input messages reach the muscle node, and what it learns about the ones it lost.

Every real-time input topic is heard by two subscriptions, one reliable and one best
effort, so that a controller's publisher is heard whichever it is: a sensor-data
(best-effort) publisher matches only the best-effort reader, a reliable one both, and
its messages, which come twice, are taken once (`Newest`: by publication time and
sequence number). The reliable reader is what keeps a reliable publisher's first
message: discovery is not symmetric, and a best-effort reader drops what a writer sends
before the reader has matched it, though the writer has matched the reader already,
while a reliable reader asks for it again once it matches. That holds once the writer
has matched the reliable reader too: a publisher that waits for one subscription may
have counted only the twin, so a controller waits for two (docs/ros.md). A replay's
stamped inputs (sim time) are reliable and complete: one reliable, keep-all
subscription.

Latest value wins (timer stepping, and /clock in sim time): the input subscriptions belong to a node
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

# The polled topics' two readers: a history of one message each.
LATEST_ONLY = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.BEST_EFFORT)
LATEST_ONLY_RELIABLE = QoSProfile(depth=1, history=HistoryPolicy.KEEP_LAST, reliability=ReliabilityPolicy.RELIABLE)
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


class Newest:
    """One topic's messages, heard by two readers, taken once each and in order: a
    message is new when its (publication time, sequence number) comes after the last
    one taken. The second copy of a message, and any copy older than what was taken
    (a reliable reader's late repeat of one the other reader had), is not."""

    def __init__(self) -> None:
        self.last: tuple[int, int] | None = None

    def is_new(self, info: dict | None) -> bool:
        info = info or {}
        stamp, sequence = info.get("source_timestamp"), info.get("publication_sequence_number")
        if not stamp:  # an RMW that gives no publication times: nothing to tell copies apart by
            return True
        key = (int(stamp), int(sequence or 0))
        if self.last is not None and key <= self.last:
            return False
        self.last = key
        return True


class PolledInputs:
    """Input subscriptions on a node of their own (`owner`'s context), taken on demand:
    two per topic (module docstring), their messages merged."""

    def __init__(self, owner: Node, name: str):
        self.node = Node(name, context=owner.context, namespace=owner.get_namespace(),
                         start_parameter_services=False, enable_rosout=False)
        self._topics: list[tuple[tuple, Callable, Newest]] = []
        self.gaps = SequenceGaps()

    def subscribe(self, msg_type, topic: str, handler: Callable[[object], None]) -> None:
        # The callbacks are never called (no executor spins this node); `drain` takes.
        subs = tuple(self.node.create_subscription(msg_type, topic, lambda msg: None, qos, raw=True)
                     for qos in (LATEST_ONLY_RELIABLE, LATEST_ONLY))
        self._topics.append((subs, handler, Newest()))

    @property
    def topics(self) -> list[str]:
        return [subs[0].topic_name for subs, _, _ in self._topics]

    def drain(self) -> None:
        """Hand each topic's newest message, if a new one came, to its handler."""
        for subs, handler, newest in self._topics:
            taken = []
            for sub in subs:
                for _ in range(TAKES_PER_DRAIN):
                    with sub.handle:
                        message = sub.handle.take_message(sub.msg_type, sub.raw)
                    if message is None:
                        break
                    taken.append(message)
            if not taken:
                continue
            # Both readers' messages in publication order; each copy after the first is dropped.
            taken.sort(key=lambda m: ((m[1] or {}).get("source_timestamp") or 0,
                                      (m[1] or {}).get("publication_sequence_number") or 0))
            latest = None
            for message in taken:
                if newest.is_new(message[1]):
                    latest = message
                    self.gaps.seen(subs[0].topic_name, message[1])
            if latest is not None:
                handler(deserialize_message(latest[0], subs[0].msg_type))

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
        topic whose `qos` keeps its last messages (real time) has the best-effort twin of
        its reliable reader (module docstring), one that keeps all (a replay) does not. An
        `overridable` callback topic takes its history, depth and reliability from the
        standard `qos_overrides.<topic>.subscription.*` parameters when they are given; a
        reader overridden to best effort needs no twin."""
        if polled and self._polled is not None:
            self._polled.subscribe(msg_type, topic, handler)
            return
        gaps, newest = self.gaps, Newest()

        def counted(msg, info) -> None:
            if newest.is_new(info):
                gaps.seen(topic, info)
                handler(msg)

        options = QoSOverridingOptions.with_default_policies() if overridable else None
        # rclpy writes the overrides into the profile it is given: a copy, so that the
        # shared profiles (wfm_ros.runtime.qos) stay what they say for every later endpoint.
        profile = copy_of(qos) if overridable else qos
        # rclpy calls a callback of two parameters with (msg, message_info); its type
        # hints know only the one-parameter form.
        sub = self._owner.create_subscription(msg_type, topic, counted, profile,  # type: ignore[arg-type]
                                              qos_overriding_options=options)
        if sub.qos_profile.history != HistoryPolicy.KEEP_ALL and \
                sub.qos_profile.reliability == ReliabilityPolicy.RELIABLE:
            twin = copy_of(sub.qos_profile)
            twin.reliability = ReliabilityPolicy.BEST_EFFORT
            self._owner.create_subscription(msg_type, topic, counted, twin)  # type: ignore[arg-type]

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
