"""An MCAP file read record by record, trusting nothing in it.

Every length is checked against the file before it is used, every chunk's CRC is
checked (a chunk whose stored CRC does not match its decompressed records is corrupt,
never read), and a file that ends in the middle of a record (a killed recorder, a full
disk) gives every complete record before the cut, the complete records inside a chunk
cut short included. The MCAP summary and indexes are not used to read messages: they
come after the data and a bit flipped there must not change what is read. What could
not be read is listed (`Corruption`: where, why, which channels, which times).

Format: https://mcap.dev/spec (a magic, records of opcode u8 + length u64 + content,
chunks of compressed records, a footer and the magic again).
"""

from __future__ import annotations

import struct
import zlib
from dataclasses import dataclass, field
from io import BytesIO

from mcap.records import Channel, Message, Metadata, Opcode, ReadDataStream, Schema

from wfm_core.bags.mcap_out import MAGIC, MESSAGE_FIELDS

RECORD_HEADER = 9  # opcode u8 + content length u64
# Chunk content before its records: start, end, uncompressed size (u64 each), CRC (u32).
CHUNK_FIXED = 28
KNOWN_OPCODES = frozenset(int(op) for op in Opcode)
# Records that belong after the data section, never in it: met there, they are a damaged
# record type (one bit flipped in a message index's opcode can make any of them).
SUMMARY_OPCODES = frozenset(int(op) for op in (Opcode.FOOTER, Opcode.CHUNK_INDEX, Opcode.ATTACHMENT_INDEX,
                                                  Opcode.STATISTICS, Opcode.METADATA_INDEX, Opcode.SUMMARY_OFFSET))
DATA_END_LENGTH = 4  # its content: the data section's CRC (u32)


@dataclass
class Corruption:
    """What could not be read: at byte `offset`, for `reason`; the channels and log
    times [ns] it held where the file says (a corrupt chunk's header and indexes)."""

    offset: int
    reason: str
    channel_ids: set[int] = field(default_factory=set)
    start_ns: int | None = None
    end_ns: int | None = None
    lost: bool = True  # False: a damaged record that held no message (an index), nothing lost


@dataclass
class Scan:
    schemas: dict[int, Schema] = field(default_factory=dict)
    channels: dict[int, Channel] = field(default_factory=dict)
    messages: list[Message] = field(default_factory=list)  # every complete message, in file order
    metadata: dict[str, dict[str, str]] = field(default_factory=dict)  # MCAP metadata records by name
    corrupt: list[Corruption] = field(default_factory=list)
    cut_at: int | None = None  # offset of the record the file ends inside (truncated), if any
    finished: bool = False  # the data section ends (DataEnd) and a footer and the magic follow
    from_partial_chunk: int = 0  # messages recovered from a chunk the file ends inside
    summary_problem: str | None = None  # the summary after the data could not be trusted (not used)


class _Unreadable(ValueError):
    pass


def _u64(buf, at: int) -> int:
    return struct.unpack_from("<Q", buf, at)[0]




def _message(data: bytes, start: int, end: int) -> Message:
    """The Message record whose content is data[start:end], at least MESSAGE_FIELDS long:
    what `Message.read` gives, without its stream (a bag holds ~10^5 of them)."""
    channel_id, sequence, log_time, publish_time = MESSAGE_FIELDS.unpack_from(data, start)
    return Message(channel_id=channel_id, sequence=sequence, log_time=log_time, publish_time=publish_time,
                   data=data[start + MESSAGE_FIELDS.size:end])


def _parse(opcode: int, content: bytes):
    """A Schema, Channel, Message or Metadata record from its content bytes."""
    stream = ReadDataStream(BytesIO(content))
    try:
        if opcode == Opcode.MESSAGE:
            record = Message.read(stream, len(content))
        elif opcode == Opcode.SCHEMA:
            record = Schema.read(stream)
        elif opcode == Opcode.CHANNEL:
            record = Channel.read(stream)
        else:
            record = Metadata.read(stream)
    except Exception as exc:  # noqa: BLE001 - any failure to parse is "unreadable"
        raise _Unreadable(f"unreadable record ({exc.__class__.__name__})") from None
    if stream.count != len(content):
        raise _Unreadable("record length disagrees with its content")
    return record


def _keep(scan: Scan, opcode: int, record) -> None:
    if opcode == Opcode.SCHEMA:
        scan.schemas[record.id] = record
    elif opcode == Opcode.CHANNEL:
        scan.channels[record.id] = record
    elif opcode == Opcode.MESSAGE:
        scan.messages.append(record)
    elif opcode == Opcode.METADATA:
        scan.metadata[record.name] = dict(record.metadata)


def _inner_records(data: bytes, partial: bool) -> list[tuple[int, object]]:
    """The records inside a chunk's decompressed bytes. A complete chunk must parse
    whole; a partial one gives its complete records and stops at the first that is not."""
    records: list[tuple[int, object]] = []
    pos = 0
    while pos < len(data):
        if len(data) - pos < RECORD_HEADER:
            if partial:
                break
            raise _Unreadable("chunk ends inside a record header")
        opcode, length = data[pos], _u64(data, pos + 1)
        end = pos + RECORD_HEADER + length
        if end > len(data):
            if partial:
                break
            raise _Unreadable("a record inside the chunk runs past its end")
        if opcode == Opcode.MESSAGE and length >= MESSAGE_FIELDS.size:
            records.append((opcode, _message(data, pos + RECORD_HEADER, end)))
        elif opcode in (Opcode.SCHEMA, Opcode.CHANNEL, Opcode.MESSAGE):
            try:
                records.append((opcode, _parse(opcode, bytes(data[pos + RECORD_HEADER:end]))))
            except _Unreadable:
                if partial:
                    break
                raise
        elif opcode not in KNOWN_OPCODES:
            if partial:
                break
            raise _Unreadable(f"unknown record type {opcode:#04x} inside the chunk")
        pos = end
    return records


def _decompress(compression: str, data: bytes, size: int | None) -> bytes:
    """The chunk's records; `size` None for a chunk the file ends inside (decompress
    what is there)."""
    if compression == "":
        return data
    if compression == "zstd":
        import zstandard

        if size is None:
            return zstandard.ZstdDecompressor().decompressobj().decompress(data)
        return zstandard.ZstdDecompressor().decompress(data, max_output_size=size)
    if compression == "lz4":
        import lz4.frame

        if size is None:
            return lz4.frame.LZ4FrameDecompressor().decompress(data)
        return lz4.frame.decompress(data)
    raise _Unreadable(f"unknown compression {compression!r}")


def _chunk(content, partial: bool) -> tuple[list[tuple[int, object]], int, int]:
    """(records, start time, end time [ns]) of a chunk's content."""
    if len(content) < CHUNK_FIXED + 4:
        raise _Unreadable("chunk too short for its header")
    start_ns, end_ns, size = struct.unpack_from("<QQQ", content, 0)
    crc = struct.unpack_from("<I", content, 24)[0]
    name_length = struct.unpack_from("<I", content, CHUNK_FIXED)[0]
    at = CHUNK_FIXED + 4 + name_length
    if at + 8 > len(content):
        raise _Unreadable("chunk too short for its header")
    compression = bytes(content[CHUNK_FIXED + 4:at]).decode("utf-8", errors="replace")
    records_length = _u64(content, at)
    records = bytes(content[at + 8:])
    if not partial and len(records) != records_length:
        raise _Unreadable("chunk header disagrees with its length")
    try:
        data = _decompress(compression, records, None if partial else size)
    except _Unreadable:
        raise
    except Exception as exc:  # noqa: BLE001 - zstd/lz4 report corrupt input in their own ways
        raise _Unreadable(f"chunk does not decompress ({exc.__class__.__name__})") from None
    if not partial:
        if len(data) != size:
            raise _Unreadable("chunk decompresses to another size than it states")
        if crc != 0 and zlib.crc32(data) != crc:
            raise _Unreadable("chunk CRC mismatch")
    return _inner_records(data, partial), start_ns, end_ns


def scan(buf) -> Scan:
    """Read an MCAP file's bytes (bytes or an mmap). Raises ValueError if it is not an
    MCAP file at all; everything else is reported in the result."""
    size = len(buf)
    if size < len(MAGIC) or bytes(buf[:len(MAGIC)]) != MAGIC:
        raise ValueError("not an MCAP file (no MCAP magic at its start)")
    result, pos = Scan(), len(MAGIC)
    last_corrupt: Corruption | None = None
    while pos < size:
        if size - pos < RECORD_HEADER:
            result.cut_at = pos
            break
        opcode, length = buf[pos], _u64(buf, pos + 1)
        end = pos + RECORD_HEADER + length
        if opcode not in KNOWN_OPCODES:
            result.corrupt.append(Corruption(pos, f"unknown record type {opcode:#04x}: the rest of the file "
                                                  "cannot be read"))
            break
        if end > size:
            result.cut_at = pos
            if opcode == Opcode.CHUNK:
                try:
                    records, _, _ = _chunk(buf[pos + RECORD_HEADER:size], partial=True)
                except _Unreadable:
                    records = []
                for inner_opcode, record in records:
                    _keep(result, inner_opcode, record)
                result.from_partial_chunk = sum(op == Opcode.MESSAGE for op, _ in records)
            break
        content = buf[pos + RECORD_HEADER:end]
        if opcode == Opcode.CHUNK:
            last_corrupt = None
            try:
                records, _, _ = _chunk(content, partial=False)
                for inner_opcode, record in records:
                    _keep(result, inner_opcode, record)
            except _Unreadable as exc:
                start_ns = end_ns = None
                if len(content) >= 16:
                    start_ns, end_ns = struct.unpack_from("<QQ", content, 0)
                last_corrupt = Corruption(pos, str(exc), set(), start_ns, end_ns)
                result.corrupt.append(last_corrupt)
        elif opcode == Opcode.MESSAGE_INDEX:
            if last_corrupt is not None and length >= 2:  # the corrupt chunk's channels
                last_corrupt.channel_ids.add(struct.unpack_from("<H", content, 0)[0])
        elif opcode in (Opcode.SCHEMA, Opcode.CHANNEL, Opcode.MESSAGE, Opcode.METADATA):
            last_corrupt = None
            try:
                _keep(result, opcode, _parse(opcode, bytes(content)))
            except _Unreadable as exc:
                result.corrupt.append(Corruption(pos, str(exc)))
        elif opcode == Opcode.DATA_END and length == DATA_END_LENGTH:
            _check_summary(buf, end, result)
            break
        elif opcode == Opcode.DATA_END or opcode in SUMMARY_OPCODES:
            # Not a record that belongs here: its type was damaged. Its length is intact,
            # so the scan goes on past it; what it was is told from its content.
            result.corrupt.append(_damaged_type(result, pos, opcode, content))
        pos = end
    return result


def _is_message_index(content) -> bool:
    """Whether content is laid out as a message index: channel id u16, then an array
    (byte length u32) of (log time u64, offset u64) pairs that fills the rest."""
    if len(content) < 6:
        return False
    array_bytes = struct.unpack_from("<I", content, 2)[0]
    return array_bytes == len(content) - 6 and array_bytes % 16 == 0


def _damaged_type(result: Scan, pos: int, opcode: int, content) -> Corruption:
    """A record whose type was damaged into one that does not belong in the data section:
    a chunk is still read (its CRC says whether it is whole), a message index held no
    message; anything else may have held data, and is damage of unknown extent."""
    what = f"a record of type {opcode:#04x} in the data section (a damaged record type)"
    try:
        records, start_ns, end_ns = _chunk(content, partial=False)
    except _Unreadable:
        pass
    else:
        for inner_opcode, record in records:
            _keep(result, inner_opcode, record)
        return Corruption(pos, f"{what}: a whole chunk, read", lost=False)
    if _is_message_index(content):
        return Corruption(pos, f"{what}: a message index, no message lost", lost=False)
    return Corruption(pos, f"{what}: what it held is lost")


def _check_summary(buf, pos: int, result: Scan) -> None:
    """After the data: is there a footer and the closing magic? (The summary itself is
    not needed; it is only checked, so that bag-info can say when it is damaged.)"""
    size = len(buf)
    footer_at = size - len(MAGIC) - RECORD_HEADER - 20
    if footer_at < pos or bytes(buf[size - len(MAGIC):]) != MAGIC or buf[footer_at] != Opcode.FOOTER:
        result.summary_problem = "no footer after the data (the writer did not finish)"
        return
    result.finished = True
    summary_start, _offsets, summary_crc = struct.unpack_from("<QQI", buf, footer_at + RECORD_HEADER)
    if not summary_start:
        return
    if not (pos <= summary_start < footer_at) or (
            summary_crc and zlib.crc32(bytes(buf[summary_start:footer_at + RECORD_HEADER + 16])) != summary_crc):
        result.summary_problem = "summary CRC mismatch (summary not used)"
        return
    # The summary repeats every schema and channel: where the data section lost one (a
    # corrupt chunk held its definition), the messages in intact chunks still decode.
    at = summary_start
    while at + RECORD_HEADER <= footer_at:
        opcode, length = buf[at], _u64(buf, at + 1)
        end = at + RECORD_HEADER + length
        if end > footer_at:
            break
        if opcode in (Opcode.SCHEMA, Opcode.CHANNEL):
            try:
                record = _parse(opcode, bytes(buf[at + RECORD_HEADER:end]))
            except _Unreadable:
                break
            table = result.schemas if opcode == Opcode.SCHEMA else result.channels
            table.setdefault(record.id, record)
        at = end
