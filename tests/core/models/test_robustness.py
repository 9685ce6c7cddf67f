"""No step blows up: random parameters anywhere inside their declared bounds, violent
finite inputs (activation steps, length jumps at and beyond the physical range, absurd
values), any step size. Every state and output stays finite; titin never pushes."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import VARIANT_IDS, VARIANTS, params_for
from wfm_core.models import make_model
from wfm_core.physics.muscle import check_active_force_length

N_MUSCLES = 48
FL_KEYS = ("active_fl_zero_short", "active_fl_shallow_start", "active_fl_plateau_start",
           "active_fl_plateau_end", "active_fl_zero_long", "active_fl_shallow_slope")


def _sample(param, rng, n):
    lo, hi = param.lower, param.upper
    if lo > 0 and hi / lo > 20:  # wide positive ranges: log-uniform, so small values get tried
        return np.exp(rng.uniform(np.log(lo), np.log(hi), n))
    return rng.uniform(lo, hi, n)


def _random_model(kind, topology, rng):
    pset = params_for(kind, topology)
    model = make_model(kind, pset, topology=topology)
    overrides = {k: _sample(pset[k], rng, N_MUSCLES) for k in model.required_parameters if k not in FL_KEYS}
    # Each muscle's own force-length curve: draws whose corners cross are drawn again.
    fl = {k: np.empty(N_MUSCLES) for k in FL_KEYS}
    for i in range(N_MUSCLES):
        for _ in range(1000):
            draw = {k: float(_sample(pset[k], rng, 1)[0]) for k in FL_KEYS}
            try:
                check_active_force_length(draw)
                break
            except ValueError:
                continue
        for k in FL_KEYS:
            fl[k][i] = draw[k]
    overrides.update(fl)
    return make_model(kind, pset, topology=topology, overrides=overrides)


def _violent_inputs(model, rng, n_steps):
    ref = np.asarray(model.p["reference_length"]) * np.ones(N_MUSCLES)
    act = (rng.random((n_steps, N_MUSCLES)) < 0.5).astype(float)
    act = np.repeat(act[:: 25], 25, axis=0)[:n_steps]  # 25-step blocks of 0 or 1
    scale = rng.uniform(0.3, 2.5, (n_steps, N_MUSCLES))
    length = ref * np.repeat(scale[:: 10], 10, axis=0)[:n_steps]  # jumps every 10 steps
    length[n_steps // 2] = 1e6  # absurd but finite
    length[n_steps // 2 + 1] = 1e-9
    act[n_steps // 3] = 7.0  # out of range: the step clips activation to [0, 1]
    return act, length


@pytest.mark.parametrize(("kind", "topology"), VARIANTS, ids=VARIANT_IDS)
@pytest.mark.parametrize("dt", [1e-3, 1e-5, 0.1])
def test_no_step_blows_up(kind, topology, dt):
    rng = np.random.default_rng([VARIANTS.index((kind, topology)), int(dt * 1e6)])
    model = _random_model(kind, topology, rng)
    n_steps = 200
    act, length = _violent_inputs(model, rng, n_steps)
    state = model.initial_state(0.0, model.clip_length(length[0]))
    for i in range(n_steps):
        state = model.step(state, act[i], length[i], dt)
        assert np.isfinite(state).all(), f"step {i}: non-finite state"
        out = model.outputs(state, length[i])
        for name, value in out.items():
            assert np.isfinite(value).all(), f"step {i}: {name} not finite"
        assert out["titin_force"].min() >= 0.0
