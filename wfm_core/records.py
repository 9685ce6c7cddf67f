"""The muscle-state record: one row per muscle per step, as the ROS node publishes it
and as the bag analysis reads it back. Pure numpy, so the offline analysis needs no ROS.

A record is a table with one row per muscle and these float64 columns, in this order:

  activation   commanded activation the step used [1]
  length       musculotendon length the step used [m]
  titin_force  titin force [N]
  ce_force     contractile element force [N]
  force        total musculotendon force [N]

On the wire it is a sensor_msgs/PointCloud2 (height 1, width = muscles, one FLOAT64
PointField per column, little-endian, dense): a stamped, self-describing table that
any ROS tool can decode, and cheap to fill for thousands of muscles (one byte buffer).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

STATE_COLUMNS: tuple[str, ...] = ("activation", "length", "titin_force", "ce_force", "force")
STATE_UNITS: Mapping[str, str] = {
    "activation": "1", "length": "m", "titin_force": "N", "ce_force": "N", "force": "N",
}
# The stamped aggregate input (a replay's samples): the same layout with these columns.
INPUT_COLUMNS: tuple[str, ...] = ("activation", "length")
# The model output behind each force column.
FORCE_OUTPUTS: Mapping[str, str] = {"titin_force": "titin_force", "ce_force": "ce_force", "force": "total_force"}

FLOAT64_DATATYPE = 8  # sensor_msgs/PointField.FLOAT64


class RecordError(ValueError):
    """A state record whose layout is not the one above."""


def pack_rows(columns: Mapping[str, np.ndarray], names: Sequence[str] = STATE_COLUMNS) -> bytes:
    """Bytes of the (N, len(names)) little-endian float64 table, columns in `names` order."""
    table = np.column_stack([np.asarray(columns[name], dtype="<f8").ravel() for name in names])
    return table.tobytes()


def unpack_rows(field_names: Sequence[str], offsets: Sequence[int], datatypes: Sequence[int],
                width: int, point_step: int, data: bytes | bytearray | memoryview | np.ndarray,
                is_bigendian: bool = False, names: Sequence[str] = STATE_COLUMNS) -> dict[str, np.ndarray]:
    """Columns `names` (each shape (width,)) of a record, checking its layout field by field."""
    fields = dict(zip(field_names, zip(offsets, datatypes)))
    missing = [name for name in names if name not in fields]
    if missing:
        raise RecordError(f"state record lacks field(s) {', '.join(missing)}")
    if is_bigendian:
        raise RecordError("state record is big-endian; the node writes little-endian")
    raw = np.frombuffer(bytes(data) if not isinstance(data, np.ndarray) else data.tobytes(), dtype=np.uint8)
    if raw.size != width * point_step:
        raise RecordError(f"state record holds {raw.size} bytes, expected width {width} x point_step {point_step}")
    rows = raw.reshape(width, point_step)
    out = {}
    for name in names:
        offset, datatype = fields[name]
        if datatype != FLOAT64_DATATYPE or offset + 8 > point_step:
            raise RecordError(f"state record field {name!r} is not a float64 inside the point")
        out[name] = rows[:, offset:offset + 8].copy().view("<f8").ravel()
    return out


def decode_record(msg, names: Sequence[str] = STATE_COLUMNS) -> dict[str, np.ndarray]:
    """Columns `names` of a PointCloud2-shaped record: an rclpy message or one decoded
    from a bag (anything with fields, width, point_step, data, is_bigendian)."""
    return unpack_rows([f.name for f in msg.fields], [f.offset for f in msg.fields],
                       [f.datatype for f in msg.fields], msg.width, msg.point_step, msg.data,
                       msg.is_bigendian, names)


def stamp_seconds(stamp) -> float:
    """A builtin_interfaces/Time (sec, nanosec) in seconds."""
    return stamp.sec + stamp.nanosec * 1e-9
