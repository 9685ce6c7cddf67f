"""Reading a bag: every message in it, decoded (mcap_ros2's CDR decoder), and what the
analysis needs (trial markers, the state records as series, a summary), with what could
not be read named: a corrupt chunk's topics and time range, the cut of a file that ends
early. Reads through wfm_core.bags.scan (CRCs checked, the summary not trusted)."""

from __future__ import annotations

import json
import math
import mmap
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from wfm_core.bags.layout import CUSTOM_DATA_RECORD, MARKER_TOPIC, BagError, bag_file, bag_folder, read_metadata
from wfm_core.bags.records import STATE_COLUMNS, TIME_OFFSET, RecordError, decode_samples, stamp_seconds
from wfm_core.bags.scan import Corruption, Scan, scan
from wfm_core.safe_io import InputFileError, check_regular


@dataclass
class Damage:
    """A stretch of a bag that could not be read: why, which topics, which log times."""

    reason: str
    topics: list[str]
    start_s: float | None  # log time [s]; None where the file does not say
    end_s: float | None
    lost: bool = True  # False: damage named, but no message was lost (a damaged index)

    def __str__(self) -> str:
        where = ", ".join(self.topics) if self.topics else "every topic"
        if self.start_s is None:
            when = "an unknown time range"
        elif self.end_s is None or math.isinf(self.end_s):
            when = f"from {self.start_s:.3f} s on"
        else:
            when = f"{self.start_s:.3f} s to {self.end_s:.3f} s"
        return f"{self.reason}: {where}, {when}"

    def overlaps(self, start_s: float, end_s: float) -> bool:
        """Whether messages of that log time range may have been lost to it."""
        if not self.lost:
            return False
        if self.start_s is None:
            return True
        return self.start_s <= end_s and (self.end_s is None or self.end_s >= start_s)


@dataclass
class BagScan:
    """A bag read whole: the scan and what it means."""

    path: Path
    scan: Scan
    damage: list[Damage] = field(default_factory=list)

    def topic_of(self, channel_id: int) -> str | None:
        channel = self.scan.channels.get(channel_id)
        return channel.topic if channel is not None else None


def _damage(result: Scan, corruption: Corruption) -> Damage:
    topics = sorted({t for t in (result.channels[c].topic for c in corruption.channel_ids
                                 if c in result.channels)})
    start = corruption.start_ns * 1e-9 if corruption.start_ns is not None else None
    end = corruption.end_ns * 1e-9 if corruption.end_ns is not None else None
    if start is not None and not (end is not None and math.isfinite(start) and math.isfinite(end)
                                  and start <= end):  # header damaged
        start = end = None
    return Damage(corruption.reason, topics, start, end, corruption.lost)


def read_bag(bag: str | Path, *, require_whole: bool = False) -> BagScan:
    """Scan a bag's .mcap: a whole bag's (folder or .mcap) with `require_whole`; else
    also a given .mcap file, or the one .mcap of a folder without metadata (a bag whose
    recorder was killed)."""
    given = Path(bag)
    if require_whole or (given.is_dir() and (given / "metadata.yaml").exists()):
        path = bag_file(bag)
    else:
        path = given if given.exists() and not given.is_dir() else _lone_mcap(given)
    try:
        check_regular(path)  # a FIFO would block the open, a device has no end
        with open(path, "rb") as fh:
            if fh.seek(0, 2) == 0:
                raise BagError(f"{path}: empty file")
            with mmap.mmap(fh.fileno(), 0, access=mmap.ACCESS_READ) as buf:
                result = scan(buf)
    except InputFileError as exc:
        raise BagError(str(exc)) from None
    except ValueError as exc:
        raise BagError(f"{path}: {exc}") from None
    except OSError as exc:
        raise BagError(f"{path}: cannot read: {exc.strerror}") from None
    found = BagScan(path, result, [_damage(result, c) for c in result.corrupt])
    if result.cut_at is not None:
        # What was written before the cut is whole; what came after is missing.
        last = max((m.log_time for m in result.messages), default=None)
        found.damage.append(Damage(f"the recording is cut short (the file ends at byte {result.cut_at})", [],
                                   None if last is None else last * 1e-9, None if last is None else math.inf))
    return found


def _lone_mcap(bag: str | Path) -> Path:
    folder = bag_folder(bag)
    mcaps = sorted(folder.glob("*.mcap")) if folder.is_dir() else []
    if len(mcaps) != 1:
        raise BagError(f"{folder}: expected one .mcap, found {len(mcaps)}")
    return mcaps[0]


def decoded(found: BagScan, topics: list[str] | None = None) -> Iterator[tuple[str, int, Any]]:
    """(topic, log time [ns], decoded message), in log-time order (stable)."""
    from mcap_ros2.decoder import DecoderFactory

    factory = DecoderFactory()
    wanted = None if topics is None else set(topics)
    messages = sorted(found.scan.messages, key=lambda m: m.log_time)
    for message in messages:
        channel = found.scan.channels.get(message.channel_id)
        if channel is None or (wanted is not None and channel.topic not in wanted):
            continue
        schema = found.scan.schemas.get(channel.schema_id)
        try:
            decode = factory.decoder_for(channel.message_encoding, schema)
            if decode is None:
                raise BagError(f"{found.path}: {channel.topic}: no ros2msg schema to decode it")
            yield channel.topic, message.log_time, decode(message.data)
        except BagError:
            raise
        except Exception as exc:  # noqa: BLE001 - a message that does not decode
            raise BagError(f"{found.path}: {channel.topic}: message at {message.log_time * 1e-9:.3f} s does not "
                           f"decode ({exc.__class__.__name__})") from None


def read_messages(bag: str | Path, topics: list[str] | None = None) -> Iterator[tuple[str, int, Any]]:
    """(topic, log time [ns], decoded message) of a whole bag, in log-time order."""
    yield from decoded(read_bag(bag, require_whole=True), topics)


@dataclass
class BagSummary:
    path: str
    topics: dict[str, tuple[str, int]]  # name -> (type, count)
    start_ns: int
    end_ns: int
    trials: list[dict[str, Any]] = field(default_factory=list)
    damage: list[Damage] = field(default_factory=list)
    summary_problem: str | None = None

    @property
    def duration_s(self) -> float:
        return (self.end_ns - self.start_ns) * 1e-9


def bag_summary(bag: str | Path) -> BagSummary:
    """Topics, counts, times and trials, counted from the messages themselves."""
    found = read_bag(bag, require_whole=True)
    counts: dict[int, int] = {}
    for m in found.scan.messages:
        counts[m.channel_id] = counts.get(m.channel_id, 0) + 1
    topics = {}
    for cid, channel in found.scan.channels.items():
        schema = found.scan.schemas.get(channel.schema_id)
        topics[channel.topic] = (schema.name if schema else "?", counts.get(cid, 0))
    times = [m.log_time for m in found.scan.messages]
    result = BagSummary(str(bag), topics, min(times, default=0), max(times, default=0),
                        damage=found.damage, summary_problem=found.scan.summary_problem)
    if MARKER_TOPIC in topics:
        result.trials = [t for t in _markers(found) if "start_s" in t and "end_s" in t]
    return result


def _marker_field(bag: Path, doc: dict, key: str, kind: type | tuple[type, ...]) -> Any:
    value = doc.get(key)
    if isinstance(value, bool) or not isinstance(value, kind):
        raise BagError(f"{bag}: {MARKER_TOPIC}: marker field {key!r} is not {kind_name(kind)}")
    if isinstance(value, float) and not math.isfinite(value):
        raise BagError(f"{bag}: {MARKER_TOPIC}: marker field {key!r} is not finite")
    return value


def kind_name(kind) -> str:
    return {str: "a string", (int, float): "a number"}.get(kind, str(kind))


def _markers(found: BagScan) -> list[dict[str, Any]]:
    trials: dict[str, dict[str, Any]] = {}
    for _topic, _t, msg in decoded(found, [MARKER_TOPIC]):
        try:
            marker = json.loads(msg.data)
        except (ValueError, TypeError):
            raise BagError(f"{found.path}: {MARKER_TOPIC}: a marker is not JSON") from None
        if not isinstance(marker, dict):
            raise BagError(f"{found.path}: {MARKER_TOPIC}: a marker is not a JSON object")
        event = _marker_field(found.path, marker, "event", str)
        trial_id = _marker_field(found.path, marker, "trial", str)
        time_s = float(_marker_field(found.path, marker, "time_s", (int, float)))
        for key, kind in (("kind", str), ("speed_mm_s", (int, float)), ("duration_s", (int, float))):
            if key in marker:
                _marker_field(found.path, marker, key, kind)
        entry = trials.setdefault(trial_id, {k: v for k, v in marker.items() if k != "event"})
        entry[f"{event}_s"] = time_s
        if event == "gap":
            entry.setdefault("gaps_s", []).append(time_s)
    return list(trials.values())


def trial_markers(bag: str | Path) -> list[dict[str, Any]]:
    """The replay's trials: one dict per trial from its start and end markers (and
    `gaps_s`, the times the muscle node stopped answering, if any)."""
    return [t for t in _markers(read_bag(bag, require_whole=True)) if "start_s" in t and "end_s" in t]


def state_series(bag: str | Path, topic: str, muscle: int = 0) -> dict[str, np.ndarray]:
    """Every sample of the state records on `topic` for one muscle: `time` [s] (header
    stamp plus each sample's time offset, for batch records) and the record's columns
    (wfm_core.bags.records). Non-finite values are kept (the caller reports them)."""
    return series_of(read_bag(bag, require_whole=True), topic, muscle)


def series_of(found: BagScan, topic: str, muscle: int = 0) -> dict[str, np.ndarray]:
    """`state_series` of a bag already read. Sample times rise through a replay's bag:
    a record that comes after others with a sample time at or before the latest one
    seen is a record sent again (a restarted muscle node answering a trial's samples
    from its start), not the trial's; it is left out, and its times are kept in
    `resent_time` for the checks to name (`wfm_core.bags.score`)."""
    if muscle < 0:
        raise BagError(f"{found.path}: muscle index {muscle}: must be 0 or more")
    for channel in found.scan.channels.values():
        schema = found.scan.schemas.get(channel.schema_id)
        if channel.topic == topic and schema is not None and schema.name != STATE_RECORD_TYPE:
            raise BagError(f"{found.path}: {topic} holds {schema.name[:80]} messages, not muscle-state records "
                           f"({STATE_RECORD_TYPE})")
    times, tables = [], []
    for _topic, _t, msg in decoded(found, [topic]):
        try:
            per_sample, cols = decode_samples(msg)
        except RecordError as exc:
            raise BagError(f"{found.path}: {topic}: {exc}") from None
        if muscle >= msg.width:
            raise BagError(f"{found.path}: {topic}: muscle index {muscle} but records have {msg.width} muscle(s)")
        times.append(stamp_seconds(msg.header.stamp) + per_sample[TIME_OFFSET])
        tables.append(np.column_stack([cols[c][:, muscle] for c in STATE_COLUMNS]))
    if not tables:
        raise BagError(f"{found.path}: no messages on {topic}")
    time, table = np.concatenate(times), np.concatenate(tables)
    # In arrival order: a sample at or before the latest time already seen is resent.
    latest = np.maximum.accumulate(time)
    fresh = np.ones(time.size, dtype=bool)
    fresh[1:] = time[1:] > latest[:-1] + RESENT_TOLERANCE_S
    out = {"time": time[fresh], "resent_time": time[~fresh]}
    out.update({c: table[fresh, i] for i, c in enumerate(STATE_COLUMNS)})
    return out


STATE_RECORD_TYPE = "sensor_msgs/msg/PointCloud2"  # what muscle-state records travel as
# Two sample times closer than this are one instant (stamps are whole nanoseconds; a
# batch's offsets add float rounding).
RESENT_TOLERANCE_S = 1e-7


def within_trial(time: np.ndarray, marker: dict[str, Any]) -> np.ndarray:
    """Mask of the record times [s] inside a marked trial (its bounds are sample instants;
    a microsecond either side absorbs the nanosecond rounding of the stamps)."""
    return (time >= marker["start_s"] - 1e-6) & (time <= marker["end_s"] + 1e-6)


def before_gap(time: np.ndarray, marker: dict[str, Any]) -> np.ndarray:
    """Mask of the samples of a trial recorded before its first gap (all of them if it
    has none): after a gap a restarted muscle node's state is not the trial's."""
    inside = within_trial(time, marker)
    gaps = marker.get("gaps_s") or []
    return inside & (time < min(gaps) - 1e-6) if gaps else inside


def custom_data(bag: str | Path) -> dict[str, str]:
    """The bag's metadata.yaml custom_data (rosbag2's provenance map)."""
    bag_file(bag)  # the folder's checks and errors
    return read_metadata(bag_folder(bag))["custom_data"]


def recorded_custom_data(found: BagScan) -> dict[str, str]:
    """The custom_data a BagWriter wrote into the .mcap itself (for a recovery)."""
    return dict(found.scan.metadata.get(CUSTOM_DATA_RECORD, {}))


def recorded_model(bag: str | Path) -> str | None:
    """The model kind the replay recorded in custom_data (`wfm.model`), else the one the
    muscle node reported on /diagnostics, if recorded."""
    model = custom_data(bag).get("wfm.model")
    if model:
        return model
    for _topic, _t, msg in read_messages(bag, ["/diagnostics"]):
        for status in msg.status:
            values = {kv.key: kv.value for kv in status.values}
            if "model" in values:
                return values["model"]
    return None
