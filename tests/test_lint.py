"""Linters run as tests."""

import subprocess
import sys

from tests.conftest import ROOT


def test_ruff_is_clean():
    paths = ["wfm_core", "wfm_ros", "tests", "bench", "setup.py"]
    result = subprocess.run([sys.executable, "-m", "ruff", "check", *paths], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr
