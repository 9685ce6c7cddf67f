"""Every kind of broken input file through the `wfm` command: one line naming the file
(and the field where there is one), exit code 2, no traceback, nothing overwritten."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import CAT, CONFIG, HL_FILES

pytest.importorskip("mcap")

ISOMETRIC = CONFIG / "protocols" / "isometric.yaml"


def _wfm(*args: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "wfm_core.cli", *args], capture_output=True, text=True)


def _cut(text: str, fraction: float = 0.5) -> str:
    return text[: int(len(text) * fraction)]


def _param_cases(tmp: Path) -> dict[str, tuple[str, str]]:
    good = CAT.read_text()
    assert good.count("{value: 21.0, unit: N,") == 1  # the cases below edit this entry
    return {
        "truncated YAML": (_cut(good, 0.37), ""),
        "not YAML": ("parameters: [unclosed\n", "not valid YAML"),
        "wrong unit": (good.replace("{value: 21.0, unit: N,", "{value: 21.0, unit: m,", 1), "max_isometric_force"),
        "out of bounds": (good.replace("{value: 21.0, unit: N,", "{value: 2100.0, unit: N,", 1),
                          "max_isometric_force"),
        "missing value": (good.replace("{value: 21.0, unit: N,", "{unit: N,", 1), "max_isometric_force"),
        "empty file": ("", ""),
    }


def _protocol_cases(tmp: Path) -> dict[str, tuple[str, str]]:
    good = ISOMETRIC.read_text()
    return {
        "truncated YAML": (_cut(good, 0.6), ""),
        "wrong unit": (good.replace("unit: s", "unit: mm", 1), ""),
        "unknown field": (good.replace("\ntrials:", "\ntrails: []\ntrials:", 1), "trails"),
        "empty file": ("", ""),
    }


def _check(result: subprocess.CompletedProcess, path: Path, field: str) -> None:
    assert result.returncode == 2, result.stdout + result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    assert "Traceback" not in result.stderr
    assert str(path) in lines[0] or path.name in lines[0], lines[0]
    if field:
        assert field in lines[0], lines[0]


def _simulate_refuses(tmp_path, cases: dict[str, tuple[str, str]], kind: str, args_for) -> None:
    """Each case written to a file and passed to `wfm simulate` through `args_for(path)`:
    refused as `_check` requires, and the existing output left as it was."""
    out = tmp_path / "keep.csv"
    for case, (text, field) in cases.items():
        out.write_text("precious")
        bad = tmp_path / f"{kind}_{case.replace(' ', '_')}.yaml"
        bad.write_text(text)
        _check(_wfm("simulate", *args_for(bad), "--out", str(out)), bad, field)
        assert out.read_text() == "precious", case


def test_bad_parameter_files(tmp_path):
    _simulate_refuses(tmp_path, _param_cases(tmp_path), "params",
                      lambda bad: ["--model", "wfm-exp", "--params", str(bad), "--protocol", str(ISOMETRIC)])


def test_bad_protocol_files(tmp_path):
    _simulate_refuses(tmp_path, _protocol_cases(tmp_path), "protocol",
                      lambda bad: ["--model", "hill", "--params", str(CAT), "--protocol", str(bad)])


def test_bad_measurement_files(tmp_path):
    if not HL_FILES:
        pytest.skip("Herzog & Leonard data not found")
    good = HL_FILES[0].read_text()
    header, *rows = good.splitlines()
    cases = {
        "missing column": ("\n".join(",".join(r.split(",")[:-1]) for r in [header, *rows]), "L50 (mm)"),
        "truncated": (_cut(good, 0.5), ""),
        "wrong unit": (good.replace("L43 (mm)", "L43 (in)", 1), "L43"),
        "empty file": ("", ""),
    }
    for case, (text, field) in cases.items():
        bad = tmp_path / f"data_{case.replace(' ', '_')}.csv"
        bad.write_text(text)
        result = _wfm("evaluate", "--model", "hill", "--params", str(CAT), "--data", str(bad))
        _check(result, bad, field)


def test_bad_bags(tmp_path):
    empty = tmp_path / "empty_bag"
    empty.mkdir()
    metadata_only = tmp_path / "no_mcap"
    metadata_only.mkdir()
    (metadata_only / "metadata.yaml").write_text(
        "rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: mcap\n"
        "  relative_file_paths: [no_mcap_0.mcap]\n")
    bad_metadata = tmp_path / "bad_metadata"
    bad_metadata.mkdir()
    (bad_metadata / "metadata.yaml").write_text("just: [text\n")
    garbage = tmp_path / "garbage_mcap"
    garbage.mkdir()
    (garbage / "metadata.yaml").write_text(
        "rosbag2_bagfile_information:\n  version: 9\n  storage_identifier: mcap\n"
        "  relative_file_paths: [garbage_mcap_0.mcap]\n")
    (garbage / "garbage_mcap_0.mcap").write_bytes(b"not an mcap file at all")
    fifo = tmp_path / "fifo_mcap"  # was called "missing"
    fifo.mkdir()
    (fifo / "metadata.yaml").write_text((garbage / "metadata.yaml").read_text().replace("garbage", "fifo"))
    os.mkfifo(fifo / "fifo_mcap_0.mcap")
    for bag, message in ((empty, "no metadata.yaml"), (metadata_only, "is missing"),
                         (bad_metadata, "not valid YAML"), (garbage, "not an MCAP file"),
                         (fifo, "fifo_mcap_0.mcap listed in metadata.yaml: not a regular file (a FIFO)"),
                         (tmp_path / "absent", "not a bag folder")):
        for command in (["bag-info", str(bag)], ["bag-eval", str(bag), "--data", "x.csv"]):
            result = _wfm(*command)
            _check(result, bag, message)
    result = _wfm("bag-recover", str(empty))
    _check(result, empty, "expected one .mcap")
    before = (metadata_only / "metadata.yaml").read_text()
    result = _wfm("bag-recover", str(metadata_only))
    _check(result, metadata_only, "listed in metadata.yaml is missing")
    assert (metadata_only / "metadata.yaml").read_text() == before


def test_bag_info_takes_the_bag_folder_or_its_mcap(tmp_path):
    from tests.helpers import ROOT

    example = ROOT / "bags" / "example_hl2002_7A50"
    mcap = next(example.glob("*.mcap"))
    by_folder, by_file = _wfm("bag-info", str(example)), _wfm("bag-info", str(mcap))
    assert by_folder.returncode == 0 and by_file.returncode == 0
    assert by_file.stdout.splitlines()[1:] == by_folder.stdout.splitlines()[1:]  # all but the path line
    stray = tmp_path / "stray.mcap"
    stray.write_bytes(mcap.read_bytes())
    result = _wfm("bag-info", str(stray))
    assert result.returncode == 2 and "pass the bag folder" in result.stderr and result.stderr.count("\n") == 1
