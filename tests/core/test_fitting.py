"""`wfm fit` recovers known parameters from data the model itself produced, runs to scipy's
stopping rule and says so, and keeps the best of many starts wherever it runs."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest
import yaml

from tests.helpers import CAT
from tests.helpers.recordings import self_recorded_file
from wfm_core.cli import main
from wfm_core.evaluation import load_experiments
from wfm_core.fitting import STRENGTH, Coordinate, FitProblem, calibrate_strength, fit, multistart_fit, start_points
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set, parameter_set_from_document

FREE = ("titin_exp_rate", "ce_damping")


def _start_set(tmp_path):
    """The cat set with only FREE marked fit: true."""
    doc = yaml.safe_load(CAT.read_text())
    for name, entry in doc["parameters"].items():
        entry["fit"] = name in FREE
    return parameter_set_from_document(doc, str(CAT))


def test_coordinates_round_trip_and_log_scale(cat_params):
    for name in ("titin_exp_rate", "series_stiffness", "reference_length"):
        c = Coordinate(cat_params[name])
        value = cat_params.si(name)
        assert float(c.from_unit(c.to_unit(value))) == pytest.approx(value)
    assert Coordinate(cat_params["titin_exp_rate"]).logarithmic  # bounds span 400x
    assert not Coordinate(cat_params["reference_length"]).logarithmic


def test_fit_recovers_planted_parameters(tmp_path):
    start = _start_set(tmp_path)
    truth = {"titin_exp_rate": 260.0, "ce_damping": 90.0}  # 0.26 1/mm and 0.09 N/(mm/s)
    true_model = make_model("wfm-exp", start.with_values(**truth), topology="parallel")
    data = self_recorded_file(tmp_path, true_model)
    experiments = load_experiments([str(data)], stim_on=1.0, stim_off=6.0)
    result = fit("wfm-exp", start, experiments, topology="parallel", dt=1e-3, max_evaluations=30, progress=None)
    for name, value in truth.items():
        assert result.params.si(name) == pytest.approx(value, rel=0.02), name
    assert result.rms_N < 0.05
    # Parameters not marked free keep their values.
    assert result.params.si("series_stiffness") == start.si("series_stiffness")


@pytest.mark.parametrize("budget", [2, 5])
def test_the_residual_budget_holds_and_progress_counts_against_it(tmp_path, budget):
    import io

    start = _start_set(tmp_path)
    data = self_recorded_file(tmp_path, make_model("wfm-exp", start.with_values(titin_exp_rate=260.0),
                                                    topology="parallel"))
    experiments = load_experiments([str(data)], stim_on=1.0, stim_off=6.0)
    log = io.StringIO()
    result = fit("wfm-exp", start, experiments, topology="parallel", dt=1e-3, max_evaluations=budget, progress=log)
    assert result.evaluations <= budget and result.jacobians >= 1
    lines = log.getvalue().splitlines()
    assert lines and all("\r" not in line for line in lines)  # a log gets whole lines, not redraws
    assert f"{result.evaluations}/{budget}" in lines[-1] and "rms" in lines[-1]


def test_fit_refuses_a_set_with_nothing_free(tmp_path):
    doc = yaml.safe_load(CAT.read_text())
    for entry in doc["parameters"].values():
        entry["fit"] = False
    pset = parameter_set_from_document(doc, "nothing_free.yaml")
    with pytest.raises(ValueError, match="nothing_free.yaml: no parameter of model 'hill' is marked fit: true"):
        fit("hill", pset, [], progress=None)


def test_cat_set_loads(cat_params):
    assert load_parameter_set(CAT).name == cat_params.name


def _weaker_muscle_file(tmp_path, scale):
    """A self-recorded file of the cat starting set with its strength scaled by `scale`,
    and that set."""
    start = load_parameter_set(CAT)
    weaker = start.with_values(max_isometric_force=scale * start.si(STRENGTH))
    return start, self_recorded_file(tmp_path, make_model("wfm-exp", weaker, topology="parallel"))


def test_strength_calibration_recovers_a_planted_strength_from_the_isometric_trials(tmp_path):
    start, data = _weaker_muscle_file(tmp_path, 0.93)
    experiments = load_experiments([str(data)], stim_on=1.0, stim_off=6.0)
    (file, result), = calibrate_strength("wfm-exp", start, experiments, topology="parallel", dt=1e-3,
                                         progress=None).items()
    assert file == str(data)
    assert result.params.si(STRENGTH) == pytest.approx(0.93 * start.si(STRENGTH), rel=1e-3)
    assert result.params.free_parameters(result.params.parameters) == [STRENGTH]
    for name in ("titin_exp_rate", "series_stiffness", "activation_time_constant"):
        assert result.params.si(name) == start.si(name), name


def test_strength_calibration_needs_an_isometric_trial_in_every_file(tmp_path):
    start, data = _weaker_muscle_file(tmp_path, 0.93)
    experiments = [e for e in load_experiments([str(data)], stim_on=1.0, stim_off=6.0) if e.trial.kind != "isometric"]
    with pytest.raises(ValueError, match=f"{data}: no isometric trial to calibrate max_isometric_force to"):
        calibrate_strength("wfm-exp", start, experiments, topology="parallel", progress=None)


def test_evaluate_calibrate_strength_scores_a_weaker_session_as_itself(tmp_path, capsys):
    """The stretch of a muscle 7 % weaker than the set scores below R^2 = 1 as given, and
    R^2 = 1 once its strength is calibrated to the file's isometric trial."""
    _, data = _weaker_muscle_file(tmp_path, 0.93)
    args = ["evaluate", "--model", "wfm-exp", "--topology", "parallel", "--params", str(CAT), "--data", str(data),
            "--stim-on", "1", "--stim-off", "6", "--json"]
    assert main(args) == 0
    plain = json.loads(capsys.readouterr().out)
    assert main(args + ["--calibrate-strength"]) == 0
    calibrated = json.loads(capsys.readouterr().out)
    assert "calibration" not in plain
    (entry,) = calibrated["calibration"]
    assert entry["file"] == str(data) and entry["trials"] == ["self_recorded/2"]
    assert entry["scale"] == pytest.approx(0.93, rel=1e-3)
    stretch_plain, stretch_calibrated = plain["trials"][0], calibrated["trials"][0]
    assert stretch_plain["r2_hold"] < 0.9
    for key in ("r2_stretch", "r2_hold", "r2_stimulated"):
        assert stretch_calibrated[key] > 0.9999, key


# ---- converged, multi-start fits -------------------------------------------------------
def test_start_points_are_the_sets_own_values_then_a_latin_hypercube_inside_the_bounds():
    start = load_parameter_set(CAT)
    names = ["titin_exp_rate", "ce_damping", "reference_length"]
    points = start_points(start, names, 9, seed=4)
    assert points.shape == (9, 3)
    assert list(points[0]) == [start.si(n) for n in names]
    for column, name in enumerate(names):
        coord = Coordinate(start[name])
        unit = np.array([coord.to_unit(v) for v in points[1:, column]])
        assert (unit > 0.0).all() and (unit < 1.0).all()  # strictly inside: no start on a bound
        # Latin hypercube: one start in each eighth of every coordinate's range.
        assert sorted(np.floor(unit * 8).astype(int)) == list(range(8))
    assert np.array_equal(points, start_points(start, names, 9, seed=4))  # seeded: the same starts again
    assert not np.array_equal(points[1:], start_points(start, names, 9, seed=5)[1:])
    assert np.array_equal(start_points(start, names, 1, seed=4), points[:1])
    with pytest.raises(ValueError, match="starts: need at least 1"):
        start_points(start, names, 0, seed=4)


@pytest.fixture(scope="module")
def planted(tmp_path_factory):
    """Experiments recorded from the cat set with `truth` planted, and the start set."""
    folder = tmp_path_factory.mktemp("multistart")
    start = _start_set(folder)
    truth = {"titin_exp_rate": 260.0, "ce_damping": 90.0}
    data = self_recorded_file(folder, make_model("wfm-exp", start.with_values(**truth), topology="parallel"))
    return start, load_experiments([str(data)], stim_on=1.0, stim_off=6.0), truth


def test_a_fit_says_it_converged_and_which_parameters_end_on_a_bound(planted):
    start, experiments, truth = planted
    done = fit("wfm-exp", start, experiments, topology="parallel", progress=None)
    assert done.converged and done.convergence.status in (1, 2, 3, 4)
    assert done.convergence.at_bounds == {}
    assert done.params.si("titin_exp_rate") == pytest.approx(truth["titin_exp_rate"], rel=0.02)
    # A budget that runs out is not convergence, and says so.
    cut = fit("wfm-exp", start, experiments, topology="parallel", max_evaluations=2, progress=None)
    assert not cut.converged and cut.convergence.status == 0
    # The planted damping beyond a narrowed upper bound: the fit ends on that bound and names it.
    narrowed = start.with_values(ce_damping=40.0)
    narrowed = replace(narrowed, parameters={**narrowed.parameters,
                                             "ce_damping": replace(narrowed["ce_damping"], upper=50.0)})
    held = fit("wfm-exp", narrowed, experiments, topology="parallel", progress=None)
    assert held.convergence.at_bounds == {"ce_damping": "upper"}
    assert held.params.si("ce_damping") == pytest.approx(50.0, rel=1e-3)


def test_a_value_within_1_percent_of_its_range_of_a_bound_is_on_it(planted):
    """bounds_reached: 0.5 % of the range from the upper bound is on it, 2 % is not; on a
    logarithmic coordinate (range over 20x) the share is of the log range."""
    from wfm_core.fitting import bounds_reached

    start = planted[0]
    damping = replace(start["ce_damping"], lower=0.0, upper=100.0)
    on, off = (replace(start, parameters={**start.parameters, "ce_damping": replace(damping, value=v)})
               for v in (99.5, 98.0))
    assert bounds_reached(on, ["ce_damping"]) == {"ce_damping": "upper"}
    assert bounds_reached(off, ["ce_damping"]) == {}
    wide = replace(start["ce_damping"], lower=1.0, upper=1e4)  # 4 decades: 1 % is a factor 10^0.04
    near, far = (replace(start, parameters={**start.parameters, "ce_damping": replace(wide, value=v)})
                 for v in (1.08, 1.2))
    assert bounds_reached(near, ["ce_damping"]) == {"ce_damping": "lower"}
    assert bounds_reached(far, ["ce_damping"]) == {}


def test_a_parameter_the_data_cannot_see_is_reported_unidentified(planted):
    """With the passive relaxation switched off (fraction 0), its time constant changes
    no force: the starts that reach the best cost end wherever they began in it, so it
    spreads over its range and is named unidentified, while the planted ones are not."""
    start, experiments, truth = planted
    params = dict(start.parameters)
    params["passive_relaxation_fraction"] = replace(params["passive_relaxation_fraction"], value=0.0, fit=False)
    params["passive_relaxation_time_constant"] = replace(params["passive_relaxation_time_constant"], fit=True)
    blind = replace(start, parameters=params)
    result = multistart_fit(FitProblem("wfm-exp", blind, experiments, "parallel"), starts=4, seed=2, progress=None)
    record = result.record()
    assert record["starts_within_1_percent_of_best"] >= 2
    spread = record["spread_within_1_percent_of_best"]
    assert record["unidentified"] == ["passive_relaxation_time_constant"]
    assert spread["passive_relaxation_time_constant"]["share_of_range"] > 0.1
    for name in truth:
        assert spread[name]["share_of_range"] < 0.01, name


def test_multistart_keeps_the_lowest_cost_and_gives_the_same_fit_on_a_cluster(planted):
    from wfm_core.cluster import connect

    start, experiments, truth = planted
    problem = FitProblem("wfm-exp", start, experiments, "parallel")
    inline = multistart_fit(problem, starts=3, seed=1, client=None, progress=None)
    record = inline.record()
    assert record["starts"] == 3 and record["starts_failed"] == 0
    costs = record["start_costs_N2"]
    assert inline.cost == pytest.approx(min(costs), rel=1e-8) and costs[record["best_start"]] == min(costs)
    assert record["converged"] and record["starts_converged"] >= 1
    for name, value in truth.items():
        assert inline.params.si(name) == pytest.approx(value, rel=0.02), name
    client = connect(None, 2)
    try:
        on_cluster = multistart_fit(problem, starts=3, seed=1, client=client, progress=None)
    finally:
        client.close()
    assert on_cluster.record() == record
    assert {n: on_cluster.params.si(n) for n in truth} == {n: inline.params.si(n) for n in truth}


def test_a_start_that_fails_is_recorded_and_the_others_still_fit(planted, monkeypatch):
    start, experiments, _ = planted
    import wfm_core.fitting as fitting

    real = fitting.fit

    def fails_from_low_damping(kind, params, *args, **kwargs):
        if params.si("ce_damping") < 20.0:
            raise FloatingPointError("non-finite simulated force during the fit")
        return real(kind, params, *args, **kwargs)

    monkeypatch.setattr(fitting, "fit", fails_from_low_damping)
    low = start.with_values(ce_damping=10.0)  # start 0, the set's own values, fails
    result = multistart_fit(FitProblem("wfm-exp", low, experiments, "parallel"), starts=3, seed=2, progress=None)
    record = result.record()
    assert record["start_costs_N2"][0] is None and record["starts_failed"] >= 1
    assert "0" in record["failures"] and "FloatingPointError" in record["failures"]["0"]
    assert record["best_start"] != 0
    monkeypatch.setattr(fitting, "fit", lambda *a, **k: (_ for _ in ()).throw(FloatingPointError("always")))
    with pytest.raises(ValueError, match="every one of 2 starts failed"):
        multistart_fit(FitProblem("wfm-exp", low, experiments, "parallel"), starts=2, seed=2, progress=None)


def test_wfm_fit_writes_the_convergence_record_and_evaluate_json_carries_it(tmp_path, capsys):
    start = _start_set(tmp_path)
    start_file = tmp_path / "start.yaml"
    from wfm_core.parameters import save_parameter_set

    save_parameter_set(start, start_file)
    data = self_recorded_file(tmp_path, make_model("wfm-exp", start.with_values(titin_exp_rate=260.0),
                                                    topology="parallel"))
    out = tmp_path / "fitted.yaml"
    common = ["--data", str(data), "--stim-on", "1", "--stim-off", "6"]
    assert main(["fit", "--model", "wfm-exp", "--topology", "parallel", "--params", str(start_file), *common,
                 "--out", str(out), "--starts", "2", "--workers", "1"]) == 0
    printed = capsys.readouterr().out
    assert "converged (" in printed and "2 starts:" in printed
    record = yaml.safe_load(out.read_text())["fitted"]["convergence"]
    assert record["converged"] is True and record["starts"] == 2 and record["at_bounds"] == {}
    assert {"status", "first_order_optimality", "evaluations", "jacobians", "best_start", "starts_at_best",
            "start_costs_N2", "design", "seed"} <= set(record)
    assert main(["evaluate", "--model", "wfm-exp", "--params", str(out), *common, "--json"]) == 0
    scored = json.loads(capsys.readouterr().out)
    assert scored["fit"]["converged"] is True and scored["fit"]["starts"] == 2


def test_fit_refuses_an_output_it_could_not_write_before_any_work(tmp_path, capsys):
    import time

    began = time.monotonic()
    assert main(["fit", "--model", "wfm-exp", "--out", str(tmp_path / "no" / "such" / "f.yaml")]) == 2
    assert "no such folder" in capsys.readouterr().err
    assert main(["fit", "--model", "wfm-exp", "--out", "/dev/null"]) == 2
    assert "/dev/null: exists and is a device" in capsys.readouterr().err
    assert time.monotonic() - began < 5.0  # refused at once, not after a fit
    assert main(["fit", "--model", "wfm-exp", "--out", str(tmp_path / "f.yaml"), "--starts", "0"]) == 2
    assert "--starts: need at least 1" in capsys.readouterr().err


def test_a_set_fitted_for_one_model_is_refused_for_another(capsys):
    from tests.helpers import CONFIG

    fitted = CONFIG / "parameter_sets" / "fitted" / "wfm-exp_parallel.yaml"
    assert main(["evaluate", "--model", "hill", "--params", str(fitted)]) == 2
    err = capsys.readouterr().err
    assert "fitted.model: the set was fitted for wfm-exp, not hill" in err and len(err.splitlines()) == 1


def test_cli_defaults_are_the_fitting_modules():
    import wfm_core.cli as cli
    import wfm_core.fitting as fitting

    assert (cli.DEFAULT_MAX_EVALUATIONS, cli.DEFAULT_STARTS) == (fitting.DEFAULT_MAX_EVALUATIONS,
                                                                 fitting.DEFAULT_STARTS)
