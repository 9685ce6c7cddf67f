"""Bags in the rosbag2 (Jazzy) format, without ROS: a folder with `metadata.yaml`
(version 9) and one unsplit `.mcap` (ros2 profile, CDR messages, ros2msg schemas),
written by our MCAP encoder (mcap_out) and read record by record with every CRC checked.

  records  the muscle-state record layout the node publishes and the analysis reads
  writer   BagWriter: append serialised messages, flush, close (summary, metadata)
  scan     an MCAP file read record by record, trusting nothing
  reader   messages, trial markers, state series and a summary, with damage named
  recover  a killed recorder's bag made whole, its original never touched
"""

from importlib import import_module

# Each name is loaded from its module on first use (PEP 562): a node that only needs
# the record layout (wfm_core.bags.records) does not pay for importing the mcap reader
# and writer at start-up, which its first force would wait for.
_FROM = {
    "layout": ("MARKER_TOPIC", "METADATA_FILE", "METADATA_VERSION", "BagError", "bag_file", "mcap_path"),
    "reader": ("BagScan", "BagSummary", "Damage", "bag_summary", "before_gap", "custom_data", "read_bag",
               "read_messages", "recorded_model", "series_of", "state_series", "trial_markers", "within_trial"),
    "recover": ("Recovery", "recover_bag"),
    "writer": ("BagWriter", "TopicInfo"),
}
_MODULE_OF = {name: module for module, names in _FROM.items() for name in names}

__all__ = sorted(_MODULE_OF)


def __getattr__(name: str):
    if name not in _MODULE_OF:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    value = getattr(import_module(f"{__name__}.{_MODULE_OF[name]}"), name)
    globals()[name] = value  # the next lookup is a plain attribute
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
