"""`wfm fit` recovers known parameters from data the model itself produced."""

from __future__ import annotations

import json

import pytest
import yaml

from tests.helpers import CAT
from tests.helpers.recordings import self_recorded_file
from wfm_core.cli import main
from wfm_core.evaluation import load_experiments
from wfm_core.fitting import STRENGTH, Coordinate, calibrate_strength, fit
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
