"""A strip of rendered frames of a body run: the posture at a few times, side by side.

MuJoCo's offscreen renderer needs an OpenGL context without a display: EGL (Mesa's
libEGL, which Debian's libegl1 provides) is chosen when there is no display and
MUJOCO_GL names no other backend (wfm_core.bodies, before MuJoCo is imported). OSMesa
(MUJOCO_GL=osmesa) needs Debian's libosmesa6, which this machine does not have.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from wfm_core.bodies.mujoco_body import MuJoCoBody
from wfm_core.bodies.run import BodyRun

FRAME_PIXELS = 320  # each frame's width and height
# MuJoCo's free camera: azimuth about the vertical, elevation negative from above. At
# azimuth 0 it sees MyoSuite's bodies from their right (the myoelbow arm in profile).
AZIMUTH_DEG, ELEVATION_DEG = 0.0, -15.0
DISTANCE_OF_EXTENT = 0.5  # camera distance as a fraction of the model's extent
# A free-standing body is framed by its own size, not the model's extent (which its
# ground, a 7 m plane or heightfield, sets): the camera stands this many times the body's largest
# dimension away, so that the body fills most of the frame at MuJoCo's 45 deg field of view.
DISTANCE_OF_BODY_SIZE = 1.4


class RenderError(RuntimeError):
    """The offscreen renderer could not start (no OpenGL context without a display)."""


def frame_times(run: BodyRun, count: int = 6) -> list[float]:
    """`count` times spread over the run, both ends included [s]."""
    if run.time.size == 0:
        raise ValueError("the run has no steps to render")
    return [float(t) for t in np.linspace(run.time[0], run.time[-1], count)]


def render_frames(body: MuJoCoBody, run: BodyRun, times: Sequence[float]) -> list[tuple[int, np.ndarray]]:
    """The body at the run's step nearest each of `times`, seen from its right and centred
    on the run's first joint, or a free-standing body where it stands, framed by its own
    size: (step index, RGB image of FRAME_PIXELS squared) each."""
    import mujoco

    from wfm_core.bodies.run import free_root_address

    model, data = body.mj_model, mujoco.MjData(body.mj_model)
    qpos_of = [body.joint_address(j)[0] for j in run.joint_names]
    root = free_root_address(body) if run.root_pose is not None else None
    solid = ((model.geom_type != mujoco.mjtGeom.mjGEOM_PLANE)  # what the body is made of: not its ground
             & (model.geom_type != mujoco.mjtGeom.mjGEOM_HFIELD))
    try:
        renderer = mujoco.Renderer(model, FRAME_PIXELS, FRAME_PIXELS)
    except Exception as exc:  # the backends' error types differ (EGL, OSMesa, GLFW)
        raise RenderError(f"MuJoCo's offscreen renderer did not start with MUJOCO_GL="
                          f"{os.environ.get('MUJOCO_GL', 'glfw')}: {exc} (MuJoCo reads MUJOCO_GL when it is first "
                          f"imported: set it before then, or import wfm_core.bodies first)") from None
    camera = mujoco.MjvCamera()
    mujoco.mjv_defaultFreeCamera(model, camera)
    camera.azimuth, camera.elevation = AZIMUTH_DEG, ELEVATION_DEG
    camera.distance = DISTANCE_OF_EXTENT * float(model.stat.extent)
    frames = []
    try:
        for t in times:
            i = int(np.argmin(np.abs(run.time - t)))
            data.qpos[:] = model.qpos0
            data.qpos[qpos_of] = run.joints[i]
            if root is not None and run.root_pose is not None:
                data.qpos[root:root + 7] = run.root_pose[i]
            mujoco.mj_forward(model, data)
            if root is not None:
                low = (data.geom_xpos[solid] - model.geom_rbound[solid, None]).min(axis=0)
                high = (data.geom_xpos[solid] + model.geom_rbound[solid, None]).max(axis=0)
                camera.lookat[:] = (low + high) / 2.0
                camera.distance = DISTANCE_OF_BODY_SIZE * float(np.max(high - low))
            elif run.joint_names:
                joint = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, run.joint_names[0])
                camera.lookat[:] = data.xanchor[joint]
            renderer.update_scene(data, camera=camera)
            frames.append((i, renderer.render().copy()))
    finally:
        renderer.close()
    return frames


def render_strip(body: MuJoCoBody, run: BodyRun, path: str | Path, times: Sequence[float] | None = None) -> None:
    """A PNG of `render_frames` at `times` (default: six over the run) side by side, each
    labelled with its time and joint positions."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    frames = render_frames(body, run, list(times) if times is not None else frame_times(run))
    fig, axes = plt.subplots(1, len(frames), figsize=(2.2 * len(frames), 2.6), squeeze=False)
    for ax, (i, image) in zip(axes[0], frames):
        ax.imshow(image)
        ax.set_axis_off()
        shown = ", ".join(f"{math.degrees(run.joints[i, k]):.1f} deg" if unit == "rad" else f"{run.joints[i, k]:.3f} m"
                          for k, unit in enumerate(run.joint_units[:2]))
        ax.set_title(f"{run.time[i]:.2f} s\n{shown}", fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=100, format="png")
    plt.close(fig)
