"""Our muscles driving a MuJoCo body: MuJoCo applies exactly the model's force, the
model in a body is the model in a dish, a Hill model matched to MuJoCo's curves moves
the elbow as MuJoCo's own muscles do, and titin holds a lowered load where a muscle
without it gives way."""

from __future__ import annotations

import math

import numpy as np
import pytest

mujoco = pytest.importorskip("mujoco")

from tests.helpers import CONFIG  # noqa: E402
from wfm_core.bodies.architecture import BodyModelError  # noqa: E402
from wfm_core.bodies.mujoco_body import MuJoCoBody  # noqa: E402
from wfm_core.bodies.native import matching_hill_values  # noqa: E402
from wfm_core.bodies.protocol import BodyProtocol, Schedule, load_body_protocol  # noqa: E402
from wfm_core.bodies.run import run_body  # noqa: E402
from wfm_core.driver import simulate  # noqa: E402
from wfm_core.parameters import load_parameter_set  # noqa: E402
from wfm_core.validation import control_start  # noqa: E402

FITTED = CONFIG / "parameter_sets" / "fitted"
FLEXORS = ["BIClong", "BICshort", "BRA"]


@pytest.fixture(scope="module")
def wfm_set():
    return load_parameter_set(FITTED / "wfm-exp_parallel.yaml")


def test_with_the_joint_locked_mujoco_applies_the_dish_models_force(wfm_set):
    """Elbow locked (its joint removed): every muscle's length is constant, and the force
    MuJoCo applies along each tendon (actuator_force, tension negative) is, step by step,
    the force the same model gives in a dish (wfm_core.driver.simulate) for the same
    activation and length, to 1e-9 relative: no lag, no leftover gain, bias or clamp."""
    body = MuJoCoBody("myoelbow", "wfm-exp", wfm_set, lock_joints=["r_elbow_flex"])
    n = len(body.muscles)
    schedule = Schedule(np.array([0.0, 0.2, 0.25, 1.0, 1.05, 1.6]),
                        {name: np.array([0.0, 0.0, 0.8, 0.8, 0.1, 0.1]) * (0.5 + 0.1 * k)
                         for k, name in enumerate(body.muscle_names)})
    body.reset(activation=0.0)
    length = body.lengths()
    steps = 800
    applied = np.empty((steps, n))
    commands = np.empty((steps, n))
    for k in range(steps):
        commands[k] = schedule.at(body.time, body.muscle_names)
        body.step(commands[k])
        applied[k] = -body.mj_data.actuator_force[body.actuators]
        assert np.array_equal(body.lengths(), length)
    dish = simulate(body.muscle_model, np.arange(steps + 1) * body.dt, np.vstack([np.zeros(n), commands]),
                    np.tile(length, (steps + 1, 1)))
    expected = dish.outputs["total_force"][1:]
    assert applied.max() > 100.0  # the muscles did pull
    np.testing.assert_allclose(applied, expected, rtol=1e-9, atol=1e-9 * applied.max())


def test_the_joint_torque_is_the_forces_through_the_moment_arms(wfm_set):
    """On the free elbow, the joint torque MuJoCo applies is the sum of each muscle's force
    times its moment arm dL/dq (by finite differences of MuJoCo's own lengths)."""
    body = MuJoCoBody("myoelbow", "wfm-exp", wfm_set)
    m, d = body.mj_model, body.mj_data
    body.reset({"r_elbow_flex": 1.2}, 0.4)
    for _ in range(50):
        out = body.step(0.4)
    q = d.qpos[0]
    arms = []
    for sign in (1, -1):
        d.qpos[0] = q + sign * 1e-6
        mujoco.mj_kinematics(m, d)
        mujoco.mj_comPos(m, d)
        mujoco.mj_tendon(m, d)
        mujoco.mj_transmission(m, d)
        arms.append(body.lengths())
    moment = (arms[0] - arms[1]) / 2e-6
    d.qpos[0] = q
    mujoco.mj_forward(m, d)  # the forces of the last step are in ctrl; forward recomputes the torque
    torque = float(d.qfrc_actuator[0])
    assert torque == pytest.approx(float(np.sum(moment * -out["total_force"])), rel=1e-6)
    assert abs(torque) > 1.0


def test_a_hill_model_matched_to_mujocos_curves_moves_the_elbow_as_mujocos_muscles_do():
    """Same elbow, same excitation (flexors 0.05 -> 0.4 over a second, triceps at 0.05),
    MuJoCo's muscles against our Hill model with curves fitted to each of theirs
    (wfm_core.bodies.native). Measured: RMS 4.0 deg over the 3 s, 12 deg at most while
    the elbow swings, 1.6 deg apart when it comes to rest. Not closer because the curve
    shapes differ (corners and an exponential passive curve against MuJoCo's splines),
    our tendon is stiff but not rigid, and our activation time constants are fixed where
    MuJoCo's depend on activation. The cat soleus curves, unmatched, miss by far more."""
    hill = load_parameter_set(FITTED / "hill.yaml")
    native = MuJoCoBody("myoelbow", "hill", hill, native=True)
    values = [matching_hill_values(native.mj_model, m.actuator, hill) for m in native.muscles]
    matched = MuJoCoBody("myoelbow", "hill", hill, overrides={k: np.array([v[k] for v in values])
                                                               for k in values[0]})
    unmatched = MuJoCoBody("myoelbow", "hill", hill)
    excitation = {m: np.array([0.05, 0.05, 0.4, 0.4]) for m in FLEXORS}
    excitation |= {m: np.full(4, 0.05) for m in ("TRIlong", "TRIlat", "TRImed")}
    protocol = BodyProtocol("compare", "", 3.0, Schedule(np.array([0.0, 0.5, 1.5, 3.0]), excitation),
                            initial_positions={"r_elbow_flex": (math.radians(60.0), "angle")})
    angles = [np.degrees(run_body(b, protocol).joint("r_elbow_flex")) for b in (native, matched, unmatched)]
    rms = [float(np.sqrt(np.mean((a - angles[0]) ** 2))) for a in angles[1:]]
    final = [abs(float(a[-1] - angles[0][-1])) for a in angles[1:]]
    print(f"RMS {rms[0]:.2f} deg matched, {rms[1]:.2f} deg cat curves; at rest {final[0]:.2f} / {final[1]:.2f} deg")
    assert rms[0] < 5.0 and final[0] < 2.5
    assert rms[1] > 3 * rms[0]


def test_titin_holds_a_lowered_load_where_a_muscle_without_it_gives_way(wfm_set):
    """config/bodies/elbow_eccentric.yaml: flexors at activation 0.5, the load on the hand
    doubled at 0.5 s, so they are stretched while active. With titin the elbow comes to
    rest, and each flexor then pulls more than it does isometrically at that angle and
    activation (force enhancement); with titin switched off (the same set, titin at its
    lower bounds) the elbow goes on extending, lower, with force near the isometric
    force (what is left is the eccentric force of the still lengthening muscle)."""
    protocol = load_body_protocol(CONFIG / "bodies" / "elbow_eccentric.yaml")
    results = {}
    for label, pset in (("titin", wfm_set), ("off", control_start(wfm_set, titin_off=True))):
        body = MuJoCoBody(protocol.model, "wfm-exp", pset, muscle_names=protocol.driven_muscles)
        run = run_body(body, protocol)
        q = run.joint("r_elbow_flex")
        last_second = math.degrees(abs(q[-1] - q[-int(round(1.0 / body.dt))]))
        held = run.forces["total_force"][-1]
        body.reset({"r_elbow_flex": float(q[-1])}, 0.5)
        isometric = body.muscle_model.outputs(body.state, body.lengths())["total_force"]
        results[label] = (math.degrees(q[-1]), last_second, held / isometric - 1.0, run.forces["titin_force"][-1])
    angle, drift, enhancement, titin = results["titin"]
    angle_off, drift_off, enhancement_off, titin_off = results["off"]
    print(results)
    assert drift < 0.2 < drift_off  # held still, against still giving way
    assert angle > angle_off + 3.0  # held higher
    assert np.all(enhancement > 0.04) and np.all(titin > 5.0)
    assert np.all(enhancement_off < 0.025) and np.all(titin_off < 0.5)


def test_bodies_refuse_what_they_cannot_drive(wfm_set, tmp_path):
    with pytest.raises(BodyModelError, match="no actuator named 'DELT1'"):
        MuJoCoBody("myoelbow", "wfm-exp", wfm_set, muscle_names=["DELT1"])
    no_muscles = tmp_path / "motor.xml"
    no_muscles.write_text('<mujoco><worldbody><body><joint name="j"/><geom size="0.1"/></body></worldbody>'
                          '<actuator><motor name="m" joint="j"/></actuator></mujoco>')
    with pytest.raises(BodyModelError, match="no muscle actuators"):
        MuJoCoBody(no_muscles, "wfm-exp", wfm_set)
    broken = tmp_path / "broken.xml"
    broken.write_text("<mujoco><worldbody><body>")
    with pytest.raises(BodyModelError, match="MuJoCo cannot read it"):
        MuJoCoBody(broken, "wfm-exp", wfm_set)
    with pytest.raises(BodyModelError, match="neither an MJCF file nor a MyoSuite model"):
        MuJoCoBody("myoelbo", "wfm-exp", wfm_set)
    body = MuJoCoBody("myoelbow", "wfm-exp", wfm_set)
    body.reset()
    for bad in (float("nan"), 1.5, -0.1):
        with pytest.raises(ValueError, match="activation must be finite and within"):
            body.step(bad)
    with pytest.raises(BodyModelError, match="no hinge or slide joint named 'knee'"):
        body.reset({"knee": 0.1})
