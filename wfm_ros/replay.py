"""Replay a protocol through the ROS nodes and record it: the product's main job.

Starts three processes (launch-free): `muscle_node` following /clock, `bag_recorder`,
and `ramp_protocol_node` driving /clock in lockstep; waits for the protocol to end,
then stops the recorder and the muscle node with SIGTERM (the recorder finalises the
bag). DDS stays on this machine (wfm_ros.runtime.network.confine, inherited by the nodes).

The nodes die with the replay (PR_SET_PDEATHSIG: a replay killed outright leaves no
orphans), and SIGTERM or SIGINT of the replay stops them in order, the protocol first
and the recorder last, so that the bag is finalised and says which trials it holds
whole. Each node's output goes to the --log file (a temporary one otherwise); when a
node fails, its last error line is what the replay reports. A bag folder that exists is
refused before any node starts, and a replay that fails before recording anything
leaves no bag behind.

  python -m wfm_ros.replay --model wfm-linear --params parameter_sets/fitted/SET.yaml \\
      --protocol protocols/herzog_leonard_2002_fig7.yaml --bag bags/NAME
"""

from __future__ import annotations

import argparse
import os
import re
import shutil
import signal
import sys
import time
from dataclasses import dataclass
from pathlib import Path

from wfm_core.progress import progress as progress_bar
from wfm_core.protocols import load_protocol
from wfm_ros.runtime.child_processes import NodeOutput, params_file_for, start_node, stop_process
from wfm_ros.runtime.network import confine, refusal
from wfm_ros.runtime.paths import resolve_config

# The protocol's samples, the node's outputs (all three forces and the inputs used, per
# muscle, in one record), the trial markers, time and the node's health. The muscle
# node's per-muscle scalar topics are off in a replay: they repeat what /states holds.
RECORDED_TOPICS = ["/inputs_stamped", "/states", "/trial_marker", "/clock", "/diagnostics"]
# The bag's JointState topics, for plotting tools, are made by the recorder from /states
# (wfm_ros.recorder_node): published by the muscle node as well, they would be three
# more messages a sample through DDS, and the recorder could not keep the pace.
RECORDS_FOR_PLOTTING = "/states"


@dataclass
class ReplayResult:
    bag: Path
    trials: list[str]  # trial ids, in replay order
    trial_seconds: float  # simulated time of the trials replayed [s]
    replay_s: float  # wall time from the first trial's start to the protocol's end [s]
    total_s: float  # wall time of the whole call: start-up, replay, shutdown [s]

    @property
    def speed(self) -> float:
        """Simulated seconds per wall second while replaying."""
        return self.trial_seconds / self.replay_s if self.replay_s > 0 else float("nan")


TRIAL_LINE = re.compile(r"trial (\S+) \(.*?, ([0-9.eE+-]+) s, (\d+) samples\)")
# The recorder's JointState topic made from /states: one message per sample recorded.
SAMPLES_TOPIC = "/muscle_states"


def _trial_progress(progress, seen: list[tuple[float, str, float, int]], done: list[float]):
    """A line handler for the protocol node's output: notes when each trial starts."""
    def on_line(line: str) -> None:
        now = time.perf_counter()
        match = TRIAL_LINE.search(line)
        if match:
            if progress is not None and seen:
                progress.update(1)
            seen.append((now, match.group(1), float(match.group(2)), int(match.group(3))))
            if progress is not None:
                progress.set_postfix_str(f"trial {match.group(1)}")
        elif "replayed" in line:
            done.append(now)
            if progress is not None and seen:
                progress.update(1)
    return on_line


# A muscle node that dies during a replay is started again this many times at most.
MAX_RESTARTS = 3


class RecordingFailed(RuntimeError):
    def __init__(self, code: int | None):
        super().__init__(f"bag_recorder exited with {code}")
        self.code = code


class ReplayStopped(Exception):
    """The replay was asked to stop (SIGTERM, SIGINT): the nodes are stopped in order."""

    def __init__(self, signum: int):
        super().__init__(signal.Signals(signum).name)
        self.signum = signum


def _stop_all(nodes: dict[str, NodeOutput]) -> dict[str, int]:
    """Stop the nodes in order: the protocol node (no more samples), the muscle node,
    then the recorder (it finalises the bag with what came)."""
    order: list[str] = [n for n in ("ramp_protocol_node", "muscle_node", "bag_recorder") if n in nodes]
    codes = {name: stop_process(nodes[name].proc) for name in order}
    for node in nodes.values():
        node.join()
    return codes


def _check_bag_target(bag: str) -> None:
    """Refuse, before any node starts, a bag folder that exists with something in it, or
    one whose parent folder is missing or not writable."""
    path = Path(bag)
    if path.exists() and (not path.is_dir() or any(path.iterdir())):
        raise RuntimeError(f"{bag}: exists; a replay writes a new bag and never overwrites one (choose another "
                           "--bag)")
    parent = path.parent if str(path.parent) else Path(".")
    if not parent.is_dir() or not os.access(parent, os.W_OK | os.X_OK):
        raise RuntimeError(f"{parent}: no such folder or not writable (to write the bag {path.name} in)")


def _nothing_recorded(bag: str) -> bool:
    """Whether the bag holds no recorded message (a replay that failed at its start)."""
    from wfm_core.bags import BagError, read_bag

    try:
        return not read_bag(bag).scan.messages
    except BagError:
        return not any(p.suffix == ".mcap" and p.stat().st_size > 0 for p in Path(bag).glob("*"))


def _recording_report(bag: str, code: int | None, log_path: str | None) -> str:
    """Why the recording failed, and which trials the bag holds whole all the same."""
    from wfm_core.bags import BagError
    from wfm_core.bags.score import trial_report

    why = "the disk filled or a write failed" if code == 3 else f"it exited with {code}"
    try:
        whole, incomplete = trial_report(bag)
    except BagError as exc:
        return f"bag_recorder stopped ({why}); the bag cannot be read: {exc}"
    parts = [f"bag_recorder stopped ({why})" + (f", log: {log_path}" if log_path else ""),
             f"recorded whole: {', '.join(whole) or 'none'}"]
    if incomplete:
        parts.append("incomplete: " + "; ".join(f"{t} ({', '.join(p)})" for t, p in incomplete))
    parts.append(f"`wfm bag-recover {bag}` makes what was written readable")
    return "; ".join(parts)


def replay(model: str, params: str, protocol: str, bag: str, trials: list[str] | None = None,
           log_path: str | None = None, timeout_s: float = 1800.0, topics: list[str] | None = None,
           samples_per_message: int = 100, messages_in_flight: int = 4, progress: bool = False) -> ReplayResult:
    """Run the replay; returns the bag folder and timings. Raises RuntimeError if a node
    failed. `samples_per_message` and `messages_in_flight`: ramp_protocol_node's
    batching (1 and 1 is the lockstep of one sample per round trip). `progress`: a bar
    with an ETA on stderr, one step per trial."""
    problems, _ = confine()  # the nodes it starts inherit the confined environment
    if problems:
        raise RuntimeError(refusal("replay", problems))
    recorded = topics or RECORDED_TOPICS
    params_file = params_file_for(_replay_parameters(model, params, protocol, bag, trials, recorded,
                                                     samples_per_message, messages_in_flight))
    total = len(trials) if trials else len(load_protocol(resolve_config(protocol)).trials)
    _check_bag_target(bag)
    created = not Path(bag).exists()
    log = open(log_path, "w") if log_path else None  # noqa: SIM115
    bar = progress_bar(total, "replay", "trial", enabled=progress)
    nodes: dict[str, NodeOutput] = {}
    seen: list[tuple[float, str, float, int]] = []
    done: list[float] = []
    start = time.perf_counter()
    codes: dict[str, int] = {}
    failure: str | None = None
    finished = False
    try:
        nodes["muscle_node"] = start_node("wfm_ros.muscle_node", "muscle_node", params_file, log)
        nodes["bag_recorder"] = start_node("wfm_ros.recorder_node", "bag_recorder", params_file, log)
        nodes["ramp_protocol_node"] = start_node("wfm_ros.ramp_protocol_node", "ramp_protocol_node", params_file, log,
                                             _trial_progress(bar, seen, done))
        ramp_code, restarts = _watch_nodes(nodes, params_file, log, bar, timeout_s)
        finished = ramp_code == 0
    except RecordingFailed as exc:
        codes = _stop_all(nodes)
        failure = _recording_report(bag, exc.code, log_path)
    except ReplayStopped as exc:
        codes = _stop_all(nodes)
        failure = _stopped_report(bag, exc, codes.get("bag_recorder"), log_path)
    finally:
        codes = codes or _stop_all(nodes)
        bar.close()
        if log is not None:
            log.close()
        os.unlink(params_file)
        if not finished and created and Path(bag).exists() and _nothing_recorded(bag):
            shutil.rmtree(bag, ignore_errors=True)  # a failure before any record: nothing left behind
    if failure is not None:
        raise RuntimeError(failure)
    if ramp_code != 0:
        raise RuntimeError(f"ramp_protocol_node exited with {ramp_code}: {nodes['ramp_protocol_node'].last_error()}")
    if codes.get("bag_recorder") != 0:
        raise RuntimeError(_recording_report(bag, codes.get("bag_recorder"), log_path))
    if restarts == 0 and RECORDS_FOR_PLOTTING in recorded:  # after a restart the gap is marked, and said above
        _check_recorded_whole(bag, sum(n for *_, n in seen), log_path)
    replay_s = (done[0] if done else time.perf_counter()) - (seen[0][0] if seen else start)
    return ReplayResult(Path(bag), [tid for _, tid, *_ in seen], sum(d for _, _, d, _ in seen), replay_s,
                        time.perf_counter() - start)


def _replay_parameters(model: str, params: str, protocol: str, bag: str, trials: list[str] | None,
                       recorded: list[str], samples_per_message: int,
                       messages_in_flight: int) -> dict[str, dict[str, object]]:
    """The three nodes' parameters (ROS 2 parameter file layout, by node name)."""
    ramp = {"protocol": protocol, "parameter_set": params, "drive_clock": True, "lockstep_topic": "states",
            "expected_subscribers": 2, "samples_per_message": samples_per_message,
            "messages_in_flight": messages_in_flight}
    if trials:
        ramp["trials"] = trials
    return {
        "muscle_node": {"model": model, "parameter_set": params, "use_sim_time": True, "per_muscle_topics": False,
                        "joint_state_topics": False},
        # The protocol and muscle nodes stop first: what the recorder holds then is a
        # finite backlog, written whole within the 20 s a process is given to stop.
        "bag_recorder": {"output": str(bag), "topics": recorded, "use_sim_time": True, "stop_drain_s": 15.0,
                         "joint_states_from": RECORDS_FOR_PLOTTING if RECORDS_FOR_PLOTTING in recorded else "",
                         "custom_data": [f"wfm.model={model}", f"wfm.parameter_set={params}",
                                         f"wfm.protocol={protocol}"]},
        "ramp_protocol_node": ramp,
    }


def _watch_nodes(nodes: dict[str, NodeOutput], params_file: str, log, bar, timeout_s: float) -> tuple[int, int]:
    """Until the protocol node ends: a muscle node that dies is restarted (the protocol
    node marks the gap and resends what was not answered), up to MAX_RESTARTS times; a
    node that refused its settings, a recorder that died, or the timeout raise.
    Returns the protocol node's exit code and the restarts."""
    deadline = time.monotonic() + timeout_s
    restarts = 0
    while nodes["ramp_protocol_node"].proc.poll() is None:
        muscle = nodes["muscle_node"]
        if muscle.proc.poll() is not None:
            if muscle.proc.returncode == 2:  # it refused its settings: a restart would refuse them again
                raise RuntimeError(f"muscle_node refused to start: {muscle.last_error()}")
            if restarts == MAX_RESTARTS:
                raise RuntimeError(f"muscle_node exited {restarts + 1} times during the replay; the last time: "
                                   f"{muscle.last_error()}")
            restarts += 1
            bar.write(f"replay: muscle_node exited with {muscle.proc.returncode} ({muscle.last_error()}); "
                      f"restarting it ({restarts} of {MAX_RESTARTS}); the trial under way is marked with a gap")
            nodes["muscle_node"] = start_node("wfm_ros.muscle_node", "muscle_node", params_file, log)
        recorder = nodes["bag_recorder"]
        if recorder.proc.poll() is not None:
            if recorder.proc.returncode == 2:
                raise RuntimeError(f"bag_recorder refused to start: {recorder.last_error()}")
            raise RecordingFailed(recorder.proc.returncode)
        if time.monotonic() > deadline:
            raise RuntimeError(f"replay did not finish within {timeout_s:g} s")
        time.sleep(0.05)
    return nodes["ramp_protocol_node"].proc.returncode, restarts


def _check_recorded_whole(bag: str, samples_sent: int, log_path: str | None) -> None:
    """Raise unless the bag holds every sample sent. metadata.yaml's count of the
    per-sample topic settles it at once; when it disagrees (or the recorder made no such
    topic), the bag is read and the trials not whole are named."""
    from wfm_core.bags.layout import BagError, read_metadata
    from wfm_core.bags.score import trial_report

    try:
        entries = read_metadata(Path(bag)).get("topics_with_message_count")
        counts = {t["topic_metadata"].get("name"): t.get("message_count")
                  for t in (entries if isinstance(entries, list) else [])
                  if isinstance(t, dict) and isinstance(t.get("topic_metadata"), dict)}
        if counts.get(SAMPLES_TOPIC) == samples_sent:
            return
        whole, incomplete = trial_report(bag)
    except BagError as exc:
        raise RuntimeError(f"{bag}: recorded, but cannot be checked: {exc}") from None
    if incomplete:
        raise RuntimeError(f"{bag}: the bag does not hold every sample sent: "
                           + "; ".join(f"{t} ({', '.join(p)})" for t, p in incomplete)
                           + (f"; recorded whole: {', '.join(whole)}" if whole else "")
                           + (f" (log: {log_path})" if log_path else ""))


def _stopped_report(bag: str, stop: ReplayStopped, recorder_code: int | None, log_path: str | None) -> str:
    """What a replay asked to stop leaves: the bag finalised, and which trials it holds."""
    from wfm_core.bags import BagError
    from wfm_core.bags.score import trial_report

    try:
        whole, incomplete = trial_report(bag)
    except BagError as exc:
        return f"stopped by {stop}; the bag cannot be read: {exc}"
    finalised = "finalised" if (Path(bag) / "metadata.yaml").exists() else \
        f"not finalised (bag_recorder exited {recorder_code}; `wfm bag-recover {bag}`)"
    parts = [f"stopped by {stop}; {bag} {finalised}", f"recorded whole: {', '.join(whole) or 'none'}"]
    if incomplete:
        parts.append("incomplete: " + "; ".join(f"{t} ({', '.join(p)})" for t, p in incomplete))
    return "; ".join(parts)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", required=True)
    parser.add_argument("--params", required=True, help="parameter set (path, or relative to config/)")
    parser.add_argument("--protocol", required=True, help="protocol file (path, or relative to config/)")
    parser.add_argument("--bag", required=True, help="bag folder to create")
    parser.add_argument("--trial", action="append", help="replay only this trial id (repeatable)")
    parser.add_argument("--log", help="file for the muscle node's and recorder's output")
    parser.add_argument("--topics", nargs="+", help=f"topics to record (default: {' '.join(RECORDED_TOPICS)}); "
                        "/inputs_stamped, /states and /trial_marker are needed by the replay and bag-eval")
    parser.add_argument("--samples-per-message", type=int, default=100,
                        help="samples in one inputs_stamped batch (default 100: 0.1 s at 1 kHz)")
    parser.add_argument("--in-flight", type=int, default=4,
                        help="batches sent before the muscle's record of the oldest is back (default 4)")
    args = parser.parse_args(argv)

    stopping: list[int] = []

    def stop(signum, frame) -> None:
        if not stopping:  # the first signal stops the replay; the nodes are then stopped in order
            stopping.append(signum)
            raise ReplayStopped(signum)

    previous = {signum: signal.signal(signum, stop) for signum in (signal.SIGTERM, signal.SIGINT)}
    try:
        result = replay(args.model, args.params, args.protocol, args.bag, args.trial, args.log, topics=args.topics,
                        samples_per_message=args.samples_per_message, messages_in_flight=args.in_flight,
                        progress=True)
    except (RuntimeError, OSError, ValueError) as exc:
        print(f"replay: error: {exc}", file=sys.stderr)
        return 2
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler)
    print(f"replay: recorded {result.bag}: {len(result.trials)} trials, {result.trial_seconds:.1f} s simulated in "
          f"{result.replay_s:.1f} s ({result.speed:.1f}x real time; {result.total_s:.1f} s with start-up)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
