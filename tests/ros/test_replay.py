"""End to end, launch-free: ramp_protocol_node + muscle_node + bag_recorder on a short
protocol, the bag checked against the wfm_core driver, two independent readers and
rosbag2's metadata format; SIGKILL recovery; a bad protocol refused before publishing."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

from tests.helpers import CONFIG, HL_FILES, ROOT
from tests.helpers.ros import require_local_discovery, ros_context, spinning, wait_for_subscribers

rclpy = pytest.importorskip("rclpy")
pytest.importorskip("mcap_ros2")
from rclpy.node import Node  # noqa: E402
from std_msgs.msg import Float64, String  # noqa: E402

from wfm_core import bags  # noqa: E402
from wfm_core.driver import run_protocol  # noqa: E402
from wfm_core.models import make_model  # noqa: E402
from wfm_core.parameters import load_parameter_set  # noqa: E402
from wfm_core.protocols import load_protocol  # noqa: E402
from wfm_core.safe_io import dump_yaml  # noqa: E402
from wfm_ros.replay import replay  # noqa: E402

FITTED = "parameter_sets/fitted/wfm-exp_parallel.yaml"
SHORT_PROTOCOL = {
    "name": "short_test", "description": "two short trials for the end-to-end test",
    "sample_rate": {"value": 1000.0, "unit": "Hz"}, "rest_between_trials": {"value": 0.2, "unit": "s"},
    "trials": [
        {"id": "iso", "kind": "isometric", "duration": {"value": 0.6, "unit": "s"},
         "start_length_change": {"value": 2.0, "unit": "mm"},
         "stimulation": {"start": {"value": 0.05, "unit": "s"}, "end": {"value": 0.5, "unit": "s"},
                         "activation": 1.0}, "ramps": []},
        {"id": "stretch", "kind": "active_stretch", "duration": {"value": 0.6, "unit": "s"},
         "start_length_change": {"value": 0.0, "unit": "mm"},
         "stimulation": {"start": {"value": 0.05, "unit": "s"}, "end": {"value": 0.5, "unit": "s"},
                         "activation": 1.0},
         "ramps": [{"start": {"value": 0.2, "unit": "s"}, "velocity": {"value": 20.0, "unit": "mm/s"},
                    "end_length_change": {"value": 2.0, "unit": "mm"}}]},
    ],
}
FORCE_TOLERANCE_N = 1e-9  # same step on the same inputs: rounding only


@pytest.fixture(scope="module")
def short_protocol(tmp_path_factory):
    path = tmp_path_factory.mktemp("protocol") / "short.yaml"
    path.write_text(dump_yaml(SHORT_PROTOCOL))
    load_protocol(path)  # a valid protocol
    return path


@pytest.fixture(scope="module")
def replay_bag(short_protocol, tmp_path_factory):
    require_local_discovery()
    bag = tmp_path_factory.mktemp("bags") / "short"
    log = tmp_path_factory.mktemp("logs") / "replay.log"
    replay("wfm-exp", FITTED, str(short_protocol), str(bag), log_path=str(log), timeout_s=300)
    return bag


def test_replay_records_the_drivers_forces(replay_bag, short_protocol):
    model = make_model("wfm-exp", load_parameter_set(CONFIG / FITTED))
    expected = {run.trial.id: run for run in run_protocol(model, load_protocol(short_protocol))}
    markers = {m["trial"]: m for m in bags.trial_markers(replay_bag)}
    assert set(markers) == {"iso", "stretch"}
    assert markers["stretch"]["kind"] == "active_stretch" and markers["stretch"]["speed_mm_s"] == 20.0
    series = bags.state_series(replay_bag, "/states")
    for trial_id, run in expected.items():
        m = markers[trial_id]
        inside = (series["time"] >= m["start_s"] - 1e-9) & (series["time"] <= m["end_s"] + 1e-9)
        assert inside.sum() == run.time.size  # every sample of the trial, once
        np.testing.assert_allclose(series["time"][inside] - m["start_s"], run.time, atol=1e-9)
        np.testing.assert_array_equal(series["length"][inside], run.length)
        np.testing.assert_allclose(series["force"][inside], run.outputs["total_force"], rtol=0, atol=FORCE_TOLERANCE_N)
        np.testing.assert_allclose(series["titin_force"][inside], run.outputs["titin_force"], rtol=0,
                                   atol=FORCE_TOLERANCE_N)
    assert series["force"].max() > 10.0


def _raw_state_samples(bag) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Every sample of every /states record in the order recorded, nothing merged."""
    from wfm_core.bags.records import STATE_COLUMNS, TIME_OFFSET, decode_samples, stamp_seconds

    times, cols = [], {c: [] for c in STATE_COLUMNS}
    for _topic, _t, msg in bags.read_messages(bag, ["/states"]):
        per_sample, columns = decode_samples(msg)
        times.append(stamp_seconds(msg.header.stamp) + per_sample[TIME_OFFSET])
        for c in STATE_COLUMNS:
            cols[c].append(columns[c][:, 0])
    return np.concatenate(times), {c: np.concatenate(v) for c, v in cols.items()}


def test_each_sample_is_recorded_once_with_no_record_before_a_reset(replay_bag):
    """No trial starts with a second record at its first stamp (the state before the
    reset): the raw records' sample times rise strictly through the whole bag."""
    times, cols = _raw_state_samples(replay_bag)
    assert (np.diff(times) > 0).all()
    for m in bags.trial_markers(replay_bag):
        first = np.flatnonzero(np.abs(times - m["start_s"]) < 1e-6)
        assert first.size == 1, m["trial"]


def test_joint_state_topics_carry_every_sample_as_the_records_do(replay_bag):
    """What Foxglove and PlotJuggler plot (sensor_msgs/JointState, one message per
    sample, stamped with the sample's time) is the records' numbers, sample for sample."""
    times, cols = _raw_state_samples(replay_bag)
    got: dict[str, list] = {}
    for topic, _t, msg in bags.read_messages(replay_bag, ["/muscle_states", "/muscle_forces", "/muscle_activation"]):
        got.setdefault(topic, []).append(msg)
    assert set(got) == {"/muscle_states", "/muscle_forces", "/muscle_activation"}
    for topic, msgs in got.items():
        stamps = np.array([m.header.stamp.sec + m.header.stamp.nanosec * 1e-9 for m in msgs])
        np.testing.assert_allclose(stamps, times, rtol=0, atol=1e-9, err_msg=topic)
    states, forces, activation = got["/muscle_states"], got["/muscle_forces"], got["/muscle_activation"]
    assert list(states[0].name) == ["muscle"] and list(forces[0].name) == ["muscle/titin", "muscle/ce"]
    np.testing.assert_array_equal([m.position[0] for m in states], cols["length"])
    np.testing.assert_array_equal([m.effort[0] for m in states], cols["force"])
    np.testing.assert_array_equal([list(m.effort) for m in forces],
                                  np.column_stack([cols["titin_force"], cols["ce_force"]]))
    np.testing.assert_array_equal([m.position[0] for m in activation], cols["activation"])
    assert len(states[0].velocity) == 0 and len(forces[0].position) == 0  # empty: not a value


def test_the_shipped_plot_layouts_name_what_a_replay_bag_holds(replay_bag):
    """config/layouts: every Foxglove message path and PlotJuggler curve names a topic,
    joint and field present in a replay bag."""
    import xml.etree.ElementTree as ET

    messages = {}
    for topic, _t, msg in bags.read_messages(replay_bag, ["/muscle_states", "/muscle_forces", "/muscle_activation"]):
        messages.setdefault(topic, msg)
    layout = json.loads((CONFIG / "layouts" / "foxglove_replay.json").read_text())
    paths = [p["value"] for panel in layout["configById"].values() for p in panel.get("paths", [])]
    assert len(paths) >= 5
    for path in paths:
        topic, _, field = path.partition(".")
        name, _, index = field.rstrip("]").partition("[")
        assert topic in messages, path
        assert int(index) < len(getattr(messages[topic], name)), path
    panels = {p["timestampMethod"] for panel in layout["configById"].values() for p in panel.get("paths", [])}
    assert panels == {"headerStamp"}  # the sample's time, not when the recorder heard it
    curves = [c.get("name") for c in ET.parse(CONFIG / "layouts" / "plotjuggler_replay.xml").iter("curve")]
    assert len(curves) >= 5
    for curve in curves:
        topic = "/" + curve.split("/")[1]
        joint, field = curve[len(topic) + 1:].rsplit("/", 1)
        msg = messages[topic]
        assert joint in msg.name and len(getattr(msg, field)) == len(msg.name), curve


def test_two_independent_readers_agree(replay_bag):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory
    from rosbags.highlevel import AnyReader

    by_mcap: dict[str, list] = {}
    with open(bags.bag_file(replay_bag), "rb") as fh:
        for _s, channel, message, decoded in make_reader(fh, decoder_factories=[DecoderFactory()]) \
                .iter_decoded_messages():
            by_mcap.setdefault(channel.topic, []).append((message.log_time, _content(channel.topic, decoded)))
    by_rosbags: dict[str, list] = {}
    with AnyReader([replay_bag]) as reader:
        for connection, timestamp, raw in reader.messages():
            msg = reader.deserialize(raw, connection.msgtype)
            by_rosbags.setdefault(connection.topic, []).append((timestamp, _content(connection.topic, msg)))
    assert set(by_mcap) == set(by_rosbags)
    for topic in by_mcap:
        assert sorted(by_mcap[topic], key=lambda x: x[0]) == sorted(by_rosbags[topic], key=lambda x: x[0]), topic
    assert len(by_mcap["/states"]) >= 1202 // 100  # batch records of 100 samples (two 601-sample trials)


def _content(topic: str, msg):
    """What two readers' decodings of a message must agree on."""
    if topic == "/trial_marker":
        return msg.data
    if topic in ("/states", "/inputs_stamped"):
        return (msg.header.stamp.sec, msg.header.stamp.nanosec, msg.width, bytes(msg.data))
    if topic == "/clock":
        return (msg.clock.sec, msg.clock.nanosec)
    if topic.startswith("/muscle_"):
        return (msg.header.stamp.sec, msg.header.stamp.nanosec, list(msg.name), list(msg.position), list(msg.effort))
    return None


def test_metadata_is_rosbag2_jazzy_version_9(replay_bag):
    from mcap.reader import make_reader

    info = yaml.safe_load((replay_bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["version"] == 9
    assert info["storage_identifier"] == "mcap"
    assert info["ros_distro"] == "jazzy"
    assert info["compression_format"] == "" and info["compression_mode"] == ""
    assert info["relative_file_paths"] == [f"{replay_bag.name}_0.mcap"]
    assert info["custom_data"]["wfm.model"] == "wfm-exp"  # what made the bag
    assert info["custom_data"]["wfm.parameter_set"] == FITTED
    assert [f["path"] for f in info["files"]] == info["relative_file_paths"]
    with open(replay_bag / info["relative_file_paths"][0], "rb") as fh:
        reader = make_reader(fh)
        header = reader.get_header()
        summary = reader.get_summary()
    assert header.profile == "ros2"
    stats = summary.statistics
    assert info["message_count"] == stats.message_count == info["files"][0]["message_count"]
    assert info["starting_time"]["nanoseconds_since_epoch"] == stats.message_start_time
    assert info["duration"]["nanoseconds"] == stats.message_end_time - stats.message_start_time
    counts = {summary.channels[c].topic: n for c, n in stats.channel_message_counts.items()}
    for entry in info["topics_with_message_count"]:
        meta = entry["topic_metadata"]
        assert set(meta) == {"name", "type", "serialization_format", "offered_qos_profiles", "type_description_hash"}
        assert entry["message_count"] == counts.get(meta["name"], 0)
        assert meta["serialization_format"] == "cdr"
        assert meta["type"].count("/msg/") == 1
        assert meta["type_description_hash"].startswith("RIHS01_")
        assert meta["offered_qos_profiles"], meta["name"]
        for qos in meta["offered_qos_profiles"]:
            assert set(qos) == {"history", "depth", "reliability", "durability", "deadline", "lifespan",
                                "liveliness", "liveliness_lease_duration", "avoid_ros_namespace_conventions"}
            assert qos["reliability"] in ("reliable", "best_effort")
    for channel in summary.channels.values():
        assert channel.message_encoding == "cdr"
        assert summary.schemas[channel.schema_id].encoding == "ros2msg"
        assert "offered_qos_profiles" in channel.metadata


def test_bag_eval_gives_wfm_evaluates_numbers(tmp_path):
    """The committed example bag (HL 7A/50 and 7A/44 replayed through ROS) scored by
    `wfm bag-eval` gives what `wfm evaluate` gives for the same model, parameters and
    protocol: the same metrics code on the same forces."""
    if not HL_FILES:
        pytest.skip("Herzog & Leonard data not found")
    bag = ROOT / "bags" / "example_hl2002_7A50"
    data = [str(p) for p in HL_FILES if p.name.endswith("7A.csv")]
    wfm = [sys.executable, "-m", "wfm_core.cli"]
    from_bag = json.loads(subprocess.run([*wfm, "bag-eval", str(bag), "--data", *data, "--json"], check=True,
                                         capture_output=True, text=True).stdout)
    offline = json.loads(subprocess.run(
        [*wfm, "evaluate", "--model", "wfm-exp", "--params", str(CONFIG / FITTED), "--data", *data,
         "--protocol", str(CONFIG / "protocols" / "herzog_leonard_2002_fig7.yaml"), "--json"],
        check=True, capture_output=True, text=True).stdout)
    offline_rows = {r["trial"]: r for r in offline["trials"]}
    assert {r["trial"] for r in from_bag["trials"]} == {"7A/50", "7A/44"}
    for row in from_bag["trials"]:
        ref = offline_rows[row["trial"]]
        for key in ("r2_stretch", "r2_hold", "r2_stimulated", "fe_measured_N", "fe_simulated_N"):
            if ref[key] is None:
                assert row[key] is None
            else:
                assert row[key] == pytest.approx(ref[key], abs=1e-9), (row["trial"], key)
    assert from_bag["trials"][1]["fe_simulated_N"] is not None


def test_sigkill_of_the_recorder_loses_at_most_a_second(tmp_path):
    bag = tmp_path / "killed"
    env = dict(os.environ)
    recorder = subprocess.Popen([sys.executable, "-m", "wfm_ros.recorder_node", "--ros-args", "-p",
                                 f"output:={bag}", "-p", "topics:=[/kill_test]"], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    try:
        with ros_context() as ctx:
            node = Node("kill_test_publisher", context=ctx)
            pub = node.create_publisher(Float64, "/kill_test", 100)
            with spinning(ctx, node):
                wait_for_subscribers(pub, timeout=30.0)
                sent = []
                t_end = time.monotonic() + 3.0
                while time.monotonic() < t_end:
                    sent.append(time.time_ns())
                    pub.publish(Float64(data=float(len(sent))))
                    time.sleep(0.001)
                killed_at = time.time_ns()
                recorder.send_signal(signal.SIGKILL)
                recorder.wait(timeout=10)
    finally:
        if recorder.poll() is None:
            recorder.kill()
    assert not (bag / "metadata.yaml").exists()
    with pytest.raises(bags.BagError, match="bag-recover"):
        bags.bag_file(bag)
    result = subprocess.run([sys.executable, "-m", "wfm_core.cli", "bag-recover", str(bag)], capture_output=True,
                            text=True)
    assert result.returncode == 0, result.stderr
    values = [(t, msg.data) for _topic, t, msg in bags.read_messages(bag, ["/kill_test"])]
    assert values, "nothing recovered"
    last_time, last_value = values[-1]
    print(f"SIGKILL: {len(sent)} sent, {len(values)} recovered, last {(killed_at - last_time) * 1e-6:.0f} ms "
          "before the kill")
    assert killed_at - last_time < 1.0e9  # data up to less than a second before the kill
    assert [v for _, v in values] == [float(i + 1) for i in range(len(values))]  # no gaps before the cut
    assert last_value <= len(sent)
    assert (bag / f"{bag.name}_0.mcap.truncated").exists()  # the original is kept


def test_bad_protocol_is_refused_before_anything_is_published(tmp_path):
    bad = dict(SHORT_PROTOCOL, sample_rate={"value": -5.0, "unit": "Hz"})
    path = tmp_path / "bad.yaml"
    path.write_text(dump_yaml(bad))
    with ros_context() as ctx:
        node = Node("bad_protocol_listener", context=ctx)
        heard: list = []
        node.create_subscription(String, "/trial_marker", heard.append, 10)
        node.create_subscription(Float64, "/activation", heard.append, 10)
        with spinning(ctx, node):
            result = subprocess.run([sys.executable, "-m", "wfm_ros.ramp_protocol_node", "--ros-args", "-p",
                                     f"protocol:={path}"], capture_output=True, text=True, timeout=60)
            publishers_seen = node.count_publishers("/trial_marker") + node.count_publishers("/activation")
    assert result.returncode == 2
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and str(path) in lines[0] and "sample_rate" in lines[0], result.stderr
    assert "Traceback" not in result.stderr
    assert heard == [] and publishers_seen == 0


def test_bag_commands_refuse_broken_bags_with_one_line(tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    for command in (["bag-info", str(empty)], ["bag-eval", str(empty), "--data", "x.csv"],
                    ["bag-info", str(tmp_path / "missing")]):
        result = subprocess.run([sys.executable, "-m", "wfm_core.cli", *command], capture_output=True, text=True)
        assert result.returncode == 2
        assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr


def test_the_shipped_protocol_node_configuration_loads():
    """With nobody to replay to it waits, then gives up (exit 1): the file, its protocol
    and parameter set all loaded (a bad one exits 2 at once)."""
    require_local_discovery()
    result = subprocess.run([sys.executable, "-m", "wfm_ros.ramp_protocol_node", "--ros-args", "--params-file",
                             str(CONFIG / "nodes" / "ramp_protocol_node.yaml"), "-p", "start_timeout_s:=1.0"],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 1, result.stdout + result.stderr
    assert "timed out waiting for the muscle node" in result.stdout + result.stderr


@pytest.mark.parametrize("setting", ["samples_per_message:=0", "expected_subscribers:=0",
                                     "response_timeout_s:=-1.0"])
def test_the_protocol_node_refuses_a_setting_out_of_its_range(setting):
    """Its settings carry descriptors with ranges, as muscle_node's do: one line, exit 2."""
    require_local_discovery()
    result = subprocess.run([sys.executable, "-m", "wfm_ros.ramp_protocol_node", "--ros-args", "-p", setting],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 2, result.stderr
    name = setting.split(":=")[0]
    assert f"Parameter {name} out of range" in result.stderr and len(result.stderr.strip().splitlines()) == 1


def test_the_shipped_node_configurations_agree():
    """config/nodes/: the protocol node anchors its lengths on the muscle node's own
    parameter set (two sets with different reference lengths gave 0.99 N peaks)."""
    import yaml

    from wfm_core.parameters import load_parameter_set

    nodes = CONFIG / "nodes"
    muscle = yaml.safe_load((nodes / "muscle_node.yaml").read_text())["muscle_node"]["ros__parameters"]
    ramp = yaml.safe_load((nodes / "ramp_protocol_node.yaml").read_text())["ramp_protocol_node"]["ros__parameters"]
    assert ramp["parameter_set"] == muscle["parameter_set"]
    assert ramp["muscles"] == muscle["muscles"]
    assert load_parameter_set(CONFIG / muscle["parameter_set"]).options["wfm_topology"] == "parallel"


def _children(pattern: str) -> list[int]:
    out = subprocess.run(["pgrep", "-P", str(os.getpid()), "-f", pattern], capture_output=True, text=True).stdout
    return [int(p) for p in out.split()]


def test_the_replay_restarts_a_dead_muscle_node_and_marks_the_gap(short_protocol, tmp_path):
    """SIGKILL of the muscle node under the product's own replay: the replay starts it
    again, the protocol node marks a gap and goes on; bag-info names the gap and leaves
    what came after it out of the trial's peaks; bag-eval leaves that trial out."""
    import threading

    from wfm_core.bags.score import forces_table

    require_local_discovery()
    bag = tmp_path / "restarted"
    result: dict = {}

    def run() -> None:  # lockstep, one sample a round trip: slow enough to kill mid-trial
        result["replay"] = replay("wfm-exp", FITTED, str(short_protocol), str(bag), timeout_s=300,
                                  samples_per_message=1, messages_in_flight=1)

    worker = threading.Thread(target=run)
    worker.start()
    deadline = time.monotonic() + 60
    while not (bag.exists() and list(bag.glob("*.mcap")) and bags.mcap_path(bag).stat().st_size > 20_000):
        assert time.monotonic() < deadline, "the replay did not start"
        time.sleep(0.05)
    (pid,) = _children("wfm_ros.muscle_node")
    os.kill(pid, signal.SIGKILL)
    worker.join(timeout=300)
    assert "replay" in result, "the replay did not finish"
    markers = {m["trial"]: m for m in bags.trial_markers(bag)}
    gapped = [t for t, m in markers.items() if m.get("gaps_s")]
    assert len(gapped) == 1
    rows = {r["trial"]: r for r in forces_table(bag)}
    assert any("gap at" in p for p in rows[gapped[0]]["problems"])
    info = subprocess.run([sys.executable, "-m", "wfm_core.cli", "bag-info", str(bag), "--forces"],
                          capture_output=True, text=True, check=True).stdout
    assert "gap at" in info


def test_a_full_disk_stops_the_recorder_cleanly_and_the_replay_says_what_is_whole(short_protocol, tmp_path):
    """The bag on a 256 kB filesystem: the recorder stops writing when it is full and
    exits 3, the replay names the trials recorded whole, and the bag, copied to a disk
    with room, recovers everything up to the failed write."""
    if os.geteuid() != 0:
        pytest.skip("needs root to mount a small tmpfs")
    require_local_discovery()
    tiny = tmp_path / "tiny"
    tiny.mkdir()
    # Room for a few of the twelve trials (with the JointState topics the recorder makes,
    # about 40 kB each), not for all of them.
    if subprocess.run(["mount", "-t", "tmpfs", "-o", "size=256k", "tmpfs", str(tiny)]).returncode != 0:
        pytest.skip("cannot mount a tmpfs here")
    try:
        long_protocol = tmp_path / "long.yaml"
        doc = yaml.safe_load(short_protocol.read_text())
        doc["trials"] = [dict(t, id=f"{t['id']}{k}") for k in range(6) for t in doc["trials"]]
        long_protocol.write_text(dump_yaml(doc))
        log = tmp_path / "nodes.log"  # kept for a failure's diagnosis (it hung once in 300 s; 3-4 s is usual)
        with pytest.raises(RuntimeError) as failed:
            replay("wfm-exp", FITTED, str(long_protocol), str(tiny / "bag"), log_path=str(log), timeout_s=120)
        report = str(failed.value)
        assert "bag_recorder stopped (the disk filled" in report and "recorded whole:" in report, \
            report + "\n" + log.read_text()[-3000:]
        assert "Traceback" not in report
        copy = tmp_path / "bag"
        shutil.copytree(tiny / "bag", copy)
    finally:
        subprocess.run(["umount", str(tiny)])
    recovered = bags.recover_bag(copy)
    assert recovered.messages > 0
    whole = report.split("recorded whole: ")[1].split(";")[0].split(", ")
    assert whole != ["none"], report  # some trials fit before the disk filled
    markers = {m["trial"] for m in bags.trial_markers(copy)}
    assert set(whole) <= markers


def _long_protocol(short_protocol, tmp_path, copies: int = 6):
    doc = yaml.safe_load(short_protocol.read_text())
    doc["trials"] = [dict(t, id=f"{t['id']}{k}") for k in range(copies) for t in doc["trials"]]
    path = tmp_path / "long.yaml"
    path.write_text(dump_yaml(doc))
    return path


def _replay_process(protocol, bag, *extra):
    return subprocess.Popen([sys.executable, "-m", "wfm_ros.replay", "--model", "wfm-exp", "--params", FITTED,
                             "--protocol", str(protocol), "--bag", str(bag), "--samples-per-message", "1",
                             "--in-flight", "1", *extra], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _node_children(pid: int) -> list[int]:
    out = subprocess.run(["pgrep", "-P", str(pid)], capture_output=True, text=True).stdout
    return [int(p) for p in out.split()]


def _wait_for_trials(bag, count: int, timeout: float = 120.0) -> None:
    """Until the bag being written holds `count` trials whole (as far as it is flushed)."""
    from wfm_core.bags.score import trial_report

    deadline = time.monotonic() + timeout
    while True:
        try:
            if len(trial_report(bag)[0]) >= count:
                return
        except (bags.BagError, OSError, ValueError):
            pass
        assert time.monotonic() < deadline, "the replay did not get that far"
        time.sleep(0.2)


def test_sigterm_of_the_replay_stops_its_nodes_and_finalises_the_bag(short_protocol, tmp_path):
    """kill -TERM of python -m wfm_ros.replay mid-run: every node stops (none is left
    behind), the bag is finalised (metadata.yaml), and the report names exactly the
    trials the bag holds whole, as bag-info sees them."""
    from wfm_core.bags.score import trial_report

    require_local_discovery()
    bag = tmp_path / "stopped"
    proc = _replay_process(_long_protocol(short_protocol, tmp_path), bag)
    try:
        _wait_for_trials(bag, 3)
        children = _node_children(proc.pid)
        assert len(children) == 3
        proc.send_signal(signal.SIGTERM)
        _, err = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
    assert proc.returncode == 2 and "stopped by SIGTERM" in err and "finalised" in err, err
    assert "Traceback" not in err
    time.sleep(0.5)
    assert not [p for p in children if os.path.exists(f"/proc/{p}")], "nodes left behind"
    assert (bag / "metadata.yaml").exists()
    whole, incomplete = trial_report(bag)
    assert whole and f"recorded whole: {', '.join(whole)}" in err
    assert all(t not in whole for t, _ in incomplete)


def test_a_replay_killed_outright_leaves_no_node_behind(short_protocol, tmp_path):
    """SIGKILL of the replay (no handler runs): its nodes die with it (PR_SET_PDEATHSIG),
    and the bag it leaves is recovered by bag-recover."""
    require_local_discovery()
    bag = tmp_path / "killed"
    proc = _replay_process(_long_protocol(short_protocol, tmp_path), bag)
    try:
        _wait_for_trials(bag, 2)
        children = _node_children(proc.pid)
        assert len(children) == 3
        proc.kill()
        proc.wait(timeout=20)
    finally:
        if proc.poll() is None:
            proc.kill()
    deadline = time.monotonic() + 20
    while [p for p in children if os.path.exists(f"/proc/{p}")] and time.monotonic() < deadline:
        time.sleep(0.1)
    assert not [p for p in children if os.path.exists(f"/proc/{p}")], "nodes outlived the replay"
    if not (bag / "metadata.yaml").exists():
        assert bags.recover_bag(bag).messages > 0
    assert bags.trial_markers(bag)


def test_a_replay_whose_bag_misses_samples_is_not_reported_recorded(tmp_path):
    """The replay's last check: the example bag holds its trials whole and passes; the
    same bag with its last records and their JointStates left out (a recorder stopped
    behind its writers) is refused, naming the trial, instead of "recorded"."""
    from wfm_ros.replay import _check_recorded_whole

    example = ROOT / "bags" / "example_hl2002_7A50"
    markers = bags.trial_markers(example)
    sent = sum(m["samples"] for m in markers)
    _check_recorded_whole(str(example), sent, None)
    found = bags.read_bag(example)
    topics = {c.id: c.topic for c in found.scan.channels.values()}
    last_ns = max(m.log_time for m in found.scan.messages)
    short = tmp_path / "short"
    with bags.BagWriter(short) as out:
        for channel in found.scan.channels.values():
            schema = found.scan.schemas[channel.schema_id]
            out.add_topic(bags.TopicInfo(channel.topic, schema.name, schema.data.decode(), []))
        for m in found.scan.messages:
            if topics[m.channel_id] in ("/states", "/muscle_states") and m.log_time > last_ns - 2_000_000_000:
                continue  # the last 2 s never reached the bag
            out.write(topics[m.channel_id], m.data, m.log_time)
    last = max(markers, key=lambda m: m["start_s"])["trial"]
    with pytest.raises(RuntimeError, match=rf"does not hold every sample sent: {last} \(\d+ of \d+ samples"):
        _check_recorded_whole(str(short), sent, None)
