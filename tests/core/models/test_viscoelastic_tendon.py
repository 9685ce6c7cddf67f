"""The viscoelastic series element (options.wfm_series_element = viscoelastic_tendon): the
stiffening tendon in series with a Kelvin-Voigt element (stiffness k, time constant tau).
A fast change of length meets the tendon alone, a slow one the two in series; the step
agrees with the continuous form; the element's extension stays >= 0 and the muscle
never pushes."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.core.models.test_convergence import FROM_THE_RAMP, _check_first_order, _reference
from wfm_core.impedance import impedance
from wfm_core.models import make_model
from wfm_core.physics import wfm as physics

ELEMENT = {"wfm_series_element": "viscoelastic_tendon"}


def _model(cat_params, **values):
    return make_model("wfm-linear", cat_params.with_options(**ELEMENT), overrides=values or None,
                      topology="parallel")


def test_the_path_is_the_tendon_at_once_and_the_two_in_series_when_held(cat_params):
    """A span held from slack: the first short step's stiffness is the tendon's (the
    damper does not move yet); held long, the element's spring shares the span and the
    path's force is the tendon's and the element's in series, k y = F_tendon(span - y)."""
    model = _model(cat_params)
    q, variant = model.records[0], model.variant
    span = q["series_slack_length"] + 2e-3
    _f, stiffness, y = physics.series_path_step(span, 0.0, 1e-6, q, variant)
    tendon = physics.series_spring(span - y, q, variant)[1]
    assert y < 1e-6 and stiffness == pytest.approx(tendon, rel=0.01)
    y = 0.0
    for _ in range(200):  # 200 steps of tau / 10: 20 time constants
        f, stiffness, y = physics.series_path_step(span, y, q["series_viscous_time_constant"] / 10, q, variant)
    k = q["series_viscous_stiffness"]
    assert f == pytest.approx(k * y, rel=1e-6) and y > 0.0
    assert f == pytest.approx(physics.series_spring(span - y, q, variant)[0], rel=1e-9)


def test_without_the_element_the_path_is_the_tendon_itself(cat_params):
    model = make_model("wfm-linear", cat_params.with_options(wfm_series_element="stiffening_tendon"),
                       topology="parallel")
    q, variant = model.records[0], model.variant
    span = q["series_slack_length"] + 1e-3
    assert physics.series_path_step(span, 0.0, 1e-3, q, variant) == (*physics.series_spring(span, q, variant), 0.0)


def test_the_muscle_is_stiffer_at_faster_perturbations_than_with_the_tendon_alone(cat_params):
    """Kirsch's perturbation at 5 N, 0.8 mm: K at 90 Hz over K at 15 Hz grows with the
    element (it is stiff to the fast band, compliant to the slow), and every K lies below
    the tendon alone's (the element adds compliance)."""
    tendon = make_model("wfm-linear", cat_params.with_options(wfm_series_element="stiffening_tendon"),
                        topology="parallel")
    viscous = _model(cat_params)
    k_tendon, k_viscous = ([impedance(m, 5.0, 0.8e-3, band).stiffness_N_per_mm for band in (15.0, 90.0)]
                           for m in (tendon, viscous))
    assert k_viscous[1] / k_viscous[0] > k_tendon[1] / k_tendon[0]
    assert all(v < t for v, t in zip(k_viscous, k_tendon))


def test_fixed_step_with_the_viscoelastic_element_converges_to_reference(cat_params):
    """The step (backward Euler with the element's extension solved in each residual) and
    the continuous form agree, from the ramp on, and the element changes the force."""
    model = _model(cat_params)
    reference = _check_first_order(model, "wfm-linear parallel viscoelastic_tendon, from the ramp on",
                                   FROM_THE_RAMP)
    plain = _reference(make_model("wfm-linear", cat_params.with_options(wfm_series_element="stiffening_tendon"),
                                  topology="parallel"))
    assert np.abs(reference - plain).max() > 0.05


def excursion(ref: float, dt: float, shortening_s: float) -> np.ndarray:
    """Lengths [m] every dt [s] for 5 s from `ref` [m]: out to 0.15 m from 1 to 2 s, back,
    and at 3 s 10 mm shorter within `shortening_s` [s], held there."""
    n = int(round(5.0 / dt))
    length = np.full(n, ref)
    length[int(1.0 / dt):int(2.0 / dt)] = 0.15
    start, end = int(3.0 / dt), int(round((3.0 + shortening_s) / dt))
    length[start:end] = np.linspace(ref, ref - 0.01, end - start)
    length[end:] = ref - 0.01
    return length


def test_the_element_stays_extended_and_the_muscle_never_pushes(cat_params):
    """Out to 0.15 m and back at half activation, then a quick shortening: the element's
    extension stays >= 0 and the series force >= 0."""
    model = _model(cat_params)
    ref = float(model.p["reference_length"])
    dt = 1e-3
    length = excursion(ref, dt, 0.05)
    state = model.initial_state(0.5, ref)
    row = model.state_index("series_viscous_extension")
    lowest, least_extension = math.inf, math.inf
    for k in range(length.size):
        state = model.step(state, 0.5, length[k], dt)
        lowest = min(lowest, float(np.min(model.outputs(state, length[k])["series_force"])))
        least_extension = min(least_extension, float(state[row, 0]))
    assert lowest >= 0.0 and least_extension >= 0.0
    assert np.isfinite(state).all()
