"""`wfm fit` recovers known parameters from data the model itself produced."""

from __future__ import annotations

import pytest
import yaml

from tests.conftest import CAT
from tests.test_evaluation import _self_recorded_file
from wfm_core.evaluation import load_experiments
from wfm_core.fitting import Coordinate, fit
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
    data = _self_recorded_file(tmp_path, true_model)
    experiments = load_experiments([str(data)], stim_on=1.0, stim_off=6.0)
    result = fit("wfm-exp", start, experiments, topology="parallel", dt=1e-3, max_evaluations=30, progress=None)
    for name, value in truth.items():
        assert result.params.si(name) == pytest.approx(value, rel=0.02), name
    assert result.rms_N < 0.05
    # Parameters not marked free keep their values.
    assert result.params.si("series_stiffness") == start.si("series_stiffness")


def test_fit_refuses_a_set_with_nothing_free(tmp_path):
    doc = yaml.safe_load(CAT.read_text())
    for entry in doc["parameters"].values():
        entry["fit"] = False
    pset = parameter_set_from_document(doc, "nothing_free.yaml")
    with pytest.raises(ValueError, match="nothing_free.yaml: no parameter of model 'hill' is marked fit: true"):
        fit("hill", pset, [], progress=None)


def test_cat_set_loads(cat_params):
    assert load_parameter_set(CAT).name == cat_params.name
