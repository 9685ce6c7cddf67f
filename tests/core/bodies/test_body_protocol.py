"""Body protocol files: what they hold, in SI, and every bad field refused by name."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.helpers import CONFIG
from wfm_core.bodies.protocol import Schedule, load_body_protocol
from wfm_core.protocols import ProtocolFileError

ECCENTRIC = CONFIG / "bodies" / "elbow_eccentric.yaml"


def test_the_eccentric_protocol_in_si():
    p = load_body_protocol(ECCENTRIC)
    assert p.duration == 8.0 and p.model == "myoelbow" and p.driven_muscles == ("BIClong", "BICshort", "BRA")
    assert p.initial_positions["r_elbow_flex"] == (pytest.approx(math.radians(110.0)), "angle")
    assert p.joint_loads.table(0.55) == {"r_elbow_flex": pytest.approx(-18.0)}
    assert list(p.activation.at(3.0, ["BRA", "TRIlong"])) == [0.5, 0.0]


def test_the_sampler_is_the_schedule():
    schedule = Schedule(np.array([0.0, 0.5, 0.6, 2.0]), {"a": np.array([0.0, 0.2, 1.0, 0.3]),
                                                          "b": np.array([1.0, 1.0, 0.0, 0.0])})
    at = schedule.sampler(["b", "missing", "a"])
    for t in (-1.0, 0.0, 0.25, 0.5, 0.55, 0.6, 1.3, 2.0, 7.0):
        np.testing.assert_allclose(at(t), schedule.at(t, ["b", "missing", "a"]), rtol=0, atol=1e-15)


@pytest.mark.parametrize("change,message", [
    (("{value: 8.0, unit: s}", "{value: -1, unit: s}"), "duration.value: must be positive"),
    (("{value: 8.0, unit: s}", "{value: 8.0, unit: N}"), "duration.unit"),
    (("values: [0.0, 0.5, 0.6]", "values: [0.0, 0.6, 0.5]"), "times must increase strictly"),
    (("r_elbow_flex: [-12.0, -12.0, -24.0]", "r_elbow_flex: [-12.0, -24.0]"), "expected a list of 3 values"),
    (("r_elbow_flex: [-12.0, -12.0, -24.0]", "r_elbow_flex: [-12.0, .nan, -24.0]"), "expected a finite number"),
    (("r_elbow_flex: [-12.0, -12.0, -24.0]", "r_elbow_flex: [-12.0, 1.0e+300, -24.0]"), "loads must be at most"),
    (("    BRA: [0.5]", "    BRA: [1.5]"), "activations must be numbers in [0, 1]"),
    (("    BRA: [0.5]", "    BRA: [yes]"), "expected a number"),
    (("unit: N*m", "unit: lbf"), "use 'N*m' (hinge joints) or 'N' (slide joints)"),
    (("{value: 110, unit: deg}", "{value: 110, unit: furlong}"), "initial_positions.r_elbow_flex.unit"),
    (("driven_muscles: [BIClong, BICshort, BRA]", "driven_muscles: 3"), "driven_muscles: expected a list"),
    (("name: elbow_eccentric", "name: elbow_eccentric\nspeed: 3"), "speed: unknown field"),
])
def test_bad_fields_are_refused_by_name(tmp_path, change, message):
    text = ECCENTRIC.read_text()
    assert change[0] in text
    bad = tmp_path / "bad.yaml"
    bad.write_text(text.replace(change[0], change[1], 1))
    with pytest.raises(ProtocolFileError, match=None) as info:
        load_body_protocol(bad)
    assert message in str(info.value) and str(bad) in str(info.value)


def test_csv_activations(tmp_path):
    path = tmp_path / "a.csv"
    path.write_text("# recorded\ntime_s,BIClong,BRA\n0,0,0.1\n1.5,0.5,0.1\n")
    p = load_body_protocol(path)
    assert p.duration == 1.5 and list(p.activation.at(0.75, ["BIClong", "BRA"])) == [0.25, 0.1]
    for text, message in (("time,BIClong\n0,0\n", "first column must be time_s"),
                          ("time_s,BIClong\n0,0\n1,x\n", "line 3: a field that is not a number"),
                          ("time_s,BIClong\n0,0\n0,0.2\n", "times must increase strictly"),
                          ("time_s,BIClong,BIClong\n0,0,0\n", "a column is named twice")):
        path.write_text(text)
        with pytest.raises(ProtocolFileError, match=None) as info:
            load_body_protocol(path)
        assert message in str(info.value)
