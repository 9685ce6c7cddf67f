"""A body's loop closed over ROS, launch-free: body_node (MuJoCo's elbow in real time),
muscle_node (our muscles scaled to its six actuators) and joint_controller (PID on the
elbow angle), three processes; the elbow reaches its target and holds it; the legs'
loop runs from their keyframe, every muscle pulling."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from tests.helpers.docs import block, make_clone, paste
from tests.helpers.ros import require_local_discovery

pytest.importorskip("rclpy")
pytest.importorskip("mujoco")

from wfm_core.resources import DEFAULT_MODEL, DEFAULT_PARAMETER_SET  # noqa: E402
from wfm_ros.body_loop import body_loop  # noqa: E402


@pytest.mark.realtime
def test_the_elbow_reaches_and_holds_its_target_angle(tmp_path):
    """docs/bodies.md's loop, its block pasted in a clone: from 60 deg to 90 deg against
    gravity, over the last second of 6 s the elbow is within 1.5 deg of the target and
    moves less than 0.5 deg (measured here: +0.13 deg off, 0.02 deg of spread)."""
    require_local_discovery()
    clone = make_clone(tmp_path / "wfm")
    (clone / "out").mkdir()
    result = paste(clone, block("docs/bodies.md", "source scripts/env.sh").code, timeout=300)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-3000:]
    said = re.search(r"r_elbow_flex: 60 deg -> target 90 deg; over the last second ([-+\d.]+) deg from it, "
                     r"([\d.]+) deg spread \((\d+) samples", result.stdout)
    assert said, result.stdout[-2000:]
    error, spread, samples = float(said.group(1)), float(said.group(2)), int(said.group(3))
    assert samples > 1000, result.stdout[-2000:]  # about 500 joint states a second
    rows = [r for r in (clone / "out" / "loop.csv").read_text().splitlines() if not r.startswith("#")]
    assert rows[0] == "time_s,r_elbow_flex_rad" and len(rows) == samples + 1
    assert float(rows[1].split(",")[1]) < math.radians(65.0)  # it started low, and rose
    assert abs(error) < 1.5 and spread < 0.5, result.stdout[-2000:] + result.stderr[-2000:]
    # No bound on the least force here: wfm-exp_parallel's series element is the papers'
    # spring (can_push), which pushes as the loop's delays let the elbow shorten a muscle
    # faster than its CE follows, by how much depends on the timing (-0.0002 N and -17.8 N
    # in two runs). That the muscles join the body settled is test_muscle_bank's; that
    # none pushes over ROS is the legs' test below, with a tendon.


@pytest.mark.parametrize(("args", "said"), [
    (["--joint", "knee"], "--joint: myoelbow_1dof6muscles.xml has no joint named 'knee' (it has 1: r_elbow_flex)"),
    (["--flexors", "BIClong", "NOPE"], "no actuator named 'NOPE'"),
    (["--flexors", "BIClong", "--extensors", "BIClong"], "--flexors and --extensors: BIClong in both groups"),
    (["--keyframe", "stand"], "--keyframe: myoelbow_1dof6muscles.xml has no keyframe named 'stand' (it has none)"),
])
def test_a_joint_or_muscle_the_body_lacks_is_one_line_before_any_node_starts(capsys, args, said):
    from wfm_ros.body_loop import main

    require_local_discovery()
    assert main([*args, "--seconds", "1"]) == 2
    err = capsys.readouterr().err
    assert said in err and err.count("\n") == 1 and err.startswith("body_loop: ")


def test_in_lockstep_the_loop_runs_on_the_bodys_time_and_holds_the_target(tmp_path):
    """The same loop with the body keeping its own time (body_node lockstep, the
    controller and the muscles answering each step): 6 s of body time, whatever the wall
    time, and the elbow held as in real time (measured here: +0.12 deg, 0.03 deg of
    spread, 1.4x real time). Samples are stamped with body time, one per 2 ms step."""
    require_local_discovery()
    log = tmp_path / "nodes.log"
    # 6 s of body time take 17-53 s of wall time here (quiet to four busy loops beside it),
    # and one fresh-clone run at load 6.5, beside the other ROS worker, outlasted body_loop's
    # default 120 s: the wall-time guard is a hang guard, and in lockstep not a bound.
    result = body_loop("wfm-exp", "parameter_sets/fitted/wfm-exp_parallel.yaml", start=math.radians(60.0),
                       target=math.radians(90.0), seconds=6.0, log_path=str(log), lockstep=True, timeout_s=300.0)
    error, spread = result.settled(math.radians(90.0))
    print(f"error {math.degrees(error):+.2f} deg, spread {math.degrees(spread):.2f} deg, "
          f"{result.time.size} samples, {result.real_time_factor:.2f}x real time")
    steps = np.diff(result.time)
    assert result.time[-1] >= 6.0 and np.allclose(steps, 0.002, atol=1e-9), log.read_text()[-2000:]
    assert result.position[0] < math.radians(65.0)
    assert abs(math.degrees(error)) < 1.5 and math.degrees(spread) < 0.5, log.read_text()[-2000:]


def test_the_legs_loop_runs_in_lockstep_from_their_keyframe_and_every_muscle_pulls(tmp_path):
    """MyoSuite's legs (osl) from `stand`, the left knee's ten muscles ours (the product's
    default muscle, whose series element is a tendon: the papers' linear spring pushes
    when a falling knee shortens the vasti faster than the CE follows) and a PID on
    the knee, in lockstep for 0.5 s of body time (1 ms steps) while the unheld body
    falls: the body's time advances step by step, the knee moves, and no muscle force
    muscle_node publishes is a push (the invariant, >= -1 N) or beyond what a muscle
    could bear."""
    from bench.bench_lockstep import BODIES

    require_local_discovery()
    loop = dict(BODIES["leg"])
    start, target = math.radians(loop.pop("start")), math.radians(loop.pop("target"))
    log = tmp_path / "nodes.log"
    model, params = loop.pop("model"), loop.pop("params")
    assert (model, params) == (DEFAULT_MODEL, DEFAULT_PARAMETER_SET)
    result = body_loop(model, params, **loop, start=start, target=target, seconds=0.5, log_path=str(log),
                       lockstep=True)
    assert result.time[-1] >= 0.5 and np.allclose(np.diff(result.time), 0.001, atol=1e-9), log.read_text()[-2000:]
    assert result.position[0] == pytest.approx(start, abs=0.02)
    assert np.ptp(result.position) > 0.01  # rad: the knee moved
    assert result.lowest_force >= -1.0, log.read_text()[-2000:]
    # N: and none bears more than the strongest of them (vaslat_l, 5323 N) could: each
    # muscle joined the body at its equilibrium, on its actuator's own passive curve.
    assert result.highest_force < 5323.0, log.read_text()[-2000:]
