"""The docs' code examples, for the tests that run them as a reader would."""

from __future__ import annotations

import re
import subprocess
import sys

from tests.helpers import ROOT

EXAMPLE_TIMEOUT_S = 120.0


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
