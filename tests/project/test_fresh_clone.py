"""The repository carries everything it needs: cloned into an empty directory with
nothing beside it, it evaluates a model on its own recordings and runs a ROS replay
test from there, and no tracked file points at the folder beside the checkout that the
recordings used to be read from."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

import pytest

from tests.helpers import ROOT
from tests.helpers.ros import require_local_discovery

pytestmark = pytest.mark.skipif(shutil.which("git") is None or not (ROOT / ".git").exists(),
                                reason="needs git and a git checkout")


@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    """A clone of the committed tree (HEAD) in an empty directory."""
    empty = tmp_path_factory.mktemp("empty")
    target = empty / "wfm"
    subprocess.run(["git", "clone", "--quiet", "--no-hardlinks", str(ROOT), str(target)], check=True,
                   capture_output=True)
    assert sorted(p.name for p in empty.iterdir()) == ["wfm"]
    return target


def _env(clone) -> dict[str, str]:
    # The clone's own packages first; nothing of the original checkout on the path.
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(clone)
    env["FASTRTPS_DEFAULT_PROFILES_FILE"] = str(clone / "config" / "dds" / "loopback_only.xml")
    return env


def test_no_tracked_file_points_outside_the_repository(clone):
    outside = "../" + "shared"  # spelled in two parts, so that this file does not name it
    hits = subprocess.run(["git", "grep", "-l", "-F", outside], cwd=clone, capture_output=True, text=True)
    assert hits.stdout.strip() == ""
    assert (clone / "data" / "herzog_leonard_2002" / "dataHerzogLeonard2002Figure7A.csv").is_file()
    assert (clone / "data" / "LICENSE-DigitizedMusculotendonData").is_file()


def test_evaluate_on_the_bundled_data_from_the_clone(clone):
    where = subprocess.run([sys.executable, "-c", "import wfm_core; print(wfm_core.__file__)"], cwd=clone,
                           env=_env(clone), capture_output=True, text=True, check=True).stdout
    assert where.startswith(str(clone))
    result = subprocess.run([sys.executable, "-m", "wfm_core.cli", "evaluate", "--model", "wfm-exp", "--params",
                             "config/parameter_sets/fitted/wfm-exp_parallel.yaml", "--json"],
                            cwd=clone, env=_env(clone), capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    scores = json.loads(result.stdout)
    assert len(scores["trials"]) == 12
    assert all(t["file"].startswith("data/herzog_leonard_2002/") for t in scores["trials"])
    assert scores["mean"]["r2_stimulated"] > 0.9


def test_a_ros_replay_test_runs_in_the_clone(clone):
    require_local_discovery()
    result = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider",
                             "tests/ros/test_replay.py::test_replay_records_the_drivers_forces"],
                            cwd=clone, env=_env(clone), capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stdout[-3000:]
    assert "1 passed" in result.stdout
