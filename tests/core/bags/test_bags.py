"""Bags without ROS: the writer's round trip, recovery from a cut at every byte, a
recovery that can never destroy its source, and corruption that is named, never read
as data."""

from __future__ import annotations

import json
import os
import random
import shutil
import struct
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.helpers import HL_FILES, ROOT
from wfm_core import bags
from wfm_core.bags.layout import METADATA_FILE
from wfm_core.bags.scan import scan

pytest.importorskip("rosbags")
from rosbags.typesys import Stores, get_typestore  # noqa: E402

TYPESTORE = get_typestore(Stores.ROS2_JAZZY)
STRING = "std_msgs/msg/String"
EXAMPLE = ROOT / "bags" / "example_hl2002_7A50"


def _topic(name: str, type_name: str = STRING) -> bags.TopicInfo:
    msgdef, _ = TYPESTORE.generate_msgdef(type_name, ros_version=2)
    infinite = {"sec": 2147483647, "nsec": 4294967295}
    qos = {"history": "keep_all", "depth": 0, "reliability": "reliable", "durability": "volatile",
           "deadline": infinite, "lifespan": infinite, "liveliness": "automatic",
           "liveliness_lease_duration": infinite, "avoid_ros_namespace_conventions": False}
    return bags.TopicInfo(name, type_name, msgdef, [qos])


def _text(i: int) -> bytes:
    return bytes(TYPESTORE.serialize_cdr(TYPESTORE.types[STRING](data=f"message {i:03d}"), STRING))


def write_small_bag(folder: Path, n: int = 40, *, compress: bool, flush_every: int = 7) -> list[tuple[str, str]]:
    """A bag of n String messages on two topics, flushed every few messages (so it has
    several chunks); returns (topic, text) in order."""
    written = []
    with bags.BagWriter(folder, custom_data={"wfm.model": "test"}, chunk_bytes=256, compress=compress) as writer:
        writer.add_topic(_topic("/a"))
        writer.add_topic(_topic("/b"))
        for i in range(n):
            topic = "/a" if i % 3 else "/b"
            writer.write(topic, _text(i), 1_000_000_000 + i * 1_000_000)
            written.append((topic, f"message {i:03d}"))
            if i % flush_every == flush_every - 1:
                writer.flush()
    return written


def _contents(bag: Path) -> list[tuple[str, str]]:
    return [(topic, msg.data) for topic, _t, msg in bags.read_messages(bag)]


def test_the_writer_round_trips_in_memory_and_through_two_other_readers(tmp_path):
    from mcap.reader import make_reader
    from rosbags.highlevel import AnyReader

    bag = tmp_path / "small"
    written = write_small_bag(bag, compress=True)
    assert _contents(bag) == written
    with open(bags.bag_file(bag), "rb") as fh:
        by_mcap = [m.data for _s, _c, m in make_reader(fh, validate_crcs=True).iter_messages()]
    with AnyReader([bag]) as reader:
        by_rosbags = [reader.deserialize(raw, c.msgtype).data for c, _t, raw in reader.messages()]
    assert [TYPESTORE.deserialize_cdr(d, STRING).data for d in by_mcap] == [text for _, text in written]
    assert by_rosbags == [text for _, text in written]
    assert bags.custom_data(bag) == {"wfm.model": "test"}
    found = scan(bags.bag_file(bag).read_bytes())
    assert found.finished and not found.corrupt and found.summary_problem is None


def test_messages_written_many_at_a_time_make_the_same_file(tmp_path):
    """`write_many` (a record's samples) gives the bytes `write` gives message by
    message; the summary the mcap library reads says what was written."""
    from mcap.reader import make_reader

    times = [1_000_000_000 + i * 1_000_000 for i in range(300)]
    messages = [_text(i) for i in range(300)]
    files = []
    for name, many in (("one", False), ("many", True)):
        with bags.BagWriter(tmp_path / name, chunk_bytes=1024) as writer:
            writer.add_topic(_topic("/a"))
            if many:
                writer.write_many("/a", messages[:150], times[:150])
                writer.write_many("/a", messages[150:], times[150:])
            else:
                for data, t_ns in zip(messages, times):
                    writer.write("/a", data, t_ns)
            with pytest.raises(ValueError, match="2 messages but 1 times"):
                writer.write_many("/a", messages[:2], times[:1])
        files.append(bags.bag_file(tmp_path / name).read_bytes())
    assert files[0] == files[1]
    with open(bags.bag_file(tmp_path / "many"), "rb") as fh:
        summary = make_reader(fh).get_summary()
    assert summary.statistics.message_count == 300 and len(summary.chunk_indexes) > 5
    assert (summary.statistics.message_start_time, summary.statistics.message_end_time) == (times[0], times[-1])


def test_the_scan_reads_every_message_field_as_the_mcap_library_does():
    """The scan parses message records itself (no stream per record): channel, sequence,
    both times and the data of every message of the example bag are what mcap's own
    reader gives, CRCs checked."""
    from mcap.reader import make_reader

    with open(bags.bag_file(EXAMPLE), "rb") as fh:
        by_mcap = [(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data)
                   for _s, _c, m in make_reader(fh, validate_crcs=True).iter_messages(log_time_order=False)]
    found = scan(bags.bag_file(EXAMPLE).read_bytes())
    assert found.finished and not found.corrupt and len(by_mcap) > 10_000
    assert [(m.channel_id, m.sequence, m.log_time, m.publish_time, m.data) for m in found.messages] == by_mcap


@pytest.mark.parametrize("compress", [False, True], ids=["plain", "zstd"])
def test_a_cut_at_every_byte_keeps_every_complete_message_before_it(tmp_path, compress):
    """The scan of the file cut at every offset: what comes back is the messages in
    order up to some point, never fewer as the cut moves on; uncompressed, exactly those
    whose record ends before the cut."""
    bag = tmp_path / "small"
    written = write_small_bag(bag, compress=compress)
    data = bags.bag_file(bag).read_bytes()
    whole = scan(data)
    texts = [TYPESTORE.deserialize_cdr(m.data, STRING).data for m in whole.messages]
    assert texts == [text for _, text in written]
    ends = [data.find(m.data) + len(m.data) for m in whole.messages]  # plain chunks hold the bytes as written
    previous = 0
    for cut in range(len(data) + 1):
        try:
            found = scan(data[:cut])
        except ValueError:
            assert cut < 8  # not even the magic
            continue
        got = [TYPESTORE.deserialize_cdr(m.data, STRING).data for m in found.messages]
        assert got == texts[:len(got)], cut
        assert len(got) >= previous, cut
        previous = len(got)
        assert not found.corrupt, (cut, found.corrupt)
        if not compress:
            assert len(got) == sum(end <= cut for end in ends), cut
    assert previous == len(written)


def _truncate_to(source: Path, cut: int, target: Path) -> Path:
    target.mkdir()
    mcap = target / f"{target.name}_0.mcap"
    mcap.write_bytes(bags.bag_file(source).read_bytes()[:cut])
    return target


def test_recover_at_cuts_throughout_a_small_bag_and_again(tmp_path):
    source = tmp_path / "small"
    written = write_small_bag(source, compress=True)
    size = bags.bag_file(source).stat().st_size
    for cut in sorted({*range(64, size, 53), size - 1}):
        bag = _truncate_to(source, cut, tmp_path / f"cut{cut}")
        original = bags.mcap_path(bag).read_bytes()
        try:
            result = bags.recover_bag(bag)
        except bags.BagError as exc:
            assert "no complete message" in str(exc)
            assert bags.mcap_path(bag).read_bytes() == original and not (bag / METADATA_FILE).exists()
            continue
        assert _contents(bag) == written[:result.messages]
        assert result.original.read_bytes() == original  # the original kept, untouched
        again = bags.recover_bag(bag)  # idempotent
        assert again.already_whole and _contents(bag) == written[:result.messages]
        assert result.original.read_bytes() == original


def test_a_recovery_that_cannot_write_leaves_its_source_and_succeeds_later(tmp_path):
    """The disk fills while the recovery writes (here: a file-size limit in the
    recovering process): it fails, naming the cause, with the original untouched and no
    metadata; run again with room, it recovers everything; and a third time, nothing."""
    source = tmp_path / "small"
    written = write_small_bag(source, n=200, compress=True)
    bag = _truncate_to(source, bags.bag_file(source).stat().st_size - 50, tmp_path / "killed")
    original = bags.mcap_path(bag).read_bytes()
    limited = (f"import resource, signal, sys; signal.signal(signal.SIGXFSZ, signal.SIG_IGN); "
               f"resource.setrlimit(resource.RLIMIT_FSIZE, ({len(original) // 3}, {len(original) // 3})); "
               f"from wfm_core.cli import main; sys.exit(main(['bag-recover', {str(bag)!r}]))")
    result = subprocess.run([sys.executable, "-c", limited], capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 2 and "untouched" in result.stderr and result.stderr.count("\n") == 1
    assert sorted(p.name for p in bag.iterdir()) == [bags.mcap_path(bag).name]
    assert bags.mcap_path(bag).read_bytes() == original
    recovered = bags.recover_bag(bag)
    assert recovered.messages > 150 and _contents(bag) == written[:recovered.messages]
    assert bags.recover_bag(bag).already_whole


def test_a_half_done_recovery_starts_again_from_the_kept_original(tmp_path):
    """A crash after the original was kept and before the swap: the kept original is
    the source, the stale temporary file is replaced."""
    source = tmp_path / "small"
    written = write_small_bag(source, compress=True)
    bag = _truncate_to(source, bags.bag_file(source).stat().st_size - 30, tmp_path / "half")
    mcap = bags.mcap_path(bag)
    os.link(mcap, mcap.with_name(mcap.name + ".truncated"))
    mcap.with_name(mcap.name + ".recovering").write_bytes(b"half a file")
    mcap.unlink()  # the swap began: the folder's .mcap is something else now
    mcap.write_bytes(b"whatever the swap left")
    recovered = bags.recover_bag(bag)
    assert _contents(bag) == written[:recovered.messages] and recovered.messages > 30
    assert not mcap.with_name(mcap.name + ".recovering").exists()


@pytest.fixture(scope="module")
def pristine_scores():
    from wfm_core.bags.score import score_bag

    result, _, _ = score_bag(EXAMPLE, [str(HL_FILES[0])])
    return json.dumps(result["trials"])


def test_random_bit_flips_never_give_silent_numbers(tmp_path, pristine_scores):
    """120 single-bit flips of the example bag: bag-eval either gives the pristine
    scores, or leaves the damaged trials out naming topic and time, or refuses the bag
    in one line naming it; never different numbers, never a traceback."""
    from wfm_core.bags.score import score_bag

    rng = random.Random(20261216)
    data = bags.bag_file(EXAMPLE).read_bytes()
    outcomes = {"same": 0, "trials left out": 0, "refused": 0}
    for k in range(120):
        bag = tmp_path / f"flip{k}"
        shutil.copytree(EXAMPLE, bag)
        flipped = bytearray(data)
        bit = rng.randrange(len(data) * 8)
        flipped[bit // 8] ^= 1 << (bit % 8)
        bags.bag_file(bag).write_bytes(bytes(flipped))
        try:
            result, _, _ = score_bag(bag, [str(HL_FILES[0])])
        except bags.BagError as exc:
            assert str(bag) in str(exc) and "\n" not in str(exc)
            outcomes["refused"] += 1
            continue
        if result["not_scored"]:
            outcomes["trials left out"] += 1
            assert all(n["reasons"] for n in result["not_scored"])
            # The trials kept score as before; where a damaged trial was another's
            # reference (the 9 mm isometric for FE), that score is absent, not changed.
            pristine = {t["trial"]: t for t in json.loads(pristine_scores)}
            for trial in result["trials"]:
                for key, value in trial.items():
                    assert value is None or value == pristine[trial["trial"]][key], (bit, key)
        else:
            outcomes["same"] += 1
            assert json.dumps(result["trials"]) == pristine_scores, bit
    print(f"120 bit flips: {outcomes}")
    assert sum(outcomes.values()) == 120


def test_a_damaged_chunk_is_named_with_its_topics_and_times(tmp_path):
    bag = tmp_path / "damaged"
    shutil.copytree(EXAMPLE, bag)
    data = bytearray(bags.bag_file(bag).read_bytes())
    found = scan(bytes(data))
    middle = len(data) // 2  # inside the data section, well before the summary
    data[middle] ^= 0x10
    bags.bag_file(bag).write_bytes(bytes(data))
    damaged = bags.read_bag(bag)
    assert damaged.damage, "a flipped bit in a chunk must be found"
    text = str(damaged.damage[0])
    assert "/states" in text or "unknown topics" in text
    assert len(damaged.scan.messages) < len(found.messages)


def test_non_finite_forces_are_reported_not_scored(tmp_path):
    """A bag whose recorded forces are NaN: the trial is left out with the reason, and
    with nothing left to score bag-eval refuses the bag."""
    from wfm_core.bags.score import score_bag

    nan_bag = tmp_path / "nan"
    found = bags.read_bag(EXAMPLE)
    with bags.BagWriter(nan_bag) as writer:
        for channel in found.scan.channels.values():
            schema = found.scan.schemas[channel.schema_id]
            writer.add_topic(bags.TopicInfo(channel.topic, schema.name, schema.data.decode(), []))
        for message in found.scan.messages:
            channel = found.scan.channels[message.channel_id]
            data = message.data
            if channel.topic == "/states":
                msg = TYPESTORE.deserialize_cdr(data, "sensor_msgs/msg/PointCloud2")
                table = np.frombuffer(msg.data, dtype="<f8").copy().reshape(msg.height * msg.width, -1)
                force_field = next(f for f in msg.fields if f.name == "force")
                table[:, force_field.offset // 8] = np.nan
                msg.data = np.frombuffer(table.tobytes(), dtype=np.uint8)
                data = bytes(TYPESTORE.serialize_cdr(msg, "sensor_msgs/msg/PointCloud2"))
            writer.write(channel.topic, data, message.log_time)
    with pytest.raises(bags.BagError, match="non-finite force"):
        score_bag(nan_bag, [str(HL_FILES[0])])


def _wfm(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "wfm_core.cli", *args], capture_output=True, text=True, cwd=ROOT)


@pytest.mark.parametrize("files, needle", [("{a: b}", "relative_file_paths: expected a list of file names"),
                                           ("[123]", "relative_file_paths: expected a list of file names"),
                                           ("[../../etc/passwd]", "is not a file name in the bag folder")])
def test_malformed_metadata_gives_one_line(tmp_path, files, needle):
    bag = tmp_path / "meta"
    write_small_bag(bag, compress=True)
    meta = bag / METADATA_FILE
    text = meta.read_text()
    start = text.index("relative_file_paths:")
    end = text.index("files:", start)
    meta.write_text(text[:start] + f"relative_file_paths: {files}\n  " + text[end:])
    for command in ("bag-info", "bag-eval"):
        result = _wfm(command, str(bag))
        assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
        assert needle in result.stderr and "Traceback" not in result.stderr


@pytest.mark.parametrize("marker, needle", [
    ({"event": "start", "trial": "t", "time_s": "0.5"}, "'time_s' is not a number"),
    ({"event": "start", "trial": ["t"], "time_s": 0.5}, "'trial' is not a string"),
    ({"event": "start", "trial": "t", "time_s": 0.5, "speed_mm_s": "fast"}, "'speed_mm_s' is not a number"),
    ([1, 2], "not a JSON object"),
])
def test_malformed_markers_give_one_line(tmp_path, marker, needle):
    bag = tmp_path / "markers"
    with bags.BagWriter(bag) as writer:
        writer.add_topic(_topic("/trial_marker"))
        data = bytes(TYPESTORE.serialize_cdr(TYPESTORE.types[STRING](data=json.dumps(marker)), STRING))
        writer.write("/trial_marker", data, 1_000_000_000)
    result = _wfm("bag-info", str(bag))
    assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
    assert needle in result.stderr and "Traceback" not in result.stderr


def test_non_utf8_metadata_names_the_file(tmp_path):
    bag = tmp_path / "latin"
    write_small_bag(bag, compress=True)
    meta = bag / METADATA_FILE
    meta.write_bytes(meta.read_bytes().replace(b"jazzy", b"jazz\xff"))
    result = _wfm("bag-info", str(bag))
    assert result.returncode == 2 and f"{meta}: not UTF-8" in result.stderr


def test_a_time_the_format_cannot_hold_is_refused_and_writes_nothing(tmp_path):
    """A negative log time (a hostile /clock) raises before anything is written: the
    bag's messages, counts and indexes are those of the messages that were written."""
    bag = tmp_path / "refused"
    with bags.BagWriter(bag) as writer:
        writer.add_topic(_topic("/a"))
        writer.write("/a", _text(0), 1_000_000_000)
        with pytest.raises(struct.error):
            writer.write("/a", _text(1), -1)
        with pytest.raises(struct.error):
            writer.write_many("/a", [_text(2), _text(3)], [2_000_000_000, -5])
        writer.write("/a", _text(4), 3_000_000_000)
    assert [text for _, text in _contents(bag)] == ["message 000", "message 002", "message 004"]
    found = scan(bags.bag_file(bag).read_bytes())
    assert found.finished and not found.corrupt and [m.sequence for m in found.messages] == [1, 2, 3]
    assert bags.read_bag(bag, require_whole=True).scan.messages
