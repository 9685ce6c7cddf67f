"""The `wfm` command line. Every subcommand fails with one line naming the file and the
field at fault, and exit code 2; it never overwrites an output with a partial one.

Each module here is one family of commands and owns their parsers and handlers, thin
shells over functions of the library:

  run        simulate, evaluate, baseline, protocol-from-data
  fit        fit, uncertainty, sweep, anova
  impedance  impedance, impedance-table, frequency-response, impedance-amplitude
  bags       bag-info, bag-eval, bag-recover
  study      control-start, validation-tables, hold-prediction
  body       body
  cache      compile
"""

from __future__ import annotations

import argparse
import sys

from wfm_core import __version__
from wfm_core.cli import bags, body, cache, fit, impedance, run, study
from wfm_core.cli.options import DEFAULT_MAX_EVALUATIONS, DEFAULT_STARTS
from wfm_core.experiments import ExperimentFileError
from wfm_core.parameters import ParameterFileError
from wfm_core.protocols import ProtocolFileError

__all__ = ["DEFAULT_MAX_EVALUATIONS", "DEFAULT_STARTS", "build_parser", "main"]

# In `wfm --help`'s order.
FAMILIES = (run, fit, impedance, bags, study, body, cache)
USER_ERRORS = (ParameterFileError, ProtocolFileError, ExperimentFileError, ValueError, KeyError, OSError)
# BagError and InputFileError are ValueErrors: one line, exit 2, like every other bad input.


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="wfm", description="Titin-based muscle models: simulate, fit, evaluate.")
    parser.add_argument("--version", action="version", version=f"wfm {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)
    for family in FAMILIES:
        family.register(sub)
    return parser


def _warning_line(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings as one line each on stderr, `wfm <command>: warning: ...`."""
    print(f"wfm: warning: {message}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    import warnings

    args = build_parser().parse_args(argv)
    warnings.showwarning = _warning_line
    try:
        return args.func(args)
    except USER_ERRORS as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"wfm {args.command}: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        # Ctrl-C: one line, no traceback; outputs are replaced whole or not at all, and an
        # uncertainty job keeps what it checkpointed (a rerun resumes).
        print(f"wfm {args.command}: interrupted; no output was left half-written", file=sys.stderr)
        return 130

