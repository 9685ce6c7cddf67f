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


@pytest.mark.parametrize(("kind", "topology"), VARIANTS, ids=VARIANT_IDS)
def test_fixed_step_converges_to_reference(cat_params, kind, topology):
    model = make_model(kind, cat_params, topology=topology)
    trial = PROTOCOL.trial("stretch")
    t_eval = np.arange(0.0, trial.duration + 1e-9, 0.01)
    reference = reference_trial(model, trial, t_eval, rtol=1e-7)["total_force"]
    errors = {}
    for dt in (1e-3, 1e-4):
        run = run_protocol(model, PROTOCOL, dt=dt, trial_ids=["stretch"])[0]
        sampled = run.outputs["total_force"][np.round(t_eval / dt).astype(int)]
        errors[dt] = float(np.abs(sampled - reference).max())
    f_max = model.p["max_isometric_force"]
    print(f"\n{kind} {topology or ''}: max error {errors[1e-3]:.4f} N at 1 ms, {errors[1e-4]:.5f} N at 0.1 ms "
          f"(f_o {f_max:g} N)")
    assert errors[1e-3] < 0.02 * f_max
    assert errors[1e-4] < 0.002 * f_max
    # Backward Euler is first order: ten times smaller step, about ten times smaller error.
    assert 5.0 < errors[1e-3] / errors[1e-4] < 20.0
