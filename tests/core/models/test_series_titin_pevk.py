"""The series-titin model's variants (options.series_titin_variant, docs/models.md): as
written its unique equilibrium leaves no force enhancement after a stretch; with
pevk_binding, titin bound to actin on activation keeps the stretch the filaments'
sliding gives it."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.protocols import protocol_for
from wfm_core.driver import run_protocol
from wfm_core.models import make_model
from wfm_core.validation import hold_predictions

DT = 1e-3


def _model(cat_params, variant="as_written", **overrides):
    return make_model("series-titin", cat_params.with_options(series_titin_variant=variant),
                      overrides=overrides or None)


def _runs(model):
    return {r.trial.id: r for r in run_protocol(model, protocol_for(model), dt=DT)}


def _enhancement(model, hl_protocol):
    """FE [N] 5 s after the 9 mm ramp of Herzog & Leonard's trial 7A/50, and PFE 2 s after
    deactivation (validation.hold_predictions)."""
    p = hold_predictions(model, hl_protocol, HL_HOLD_S, (HL_HOLD_S,))
    return p["fe_N"][0], p["pfe_N"][0]


HL_HOLD_S = 5.0  # the recordings' own hold [s]


@pytest.fixture(scope="module")
def as_written(cat_params):
    return _runs(_model(cat_params))


@pytest.fixture(scope="module")
def bound(cat_params):
    model = _model(cat_params, "pevk_binding")
    return model, _runs(model)


def test_as_written_a_stretch_leaves_no_enhancement(cat_params, hl_protocol):
    fe, pfe = _enhancement(_model(cat_params), hl_protocol)
    assert abs(fe) < 0.05 and abs(pfe) < 0.1


def test_pevk_binding_gives_force_enhancement_and_passive_force_enhancement(cat_params, hl_protocol):
    fe, pfe = _enhancement(_model(cat_params, "pevk_binding"), hl_protocol)
    assert fe > 0.5 and pfe > 0.5


def test_bound_titin_never_pushes_and_binds_only_when_activated(bound, as_written):
    model, runs = bound
    for trial, run in runs.items():
        x_m, x_n, rest = (run.state_of(model, n) for n in ("fiber_length", "titin_length", "pevk_rest"))
        assert np.all(x_m - x_n - rest >= -1e-15), trial
    # A passive stretch binds nothing: the forces are the paper's model's, to the last bit.
    assert np.all(runs["passive"].state_of(model, "pevk_bound") == 0.0)
    for name, force in runs["passive"].outputs.items():
        np.testing.assert_array_equal(force, as_written["passive"].outputs[name], err_msg=name)


def test_passive_force_enhancement_lasts_as_long_as_the_bond(cat_params, hl_protocol):
    pfe = {tau: _enhancement(_model(cat_params, "pevk_binding", pevk_release_time_constant=tau), hl_protocol)[1]
           for tau in (0.05, 50.0)}
    assert pfe[50.0] > 0.5 and abs(pfe[0.05]) < 0.1 * pfe[50.0]


def test_the_variant_adds_its_parameters_and_an_unknown_one_is_refused(cat_params):
    added = set(_model(cat_params, "pevk_binding").required_parameters) - set(_model(cat_params).required_parameters)
    assert added == {"pevk_stiffness", "pevk_release_time_constant"}
    with pytest.raises(ValueError, match="options.series_titin_variant: 'vexat' is not one of"):
        _model(cat_params, "vexat")
