"""`wfm body` end to end: the elbow protocol writes every step with units, the plot is
made, bad inputs are one line and exit 2, and Ctrl-C keeps every step run until then."""

from __future__ import annotations

import csv
import re
import signal
import subprocess
import sys

import numpy as np
import pytest

pytest.importorskip("mujoco")

from tests.helpers import CONFIG, ROOT  # noqa: E402
from wfm_core.cli import main  # noqa: E402

ECCENTRIC = CONFIG / "bodies" / "elbow_eccentric.yaml"
WFM_SET = CONFIG / "parameter_sets" / "fitted" / "wfm-exp_parallel.yaml"


def _read(path):
    with open(path) as fh:
        notes = [line for line in fh if line.startswith("#")]
    with open(path) as fh:
        rows = list(csv.reader(line for line in fh if not line.startswith("#")))
    return notes, rows[0], np.array([[float(x) for x in r] for r in rows[1:]])


def test_body_writes_every_step_with_units_and_a_plot(tmp_path, capsys):
    out, plot, frames = tmp_path / "run.csv", tmp_path / "run.png", tmp_path / "frames.png"
    assert main(["body", "--model", "wfm-exp", "--params", str(WFM_SET), "--activation", str(ECCENTRIC),
                 "--duration", "1.0", "--beside", "titin-off", "--out", str(out), "--plot", str(plot),
                 "--frames", str(frames)]) == 0
    assert frames.read_bytes()[:4] == b"\x89PNG"
    notes, header, data = _read(out)
    assert header[:2] == ["time_s", "r_elbow_flex_rad"]
    for muscle in ("BIClong", "BICshort", "BRA"):
        assert {f"{muscle}_length_m", f"{muscle}_velocity_m_per_s", f"{muscle}_activation",
                f"{muscle}_titin_force_N", f"{muscle}_ce_force_N", f"{muscle}_total_force_N"} <= set(header)
    assert "TRIlong_length_m" not in header  # the triceps stay MuJoCo's own
    assert data.shape[0] == 501 and np.isfinite(data).all()  # 1 s at MuJoCo's 2 ms, both ends
    assert np.allclose(np.diff(data[:, 0]), 0.002)
    assert any("wfm.body.driven_muscles: BIClong BICshort BRA" in n for n in notes)
    assert plot.stat().st_size > 10_000
    # The titin-off run is kept beside it, same columns and steps; its titin (the spring
    # at its lower bound) carries under a thousandth of the force titin carries here.
    _, off_header, off = _read(tmp_path / "run_titin-off.csv")
    assert off_header == header and off.shape == data.shape
    titin = header.index("BRA_titin_force_N")
    assert data[:, titin].max() > 1.0
    assert np.abs(off[:, titin]).max() < 1e-3 * data[:, titin].max()
    printed = capsys.readouterr().out
    assert "wfm-exp: 1 s, r_elbow_flex ends at" in printed and "titin off: 1 s" in printed


@pytest.mark.parametrize("args,message", [
    (["--muscles", "DELT1"], "no actuator named 'DELT1'"),
    (["--mjcf", "nowhere.xml"], "--mjcf nowhere.xml: no such file"),
    (["--duration", "-1"], "argument --duration: expected a positive number"),
])
def test_body_refuses_bad_inputs_in_one_line(tmp_path, args, message):
    result = subprocess.run([sys.executable, "-m", "wfm_core.cli", "body", "--model", "wfm-exp", "--params",
                             str(WFM_SET), "--activation", str(ECCENTRIC), "--out", str(tmp_path / "r.csv"), *args],
                            cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert result.returncode == 2
    last = result.stderr.strip().splitlines()[-1]  # argparse's usage lines come before its error
    assert last.startswith("wfm body: error: ") and message in last and "Traceback" not in result.stderr
    assert not (tmp_path / "r.csv").exists()


def test_a_protocol_naming_what_the_body_lacks_is_refused(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text(ECCENTRIC.read_text().replace("    BRA: [0.5]", "    BRACH: [0.5]"))
    assert main(["body", "--model", "wfm-exp", "--params", str(WFM_SET), "--activation", str(bad),
                 "--out", str(tmp_path / "r.csv")]) == 2
    assert "activation.muscles.BRACH: the body has no muscle of that name" in capsys.readouterr().err
    csv_activations = tmp_path / "a.csv"
    csv_activations.write_text("time_s,BIClong\n0,0.2\n0.5,1.7\n")
    assert main(["body", "--model", "wfm-exp", "--params", str(WFM_SET), "--activation", str(csv_activations),
                 "--mjcf", "myoelbow", "--out", str(tmp_path / "r.csv")]) == 2
    assert "activations must be numbers in [0, 1]" in capsys.readouterr().err
    assert not (tmp_path / "r.csv").exists()


def test_ctrl_c_keeps_every_step_run_until_then(tmp_path):
    """Ctrl-C while the body steps. The bar's first line with steps comes 5 s in (its
    interval off a terminal), so the run must last well beyond that: 1500 s of the body
    at 2 ms steps take 15-20 s here (600 s once ended before the signal came, in a CI)."""
    out = tmp_path / "long.csv"
    proc = subprocess.Popen([sys.executable, "-m", "wfm_core.cli", "body", "--model", "wfm-exp", "--params",
                             str(WFM_SET), "--activation", str(ECCENTRIC), "--duration", "1500", "--out", str(out)],
                            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert proc.stdout is not None and proc.stderr is not None
    first = proc.stdout.readline()  # printed when the body is built
    assert "steps of 2 ms" in first
    assert "0/750001" in proc.stderr.readline()  # the progress bar's first line
    while True:  # its next with steps counted, some seconds later: steps are running
        line = proc.stderr.readline()
        assert "/750001" in line, line
        if re.search(r"\b[1-9]\d*/750001", line):
            break
    proc.send_signal(signal.SIGINT)
    rest, err = proc.communicate(timeout=120)
    assert proc.returncode == 130, err
    notes, header, data = _read(out)
    assert any("interrupted_at_s" in n for n in notes)
    assert 0 < data.shape[0] < 750_001 and np.isfinite(data).all()
    stopped = float([n for n in notes if "interrupted_at_s" in n][0].split(":")[1].split()[0])
    assert data[-1, 0] == pytest.approx(stopped, abs=1e-6)
    assert "interrupted at" in err


def test_a_ctrl_c_while_a_finished_run_is_written_waits_until_it_is_written(tmp_path, capsys, monkeypatch):
    """The signal comes as the CSV is written (sent from inside the writer): the file is
    still written whole, with every step, and `wfm body` then exits 130 saying so."""
    import os

    from wfm_core.bodies import run as body_run

    written = body_run.write_body_csv

    def interrupted_writer(*args, **kwargs):
        os.kill(os.getpid(), signal.SIGINT)  # Python runs the handler before the next bytecode
        written(*args, **kwargs)

    monkeypatch.setattr(body_run, "write_body_csv", interrupted_writer)
    out = tmp_path / "short.csv"
    before = signal.getsignal(signal.SIGINT)
    assert main(["body", "--model", "wfm-exp", "--params", str(WFM_SET), "--activation", str(ECCENTRIC),
                 "--duration", "0.1", "--out", str(out)]) == 130
    assert "interrupted while the run's files were written; they were written whole" in capsys.readouterr().err
    notes, header, data = _read(out)
    assert data.shape[0] == 51 and data[-1, 0] == pytest.approx(0.1)  # 2 ms steps, both ends
    assert not any("interrupted_at_s" in n for n in notes)  # the run itself was not interrupted
    assert signal.getsignal(signal.SIGINT) is before  # the handler is back
