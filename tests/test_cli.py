"""`wfm simulate` end to end: every model on the Table I and the Herzog & Leonard
protocols writes finite forces with units in the header; errors are one line, exit 2."""

from __future__ import annotations

import csv
import subprocess
import sys

import numpy as np
import pytest

from tests.conftest import CAT, CONFIG, MOUSE
from wfm_core.cli import main

TABLE1 = CONFIG / "protocols" / "lemoyne2014_table1.yaml"
HL = CONFIG / "protocols" / "herzog_leonard_2002_fig7.yaml"


def _read(path):
    with open(path, newline="") as fh:
        rows = list(csv.reader(fh))
    return rows[0], np.array([[float(x) for x in r[1:]] for r in rows[1:]]), [r[0] for r in rows[1:]]


@pytest.mark.parametrize("model", ["wfm-exp", "wfm-linear", "series-titin", "hill"])
def test_simulate_table1_writes_finite_forces(tmp_path, model):
    out = tmp_path / "run.csv"
    assert main(["simulate", "--model", model, "--params", str(CAT), "--protocol", str(TABLE1),
                 "--out", str(out)]) == 0
    header, data, trials = _read(out)
    assert header[:5] == ["trial", "time [s]", "activation [1]", "length [m]", "velocity [m/s]"]
    assert {"total_force [N]", "titin_force [N]", "ce_force [N]"} <= set(header)
    assert np.isfinite(data).all()
    assert len(set(trials)) == 7


@pytest.mark.parametrize("model", ["wfm-exp", "wfm-linear", "series-titin", "hill"])
def test_simulate_herzog_leonard_trials(tmp_path, model):
    out, png = tmp_path / "run.csv", tmp_path / "run.png"
    trials = ["--trial", "7C/65", "--trial", "7C/60"]
    assert main(["simulate", "--model", model, "--params", str(CAT), "--protocol", str(HL),
                 "--out", str(out), "--plot", str(png), *trials]) == 0
    header, data, _ = _read(out)
    assert np.isfinite(data).all()
    assert png.stat().st_size > 10_000


def test_mouse_wfm_on_its_own_protocol(tmp_path):
    out = tmp_path / "run.csv"
    assert main(["simulate", "--model", "wfm-exp", "--params", str(MOUSE), "--protocol", str(TABLE1),
                 "--out", str(out)]) == 0


def _run_cli(*args):
    return subprocess.run([sys.executable, "-m", "wfm_core.cli", *args], capture_output=True, text=True)


def test_errors_are_one_line_exit_2_and_overwrite_nothing(tmp_path):
    out = tmp_path / "keep.csv"
    out.write_text("precious")
    result = _run_cli("simulate", "--model", "hill", "--params", str(MOUSE), "--protocol", str(TABLE1),
                      "--out", str(out))
    assert result.returncode == 2
    assert result.stderr.count("\n") == 1 and "Traceback" not in result.stderr
    assert "lemoyne2014_mouse_soleus.yaml: model 'hill' needs" in result.stderr
    assert out.read_text() == "precious"
    missing = _run_cli("simulate", "--model", "hill", "--params", str(tmp_path / "none.yaml"),
                       "--protocol", str(TABLE1), "--out", str(out))
    assert missing.returncode == 2 and "none.yaml: cannot read" in missing.stderr


def test_topology_flag_only_for_wfm(tmp_path):
    result = _run_cli("simulate", "--model", "hill", "--topology", "literal", "--params", str(CAT),
                      "--protocol", str(TABLE1), "--out", str(tmp_path / "x.csv"))
    assert result.returncode == 2 and "--topology applies to the WFM models only" in result.stderr
