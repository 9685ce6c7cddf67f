"""The muscle-state record: one row per muscle per step, as the ROS node publishes it
and as the bag analysis reads it back. Pure numpy, so the offline analysis needs no ROS.

A record is a table with one row per muscle and these float64 columns, in this order:

  activation   commanded activation the step used [1]
  length       musculotendon length the step used [m]
  titin_force  titin force [N]
  ce_force     contractile element force [N]
  force        total musculotendon force [N]

On the wire it is a sensor_msgs/PointCloud2 (width = muscles, one FLOAT64 PointField per
column, little-endian, dense): a stamped, self-describing table that any ROS tool can
decode, and cheap to fill for thousands of muscles (one byte buffer).

A record may hold several samples (a batch, as a replay sends and receives them):
height = samples, each a row of `width` muscles, with one more column, `time_offset`
[s]: that sample's time minus the header stamp (the stamp is the last sample's time, so
the last offset is 0). A record without `time_offset` holds one sample at its stamp.
An input record (columns `activation`, `length`) may carry `reset` too: 1 on a sample
resets the muscles to the equilibrium under its inputs and starts model time there.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np

STATE_COLUMNS: tuple[str, ...] = ("activation", "length", "titin_force", "ce_force", "force")
# The stamped aggregate input (a replay's samples): the same layout with these columns.
INPUT_COLUMNS: tuple[str, ...] = ("activation", "length")
# A batch record's extra column: each sample's time minus the header stamp [s].
TIME_OFFSET = "time_offset"
# An input record's optional column: 1 resets the muscles to the equilibrium under that
# sample's inputs and starts model time at it (a replay's trial start), else 0.
RESET = "reset"
# The model output behind each force column.
FORCE_OUTPUTS: Mapping[str, str] = {"titin_force": "titin_force", "ce_force": "ce_force", "force": "total_force"}

FLOAT64_DATATYPE = 8  # sensor_msgs/PointField.FLOAT64


class RecordError(ValueError):
    """A state record whose layout is not the one above."""


def pack_rows(columns: Mapping[str, np.ndarray], names: Sequence[str] = STATE_COLUMNS) -> bytes:
    """Bytes of the table, columns in `names` order: each column (N,) for one sample of N
    muscles, or (H, N) for H samples (sample-major, as PointCloud2 rows)."""
    arrays = [np.asarray(columns[name], dtype="<f8") for name in names]
    shape = arrays[0].shape
    if any(a.shape != shape for a in arrays):  # e.g. a (H, 1) time offset beside (H, N) columns
        shape = np.broadcast_shapes(*(a.shape for a in arrays))
        arrays = [np.broadcast_to(a, shape) for a in arrays]
    return np.stack(arrays, axis=-1).tobytes()  # stack copies: C order, rows sample-major


def unpack_rows(field_names: Sequence[str], offsets: Sequence[int], datatypes: Sequence[int],
                width: int, point_step: int, data: bytes | bytearray | memoryview | np.ndarray,
                is_bigendian: bool = False, names: Sequence[str] = STATE_COLUMNS,
                height: int = 1) -> dict[str, np.ndarray]:
    """Columns `names` of a record of `height` samples, each shape (height, width),
    checking its layout field by field."""
    fields = dict(zip(field_names, zip(offsets, datatypes)))
    missing = [name for name in names if name not in fields]
    if missing:
        raise RecordError(f"state record lacks field(s) {', '.join(missing)}")
    if is_bigendian:
        raise RecordError("state record is big-endian; the node writes little-endian")
    raw = np.frombuffer(bytes(data) if not isinstance(data, np.ndarray) else data.tobytes(), dtype=np.uint8)
    if raw.size != height * width * point_step:
        raise RecordError(f"state record holds {raw.size} bytes, expected height {height} x width {width} x "
                          f"point_step {point_step}")
    rows = raw.reshape(height * width, point_step)
    out = {}
    for name in names:
        offset, datatype = fields[name]
        if datatype != FLOAT64_DATATYPE or offset + 8 > point_step:
            raise RecordError(f"state record field {name!r} is not a float64 inside the point")
        out[name] = rows[:, offset:offset + 8].copy().view("<f8").reshape(height, width)
    return out


def _fields(msg) -> tuple[list[str], list[int], list[int]]:
    return [f.name for f in msg.fields], [f.offset for f in msg.fields], [f.datatype for f in msg.fields]


def decode_record(msg, names: Sequence[str] = STATE_COLUMNS) -> dict[str, np.ndarray]:
    """Columns `names`, each (width,), of a one-sample PointCloud2-shaped record: an
    rclpy message or one decoded from a bag (anything with fields, height, width,
    point_step, data, is_bigendian)."""
    if getattr(msg, "height", 1) != 1:
        raise RecordError(f"record holds {msg.height} samples where one is expected")
    cols = unpack_rows(*_fields(msg), msg.width, msg.point_step, msg.data, msg.is_bigendian, names)
    return {name: col[0] for name, col in cols.items()}


def decode_samples(msg, names: Sequence[str] = STATE_COLUMNS, optional: Sequence[str] = (TIME_OFFSET,)
                   ) -> tuple[dict[str, np.ndarray], dict[str, np.ndarray]]:
    """A record of one or more samples: (its per-sample columns `optional`, each
    (height,), 0 where the record lacks one; its columns `names`, each (height, width))."""
    height = int(msg.height)
    present = [name for name in optional if name in {f.name for f in msg.fields}]
    cols = unpack_rows(*_fields(msg), msg.width, msg.point_step, msg.data, msg.is_bigendian,
                       [*names, *present], height)
    per_sample = {name: (cols.pop(name)[:, 0] if name in present else np.zeros(height)) for name in optional}
    return per_sample, cols


def stamp_seconds(stamp) -> float:
    """A builtin_interfaces/Time (sec, nanosec) in seconds."""
    return stamp.sec + stamp.nanosec * 1e-9
