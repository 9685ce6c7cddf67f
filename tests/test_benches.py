"""The benchmarks still run and print what docs/performance.md quotes (one JSON line per figure,
ratios against wfm-exp). A smoke run with tiny sizes: it checks the output, never the
timings (performance is measured by the benches themselves, not by tests)."""

from __future__ import annotations

import json
import subprocess
import sys

from tests.conftest import ROOT


def test_step_bench_prints_a_figure_per_model_and_size():
    out = subprocess.run(
        [sys.executable, "-m", "bench.bench_step", "--engines", "numpy", "--sizes", "1", "3",
         "--rounds", "1", "--seconds", "0.001"],
        cwd=ROOT, capture_output=True, text=True, timeout=600, check=True).stdout
    figures = [json.loads(line) for line in out.splitlines() if line.startswith('{"bench": "step"')]
    engines = {f["engine"] for f in figures}
    assert len(engines) == 12  # six model variants (one the damper-CE WFM), compiled and numpy
    assert {(f["engine"], f["n_muscles"]) for f in figures} == {(e, n) for e in engines for n in (1, 3)}
    for f in figures:
        assert f["per_muscle_step_ns"] > 0 and len(f["rounds_s"]) == 1
        if f["engine"] == "wfm-exp (parallel)":
            assert f["ratio_to_wfm_exp"] == 1.0
    assert "| wfm-exp (parallel) |" in out and "| series-titin numpy |" in out
