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


def plot_evaluation(experiments, runs, directory: str | Path, title: str) -> list[Path]:
    """Measured vs simulated force of every trial (one PNG per data file, a panel per
    trial), like Fig. 4 of LeMoyne et al. 2014."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    files = sorted({e.file for e in experiments})
    for path in files:
        pairs = [(e, r) for e, r in zip(experiments, runs) if e.file == path]
        fig, axes = plt.subplots(len(pairs), 1, figsize=(8, 2.2 * len(pairs)), sharex=True, squeeze=False)
        for ax, (exp, run) in zip(axes[:, 0], pairs):
            ax.plot(exp.measured.time - exp.measured.time[0], exp.measured.force, color="0.3", lw=1, label="measured")
            ax.plot(run.time, run.outputs["total_force"], color="tab:red", lw=1, label="simulated")
            if "titin_force" in run.outputs and run.outputs["titin_force"].any():
                ax.plot(run.time, run.outputs["titin_force"], color="tab:blue", lw=0.8, ls="--", label="titin")
            ax.set_ylabel(f"{exp.trial.id}\nforce [N]")
            ax.grid(alpha=0.3)
        axes[0, 0].legend(fontsize=7, loc="upper right")
        axes[-1, 0].set_xlabel("time [s]")
        fig.suptitle(f"{title} | {Path(path).name}", fontsize=9)
        fig.tight_layout()
        out = directory / f"{Path(path).stem}.png"
        fig.savefig(out, dpi=110)
        plt.close(fig)
        written.append(out)
    return written


def plot_sweeps(docs: list[dict], path: str | Path) -> None:
    """Mean R^2 against each swept parameter (normalised to its sweep range), valid
    values only, like Fig. 3 of LeMoyne et al. 2014."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for d in docs:
        values = [v for v, ok in zip(d["values"], d["valid"]) if ok]
        r2 = [r for r, ok in zip(d["mean_r2"], d["valid"]) if ok]
        ax.plot(values, r2, marker="o", ms=3, lw=1, label=f"{d['model']}: {d['param']} [{d['unit']}]")
        ax.axvline(d["optimum"], lw=0.6, ls=":", color=ax.lines[-1].get_color())
    ax.set_xlabel("parameter value (unit in legend)")
    ax.set_ylabel(f"mean R^2 ({docs[0]['window']})")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
