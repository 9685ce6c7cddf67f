"""Writing a bag: messages arrive already CDR-serialised (a recorder subscribes raw) and
are appended to MCAP chunks (ros2 profile, `cdr` messages, `ros2msg` schemas, zstd).

    with BagWriter("bags/NAME", custom_data={"wfm.model": "wfm-exp"}) as bag:
        bag.add_topic(TopicInfo("/states", "sensor_msgs/msg/PointCloud2", msgdef, qos))
        bag.write("/states", data, log_time_ns)

`flush()` puts every message so far on disk as complete chunks (a recorder calls it
twice a second); leaving the `with` block (or `close()`) writes the MCAP summary, then
`metadata.yaml`. A bag whose writer never closed has no metadata and no summary;
wfm_core.bags.recover makes it whole again.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from mcap.well_known import MessageEncoding, Profile, SchemaEncoding

from wfm_core.bags.layout import CUSTOM_DATA_RECORD, METADATA_FILE, BagError, mcap_path, write_metadata
from wfm_core.bags.mcap_out import McapOut
from wfm_core.safe_io import dump_yaml

# Chunks of at most 32 KiB of records. A zstd chunk is one compressed block: cut short
# (a full disk, a kill inside a write) or damaged (a bit flipped on disk), it is lost
# whole, and the file's next chunks with it when it is cut. At 32 KiB that is a sixth of
# a second of a replay's recording (docs/reliability.md, "Bags"); compression barely
# suffers (the records repeat their field layout within each chunk).
CHUNK_BYTES = 32 * 1024


@dataclass
class TopicInfo:
    name: str
    type: str  # e.g. std_msgs/msg/Float64
    msgdef: str  # ros2msg schema text, dependencies appended
    qos_profiles: list[dict[str, Any]]  # rosbag2 v9 offered_qos_profiles
    type_hash: str = ""  # RIHS01_... when known
    count: int = 0


class BagWriter:
    """Append serialised messages to a new bag folder (refuses to overwrite one).
    `mcap_file`: write the .mcap under another name in the folder (a recovery writes a
    temporary file first); `custom_data`: provenance for metadata.yaml; `chunk_bytes`
    and `compress`: the chunks' size and zstd (tests use small, plain chunks)."""

    def __init__(self, bag_dir: str | Path, *, custom_data: dict[str, str] | None = None,
                 mcap_file: str | Path | None = None, library: str = "wfm_core.bags",
                 chunk_bytes: int = CHUNK_BYTES, compress: bool = True):
        self.path = Path(bag_dir)
        self.file_path = Path(mcap_file) if mcap_file is not None else mcap_path(self.path)
        if mcap_file is None and self.path.exists() and any(self.path.iterdir()):
            raise BagError(f"{self.path}: exists and is not empty; refusing to overwrite a bag")
        self.path.mkdir(parents=True, exist_ok=True)
        self._file = open(self.file_path, "xb")  # noqa: SIM115 - closed in close(); never over a file
        self._writer = McapOut(self._file, profile=Profile.ROS2, library=library, compress=compress,
                               chunk_bytes=chunk_bytes)
        self.custom_data = {str(k): str(v) for k, v in (custom_data or {}).items()}
        # First in the file, so that a recovery finds it.
        self._writer.add_metadata(CUSTOM_DATA_RECORD, self.custom_data)
        self.topics: dict[str, TopicInfo] = {}
        self._channels: dict[str, int] = {}
        self._schemas: dict[str, int] = {}
        self._start: int | None = None
        self._end = 0
        self._closed = False

    def __enter__(self) -> BagWriter:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def add_topic(self, info: TopicInfo) -> None:
        if info.name in self.topics:
            return
        if info.type not in self._schemas:
            self._schemas[info.type] = self._writer.register_schema(
                name=info.type, encoding=SchemaEncoding.ROS2, data=info.msgdef.encode())
        self._channels[info.name] = self._writer.register_channel(
            topic=info.name, message_encoding=MessageEncoding.CDR, schema_id=self._schemas[info.type],
            metadata={"offered_qos_profiles": dump_yaml(info.qos_profiles) or "",
                      "topic_type_hash": info.type_hash})
        self.topics[info.name] = info

    def write(self, topic: str, data: bytes, log_time_ns: int, publish_time_ns: int | None = None) -> None:
        info = self.topics[topic]
        self._writer.add_message(self._channels[topic], log_time_ns, data,
                                 log_time_ns if publish_time_ns is None else publish_time_ns, info.count + 1)
        info.count += 1  # counted once written (a time out of range raises before)
        self._start = log_time_ns if self._start is None else min(self._start, log_time_ns)
        self._end = max(self._end, log_time_ns)

    def write_many(self, topic: str, messages: list[bytes], log_times_ns: list[int]) -> None:
        """`write` of each message at its time, in order (a record's samples)."""
        if len(messages) != len(log_times_ns):
            raise ValueError(f"{len(messages)} messages but {len(log_times_ns)} times")
        if not messages:
            return
        info, channel, add = self.topics[topic], self._channels[topic], self._writer.add_message
        for data, t_ns in zip(messages, log_times_ns):
            add(channel, t_ns, data, t_ns, info.count + 1)
            info.count += 1
        low, high = min(log_times_ns), max(log_times_ns)
        self._start = low if self._start is None else min(self._start, low)
        self._end = max(self._end, high)

    def flush(self) -> None:
        """Everything written so far reaches the file as complete chunks (and the disk)."""
        self._writer.flush()
        self._file.flush()

    def finish_file(self) -> None:
        """The MCAP summary written and the file synced and closed; no metadata.yaml."""
        if self._closed:
            return
        self._closed = True
        try:
            self._writer.finish()
            self._file.flush()
            os.fsync(self._file.fileno())
        finally:
            self._file.close()

    def close(self) -> None:
        """finish_file, then metadata.yaml (the bag is whole)."""
        if self._closed and (self.path / METADATA_FILE).exists():
            return
        self.finish_file()
        write_metadata(self.path, list(self.topics.values()), self._start or 0, self._end, self.custom_data)

    def abandon(self) -> None:
        """Stop without writing more: the file keeps what was flushed (a full disk)."""
        if not self._closed:
            self._closed = True
            try:
                self._file.close()
            except OSError:
                pass
