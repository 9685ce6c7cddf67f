"""The gymnasium environments (wfm_core.envs): gymnasium's own checker passes, a seeded
episode is the same episode, the observation means what it says, bad actions are
refused, the rewards are MyoSuite's (pose, stand), a vector of them steps, and the
legs' drop protocol runs through the standing env with every force a pull."""

from __future__ import annotations

import json
import math
import warnings

import numpy as np
import pytest

from tests.helpers import CONFIG
from tests.helpers.docs import python_block, run_example

gym = pytest.importorskip("gymnasium")
pytest.importorskip("mujoco")

ENV_ID = "wfm_core.envs:wfm/ElbowPose-v0"
LEG_ID = "wfm_core.envs:wfm/LegStand-v0"


@pytest.fixture(scope="module")
def env():
    e = gym.make(ENV_ID)
    yield e
    e.close()


def _episode(env, seed, steps=30, target="target_rad"):
    obs, info = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    trace = [obs]
    rewards = []
    for _ in range(steps):
        obs, reward, terminated, truncated, _ = env.step(rng.uniform(0.0, 1.0, env.action_space.shape))
        trace.append(obs)
        rewards.append(reward)
    return np.array(trace), np.array(rewards), info[target]


@pytest.fixture(scope="module")
def leg():
    e = gym.make(LEG_ID)
    yield e
    e.close()


@pytest.mark.parametrize("env_id", [ENV_ID, "wfm_core.envs:wfm/ElbowPoseMuJoCo-v0", LEG_ID,
                                    "wfm_core.envs:wfm/LegStandMuJoCo-v0"])
def test_gymnasium_s_checker_passes(env_id):
    from gymnasium.utils.env_checker import check_env

    e = gym.make(env_id)
    with warnings.catch_warnings():
        warnings.filterwarnings("ignore", message=".*infinity.*")  # velocities are unbounded, on purpose
        # The leg's prosthesis motors take their control in their own range, [-2.88, 2.88].
        warnings.filterwarnings("ignore", message=".*symmetric and normalized space.*")
        check_env(e.unwrapped, skip_render_check=True)
    e.close()


def test_a_seeded_episode_is_the_same_episode_and_another_seed_another(env):
    a, ra, target_a = _episode(env, 7)
    b, rb, target_b = _episode(env, 7)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(ra, rb)
    c, _, target_c = _episode(env, 8)
    assert target_c != target_a and not np.array_equal(a[0], c[0])


def test_the_observation_is_angle_velocity_error_and_each_muscle_s_state(env):
    obs, info = env.reset(seed=1)
    n = env.action_space.shape[0]
    assert n == 6 and obs.shape == (3 + 4 * n,)
    lo, hi = env.unwrapped.joint_range
    assert lo <= obs[0] <= hi and obs[1] == 0.0
    assert obs[2] == pytest.approx(info["target_rad"] - obs[0])
    lengths = obs[3:3 + n]
    assert np.all((lengths > 0.05) & (lengths < 1.0))  # the elbow's musculotendons, in metres
    at_rest = obs[3 + 2 * n:3 + 3 * n]
    assert np.all(at_rest >= 0.0) and at_rest.max() > 0.0  # passive force at rest, already in the reset's
    assert env.unwrapped.muscle_names == ("TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA")
    for _ in range(20):  # the extensors on: force, titin's included, and never a push
        obs, *_ = env.step(np.array([1.0, 1.0, 1.0, 0.0, 0.0, 0.0]))
        forces, titin = obs[3 + 2 * n:3 + 3 * n], obs[3 + 3 * n:]
        assert np.all(forces >= 0.0) and np.all(titin >= 0.0)
    assert forces[:3].min() > 10.0  # N, three active extensors


def test_a_scripted_pd_policy_reaches_and_holds_each_target():
    """No learning: activation 0.05 + 2 e - 0.2 v on the flexors, 0.05 - (2 e - 0.2 v) on
    the extensors (e the pose error [rad], v the angular velocity [rad/s]). Over the last
    20 steps (0.4 s) of each 2 s episode the elbow stays within MyoSuite's 0.35 rad
    threshold of its target (measured: at most 0.02-0.15 rad off over six seeds)."""
    env = gym.make(ENV_ID)
    for seed in range(4):
        obs, _ = env.reset(seed=seed)
        distances = []
        terminated = truncated = False
        while not (terminated or truncated):
            u = 2.0 * obs[2] - 0.2 * obs[1]
            obs, _, terminated, truncated, info = env.step(np.r_[np.full(3, 0.05 - u), np.full(3, 0.05 + u)].clip(0, 1))
            distances.append(info["pose_distance_rad"])
        assert truncated and len(distances) == 100
        assert max(distances[-20:]) < 0.35, (seed, distances[-20:])
    env.close()


def test_an_action_that_is_no_activation_is_refused_and_one_outside_0_1_clipped(env):
    env.reset(seed=2)
    with pytest.raises(ValueError, match="finite"):
        env.step(np.array([math.nan, 0, 0, 0, 0, 0]))
    with pytest.raises(ValueError, match="expected 6 activations"):
        env.step(np.zeros(5))
    clipped = gym.make(ENV_ID)
    same = gym.make(ENV_ID)
    clipped.reset(seed=4)
    same.reset(seed=4)
    np.testing.assert_array_equal(clipped.step(np.array([2.0, -1.0, 1.0, 0.5, 5.0, -3.0]))[0],
                                  same.step(np.array([1.0, 0.0, 1.0, 0.5, 1.0, 0.0]))[0])


def test_the_reward_is_myosuite_s_pose_reward():
    """PoseEnvV0 at its default weights: -distance + 4 (within 0.35 rad) + 4 (within
    0.525 rad) - |a| / n - 50 (beyond 2 pi)."""
    from wfm_core.envs.elbow import pose_reward

    a = np.full(6, 0.5)
    act = np.linalg.norm(a) / 6
    assert pose_reward(0.1, a) == pytest.approx(-0.1 + 8.0 - act)
    assert pose_reward(0.4, a) == pytest.approx(-0.4 + 4.0 - act)
    assert pose_reward(1.0, a) == pytest.approx(-1.0 - act)
    assert pose_reward(7.0, a) == pytest.approx(-7.0 - act - 50.0)


def test_a_vector_of_environments_steps_them_all():
    envs = gym.make_vec(ENV_ID, num_envs=3, vectorization_mode="sync")
    obs, _ = envs.reset(seed=[0, 1, 2])
    assert obs.shape == (3, 27)
    obs2, rewards, terminated, truncated, _ = envs.step(np.full((3, 6), 0.2))
    assert obs2.shape == (3, 27) and rewards.shape == (3,) and not terminated.any()
    assert len({round(float(o[2]), 9) for o in obs}) == 3  # three targets
    envs.close()


def test_an_unknown_muscle_source_is_refused():
    from wfm_core.envs.elbow import ElbowPoseEnv

    with pytest.raises(ValueError, match="muscles: 'hill' is not one of"):
        ElbowPoseEnv(muscles="hill")


def test_the_env_bench_prints_each_size_for_both_muscles(capsys):
    from bench.bench_env import main

    assert main(["--envs", "1", "2", "--steps", "3", "--rounds", "1", "--json"]) == 0
    out = capsys.readouterr().out
    rows = [line.split() for line in out.splitlines() if line.startswith(("titin", "mujoco"))]
    assert [(r[0], r[1]) for r in rows] == [("titin", "1"), ("mujoco", "1"), ("titin", "2"), ("mujoco", "2")]
    figures = json.loads(out.splitlines()[-1])
    assert set(figures) == {"titin_1", "mujoco_1", "titin_2", "mujoco_2"} and min(figures.values()) > 0.0


def test_a_seeded_leg_episode_is_the_same_episode_and_another_seed_another(leg):
    a, ra, target_a = _episode(leg, 3, steps=10, target="target_m")
    b, rb, target_b = _episode(leg, 3, steps=10, target="target_m")
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(ra, rb)
    np.testing.assert_array_equal(target_a, target_b)
    c, _, target_c = _episode(leg, 4, steps=1, target="target_m")
    assert not np.array_equal(target_c, target_a) and not np.array_equal(a[0], c[0])


def test_the_leg_s_action_is_our_muscles_then_the_body_s_other_actuators(leg):
    env = leg.unwrapped
    n = env.n_muscles
    assert n == 52 and env.action_names[:n] == env.muscle_names
    assert env.action_names[n:] == ("glmax3_r", "glmax3_l", "osl_knee_torque_actuator", "osl_ankle_torque_actuator")
    np.testing.assert_array_equal(leg.action_space.low[n:], [0.0, 0.0, -2.88, -2.88])
    obs, info = leg.reset(seed=0)
    m = env.body.mj_model
    assert obs.shape == (m.nq + m.nv + 6 + 4 * n,)
    pelvis = obs[m.nq + m.nv:m.nq + m.nv + 3]
    np.testing.assert_allclose(obs[m.nq + m.nv + 3:m.nq + m.nv + 6], info["target_m"] - pelvis)
    assert abs(info["target_m"][2] - 0.95) < 0.01  # the standing pelvis, moved only horizontally
    action = np.zeros(n + 4)
    action[-2:] = [9.0, -1.0]  # the knee motor past its range: clipped to it
    leg.step(action)
    np.testing.assert_array_equal(env.body.mj_data.ctrl[[54, 55]], [2.88, -1.0])
    with pytest.raises(ValueError, match="expected 56 activations and controls"):
        leg.step(np.zeros(n))


def test_the_legs_drop_protocol_through_the_env_falls_with_myosuite_s_penalty_and_muscles_that_pull(leg):
    """config/bodies/leg_drop_osl.yaml's co-activation (eight left ankle and knee muscles
    at 0.3, the rest at 0) as the env's action: the unheld body falls, the episode ends
    before its 150 steps with the fall's penalty, and no muscle force is a push."""
    from wfm_core.bodies.protocol import load_body_protocol

    protocol = load_body_protocol(CONFIG / "bodies" / "leg_drop_osl.yaml")
    env = leg.unwrapped
    action = np.r_[protocol.activation.at(0.0, env.muscle_names), np.zeros(4)]
    assert np.count_nonzero(action) == 8
    leg.reset(seed=0)
    n, steps, terminated, truncated = env.n_muscles, 0, False, False
    lowest = np.inf
    while not (terminated or truncated):
        obs, reward, terminated, truncated, info = leg.step(action)
        steps += 1
        lowest = min(lowest, obs[-2 * n:].min())  # total and titin force, every muscle
        assert "instability" not in info
    assert terminated and steps < 150
    assert info["pelvis_distance_m"] > 0.44 and reward < -40.0  # MyoSuite's far penalty, 50
    assert lowest >= -1.0


def test_the_stand_reward_is_myosuite_s_reach_reward():
    """ReachEnvV0 at its default weights with myoLegStandRandom's 0.44 m: (10 - d - 10 s)
    + 4 (within 0.1 m) + 4 (within 0.05 m) - 100 |a| / n - 50 (beyond 0.44 m, after two
    steps), and the episode ends there."""
    from wfm_core.envs.leg import stand_reward

    a = np.full(4, 0.5)
    act = 100.0 * np.linalg.norm(a) / 4
    assert stand_reward(0.01, 0.2, a, True) == (pytest.approx(10.0 - 0.01 - 2.0 + 8.0 - act), False)
    assert stand_reward(0.08, 0.0, a, True) == (pytest.approx(10.0 - 0.08 + 4.0 - act), False)
    assert stand_reward(0.5, 0.0, a, True) == (pytest.approx(10.0 - 0.5 - act - 50.0), True)
    assert stand_reward(0.5, 0.0, a, False) == (pytest.approx(10.0 - 0.5 - act), False)  # the first two steps


def test_the_gymnasium_example_of_docs_bodies_runs():
    """docs/bodies.md's example, in a Python of its own: `gym.make` with the module prefix,
    a seeded reset, a step, a vector of 16."""
    result = run_example(python_block("bodies.md", "## Gymnasium"))
    assert result.returncode == 0, result.stderr[-2000:]
