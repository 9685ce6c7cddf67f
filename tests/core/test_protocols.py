"""Protocols as data: committed files load, trajectories are what the file says, bad
files are refused naming the file and the field."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from tests.helpers import CONFIG
from wfm_core.protocols import ProtocolFileError, load_protocol
from wfm_core.safe_io import dump_yaml  # noqa: E402

PROTOCOLS = sorted((CONFIG / "protocols").glob("*.yaml"))


@pytest.mark.parametrize("path", PROTOCOLS, ids=[p.stem for p in PROTOCOLS])
def test_committed_protocols_load(path):
    protocol = load_protocol(path)
    assert protocol.trials and protocol.sample_rate > 0


def test_lemoyne_table1_has_the_six_speeds():
    protocol = load_protocol(CONFIG / "protocols" / "lemoyne2014_table1.yaml")
    speeds = [round(t.stretch_speed * 1e3, 6) for t in protocol.trials if t.kind == "active_stretch"]
    assert speeds == [27, 24, 20, 14, 10, 5]


def test_ramp_trajectory_and_velocity():
    trial = load_protocol(CONFIG / "protocols" / "ramp_stretch.yaml").trial("stretch")
    t = np.linspace(0, trial.duration, 30001)
    x = trial.length_change(t)
    assert x[0] == 0.0 and x[-1] == pytest.approx(2e-3)
    ramp = trial.ramps[0]
    inside = (t > ramp.start + 1e-3) & (t < ramp.start + 0.199)
    assert np.gradient(x, t)[inside] == pytest.approx(10e-3, rel=1e-6)
    assert trial.velocity(t)[inside] == pytest.approx(10e-3)
    assert (trial.velocity(t)[t > ramp.start + 0.2 + 1e-6] == 0).all()
    a = trial.activation(t)
    assert a[(t > 0.2) & (t < 2.2)].min() == 1.0 and a[t < 0.2].max() == 0.0 and a[t >= 2.2].max() == 0.0


def _doc():
    return yaml.safe_load((CONFIG / "protocols" / "ramp_stretch.yaml").read_text())


def _set(path_keys, value):
    def mutate(d):
        node = d
        for k in path_keys[:-1]:
            node = node[k]
        node[path_keys[-1]] = value
    return mutate


BAD = {
    "unknown field": (_set(["trials", 0, "speed"], 3), r"trials\[0\].speed: unknown field"),
    "wrong unit": (_set(["trials", 0, "duration", "unit"], "mm"), r"trials\[0\].duration.unit: unit 'mm'"),
    "bad kind": (_set(["trials", 0, "kind"], "eccentric"), r"trials\[0\].kind: 'eccentric' is not one of"),
    "isometric with a ramp": (_set(["trials", 0, "kind"], "isometric"), r"an isometric trial has no ramps"),
    "passive with stimulation": (_set(["trials", 0, "kind"], "passive_stretch"), r"a passive trial has no stimulation"),
    "negative duration": (_set(["trials", 0, "duration", "value"], -1),
                          r"trials\[0\].duration.value: must be positive"),
    "ramp past the end": (_set(["trials", 0, "duration", "value"], 1.1), r"stimulation: needs start < end <= duration"),
    "ramp away from its end": (_set(["trials", 0, "ramps", 0, "velocity", "value"], -10),
                               r"ramps\[0\].velocity: must be non-zero and point towards"),
    "activation above one": (_set(["trials", 0, "stimulation", "activation"], 1.5),
                             r"stimulation.activation: expected a number in \(0, 1\]"),
    "missing trials": (lambda d: d.pop("trials"), r"trials: missing"),
    "duplicate ids": (_set(["trials", 1, "id"], "stretch"), r"trials: duplicate id 'stretch'"),
    "string number": (_set(["sample_rate", "value"], "fast"), r"sample_rate.value: expected a finite number"),
    "id as a list": (_set(["trials", 0, "id"], ["stretch"]), r"trials\[0\].id: expected a string, got a list"),
}


@pytest.mark.parametrize("case", sorted(BAD))
def test_bad_protocols_are_refused(tmp_path, case):
    mutate, message = BAD[case]
    doc = _doc()
    mutate(doc)
    path = tmp_path / "bad.yaml"
    path.write_text(dump_yaml(doc))
    with pytest.raises(ProtocolFileError, match=message) as info:
        load_protocol(path)
    assert str(path) in str(info.value)


def test_yaml_on_off_keys_are_caught(tmp_path):
    # YAML 1.1 turns bare `on:`/`off:` into booleans; the reader says so instead of guessing.
    text = (CONFIG / "protocols" / "ramp_stretch.yaml").read_text().replace("start:", "on:", 1)
    path = tmp_path / "onoff.yaml"
    path.write_text(text)
    with pytest.raises(ProtocolFileError, match=r"onoff.yaml: trials\[0\].stimulation.True: a key read as a boolean"):
        load_protocol(path)
