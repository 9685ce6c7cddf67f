"""Progress with an ETA for long jobs (a replay's trials, a fit's residual evaluations,
a sweep's values), on stderr: a live bar on a terminal, and on a log (CI, a file) one
line at most every few seconds instead of a line redrawn with carriage returns."""

from __future__ import annotations

import sys
from typing import TextIO

from tqdm import tqdm


class _Lines:
    """A stream that turns tqdm's redraws into whole lines."""

    def __init__(self, stream: TextIO):
        self.stream = stream

    def write(self, text: str) -> None:
        text = text.replace("\r", "").strip()
        if text:
            self.stream.write(text + "\n")

    def flush(self) -> None:
        self.stream.flush()


def progress(total: int, desc: str, unit: str, *, enabled: bool = True, stream: TextIO | None = None) -> tqdm:
    """A tqdm bar of `total` `unit`s; `enabled` False gives one that shows nothing."""
    stream = sys.stderr if stream is None else stream
    live = hasattr(stream, "isatty") and stream.isatty()
    return tqdm(total=total, desc=desc, unit=unit, disable=not enabled, file=stream if live else _Lines(stream),
                mininterval=0.1 if live else 5.0, dynamic_ncols=live, ncols=None if live else 100, leave=True)
