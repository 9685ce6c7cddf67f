"""What the muscle node publishes after each step: per muscle the three forces [N] as
std_msgs/Float64 (`force` first: what a controller waits for) and a one-row `state`
record; for all muscles one `states` record, or in sim time one batch record for the
samples of one stamped input message (wfm_ros.runtime.messages); and, for plotting tools, three
sensor_msgs/JointState messages per sample (JointStateOutputs; a replay's recorder makes
them from the records instead, wfm_ros.recorder_node).

Why JointState: it is the stamped standard message that Foxglove, PlotJuggler and
rqt_plot plot as it is, by joint name, and a muscle is a joint in its sense (a length
[m] as position, a force [N] as effort, in its own unit convention). The records are
kept beside it: they carry every sample of a batch in one message, which the replay
paces on and `wfm bag-eval` reads, and their column names make them self-describing.
"""

from __future__ import annotations

import numpy as np
from builtin_interfaces.msg import Time as TimeMsg
from rclpy.node import Node
from rclpy.publisher import Publisher
from sensor_msgs.msg import JointState, PointCloud2
from std_msgs.msg import Float64

from wfm_core.bags.records import FORCE_OUTPUTS, TIME_OFFSET
from wfm_ros.runtime.messages import BATCH_COLUMNS, JointStateLayout, fill_state_record, new_state_record
from wfm_ros.runtime.qos import QOS, REPLAY_QOS, publisher
from wfm_ros.runtime.settings import MuscleNodeSettings

NS_PER_S = 1_000_000_000


class StatePublishers:
    """The node's output topics, their reusable messages, and how a state goes out."""

    def __init__(self, node: Node, settings: MuscleNodeSettings):
        frame = node.get_fully_qualified_name()
        self.scalars: list[dict[str, Publisher]] = []  # per muscle: output column -> publisher
        self.states, self._state_msgs = [], []
        if settings.per_muscle_topics:
            for name, prefix in zip(settings.muscle_names, settings.prefixes):
                self.scalars.append({col: publisher(node, Float64, prefix + col)
                                     for col in sorted(FORCE_OUTPUTS, key=lambda c: c != "force")})
                self.states.append(publisher(node, PointCloud2, prefix + "state"))
                self._state_msgs.append(new_state_record(f"{frame}/{name}"))
        self.joint_states = JointStateOutputs(node, settings) if settings.joint_state_topics else None
        self.aggregate = None
        if settings.aggregate_topics:
            # In sim time `states` is a replay's record: every message for the recorder.
            self.aggregate = publisher(node, PointCloud2, "states", REPLAY_QOS if settings.sim_time else QOS)
            self._aggregate_msg = new_state_record(frame)
            self._batch_msg = new_state_record(frame, BATCH_COLUMNS)

    def publish(self, stamp, cols: dict[str, np.ndarray], include_aggregate: bool = True) -> None:
        """One sample of every muscle (columns (N,))."""
        for i, pubs in enumerate(self.scalars):
            for col, pub in pubs.items():
                pub.publish(Float64(data=float(cols[col][i])))
            row = {k: v[i:i + 1] for k, v in cols.items()}
            self.states[i].publish(fill_state_record(self._state_msgs[i], stamp, row))
        if include_aggregate and self.aggregate is not None:
            self.aggregate.publish(fill_state_record(self._aggregate_msg, stamp, cols))
        if include_aggregate and self.joint_states is not None:
            self.joint_states.publish(stamp, cols)

    def publish_samples(self, times_ns: np.ndarray, columns: dict[str, np.ndarray]) -> None:
        """Several samples (times [ns], columns (K, N)): a batch record on `states`; the
        last sample on the per-muscle topics."""
        last_ns = int(times_ns[-1])
        stamp = TimeMsg(sec=last_ns // NS_PER_S, nanosec=last_ns % NS_PER_S)
        last = {k: v[-1] for k, v in columns.items()}
        if times_ns.size == 1:
            self.publish(stamp, last)
            return
        if self.joint_states is not None:
            self.joint_states.publish_many(times_ns, columns)
        if self.aggregate is not None:
            cols = dict(columns)
            cols[TIME_OFFSET] = ((times_ns - last_ns) * 1e-9)[:, None]
            self.aggregate.publish(fill_state_record(self._batch_msg, stamp, cols, BATCH_COLUMNS))
        self.publish(stamp, last, include_aggregate=False)

    def all(self) -> list:
        pubs = [pub for group in self.scalars for pub in group.values()] + self.states
        pubs += self.joint_states.publishers if self.joint_states is not None else []
        return pubs + ([self.aggregate] if self.aggregate is not None else [])


class JointStateOutputs:
    """The JointState topics (wfm_ros.runtime.messages.JointStateLayout), one message each per
    sample, published as their serialised bytes (JointStateCdr): the names, the costly
    part of a message, are in its template once."""

    def __init__(self, node: Node, settings: MuscleNodeSettings):
        qos = REPLAY_QOS if settings.sim_time else QOS
        self.publishers = [publisher(node, JointState, topic, qos) for topic in JointStateLayout.TOPICS]
        self._layout = JointStateLayout(settings.muscle_names)
        # Empty frame: a muscle's length and forces are not in a spatial frame (REP 105),
        # and one message names all the muscles.
        self._serialisers = self._layout.serialisers("")

    def publish(self, stamp, cols: dict[str, np.ndarray]) -> None:
        """One sample: columns of shape (N,)."""
        self.publish_many(np.array([stamp.sec * NS_PER_S + stamp.nanosec]), {k: v[None] for k, v in cols.items()})

    def publish_many(self, times_ns: np.ndarray, cols: dict[str, np.ndarray]) -> None:
        """Samples at times [ns since the epoch]: columns of shape (K, N), one message per
        sample and topic, in time order on each topic."""
        for serialiser, (position, effort), pub in zip(self._serialisers, self._layout.values(cols),
                                                       self.publishers):
            for data in serialiser.many(times_ns, position, effort):
                pub.publish(data)
