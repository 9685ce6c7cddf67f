"""Replay a protocol through the ROS nodes and record it: the product's main job.

Starts three processes (launch-free): `muscle_node` following /clock, `bag_recorder`,
and `ramp_protocol_node` driving /clock in lockstep; waits for the protocol to end,
then stops the recorder and the muscle node with SIGTERM (the recorder finalises the
bag). The caller must have set the network rule (scripts/env.sh).

  python -m wfm_ros.replay --model wfm-exp --params parameter_sets/fitted/wfm-exp_parallel.yaml \\
      --protocol protocols/herzog_leonard_2002_fig7.yaml --bag bags/NAME
"""

from __future__ import annotations

import argparse
import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from wfm_core.progress import progress as progress_bar
from wfm_core.protocols import load_protocol
from wfm_ros.network import confine, refusal
from wfm_ros.paths import resolve_config

# The protocol's samples, the node's outputs (all three forces and the inputs used, per
# muscle, in one record), the trial markers, time and the node's health. The muscle
# node's per-muscle scalar topics are off in a replay: they repeat what /states holds.
RECORDED_TOPICS = ["/inputs_stamped", "/states", "/trial_marker", "/clock", "/diagnostics"]
# The bag's JointState topics, for plotting tools, are made by the recorder from /states
# (wfm_ros.recorder_node): published by the muscle node as well, they would be three
# more messages a sample through DDS, and the recorder could not keep the pace.
RECORDS_FOR_PLOTTING = "/states"


def _params_file(params: dict[str, dict]) -> str:
    """A --params-file for all three nodes (keys: node names)."""
    fh = tempfile.NamedTemporaryFile("w", suffix=".yaml", prefix="wfm_replay_", delete=False)
    for node, values in params.items():
        fh.write(f"{node}:\n  ros__parameters:\n")
        for k, v in values.items():
            fh.write(f"    {k}: {json.dumps(v)}\n")
    fh.close()
    return fh.name


def _start(module: str, params_file: str, log) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", module, "--ros-args", "--params-file", params_file],
                            stdout=log if log is not None else subprocess.DEVNULL, stderr=subprocess.STDOUT, text=True)


def _stop(proc: subprocess.Popen, timeout: float = 20.0) -> int:
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return proc.returncode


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


TRIAL_LINE = re.compile(r"trial (\S+) \(.*?, ([0-9.eE+-]+) s, \d+ samples\)")


def _follow(stream, log, progress, seen: list[tuple[float, str, float]], done: list[float]) -> None:
    """Pass the protocol node's output to `log`, and note when each trial starts."""
    for line in stream:
        if log is not None:
            log.write(line)
            log.flush()
        now = time.perf_counter()
        match = TRIAL_LINE.search(line)
        if match:
            if progress is not None and seen:
                progress.update(1)
            seen.append((now, match.group(1), float(match.group(2))))
            if progress is not None:
                progress.set_postfix_str(f"trial {match.group(1)}")
        elif "replayed" in line:
            done.append(now)
            if progress is not None and seen:
                progress.update(1)


# A muscle node that dies during a replay is started again this many times at most.
MAX_RESTARTS = 3


class RecordingFailed(RuntimeError):
    def __init__(self, code: int | None):
        super().__init__(f"bag_recorder exited with {code}")
        self.code = code


def _stop_all(procs: dict[str, subprocess.Popen]) -> None:
    for proc in reversed(list(procs.values())):
        _stop(proc)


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
    ramp = {"protocol": protocol, "parameter_set": params, "drive_clock": True, "lockstep_topic": "states",
            "expected_subscribers": 2, "samples_per_message": samples_per_message,
            "messages_in_flight": messages_in_flight}
    if trials:
        ramp["trials"] = trials
    params_file = _params_file({
        "muscle_node": {"model": model, "parameter_set": params, "use_sim_time": True, "per_muscle_topics": False,
                        "joint_state_topics": False},
        "bag_recorder": {"output": str(bag), "topics": recorded, "use_sim_time": True,
                         "joint_states_from": RECORDS_FOR_PLOTTING if RECORDS_FOR_PLOTTING in recorded else "",
                         "custom_data": [f"wfm.model={model}", f"wfm.parameter_set={params}",
                                         f"wfm.protocol={protocol}"]},
        "ramp_protocol_node": ramp,
    })
    total = len(trials) if trials else len(load_protocol(resolve_config(protocol)).trials)
    log = open(log_path, "w") if log_path else None  # noqa: SIM115
    bar = progress_bar(total, "replay", "trial", enabled=progress)
    procs = {}
    seen: list[tuple[float, str, float]] = []
    done: list[float] = []
    start = time.perf_counter()
    try:
        procs["muscle_node"] = _start("wfm_ros.muscle_node", params_file, log)
        procs["bag_recorder"] = _start("wfm_ros.recorder_node", params_file, log)
        procs["ramp_protocol_node"] = subprocess.Popen(
            [sys.executable, "-m", "wfm_ros.ramp_protocol_node", "--ros-args", "--params-file", params_file],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        follower = threading.Thread(target=_follow, args=(procs["ramp_protocol_node"].stdout, log, bar, seen, done),
                                    daemon=True)
        follower.start()
        deadline = time.monotonic() + timeout_s
        restarts = 0
        while procs["ramp_protocol_node"].poll() is None:
            if procs["muscle_node"].poll() is not None:
                # The protocol node marks the gap and resends what was not answered.
                if restarts == MAX_RESTARTS:
                    raise RuntimeError(f"muscle_node exited {restarts + 1} times during the replay"
                                       + (f" (log: {log_path})" if log_path else ""))
                restarts += 1
                bar.write(f"replay: muscle_node exited with {procs['muscle_node'].returncode}; restarting it "
                          f"({restarts} of {MAX_RESTARTS}); the trial under way is marked with a gap")
                procs["muscle_node"] = _start("wfm_ros.muscle_node", params_file, log)
            if procs["bag_recorder"].poll() is not None:
                raise RecordingFailed(procs["bag_recorder"].returncode)
            if time.monotonic() > deadline:
                raise RuntimeError(f"replay did not finish within {timeout_s:g} s")
            time.sleep(0.05)
        follower.join(timeout=10.0)
        ramp_code = procs["ramp_protocol_node"].returncode
    except RecordingFailed as exc:
        _stop_all(procs)
        raise RuntimeError(_recording_report(bag, exc.code, log_path)) from None
    finally:
        codes = {name: _stop(p) for name, p in reversed(list(procs.items()))}
        bar.close()
        if log is not None:
            log.close()
        os.unlink(params_file)
    if ramp_code != 0:
        raise RuntimeError(f"ramp_protocol_node exited with {ramp_code}" + (f" (log: {log_path})" if log_path else ""))
    if codes.get("bag_recorder") != 0:
        raise RuntimeError(_recording_report(bag, codes.get("bag_recorder"), log_path))
    replay_s = (done[0] if done else time.perf_counter()) - (seen[0][0] if seen else start)
    return ReplayResult(Path(bag), [tid for _, tid, _ in seen], sum(d for _, _, d in seen), replay_s,
                        time.perf_counter() - start)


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
    try:
        result = replay(args.model, args.params, args.protocol, args.bag, args.trial, args.log, topics=args.topics,
                        samples_per_message=args.samples_per_message, messages_in_flight=args.in_flight,
                        progress=True)
    except (RuntimeError, OSError, ValueError) as exc:
        print(f"replay: error: {exc}", file=sys.stderr)
        return 2
    print(f"replay: recorded {result.bag}: {len(result.trials)} trials, {result.trial_seconds:.1f} s simulated in "
          f"{result.replay_s:.1f} s ({result.speed:.1f}x real time; {result.total_s:.1f} s with start-up)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
