"""The nodes' sensor_msgs/PointCloud2 records: the ROS message around the bytes that
wfm_core.bags.records defines (one row per muscle, float64 columns; a batch record
carries several samples, each with its time offset); and the same samples as
sensor_msgs/JointState messages, for plotting tools (JointStateLayout), serialised
from a template (JointStateCdr) and published as bytes.

A node builds each record message once (`new_state_record`) and refills it for every
publication (`fill_state_record`): the field list is the costly part of a message.
"""

from __future__ import annotations

import array
import struct
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from sensor_msgs.msg import PointCloud2, PointField

from wfm_core.bags.records import (
    FLOAT64_DATATYPE,
    INPUT_COLUMNS,
    RESET,
    STATE_COLUMNS,
    TIME_OFFSET,
    RecordError,
    decode_samples,
    pack_rows,
)

# Batch records of a muscle node's output: the state columns and each sample's time.
BATCH_COLUMNS = (*STATE_COLUMNS, TIME_OFFSET)
MAX_SAMPLES_PER_MESSAGE = 10_000  # samples one inputs_stamped message may carry (sim time)
# Model time one message's samples may span [s]: with the step from the last model time to
# its first sample (at most wfm_ros.muscle.bank.MAX_CATCH_UP_S), what bounds the work one
# message can ask for (20 s of model time, 20,000 steps at 1 kHz): samples 10 s apart
# would otherwise each pass the catch-up limit and 10,000 of them take minutes.
MAX_MESSAGE_SPAN_S = 10.0


def new_state_record(frame_id: str, names: tuple[str, ...] = STATE_COLUMNS) -> PointCloud2:
    """An empty record message with float64 fields `names`, for fill_state_record."""
    fields = [PointField(name=name, offset=8 * i, datatype=FLOAT64_DATATYPE, count=1) for i, name in enumerate(names)]
    msg = PointCloud2(fields=fields, is_bigendian=False, is_dense=True)
    msg.header.frame_id = frame_id
    return msg


def fill_state_record(msg: PointCloud2, stamp, columns: dict[str, np.ndarray],
                      names: tuple[str, ...] = STATE_COLUMNS) -> PointCloud2:
    """Fill `msg` (from new_state_record with the same names) with columns of shape (N,)
    (one sample of N muscles) or (H, N) (H samples)."""
    shape = np.broadcast_shapes(*(np.shape(columns[name]) for name in names))
    height, n = (1, shape[0]) if len(shape) == 1 else shape
    msg.header.stamp = stamp
    msg.height, msg.width = height, n
    msg.point_step = 8 * len(names)
    msg.row_step = msg.point_step * n
    msg.data = array.array("B", pack_rows(columns, names))
    return msg


@dataclass(frozen=True)
class StampedInputs:
    """The samples of one inputs_stamped message: time offsets [s] to its stamp (rising
    to 0 at the last), reset flags, and activation [1] and length [m] columns (K, N)."""

    offsets: np.ndarray
    resets: np.ndarray
    activation: np.ndarray
    length: np.ndarray


def decode_stamped_inputs(msg: PointCloud2, n_muscles: int, several_samples: bool) -> StampedInputs:
    """The samples of an inputs_stamped record for `n_muscles`; RecordError says why a
    message is refused. Several samples in one message are accepted only when
    `several_samples` (sim time: real-time inputs are the input from their stamp on)."""
    per_sample, cols = decode_samples(msg, INPUT_COLUMNS, optional=(TIME_OFFSET, RESET))
    offsets, resets = per_sample[TIME_OFFSET], per_sample[RESET]
    samples = offsets.size
    if msg.width != n_muscles:
        raise RecordError(f"{msg.width} rows for {n_muscles} muscles")
    if not 1 <= samples <= MAX_SAMPLES_PER_MESSAGE:
        raise RecordError(f"{samples} samples; 1 to {MAX_SAMPLES_PER_MESSAGE} are accepted")
    if samples > 1 and not several_samples:
        raise RecordError("several samples in one message are for sim time (use_sim_time)")
    if not (np.isfinite(offsets).all() and offsets[-1] == 0.0 and (np.diff(offsets) > 0.0).all()):
        raise RecordError("time_offset must rise strictly to 0 at the last sample")
    if offsets[0] < -MAX_MESSAGE_SPAN_S:
        raise RecordError(f"the samples span {-offsets[0]:.3g} s; one message may span {MAX_MESSAGE_SPAN_S:g} s "
                          "of model time at most")
    return StampedInputs(offsets, resets, cols["activation"], cols["length"])


class JointStateLayout:
    """One sample of N muscles as three sensor_msgs/JointState messages, names in the
    muscles' order:
      muscle_states      name = muscle; position = musculotendon length [m],
                         effort = total force [N]
      muscle_forces      name = <muscle>/titin and <muscle>/ce; effort = that force [N]
      muscle_activation  name = muscle; position = the activation the step used [1]
    Forces are efforts and the length a position, as JointState defines them;
    activation has no JointState field of its own and goes in `position` of a message
    of its own, so that no field of a message mixes units. Fields not listed are
    empty."""

    TOPICS = ("muscle_states", "muscle_forces", "muscle_activation")

    def __init__(self, muscle_names: Sequence[str]):
        names = list(muscle_names)
        self.names = (names, [f"{m}/{part}" for m in names for part in ("titin", "ce")], names)

    @staticmethod
    def values(cols: dict[str, np.ndarray]) -> tuple[tuple[np.ndarray | None, np.ndarray | None], ...]:
        """(position, effort) of each message for one sample (columns of shape (N,)), or
        for H samples (columns (H, N): each field then (H, its size)); None is an empty
        field."""
        forces = np.stack([cols["titin_force"], cols["ce_force"]], axis=-1)  # <muscle>/titin, <muscle>/ce
        return ((cols["length"], cols["force"]),
                (None, forces.reshape(*forces.shape[:-2], -1)),
                (cols["activation"], None))

    def serialisers(self, frame_id: str = "") -> tuple[JointStateCdr, ...]:
        """One JointStateCdr per message (TOPICS order), its fields sized as `values` fills them."""
        zeros = np.zeros(len(self.names[0]))
        cols = {name: zeros for name in ("length", "force", "titin_force", "ce_force", "activation")}
        return tuple(JointStateCdr(names, 0 if position is None else position.shape[-1],
                                   0 if effort is None else effort.shape[-1], frame_id)
                     for names, (position, effort) in zip(self.names, self.values(cols)))


class JointStateCdr:
    """sensor_msgs/JointState messages with fixed names and field sizes, serialised as a
    bag stores them (plain little-endian CDR, padding zeroed: byte for byte what rosbags'
    typestore gives, tests/ros/test_messages.py), for a record's samples at once. The
    layout of such a message is the same for every sample, so one template is made and
    only the stamp and the doubles are filled in: a recorder deriving three JointStates
    per sample at 1 kHz would otherwise spend most of its time making message objects,
    and a node publishing them as rclpy messages converting every name again at every
    sample (publishing the bytes instead: docs/performance.md, muscle_node)."""

    def __init__(self, names: Sequence[str], position_size: int, effort_size: int, frame_id: str = ""):
        out = bytearray(b"\x00\x01\x00\x00")  # encapsulation header: CDR, little endian

        def align(size: int) -> None:  # alignment counts from the end of the 4-byte header
            out.extend(bytes(-(len(out) - 4) % size))

        def string(text: str) -> None:
            data = text.encode() + b"\x00"
            align(4)
            out.extend(struct.pack("<I", len(data)) + data)

        def doubles_field(count: int) -> int:
            align(4)
            out.extend(struct.pack("<I", count))
            if count:
                align(8)
            start = len(out)
            out.extend(bytes(8 * count))
            return start

        self._stamp = len(out)
        out.extend(bytes(8))  # builtin_interfaces/Time: int32 sec, uint32 nanosec
        string(frame_id)
        align(4)
        out.extend(struct.pack("<I", len(names)))
        for name in names:
            string(name)
        self._fields = ((doubles_field(position_size), position_size), (doubles_field(0), 0),  # velocity: empty
                        (doubles_field(effort_size), effort_size))
        self._template = np.frombuffer(bytes(out), dtype=np.uint8)

    def many(self, stamps_ns: np.ndarray, position: np.ndarray | None, effort: np.ndarray | None) -> list[bytes]:
        """One message per stamp [ns since the epoch, within builtin_interfaces/Time]:
        position and effort (H, their size) or None for an empty field."""
        stamps_ns = np.asarray(stamps_ns, dtype=np.int64)
        h = stamps_ns.size
        buf = np.empty((h, self._template.size), dtype=np.uint8)
        buf[:] = self._template
        stamp = np.empty((h, 2), dtype="<i4")
        stamp[:, 0] = stamps_ns // 1_000_000_000
        stamp[:, 1] = (stamps_ns % 1_000_000_000).astype(np.uint32).view(np.int32)
        buf[:, self._stamp:self._stamp + 8] = stamp.view(np.uint8)
        for (start, size), values in zip(self._fields, (position, None, effort)):
            if size:
                block = np.ascontiguousarray(values, dtype="<f8").reshape(h, size)
                buf[:, start:start + 8 * size] = block.view(np.uint8)
        return [row.tobytes() for row in buf]
