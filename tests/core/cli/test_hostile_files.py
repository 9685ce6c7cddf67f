"""Hostile and broken input files, through the `wfm` command and the loaders: each gives
one line naming the file and the reason, exit 2, quickly; none echoes a foreign file's
content; no output is replaced by a failed command; nothing odd is accepted silently."""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from tests.helpers import CAT, CONFIG, HL_FILES, ROOT
from tests.helpers.ros import require_local_discovery
from wfm_core.experiments import ExperimentFileError, load_herzog_leonard
from wfm_core.parameters import ParameterFileError, load_parameter_set
from wfm_core.protocols import ProtocolFileError, load_protocol
from wfm_core.safe_io import InputFileError, dump_yaml, load_yaml

ISOMETRIC = CONFIG / "protocols" / "isometric.yaml"
BILLION_LAUGHS = "\n".join(["a: &a [x, x, x, x, x, x, x, x, x, x]"]
                           + [f"{chr(98 + i)}: &{chr(98 + i)} [{', '.join([f'*{chr(97 + i)}'] * 10)}]"
                              for i in range(9)]) + "\n"


def _wfm(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "wfm_core.cli", *args], capture_output=True, text=True,
                          cwd=ROOT, timeout=120)


def _one_line(result: subprocess.CompletedProcess, *needles: str) -> str:
    assert result.returncode == 2, result.stdout + result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and "Traceback" not in result.stderr, result.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]
    return lines[0]


def _refused_quickly(load, path: Path, error: type, needle: str) -> None:
    start = time.perf_counter()
    with pytest.raises(error, match=needle) as info:
        load(path)
    assert time.perf_counter() - start < 0.5
    assert str(path) in str(info.value)


@pytest.mark.parametrize("load, error", [(load_parameter_set, ParameterFileError), (load_protocol, ProtocolFileError),
                                         (load_yaml, InputFileError)])
def test_yaml_bombs_and_depth_and_size_are_refused_at_once(tmp_path, load, error):
    laughs = tmp_path / "laughs.yaml"
    laughs.write_text(BILLION_LAUGHS)
    _refused_quickly(load, laughs, error, "aliases")
    deep = tmp_path / "deep.yaml"
    deep.write_text("[" * 10_000 + "]" * 10_000 + "\n")
    _refused_quickly(load, deep, error, "nested deeper")
    huge = tmp_path / "huge.yaml"
    with open(huge, "wb") as fh:
        fh.truncate(200 * 1024 * 1024)  # 200 MB (sparse)
    _refused_quickly(load, huge, error, "larger than")
    _refused_quickly(load, Path("/dev/zero"), error, "not a regular file")
    duplicate = tmp_path / "duplicate.yaml"
    duplicate.write_text("name: a\nname: b\n")
    _refused_quickly(load, duplicate, error, "duplicate key")
    latin = tmp_path / "latin.yaml"
    latin.write_bytes("name: caf\xe9\n".encode("latin-1"))
    _refused_quickly(load, latin, error, "not UTF-8")


def test_a_recording_that_is_not_one_is_refused(tmp_path):
    _refused_quickly(load_herzog_leonard, Path("/dev/zero"), ExperimentFileError, "not a regular file")
    three = tmp_path / "three.csv"
    three.write_text("Time (s),F1 (N),L1 (mm)\n0,1,0\n0.01,2,0\n0.02,3,0\n")
    result = _wfm("evaluate", "--model", "hill", "--params", str(CAT), "--data", str(three))
    _one_line(result, str(three), "a trial needs at least")


def test_a_foreign_file_is_never_echoed(tmp_path):
    secret = tmp_path / "shadow"
    lines = ["root:$6$s3cr3tHaSh$abcdefghijklmnop:20228:0:99999:7:::",
             "_apt:*:20228:0:99999:7:::", "daemon:*:20228:0:99999:7:::"]
    secret.write_text("\n".join(lines) + "\n")
    for args in (["simulate", "--model", "hill", "--params", str(secret), "--protocol", str(ISOMETRIC),
                  "--out", str(tmp_path / "x.csv")],
                 ["simulate", "--model", "hill", "--params", str(CAT), "--protocol", str(secret),
                  "--out", str(tmp_path / "x.csv")],
                 ["evaluate", "--model", "hill", "--params", str(CAT), "--data", str(secret)]):
        line = _one_line(_wfm(*args), str(secret))
        for fragment in ("s3cr3t", "20228", "99999", "_apt", "root:", "daemon"):
            assert fragment not in line.replace(str(secret), ""), line


def test_absurd_runs_are_refused_before_anything_is_allocated(tmp_path):
    doc = load_yaml(ISOMETRIC)
    long_trial = tmp_path / "long.yaml"
    doc["trials"][0]["duration"]["value"] = 1.0e9
    long_trial.write_text(dump_yaml(doc))
    out = tmp_path / "x.csv"
    _one_line(_wfm("simulate", "--model", "hill", "--params", str(CAT), "--protocol", str(long_trial),
                   "--out", str(out)), "duration", "at most")
    start = time.perf_counter()
    result = _wfm("simulate", "--model", "hill", "--params", str(CAT), "--protocol", str(ISOMETRIC),
                  "--out", str(out), "--dt", "1e-12")
    _one_line(result, "samples", "at most")
    assert time.perf_counter() - start < 30 and not out.exists()
    far = tmp_path / "far.yaml"
    doc = load_yaml(ISOMETRIC)
    doc["trials"][0]["start_length_change"]["value"] = 1.0e308
    far.write_text(dump_yaml(doc))
    _one_line(_wfm("simulate", "--model", "hill", "--params", str(CAT), "--protocol", str(far), "--out", str(out)),
              "start_length_change", "at most")


def test_a_failed_command_replaces_no_output(tmp_path):
    good = tmp_path / "protocol.yaml"
    assert _wfm("protocol-from-data", "--name", "hl", "--data", str(HL_FILES[0]), "--out", str(good)).returncode == 0
    before = good.read_text()
    data = HL_FILES[0].read_text().splitlines()
    header, rows = data[0], data[1:]
    broken = tmp_path / "far.csv"  # a length column of 1e308 mm
    columns = header.split(",")
    length_col = next(i for i, c in enumerate(columns) if c.startswith("L"))
    broken.write_text("\n".join([header] + [",".join("1e308" if i == length_col else v for i, v in
                                                      enumerate(r.split(","))) for r in rows]) + "\n")
    _one_line(_wfm("protocol-from-data", "--name", "hl", "--data", str(broken), "--out", str(good)),
              "not finite or beyond")
    assert good.read_text() == before
    locked = tmp_path / "locked"
    locked.mkdir()
    csv_out = tmp_path / "run.csv"
    csv_out.write_text("precious")
    os.chmod(locked, 0o555)
    try:
        if os.geteuid() == 0:  # root writes anywhere: a folder that does not exist stands in
            plot = tmp_path / "missing" / "run.png"
        else:
            plot = locked / "run.png"
        result = _wfm("simulate", "--model", "hill", "--params", str(CAT), "--protocol", str(ISOMETRIC),
                      "--out", str(csv_out), "--plot", str(plot))
        _one_line(result, str(plot.parent))
        assert csv_out.read_text() == "precious"
    finally:
        os.chmod(locked, 0o755)


def test_a_zeroed_baseline_is_warned_about_and_left_out_of_enhancement(tmp_path):
    """A recording whose isometric reference reads exactly 0 N at rest (its passive force
    subtracted, as in Herzog & Leonard's Fig. 5): FE against it is left out, with a
    warning that names it."""
    lines = HL_FILES[0].read_text().splitlines()
    columns = lines[0].split(",")
    rows = [r.split(",") for r in lines[1:]]
    # 7A/44 is the 9 mm isometric trial: zero its force wherever the muscle is at rest.
    f44 = columns.index("F44 (N)")
    resting = [float(r[0]) < 0.9 or float(r[0]) > 11.0 for r in rows]
    for r, rest in zip(rows, resting):
        if rest:
            r[f44] = "0"
    zeroed = tmp_path / HL_FILES[0].name  # the same name: the same trial ids (7A/44)
    zeroed.write_text("\n".join([lines[0]] + [",".join(r) for r in rows]) + "\n")
    result = _wfm("evaluate", "--model", "wfm-exp", "--params", str(CONFIG / "parameter_sets" / "fitted" /
                                                                     "wfm-exp_parallel.yaml"),
                  "--data", str(zeroed), "--json")
    assert result.returncode == 0, result.stderr
    assert "trial 7A/44: its force at rest is exactly 0 N" in result.stderr
    import json

    rows = {r["trial"]: r for r in json.loads(result.stdout)["trials"]}
    for stretch in ("7A/45", "7A/47", "7A/50"):
        assert rows[stretch]["fe_measured_N"] is None and rows[stretch]["fe_simulated_N"] is None
        assert rows[stretch]["pfe_measured_N"] is not None  # the passive reference is a real one
    assert np.isfinite(rows["7A/50"]["r2_stimulated"])


@pytest.mark.parametrize("content, needle", [(BILLION_LAUGHS, "aliases"),
                                             ("root:$6$s3cr3tHaSh:20228:0:99999:7:::\n", "expected")])
def test_muscle_node_refuses_a_hostile_parameter_file_at_once(tmp_path, content, needle):
    """The node loads its set with the same loader: a YAML bomb or a foreign file gives
    one line naming the file, never its content, and exit 2, in well under the 42-53 s
    such a file used to cost."""
    pytest.importorskip("rclpy")
    require_local_discovery()
    hostile = tmp_path / "hostile.yaml"
    hostile.write_text(content)
    start = time.perf_counter()
    result = subprocess.run([sys.executable, "-m", "wfm_ros.muscle_node", "--ros-args", "-p",
                             f"parameter_set:={hostile}"], capture_output=True, text=True, timeout=60, cwd=ROOT)
    assert time.perf_counter() - start < 30  # process start-up and rclpy init included
    assert result.returncode == 2, result.stderr
    errors = [line for line in result.stderr.splitlines() if str(hostile) in line]
    assert len(errors) == 1 and needle in errors[0] and "Traceback" not in result.stderr, result.stderr
    assert "s3cr3t" not in result.stderr and "99999" not in result.stderr


# ---- this round's hostile files: FIFOs, devices, special outputs, malformed fields ---------
def _fifo(tmp_path: Path) -> Path:
    fifo = tmp_path / "input.fifo"
    os.mkfifo(fifo)
    return fifo


@pytest.mark.parametrize("command", [
    ["evaluate", "--model", "wfm-exp", "--params", "{bad}"],
    ["evaluate", "--model", "wfm-exp", "--params", str(CAT), "--data", "{bad}"],
    ["simulate", "--model", "hill", "--params", str(CAT), "--protocol", "{bad}", "--out", "{tmp}/o.csv"],
    ["fit", "--model", "hill", "--params", "{bad}", "--out", "{tmp}/f.yaml", "--starts", "1"],
    ["baseline", "--data", "{bad}", "--from", str(HL_FILES[1])],
    ["anova", "{bad}", "{bad}"],
    ["impedance-table", "--model", "hill", "--params", str(CAT), "--kirsch", "{tmp}/kirsch"],
    ["bag-recover", "{tmp}/bag"],
    ["protocol-from-data", "--name", "x", "--data", "{bad}", "--out", "{tmp}/p.yaml"],
])
@pytest.mark.parametrize("kind", ["fifo", "/dev/zero"])
def test_every_command_refuses_a_fifo_or_a_device_at_once(tmp_path, command, kind):
    """Before, a FIFO hung every command (and a device was read without end where the
    bounded reader was bypassed: anova, the Kirsch files)."""
    bad = str(_fifo(tmp_path)) if kind == "fifo" else kind
    kirsch = tmp_path / "kirsch"
    kirsch.mkdir()
    for name in ("fig_KirschBoskovRymer1994_Fig12_K.csv", "fig_KirschBoskovRymer1994_Fig12_D.csv"):
        target = kirsch / name
        os.mkfifo(target) if kind == "fifo" else target.symlink_to("/dev/zero")
    bag = tmp_path / "bag"
    bag.mkdir()
    (bag / "bag_0.mcap").symlink_to(bad)
    args = [a.format(bad=bad, tmp=tmp_path) for a in command]
    start = time.perf_counter()
    _one_line(_wfm(*args), "not a regular file")
    assert time.perf_counter() - start < 30  # the interpreter's start included; never a hang


@pytest.mark.parametrize("target", ["/dev/null", "fifo", "symlink", "folder"])
def test_an_output_that_is_not_a_regular_file_is_never_replaced(tmp_path, target):
    """--out naming a device, a FIFO, a symlink or a folder: refused before any work
    (before, the "atomic" rename replaced it with a regular file: as root, /dev/null)."""
    if target == "fifo":
        out = _fifo(tmp_path)
    elif target == "symlink":
        real = tmp_path / "real.csv"
        real.write_text("precious")
        out = tmp_path / "link.csv"
        out.symlink_to(real)
    elif target == "folder":
        out = tmp_path / "folder"
        out.mkdir()
    else:
        out = Path(target)
    before = os.lstat(out)
    line = _one_line(_wfm("simulate", "--model", "hill", "--params", str(CAT), "--protocol", str(ISOMETRIC),
                          "--out", str(out)), "exists and is", "nothing was written")
    assert str(out) in line
    after = os.lstat(out)
    assert (after.st_mode, after.st_ino) == (before.st_mode, before.st_ino)


def test_a_plot_is_written_whole_or_not_at_all(tmp_path, monkeypatch):
    """A plot that fails while it is written (a full disk) leaves the previous one."""
    import matplotlib.figure

    from wfm_core.plotting import save

    path = tmp_path / "plot.png"
    path.write_bytes(b"the previous plot")

    def fails(self, fh, **kwargs):
        fh.write(b"half a png")
        raise OSError(28, "No space left on device")

    fig = matplotlib.figure.Figure()
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig", fails)
    with pytest.raises(OSError):
        save(fig, path)
    assert path.read_bytes() == b"the previous plot"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["plot.png"]


def _set_with(tmp_path: Path, text: str) -> Path:
    doc = CAT.read_text().replace("{value: 21.0, unit: N, bounds: [5.0, 60.0]", text)
    path = tmp_path / "set.yaml"
    path.write_text(doc)
    return path


def test_a_400_digit_integer_is_not_a_finite_number(tmp_path):
    path = _set_with(tmp_path, "{value: " + "9" * 400 + ", unit: N, bounds: [5.0, 60.0]")
    for command in (["evaluate", "--model", "wfm-exp", "--params", str(path)],
                    ["simulate", "--model", "hill", "--params", str(path), "--protocol", str(ISOMETRIC), "--out",
                     str(tmp_path / "o.csv")],
                    ["impedance", "--model", "hill", "--params", str(path), "--force", "5"]):
        _one_line(_wfm(*command), "parameters.max_isometric_force.value: expected a finite number")


@pytest.mark.parametrize(("edit", "needle"), [
    (lambda rows: rows[:1] + ["", ",,,", ""], "at least two data rows"),
    (lambda rows: [rows[0] + "," + rows[0].split(",")[1]] + [r + ",1" for r in rows[1:]], "the same header as column"),
    (lambda rows: rows[:5] + [rows[5].replace(rows[5].split(",")[1], "inf", 1)] + rows[6:], "not finite"),
    (lambda rows: rows[:5] + [rows[5].replace(rows[5].split(",")[0], "0.0421", 1)] + rows[6:],
     "the time step changes"),
    (lambda rows: [rows[0]] + [",".join([r.split(",")[0], r.split(",")[1], "5000"] + r.split(",")[3:])
                               for r in rows[1:]], "beyond 1000 mm"),
])
def test_malformed_recordings_are_refused_naming_the_row_or_column(tmp_path, edit, needle):
    """Blank rows after the header (before, an IndexError), a duplicated column, an
    `inf` written out (before, its row was dropped silently), a time step that changes,
    a length change beyond any muscle's (before, accepted)."""
    rows = HL_FILES[0].read_text().splitlines()
    path = tmp_path / "bad.csv"
    path.write_text("\n".join(edit(rows)) + "\n")
    for command in (["evaluate", "--model", "wfm-exp", "--params", str(CAT), "--data", str(path)],
                    ["protocol-from-data", "--name", "x", "--data", str(path), "--out", str(tmp_path / "p.yaml")],
                    ["baseline", "--data", str(path), "--interpolate-stretch", "6"]):
        _one_line(_wfm(*command), str(path), needle)


@pytest.mark.parametrize(("doc", "needle"), [
    ("[1, 2, 3]", "not a sweep profile"),
    ('{"model": "m", "param": "p", "values": [1, 2], "mean_r2": [0.5, "x"]}', "mean_r2[1]: expected a finite"),
    ('{"model": "m", "param": "p", "values": [1, 2], "mean_r2": [0.5, NaN]}', "mean_r2[1]: expected a finite"),
    ('{"model": 3, "param": "p", "values": [1], "mean_r2": [0.5]}', "model: expected a string"),
    ('{"model": "m", "param": "p", "values": [1, 2], "mean_r2": [0.5]}', "two lists of the same length"),
    ("not json", "not JSON"),
])
def test_anova_refuses_malformed_profiles_naming_the_file_and_field(tmp_path, doc, needle):
    bad = tmp_path / "bad.json"
    bad.write_text(doc)
    good = tmp_path / "good.json"
    good.write_text('{"model": "m", "param": "p", "values": [1, 2, 3], "mean_r2": [0.5, 0.6, 0.7]}')
    _one_line(_wfm("anova", str(good), str(bad)), str(bad), needle)


@pytest.mark.parametrize(("content", "needle"), [
    ("x,Curve1\n1,2\n3\n", "line 3: expected two columns"),
    ("1,2\n", "line 1: data before the first"),
    ("x,Curve1\n1,abc\n", "line 2: a value that is not a number"),
    ("x,Curve1\n1,inf\n", "line 2: a value that is not finite"),
    ("x,Curve1\n", "no series of digitised points"),
])
def test_a_malformed_kirsch_file_is_refused_naming_the_line(tmp_path, content, needle):
    kirsch = tmp_path / "kirsch"
    kirsch.mkdir()
    for name in ("fig_KirschBoskovRymer1994_Fig12_K.csv", "fig_KirschBoskovRymer1994_Fig12_D.csv"):
        (kirsch / name).write_text(content)
    _one_line(_wfm("impedance-table", "--model", "hill", "--params", str(CAT), "--kirsch", str(kirsch),
                   "--forces", "5"), "Fig12_K.csv", needle)


def test_uncertainty_refuses_an_output_that_is_another_json(tmp_path):
    out = tmp_path / "list.json"
    out.write_text("[1, 2, 3]")
    _one_line(_wfm("uncertainty", "--model", "wfm-exp", "--params", str(CAT), "--out", str(out), "--n", "1",
                   "--workers", "1", "--max-evals", "1"), "is not an uncertainty file")
    assert out.read_text() == "[1, 2, 3]"


def test_bag_recover_tells_a_damaged_bag_with_metadata_from_a_whole_one(tmp_path):
    import shutil

    bag = tmp_path / "bag"
    shutil.copytree(ROOT / "bags" / "example_hl2002_7A50", bag)
    mcap = next(bag.glob("*.mcap"))
    data = bytearray(mcap.read_bytes())
    data[len(data) // 2] ^= 0x40
    mcap.write_bytes(bytes(data))
    _one_line(_wfm("bag-recover", str(bag)), "has its metadata, but", "is damaged", "nothing changed")
    mcap.write_bytes(b"garbage" * 100)
    _one_line(_wfm("bag-recover", str(bag)), "not an MCAP file")
