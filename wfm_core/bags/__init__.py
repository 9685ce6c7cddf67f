"""Bags in the rosbag2 (Jazzy) format, without ROS: a folder with `metadata.yaml`
(version 9) and one unsplit `.mcap` (ros2 profile, CDR messages, ros2msg schemas),
written with the `mcap` library and read record by record with every CRC checked.

  records  the muscle-state record layout the node publishes and the analysis reads
  writer   BagWriter: append serialised messages, flush, close (summary, metadata)
  scan     an MCAP file read record by record, trusting nothing
  reader   messages, trial markers, state series and a summary, with damage named
  recover  a killed recorder's bag made whole, its original never touched
"""

from wfm_core.bags.layout import MARKER_TOPIC, METADATA_FILE, METADATA_VERSION, BagError, bag_file, mcap_path
from wfm_core.bags.reader import (
    BagScan,
    BagSummary,
    Damage,
    bag_summary,
    before_gap,
    custom_data,
    read_bag,
    read_messages,
    recorded_model,
    series_of,
    state_series,
    trial_markers,
    within_trial,
)
from wfm_core.bags.recover import Recovery, recover_bag
from wfm_core.bags.writer import BagWriter, TopicInfo

__all__ = [
    "MARKER_TOPIC", "METADATA_FILE", "METADATA_VERSION", "BagError", "BagScan", "BagSummary", "BagWriter", "Damage",
    "Recovery", "TopicInfo", "bag_file", "bag_summary", "before_gap", "custom_data", "mcap_path", "read_bag",
    "read_messages", "recorded_model", "recover_bag", "series_of", "state_series", "trial_markers", "within_trial",
]
