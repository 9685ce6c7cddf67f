"""The docs' code examples, for the tests that run them as a reader would."""

from __future__ import annotations

import os
import re
import signal
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests.helpers import ROOT

EXAMPLE_TIMEOUT_S = 120.0
# The files whose code blocks a reader runs.
DOCS = (ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md")))


@dataclass(frozen=True)
class Block:
    doc: str  # relative to the repository's root
    line: int  # of the opening fence
    language: str
    code: str

    @property
    def first(self) -> str:
        return self.code.strip().splitlines()[0]


def code_blocks() -> list[Block]:
    """Every fenced block with a language (```bash, ```python) of DOCS."""
    found = []
    for doc in DOCS:
        text = doc.read_text(encoding="utf-8")
        for match in re.finditer(r"^```(\w+)\n(.*?)^```", text, flags=re.S | re.M):
            found.append(Block(doc.relative_to(ROOT).as_posix(), text[:match.start()].count("\n") + 1,
                               match.group(1), match.group(2)))
    return found


def block(doc: str, first: str) -> Block:
    """The one block of `doc` whose first line starts with `first`."""
    (found,) = [b for b in code_blocks() if b.doc == doc and b.first.startswith(first)]
    return found


def make_clone(target: Path) -> Path:
    """A clone of HEAD at `target`, set up: its .venv is this checkout's (the set-up is
    what scripts/setup.sh makes; the clone's own code comes first on the path)."""
    subprocess.run(["git", "clone", "--quiet", "--no-hardlinks", str(ROOT), str(target)], check=True,
                   capture_output=True)
    (target / ".venv").symlink_to(ROOT / ".venv")
    return target


def paste(clone: Path, code: str, timeout: float) -> subprocess.CompletedProcess:
    """Run `code` in bash from the clone's root, as a user pasting it would (job control
    off, as in any script); the whole process group is killed if it overruns."""
    proc = paste_in_background(clone, code)
    try:
        out, err = proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        out, err = proc.communicate()
        pytest.fail(f"the block did not end in {timeout} s:\n{out[-2000:]}\n{err[-2000:]}")
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # a node the block left behind
        except ProcessLookupError:
            pass
    return subprocess.CompletedProcess(proc.args, proc.returncode, out, err)


def paste_in_background(clone: Path, code: str) -> subprocess.Popen:
    """`code` started in bash from the clone's root, in a process group of its own, on
    the tests' DDS domain (env.sh puts the scripts' ROS on a domain of their own)."""
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "ROS_DOMAIN_ID")}
    env["PYTHONPATH"] = str(clone)
    env["WFM_ROS_DOMAIN_ID"] = os.environ.get("ROS_DOMAIN_ID", "62")
    return subprocess.Popen(["bash", "-e", "-c", code], cwd=clone, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, start_new_session=True)


def python_block(doc: str, heading: str) -> str:
    """The first ```python block after `heading` in docs/`doc`."""
    text = (ROOT / "docs" / doc).read_text()
    after = text[text.index(heading):]
    found = re.search(r"```python\n(.*?)```", after, re.DOTALL)
    assert found, f"docs/{doc}: no python block after {heading!r}"
    return found.group(1)


def run_example(code: str) -> subprocess.CompletedProcess:
    """`code` in a Python of its own, from the repository's root, as a reader runs it."""
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT,
                          timeout=EXAMPLE_TIMEOUT_S)
