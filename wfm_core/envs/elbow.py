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
equilibrium, at rest.

A body MuJoCo finds unstable ends the episode (terminated, `info["instability"]` says
why), as it would end a real trial; the muscles never push (the physics' invariant).
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from wfm_core.bodies.mujoco_body import BodyInstability, MuJoCoBody
from wfm_core.parameters import load_parameter_set
from wfm_core.resources import CONFIG_DIR, DEFAULT_MODEL, DEFAULT_PARAMETER_SET

BODY, JOINT = "myoelbow", "r_elbow_flex"
FRAME_SKIP = 10
EPISODE_STEPS = 100
# MyoSuite PoseEnvV0's defaults.
POSE_THRESHOLD_RAD = 0.35
FAR_RAD = 2.0 * math.pi
REWARD_WEIGHTS = {"pose": 1.0, "bonus": 4.0, "act_reg": 1.0, "penalty": 50.0}
MUSCLE_SOURCES = ("titin", "mujoco")


class ElbowPoseEnv(gym.Env):
    """Reach and hold a target elbow angle (module docstring). `muscles`: "titin" (the
    model `model` with parameter set `params`, a path or one relative to config/) or
    "mujoco" (MuJoCo's own muscle, the comparison)."""

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(self, muscles: str = "titin", model: str = DEFAULT_MODEL, params: str = DEFAULT_PARAMETER_SET):
        if muscles not in MUSCLE_SOURCES:
            raise ValueError(f"muscles: {muscles!r} is not one of {MUSCLE_SOURCES}")
        native = muscles == "mujoco"
        pset = None if native else _parameter_set(params)
        self.body = MuJoCoBody(BODY, None if native else model, pset, native=native, passive="body", named="body")
        self.muscles = muscles
        self.muscle_names = self.body.muscle_names
        n = self.n_muscles = len(self.muscle_names)
        self._qpos, self._qvel = self.body.joint_address(JOINT)
        joint = self.body.mj_model.joint(JOINT)
        self.joint_range = (float(joint.range[0]), float(joint.range[1]))
        self.action_space = gym.spaces.Box(0.0, 1.0, shape=(n,), dtype=np.float64)
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(3 + 4 * n,), dtype=np.float64)
        self.target = float(np.mean(self.joint_range))
        self._forces = np.zeros(n)
        self._titin = np.zeros(n)

    # ---- gymnasium ------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[np.ndarray, dict]:
        super().reset(seed=seed)
        low, high = self.joint_range
        self.target = float(self.np_random.uniform(low, high))
        start = float(self.np_random.uniform(low, high))
        self.body.reset({JOINT: start})
        self._forces, self._titin = self._forces_at_rest()
        return self._observation(), {"target_rad": self.target}

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        a = np.asarray(action, dtype=np.float64)
        if a.shape != (self.n_muscles,):
            raise ValueError(f"action: expected {self.n_muscles} activations, got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("action: every activation must be a finite number")
        a = np.clip(a, 0.0, 1.0)
        info: dict[str, Any] = {}
        try:
            for _ in range(FRAME_SKIP):
                out = self.body.step(a)
        except BodyInstability as exc:
            info["instability"] = str(exc)
            return self._observation(), -REWARD_WEIGHTS["penalty"], True, False, info
        self._forces = out["total_force"]
        self._titin = out.get("titin_force", np.zeros_like(self._forces))
        distance = abs(self.target - self._angle())
        reward = pose_reward(distance, a)
        info["pose_distance_rad"] = distance
        info["solved"] = distance < POSE_THRESHOLD_RAD
        return self._observation(), reward, bool(distance > FAR_RAD), False, info

    # ---- parts -----------------------------------------------------------------------------
    def _forces_at_rest(self) -> tuple[np.ndarray, np.ndarray]:
        """Total and titin force [N] of the muscles as reset (passive, at rest)."""
        body = self.body
        if body.muscle_model is None:  # MuJoCo's muscles: its own force after the reset's mj_forward
            return -body.mj_data.actuator_force[body.actuators].copy(), np.zeros(self.n_muscles)
        out = body.muscle_model.outputs(body.state, body.lengths())
        return out["total_force"].copy(), out["titin_force"].copy()

    def _angle(self) -> float:
        return float(self.body.mj_data.qpos[self._qpos])

    def _observation(self) -> np.ndarray:
        d = self.body.mj_data
        angle = self._angle()
        return np.concatenate(([angle, float(d.qvel[self._qvel]), self.target - angle], self.body.lengths(),
                               self.body.velocities(), self._forces, self._titin))


def _parameter_set(params: str):
    """A parameter set by path, or by a path relative to config/ (as the nodes take it)."""
    path = Path(params)
    if not path.exists() and (CONFIG_DIR / path).exists():
        path = CONFIG_DIR / path
    return load_parameter_set(path)


def pose_reward(distance: float, activation: np.ndarray) -> float:
    """MyoSuite PoseEnvV0's dense reward at pose distance `distance` [rad] with these
    activations, at its default weights (module docstring)."""
    terms = {"pose": -distance,
             "bonus": float(distance < POSE_THRESHOLD_RAD) + float(distance < 1.5 * POSE_THRESHOLD_RAD),
             "act_reg": -float(np.linalg.norm(activation)) / activation.size,
             "penalty": -float(distance > FAR_RAD)}
    return float(sum(REWARD_WEIGHTS[k] * v for k, v in terms.items()))
