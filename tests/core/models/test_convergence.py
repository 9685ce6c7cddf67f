"""The real-time stepper converges to a tight-tolerance scipy reference (first order).

Measured errors (max |F_step - F_ref| over the ramp_stretch 'stretch' trial, cat soleus
starting values; printed by `pytest -s tests/core/models/test_convergence.py`) are in docs/models.md.
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import CONFIG, VARIANT_IDS, VARIANTS
from wfm_core.driver import run_protocol
from wfm_core.models import make_model
from wfm_core.protocols import load_protocol
from wfm_core.reference import reference_trial

PROTOCOL = load_protocol(CONFIG / "protocols" / "ramp_stretch.yaml")


TRIAL = PROTOCOL.trial("stretch")
T_EVAL = np.arange(0.0, TRIAL.duration + 1e-9, 0.01)
FROM_THE_RAMP = T_EVAL >= TRIAL.ramp_intervals()[0][0]


def _reference(model):
    return reference_trial(model, TRIAL, T_EVAL, rtol=1e-7)["total_force"]


def _check_first_order(model, label, window=slice(None)):
    """The step's largest error against the reference within `window` of T_EVAL, at 1
    and 0.1 ms: small against f_o, and ten times smaller at the ten times smaller step
    (backward Euler is first order)."""
    reference = _reference(model)
    errors = {}
    for dt in (1e-3, 1e-4):
        run = run_protocol(model, PROTOCOL, dt=dt, trial_ids=["stretch"])[0]
        sampled = run.outputs["total_force"][np.round(T_EVAL / dt).astype(int)]
        errors[dt] = float(np.abs(sampled - reference)[window].max())
    f_max = model.p["max_isometric_force"]
    print(f"\n{label}: max error {errors[1e-3]:.4f} N at 1 ms, {errors[1e-4]:.5f} N at 0.1 ms (f_o {f_max:g} N)")
    assert errors[1e-3] < 0.02 * f_max
    assert errors[1e-4] < 0.002 * f_max
    assert 5.0 < errors[1e-3] / errors[1e-4] < 20.0
    return reference


@pytest.mark.parametrize(("kind", "topology"), VARIANTS, ids=VARIANT_IDS)
def test_fixed_step_converges_to_reference(cat_params, kind, topology):
    _check_first_order(make_model(kind, cat_params, topology=topology), f"{kind} {topology or ''}")


# Each hold mechanism engaged on the ramp_stretch protocol (its 2 mm stretch loads
# titin to about 0.4 N; the slip force is below that), the muscle started 6 mm longer
# than the cat set's reference so that the stretch is on the descending limb.
ENGAGED = {"titin_slip": {"titin_slip_force": 0.2}, "titin_activation": {"titin_activation_stiffening": 2.0},
           "ce_memory": {"ce_memory_gain": 2.0, "ce_memory_max": 0.3, "ce_memory_time_constant": 1.0},
           "nonuniformity": {"nonuniformity_gain": 0.5, "nonuniformity_max": 0.05,
                             "nonuniformity_recovery_time_constant": 0.3},
           "titin_slow_pool": {"titin_slow_pool_share": 0.5, "titin_slow_pool_release_time_constant": 20.0,
                               "titin_release_time_constant": 0.5},
           # titin's 0.4 N is about a third of this capacity (0.05 max_isometric_force)
           "ce_memory+shared_capacity": {"ce_memory_gain": 5.0, "ce_memory_max": 0.05, "ce_memory_time_constant": 1.0},
           # a compliant series element: the CE shortens past titin's rest as force rises
           "titin_winding": {"series_stiffness": 2000.0}}  # [N/m]
DESCENDING_LIMB_OFFSET = 6e-3  # m


@pytest.mark.parametrize("mechanism", ENGAGED)
def test_fixed_step_with_a_hold_mechanism_converges_to_reference(cat_params, mechanism):
    """The step and the continuous form (`rates`) of each hold mechanism agree, from the
    ramp's start on (where the mechanism acts, and differs from the plain model)."""
    longer = {"reference_length": cat_params.si("reference_length") + DESCENDING_LIMB_OFFSET}
    model = make_model("wfm-exp", cat_params.with_options(wfm_hold_mechanism=mechanism),
                       overrides={**ENGAGED[mechanism], **longer})
    reference = _check_first_order(model, f"wfm-exp parallel {mechanism}, from the ramp on", FROM_THE_RAMP)
    plain = _reference(make_model("wfm-exp", cat_params, overrides=longer))
    assert np.abs(reference - plain).max() > 0.05


def test_fixed_step_of_the_pevk_binding_series_titin_converges_to_reference(cat_params):
    """The series-titin model's pevk_binding variant: the step and its continuous form
    agree from the ramp's start on (the stretch loads the bound titin: it differs from
    the paper's model)."""
    model = make_model("series-titin", cat_params.with_options(series_titin_variant="pevk_binding"))
    reference = _check_first_order(model, "series-titin pevk_binding, from the ramp on", FROM_THE_RAMP)
    assert np.abs(reference - _reference(make_model("series-titin", cat_params))).max() > 0.05
