"""A muscle's architecture read from MuJoCo (its own normalisation) and OpenSim (.osim)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from wfm_core.bodies.architecture import (  # noqa: E402
    BodyModelError,
    MuscleArchitecture,
    mujoco_muscle_architecture,
    read_osim_muscles,
)
from wfm_core.bodies.mujoco_body import resolve_mjcf  # noqa: E402

FIXTURES = Path(__file__).parent / "fixtures"
ELBOW = resolve_mjcf("myoelbow")


@pytest.fixture(scope="module")
def elbow():
    return mujoco.MjModel.from_xml_path(str(ELBOW))


def test_mujoco_architecture_is_what_mujocos_own_muscle_function_says(elbow):
    """At the actuator length the architecture calls optimal (tendon slack + L0), MuJoCo's
    gain is -F0 at zero velocity; one L0 shorter it is at normalised length 0; FV is 0
    at the shortening velocity L0 vmax. Checked on every muscle of the elbow."""
    for i in range(elbow.nu):
        arch = mujoco_muscle_architecture(elbow, i, "elbow")
        prm = np.ascontiguousarray(elbow.actuator_gainprm[i][:9])
        lr = np.ascontiguousarray(elbow.actuator_lengthrange[i])
        acc0 = float(elbow.actuator_acc0[i])
        optimal = arch.tendon_slack_length + arch.optimal_fiber_length
        gain = mujoco.mju_muscleGain(optimal, 0.0, lr, acc0, prm)
        assert gain == pytest.approx(-arch.max_isometric_force, rel=1e-12)
        # Normalised length is linear in actuator length with slope 1 / L0: 1.1 L0 past
        # optimal is where the bump of FL sits at L = 1.1.
        past = mujoco.mju_muscleGain(optimal + 0.1 * arch.optimal_fiber_length, 0.0, lr, acc0, prm)
        lmax = prm[5]
        mid = 0.5 * (1.0 + lmax)
        x = (1.1 - 1.0) / (mid - 1.0)  # MuJoCo's bump: 1 - x^2 / 2 on [1, mid]
        assert past / gain == pytest.approx(1.0 - 0.5 * x * x, rel=1e-9)
        stop = mujoco.mju_muscleGain(optimal, -arch.optimal_fiber_length * prm[6], lr, acc0, prm)
        assert stop == pytest.approx(0.0, abs=1e-9 * arch.max_isometric_force)
        assert arch.pennation_angle_at_optimal == 0.0


def test_mujoco_values_match_the_opensim_model_myosuite_was_converted_from(elbow):
    """MyoSuite's elbow comes from OpenSim's arm26 (Delp et al.): the normalisation
    recovers its biceps long head, 0.1157 m optimal fibre and 0.2723 m tendon slack."""
    i = mujoco.mj_name2id(elbow, mujoco.mjtObj.mjOBJ_ACTUATOR, "BIClong")
    arch = mujoco_muscle_architecture(elbow, i, "elbow")
    assert arch.optimal_fiber_length == pytest.approx(0.1157, abs=5e-4)
    assert arch.tendon_slack_length == pytest.approx(0.2723, abs=5e-4)


def test_an_actuator_that_is_not_a_muscle_is_refused():
    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body><joint name="j" type="hinge"/><geom size="0.1"/></body></worldbody>'
        '<actuator><motor name="m" joint="j"/></actuator></mujoco>')
    with pytest.raises(BodyModelError, match="actuator 'm': not a muscle"):
        mujoco_muscle_architecture(model, 0, "x.xml")


def test_osim_reader_finds_what_opensim_reports():
    """The fixture was written by OpenSim 4.6 and read back by it (make_osim_fixture.py):
    the reader finds each muscle's four values as OpenSim does, both muscle classes."""
    expected = json.loads((FIXTURES / "two_muscle_arm_expected.json").read_text())["muscles"]
    found = read_osim_muscles(FIXTURES / "two_muscle_arm.osim")
    assert [m.name for m in found] == [e["name"] for e in expected]
    for muscle, want in zip(found, expected):
        for key in ("max_isometric_force", "optimal_fiber_length", "tendon_slack_length",
                    "pennation_angle_at_optimal"):
            assert getattr(muscle, key) == pytest.approx(want[key], rel=1e-12), (muscle.name, key)
    assert [m.name for m in read_osim_muscles(FIXTURES / "two_muscle_arm.osim", ["triceps", "biceps"])] == \
        ["triceps", "biceps"]


def test_osim_reader_refuses_what_is_not_a_model(tmp_path):
    bomb = tmp_path / "bomb.osim"
    bomb.write_text('<?xml version="1.0"?><!DOCTYPE a [<!ENTITY x "xxxxxxxxxx"><!ENTITY y "&x;&x;&x;&x;">]>'
                    '<OpenSimDocument><Model>&y;</Model></OpenSimDocument>')
    with pytest.raises(BodyModelError, match="not a readable OpenSim model"):
        read_osim_muscles(bomb)
    other = tmp_path / "other.osim"
    other.write_text("<html><body>hello</body></html>")
    with pytest.raises(BodyModelError, match="root element is not OpenSimDocument"):
        read_osim_muscles(other)
    broken = tmp_path / "broken.osim"
    broken.write_text((FIXTURES / "two_muscle_arm.osim").read_text().replace(
        "<max_isometric_force>798.5<", "<max_isometric_force>lots<", 1))
    with pytest.raises(BodyModelError, match="triceps.*max_isometric_force: expected a number"):
        read_osim_muscles(broken)
    negative = tmp_path / "negative.osim"
    negative.write_text((FIXTURES / "two_muscle_arm.osim").read_text().replace(
        "<optimal_fiber_length>0.1340", "<optimal_fiber_length>-0.1340", 1))
    with pytest.raises(BodyModelError, match="optimal_fiber_length must be a positive number of m"):
        read_osim_muscles(negative)
    with pytest.raises(BodyModelError, match="no muscle named 'deltoid'"):
        read_osim_muscles(FIXTURES / "two_muscle_arm.osim", ["deltoid"])
    with pytest.raises(BodyModelError, match="missing.osim: cannot read: No such file"):
        read_osim_muscles(tmp_path / "missing.osim")


def test_a_left_out_property_has_opensims_default(tmp_path):
    text = (FIXTURES / "two_muscle_arm.osim").read_text()
    start = text.index("<tendon_slack_length>0.1429")
    end = text.index("</tendon_slack_length>", start) + len("</tendon_slack_length>")
    path = tmp_path / "default.osim"
    path.write_text(text[:start] + text[end:])
    triceps = read_osim_muscles(path, ["triceps"])[0]
    assert triceps.tendon_slack_length == 0.2 and "default tendon_slack_length" in triceps.source


def test_architecture_checks_its_numbers():
    with pytest.raises(BodyModelError, match="max_isometric_force must be a positive number of N"):
        MuscleArchitecture("m", float("nan"), 0.1, 0.2, 0.0, source="here")
    with pytest.raises(BodyModelError, match="pennation_angle_at_optimal must lie in"):
        MuscleArchitecture("m", 100.0, 0.1, 0.2, 2.0, source="here")
