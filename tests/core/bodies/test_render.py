"""The frame strip of a body run (wfm body --frames): MuJoCo's offscreen renderer."""

import numpy as np
import pytest

from tests.helpers import CONFIG
from wfm_core.bodies.mujoco_body import MuJoCoBody
from wfm_core.bodies.protocol import load_body_protocol
from wfm_core.bodies.render import FRAME_PIXELS, RenderError, render_frames, render_strip
from wfm_core.bodies.run import run_body
from wfm_core.parameters import load_parameter_set

ECCENTRIC = CONFIG / "bodies" / "elbow_eccentric.yaml"


def test_frames_show_the_posture_of_the_step_they_name(tmp_path):
    """A frame at a time is the body at that step: two times with the elbow at the same
    angle render the same image, a time after the elbow has moved renders another."""
    from dataclasses import replace

    protocol = replace(load_body_protocol(ECCENTRIC), duration=1.0)
    body = MuJoCoBody(protocol.model, "wfm-exp", load_parameter_set(CONFIG / "parameter_sets" / "fitted" /
                                                                   "wfm-exp_parallel.yaml"),
                      muscle_names=protocol.driven_muscles)
    run = run_body(body, protocol)
    try:
        frames = render_frames(body, run, [0.0, 0.0, 1.0])
    except RenderError as exc:
        pytest.skip(f"no offscreen OpenGL on this machine: {exc}")
    (i0, a), (_, b), (i1, c) = frames
    assert a.shape == (FRAME_PIXELS, FRAME_PIXELS, 3) and a.std() > 10  # a picture, not a blank
    assert np.array_equal(a, b)
    assert abs(np.degrees(run.joints[i1, 0] - run.joints[i0, 0])) > 5  # the elbow moved...
    assert np.mean(np.any(a != c, axis=2)) > 0.01  # ...and so did the pixels of the arm
    render_strip(body, run, tmp_path / "strip.png")
    assert (tmp_path / "strip.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
