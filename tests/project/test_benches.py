"""The benchmarks still run and print what docs/performance.md quotes (one JSON line per figure,
ratios against wfm-exp). A smoke run with tiny sizes: it checks the output, never the
timings (performance is measured by the benches themselves, not by tests)."""

from __future__ import annotations

import json
import shutil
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
    # seven model variants (one the damper-CE WFM, one the product's default set), here and at HEAD
    assert len(engines) == 14 and any(e.startswith("the default (wfm-linear, its fitted set) @") for e in engines)
    assert {(f["engine"], f["n_muscles"]) for f in figures} == {(e, n) for e in engines for n in (1, 3)}
    for f in figures:
        assert f["per_muscle_step_ns"] > 0 and len(f["rounds_s"]) == 1
        if f["engine"] == "wfm-exp (parallel)":
            assert f["ratio_to_wfm_exp"] == 1.0
    against = [json.loads(line) for line in out.splitlines() if line.startswith('{"bench": "step_against"')]
    assert len(against) == 14 and all(f["ratio_to_against"] > 0 for f in against)
    assert "| wfm-exp (parallel) |" in out and "| series-titin @" in out
    worktrees = subprocess.run(["git", "-C", str(ROOT), "worktree", "list"], capture_output=True, text=True).stdout
    assert "bench_step_" not in worktrees  # the other tree is removed again


def test_step_bench_runs_its_c_reference_after_checking_it_against_ours():
    """The C reference of the baseline's equations is built with the system compiler,
    agrees with our step over the check's steps, and gets a row and a figure per size."""
    if shutil.which("cc") is None:
        pytest.skip("no C compiler (cc) on PATH: bench_step runs without its C reference row")
    out = subprocess.run(
        [sys.executable, "-m", "bench.bench_step", "--engines", "c", "--sizes", "1", "3", "--rounds", "1",
         "--seconds", "0.001"], cwd=ROOT, capture_output=True, text=True, timeout=600, check=True).stdout
    lines = [json.loads(line) for line in out.splitlines() if line.startswith("{")]
    check = next(f for f in lines if f["bench"] == "step_c_check")
    assert check["agrees"] and check["steps"] >= 1000
    assert check["max_ce_difference_m"] <= check["tolerance_m"]
    c_rows = [f for f in lines if f["bench"] == "step" and f["engine"].startswith("C reference")]
    assert sorted(f["n_muscles"] for f in c_rows) == [1, 3] and all(f["per_muscle_step_ns"] > 0 for f in c_rows)
    assert "| C reference (wfm-exp parallel) |" in out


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


def _run(module: str, *args: str, timeout: float = 300) -> str:
    return subprocess.run([sys.executable, "-m", module, *args], cwd=ROOT, capture_output=True, text=True,
                          timeout=timeout, check=True).stdout


def test_offline_bench_prints_the_sweep_the_accuracy_and_the_fit_figures():
    out = _run("bench.bench_offline", "--values", "2", "--trials", "1", "--seconds", "1.5", "--baseline-values",
               "1", "--accuracy-trials", "1", "--rtols", "1e-3", "--repeats", "1")
    figures = {f["figure"]: f for f in (json.loads(line) for line in out.splitlines() if line.startswith("{"))}
    assert set(figures) == {"sweep_2_points", "accuracy", "fit"}
    assert figures["sweep_2_points"]["ratio"] > 0 and figures["fit"]["ratio"] > 0
    assert figures["accuracy"]["ours_rms_N"] >= 0 and "| 2-point sweep, 1 trials (warm) |" in out


@pytest.mark.parametrize("what", ["evaluations", "dispatch", "memory"])
def test_profile_prints_its_figures(what):
    figures = [json.loads(line) for line in _run("bench.profile", what).splitlines() if line.startswith("{")]
    assert figures and all("figure" in f for f in figures)


def test_joint_bench_times_both_paths_and_finds_them_equal():
    out = _run("bench.bench_joint", "--rounds", "1", "--vectors", "2")
    assert "2 parameter vectors x 5 forces" in out
    assert "one vector at a time  median" in out and "batched               median" in out
    assert "the same numbers to the bit" in out
