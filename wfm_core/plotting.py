"""Plots of protocol runs (matplotlib, headless)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from wfm_core.driver import TrialRun


def plot_runs(runs: Sequence[TrialRun], path: str | Path, title: str) -> None:
    """Length, activation and the three forces of every trial, one colour per trial."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(5, 1, figsize=(9, 11), sharex=True)
    panels = [("length change [mm]", None), ("activation [1]", None), ("total force [N]", "total_force"),
              ("CE force [N]", "ce_force"), ("titin force [N]", "titin_force")]
    ref = min(float(r.length[0] - r.trial.start_length_change) for r in runs)
    for run in runs:
        axes[0].plot(run.time, (run.length - ref) * 1e3, lw=1, label=run.trial.id)
        axes[1].plot(run.time, run.activation, lw=1)
        for ax, (_, key) in zip(axes[2:], panels[2:]):
            ax.plot(run.time, run.outputs[key], lw=1)
    for ax, (label, _) in zip(axes, panels):
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(fontsize=7, ncol=4)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
