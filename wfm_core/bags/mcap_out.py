"""An MCAP file written record by record: the encoder BagWriter uses.

The `mcap` library's writer makes a dataclass, a record builder and several stream
writes of every message; a replay's recorder writes three JointState messages a
sample, half a million for the main job, and fell behind the muscle node. This encoder
appends each message record to the open chunk with one struct call (the two, per
message: docs/performance.md, "Replay through ROS") and otherwise writes what
the library's writer writes, in the same order: the magic and a header; schemas and
channels into the open chunk; a metadata record outside chunks; chunks (zstd or plain,
CRC of the uncompressed records), each followed by its message indexes; then a data-end record with the data
section's CRC, the summary (schemas, channels, statistics, chunk and metadata indexes),
the summary offsets, the footer with the summary's CRC, and the magic again. What it
writes is read back by the `mcap` library, rosbags and wfm_core.bags.scan alike
(tests/core/bags/test_bags.py).

Format: https://mcap.dev/spec
"""

from __future__ import annotations

import struct
import zlib
from collections import defaultdict
from collections.abc import Callable
from typing import BinaryIO

MAGIC = b"\x89MCAP0\r\n"
OP_HEADER, OP_FOOTER, OP_SCHEMA, OP_CHANNEL, OP_MESSAGE = 0x01, 0x02, 0x03, 0x04, 0x05
OP_CHUNK, OP_MESSAGE_INDEX, OP_CHUNK_INDEX = 0x06, 0x07, 0x08
OP_STATISTICS, OP_METADATA, OP_METADATA_INDEX, OP_SUMMARY_OFFSET, OP_DATA_END = 0x0B, 0x0C, 0x0D, 0x0E, 0x0F

# A message record's content before its data: channel id, sequence, log and publish
# time [ns] (wfm_core.bags.scan reads it with the same struct); and the record up to its
# data, opcode and record length first.
MESSAGE_FIELDS = struct.Struct("<HIQQ")
MESSAGE_HEAD = struct.Struct("<BQ" + MESSAGE_FIELDS.format[1:])
MESSAGE_FIXED = MESSAGE_FIELDS.size
U32 = 0xFFFFFFFF


def _string(text: str) -> bytes:
    data = text.encode("utf-8")
    return struct.pack("<I", len(data)) + data


def _string_map(values: dict[str, str]) -> bytes:
    body = b"".join(_string(k) + _string(v) for k, v in values.items())
    return struct.pack("<I", len(body)) + body


def _record(opcode: int, content: bytes) -> bytes:
    return struct.pack("<BQ", opcode, len(content)) + content


class McapOut:
    """Append-only MCAP writer over a binary file: `register_schema`,
    `register_channel`, `add_metadata`, `add_message`, `flush`, `finish`."""

    def __init__(self, stream: BinaryIO, *, profile: str, library: str, compress: bool, chunk_bytes: int):
        self._compress: Callable[[bytes], bytes] | None = None
        if compress:
            import zstandard

            self._compress = zstandard.ZstdCompressor().compress
        self._stream, self._chunk_bytes = stream, chunk_bytes
        self._position, self._crc = 0, 0
        self._schemas: list[bytes] = []  # records, for the summary
        self._channels: list[bytes] = []
        self._chunk_indexes: list[bytes] = []
        self._metadata_indexes: list[bytes] = []
        self._counts: dict[int, int] = defaultdict(int)  # messages per channel
        self._start: int | None = None  # the file's first and last log time [ns]
        self._end, self._chunks, self._metadata = 0, 0, 0
        self._open_chunk()
        self._emit(MAGIC + _record(OP_HEADER, _string(profile) + _string(library)))

    # ---- the data section ----------------------------------------------------------
    def _emit(self, data: bytes) -> None:
        self._stream.write(data)
        self._position += len(data)
        self._crc = zlib.crc32(data, self._crc)

    def _open_chunk(self) -> None:
        self._records = bytearray()
        self._index: dict[int, list[int]] = defaultdict(list)  # channel -> [log time, offset, ...]
        self._chunk_start: int | None = None  # the open chunk's first and last log time [ns]
        self._chunk_end, self._chunk_messages = 0, 0

    def register_schema(self, name: str, encoding: str, data: bytes) -> int:
        schema_id = len(self._schemas) + 1
        record = _record(OP_SCHEMA, struct.pack("<H", schema_id) + _string(name) + _string(encoding)
                         + struct.pack("<I", len(data)) + data)
        self._schemas.append(record)
        self._records += record  # in the chunk, as the library does: a chunk read alone has it
        return schema_id

    def register_channel(self, topic: str, message_encoding: str, schema_id: int, metadata: dict[str, str]) -> int:
        channel_id = len(self._channels) + 1
        record = _record(OP_CHANNEL, struct.pack("<HH", channel_id, schema_id) + _string(topic)
                         + _string(message_encoding) + _string_map(metadata))
        self._channels.append(record)
        self._records += record
        return channel_id

    def add_metadata(self, name: str, values: dict[str, str]) -> None:
        """A metadata record outside chunks, where it is written (first, in a bag)."""
        offset = self._position
        record = _record(OP_METADATA, _string(name) + _string_map(values))
        self._emit(record)
        self._metadata += 1
        self._metadata_indexes.append(_record(OP_METADATA_INDEX, struct.pack("<QQ", offset, len(record))
                                              + _string(name)))

    def add_message(self, channel_id: int, log_time: int, data: bytes, publish_time: int, sequence: int) -> None:
        # Packed first: a value out of range (struct.error) leaves the chunk as it was.
        head = MESSAGE_HEAD.pack(OP_MESSAGE, MESSAGE_FIXED + len(data), channel_id, sequence & U32, log_time,
                                 publish_time)
        records = self._records
        self._index[channel_id] += (log_time, len(records))
        records += head
        records += data
        self._counts[channel_id] += 1
        self._chunk_messages += 1
        if self._chunk_start is None or log_time < self._chunk_start:
            self._chunk_start = log_time
        if log_time > self._chunk_end:
            self._chunk_end = log_time
        if len(records) > self._chunk_bytes:
            self._finish_chunk()

    def _finish_chunk(self) -> None:
        """The open chunk written, then its message indexes; none without messages."""
        if not self._chunk_messages:
            return
        data = bytes(self._records)
        compression, body = ("zstd", self._compress(data)) if self._compress is not None else ("", data)
        start, end = self._chunk_start or 0, self._chunk_end  # set: the chunk has a message
        chunk = _record(OP_CHUNK, struct.pack("<QQQI", start, end, len(data), zlib.crc32(data))
                        + _string(compression) + struct.pack("<Q", len(body)) + body)
        chunk_offset = self._position
        self._emit(chunk)
        index_offsets, indexes = {}, bytearray()
        for channel_id, entries in self._index.items():
            index_offsets[channel_id] = self._position + len(indexes)
            pairs = struct.pack(f"<{len(entries)}Q", *entries)
            indexes += _record(OP_MESSAGE_INDEX, struct.pack("<HI", channel_id, len(pairs)) + pairs)
        self._emit(bytes(indexes))
        offsets = b"".join(struct.pack("<HQ", k, v) for k, v in index_offsets.items())
        self._chunk_indexes.append(_record(OP_CHUNK_INDEX, struct.pack("<QQQQ", start, end, chunk_offset, len(chunk))
                                           + struct.pack("<I", len(offsets)) + offsets
                                           + struct.pack("<Q", len(indexes)) + _string(compression)
                                           + struct.pack("<QQ", len(body), len(data))))
        self._chunks += 1
        self._start = start if self._start is None else min(self._start, start)
        self._end = max(self._end, end)
        self._open_chunk()

    def flush(self) -> None:
        """Every message so far in the file as complete chunks."""
        self._finish_chunk()
        self._stream.flush()

    # ---- the summary -----------------------------------------------------------------
    def finish(self) -> None:
        """The last chunk, the data end, the summary, the footer and the magic."""
        self._finish_chunk()
        self._emit(_record(OP_DATA_END, struct.pack("<I", self._crc)))
        summary_start = self._position
        summary, offsets = bytearray(), bytearray()
        counts = b"".join(struct.pack("<HQ", k, v) for k, v in sorted(self._counts.items()))
        statistics = _record(OP_STATISTICS, struct.pack("<QHIIII", sum(self._counts.values()), len(self._schemas),
                                                        len(self._channels), 0, self._metadata, self._chunks)
                             + struct.pack("<QQ", self._start or 0, self._end)
                             + struct.pack("<I", len(counts)) + counts)
        for opcode, group in ((OP_SCHEMA, self._schemas), (OP_CHANNEL, self._channels),
                              (OP_STATISTICS, [statistics]), (OP_CHUNK_INDEX, self._chunk_indexes),
                              (OP_METADATA_INDEX, self._metadata_indexes)):
            if not group:
                continue
            group_start = summary_start + len(summary)
            for record in group:
                summary += record
            offsets += _record(OP_SUMMARY_OFFSET, struct.pack("<BQQ", opcode, group_start,
                                                              summary_start + len(summary) - group_start))
        summary_offset_start = summary_start + len(summary)
        summary += offsets
        footer_fields = struct.pack("<QQ", summary_start, summary_offset_start)
        crc = zlib.crc32(struct.pack("<BQ", OP_FOOTER, 20) + footer_fields, zlib.crc32(summary))
        self._stream.write(bytes(summary) + _record(OP_FOOTER, footer_fields + struct.pack("<I", crc)) + MAGIC)
