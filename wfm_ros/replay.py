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
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

# The protocol's samples, the node's outputs (all three forces and the inputs used, per
# muscle, in one record), the trial markers, time and the node's health. The muscle
# node's per-muscle scalar topics are off in a replay: they repeat what /states holds.
RECORDED_TOPICS = ["/inputs_stamped", "/states", "/trial_marker", "/clock", "/diagnostics"]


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
                            stdout=log, stderr=subprocess.STDOUT, text=True)


def _stop(proc: subprocess.Popen, timeout: float = 20.0) -> int:
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return proc.returncode


def replay(model: str, params: str, protocol: str, bag: str, trials: list[str] | None = None,
           log_path: str | None = None, timeout_s: float = 1800.0, topics: list[str] | None = None) -> Path:
    """Run the replay; returns the bag folder. Raises RuntimeError if a node failed."""
    if os.environ.get("ROS_AUTOMATIC_DISCOVERY_RANGE") != "LOCALHOST" or not os.environ.get("ROS_DOMAIN_ID"):
        raise RuntimeError("set ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST and a ROS_DOMAIN_ID (source scripts/env.sh)")
    ramp = {"protocol": protocol, "parameter_set": params, "drive_clock": True, "lockstep_topic": "states",
            "expected_subscribers": 2}
    if trials:
        ramp["trials"] = trials
    params_file = _params_file({
        "muscle_node": {"model": model, "parameter_set": params, "use_sim_time": True, "per_muscle_topics": False},
        "bag_recorder": {"output": str(bag), "topics": topics or RECORDED_TOPICS, "use_sim_time": True},
        "ramp_protocol_node": ramp,
    })
    log = open(log_path, "w") if log_path else subprocess.DEVNULL  # noqa: SIM115
    procs = {}
    try:
        procs["muscle_node"] = _start("wfm_ros.muscle_node", params_file, log)
        procs["bag_recorder"] = _start("wfm_ros.recorder_node", params_file, log)
        # The protocol node's own log is the progress report: pass it through.
        procs["ramp_protocol_node"] = subprocess.Popen(
            [sys.executable, "-m", "wfm_ros.ramp_protocol_node", "--ros-args", "--params-file", params_file])
        deadline = time.monotonic() + timeout_s
        while procs["ramp_protocol_node"].poll() is None:
            for name in ("muscle_node", "bag_recorder"):
                if procs[name].poll() is not None:
                    raise RuntimeError(f"{name} exited with {procs[name].returncode} during the replay"
                                       + (f" (log: {log_path})" if log_path else ""))
            if time.monotonic() > deadline:
                raise RuntimeError(f"replay did not finish within {timeout_s:g} s")
            time.sleep(0.1)
        ramp_code = procs["ramp_protocol_node"].returncode
    finally:
        codes = {name: _stop(p) for name, p in reversed(list(procs.items()))}
        if log_path:
            log.close()
        os.unlink(params_file)
    if ramp_code != 0:
        raise RuntimeError(f"ramp_protocol_node exited with {ramp_code}")
    if codes.get("bag_recorder") != 0:
        raise RuntimeError(f"bag_recorder exited with {codes.get('bag_recorder')}")
    return Path(bag)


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
    args = parser.parse_args(argv)
    try:
        bag = replay(args.model, args.params, args.protocol, args.bag, args.trial, args.log, topics=args.topics)
    except (RuntimeError, OSError) as exc:
        print(f"replay: error: {exc}", file=sys.stderr)
        return 2
    print(f"replay: recorded {bag}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
