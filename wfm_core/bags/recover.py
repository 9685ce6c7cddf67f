"""Making a bag whole after its recorder died (SIGKILL, a full disk): every complete
record before the cut, those inside a chunk cut short included, rewritten as a finished
MCAP with its metadata.yaml.

The original is never modified or replaced until its recovery is on disk and verified:
the recovered file is written beside it under a temporary name, fsynced, read back and
checked against what was recovered; only then is the original kept as
`<name>.mcap.truncated` (a hard link to the same bytes) and the recovered file renamed
over `<name>.mcap` (an atomic swap), and metadata.yaml written last. A failure at any
step (a full disk) leaves the original as it was. Running it again is idempotent: a bag
with metadata whose file reads whole is whole already (one with metadata but a damaged
file is said to be so, and left as it is), and a half-done recovery starts again from
the kept original.
"""

from __future__ import annotations

import mmap
import os
from dataclasses import dataclass
from pathlib import Path

from wfm_core.bags.layout import METADATA_FILE, BagError, bag_file, write_metadata
from wfm_core.bags.reader import BagScan, read_bag, recorded_custom_data
from wfm_core.bags.scan import scan
from wfm_core.bags.writer import BagWriter, TopicInfo
from wfm_core.safe_io import InputFileError, load_yaml_text

TRUNCATED_SUFFIX = ".truncated"
RECOVERING_SUFFIX = ".recovering"


@dataclass
class Recovery:
    messages: int  # messages in the recovered bag
    from_partial_chunk: int  # of them, from a chunk the file ends inside
    original: Path  # the original bytes, kept
    skipped: list[str]  # what could not be read (corrupt chunks), as text
    already_whole: bool = False


def _target(bag: Path) -> Path:
    """The .mcap the recovered bag will have: the folder's one .mcap, or the name a
    recovery kept its original under (a folder renamed after recording keeps its file's
    name)."""
    kept = sorted(bag.glob(f"*.mcap{TRUNCATED_SUFFIX}"))
    if len(kept) == 1:
        return kept[0].with_name(kept[0].name[:-len(TRUNCATED_SUFFIX)])
    mcaps = sorted(bag.glob("*.mcap"))
    if len(mcaps) != 1 or kept:
        raise BagError(f"{bag}: expected one .mcap to recover, found {len(mcaps)}")
    return mcaps[0]


def recover_bag(bag: str | Path) -> Recovery:
    bag = Path(bag)
    if not bag.is_dir():
        raise BagError(f"{bag}: not a bag folder")
    if (bag / METADATA_FILE).exists():
        target = bag_file(bag)  # the metadata's own checks: it must name a file that is there
        found = read_bag(bag, require_whole=True)  # not an MCAP file at all: an error saying so
        problems = [str(d) for d in found.damage]
        if found.scan.summary_problem and not found.scan.finished:
            problems.append(found.scan.summary_problem)
        if problems:
            raise BagError(f"{bag}: has its metadata, but its {target.name} is damaged ({'; '.join(problems)}); "
                           "nothing changed: `wfm bag-eval` and `wfm bag-info` read what is readable")
        kept = target.with_name(target.name + TRUNCATED_SUFFIX)
        return Recovery(0, 0, kept if kept.exists() else target, [], already_whole=True)
    target = _target(bag)
    kept = target.with_name(target.name + TRUNCATED_SUFFIX)
    source = kept if kept.is_file() else target
    found = read_bag(source)
    if not found.scan.messages:
        raise BagError(f"{source}: no complete message to recover; nothing changed")
    temp = target.with_name(target.name + RECOVERING_SUFFIX)
    temp.unlink(missing_ok=True)
    try:
        count, start, end, topics = _write(bag, temp, found)
        _verify(temp, count)
    except BaseException as exc:
        temp.unlink(missing_ok=True)
        if isinstance(exc, OSError):
            raise BagError(f"{bag}: cannot write the recovered bag ({exc.strerror}); the original "
                           f"{source.name} is untouched") from None
        raise
    if not kept.exists():
        os.link(source, kept)  # the original's bytes under a second name, before the swap
    os.replace(temp, target)
    _fsync_dir(bag)
    write_metadata(bag, topics, start, end, recorded_custom_data(found), mcap_name=target.name)
    return Recovery(count, found.scan.from_partial_chunk, kept, [str(d) for d in found.damage if "ends" not in
                                                                 d.reason])


def _write(bag: Path, temp: Path, found: BagScan) -> tuple[int, int, int, list[TopicInfo]]:
    result = found.scan
    writer = BagWriter(bag, mcap_file=temp, custom_data=recorded_custom_data(found),
                       library="wfm_core.bags, recovered")
    try:
        for channel in result.channels.values():
            schema = result.schemas.get(channel.schema_id)
            if schema is None:
                continue
            try:
                qos = load_yaml_text(channel.metadata.get("offered_qos_profiles", "[]"), channel.topic) or []
            except InputFileError:
                qos = []  # the profiles are provenance; unreadable ones are left out
            writer.add_topic(TopicInfo(channel.topic, schema.name, schema.data.decode(errors="replace"),
                                       qos if isinstance(qos, list) else [],
                                       channel.metadata.get("topic_type_hash", "")))
        count = 0
        for m in result.messages:
            of_message = result.channels.get(m.channel_id)
            if of_message is not None and of_message.topic in writer.topics:
                writer.write(of_message.topic, m.data, m.log_time, m.publish_time)
                count += 1
        writer.finish_file()
    except BaseException:
        writer.abandon()
        raise
    return count, writer._start or 0, writer._end, list(writer.topics.values())


def _verify(path: Path, expected: int) -> None:
    with open(path, "rb") as fh, mmap.mmap(fh.fileno(), 0, access=mmap.ACCESS_READ) as buf:
        check = scan(buf)
    if not check.finished or check.corrupt or check.cut_at is not None or len(check.messages) != expected:
        raise BagError(f"{path}: the recovered file does not read back whole; the original is untouched")


def _fsync_dir(folder: Path) -> None:
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
