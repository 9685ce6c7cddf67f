"""Linters run as tests."""

import subprocess
import sys

from tests.helpers import ROOT


def test_ruff_is_clean():
    paths = ["wfm_core", "wfm_ros", "tests", "bench", "scripts", "setup.py"]
    result = subprocess.run([sys.executable, "-m", "ruff", "check", *paths], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_mypy_is_clean_over_both_packages():
    """The configuration is pyproject.toml's [tool.mypy]: wfm_core and wfm_ros typed."""
    result = subprocess.run([sys.executable, "-m", "mypy"], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stdout + result.stderr


def test_the_pre_commit_hooks_run_the_pinned_tools():
    """.pre-commit-config.yaml: local hooks only (nothing fetched), each on the project's
    .venv and a tool the lock file pins."""
    import yaml

    config = yaml.safe_load((ROOT / ".pre-commit-config.yaml").read_text())
    hooks = [hook for repo in config["repos"] for hook in repo["hooks"]]
    assert [repo["repo"] for repo in config["repos"]] == ["local"]
    assert {hook["id"] for hook in hooks} == {"ruff", "mypy", "library-tests"}
    lock = (ROOT / "requirements.lock").read_text().splitlines()
    for hook in hooks:
        python, flag, module = hook["entry"].split()[:3]
        assert (python, flag, hook["language"]) == (".venv/bin/python", "-m", "system")
        assert any(line.startswith(f"{module}==") for line in lock), module


# A function longer than this is split by concern (the packages have none today).
MAX_FUNCTION_LINES = 80


def test_no_function_in_the_packages_is_longer_than_80_lines():
    import ast

    long = []
    for package in ("wfm_core", "wfm_ros"):
        for path in sorted((ROOT / package).rglob("*.py")):
            for node in ast.walk(ast.parse(path.read_text(), str(path))):
                if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    lines = node.end_lineno - node.lineno + 1
                    if lines > MAX_FUNCTION_LINES:
                        long.append(f"{path.relative_to(ROOT)}:{node.lineno} {node.name} ({lines} lines)")
    assert not long, long
