"""`wfm sweep` finds a planted optimum and flags values where the simulation breaks."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.helpers import CAT
from tests.helpers.recordings import self_recorded_file
from wfm_core.cli import main
from wfm_core.evaluation import load_experiments
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.sweep import sweep


@pytest.fixture(scope="module")
def planted(tmp_path_factory):
    params = load_parameter_set(CAT)
    truth = params.with_values(titin_exp_rate=260.0)  # 0.26 1/mm
    path = self_recorded_file(tmp_path_factory.mktemp("sweep"), make_model("wfm-exp", truth, topology="parallel"))
    return params, path


def test_sweep_finds_the_planted_optimum(planted):
    params, path = planted
    experiments = load_experiments([str(path)], stim_on=1.0, stim_off=6.0)
    values = np.array([0.06, 0.16, 0.26, 0.36, 0.46])  # 1/mm
    result = sweep("wfm-exp", params, "titin_exp_rate", values, experiments, topology="parallel",
                   window="stimulated")
    best, best_r2 = result.optimum
    assert best == pytest.approx(0.26)
    assert best_r2 > 0.999
    assert result.mean_r2[0] < best_r2 - 1e-3 and result.mean_r2[-1] < best_r2 - 1e-3
    assert result.valid.all() and result.valid_range == (pytest.approx(0.06), pytest.approx(0.46))


def test_sweep_flags_values_beyond_its_validity_checks(planted, monkeypatch):
    import wfm_core.sweep as sweep_module

    params, path = planted
    experiments = load_experiments([str(path)], stim_on=1.0, stim_off=6.0)
    values = np.array([0.06, 0.26, 1.5])
    result = sweep("wfm-exp", params, "titin_exp_rate", values, experiments, topology="parallel")
    peak = max(np.abs(f).max() for f in [e.measured.force for e in experiments])
    # Lower the 'unphysical' ceiling to just above the planted muscle's own peak force:
    # the stiffest titin, which makes more force, must be flagged and bound the range.
    monkeypatch.setattr(sweep_module, "UNPHYSICAL_MULTIPLE", 1.02 * peak / params.si("max_isometric_force"))
    flagged = sweep("wfm-exp", params, "titin_exp_rate", values, experiments, topology="parallel")
    assert result.valid.all()
    assert flagged.valid[1] and not flagged.valid[2] and "f_o" in flagged.reasons[2]
    assert flagged.valid_range[1] == pytest.approx(0.26)


def test_sweep_and_anova_commands(planted, tmp_path, capsys):
    params, path = planted
    out_a, out_b = tmp_path / "a.json", tmp_path / "b.json"
    common = ["--params", str(CAT), "--data", str(path), "--n", "5", "--window", "stimulated",
              "--topology", "parallel"]
    assert main(["sweep", "--model", "wfm-exp", "--param", "titin_exp_rate", "--from", "0.1", "--to", "0.5",
                 "--json", str(out_a), *common]) == 0
    assert main(["sweep", "--model", "wfm-linear", "--param", "titin_linear_stiffness", "--from", "0.1",
                 "--to", "2.0", "--json", str(out_b), *common]) == 0
    doc = json.loads(out_a.read_text())
    assert doc["unit"] == "1/mm" and len(doc["values"]) == 5
    png = tmp_path / "fig3.png"
    assert main(["anova", str(out_a), str(out_b), "--plot", str(png)]) == 0
    assert "one-way ANOVA: F = " in capsys.readouterr().out
    assert png.stat().st_size > 10_000


def test_the_fig3_plot_gives_each_spring_its_axis_and_shows_the_peak(tmp_path, monkeypatch):
    """Two profiles in two panels, each x-axis in its own parameter's unit, and a y range
    that keeps the peak visible when the far end of a sweep collapses (to -7 here)."""
    import matplotlib

    matplotlib.use("Agg")
    from matplotlib.figure import Figure

    from wfm_core.plotting import SWEEP_Y_SPAN, plot_sweeps

    docs = [{"model": "wfm-exp", "param": "titin_exp_rate", "unit": "1/mm", "window": "stretch",
             "values": [0.1, 0.25, 1.0, 2.0], "mean_r2": [0.7, 0.82, -1.0, -7.0], "valid": [True] * 4,
             "optimum": 0.25},
            {"model": "wfm-linear", "param": "titin_linear_stiffness", "unit": "N/mm", "window": "stretch",
             "values": [0.1, 0.6, 5.0], "mean_r2": [0.8, 0.825, 0.3], "valid": [True] * 3, "optimum": 0.6}]
    axes = {}
    original = Figure.savefig

    def capture(fig, *args, **kwargs):
        axes["all"] = [(ax.get_xlabel(), ax.get_ylim()) for ax in fig.axes]
        return original(fig, *args, **kwargs)

    monkeypatch.setattr(Figure, "savefig", capture)
    plot_sweeps(docs, tmp_path / "fig3.png")
    (x_exp, y_exp), (x_lin, y_lin) = axes["all"]
    assert x_exp == "titin_exp_rate [1/mm]" and x_lin == "titin_linear_stiffness [N/mm]"
    assert y_exp[0] >= 0.82 - SWEEP_Y_SPAN - 0.1 and y_exp[1] > 0.82
    assert y_lin[0] <= 0.3 and y_lin[1] > 0.825
