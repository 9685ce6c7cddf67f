"""The Herzog & Leonard loader and the rules that recover each trial's protocol."""

from __future__ import annotations

import pytest

from tests.helpers import CONFIG
from wfm_core.experiments import ExperimentFileError, describe_trial, load_herzog_leonard
from wfm_core.protocols import load_protocol


def _described(hl_files):
    out = {}
    for path in hl_files:
        label = path.stem.replace("dataHerzogLeonard2002Figure", "")
        for m in load_herzog_leonard(path):
            out[f"{label}/{m.trial}"] = (m, describe_trial(m, label))
    return out


def test_kinds_speeds_and_lengths_match_the_data_readme(hl_files):
    trials = _described(hl_files)
    # From data/README.md: trial, kind, start and end length [mm], speed [mm/s].
    expected = {
        "7A/43": ("isometric", 0, 0, 0), "7A/44": ("isometric", 9, 9, 0),
        "7A/45": ("active_stretch", 6, 9, 3), "7A/47": ("active_stretch", 3, 9, 3),
        "7A/49": ("passive_stretch", 0, 9, 3), "7A/50": ("active_stretch", 0, 9, 3),
        "7C/59": ("isometric", 0, 0, 0), "7C/60": ("isometric", 9, 9, 0),
        "7C/61": ("active_stretch", 6, 9, 27), "7C/63": ("active_stretch", 3, 9, 27),
        "7C/65": ("active_stretch", 0, 9, 27), "7C/66": ("passive_stretch", 0, 9, 27),
    }
    assert sorted(trials) == sorted(expected)
    for tid, (kind, start_mm, end_mm, speed) in expected.items():
        m, trial = trials[tid]
        assert trial.kind == kind, tid
        assert trial.start_length_change * 1e3 == pytest.approx(start_mm, abs=0.15), tid
        end = trial.ramps[-1].end_length_change if trial.ramps else trial.start_length_change
        assert end * 1e3 == pytest.approx(end_mm, abs=0.15), tid
        # Short fast ramps are still accelerating: 10 % on speed, from the data alone.
        assert trial.stretch_speed * 1e3 == pytest.approx(speed, rel=0.10, abs=1e-9), tid


def test_stimulation_windows_match_digitised_key_points(hl_files):
    # digitizedKeyPointsHerzogLeonard2002.csv: onset t0 about 0.95-0.98 s; just before
    # deactivation t4 about 9.9 s (7A) and 7.47-7.5 s (7C).
    for tid, (_m, trial) in _described(hl_files).items():
        if trial.kind == "passive_stretch":
            assert trial.stimulation is None
            continue
        assert trial.stimulation.on == pytest.approx(0.96, abs=0.05), tid
        expected_off = 9.95 if tid.startswith("7A") else 7.52
        assert trial.stimulation.off == pytest.approx(expected_off, abs=0.15), tid


def test_committed_protocol_is_what_the_rules_give(hl_files):
    committed = load_protocol(CONFIG / "protocols" / "herzog_leonard_2002_fig7.yaml")
    for tid, (_m, trial) in _described(hl_files).items():
        c = committed.trial(tid)
        assert (c.kind, len(c.ramps)) == (trial.kind, len(trial.ramps))
        assert c.start_length_change == pytest.approx(trial.start_length_change, abs=1e-9)
        for a, b in zip(c.ramps, trial.ramps):
            assert (a.start, a.velocity, a.end_length_change) == pytest.approx(
                (b.start, b.velocity, b.end_length_change), rel=1e-8)


def test_loader_converts_to_si(hl_files):
    m = load_herzog_leonard(hl_files[0])[0]
    assert m.length_change.max() < 0.02  # metres, not millimetres
    assert m.time[1] - m.time[0] == pytest.approx(0.01)  # 100 Hz


@pytest.mark.parametrize(("content", "message"), [
    ("Time (s),F1 (N)\n0,1\n0.01,2\n0.02,3\n", r"column 'L1 \(mm\)': missing"),
    ("t,F1 (N),L1 (mm)\n0,1,0\n0.01,2,0\n0.02,3,0\n", r"column 1: expected 'Time \(s\)'"),
    ("Time (s),F1 (N),L1 (m)\n0,1,0\n0.01,2,0\n0.02,3,0\n", r"column 3 'L1 \(m\)': expected"),
    ("Time (s),F1 (N),L1 (mm)\n0,1,0\n0.01,x,0\n0.02,3,0\n", r"row 3: a value that is not a number"),
    # Three rows make no trial: it cannot hold the windows the metrics score.
    ("Time (s),F1 (N),L1 (mm)\n0,1,0\n0.01,2,0\n0.02,3,0\n", r"3 samples over 0.02 s; a trial needs"),
    ("Time (s),F1 (N),L1 (mm)\n0,1,0\n0.01,\xff,0\n0.02,3,0\n", r"not UTF-8 text"),
    ("Time (s),F1 (N),L1 (mm)\n0,1,0\n", r"expected a header row and at least two data rows"),
    ("Time (s),F1 (N),L1 (mm)\n0,1,0\n0.01,2\n0.02,3,0\n", r"rows do not all have 3 columns"),
])
def test_bad_files_are_refused(tmp_path, content, message):
    path = tmp_path / "bad.csv"
    path.write_bytes(content.encode("latin-1"))
    with pytest.raises(ExperimentFileError, match=message) as info:
        load_herzog_leonard(path)
    assert str(path) in str(info.value)
