"""Body files are input like any other: every file an MJCF model makes MuJoCo open, and
what it asks MuJoCo to build, is checked first (wfm_core/bodies/mjcf_files.py). Each
hostile body below hung `wfm body` (a FIFO), took 11 GB (the heightfield) or grew past
1 GB (nested replicates); each is now one line naming the file, exit 2, within 20 s."""

from __future__ import annotations

import os
import subprocess
import sys
import time

import pytest

pytest.importorskip("mujoco")

from tests.helpers import CONFIG, ROOT  # noqa: E402

ECCENTRIC = CONFIG / "bodies" / "elbow_eccentric.yaml"
WFM_SET = CONFIG / "parameter_sets" / "fitted" / "wfm-exp_parallel.yaml"
WORLD = '<worldbody><body><joint name="j"/><geom size="0.1"/></body></worldbody>'
HOSTILE = {
    "include_fifo": (f'<mujoco><include file="part.xml"/>{WORLD}</mujoco>', "part.xml",
                     "<include file='part.xml'>: {dir}/part.xml: not a regular file (a FIFO)"),
    "mesh_fifo": (f'<mujoco><asset><mesh name="m" file="bone.stl"/></asset>{WORLD}</mujoco>', "bone.stl",
                  "<mesh file='bone.stl'>: {dir}/bone.stl: not a regular file (a FIFO)"),
    "mesh_fifo_in_meshdir": (f'<mujoco><compiler meshdir="meshes"/><asset><mesh name="m" file="bone.stl"/>'
                             f'</asset>{WORLD}</mujoco>', "meshes/bone.stl", "meshes/bone.stl: not a regular file"),
    "heightfield": (f'<mujoco><asset><hfield name="h" nrow="100000" ncol="100000" size="1 1 1 1"/></asset>{WORLD}'
                    '</mujoco>', None, "<hfield 'h'> asks for 100000 x 100000 samples"),
    "replicate_bomb": ('<mujoco><worldbody><replicate count="1000" offset="0.1 0 0"><replicate count="1000" '
                       'offset="0 0.1 0"><body><geom size="0.1"/></body></replicate></replicate></worldbody>'
                       '</mujoco>', None, "<replicate> counts multiply to 1,000,000 elements"),
    "self_include": (f'<mujoco><include file="body.xml"/>{WORLD}</mujoco>', None, "included twice"),
    "entities": ('<?xml version="1.0"?><!DOCTYPE m [<!ENTITY f "false">]><mujoco>' + WORLD + '</mujoco>', None,
                 "declares a DTD or entities"),
    "timestep_nan": (f'<mujoco><option timestep="nan"/>{WORLD}</mujoco>', None,
                     "<option timestep>: nan s; a positive number is needed"),
    "garbage": ("\x00\x01not xml at all", None, "MuJoCo cannot read it: XML parse error"),
    "muscle_of_1e300_N": ('<mujoco><worldbody><body><joint name="j" type="hinge" axis="0 1 0" range="-2 2" '
                          'limited="true"/><geom type="capsule" fromto="0 0 0 0.3 0 0" size="0.02" mass="1"/>'
                          '<site name="a" pos="0.1 0 0.05"/></body><site name="o" pos="0 0 0.3"/></worldbody>'
                          '<tendon><spatial name="t"><site site="o"/><site site="a"/></spatial></tendon><actuator>'
                          + "".join(f'<muscle name="{m}" tendon="t" force="1e300" lengthrange="0.2 0.4"/>'
                                    for m in ("BIClong", "BICshort", "BRA")) + '</actuator></mujoco>',
                          None, "(MuJoCo muscle normalisation): max_isometric_force 1e+300 N is beyond"),
}


@pytest.mark.parametrize("case", list(HOSTILE))
def test_a_hostile_body_is_one_line_naming_the_file_within_20_s(tmp_path, case):
    text, fifo, needle = HOSTILE[case]
    body = tmp_path / "body.xml"
    body.write_text(text)
    if fifo is not None:
        (tmp_path / fifo).parent.mkdir(parents=True, exist_ok=True)
        os.mkfifo(tmp_path / fifo)
    began = time.monotonic()
    result = subprocess.run([sys.executable, "-m", "wfm_core.cli", "body", "--model", "wfm-exp", "--params",
                             str(WFM_SET), "--activation", str(ECCENTRIC), "--mjcf", str(body), "--out",
                             str(tmp_path / "r.csv")], cwd=ROOT, capture_output=True, text=True, timeout=60)
    assert time.monotonic() - began < 20.0
    assert result.returncode == 2, result.stderr
    lines = [line for line in result.stderr.splitlines() if line.strip() and not line.startswith("WARNING")]
    assert len(lines) == 1 and str(body) in lines[0], result.stderr
    assert needle.format(dir=tmp_path) in lines[0] and "Traceback" not in result.stderr, lines[0]
    assert not (tmp_path / "r.csv").exists()


def test_the_myosuite_bodies_pass_the_checks():
    """Every body myo-sim ships passes: the checks refuse only what MuJoCo should not see."""
    from wfm_core.bodies.mjcf_files import check_mjcf_files
    from wfm_core.bodies.mujoco_body import myosim_models

    models = myosim_models()
    assert len(models) >= 5
    for path in models.values():
        check_mjcf_files(path)


def test_a_run_that_goes_unstable_stops_says_so_and_keeps_what_was_applied(tmp_path):
    """The elbow protocol with its load raised to 1e6 N m at 0.6 s: the body is thrown
    through its joint limit (MuJoCo says nothing: the elbow ended at -14235 deg, exit 0).
    Now the run stops at the first step far past the range, exit 3 with one line; the
    CSV holds every step before it, each inside the range, and says why it ends."""
    protocol = tmp_path / "unstable.yaml"
    protocol.write_text(ECCENTRIC.read_text().replace("r_elbow_flex: [-12.0, -12.0, -24.0]",
                                                      "r_elbow_flex: [-12.0, -12.0, -1.0e+6]"))
    out = tmp_path / "run.csv"
    result = subprocess.run([sys.executable, "-m", "wfm_core.cli", "body", "--model", "wfm-exp", "--params",
                             str(WFM_SET), "--activation", str(protocol), "--duration", "2", "--out", str(out)],
                            cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert result.returncode == 3, result.stderr
    last = [line for line in result.stderr.splitlines() if line.strip()][-1]
    assert last.startswith("wfm body: error: ") and "the body went unstable at t = 0.5" in last
    assert "joint r_elbow_flex" in last and "every step before it was written" in last
    text = out.read_text()
    assert "# wfm.body.unstable: the body went unstable" in text
    rows = [line.split(",") for line in text.splitlines() if line and not line.startswith("#")]
    angles = [float(r[1]) for r in rows[1:]]
    assert 0.5 / 0.002 < len(angles) < 2.0 / 0.002  # stopped early, after the load rose
    assert min(angles) > -0.5 - 1e-9  # the myoelbow's range starts at 0 rad
