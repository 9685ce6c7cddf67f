"""Plots of protocol runs (matplotlib, headless)."""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

from wfm_core.driver import TrialRun


def plot_runs(runs: Sequence[TrialRun], path: str | Path, title: str, fmt: str | None = None) -> None:
    """Length, activation and the three forces of every trial, one colour per trial."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(5, 1, figsize=(9, 11), sharex=True)
    panels = [("length change [mm]", None), ("activation [1]", None), ("total force [N]", "total_force"),
              ("CE force [N]", "ce_force"), ("titin force [N]", "titin_force")]
    ref = min(float(r.length[0] - r.trial.start_length_change) for r in runs)
    for run, colour in zip(runs, trial_colours(len(runs))):
        axes[0].plot(run.time, (run.length - ref) * 1e3, lw=1, color=colour, label=run.trial.id)
        axes[1].plot(run.time, run.activation, lw=1, color=colour)
        for ax, (_, key) in zip(axes[2:], panels[2:]):
            assert key is not None  # the force panels name their output
            ax.plot(run.time, run.outputs[key], lw=1, color=colour)
    for ax, (label, _) in zip(axes, panels):
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[-1].set_xlabel("time [s]")
    axes[0].legend(fontsize=7, ncol=4)
    fig.suptitle(title)
    save(fig, path, fmt)


def trial_colours(n: int) -> list:
    """n distinct colours: matplotlib's 10- or 20-colour qualitative palettes, or evenly
    spaced hues beyond 20."""
    import matplotlib

    if n <= 10:
        return [matplotlib.colormaps["tab10"](i) for i in range(n)]
    if n <= 20:
        return [matplotlib.colormaps["tab20"](i) for i in range(n)]
    return [matplotlib.colormaps["hsv"](i / n) for i in range(n)]


def plot_evaluation(experiments, runs, directory: str | Path, title: str) -> list[Path]:
    """Measured vs simulated force of every trial (one PNG per data file, a panel per
    trial), like Fig. 4 of LeMoyne et al. 2014."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from wfm_core.evaluation import compared_force

    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    written = []
    files = sorted({e.file for e in experiments})
    for path in files:
        pairs = [(e, r) for e, r in zip(experiments, runs) if e.file == path]
        fig, axes = plt.subplots(len(pairs), 1, figsize=(8, 2.2 * len(pairs)), sharex=True, squeeze=False)
        for ax, (exp, run) in zip(axes[:, 0], pairs):
            ax.plot(exp.measured.time - exp.measured.time[0], exp.measured.force, color="0.3", lw=1, label="measured")
            subtracted = exp.measured.passive_subtracted
            ax.plot(run.time, compared_force(exp, run), color="tab:red", lw=1,
                    label="simulated, its passive run subtracted" if subtracted else "simulated")
            if "titin_force" in run.outputs and run.outputs["titin_force"].any():
                ax.plot(run.time, run.outputs["titin_force"], color="tab:blue", lw=0.8, ls="--", label="titin")
            ax.set_ylabel(f"{exp.trial.id}\nforce [N]")
            ax.grid(alpha=0.3)
        axes[0, 0].legend(fontsize=7, loc="upper right")
        axes[-1, 0].set_xlabel("time [s]")
        fig.suptitle(f"{title} | {Path(path).name}", fontsize=9)
        out = directory / f"{Path(path).stem}.png"
        save(fig, out)
        written.append(out)
    return written


# The sweep plot shows each profile from its best value down this far in mean R^2:
# further down (a spring so stiff the fit collapses) would squash the peak.
SWEEP_Y_SPAN = 1.0


def plot_sweeps(docs: list[dict], path: str | Path) -> None:
    """Mean R^2 against each swept parameter, one panel per sweep with the parameter's
    own axis and unit, valid values only, like Fig. 3 of LeMoyne et al. 2014. The y
    range shows each profile's peak: SWEEP_Y_SPAN below its best value (lower values
    are off the panel, as its title says)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(docs), figsize=(5.5 * len(docs), 4), squeeze=False)
    for ax, d, colour in zip(axes[0], docs, trial_colours(len(docs))):
        values = [v for v, ok in zip(d["values"], d["valid"]) if ok]
        r2 = [r for r, ok in zip(d["mean_r2"], d["valid"]) if ok]
        best = max(r2)
        low = max(min(r2), best - SWEEP_Y_SPAN)
        ax.plot(values, r2, marker="o", ms=3, lw=1, color=colour)
        ax.axvline(d["optimum"], lw=0.8, ls=":", color=colour)
        ax.set_ylim(low - 0.05 * (best - low + 1e-9), best + 0.1 * (best - low + 1e-9))
        ax.set_xlabel(f"{d['param']} [{d['unit']}]")
        ax.set_ylabel(f"mean R^2 ({d['window']})")
        hidden = sum(r < low for r in r2)
        ax.set_title(f"{d['model']}: optimum {d['optimum']:.3g} {d['unit']}, R^2 {best:.3f}"
                     + (f"\n({hidden} values below {low:.2f} off the panel)" if hidden else ""), fontsize=9)
        ax.grid(alpha=0.3)
    save(fig, path)


def plot_profiles(summary: dict, folder: Path, prefix: str = "profile") -> list[Path]:
    """One figure per profile of a `wfm uncertainty --method profile` summary,
    `<prefix>_<parameter>.png`: cost against value, with the 95 % threshold."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder.mkdir(parents=True, exist_ok=True)
    written = []
    for name, p in summary.get("profiles", {}).items():
        fig, ax = plt.subplots(figsize=(5, 3.2))
        ax.plot(p["values"], p["cost_N2"], "o-", label="cost, others refitted")
        ax.axhline(p["threshold_N2"], color="k", ls="--", lw=1, label="95 % threshold")
        if min(p["values"]) > 0 and max(p["values"]) / min(p["values"]) > 20:
            ax.set_xscale("log")
        ax.set_xlabel(f"{name} [{p['unit']}]")
        ax.set_ylabel("cost [N$^2$]")
        ax.set_title(p["verdict"].split(":")[0], fontsize=9)
        ax.legend(fontsize=8)
        path = folder / f"{prefix}_{name}.png"
        save(fig, path)
        written.append(path)
    return written


def save(fig, path: str | Path, fmt: str | None = None) -> None:
    """Lay out, write (110 dpi) and close a figure; the file is replaced whole or not at
    all (a full disk leaves the previous plot, never half a PNG)."""
    import matplotlib.pyplot as plt

    from wfm_core.atomic import atomic_write

    fig.tight_layout()
    fmt = fmt or (Path(path).suffix.lstrip(".").lower() or "png")
    try:
        with atomic_write(path, "wb") as fh:
            fig.savefig(fh, dpi=110, format=fmt)
    finally:
        plt.close(fig)


def plot_body_runs(runs: Sequence, labels: Sequence[str], path: str | Path, title: str,
                   muscles: Sequence[str] | None = None) -> None:
    """Joint angles and muscle forces of body runs (wfm_core.bodies.run.BodyRun), one
    line style per run: joint positions, then each muscle's total and titin force.
    `muscles`: those to show (default: the ones whose activation is ever above 0)."""
    import math

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    first = runs[0]
    if muscles is None:
        active = (first.activation > 0).any(axis=0)
        muscles = [m for m, on in zip(first.muscle_names, active) if on] or list(first.muscle_names[:6])
    fig, axes = plt.subplots(3, 1, figsize=(9, 9), sharex=True)
    colours = trial_colours(max(len(muscles), len(first.joint_names)))
    styles = ["-", "--", ":", "-."]
    for run, label, style in zip(runs, labels, styles):
        for k, (joint, unit) in enumerate(zip(run.joint_names[:6], run.joint_units)):
            scale, shown_unit = (180.0 / math.pi, "deg") if unit == "rad" else (1.0, "m")
            axes[0].plot(run.time, run.joints[:, k] * scale, style, lw=1.2, color=colours[k],
                         label=f"{joint} [{shown_unit}] {label}")
        for k, name in enumerate(muscles):
            i = run.muscle(name)
            axes[1].plot(run.time, run.forces["total_force"][:, i], style, lw=1.2, color=colours[k],
                         label=f"{name} {label}")
            if "titin_force" in run.forces:
                axes[2].plot(run.time, run.forces["titin_force"][:, i], style, lw=1.2, color=colours[k],
                             label=f"{name} {label}")
    for ax, ylabel in zip(axes, ("joint position", "muscle total force [N]", "titin force [N]")):
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title, fontsize=10)
    save(fig, path, "png")
