"""What every environment here shares: a MyoSuite body whose muscles are ours (or
MuJoCo's own, the comparison), stepped FRAME_SKIP MuJoCo steps per env step, and the
muscles' part of the observation, and `step`. A task (elbow.py, leg.py) adds its reset,
its reward (`_score`), its penalty for an unstable body and the rest of its observation.

An action is one number per actuator the task drives, `action_names` in order: first
the muscles ours drive (`muscle_names`: activation [1], clipped to [0, 1]), then any
other actuator of the body (a muscle left to MuJoCo: its excitation, clipped to [0, 1];
a motor: its control, clipped to its range). A NaN, an infinity or a wrong length is
an error. A body MuJoCo finds unstable ends the episode (terminated,
`info["instability"]` says why); the muscles never push (the physics' invariant).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import gymnasium as gym
import numpy as np

from wfm_core.bodies.mujoco_body import BodyInstability, MuJoCoBody
from wfm_core.parameters import ParameterSet, load_parameter_set
from wfm_core.resources import CONFIG_DIR

MUSCLE_SOURCES = ("titin", "mujoco")


class MuscleBodyEnv(gym.Env):
    """A body, its muscles ("titin": the model `model` with parameter set `params`, a
    path or one relative to config/; "mujoco": MuJoCo's own muscles) and its action
    space (module docstring). `other_actuators`: whether the action also drives the
    body's actuators that are not our muscles (otherwise their control stays 0)."""

    metadata: dict[str, Any] = {"render_modes": []}
    frame_skip: int = 10

    def __init__(self, body: str, muscles: str, model: str, params: str, *, other_actuators: bool):
        if muscles not in MUSCLE_SOURCES:
            raise ValueError(f"muscles: {muscles!r} is not one of {MUSCLE_SOURCES}")
        if muscles == "mujoco":  # MuJoCo's muscles on the same actuators ours would drive
            self.body = MuJoCoBody(body, None, None, native=True, named="body")
        else:
            self.body = MuJoCoBody(body, model, _parameter_set(params), passive="body", named="body")
        self.muscles = muscles
        self.muscle_names = self.body.muscle_names
        n = self.n_muscles = len(self.muscle_names)
        m = self.body.mj_model
        driven = set(int(i) for i in self.body.actuators)
        self._others = np.array([i for i in range(m.nu) if other_actuators and i not in driven], dtype=int)
        others_low = np.array([m.actuator_ctrlrange[i][0] if m.actuator_ctrllimited[i] else -1.0 for i in self._others])
        others_high = np.array([m.actuator_ctrlrange[i][1] if m.actuator_ctrllimited[i] else 1.0 for i in self._others])
        self.action_names = self.muscle_names + tuple(m.actuator(int(i)).name for i in self._others)
        self._low = np.r_[np.zeros(n), others_low]
        self._high = np.r_[np.ones(n), others_high]
        self.action_space = gym.spaces.Box(self._low, self._high, dtype=np.float64)
        self._forces = np.zeros(n)
        self._titin = np.zeros(n)

    instability_penalty: float  # what an unstable body costs, as the task's fall does

    def step(self, action: np.ndarray) -> tuple[np.ndarray, float, bool, bool, dict]:
        """FRAME_SKIP body steps under `action`; the task scores them (`_score`). An
        unstable body ends the episode at `-instability_penalty`."""
        a, unstable = self._advance(action)
        if unstable is not None:
            return self._observation(), -self.instability_penalty, True, False, {"instability": unstable}
        reward, terminated, info = self._score(a)
        return self._observation(), reward, terminated, False, info

    # ---- what a task defines ------------------------------------------------------------
    def _score(self, activation: np.ndarray) -> tuple[float, bool, dict[str, Any]]:
        """The step's reward, whether the episode ends, and its info, from the body as
        it now is and the muscles' activations."""
        raise NotImplementedError

    def _observation(self) -> np.ndarray:
        raise NotImplementedError

    # ---- what a task calls --------------------------------------------------------------
    def _checked_action(self, action: np.ndarray) -> np.ndarray:
        a = np.asarray(action, dtype=np.float64)
        if a.shape != self._low.shape:
            first = ", ".join(self.action_names[:3]) + (", ..." if self._low.size > 3 else "")
            raise ValueError(f"action: expected {self._low.size} activations and controls ({first}), "
                             f"got shape {a.shape}")
        if not np.all(np.isfinite(a)):
            raise ValueError("action: every activation and control must be a finite number")
        return np.clip(a, self._low, self._high)

    def _advance(self, action: np.ndarray) -> tuple[np.ndarray, str | None]:
        """FRAME_SKIP body steps under a checked action; its muscles' activations, and why
        the body went unstable (None: it did not)."""
        a = self._checked_action(action)
        activation = np.ascontiguousarray(a[:self.n_muscles])
        if self._others.size:
            self.body.mj_data.ctrl[self._others] = a[self.n_muscles:]
        try:
            for _ in range(self.frame_skip):
                out = self.body.step(activation)
        except BodyInstability as exc:
            return activation, str(exc)
        self._forces = out["total_force"]
        self._titin = out.get("titin_force", np.zeros_like(self._forces))
        return activation, None

    def _reset_muscles(self) -> None:
        """The muscles' total and titin force [N] as reset (passive, at rest)."""
        body = self.body
        if body.muscle_model is None:  # MuJoCo's muscles: its own force after the reset's mj_forward
            self._forces = -body.mj_data.actuator_force[body.actuators].copy()
            self._titin = np.zeros(self.n_muscles)
            return
        out = body.muscle_model.outputs(body.state, body.lengths())
        self._forces, self._titin = out["total_force"].copy(), out["titin_force"].copy()

    def _muscle_observation(self) -> np.ndarray:
        """Each muscle's musculotendon length [m], lengthening velocity [m/s], total force
        [N] and titin force [N] (0 with MuJoCo's muscles), in `muscle_names` order."""
        return np.concatenate((self.body.lengths(), self.body.velocities(), self._forces, self._titin))

    @property
    def control_dt(self) -> float:
        """One env step [s]."""
        return self.frame_skip * self.body.dt


def _parameter_set(params: str) -> ParameterSet:
    """A parameter set by path, or by a path relative to config/ (as the nodes take it)."""
    path = Path(params)
    if not path.exists() and (CONFIG_DIR / path).exists():
        path = CONFIG_DIR / path
    return load_parameter_set(path)
