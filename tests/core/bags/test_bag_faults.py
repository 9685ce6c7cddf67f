"""What a damaged or incomplete replay bag tells, without ROS: a trial is whole only
when its samples are all there; samples sent again after a restart never replace the
originals; a damaged record type is named and the scan goes on; a cut inside a chunk
loses a bounded span of the recording."""

from __future__ import annotations

import json
import shutil
import struct
from pathlib import Path

import numpy as np
import pytest

from tests.helpers import HL_FILES, ROOT
from wfm_core import bags
from wfm_core.bags.scan import Opcode, scan
from wfm_core.bags.score import forces_table, score_bag, trial_report

pytest.importorskip("rosbags")
from rosbags.typesys import Stores, get_typestore  # noqa: E402

TYPESTORE = get_typestore(Stores.ROS2_JAZZY)
EXAMPLE = ROOT / "bags" / "example_hl2002_7A50"
POINTCLOUD = "sensor_msgs/msg/PointCloud2"


def _rewrite(target: Path, keep=lambda topic, i, data: data, extra=(), **writer) -> Path:
    """The example bag's messages written again into `target`: each through `keep`
    (topic, index on its topic, data) -> data or None to leave it out; then `extra`
    (topic, data, log time [ns]) appended."""
    found = bags.read_bag(EXAMPLE)
    counts: dict[str, int] = {}
    with bags.BagWriter(target, **writer) as out:
        for channel in found.scan.channels.values():
            schema = found.scan.schemas[channel.schema_id]
            out.add_topic(bags.TopicInfo(channel.topic, schema.name, schema.data.decode(), []))
        for message in found.scan.messages:
            topic = found.scan.channels[message.channel_id].topic
            index = counts[topic] = counts.get(topic, -1) + 1
            data = keep(topic, index, message.data)
            if data is not None:
                out.write(topic, data, message.log_time)
        for topic, data, log_time in extra:
            out.write(topic, data, log_time)
    return target


def test_a_trial_whose_samples_did_not_survive_is_not_whole_and_is_named(tmp_path, capsys):
    """Its markers in the bag, none or half of its samples: not 'recorded whole', and
    bag-eval says why in one line instead of an IndexError."""
    from wfm_core.cli import main

    none = _rewrite(tmp_path / "none", keep=lambda topic, i, data: None if topic == "/states" else data)
    half = _rewrite(tmp_path / "half", keep=lambda topic, i, data: None if topic == "/states" and i > 40 else data)
    for bag, reason in ((none, "no messages on /states"), (half, "samples recorded")):
        whole, incomplete = trial_report(bag)
        assert whole == [] and (incomplete or reason.startswith("no messages")), (bag, incomplete)
        assert main(["bag-eval", str(bag), "--data", str(HL_FILES[0])]) == 2
        err = capsys.readouterr().err
        assert reason in err and len(err.strip().splitlines()) == 1, err


def test_samples_sent_again_after_a_restart_never_replace_the_originals(tmp_path):
    """A restarted muscle node answers the trial's first samples again, with its own
    (here doubled) forces: the recorded series keeps the first record of each, the trial
    is named as not whole, and bag-info's forces are the originals'."""
    found = bags.read_bag(EXAMPLE)
    originals = [(m.data, m.log_time) for m in found.scan.messages
                 if found.scan.channels[m.channel_id].topic == "/states"][:200]

    def doubled(data: bytes) -> bytes:
        msg = TYPESTORE.deserialize_cdr(data, POINTCLOUD)
        table = np.frombuffer(msg.data, dtype="<f8").copy().reshape(msg.height * msg.width, -1)
        force = next(f for f in msg.fields if f.name == "force")
        table[:, force.offset // 8] *= 2.0
        msg.data = np.frombuffer(table.tobytes(), dtype=np.uint8)
        return bytes(TYPESTORE.serialize_cdr(msg, POINTCLOUD))

    resent = [("/states", doubled(data), log_time) for data, log_time in originals]
    bag = _rewrite(tmp_path / "restarted", extra=resent)
    clean = {row["trial"]: row for row in forces_table(EXAMPLE)}
    again = {row["trial"]: row for row in forces_table(bag)}
    for trial, row in clean.items():
        assert again[trial]["peak_N"] == row["peak_N"] and again[trial]["start_N"] == row["start_N"]
        assert any("recorded again after a restart" in p for p in again[trial]["problems"])
    found_again = bags.read_bag(bag)
    series = bags.series_of(found_again, "/states")
    assert series["resent_time"].size > 0
    assert series["time"].size == bags.series_of(found, "/states")["time"].size


def _records(buf: bytes) -> list[tuple[int, int, int]]:
    """(offset, opcode, length) of the top-level records of an MCAP file."""
    out, pos = [], 8
    while pos + 9 <= len(buf):
        opcode, length = buf[pos], struct.unpack_from("<Q", buf, pos + 1)[0]
        out.append((pos, opcode, length))
        if opcode == Opcode.DATA_END:
            break
        pos += 9 + length
    return out


@pytest.mark.parametrize("into", [Opcode.DATA_END, Opcode.STATISTICS])
def test_a_damaged_record_type_is_named_and_the_scan_goes_on(tmp_path, into):
    """One bit of a message index's opcode flipped: 0x07 becomes a data end (0x0f) or a
    summary record (0x0b... via another bit). Before, a data end ended the scan silently
    (a quarter of the messages read, no damage named). Now the damage is named and every
    message is read, so bag-eval scores the trial as before."""
    bag = tmp_path / "flipped"
    shutil.copytree(EXAMPLE, bag)
    data = bytearray(bags.bag_file(bag).read_bytes())
    pristine = len(scan(bytes(data)).messages)
    offset = next(pos for pos, opcode, _ in _records(bytes(data)) if opcode == Opcode.MESSAGE_INDEX)
    data[offset] = int(into)
    bags.bag_file(bag).write_bytes(bytes(data))
    found = bags.read_bag(bag)
    assert any("a damaged record type" in d.reason for d in found.damage), found.damage
    assert len(found.scan.messages) == pristine
    flipped, _, _ = score_bag(bag, [str(HL_FILES[0])])
    clean, _, _ = score_bag(EXAMPLE, [str(HL_FILES[0])])
    assert json.dumps(flipped["trials"]) == json.dumps(clean["trials"])


def test_a_cut_inside_a_chunk_loses_at_most_a_chunk_of_the_recording(tmp_path):
    """The example replay's messages written as the recorder writes them (zstd chunks of
    wfm_core.bags.writer.CHUNK_BYTES, flushed every 0.5 s of its log time), then cut at
    ten places: what bag-recover brings back is every message before the chunk the cut
    falls in, so a cut loses what that chunk held. Prints the worst loss in seconds of
    the recording; docs/reliability.md quotes it."""
    source = bags.read_bag(EXAMPLE)
    messages = source.scan.messages
    flushes = 0
    bag = tmp_path / "default"
    with bags.BagWriter(bag) as out:
        for channel in source.scan.channels.values():
            schema = source.scan.schemas[channel.schema_id]
            out.add_topic(bags.TopicInfo(channel.topic, schema.name, schema.data.decode(), []))
        last_flush = messages[0].log_time
        for message in messages:
            out.write(source.scan.channels[message.channel_id].topic, message.data, message.log_time)
            if message.log_time - last_flush >= 500_000_000:
                out.flush()
                last_flush = message.log_time
                flushes += 1
    data = bags.bag_file(bag).read_bytes()
    chunks = [(pos, 9 + length) for pos, opcode, length in _records(data) if opcode == Opcode.CHUNK]
    assert len(chunks) > 20 and flushes > 5
    rng = np.random.default_rng(7)
    lost_s = []
    for k in range(10):
        pos, size = chunks[int(rng.integers(1, len(chunks)))]
        cut = pos + int(rng.integers(RECORD_HEADER_AND_SOME, size - 1))
        target = tmp_path / f"cut{k}"
        target.mkdir()
        (target / bags.bag_file(bag).name).write_bytes(data[:cut])
        bags.recover_bag(target)
        recovered = bags.read_bag(target)
        # Everything in the chunks before the cut one comes back...
        assert len(recovered.scan.messages) >= len(scan(data[:pos]).messages)
        # ...and what is lost is what the cut chunk held: its muscle-state samples, each
        # a millisecond of the replay.
        whole = tmp_path / f"whole{k}"
        whole.mkdir()
        (whole / bags.bag_file(bag).name).write_bytes(data[:pos + size])
        held = bags.series_of(bags.read_bag(whole), "/states")["time"].size
        lost_s.append((held - bags.series_of(recovered, "/states")["time"].size) * 1e-3)
    worst = max(lost_s)
    print(f"a cut inside a chunk loses at most {worst:.3f} s of the recording's samples (median "
          f"{np.median(lost_s):.3f} s; {len(chunks)} chunks of at most {bags.writer.CHUNK_BYTES // 1024} KiB)")
    assert worst < 0.5


RECORD_HEADER_AND_SOME = 40  # a cut past the chunk's own header, inside its records
