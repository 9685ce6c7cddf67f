"""The literal WFM topology's known flaw (docs/wfm_derivation.md), checked.

With a massless pulley, torque balance ties titin force to CE force, so after a stretch
on the descending limb the literal model shows force depression; the parallel variant
(titin's force reaching the pin beside the CE path) shows force enhancement."""

from __future__ import annotations

import pytest

from tests.helpers.protocols import STIM_END, cached_protocol
from wfm_core.driver import run_protocol
from wfm_core.models import make_model
from wfm_core.physics.wfm import literal_guess, titin_force

OFFSET_MM = 10.0  # starts the stretch on the descending limb of the cat soleus


def _after_stretch(model):
    """Force enhancement [N] just before deactivation, and the CE lengths [l_opt] then
    (after the stretch, in the isometric reference)."""
    protocol = cached_protocol(OFFSET_MM, 3.0)
    runs = {r.trial.id: r for r in run_protocol(model, protocol, trial_ids=["stretch", "iso_long"])}
    k = int(round((STIM_END - 0.05) / 1e-3))
    force = {tid: r.outputs["total_force"][k] for tid, r in runs.items()}
    ce = {tid: r.state_of(model, "ce_length")[k] / model.p["optimal_fiber_length"] for tid, r in runs.items()}
    return force["stretch"] - force["iso_long"], ce["stretch"], ce["iso_long"]


def test_literal_topology_depresses_force_on_descending_limb(cat_params):
    model = make_model("wfm-exp", cat_params, topology="literal")
    enhancement, ce_stretched, ce_reference = _after_stretch(model)
    # Torque balance lets the stretched titin pull the CE long, onto the descending limb...
    assert ce_stretched > max(ce_reference, cat_params.si("active_fl_plateau_end"))
    # ... where it makes less force than in the isometric reference: depression.
    assert enhancement < -0.05 * cat_params.si("max_isometric_force")


@pytest.mark.parametrize("kind", ["wfm-exp", "wfm-linear"])
def test_parallel_topology_enhances_force_on_descending_limb(cat_params, kind):
    model = make_model(kind, cat_params, topology="parallel")
    enhancement, ce_stretched, ce_reference = _after_stretch(model)
    assert min(ce_stretched, ce_reference) > cat_params.si("active_fl_plateau_end")  # descending limb
    assert enhancement > 0.03 * cat_params.si("max_isometric_force")


def test_hill_model_has_no_residual_enhancement(cat_params):
    model = make_model("hill", cat_params)
    protocol = cached_protocol(OFFSET_MM, 3.0)
    runs = {r.trial.id: r for r in run_protocol(model, protocol, trial_ids=["stretch", "iso_long"])}
    k = int(round((STIM_END - 0.05) / 1e-3))
    enhancement = runs["stretch"].outputs["total_force"][k] - runs["iso_long"].outputs["total_force"][k]
    assert abs(enhancement) < 1e-3 * cat_params.si("max_isometric_force")


@pytest.mark.parametrize("topology", ["literal", "parallel"])
def test_unbound_titin_carries_no_force(cat_params, topology):
    # Titin binds on activation only: a passive stretch leaves it unloaded.
    model = make_model("wfm-exp", cat_params, topology=topology)
    run = run_protocol(model, cached_protocol(0.0, 3.0), trial_ids=["passive"])[0]
    assert run.outputs["titin_force"].max() == 0.0
    assert run.state_of(model, "titin_bound").max() == 0.0


def test_bound_titin_outlasts_deactivation(cat_params):
    # After deactivation the stretched titin stays loaded for about titin_release_time_constant:
    # the model's passive force enhancement.
    model = make_model("wfm-exp", cat_params, topology="parallel")
    runs = {r.trial.id: r for r in run_protocol(model, cached_protocol(0.0, 3.0), trial_ids=["stretch", "passive"])}
    k = -1  # 0.5 s after deactivation
    stretched, passive = runs["stretch"].outputs, runs["passive"].outputs
    assert stretched["titin_force"][k] > 0.02 * cat_params.si("max_isometric_force")
    assert stretched["total_force"][k] > passive["total_force"][k] + stretched["titin_force"][k] * 0.5


def _titin(model, bound, stretch):
    return titin_force(bound, stretch, model.records[0], model.variant[0])[0]


def _pin_imbalance(model, u, ce, bound, rest, length):
    """K_ss (L - l_ss - X_p) - (1 + rho) F(u), X_p = (u + rho X_ce) / (1 + rho): the
    literal pin's force balance (docs/wfm_derivation.md (F), (K))."""
    p = model.p
    rho = p["titin_radius_ratio"]
    x_p = (u + rho * ce) / (1.0 + rho)
    return p["series_stiffness"] * (length - p["series_slack_length"] - x_p) - (1.0 + rho) * _titin(model, bound,
                                                                                                    u - rest)


@pytest.mark.parametrize("kind", ["wfm-linear", "wfm-exp"])
def test_literal_first_guess_is_a_newton_step_on_the_pin_balance(cat_params, kind):
    """From a balanced pin, the musculotendon lengthens by one 1 ms step at 30 mm/s with
    the CE held: for a linear titin spring one Newton step is exact, for the exponential
    one it removes nearly all of the imbalance (quadratic convergence)."""
    model = make_model(kind, cat_params, topology="literal")
    rho = model.p["titin_radius_ratio"]
    rest, bound, ce = 0.030, 0.8, 0.0425
    u_old = rest + 2e-4  # stretched titin
    balanced = model.p["series_slack_length"] + (u_old + rho * ce) / (1.0 + rho) + (
        (1.0 + rho) * _titin(model, bound, u_old - rest) / model.p["series_stiffness"])
    assert _pin_imbalance(model, u_old, ce, bound, rest, balanced) == pytest.approx(0.0, abs=1e-9)
    length = balanced + 30e-3 * 1e-3
    guess = literal_guess(bound, rest, u_old, ce, length, model.records[0], model.variant[0])
    before = abs(_pin_imbalance(model, u_old, ce, bound, rest, length))
    after = abs(_pin_imbalance(model, guess, ce, bound, rest, length))
    assert before > 0.1  # N: the guess has work to do
    assert after < (1e-9 if kind == "wfm-linear" else 1e-2) * before
