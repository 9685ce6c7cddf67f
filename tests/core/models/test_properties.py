"""Property-based (hypothesis): any parameter set inside the declared bounds and any
finite input trajectory (activation steps and ramps, fast length changes out to the
ends of the length envelope) gives finite outputs, titin that never pushes, and no
exception; and a value outside its bounds is refused when the file is loaded."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.helpers import CAT, VARIANT_IDS, VARIANTS, params_for
from wfm_core.models import make_model
from wfm_core.parameters import ParameterFileError, load_parameter_set
from wfm_core.physics.muscle import LENGTH_ENVELOPE, check_active_force_length
from wfm_core.safe_io import dump_yaml  # noqa: E402
from wfm_core.units import from_si

FL_KEYS = ("active_fl_zero_short", "active_fl_shallow_start", "active_fl_plateau_start",
           "active_fl_plateau_end", "active_fl_zero_long", "active_fl_shallow_slope")
N_STEPS = 120
SETTINGS = settings(max_examples=30, deadline=None, derandomize=True, database=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])


@st.composite
def in_bounds_values(draw, pset, keys):
    """One value per key, anywhere in the declared bounds (log-uniform on wide ranges)."""
    values = {}
    for key in keys:
        p = pset[key]
        u = draw(st.floats(0.0, 1.0))
        if p.lower > 0 and p.upper / p.lower > 20:
            x = float(np.exp(np.log(p.lower) + u * (np.log(p.upper) - np.log(p.lower))))
        else:
            x = p.lower + u * (p.upper - p.lower)
        values[key] = min(max(x, p.lower), p.upper)  # rounding must not step outside
    return values


@st.composite
def trajectories(draw, reference_length):
    """Activation: steps and ramps in [0, 1]; length: holds, ramps and jumps between the
    ends of the model's length envelope."""
    n_segments = draw(st.integers(1, 6))
    bounds = sorted(draw(st.lists(st.integers(1, N_STEPS - 1), min_size=n_segments - 1,
                                  max_size=n_segments - 1, unique=True)))
    edges = [0, *bounds, N_STEPS]
    act, length = np.empty(N_STEPS), np.empty(N_STEPS)
    lo, hi = LENGTH_ENVELOPE[0] * reference_length, LENGTH_ENVELOPE[1] * reference_length
    level = st.floats(0.0, 1.0)
    lengths = st.one_of(st.floats(lo, hi), st.sampled_from([lo, hi, reference_length]),
                        st.floats(0.5 * reference_length, 1.5 * reference_length))
    for a, b in zip(edges[:-1], edges[1:]):
        if draw(st.booleans()):  # ramp
            act[a:b] = np.linspace(draw(level), draw(level), b - a)
            length[a:b] = np.linspace(draw(lengths), draw(lengths), b - a)
        else:  # step
            act[a:b] = draw(level)
            length[a:b] = draw(lengths)
    return act, length


def _model_strategy(kind, topology):
    pset = params_for(kind, topology)
    base = make_model(kind, pset, topology=topology)
    keys = [k for k in base.required_parameters if k not in FL_KEYS]

    @st.composite
    def models(draw):
        values = draw(in_bounds_values(pset, keys))
        fl = draw(in_bounds_values(pset, FL_KEYS))
        try:
            check_active_force_length(fl)
        except ValueError:
            fl = {k: pset[k].value for k in FL_KEYS}  # this draw's corners cross: keep the set's
        return make_model(kind, pset.with_values(**values, **fl), topology=topology)

    return models()


def for_any_model_and_trajectory(kind, topology, check_step):
    """Run check_step(model, state, activation, length, dt) -> next state (inputs as
    scalars, one muscle) along every drawn trajectory (N_STEPS steps, from the
    equilibrium at its first inputs) of every drawn in-bounds model of this variant, at
    dt 0.1, 1 or 10 ms."""
    ref = params_for(kind, topology).si("reference_length")

    @SETTINGS
    @given(model=_model_strategy(kind, topology), inputs=trajectories(ref),
           dt=st.sampled_from([1e-4, 1e-3, 1e-2]))
    def check(model, inputs, dt):
        act, length = inputs
        length = length * model.p["reference_length"] / ref  # the drawn set's own reference length
        state = model.initial_state(act[0], length[0])
        for k in range(1, N_STEPS):
            state = check_step(model, state, act[k], length[k], dt)

    check()


@pytest.mark.parametrize(("kind", "topology"), VARIANTS, ids=VARIANT_IDS)
def test_any_in_bounds_model_on_any_finite_trajectory(kind, topology):
    def check_step(model, state, activation, length, dt):
        state = model.step(state, activation, length, dt)
        assert np.isfinite(state).all(), "state not finite"
        out = model.outputs(state, length)
        for name, value in out.items():
            assert np.isfinite(value).all(), f"{name} not finite"
        assert (out["titin_force"] >= -1e-9).all(), f"titin pushes: {out['titin_force']}"
        return state

    for_any_model_and_trajectory(kind, topology, check_step)


@settings(max_examples=40, deadline=None, derandomize=True, database=None)
@given(key=st.sampled_from(sorted(load_parameter_set(CAT).parameters)), side=st.sampled_from(["below", "above"]),
       factor=st.floats(1e-3, 10.0))
def test_values_outside_the_bounds_are_refused_at_load(tmp_path_factory, key, side, factor):
    pset = load_parameter_set(CAT)
    p = pset[key]
    span = (p.upper - p.lower) or abs(p.value) or 1.0
    value = p.lower - factor * span if side == "below" else p.upper + factor * span
    doc = pset.to_document()
    doc["parameters"][key]["value"] = float(from_si(value, p.unit, p.quantity))
    path = tmp_path_factory.mktemp("bounds") / "set.yaml"
    path.write_text(dump_yaml(doc))
    with pytest.raises(ParameterFileError, match=rf"{path}: parameters\.{key}: "):
        load_parameter_set(path)
