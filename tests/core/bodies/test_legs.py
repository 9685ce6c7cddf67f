"""A body that stands free: MyoSuite's legs (osl) get the floor their MJCF lacks, start
from a keyframe, and a run says when they fell; our muscles pull throughout."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("mujoco")

import mujoco  # noqa: E402

from tests.helpers import CONFIG  # noqa: E402
from wfm_core.bodies.mujoco_body import FLOOR_NAME, MuJoCoBody, load_body_model  # noqa: E402
from wfm_core.bodies.protocol import load_body_protocol  # noqa: E402
from wfm_core.bodies.run import FALLEN_HEIGHT_SHARE, run_body, write_body_csv  # noqa: E402
from wfm_core.parameters import load_parameter_set  # noqa: E402
from wfm_core.resources import DEFAULT_MODEL, DEFAULT_PARAMETER_SET  # noqa: E402

DROP = CONFIG / "bodies" / "leg_drop_osl.yaml"
ON_A_HEIGHTFIELD = """<mujoco>
  <asset><hfield name="ground" nrow="2" ncol="2" size="2 2 {top} 0.1"/></asset>
  <worldbody>
    <geom name="terrain" type="hfield" hfield="ground" pos="0 0 {z}"/>
    <body name="box" pos="0 0 0.15"><freejoint/><geom type="box" size="0.1 0.1 0.1" mass="1"/></body>
  </worldbody>
</mujoco>
"""
STANDING_BOX = """<mujoco>
  <worldbody>
    <geom name="ground" type="plane" size="2 2 0.1"/>
    <body name="box" pos="0 0 0.5"><freejoint/><geom type="box" size="0.1 0.1 0.1" mass="1"/></body>
  </worldbody>
</mujoco>
"""


def _floors(model) -> list[str]:
    return [mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) for i in range(model.ngeom)
            if model.geom_type[i] == mujoco.mjtGeom.mjGEOM_PLANE]


def test_a_free_standing_body_without_a_floor_gets_one_and_no_other_body_does(tmp_path):
    _, legs = load_body_model("osl")
    assert _floors(legs) == [FLOOR_NAME]  # the legs' MJCF has no plane; MyoSuite's scene adds one
    _, elbow = load_body_model("myoelbow")
    assert _floors(elbow) == []  # fixed to the world: nothing to stand on
    box = tmp_path / "box.xml"
    box.write_text(STANDING_BOX)
    _, own = load_body_model(str(box))
    assert _floors(own) == ["ground"]  # a body with its own floor keeps it alone
    # A heightfield counts as ground where it reaches the body's feet (an empty one's
    # surface is its position plus 0: MuJoCo's heights start at 0), not 1 m below them.
    for z, floors in ((0.0, []), (-1.0, [FLOOR_NAME])):
        field = tmp_path / f"field{z}.xml"
        field.write_text(ON_A_HEIGHTFIELD.format(top=1.0, z=z))
        _, model = load_body_model(str(field))
        assert _floors(model) == floors, z


def test_the_legs_let_go_from_stand_fall_and_say_when_and_our_muscles_only_pull(tmp_path):
    protocol = load_body_protocol(DROP)
    body = MuJoCoBody(protocol.model, DEFAULT_MODEL, load_parameter_set(CONFIG / DEFAULT_PARAMETER_SET),
                      muscle_names=protocol.driven_muscles, passive="body", named="osl")
    run = run_body(body, protocol)
    assert run.root_height is not None and run.root_height[0] == pytest.approx(0.95, abs=0.01)  # the keyframe
    fell = run.fell_at
    assert fell is not None and 0.2 < fell < protocol.duration
    assert run.root_height[run.time.searchsorted(fell)] < FALLEN_HEIGHT_SHARE * run.root_height[0]
    assert run.root_height.min() > 0.0  # on the floor, not through it
    for force in ("total_force", "ce_force", "titin_force"):
        assert np.nanmin(run.forces[force]) >= -1.0, force
    out = tmp_path / "drop.csv"
    write_body_csv(run, out, {"protocol": str(DROP)})
    text = out.read_text()
    assert f"# wfm.body.fell_at_s: {fell:.6g}" in text and ",root_height_m," in text.splitlines()[len(
        [line for line in text.splitlines() if line.startswith("#")])]


def test_a_free_standing_body_is_rendered_where_it_stands_and_framed_by_its_size(tmp_path):
    """The frame strip follows the root (the fallen body is drawn lying, not standing at
    the origin) and frames the body, not its 7 m ground: it covers a good part of the
    frame (the elbow's framing by the model's extent showed the legs a few pixels tall)."""
    from wfm_core.bodies.render import RenderError, render_frames

    protocol = load_body_protocol(DROP)
    body = MuJoCoBody(protocol.model, DEFAULT_MODEL, load_parameter_set(CONFIG / DEFAULT_PARAMETER_SET),
                      muscle_names=protocol.driven_muscles, passive="body", named="osl")
    run = run_body(body, protocol)
    assert run.root_pose is not None and run.root_pose.shape == (run.time.size, 7)
    try:
        (_, standing), (_, fallen) = render_frames(body, run, [0.0, protocol.duration])
    except RenderError as exc:
        pytest.skip(f"no offscreen OpenGL on this machine: {exc}")
    for image in (standing, fallen):
        body_pixels = np.mean(image.max(axis=2) > 60)  # brighter than the floor and the sky
        assert body_pixels > 0.02, body_pixels
    rows = np.flatnonzero((standing.max(axis=2) > 60).any(axis=1))
    assert rows[-1] - rows[0] > 0.6 * standing.shape[0]  # standing: tall in the frame
    rows = np.flatnonzero((fallen.max(axis=2) > 60).any(axis=1))
    assert rows[-1] - rows[0] < 0.4 * fallen.shape[0]  # fallen: lying low
