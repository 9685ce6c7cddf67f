"""Gymnasium environments whose muscles are this project's (titin's force enhancement
in a learning loop), on MyoSuite's bodies.

    import gymnasium as gym
    env = gym.make("wfm_core.envs:wfm/ElbowPose-v0")      # importing registers them
    envs = gym.make_vec("wfm_core.envs:wfm/ElbowPose-v0", num_envs=16, vectorization_mode="sync")

`wfm/ElbowPose-v0`: MyoSuite's one-dof elbow, its six actuators driven by the product's
default muscle; `wfm/LegStand-v0`: MyoSuite's legs with a prosthesis (`osl`) standing,
52 of their muscles ours. `wfm/ElbowPoseMuJoCo-v0` and `wfm/LegStandMuJoCo-v0`: the same
tasks with MuJoCo's own muscles, for comparison (docs/bodies.md, "Gymnasium").
Gymnasium 1.x has no plugin entry point any more; the "module:id" form imports this
module, which registers the ids.
"""

from __future__ import annotations

import gymnasium as gym

from wfm_core.envs import elbow, leg
from wfm_core.envs.elbow import ElbowPoseEnv
from wfm_core.envs.leg import LegStandEnv

__all__ = ["ElbowPoseEnv", "LegStandEnv", "register_envs"]

# id: (entry point, keyword arguments, episode length in steps)
ENVS = {
    "wfm/ElbowPose-v0": ("wfm_core.envs.elbow:ElbowPoseEnv", {}, elbow.EPISODE_STEPS),
    "wfm/ElbowPoseMuJoCo-v0": ("wfm_core.envs.elbow:ElbowPoseEnv", {"muscles": "mujoco"}, elbow.EPISODE_STEPS),
    "wfm/LegStand-v0": ("wfm_core.envs.leg:LegStandEnv", {}, leg.EPISODE_STEPS),
    "wfm/LegStandMuJoCo-v0": ("wfm_core.envs.leg:LegStandEnv", {"muscles": "mujoco"}, leg.EPISODE_STEPS),
}


def register_envs() -> None:
    """Register the `wfm/...` ids (once; a second call changes nothing)."""
    for env_id, (entry_point, kwargs, steps) in ENVS.items():
        if env_id not in gym.registry:
            gym.register(id=env_id, entry_point=entry_point, kwargs=kwargs, max_episode_steps=steps)


register_envs()
