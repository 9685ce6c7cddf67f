"""A parameter set scaled to a muscle: the set's own muscle gives the set back, and a
muscle that is the set drawn larger has every force scaled by its peak force."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import CONFIG
from wfm_core.bodies.architecture import MuscleArchitecture
from wfm_core.bodies.scaling import per_muscle_overrides, scale_factors, scale_parameter_set, scaled_values
from wfm_core.driver import simulate
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set

FITTED = CONFIG / "parameter_sets" / "fitted"
SETS = [("wfm-exp", "wfm-exp_parallel"), ("wfm-linear", "wfm-linear_parallel"), ("hill", "hill"),
        ("series-titin", "series-titin")]


def own_muscle(pset) -> MuscleArchitecture:
    return MuscleArchitecture("own", pset.si("max_isometric_force"), pset.si("optimal_fiber_length"),
                              pset.si("tendon_slack_length"), pset.si("pennation_angle_at_optimal"), source="the set")


@pytest.mark.parametrize("kind,name", SETS)
def test_the_sets_own_muscle_gives_the_set_back(kind, name):
    pset = load_parameter_set(FITTED / f"{name}.yaml")
    scaled = scale_parameter_set(pset, own_muscle(pset))
    for key, param in pset.parameters.items():
        assert scaled.si(key) == pytest.approx(param.value, rel=1e-14), key
        assert scaled[key].lower == pytest.approx(param.lower, rel=1e-14)
    assert scale_factors(pset, own_muscle(pset)) == pytest.approx((1.0, 1.0, 1.0))


@pytest.mark.parametrize("kind,name", SETS)
def test_a_muscle_drawn_larger_has_every_force_scaled(kind, name):
    """A muscle with 37x the peak force and every length 2.5x (fibre and tendon alike) is
    the set at another scale: through the same stretch, sL times longer, at the same
    times, its titin, CE and total force are 37x the set's (to the solver's tolerance)."""
    pset = load_parameter_set(FITTED / f"{name}.yaml")
    s_force, s_length = 37.0, 2.5
    big = MuscleArchitecture("big", s_force * pset.si("max_isometric_force"),
                             s_length * pset.si("optimal_fiber_length"),
                             s_length * pset.si("tendon_slack_length"), pset.si("pennation_angle_at_optimal"),
                             source="drawn larger")
    values = scaled_values(pset, big)
    assert values["reference_length"] == pytest.approx(s_length * pset.si("reference_length"), rel=1e-12)
    small = make_model(kind, pset)
    large = make_model(kind, pset, overrides=per_muscle_overrides(pset, [big], small.required_parameters))
    dt = 1e-3
    time = np.arange(0.0, 4.0, dt)
    activation = np.where((time > 0.2) & (time < 3.0), 1.0, 0.0)
    ref = pset.si("reference_length")
    length = ref + np.clip((time - 1.0) * 3e-3, 0.0, 6e-3)  # a 6 mm stretch at 3 mm/s
    a = small_run = simulate(small, time, activation, length)
    b = simulate(large, time, activation, s_length * length)
    assert small_run.outputs["total_force"].max() > 5.0
    for key in ("total_force", "titin_force", "ce_force"):
        np.testing.assert_allclose(b.outputs[key], s_force * a.outputs[key], rtol=1e-6,
                                   atol=1e-8 * s_force * pset.si("max_isometric_force"), err_msg=key)


def test_a_body_tendon_keeps_its_strain_at_peak_force():
    """A tendon twice the set's (relative to the fibre) keeps the set's strain at peak
    force: the series spring's stiffness scales with sF / sT, not sF / sL."""
    pset = load_parameter_set(FITTED / "wfm-exp_parallel.yaml")
    muscle = MuscleArchitecture("long tendon", 600.0, 0.12, 0.27, 0.0, source="biceps-like")
    values = scaled_values(pset, muscle)
    strain_set = pset.si("max_isometric_force") / pset.si("series_stiffness") / pset.si("series_slack_length")
    strain_body = values["max_isometric_force"] / values["series_stiffness"] / values["series_slack_length"]
    assert strain_body == pytest.approx(strain_set, rel=1e-12)
    assert values["series_slack_length"] == values["tendon_slack_length"] == 0.27
    assert values["pennation_angle_at_optimal"] == 0.0
    # Time constants are kept, and a mass scales as a stiffness would (sF / sL).
    s_force, s_length, _ = scale_factors(pset, muscle)
    assert values["activation_time_constant"] == pset.si("activation_time_constant")
    assert values["titin_exp_rate"] == pytest.approx(pset.si("titin_exp_rate") / s_length)
    assert values["ce_damping"] == pytest.approx(pset.si("ce_damping") * s_force / s_length)


def test_a_stiffening_body_tendon_keeps_its_strain_at_every_force(cat_params):
    """The stiffening series element (stiffness K_0 + beta F up to K_ss) on a tendon of
    another length and a muscle of another strength: at each fraction of peak force its
    strain (extension over slack length) is the set's."""
    import math

    from wfm_core.physics.curves import stiffening_tendon

    pset = cat_params.with_options(wfm_series_element="stiffening_tendon")
    muscle = MuscleArchitecture("long tendon", 600.0, 0.12, 0.27, 0.0, source="biceps-like")
    values = scaled_values(pset, muscle)

    def strain_at(v, share):
        toe = math.log(v["series_stiffness"] / v["series_slack_stiffness"]) / v["series_stiffness_per_force"]
        lo, hi = 0.0, v["series_slack_length"]
        for _ in range(200):  # bisection on the increasing force law
            mid = 0.5 * (lo + hi)
            force = stiffening_tendon(mid, v["series_slack_stiffness"], v["series_stiffness_per_force"], toe,
                                      v["series_stiffness"])[0]
            lo, hi = (mid, hi) if force < share * v["max_isometric_force"] else (lo, mid)
        return lo / v["series_slack_length"]

    own = {name: pset.si(name) for name in ("series_stiffness", "series_slack_stiffness",
                                            "series_stiffness_per_force", "series_slack_length",
                                            "max_isometric_force")}
    for share in (0.05, 0.5, 1.0, 1.8):
        assert strain_at(values, share) == pytest.approx(strain_at(own, share), rel=1e-9)
