"""Bags in the rosbag2 (Jazzy) format: a folder with `metadata.yaml` (version 9) and one
unsplit `.mcap` file (ros2 profile, CDR messages, ros2msg schemas). No ROS needed: the
container is the `mcap` library's, CDR decoding `mcap_ros2`'s, so bags are analysed
anywhere wfm_core runs.

Writing (`BagWriter`): messages arrive already CDR-serialised (a recorder subscribes
raw), are appended to MCAP chunks, and `flush()` (the recorder calls it twice a second)
puts every message so far on disk as complete chunks; `close()` writes the MCAP summary
and then `metadata.yaml`. A bag whose recorder was killed has no metadata and no
summary; `recover_bag` reads every complete record up to the cut, rewrites the `.mcap`
(the original kept as `<name>.mcap.truncated`) and writes the metadata.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from wfm_core.atomic import atomic_write

METADATA_FILE = "metadata.yaml"
METADATA_VERSION = 9  # rosbag2 Jazzy
MARKER_TOPIC = "/trial_marker"


class BagError(ValueError):
    """A bag folder that cannot be read or written; the message names the path."""


@dataclass
class TopicInfo:
    name: str
    type: str  # e.g. std_msgs/msg/Float64
    msgdef: str  # ros2msg schema text, dependencies appended
    qos_profiles: list[dict[str, Any]]  # rosbag2 v9 offered_qos_profiles
    type_hash: str = ""  # RIHS01_... when known
    count: int = 0


def _mcap_path(bag: Path) -> Path:
    return bag / f"{bag.name}_0.mcap"


class BagWriter:
    """Append serialised messages to a new bag folder (refuses to overwrite one)."""

    def __init__(self, bag_dir: str | Path, *, recovering: bool = False, custom_data: dict[str, str] | None = None):
        from mcap.writer import CompressionType, Writer

        self.path = Path(bag_dir)
        if recovering:  # the folder holds the original moved aside, nothing else of ours
            if _mcap_path(self.path).exists() or (self.path / METADATA_FILE).exists():
                raise BagError(f"{self.path}: recovery target exists; refusing to overwrite")
        elif self.path.exists() and any(self.path.iterdir()):
            raise BagError(f"{self.path}: exists and is not empty; refusing to overwrite a bag")
        self.path.mkdir(parents=True, exist_ok=True)
        self._file = open(_mcap_path(self.path), "wb")  # closed in close()
        self._writer = Writer(self._file, compression=CompressionType.ZSTD, chunk_size=4 * 1024 * 1024)
        library = "wfm_core.bags (mcap python)" + (", recovered" if recovering else "")
        self._writer.start(profile="ros2", library=library)
        self.topics: dict[str, TopicInfo] = {}
        self._channels: dict[str, int] = {}
        self._schemas: dict[str, int] = {}
        self._start: int | None = None
        self._end = 0
        self._closed = False
        # rosbag2's free-form provenance (metadata.yaml custom_data): what made the bag.
        self.custom_data = dict(custom_data or {})

    def add_topic(self, info: TopicInfo) -> None:
        if info.name in self.topics:
            return
        if info.type not in self._schemas:
            self._schemas[info.type] = self._writer.register_schema(
                name=info.type, encoding="ros2msg", data=info.msgdef.encode())
        self._channels[info.name] = self._writer.register_channel(
            topic=info.name, message_encoding="cdr", schema_id=self._schemas[info.type],
            metadata={"offered_qos_profiles": yaml.safe_dump(info.qos_profiles, sort_keys=False),
                      "topic_type_hash": info.type_hash})
        self.topics[info.name] = info

    def write(self, topic: str, data: bytes, log_time_ns: int, publish_time_ns: int | None = None) -> None:
        info = self.topics[topic]
        info.count += 1
        self._writer.add_message(self._channels[topic], log_time=log_time_ns, data=data,
                                 publish_time=log_time_ns if publish_time_ns is None else publish_time_ns,
                                 sequence=info.count)
        self._start = log_time_ns if self._start is None else min(self._start, log_time_ns)
        self._end = max(self._end, log_time_ns)

    def flush(self) -> None:
        """Everything written so far reaches the file as complete chunks."""
        self._writer.flush()

    def close(self) -> None:
        if self._closed:
            return
        self._closed = True
        self._writer.finish()
        self._file.flush()
        os.fsync(self._file.fileno())
        self._file.close()
        write_metadata(self.path, list(self.topics.values()), self._start or 0, self._end, self.custom_data)


def write_metadata(bag: Path, topics: list[TopicInfo], start_ns: int, end_ns: int,
                   custom_data: dict[str, str] | None = None) -> None:
    """metadata.yaml as rosbag2 Jazzy writes it (version 9, one mcap file)."""
    total = sum(t.count for t in topics)
    duration = max(0, end_ns - start_ns)
    doc = {"rosbag2_bagfile_information": {
        "version": METADATA_VERSION,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start_ns},
        "message_count": total,
        "topics_with_message_count": [
            {"topic_metadata": {"name": t.name, "type": t.type, "serialization_format": "cdr",
                                "offered_qos_profiles": t.qos_profiles, "type_description_hash": t.type_hash},
             "message_count": t.count}
            for t in topics
        ],
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [_mcap_path(bag).name],
        "files": [{"path": _mcap_path(bag).name, "starting_time": {"nanoseconds_since_epoch": start_ns},
                   "duration": {"nanoseconds": duration}, "message_count": total}],
        "custom_data": {str(k): str(v) for k, v in (custom_data or {}).items()},
        "ros_distro": "jazzy",
    }}
    with atomic_write(bag / METADATA_FILE) as fh:
        yaml.safe_dump(doc, fh, sort_keys=False)


# ---- reading ----------------------------------------------------------------------------
def bag_file(bag: str | Path) -> Path:
    """The bag's .mcap, with errors that say what is wrong with the folder."""
    bag = Path(bag)
    if bag.is_file() and bag.suffix == ".mcap":
        # The bag's .mcap itself: its folder is the bag, if the folder's metadata names it.
        folder = bag.parent
        if (folder / METADATA_FILE).is_file() and bag_file(folder).resolve() == bag.resolve():
            return bag_file(folder)
        raise BagError(f"{bag}: pass the bag folder (metadata.yaml and the .mcap), not the .mcap; "
                       f"{folder} has no {METADATA_FILE} naming it")
    if not bag.is_dir():
        raise BagError(f"{bag}: not a bag folder")
    meta = bag / METADATA_FILE
    if not meta.is_file():
        mcaps = sorted(bag.glob("*.mcap"))
        hint = f"; run `wfm bag-recover {bag}`" if mcaps else ""
        raise BagError(f"{bag}: no {METADATA_FILE} (recorder killed?){hint}")
    try:
        info = yaml.safe_load(meta.read_text())["rosbag2_bagfile_information"]
        files = info["relative_file_paths"]
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f" (line {mark.line + 1})" if mark is not None else ""
        raise BagError(f"{meta}: not valid YAML{where}; not rosbag2 metadata") from None
    except (KeyError, TypeError) as exc:
        raise BagError(f"{meta}: not rosbag2 metadata (missing {exc})") from None
    if info.get("storage_identifier") != "mcap" or len(files) != 1:
        raise BagError(f"{meta}: storage_identifier/relative_file_paths: expected one mcap file")
    path = bag / files[0]
    if not path.is_file():
        raise BagError(f"{bag}: {files[0]} listed in {METADATA_FILE} is missing")
    return path


MCAP_ERRORS: tuple[type[BaseException], ...] = (ValueError, EOFError, KeyError, IndexError)


@contextmanager
def _mcap_reader(bag: str | Path, decode: bool = False):
    """The bag's MCAP reader; any failure to parse the file becomes one BagError."""
    import struct

    from mcap.exceptions import McapError
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    path = bag_file(bag)
    with open(path, "rb") as fh:
        try:
            yield make_reader(fh, decoder_factories=[DecoderFactory()] if decode else ())
        except (McapError, struct.error, *MCAP_ERRORS) as exc:
            raise BagError(f"{path}: unreadable MCAP ({exc.__class__.__name__}: {exc})") from None


def read_messages(bag: str | Path, topics: list[str] | None = None) -> Iterator[tuple[str, int, Any]]:
    """(topic, log time [ns], decoded message) in log-time order."""
    with _mcap_reader(bag, decode=True) as reader:
        for _schema, channel, message, decoded in reader.iter_decoded_messages(topics=topics):
            yield channel.topic, message.log_time, decoded


@dataclass
class BagSummary:
    path: str
    topics: dict[str, tuple[str, int]]  # name -> (type, count)
    start_ns: int
    end_ns: int
    trials: list[dict[str, Any]] = field(default_factory=list)

    @property
    def duration_s(self) -> float:
        return (self.end_ns - self.start_ns) * 1e-9


def bag_summary(bag: str | Path) -> BagSummary:
    path = bag_file(bag)
    with _mcap_reader(bag) as reader:
        summary = reader.get_summary()
    if summary is None or summary.statistics is None:
        raise BagError(f"{path}: MCAP has no summary (recorder killed?); run `wfm bag-recover {bag}`")
    stats = summary.statistics
    topics = {}
    for cid, channel in summary.channels.items():
        topics[channel.topic] = (summary.schemas[channel.schema_id].name, stats.channel_message_counts.get(cid, 0))
    result = BagSummary(str(bag), topics, stats.message_start_time, stats.message_end_time)
    if MARKER_TOPIC in topics:
        result.trials = trial_markers(bag)
    return result


def trial_markers(bag: str | Path) -> list[dict[str, Any]]:
    """The replay's trials: one dict per trial from its start and end markers."""
    trials: dict[str, dict[str, Any]] = {}
    for _topic, _t, msg in read_messages(bag, [MARKER_TOPIC]):
        try:
            marker = json.loads(msg.data)
            event, trial_id = marker["event"], marker["trial"]
        except (ValueError, KeyError, TypeError):
            raise BagError(f"{bag}: {MARKER_TOPIC}: malformed marker {msg.data!r}") from None
        entry = trials.setdefault(trial_id, {k: v for k, v in marker.items() if k != "event"})
        entry[f"{event}_s"] = marker["time_s"]
    return [t for t in trials.values() if "start_s" in t and "end_s" in t]


def state_series(bag: str | Path, topic: str, muscle: int = 0) -> dict[str, np.ndarray]:
    """Every sample of the state records on `topic` for one muscle: `time` [s] (header
    stamp plus each sample's time offset, for batch records) and the record's columns
    (wfm_core.records)."""
    from wfm_core.records import STATE_COLUMNS, RecordError, decode_samples, stamp_seconds

    times, tables = [], []
    for _topic, _t, msg in read_messages(bag, [topic]):
        try:
            per_sample, cols = decode_samples(msg)
        except RecordError as exc:
            raise BagError(f"{bag}: {topic}: {exc}") from None
        if muscle >= msg.width:
            raise BagError(f"{bag}: {topic}: muscle index {muscle} but records have {msg.width} muscle(s)")
        times.append(stamp_seconds(msg.header.stamp) + per_sample["time_offset"])
        tables.append(np.column_stack([cols[c][:, muscle] for c in STATE_COLUMNS]))
    if not tables:
        raise BagError(f"{bag}: no messages on {topic}")
    # Records re-stamped with the same instant supersede the earlier one: keep the last
    # record of each stamp.
    time, table = np.concatenate(times), np.concatenate(tables)
    order = np.argsort(time, kind="stable")
    time, table = time[order], table[order]
    keep = np.append(time[1:] != time[:-1], True)
    time, table = time[keep], table[keep]
    out = {"time": time}
    out.update({c: table[:, i] for i, c in enumerate(STATE_COLUMNS)})
    return out


def within_trial(time: np.ndarray, marker: dict[str, Any]) -> np.ndarray:
    """Mask of the record times [s] inside a marked trial (its bounds are sample instants;
    a microsecond either side absorbs the nanosecond rounding of the stamps)."""
    return (time >= marker["start_s"] - 1e-6) & (time <= marker["end_s"] + 1e-6)


def custom_data(bag: str | Path) -> dict[str, str]:
    """The bag's metadata.yaml custom_data (rosbag2's provenance map)."""
    bag_file(bag)  # the folder's checks and errors
    meta = Path(bag) if Path(bag).is_dir() else Path(bag).parent
    info = yaml.safe_load((meta / METADATA_FILE).read_text())["rosbag2_bagfile_information"]
    data = info.get("custom_data") or {}
    return {str(k): str(v) for k, v in data.items()} if isinstance(data, dict) else {}


def recorded_model(bag: str | Path) -> str | None:
    """The model kind the replay recorded in custom_data (`wfm.model`), else the one the
    muscle node reported on /diagnostics, if recorded."""
    model = custom_data(bag).get("wfm.model")
    if model:
        return model
    try:
        for _topic, _t, msg in read_messages(bag, ["/diagnostics"]):
            for status in msg.status:
                values = {kv.key: kv.value for kv in status.values}
                if "model" in values:
                    return values["model"]
    except BagError:
        return None
    return None


# ---- recovery ---------------------------------------------------------------------------
def recover_bag(bag: str | Path) -> tuple[int, Path]:
    """Rebuild a killed recorder's bag: every complete record before the cut is kept.
    Returns (messages recovered, path of the original kept aside)."""
    from mcap.exceptions import McapError
    from mcap.records import Channel, Message, Schema
    from mcap.stream_reader import StreamReader

    bag = Path(bag)
    if (bag / METADATA_FILE).exists():
        raise BagError(f"{bag}: has {METADATA_FILE} already; nothing to recover")
    mcaps = sorted(p for p in bag.glob("*.mcap")) if bag.is_dir() else []
    if len(mcaps) != 1:
        raise BagError(f"{bag}: expected one .mcap to recover, found {len(mcaps)}")
    original = mcaps[0]
    schemas: dict[int, Schema] = {}
    channels: dict[int, Channel] = {}
    messages: list[Message] = []
    with open(original, "rb") as fh:
        try:
            for record in StreamReader(fh).records:
                if isinstance(record, Schema):
                    schemas[record.id] = record
                elif isinstance(record, Channel):
                    channels[record.id] = record
                elif isinstance(record, Message):
                    messages.append(record)
        except (McapError, EOFError, ValueError, KeyError):
            pass  # the cut: a record (or chunk) the kill left incomplete
    aside = original.with_suffix(".mcap.truncated")
    os.replace(original, aside)
    writer = BagWriter(bag, recovering=True)
    for channel in channels.values():
        schema = schemas[channel.schema_id]
        qos = yaml.safe_load(channel.metadata.get("offered_qos_profiles", "[]")) or []
        writer.add_topic(TopicInfo(channel.topic, schema.name, schema.data.decode(), qos,
                                   channel.metadata.get("topic_type_hash", "")))
    kept = [m for m in messages if m.channel_id in channels]
    for m in kept:
        writer.write(channels[m.channel_id].topic, m.data, m.log_time, m.publish_time)
    writer.close()
    return len(kept), aside

