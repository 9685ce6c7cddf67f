"""The benchmarks still run and print what docs/performance.md quotes (one JSON line per figure,
ratios against wfm-exp). A smoke run with tiny sizes: it checks the output, never the
timings (performance is measured by the benches themselves, not by tests)."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from tests.helpers import ROOT


def test_step_bench_prints_a_figure_per_model_and_size_beside_another_commit():
    if not (ROOT / ".git").exists():
        pytest.skip("--against needs a git checkout")
    out = subprocess.run(
        [sys.executable, "-m", "bench.bench_step", "--engines", "--sizes", "1", "3", "--rounds", "1",
         "--seconds", "0.001", "--against", "HEAD"],
        cwd=ROOT, capture_output=True, text=True, timeout=600, check=True).stdout
    figures = [json.loads(line) for line in out.splitlines() if line.startswith('{"bench": "step"')]
    engines = {f["engine"] for f in figures}
    assert len(engines) == 12  # six model variants (one the damper-CE WFM), here and at HEAD
    assert {(f["engine"], f["n_muscles"]) for f in figures} == {(e, n) for e in engines for n in (1, 3)}
    for f in figures:
        assert f["per_muscle_step_ns"] > 0 and len(f["rounds_s"]) == 1
        if f["engine"] == "wfm-exp (parallel)":
            assert f["ratio_to_wfm_exp"] == 1.0
    against = [json.loads(line) for line in out.splitlines() if line.startswith('{"bench": "step_against"')]
    assert len(against) == 12 and all(f["ratio_to_against"] > 0 for f in against)
    assert "| wfm-exp (parallel) |" in out and "| series-titin @" in out
    worktrees = subprocess.run(["git", "-C", str(ROOT), "worktree", "list"], capture_output=True, text=True).stdout
    assert "bench_step_" not in worktrees  # the other tree is removed again


def test_uncertainty_bench_prints_its_figures_and_the_configurations_agree():
    out = subprocess.run([sys.executable, "-m", "bench.bench_uncertainty", "--n", "2", "--max-evals", "2"],
                         cwd=ROOT, capture_output=True, text=True, timeout=600, check=True).stdout
    figures = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    walls = [f for f in figures if f["figure"] == "bootstrap_wall_time"]
    assert [f["configuration"] for f in walls] == ["serial loop, this process", "LocalCluster, 1 worker",
                                                    "LocalCluster, 2 workers"]
    assert all(f["fits"] == 2 and f["wall_s"] > 0 for f in walls)
    expected = next(f for f in figures if f["figure"] == "expected_64_cores")
    assert expected["same_intervals"] is True and expected["wall_s"] > 0
