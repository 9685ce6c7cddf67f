"""Muscles in a body: our models driving a MuJoCo (MyoSuite) musculoskeletal model.

`architecture`: each muscle's peak force, optimal fibre length, tendon slack length and
pennation, read from MuJoCo muscle actuators or OpenSim .osim muscles. `scaling`: a
parameter set scaled to one such muscle. `mujoco_body`: the coupling, our force applied
as the actuator's force at every MuJoCo step. `protocol`: what a run of a body does
(activations, loads, starting posture), as data. `run`: a body run, recorded.
Importing this package needs MuJoCo only when a body is built.
"""

import os

# MuJoCo picks its OpenGL backend when it is first imported; with no display, GLFW (its
# default) cannot start, so the offscreen renderer (wfm body --frames) uses EGL unless the
# user named a backend.
if "DISPLAY" not in os.environ:
    os.environ.setdefault("MUJOCO_GL", "egl")
