"""Writing results: CSV with units in every column name, and files replaced atomically
(a failed run never leaves half a file where a good one was)."""

from __future__ import annotations

import csv
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from wfm_core.atomic import atomic_write
from wfm_core.driver import TrialRun

INPUT_COLUMNS = (("time", "s"), ("activation", "1"), ("length", "m"), ("velocity", "m/s"))


def write_runs_csv(runs: Sequence[TrialRun], path: str | Path) -> None:
    """One row per time step of every trial: `trial`, inputs, then every output [N]."""
    outputs = list(runs[0].outputs)
    header = ["trial"] + [f"{n} [{u}]" for n, u in INPUT_COLUMNS] + [f"{n} [N]" for n in outputs]
    with atomic_write(path) as fh:
        w = csv.writer(fh)
        w.writerow(header)
        for run in runs:
            cols = [run.time, run.activation, run.length, run.velocity] + [run.outputs[n] for n in outputs]
            block = np.column_stack(cols)
            for row in block:
                w.writerow([run.trial.id] + [f"{x:.9g}" for x in row])
