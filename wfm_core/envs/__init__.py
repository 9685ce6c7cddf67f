"""Gymnasium environments whose muscles are this project's (titin's force enhancement
in a learning loop), on MyoSuite's bodies.

    import gymnasium as gym
    env = gym.make("wfm_core.envs:wfm/ElbowPose-v0")      # importing registers them
    envs = gym.make_vec("wfm_core.envs:wfm/ElbowPose-v0", num_envs=16, vectorization_mode="sync")

`wfm/ElbowPose-v0`: MyoSuite's one-dof elbow, its six actuators driven by the product's
default muscle; `wfm/ElbowPoseMuJoCo-v0`: the same task with MuJoCo's own muscles, for
comparison (docs/bodies.md, "Gymnasium"). Gymnasium 1.x has no plugin entry point any
more; the "module:id" form imports this module, which registers the ids.
"""

from __future__ import annotations

import gymnasium as gym

from wfm_core.envs.elbow import EPISODE_STEPS, ElbowPoseEnv

__all__ = ["ElbowPoseEnv", "register_envs"]


def register_envs() -> None:
    """Register the `wfm/...` ids (once; a second call changes nothing)."""
    for env_id, kwargs in (("wfm/ElbowPose-v0", {}), ("wfm/ElbowPoseMuJoCo-v0", {"muscles": "mujoco"})):
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point="wfm_core.envs.elbow:ElbowPoseEnv", kwargs=kwargs,
                         max_episode_steps=EPISODE_STEPS)


register_envs()
