"""The ROS benchmarks still run and print their tables and figures: a smoke run of each
with tiny sizes (a few seconds), checking the output, never the timings (performance is
measured by the benches themselves: docs/performance.md)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tests.helpers import ROOT
from tests.helpers.ros import require_local_discovery


def _figures(module: str, *args: str, timeout: float = 300) -> tuple[str, list[dict]]:
    require_local_discovery()
    result = subprocess.run([sys.executable, "-m", module, *args], cwd=ROOT, capture_output=True, text=True,
                            timeout=timeout)
    assert result.returncode == 0, result.stderr[-3000:]
    return result.stdout, [json.loads(line) for line in result.stdout.splitlines() if line.startswith("{")]


def test_node_bench_prints_latency_rate_and_jitter_and_counts_misses():
    out, figures = _figures("bench.bench_node", "--samples", "3", "--sizes", "1", "--seconds", "0.3",
                            "--repeats", "1", "--tick-priority", "0")
    latency = {f["node"]: f for f in figures if f["figure"] == "activation_to_force_latency"}
    assert set(latency) == {"echo_node", "muscle_node (step_on=input)", "muscle_node (step_on=timer)"}
    assert all(f["missed"] + f["samples"] >= 3 for f in latency.values())
    rates = [f for f in figures if f["figure"] == "rate_at_1khz"]
    assert {(f["muscles"], f["joint_states"]) for f in rates} == {(0, False), (1, False), (1, True)}
    assert "no answer within 2 s" in out


def test_replay_bench_replays_a_short_protocol_both_ways():
    out, figures = _figures("bench.bench_replay", "--protocol", "protocols/isometric.yaml")
    assert [f["config"] for f in figures] == ["lockstep", "batched"]
    assert all(f["samples"] == 3001 and f["speed_x_real_time"] > 0 for f in figures)
    assert "| lockstep (1 per message, 1 in flight) |" in out


def test_burst_bench_prints_every_burst():
    out, figures = _figures("bench.bench_burst", "--seconds", "0.6", "--repeats", "1")
    assert figures[0]["input"] == "none" and len(figures) > 1
    assert all(f["rate_hz"] > 0 for f in figures)


def test_soak_bench_reports_its_windows():
    out, figures = _figures("bench.soak_node", "--minutes", "0.05", "--muscles", "2", "--window", "1")
    assert figures and "memory" in out.lower()


@pytest.mark.parametrize("what", ["node"])
def test_profile_node_prints_its_figures(what):
    _, figures = _figures("bench.profile", what)
    assert figures and all("figure" in f for f in figures)


def test_startup_bench_prints_every_start_and_a_replay():
    out, figures = _figures("bench.bench_startup", "--repeats", "1", "--protocol", "protocols/isometric.yaml")
    first = {f["process"]: f for f in figures if f["figure"] == "first_force_s"}
    assert set(first) == {"interpreter", "bare rclpy node", "muscle_node"}
    assert all(0 < f["median"] < 60 for f in first.values())
    replays = [f for f in figures if f["figure"] == "replay"]
    assert len(replays) == 1 and replays[0]["trial_s"] > 0 and replays[0]["total_s"] > replays[0]["replay_s"] > 0
    assert "x bare rclpy node" in out


def test_body_bench_prints_the_three_rows_and_the_ros_loop():
    out, figures = _figures("bench.bench_body", "--body", "myoelbow", "--keyframe", "", "--rounds", "1",
                            "--steps", "5", "--ros-seconds", "1.5")
    rows = {f["row"]: f for f in figures if f.get("bench") == "body"}
    assert set(rows) == {"mj_step, MuJoCo muscles", "MuJoCoBody, MuJoCo muscles", "MuJoCoBody, wfm-exp"}
    assert rows["mj_step, MuJoCo muscles"]["ratio_to_mujoco"] == 1.0
    assert all(r["step_us"] > 0 for r in rows.values())
    ros = next(f for f in figures if f.get("bench") == "body_ros")
    assert ros["nominal_rate_hz"] == 500.0 and ros["rate_hz"] > 0  # myoelbow's 2 ms step
    assert "x MuJoCo's own step" in out


def test_lockstep_bench_prints_every_config():
    out, figures = _figures("bench.bench_lockstep", "--rounds", "1", "--seconds", "0.2", "--json")
    assert [f["config"] for f in figures] == ["controller in lockstep", "muscles only", "exchange every 5 steps"]
    assert all(f["median"] > 0 for f in figures)
    assert "x real time (median)" in out
