"""Body protocol files: what they hold, in SI, and every bad field refused by name."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.helpers import CAT, CONFIG
from wfm_core.bodies.protocol import Schedule, load_body_protocol
from wfm_core.parameters import load_parameter_set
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
    (("name: elbow_eccentric", "name: elbow_eccentric\nkeyframe: 3"), "keyframe: expected the name of one"),
    (("name: elbow_eccentric", "name: elbow_eccentric\nkeyframe: ''"), "keyframe: expected the name of one"),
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


def test_csv_errors_name_the_files_own_line_numbers(tmp_path):
    """Comments and blank lines count: the line an error names is the file's."""
    path = tmp_path / "a.csv"
    path.write_text("# recorded 2026-12-24\n# by hand\n\ntime_s,BIClong\n0,0\n\n# pause\n1,x\n")
    with pytest.raises(ProtocolFileError, match="line 8: a field that is not a number"):
        load_body_protocol(path)
    path.write_text("# a comment\ntime,BIClong\n0,0\n")
    with pytest.raises(ProtocolFileError, match="line 2: the first column must be time_s"):
        load_body_protocol(path)
    path.write_text('time_s,"BIClong"\n0,0.25\n2,0.5\n')  # quoted as spreadsheets write it
    assert list(load_body_protocol(path).activation.at(1.0, ["BIClong"])) == [0.375]


def test_a_keyframe_starts_the_run_and_an_unknown_one_is_one_line(tmp_path):
    """A protocol's keyframe is where the body starts (the legs' `osl_forward`: a step
    forward, the right hip flexed 45 deg more than the reference posture); a name the
    model lacks is an error naming it."""
    pytest.importorskip("mujoco")
    import mujoco

    from wfm_core.bodies.mujoco_body import BodyModelError, MuJoCoBody
    from wfm_core.bodies.protocol import body_protocol_from_document
    from wfm_core.bodies.run import run_body

    doc = {"name": "still", "duration": {"value": 0.004, "unit": "s"}, "keyframe": "osl_forward",
           "activation": {"time": {"values": [0.0], "unit": "s"}, "muscles": {"soleus_l": [0.0]}}}
    body = MuJoCoBody("osl", "hill", load_parameter_set(CAT), muscle_names=["soleus_l"], named="osl")
    key = mujoco.mj_name2id(body.mj_model, mujoco.mjtObj.mjOBJ_KEY, "osl_forward")
    hip = body.joint_address("hip_flexion_r")[0]
    assert body.mj_model.key_qpos[key][hip] - body.mj_model.qpos0[hip] == pytest.approx(math.radians(45.0), abs=0.01)
    run = run_body(body, body_protocol_from_document(doc, "still.yaml"))
    assert run.joints[0][run.joint_names.index("hip_flexion_r")] == pytest.approx(body.mj_model.key_qpos[key][hip],
                                                                                  abs=1e-3)
    reference = run_body(body, body_protocol_from_document({k: v for k, v in doc.items() if k != "keyframe"},
                                                           "reference.yaml"))
    assert reference.joints[0][run.joint_names.index("hip_flexion_r")] == pytest.approx(body.mj_model.qpos0[hip],
                                                                                        abs=1e-3)
    with pytest.raises(BodyModelError, match="no keyframe named 'sit'"):
        run_body(body, body_protocol_from_document({**doc, "keyframe": "sit"}, "sit.yaml"))
