"""The damper across the stiffening tendon (options.wfm_series_element =
damped_viscoelastic_tendon): its coefficient is the tendon's stiffness times
series_damping_time_constant, Kirsch et al. 1994's B / K. It makes the muscle's damping
B follow Kirsch's and its gain rise with frequency where an elastic element caps it;
the step agrees with the continuous form (which reads the length's rate); the muscle
never pushes, however fast it is shortened."""

from __future__ import annotations

import math

import numpy as np
import pytest

from tests.core.models.test_convergence import FROM_THE_RAMP, _check_first_order, _reference
from tests.core.models.test_viscoelastic_tendon import excursion
from wfm_core.impedance import fig3_rows, impedance, kirsch_damping_time_constant
from wfm_core.models import make_model
from wfm_core.physics import wfm as physics
from wfm_core.resources import KIRSCH_DIR

DAMPED = {"wfm_series_element": "damped_viscoelastic_tendon"}
UNDAMPED = {"wfm_series_element": "viscoelastic_tendon"}


def _model(cat_params, options=DAMPED, **values):
    return make_model("wfm-linear", cat_params.with_options(**options), overrides=values or None,
                      topology="parallel")


def test_the_time_constant_is_kirschs_damping_over_stiffness(cat_params):
    """The starting set's value is what its source says: the least-squares B / K over
    Fig. 12's soleus points, 7.9 ms (B / K at single forces: 7.2-10.6 ms)."""
    tau = kirsch_damping_time_constant(KIRSCH_DIR)
    assert 7e-3 < tau < 9e-3
    assert cat_params.si("series_damping_time_constant") == pytest.approx(tau, rel=1e-3)
    assert not cat_params["series_damping_time_constant"].fit


def test_the_damper_bears_the_rate_of_the_tendons_extension(cat_params):
    """A step that extends the taut tendon by de in dt: the series force exceeds the
    undamped one by tau_d k_t(e_old) de / dt (backward Euler, the coefficient at the
    step's start), and nothing once the tendon is held."""
    model = _model(cat_params)
    q = model.records[0]
    e_old, de, dt = 1e-3, 1e-5, 1e-3
    damper = physics.damper_per_step(e_old, dt, q, model.variant)
    force, slope = physics.damped_tendon(e_old + de, e_old, damper, q)
    tendon, k_t = physics.tendon_continued(e_old + de, q)
    k_old = physics.tendon_continued(e_old, q)[1]
    assert force - tendon == pytest.approx(q["series_damping_time_constant"] * k_old * de / dt, rel=1e-12)
    assert slope == pytest.approx(k_t + damper, rel=1e-12)
    assert physics.damped_tendon(e_old, e_old, damper, q)[0] == physics.tendon_continued(e_old, q)[0]
    undamped = _model(cat_params, UNDAMPED)
    assert physics.damper_per_step(e_old, dt, undamped.records[0], undamped.variant) == 0.0


def test_fixed_step_with_the_damper_converges_to_reference(cat_params):
    """The step and the continuous form, in which the damper turns the length's rate into
    force (`derivatives(..., length_rate)`), agree from the ramp on; with a damper 20
    times Kirsch's the force differs from the undamped one's."""
    tau = 20 * cat_params.si("series_damping_time_constant")
    reference = _check_first_order(_model(cat_params, series_damping_time_constant=tau),
                                   "wfm-linear parallel damped_viscoelastic_tendon, from the ramp on", FROM_THE_RAMP)
    plain = _reference(_model(cat_params, UNDAMPED))
    assert np.abs(reference - plain).max() > 0.05


def test_the_damper_gives_the_muscle_kirschs_damping_and_a_rising_gain(cat_params):
    """Kirsch's perturbation (0.8 mm, 90 Hz) at 5 N: B is several times the undamped
    path's and within a factor of two of Fig. 12's 0.020 N s/mm; Fig. 3's gain at 1.6 mm
    rises from 30 to 90 Hz with the damper (Kirsch's: 4.3 to 6.4 N/mm) and stays flat
    within 10 % without it (an elastic path caps it at its stiffness)."""
    damped, undamped = _model(cat_params), _model(cat_params, UNDAMPED)
    b_damped = impedance(damped, 5.0, 0.8e-3, 90.0).damping_Ns_per_mm
    b_undamped = impedance(undamped, 5.0, 0.8e-3, 90.0).damping_Ns_per_mm
    assert b_damped > 3.0 * b_undamped
    assert 0.010 < b_damped < 0.040

    def gains(model):
        row = next(r for r in fig3_rows(model, KIRSCH_DIR) if r["bandwidth_hz"] == 90.0)
        at = dict(zip(row["frequencies_hz"], row["gain_N_per_mm"]))
        return at[30.0], at[90.0]

    low, high = gains(damped)
    assert high > 1.5 * low
    low, high = gains(undamped)
    assert abs(high / low - 1.0) < 0.1


def test_the_muscle_never_pushes_however_fast_it_shortens(cat_params):
    """Out to 0.15 m and back at half activation, then 10 mm of shortening in 5 ms (2 m/s,
    where the damper alone would bear -tau_d k_t 2 m/s): the series force stays >= 0,
    in the step and in the outputs at every length, and the state stays finite."""
    model = _model(cat_params)
    ref = float(model.p["reference_length"])
    dt = 1e-3
    length = excursion(ref, dt, 0.005)
    state = model.initial_state(0.5, ref)
    damper = model.state_index("series_damper_force")
    lowest, most_negative_damper = math.inf, 0.0
    for k in range(length.size):
        state = model.step(state, 0.5, length[k], dt)
        lowest = min(lowest, float(np.min(model.outputs(state, length[k])["series_force"])))
        most_negative_damper = min(most_negative_damper, float(state[damper, 0]))
    assert lowest >= 0.0
    assert most_negative_damper < 0.0  # the damper did bear the shortening's rate
    assert np.isfinite(state).all()
