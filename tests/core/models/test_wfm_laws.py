"""The WFM's constitutive choices beyond the paper (docs/wfm_derivation.md): the CE's
velocity law (options.wfm_ce_law), the bound titin's rest coordinate, and the passive
element's stress relaxation."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.protocols import RAMP_END, RAMP_START, STIM_END, protocol_for
from wfm_core.driver import run_protocol, simulate
from wfm_core.models import make_model
from wfm_core.physics.curves import force_velocity, saturating_force_velocity
from wfm_core.physics.wfm import passive_elastic


def _curve(v_norm):
    return saturating_force_velocity(float(v_norm), 0.25, 20.0, 1.5)


def test_saturating_force_velocity_starts_at_its_slope_and_levels_off():
    assert _curve(0.0)[0] == 1.0
    assert _curve(1e-9)[1] == pytest.approx(20.0, rel=1e-6)
    assert _curve(0.1)[0] == pytest.approx(1.0 + 0.5 * 0.1 / (0.1 + 0.5 / 20.0))
    assert _curve(1e3)[0] == pytest.approx(1.5, abs=1e-4)  # levels off at eccentric_max
    # Shortening: Hill's hyperbola, as the linear-eccentric curve has it.
    for v in np.linspace(-1.2, 0.0, 13):
        assert _curve(v)[0] == force_velocity(float(v), 0.25, 20.0)[0]
    # The derivative is the curve's slope (central differences, away from v = 0 and v_max).
    h = 1e-7
    for v in (-0.7, -0.2, 0.01, 0.3, 2.0):
        assert _curve(v)[1] == pytest.approx((_curve(v + h)[0] - _curve(v - h)[0]) / (2 * h), rel=1e-6)


def test_a_maximum_at_or_below_isometric_is_refused(tmp_path):
    from tests.helpers import CAT
    from wfm_core.parameters import ParameterFileError, load_parameter_set
    from wfm_core.safe_io import dump_yaml, load_yaml

    doc = load_yaml(CAT)
    doc["parameters"]["fv_eccentric_max"].update(value=1.0, bounds=[1.0, 2.0])
    path = tmp_path / "flat.yaml"
    path.write_text(dump_yaml(doc))
    with pytest.raises(ParameterFileError, match=r"fv_eccentric_max.bounds: .* leaves the physical range \(1, inf\]"):
        load_parameter_set(path)


def test_an_unknown_ce_law_is_refused_naming_the_option(cat_params):
    with pytest.raises(ValueError, match="options.wfm_ce_law: 'spring'"):
        make_model("wfm-exp", cat_params.with_options(wfm_ce_law="spring"))


def test_the_force_velocity_law_adds_its_parameters(cat_params):
    damper = make_model("wfm-exp", cat_params.with_options(wfm_ce_law="damper"))
    hill_like = make_model("wfm-exp", cat_params.with_options(wfm_ce_law="force_velocity"))
    added = set(hill_like.required_parameters) - set(damper.required_parameters)
    assert added == {"max_contraction_velocity", "fv_curvature", "fv_eccentric_slope", "fv_eccentric_max"}


@pytest.mark.parametrize("topology", ["parallel", "literal"])
@pytest.mark.parametrize("speed", [3e-3, 27e-3])
def test_lengthening_force_of_the_force_velocity_ce_is_bounded(cat_params, topology, speed):
    """During an active stretch at a Herzog & Leonard speed (3 or 27 mm/s) the
    force-velocity CE carries more than its isometric force, and its velocity-dependent
    part (beside the damper's C_pd v) never exceeds (f_ecc - 1) of the active force,
    however fast the stretch: the lengthening force levels off where a damper's grows
    with speed without limit."""
    model = make_model("wfm-exp", cat_params.with_options(wfm_ce_law="force_velocity"), topology=topology)
    t = np.arange(0.0, 2.0, 1e-3)
    ref = model.p["reference_length"]
    run = simulate(model, t, np.ones_like(t), ref + speed * np.clip(t - 1.0, 0.0, 0.3))
    ce_velocity = np.diff(run.state[:, model.state_index("ce_length"), 0]) / 1e-3
    velocity_part = run.outputs["ce_force_damping"][1:, 0] - model.p["ce_damping"] * ce_velocity
    active = run.outputs["ce_force_active"][1:, 0]
    ramp = slice(1000, 1300)
    assert np.all(velocity_part[ramp] <= (model.p["fv_eccentric_max"] - 1.0) * active[ramp] + 1e-3)
    assert np.mean(velocity_part[ramp]) > 0.01 * model.p["max_isometric_force"]


@pytest.mark.parametrize("topology", ["parallel", "literal"])
def test_bound_titin_keeps_its_rest_length_through_the_hold_and_release(cat_params, mouse_params, topology):
    """Titin binds at activation and keeps that rest coordinate: through the stretch, the
    hold and after deactivation, while it lets go (only binding moves it)."""
    pset = cat_params if topology == "parallel" else mouse_params
    model = make_model("wfm-exp", pset, topology=topology)
    run = {r.trial.id: r for r in run_protocol(model, protocol_for(model), trial_ids=["stretch"])}["stretch"]
    rest, bound = run.state_of(model, "titin_rest"), run.state_of(model, "titin_bound")
    k_bound = int(np.argmax(bound > 0.999))  # bound, shortly after stimulation starts
    k_off = int(STIM_END / 1e-3) + 1
    assert bound[-1] < bound[k_off]  # titin is letting go
    # While bound, only the last 0.1 % to bind moves the rest coordinate (towards the
    # filament, by its share): at most 1e-3 of the largest gap.
    gap = np.max(np.abs(run.state_of(model, "ce_length" if topology == "parallel" else "titin_stretch")[k_bound:]
                        - (rest[k_bound:] if topology == "parallel" else 0.0)))
    assert np.max(np.abs(rest[k_bound:k_off] - rest[k_bound])) <= 1e-3 * gap
    # Release takes nothing with it: after deactivation the rest coordinate stands still.
    falling = np.flatnonzero(np.diff(bound) < 0)
    assert falling[0] >= k_off - 1
    np.testing.assert_array_equal(rest[falling[0]:], rest[falling[0]])
    # The stretch happened while it was bound: titin ends stretched.
    assert run.state_of(model, "titin_stretch")[int((RAMP_END + 0.1) / 1e-3)] > run.state_of(
        model, "titin_stretch")[int((RAMP_START - 0.1) / 1e-3)]


def test_passive_force_relaxes_by_its_fraction_with_its_time_constant(cat_params):
    """A passive muscle stretched quickly and held: F_pe(L) at once, then an exponential
    approach to (1 - g) F_pe(L) with time constant tau_r (exact in the step)."""
    g, tau = 0.3, 0.5
    model = make_model("wfm-exp", cat_params, overrides={"passive_relaxation_fraction": g,
                                                         "passive_relaxation_time_constant": tau})
    dt = 1e-3
    t = np.arange(0.0, 3.0, dt)
    ref = model.p["reference_length"]
    stretched = ref + 9e-3
    length = np.where(t < 0.5, ref, stretched)
    run = simulate(model, t, np.zeros_like(t), length)
    passive = run.outputs["passive_force"][:, 0]
    elastic = passive_elastic(stretched, model.records[0])
    assert elastic > 0.1  # the stretch loads the passive element [N]
    k0 = int(0.5 / dt)
    w_before = passive_elastic(ref, model.records[0])
    for k in (k0, k0 + 500, k0 + 2000):
        w = elastic + (w_before - elastic) * np.exp(-(k - k0 + 1) * dt / tau)
        assert passive[k] == pytest.approx(elastic - g * w, rel=1e-9)
    assert passive[-1] == pytest.approx((1.0 - g) * elastic, rel=0.01)
    # Relaxation lowers the total force by the same amount (no titin bound, a = 0), once
    # the damper's transient of the length step (C_pd / K_ss, a few ms) has gone.
    k = k0 + 100
    assert run.outputs["total_force"][k, 0] - run.outputs["total_force"][-1, 0] == pytest.approx(
        passive[k] - passive[-1], abs=1e-6)
