"""A bag folder in the rosbag2 (Jazzy) format: `metadata.yaml` (version 9) and one
unsplit `.mcap` named after the folder. Reading the metadata trusts nothing: it is a
size-capped, alias-free YAML file whose every field is checked for its type."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from mcap.well_known import MessageEncoding

from wfm_core.atomic import atomic_write
from wfm_core.safe_io import InputFileError, check_regular, describe, dump_yaml, load_yaml

METADATA_FILE = "metadata.yaml"
METADATA_VERSION = 9  # rosbag2 Jazzy
MARKER_TOPIC = "/trial_marker"
# The MCAP metadata record a BagWriter writes first: the bag's custom_data, so that a
# recovery (no metadata.yaml yet) can restore it.
CUSTOM_DATA_RECORD = "wfm.custom_data"


class BagError(ValueError):
    """A bag folder that cannot be read or written; the message names the path."""


def mcap_path(bag: Path) -> Path:
    return bag / f"{bag.name}_0.mcap"


def read_metadata(bag: Path) -> dict[str, Any]:
    """metadata.yaml's `rosbag2_bagfile_information`, its fields checked for type."""
    meta = bag / METADATA_FILE
    try:
        doc = load_yaml(meta)
    except InputFileError as exc:
        raise BagError(str(exc)) from None
    info = doc.get("rosbag2_bagfile_information") if isinstance(doc, dict) else None
    if not isinstance(info, dict):
        raise BagError(f"{meta}: not rosbag2 metadata (no rosbag2_bagfile_information mapping)")
    files = info.get("relative_file_paths")
    if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
        raise BagError(f"{meta}: relative_file_paths: expected a list of file names, got {describe(files)}")
    custom = info.get("custom_data", {})
    if custom is None:
        custom = {}
    if not isinstance(custom, dict):
        raise BagError(f"{meta}: custom_data: expected a mapping, got {describe(custom)}")
    info["custom_data"] = {str(k): str(v) for k, v in custom.items()}
    return info


def bag_file(bag: str | Path) -> Path:
    """The bag's .mcap, with errors that say what is wrong with the folder. The .mcap
    itself is accepted too when its folder's metadata names it."""
    bag = Path(bag)
    if bag.is_file() and bag.suffix == ".mcap":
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
    info = read_metadata(bag)
    files = info["relative_file_paths"]
    if info.get("storage_identifier") != "mcap" or len(files) != 1:
        raise BagError(f"{meta}: storage_identifier/relative_file_paths: expected one mcap file")
    name = files[0]
    if Path(name).name != name:
        raise BagError(f"{meta}: relative_file_paths: {name!r} is not a file name in the bag folder")
    path = bag / name
    if not path.is_file():
        try:
            check_regular(path, f"{bag}: {name} listed in {METADATA_FILE}")
        except InputFileError as exc:  # missing, or there but not a regular file (a FIFO, a folder)
            raise BagError(str(exc).replace(": no such file", " is missing")) from None
        raise BagError(f"{bag}: {name} listed in {METADATA_FILE} is not a regular file")
    return path


def bag_folder(bag: str | Path) -> Path:
    """The folder of a bag given as its folder or its .mcap."""
    bag = Path(bag)
    return bag.parent if bag.is_file() else bag


def write_metadata(bag: Path, topics: list, start_ns: int, end_ns: int,
                   custom_data: dict[str, str] | None = None, mcap_name: str | None = None) -> None:
    """metadata.yaml as rosbag2 Jazzy writes it (version 9, one mcap file, by default
    named after the folder); `topics` are TopicInfo (wfm_core.bags.writer)."""
    total = sum(t.count for t in topics)
    duration = max(0, end_ns - start_ns)
    mcap = mcap_name or mcap_path(bag).name
    doc = {"rosbag2_bagfile_information": {
        "version": METADATA_VERSION,
        "storage_identifier": "mcap",
        "duration": {"nanoseconds": duration},
        "starting_time": {"nanoseconds_since_epoch": start_ns},
        "message_count": total,
        "topics_with_message_count": [
            {"topic_metadata": {"name": t.name, "type": t.type, "serialization_format": MessageEncoding.CDR,
                                "offered_qos_profiles": t.qos_profiles, "type_description_hash": t.type_hash},
             "message_count": t.count}
            for t in topics
        ],
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [mcap],
        "files": [{"path": mcap, "starting_time": {"nanoseconds_since_epoch": start_ns},
                   "duration": {"nanoseconds": duration}, "message_count": total}],
        "custom_data": {str(k): str(v) for k, v in (custom_data or {}).items()},
        "ros_distro": "jazzy",
    }}
    with atomic_write(bag / METADATA_FILE) as fh:
        dump_yaml(doc, fh)
