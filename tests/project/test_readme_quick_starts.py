"""The README's quick starts work as written: each bash block is pasted, unchanged, into
a shell in a fresh clone (after its set-up: the clone uses this checkout's .venv) and
must end with exit 0 and print what the README says it prints."""

from __future__ import annotations

import re
import shutil

import pytest

from tests.helpers import ROOT
from tests.helpers.docs import make_clone, paste

pytestmark = pytest.mark.skipif(shutil.which("git") is None or not (ROOT / ".git").exists(),
                                reason="needs git and a git checkout")

README = ROOT / "README.md"


def quick_start(section: str) -> str:
    """The bash block of README section `## <section>`."""
    text = README.read_text(encoding="utf-8")
    match = re.search(rf"^## {re.escape(section)}\n(.*?)(?=^## )", text, flags=re.S | re.M)
    assert match, f"README has no section {section!r}"
    blocks = re.findall(r"^```bash\n(.*?)^```", match.group(1), flags=re.S | re.M)
    assert len(blocks) == 1, f"{section}: expected one bash block, found {len(blocks)}"
    return blocks[0]


@pytest.fixture(scope="module")
def clone(tmp_path_factory):
    return make_clone(tmp_path_factory.mktemp("readme") / "wfm")


@pytest.mark.ros
def test_the_ros_quick_start_prints_the_three_forces(clone):
    result = paste(clone, quick_start("ROS quick start"), timeout=120)
    assert result.returncode == 0, result.stderr[-3000:]
    line = result.stdout.strip().splitlines()[-1]
    match = re.fullmatch(r"first force (\d+\.\d) s after start; \{(.*)\} N", line)
    assert match, result.stdout[-2000:]
    forces = dict((k.strip(" '"), float(v)) for k, v in (item.split(":") for item in match.group(2).split(",")))
    assert set(forces) == {"force", "titin_force", "ce_force"}
    # 2 s at full activation at the reference length: an isometric tetanus of the cat
    # soleus set (F0 about 22 N), titin carrying a small part.
    assert 5.0 < forces["force"] < 40.0 and forces["titin_force"] < forces["ce_force"]


def test_the_scientists_quick_start_scores_fits_and_simulates(clone):
    result = paste(clone, quick_start("Scientist's quick start"), timeout=900)
    assert result.returncode == 0, result.stderr[-3000:]
    out = clone / "out"
    for name in ("my_fit.yaml", "my_fit_bootstrap.json", "run.csv", "run.png"):
        assert (out / name).stat().st_size > 0, name
    assert "converged: true" in (out / "my_fit.yaml").read_text()


@pytest.mark.ros
def test_the_body_quick_start_writes_the_run_and_the_loop(clone):
    result = paste(clone, quick_start("Muscles in a body"), timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    out = clone / "out"
    for name in ("elbow.csv", "elbow_titin-off.csv", "elbow.png", "elbow_frames.png", "loop.csv"):
        assert (out / name).stat().st_size > 0, name
    assert "r_elbow_flex ends at" in result.stdout
