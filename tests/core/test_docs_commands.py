"""The docs' shell commands against the CLI they name: every `wfm` command line in a bash
block of the README and docs/ parses with today's parser (an option the docs name and
the CLI lost, or a subcommand renamed, fails here), and docs/models.md's command that
derives the committed protocol from the recordings makes that file, byte for byte.
Templates (upper-case placeholders such as FILE... or OUT.yaml, optional [--flags])
are parsed with the placeholders filled in and every optional flag given."""

from __future__ import annotations

import re
import shlex

import pytest

from tests.helpers import ROOT
from wfm_core.cli import build_parser, main

DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
# What a template's placeholder stands for, to parse it.
PLACEHOLDERS = {"FILE...": "data/herzog_leonard_2002/dataHerzogLeonard2002Figure7A.csv", "SCORED": "a.csv",
                "OTHER": "b.csv", "START.yaml": "start.yaml", "OUT.yaml": "out.yaml", "DIR": "dir",
                "bags/NAME": "bags/name"}


def _commands(text: str) -> list[str]:
    """The `wfm` command lines of the bash blocks in `text`, continuations joined,
    comments cut."""
    lines = []
    for block in re.findall(r"```bash\n(.*?)```", text, re.DOTALL):
        joined = re.sub(r"\\\n\s*", " ", block)
        for line in joined.splitlines():
            line = re.sub(r"\s+#.*$", "", line).strip()
            if line.startswith(".venv/bin/wfm "):
                lines.append(line.removeprefix(".venv/bin/wfm "))
    return lines


def _filled(command: str) -> list[str]:
    """A template's argv: each optional group's flags given (alternatives: the first),
    placeholders filled in."""
    command = re.sub(r"\[([^\[\]]*)\]", lambda m: m.group(1).split(" | ")[0].removesuffix(" ..."), command)
    return [PLACEHOLDERS.get(token, token) for token in shlex.split(command)]


ALL_COMMANDS = [(doc.relative_to(ROOT).as_posix(), command) for doc in DOCS for command in _commands(doc.read_text())]


def test_the_docs_have_wfm_commands_to_check():
    assert len(ALL_COMMANDS) >= 15
    assert {doc for doc, _ in ALL_COMMANDS} >= {"README.md", "docs/models.md", "docs/validation.md",
                                                "docs/bodies.md", "docs/ros.md"}


@pytest.mark.parametrize("doc, command", ALL_COMMANDS, ids=[f"{d}:{c.split()[0]}:{i}"
                                                            for i, (d, c) in enumerate(ALL_COMMANDS)])
def test_every_wfm_command_in_the_docs_parses(doc, command):
    try:
        args = build_parser().parse_args(_filled(command))
    except SystemExit as exc:
        pytest.fail(f"{doc}: `wfm {command}` does not parse (exit {exc.code})")
    assert callable(args.func)


def test_a_command_the_cli_lacks_is_caught():
    """The check can fail: an option the parser does not know exits."""
    with pytest.raises(SystemExit):
        build_parser().parse_args(_filled("fit --model wfm-exp --no-such-option --out out.yaml"))


def test_the_committed_protocol_is_what_docs_models_command_makes(tmp_path, capsys, monkeypatch):
    (command,) = [c for doc, c in ALL_COMMANDS if doc == "docs/models.md" and c.startswith("protocol-from-data")]
    argv = shlex.split(command)
    committed = ROOT / argv[argv.index("--out") + 1]
    argv[argv.index("--out") + 1] = str(tmp_path / committed.name)
    monkeypatch.chdir(ROOT)  # the command's paths are the repository's
    assert main(argv) == 0
    capsys.readouterr()
    assert (tmp_path / committed.name).read_bytes() == committed.read_bytes()
