"""The QoS profiles the nodes use, chosen on purpose.

QOS          reliable, keep the last 100: inputs and outputs in real time, where the
             latest value matters and a slow reader must not hold the node back.
REPLAY_QOS   reliable, keep all: a replay's samples, records, clock and trial markers
             (sim time), every one of which a recording needs. A reader that falls
             behind holds the writer back instead of losing messages; the replay is
             paced by the muscle node's answers anyway (ramp_protocol_node).
"""

from __future__ import annotations

from rclpy.qos import HistoryPolicy, QoSProfile, ReliabilityPolicy

QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE)
REPLAY_QOS = QoSProfile(depth=1, history=HistoryPolicy.KEEP_ALL, reliability=ReliabilityPolicy.RELIABLE)
