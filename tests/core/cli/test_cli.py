"""`wfm simulate` end to end: every model on the Table I and the Herzog & Leonard
protocols writes finite forces with units in the header; errors are one line, exit 2."""

from __future__ import annotations

import csv
import json
import subprocess
import sys

import numpy as np
import pytest

from tests.helpers import CAT, CONFIG, MOUSE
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


def test_version_and_help_on_every_option():
    import argparse

    from wfm_core import __version__
    from wfm_core.cli import build_parser

    result = _run_cli("--version")
    assert result.returncode == 0 and result.stdout.strip() == f"wfm {__version__}"
    parser = build_parser()
    subcommands = next(a for a in parser._actions if isinstance(a, argparse._SubParsersAction)).choices
    undocumented = [(name, a.dest) for name, sub in subcommands.items() for a in sub._actions
                    if not a.help and not isinstance(a, argparse._HelpAction)]
    assert not undocumented
    params_help = {name: next(a.help for a in sub._actions if a.dest == "params")
                   for name, sub in subcommands.items() if any(a.dest == "params" for a in sub._actions)}
    assert params_help["fit"] != params_help["sweep"]


def test_an_unknown_sweep_parameter_names_the_known_ones(tmp_path):
    result = _run_cli("sweep", "--model", "wfm-exp", "--param", "titin_stiffnes", "--from", "0.1", "--to", "1",
                      "--n", "2")
    assert result.returncode == 2 and result.stderr.count("\n") == 1
    assert "unknown parameter 'titin_stiffnes'; known: " in result.stderr and "titin_exp_rate" in result.stderr
    other_model = _run_cli("sweep", "--model", "hill", "--param", "titin_exp_rate", "--from", "0.1", "--to", "1")
    assert other_model.returncode == 2 and "model 'hill' does not use parameter 'titin_exp_rate'" in other_model.stderr


def test_an_output_in_a_missing_folder_names_the_folder(tmp_path):
    out = tmp_path / "no_such_folder" / "run.csv"
    result = _run_cli("simulate", "--model", "hill", "--params", str(CAT), "--protocol", str(TABLE1),
                      "--out", str(out), "--trial", "isometric_1mm")
    assert result.returncode == 2 and result.stderr.count("\n") == 1
    assert f"{out.parent}: no such folder" in result.stderr and ".tmp" not in result.stderr


def test_simulate_plot_gives_every_trial_its_own_colour(tmp_path, monkeypatch):
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from wfm_core import plotting

    seen = {}
    original = Figure.savefig

    def capture(fig, *args, **kwargs):
        seen["colours"] = [line.get_color() for line in fig.axes[0].get_lines()]
        return original(fig, *args, **kwargs)

    monkeypatch.setattr(Figure, "savefig", capture)
    assert main(["simulate", "--model", "hill", "--params", str(CAT), "--protocol", str(HL),
                 "--out", str(tmp_path / "run.csv"), "--plot", str(tmp_path / "run.png")]) == 0
    colours = [tuple(c) if not isinstance(c, str) else c for c in seen["colours"]]
    assert len(colours) == 12 and len(set(colours)) == 12
    assert plotting.trial_colours(25)[0] != plotting.trial_colours(25)[1]


def test_baseline_scores_one_session_by_the_others_traces(hl_files, capsys):
    slow, fast = map(str, hl_files)
    # The two files' stretches are nine times apart in speed: refused as a ceiling...
    assert main(["baseline", "--data", fast, "--from", slow]) == 2
    assert "extrapolation, not a ceiling (--across-speeds" in capsys.readouterr().err
    # ...and scored when asked for as such.
    assert main(["baseline", "--data", fast, "--from", slow, "--across-speeds", "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["model"] == "recordings alone (7A, across speeds)"
    assert {row["file"] for row in result["trials"]} == {fast}
    # Every 7C trial has its condition in 7A: all are scored, and the same condition
    # recorded twice is close (isometric stimulated R^2 well above 0).
    assert all(row["r2_stimulated"] is not None for row in result["trials"] if row["kind"] != "passive_stretch")
    assert min(row["r2_stimulated"] for row in result["trials"] if row["kind"] == "isometric") > 0.5
    assert result["worst"]["fe_error_N"] < 1.0


@pytest.mark.parametrize("command", [["fit", "--model", "wfm-exp", "--topology", "parallel", "--starts", "4",
                                      "--workers", "2", "--out", "{tmp}/f.yaml"],
                                     ["uncertainty", "--model", "wfm-exp", "--params", "{cat}", "--n", "40",
                                      "--workers", "2", "--max-evals", "3", "--out", "{tmp}/u.json"]])
def test_ctrl_c_ends_a_cluster_job_with_one_line(tmp_path, command):
    """SIGINT while the starts or refits run on a LocalCluster: exit 130 and one line, no
    traceback and no warnings of the workers stopped mid-task; no output half-written."""
    import signal
    import subprocess
    import sys
    import time

    from tests.helpers import CAT, ROOT

    args = [a.format(tmp=tmp_path, cat=CAT) for a in command]
    proc = subprocess.Popen([sys.executable, "-m", "wfm_core.cli", *args], cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    time.sleep(10.0)  # the cluster up and its tasks under way
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=120)
    lines = [line for line in err.splitlines() if line.strip() and "%|" not in line
             and not line.startswith("uncertainty: point fit")]
    assert proc.returncode == 130, err
    assert lines == [f"wfm {command[0]}: interrupted; no output was left half-written"], err
    assert not (tmp_path / "f.yaml").exists()
