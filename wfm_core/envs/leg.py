"""The standing task with titin muscles: MyoSuite's myoLegStandRandom task (keep the
pelvis at a target near where it stands) on MyoSuite's legs with the Open Source Leg
prosthesis on the right (`osl`: 54 muscles and two prosthesis motors), where our
muscle model drives the 52 muscles whose MuJoCo parameters map to it.

Action (`action_names`), 56 numbers: our 52 muscles' activations [1], then the body's
other four actuators in its order: the two gluteus maximus 3, left to MuJoCo (their
MuJoCo normalisation has a tendon of negative slack length, docs/bodies.md), excitation
[1]; the prosthesis' knee and ankle motors, control in their range [-2.88, 2.88] (the
MJCF's gear makes it N m). Each is clipped to its range (a NaN is an error).
Observation (float64): qpos (30: the root's position [m] and quaternion, then the
joints [rad or m]), qvel (29: [m/s], [rad/s]), the pelvis' position [m], target minus
pelvis [m], then per muscle of ours its musculotendon length [m], lengthening velocity
[m/s], total force [N] and titin force [N] (0 with MuJoCo's muscles): 273 numbers.
Reward: MyoSuite ReachEnvV0's dense reward with myoLegStandRandom's settings, at its
default weights: 1 x (10 - distance - 10 |qvel dt|) + 4 x bonus (1 within 0.1 m, 1
more within 0.05 m) - 1 x 100 |a| / n (n our muscles) - 50 x (distance beyond 0.44 m
after the first two steps, which also terminates: a fall), distance the pelvis' from
its target [m], dt the env step. Each step is FRAME_SKIP MuJoCo steps (1 ms each):
10 ms, as MyoSuite's; an episode is EPISODE_STEPS steps (1.5 s), as myoLegStandRandom.

A reset starts from the `stand` keyframe (the body's first, as MyoSuite's), each
one-dof joint moved by a uniform draw within JOINT_RANDOM_RAD and kept in its range
(myoLegStandRandom's joint randomisation, applied here to the joints only, not to the
root's free joint), and the target is the standing pelvis moved within
TARGET_RANGE_M horizontally, all from the env's generator (`reset(seed=...)`
reproduces an episode exactly); the muscles start at equilibrium, at rest. Without a
ground in its MJCF the body stands on MyoSuite's scene floor (wfm_core.bodies).
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np

from wfm_core.envs.body_env import MuscleBodyEnv
from wfm_core.resources import DEFAULT_MODEL, DEFAULT_PARAMETER_SET

BODY, KEYFRAME, PELVIS_SITE = "osl", "stand", "pelvis"
FRAME_SKIP = 10
EPISODE_STEPS = 150
# myoLegStandRandom's settings and ReachEnvV0's defaults.
JOINT_RANDOM_RAD = 0.2
TARGET_RANGE_M = ((-0.05, -0.05, 0.0), (0.05, 0.05, 0.0))
NEAR_M = 0.05
FAR_M = 0.44
REWARD_WEIGHTS = {"reach": 1.0, "bonus": 4.0, "act_reg": 1.0, "penalty": 50.0}


class LegStandEnv(MuscleBodyEnv):
    """Keep the pelvis at its target while standing (module docstring). `muscles`:
    "titin" (the model `model` with parameter set `params`) or "mujoco" (MuJoCo's own
    muscles on the same actuators, the comparison)."""

    frame_skip = FRAME_SKIP
    instability_penalty = REWARD_WEIGHTS["penalty"]

    def __init__(self, muscles: str = "titin", model: str = DEFAULT_MODEL, params: str = DEFAULT_PARAMETER_SET):
        import mujoco

        super().__init__(BODY, muscles, model, params, other_actuators=True)
        m = self.body.mj_model
        self._pelvis = mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_SITE, PELVIS_SITE)
        self._joints = [self.body.joint_address(name)[0] for name in self.body.joint_names()]
        self._ranges = np.array([m.jnt_range[m.joint(name).id] for name in self.body.joint_names()])
        self._limited = np.array([bool(m.jnt_limited[m.joint(name).id]) for name in self.body.joint_names()])
        self.body.reset(keyframe=KEYFRAME)
        self._standing_pelvis = self.pelvis()
        self.target = self._standing_pelvis.copy()
        size = m.nq + m.nv + 6 + 4 * self.n_muscles
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(size,), dtype=np.float64)

    # ---- gymnasium ------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        low, high = np.array(TARGET_RANGE_M)
        self.target = self._standing_pelvis + self.np_random.uniform(low, high)
        start = self.body.mj_model.key(KEYFRAME).qpos[self._joints]
        start = start + self.np_random.uniform(-JOINT_RANDOM_RAD, JOINT_RANDOM_RAD, size=start.shape)
        start = np.where(self._limited, np.clip(start, self._ranges[:, 0], self._ranges[:, 1]), start)
        self.body.reset(dict(zip(self.body.joint_names(), start.tolist())), keyframe=KEYFRAME)
        self.body.mj_data.ctrl[:] = 0.0
        self._reset_muscles()
        return self._observation(), {"target_m": self.target.copy()}

    def _score(self, activation: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        distance = float(np.linalg.norm(self.target - self.pelvis()))
        speed = float(np.linalg.norm(self.body.mj_data.qvel * self.control_dt))
        started = float(self.body.mj_data.time) > 2.0 * self.control_dt
        reward, done = stand_reward(distance, speed, activation, started)
        return reward, done, {"pelvis_distance_m": distance, "solved": distance < NEAR_M}

    def pelvis(self) -> np.ndarray:
        """The pelvis site's position [m] in the world."""
        return self.body.mj_data.site_xpos[self._pelvis].copy()

    def _observation(self) -> np.ndarray:
        d = self.body.mj_data
        pelvis = self.pelvis()
        return np.concatenate((d.qpos, d.qvel, pelvis, self.target - pelvis, self._muscle_observation()))


def stand_reward(distance: float, speed: float, activation: np.ndarray, started: bool) -> tuple[float, bool]:
    """MyoSuite ReachEnvV0's dense reward, with myoLegStandRandom's threshold, at its
    default weights (module docstring), and whether the episode ends: the pelvis
    `distance` [m] from its target, `speed` the norm of qvel times the env step, and
    whether the first two steps are past (before them nothing is far)."""
    far = distance > FAR_M and started
    terms = {"reach": 10.0 - distance - 10.0 * speed,
             "bonus": float(distance < 2.0 * NEAR_M) + float(distance < NEAR_M),
             "act_reg": -100.0 * float(np.linalg.norm(activation)) / activation.size,
             "penalty": -float(far)}
    return float(sum(REWARD_WEIGHTS[k] * v for k, v in terms.items())), far
