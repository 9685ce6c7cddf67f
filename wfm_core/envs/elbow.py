"""The elbow pose task with titin muscles: MyoSuite's myoElbowPose task on its one-dof
elbow (six muscles), where our muscle model makes the forces.

Action: the six muscles' activations [1], clipped to [0, 1] (a NaN is an error), in
the body's actuator order (`muscle_names`: the extensors TRIlong, TRIlat, TRImed, then
the flexors BIClong, BICshort, BRA).
Observation (float64, units per entry): elbow angle [rad], angular velocity [rad/s],
target minus angle [rad], then per muscle its musculotendon length [m], lengthening
velocity [m/s], total force [N] and titin force [N] (0 with MuJoCo's muscles).
Reward: MyoSuite's PoseEnvV0 dense reward with its default weights: -1 x pose distance
+ 4 x bonus (1 within 0.35 rad, 1 more within 0.525 rad) - 1 x activation magnitude
(the norm of the activations over their count) - 50 x (distance beyond 2 pi rad, which
also terminates). Each step is FRAME_SKIP MuJoCo steps (2 ms each): 20 ms, as
MyoSuite's elbow tasks; an episode is EPISODE_STEPS steps (2 s). A reset draws the
target and the starting angle uniformly over the joint's range from the env's
generator (`reset(seed=...)` reproduces an episode exactly); the muscles start at
equilibrium, at rest. What every env here shares (instability, the muscles' part of
the observation): wfm_core.envs.body_env.
"""

from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np

from wfm_core.envs.body_env import MuscleBodyEnv
from wfm_core.resources import DEFAULT_MODEL, DEFAULT_PARAMETER_SET

BODY, JOINT = "myoelbow", "r_elbow_flex"
FRAME_SKIP = 10
EPISODE_STEPS = 100
# MyoSuite PoseEnvV0's defaults.
POSE_THRESHOLD_RAD = 0.35
FAR_RAD = 2.0 * math.pi
REWARD_WEIGHTS = {"pose": 1.0, "bonus": 4.0, "act_reg": 1.0, "penalty": 50.0}


class ElbowPoseEnv(MuscleBodyEnv):
    """Reach and hold a target elbow angle (module docstring). `muscles`: "titin" (the
    model `model` with parameter set `params`, a path or one relative to config/) or
    "mujoco" (MuJoCo's own muscle, the comparison)."""

    frame_skip = FRAME_SKIP
    instability_penalty = REWARD_WEIGHTS["penalty"]

    def __init__(self, muscles: str = "titin", model: str = DEFAULT_MODEL, params: str = DEFAULT_PARAMETER_SET):
        super().__init__(BODY, muscles, model, params, other_actuators=False)
        n = self.n_muscles
        self._qpos, self._qvel = self.body.joint_address(JOINT)
        joint = self.body.mj_model.joint(JOINT)
        self.joint_range = (float(joint.range[0]), float(joint.range[1]))
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(3 + 4 * n,), dtype=np.float64)
        self.target = float(np.mean(self.joint_range))

    # ---- gymnasium ------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        low, high = self.joint_range
        self.target = float(self.np_random.uniform(low, high))
        start = float(self.np_random.uniform(low, high))
        self.body.reset({JOINT: start})
        self._reset_muscles()
        return self._observation(), {"target_rad": self.target}

    def _score(self, activation: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        distance = abs(self.target - self._angle())
        return (pose_reward(distance, activation), bool(distance > FAR_RAD),
                {"pose_distance_rad": distance, "solved": distance < POSE_THRESHOLD_RAD})

    # ---- parts -----------------------------------------------------------------------------
    def _angle(self) -> float:
        return float(self.body.mj_data.qpos[self._qpos])

    def _observation(self) -> np.ndarray:
        d = self.body.mj_data
        angle = self._angle()
        return np.concatenate(([angle, float(d.qvel[self._qvel]), self.target - angle], self._muscle_observation()))


def pose_reward(distance: float, activation: np.ndarray) -> float:
    """MyoSuite PoseEnvV0's dense reward at pose distance `distance` [rad] with these
    activations, at its default weights (module docstring)."""
    terms = {"pose": -distance,
             "bonus": float(distance < POSE_THRESHOLD_RAD) + float(distance < 1.5 * POSE_THRESHOLD_RAD),
             "act_reg": -float(np.linalg.norm(activation)) / activation.size,
             "penalty": -float(distance > FAR_RAD)}
    return float(sum(REWARD_WEIGHTS[k] * v for k, v in terms.items()))
