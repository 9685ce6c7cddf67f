"""Every code block of the README and docs/ that a reader can run is run by a test, as
written, in a fresh clone; a block that cannot run as written (a template with
placeholders, the test suite itself, a command that opens the network) says why here.
`RUNS` names, for each block, the test that runs it: a block added to the docs without
one fails `test_every_block_is_run_by_a_test_or_says_why`.

The runs check what the docs say of them: the printed figures the docs quote, and the
committed outputs the blocks write (figures byte for byte, JSON to 12 digits: the
committed files were written by an earlier build of the same arithmetic)."""

from __future__ import annotations

import json
import math
import re
import shutil
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from tests.helpers import ROOT
from tests.helpers.docs import block, code_blocks, make_clone, paste, paste_in_background

pytestmark = pytest.mark.skipif(shutil.which("git") is None or not (ROOT / ".git").exists(),
                                reason="needs git and a git checkout")

HERE = "tests/project/test_docs_blocks.py"
README_STARTS = "tests/project/test_readme_quick_starts.py"
# (doc, the block's first line starts with) -> the test that runs it, or why none does.
RUNS = {
    ("README.md", "bash scripts/run_main.sh"): f"{HERE}::test_the_main_job_replays_records_and_scores",
    ("README.md", "source scripts/env.sh                        # localhost-only"):
        f"{README_STARTS}::test_the_ros_quick_start_prints_the_three_forces",
    ("README.md", "source scripts/env.sh; mkdir -p out          # out/"):
        f"{README_STARTS}::test_the_scientists_quick_start_scores_fits_and_simulates",
    ("README.md", "source scripts/env.sh; mkdir -p out\n"):
        f"{README_STARTS}::test_the_body_quick_start_writes_the_run_and_the_loop",
    ("docs/bodies.md", ".venv/bin/wfm body --model wfm-exp"): f"{HERE}::test_the_eccentric_elbow_of_docs_bodies",
    ("docs/bodies.md", ".venv/bin/wfm body --model wfm-linear"): f"{HERE}::test_the_legs_let_go_of_docs_bodies",
    ("docs/bodies.md", "source scripts/env.sh"):
        "tests/ros/test_body_loop.py::test_the_elbow_reaches_and_holds_its_target_angle",
    ("docs/bodies.md", ".venv/bin/python -m wfm_ros.body_loop --body osl"):
        f"{HERE}::test_the_legs_loop_over_ros_of_docs_bodies",
    ("docs/bodies.md", "import gymnasium as gym"):
        "tests/core/bodies/test_envs.py::test_the_gymnasium_example_of_docs_bodies_runs",
    ("docs/models.md", ".venv/bin/wfm protocol-from-data"):
        "tests/core/test_docs_commands.py::test_the_committed_protocol_is_what_docs_models_command_makes",
    ("docs/models.md", ".venv/bin/wfm simulate"): f"{HERE}::test_the_simulation_of_docs_models",
    ("docs/ros.md", ".venv/bin/muscle_node --ros-args -p model:=wfm-linear"):
        f"{HERE}::test_the_muscle_node_of_docs_ros_serves_both_muscles",
    ("docs/ros.md", "import rclpy"): "tests/ros/test_docs_examples.py::"
                                     "test_the_controller_of_docs_ros_prints_the_force_the_docs_quote_and_exits_cleanly",
    ("docs/ros.md", "source scripts/env.sh"): f"{HERE}::test_the_replay_template_of_docs_ros_filled_in",
    ("docs/ros.md", "export FASTRTPS_DEFAULT_PROFILES_FILE=/path/to/"):
        "not run: a template (/path/to/robot_network.xml) that opens the node to a network, which no test may do",
    ("docs/validation.md", ".venv/bin/wfm fit --model wfm-exp --topology parallel --params START.yaml"):
        "not run: a template (START.yaml, FILE..., OUT.yaml); every line parses "
        "(tests/core/test_docs_commands.py) and scripts/validate.sh runs them for the study",
    ("docs/validation.md", ".venv/bin/wfm uncertainty"):
        f"{HERE}::test_the_bootstraps_of_docs_validation_resume_to_theirs",
    ("docs/validation.md", ".venv/bin/wfm sweep"): f"{HERE}::test_the_sweeps_of_docs_validation_make_theirs",
}
TEMPLATE = re.compile(r"/path/to/|\b[A-Z]+(\.yaml|\.\.\.)|\bNAME\b|\[--")


def test_every_block_is_run_by_a_test_or_says_why():
    blocks = code_blocks()
    assert len(blocks) >= 18
    claimed = []
    for b in blocks:
        keys = [key for key in RUNS if key[0] == b.doc and (b.code if key[1].endswith("\n") else b.first)
                .startswith(key[1])]
        assert len(keys) == 1, f"{b.doc}:{b.line} ({b.first!r}): {len(keys)} entries of RUNS, want 1"
        claimed += keys
        how = RUNS[keys[0]]
        if how.startswith("not run: a template"):
            assert TEMPLATE.search(b.code), f"{b.doc}:{b.line} is no template: run it"
            continue
        assert not how.startswith("not run"), how
        path, name = how.split("::")
        assert re.search(rf"^def {name}\(", (ROOT / path).read_text(), flags=re.M), f"{how} does not exist"
    assert sorted(claimed) == sorted(RUNS), "an entry of RUNS names no block"


def test_a_block_no_test_runs_is_caught(monkeypatch):
    """The check can fail: a block added to the docs without an entry."""
    from tests.helpers import docs
    from tests.helpers.docs import Block

    added = Block("docs/ros.md", 1, "bash", ".venv/bin/wfm something-new\n")
    monkeypatch.setattr(sys.modules[__name__], "code_blocks", lambda: [*docs.code_blocks(), added])
    with pytest.raises(AssertionError, match="0 entries of RUNS"):
        test_every_block_is_run_by_a_test_or_says_why()


@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    target = make_clone(tmp_path_factory.mktemp("docs") / "wfm")
    (target / "out").mkdir()
    return target


def _ran(clone: Path, code: str, timeout: float) -> str:
    result = paste(clone, code, timeout)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-3000:]
    return result.stdout


def _unchanged(clone: Path, *paths: str) -> None:
    """The clone's committed files at `paths` are as committed (the block rewrote them)."""
    changed = subprocess.run(["git", "status", "--porcelain", "--", *paths], cwd=clone, capture_output=True,
                             text=True, check=True).stdout
    assert changed == "", changed


def _close(made, committed, path: str = "") -> None:
    """Every number of `made` within 1e-12 (relative) of `committed`, the rest equal."""
    if isinstance(committed, dict):
        assert isinstance(made, dict) and made.keys() == committed.keys(), path
        for key in committed:
            _close(made[key], committed[key], f"{path}/{key}")
    elif isinstance(committed, list):
        assert isinstance(made, list) and len(made) == len(committed), path
        for k, (a, b) in enumerate(zip(made, committed)):
            _close(a, b, f"{path}/{k}")
    elif isinstance(committed, float) and not isinstance(committed, bool):
        assert isinstance(made, (int, float)) and (math.isclose(made, committed, rel_tol=1e-12, abs_tol=1e-300)
                                                   or math.isnan(made) and math.isnan(committed)), \
            (path, made, committed)
    else:
        assert made == committed, (path, made, committed)


def test_the_eccentric_elbow_of_docs_bodies(clone):
    out = _ran(clone, block("docs/bodies.md", ".venv/bin/wfm body --model wfm-exp").code, 300)
    text = (ROOT / "docs" / "bodies.md").read_text()
    # The table's two rows of ours, elbow angle and peak force, as the run prints them.
    for row, said in (("the fitted cat set scaled to each flexor", "wfm-exp"), ("titin switched off", "titin off")):
        cells = re.search(rf"\| [^|]*{re.escape(row)}[^|]* \| ([\d.]+) deg \| [^|]* \| ([\d.]+) N \|", text)
        assert cells, row
        assert re.search(rf"^{said}: 8 s, r_elbow_flex ends at {cells.group(1)} deg, peak force {cells.group(2)} N",
                         out, flags=re.M), out
    _unchanged(clone, "docs/bodies/elbow_eccentric.png", "docs/bodies/elbow_eccentric_frames.png")
    assert (clone / "out" / "elbow.csv").stat().st_size > 0 and (clone / "out" / "elbow_titin-off.csv").exists()


def test_the_legs_let_go_of_docs_bodies(clone):
    out = _ran(clone, block("docs/bodies.md", ".venv/bin/wfm body --model wfm-linear").code, 300)
    text = " ".join((ROOT / "docs" / "bodies.md").read_text().split())
    said = re.search(r"the body falls at ([\d.]+) s \(the pelvis from ([\d.]+) m to ([\d.]+) m\), every force of "
                     r"ours a pull \(0 N at least, peak (\d+) N in vastus lateralis", text)
    assert said, "docs/bodies.md no longer says when the legs fall"
    fell, top, bottom, peak = said.groups()
    match = re.search(r"peak force (\d+) N \(vaslat_l\), root from ([\d.]+) m to ([\d.]+) m: it fell at ([\d.]+) s",
                      out)
    assert match, out
    assert match.group(1) == peak and float(match.group(2)) == float(top) and match.group(4) == fell
    assert round(float(match.group(3)), 2) == float(bottom)
    _unchanged(clone, "docs/bodies/leg_drop_osl_frames.png")


def test_the_simulation_of_docs_models(clone):
    _ran(clone, block("docs/models.md", ".venv/bin/wfm simulate").code, 300)
    header = (clone / "run.csv").read_text().splitlines()[0].split(",")
    assert {"time [s]", "length [m]", "total_force [N]"} <= set(header), header
    assert all(re.search(r"\[[^]]*\]$", column) for column in header if column != "trial"), header
    assert (clone / "run.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_bootstraps_of_docs_validation_resume_to_theirs(clone):
    """100 replicates each take minutes; the command resumes from its output, so run as
    written over the committed files it finds them complete and writes them again."""
    code = block("docs/validation.md", ".venv/bin/wfm uncertainty").code
    _ran(clone, code, 300)
    for out in re.findall(r"--out (\S+)", code):
        _close(json.loads((clone / out).read_text()), json.loads((ROOT / out).read_text()), out)


def test_the_sweeps_of_docs_validation_make_theirs(clone):
    code = block("docs/validation.md", ".venv/bin/wfm sweep").code
    out = _ran(clone, code, 300)
    for made in re.findall(r"--json (\S+)", code):
        _close(json.loads((clone / made).read_text()), json.loads((ROOT / made).read_text()), made)
    _unchanged(clone, "docs/validation/sweep_fig3.png")
    text = " ".join((ROOT / "docs" / "validation.md").read_text().split())
    anova = re.search(r"\(F = ([\d.]+), p = ([\d.]+)\)", text)
    assert anova and f"F = {anova.group(1)}, p = {anova.group(2)}" in out, out


@pytest.mark.ros
@pytest.mark.alone
def test_the_main_job_replays_records_and_scores(clone):
    """README's first command (its second is the test suite, which CI runs)."""
    (command, _tests) = block("README.md", "bash scripts/run_main.sh").code.strip().splitlines()
    try:
        out = _ran(clone, command, 600)
    finally:
        # The job's set-up registered the clone in the ament index of the .venv it shares
        # with this checkout: this checkout's again, as scripts/setup.sh leaves it.
        subprocess.run([sys.executable, "-m", "wfm_ros.runtime.ament_index", str(ROOT / ".venv")], cwd=ROOT,
                       check=True, capture_output=True)
    assert re.search(r"\[main\] bags: (bags/hl2002_\S+) (bags/lemoyne2014_\S+); tables and plots in runs/main/",
                     out), out[-2000:]
    scores = out[out.index("scored from the bag"):]
    assert "7A/50" in scores and "R^2" in scores, scores[:2000]


@pytest.mark.ros
def test_the_legs_loop_over_ros_of_docs_bodies(clone):
    out = _ran(clone, "source scripts/env.sh\n" + block("docs/bodies.md", ".venv/bin/python -m wfm_ros.body_loop "
                                                        "--body osl").code, 300)
    assert "knee_angle_l" in out, out[-2000:]


@pytest.mark.ros
def test_the_muscle_node_of_docs_ros_serves_both_muscles(clone):
    """The node runs until stopped: started as written, it must serve each muscle's force
    under the muscle's name, then stop at SIGTERM with exit 0."""
    from rclpy.node import Node
    from std_msgs.msg import Float64

    from tests.helpers.ros import ros_context, spinning, wait_until
    from wfm_ros.runtime.qos import QOS

    proc = paste_in_background(clone, "source scripts/env.sh\nexec " + block(
        "docs/ros.md", ".venv/bin/muscle_node --ros-args -p model:=wfm-linear").code.strip())
    got: dict[str, float] = {}
    try:
        with ros_context() as ctx:
            node = Node("docs_listener", context=ctx)
            for muscle in ("soleus", "gastrocnemius"):
                node.create_subscription(Float64, f"/{muscle}/force",
                                         lambda msg, m=muscle: got.__setitem__(m, msg.data), QOS)
            with spinning(ctx, node):
                wait_until(lambda: len(got) == 2 or proc.poll() is not None, 60, "both muscles' forces")
                assert proc.poll() is None, proc.communicate()[1][-2000:]
    finally:
        proc.send_signal(signal.SIGTERM)
        try:
            _out, err = proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            _out, err = proc.communicate()
    assert proc.returncode == 0, err[-2000:]
    assert all(value >= 0.0 and math.isfinite(value) for value in got.values()), got


@pytest.mark.ros
def test_the_replay_template_of_docs_ros_filled_in(clone):
    """The template with one trial, every option given; bag-recover, as its comment
    says, on a bag whose recorder was killed (metadata.yaml missing)."""
    code = block("docs/ros.md", "source scripts/env.sh").code
    filled = (code.replace("bags/NAME", "bags/docs_replay").replace("[--trial 7A/50 ...]", "--trial 7A/50")
              .replace("[--forces]", "--forces").replace("[--json]", "--json").replace("[--plot DIR]", "--plot out")
              .replace(".venv/bin/wfm bag-recover", "rm bags/docs_replay/metadata.yaml\n.venv/bin/wfm bag-recover"))
    assert not re.search(r"\[--|NAME|DIR", filled), filled
    out = _ran(clone, filled, 300)
    assert '"trial": "7A/50"' in out, out[-2000:]  # bag-eval --json, the one trial scored
    assert (clone / "bags" / "docs_replay" / "metadata.yaml").exists(), "bag-recover wrote no metadata"
