"""One parametrised harness: every model variant through the same protocol, checked
against the physics every muscle model must respect."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers.protocols import RAMP_END, RAMP_START, protocol_for
from wfm_core.driver import run_protocol
from wfm_core.physics.musculotendon import cos_pennation

DT = 1e-3


@pytest.fixture(scope="module")
def runs(variant):
    return {r.trial.id: r for r in run_protocol(variant, protocol_for(variant), dt=DT)}


def fiber_to_tendon(model, state) -> np.ndarray:
    """Factor from fiber force to tendon force at equilibrium: cos(alpha) for Hill, which
    balances the fiber force's component along the tendon; 1 / cos(alpha) for
    series-titin, whose eq. 3 balances the tendon force's component along the fiber
    (the two differ by 1 / cos^2(alpha), 1.5 % at 7 deg)."""
    fiber = state[model.state_index("fiber_length")]
    cos_a = np.array([cos_pennation(x, model.records[0]) for x in fiber])
    return cos_a if model.kind == "hill" else 1.0 / cos_a


def _at(run, t, key="total_force"):
    return run.outputs[key][int(round(t / DT))]


def test_outputs_are_finite_and_parts_add_up(variant, runs):
    for run in runs.values():
        for name, series in run.outputs.items():
            assert np.isfinite(series).all(), f"{run.trial.id}: {name}"
        out = run.outputs
        assert out["ce_force"] == pytest.approx(out["ce_force_active"] + out["ce_force_damping"], abs=1e-9)
        if "titin_force_elastic" in out:
            parts = out["titin_force_elastic"] + out["titin_force_damping"]
            assert out["titin_force"] == pytest.approx(parts, abs=1e-9)


def test_zero_activation_gives_zero_ce_force(variant, runs):
    passive = runs["passive"]
    assert (passive.outputs["ce_force_active"] == 0.0).all()
    f_max = variant.p["max_isometric_force"]
    # At rest (before the stretch) nothing moves, so the whole CE path carries nothing.
    rest = passive.time < RAMP_START
    assert np.abs(passive.outputs["ce_force"][rest]).max() < 1e-6 * f_max


def test_peak_isometric_force_matches_parameter_set(variant):
    p = variant.p
    ref, l_opt, f_max = p["reference_length"], p["optimal_fiber_length"], p["max_isometric_force"]
    lengths = ref + np.linspace(-0.4, 1.0, 2001) * l_opt
    state = variant.initial_state(1.0, lengths)
    out = variant.outputs(state, lengths)
    # The passive structures of the same (active) state carry the rest of the force; a
    # pennated fiber's force reaches the tendon through the model's pennation factor,
    # taken at the peak (the series-titin fiber is longer than l_opt there: titin is
    # stretched while the cross-bridges sit at optimal overlap).
    along = fiber_to_tendon(variant, state) if variant.kind in ("hill", "series-titin") else np.ones_like(lengths)
    active_total = out["total_force"] - out["passive_force"] * along
    k = active_total.argmax()
    assert 0 < k < lengths.size - 1, "peak must lie inside the scanned range"
    assert active_total[k] == pytest.approx(f_max * along[k], rel=1e-3)
    # The cross-bridges themselves: f_o, or its share rho / (1 + rho) in the literal WFM.
    literal = getattr(variant, "topology", "") == "literal"
    share = p["titin_radius_ratio"] / (1 + p["titin_radius_ratio"]) if literal else 1.0
    assert out["ce_force_active"].max() == pytest.approx(f_max * share, rel=1e-3)


def test_force_is_continuous_at_ramp_corners(variant):
    corner_steps = {}
    for dt in (1e-3, 2.5e-4):
        run = run_protocol(variant, protocol_for(variant), dt=dt, trial_ids=["stretch"])[0]
        jumps = np.abs(np.diff(run.outputs["total_force"]))
        near = np.zeros(jumps.size, dtype=bool)
        for corner in (RAMP_START, RAMP_END):
            k = int(round(corner / dt))
            near[max(k - 3, 0):k + 3] = True
        corner_steps[dt] = jumps[near].max()
    # A jump in force would not shrink with the step; a continuous force shrinks with it.
    assert corner_steps[2.5e-4] < 0.5 * corner_steps[1e-3]
    assert corner_steps[1e-3] < 0.05 * variant.p["max_isometric_force"]


def test_active_stretch_raises_and_shortening_lowers_force(variant, runs):
    f_max = variant.p["max_isometric_force"]
    assert _at(runs["stretch"], RAMP_END) > _at(runs["iso_long"], RAMP_END) + 0.01 * f_max
    assert _at(runs["shortening"], RAMP_END) < _at(runs["iso_short"], RAMP_END) - 0.01 * f_max


def test_titin_force_is_never_negative(variant, runs):
    for run in runs.values():
        assert run.outputs["titin_force"].min() >= 0.0


def test_long_hold_settles(variant, runs):
    hold = runs["hold"]
    stim_end = hold.trial.stimulation.off
    last = hold.outputs["total_force"][(hold.time >= stim_end - 1.0) & (hold.time < stim_end)]
    assert np.ptp(last) < 1e-4 * variant.p["max_isometric_force"]


def test_step_and_outputs_into_given_arrays_are_the_same_numbers(variant):
    """A loop that keeps its own arrays (MuJoCoBody) gets the step's and the outputs'
    numbers bit for bit, apart or in one call; the state itself, or an array of another
    shape, is refused."""
    n = 5
    ref = np.broadcast_to(np.asarray(variant.p["reference_length"], dtype=float), (n,))
    state = variant.initial_state(np.full(n, 0.5), ref.copy())
    length = ref * np.linspace(0.98, 1.04, n)
    fresh = variant.step(state, 0.8, length, 1e-3)
    into = np.full_like(state, np.nan)
    assert variant.step(state, 0.8, length, 1e-3, out=into) is into
    assert np.array_equal(into, fresh)
    forces = np.full((len(variant.output_names), n), np.nan)
    given, new = variant.outputs(into, length, out=forces), variant.outputs(fresh, length)
    assert all(np.array_equal(given[k], new[k]) for k in variant.output_names)
    # Both in one call: the same bits again.
    both, both_forces = np.full_like(state, np.nan), np.full_like(forces, np.nan)
    assert variant.step_outputs(state, 0.8, length, 1e-3, both, both_forces) is both
    assert np.array_equal(both, fresh) and np.array_equal(both_forces, forces)
    with pytest.raises(ValueError, match="apart from the state"):
        variant.step(state, 0.8, length, 1e-3, out=state)
    with pytest.raises(ValueError, match="out must be"):
        variant.outputs(into, length, out=np.empty((1, n)))
    with pytest.raises(ValueError, match="forces must be"):
        variant.step_outputs(state, 0.8, length, 1e-3, both, np.empty((1, n)))
    # Bound to n and dt once (a body's loop): the same bits, and what would let the
    # compiled step write out of bounds, or over what it reads, is still refused.
    step = variant.stepper(n, 1e-3)
    bound, bound_forces = np.full_like(state, np.nan), np.full_like(forces, np.nan)
    step(state, np.full(n, 0.8), length, bound, bound_forces)
    assert np.array_equal(bound, fresh) and np.array_equal(bound_forces, forces)
    for args in ((state, np.full(n, 0.8), length, state, bound_forces),
                 (state, np.full(n + 1, 0.8), length, bound, bound_forces),
                 (state[:, :-1].copy(), np.full(n, 0.8), length, bound, bound_forces),
                 (state, np.full(n, 0.8), length, bound, bound_forces[:1].copy())):
        with pytest.raises(ValueError, match="stepper: expected"):
            step(*args)


def test_a_series_of_steps_gives_what_step_by_step_gives(variant):
    """`step_outputs_series` (a replay's batch) is K calls of `step_outputs`, bit for bit,
    and leaves the state it started from alone; inputs of the wrong shape are refused."""
    n, k = 3, 40
    ref = np.broadcast_to(np.asarray(variant.p["reference_length"], dtype=float), (n,))
    state = variant.initial_state(np.full(n, 0.2), ref.copy())
    start = state.copy()
    activation = np.tile(np.linspace(0.2, 1.0, k)[:, None], (1, n))
    length = ref + np.linspace(0.0, 0.05, k)[:, None] * ref * np.array([1.0, 0.5, -0.2])
    last, forces = variant.step_outputs_series(state, activation, length, 1e-3)
    assert forces.shape == (k, len(variant.output_names), n)
    np.testing.assert_array_equal(state, start)
    current, following = start.copy(), np.empty_like(start)
    expected = np.empty_like(forces)
    for i in range(k):
        variant.step_outputs(current, activation[i], length[i], 1e-3, following, expected[i])
        current, following = following, current
    assert np.array_equal(forces, expected) and np.array_equal(last, current)
    assert np.ptp(forces[:, variant.output_names.index("total_force"), 0]) > 0.0  # it moved
    with pytest.raises(ValueError, match=r"\(K, 3\)"):
        variant.step_outputs_series(state, activation[:, :2], length[:, :2], 1e-3)
    with pytest.raises(ValueError, match=r"\(K, 3\)"):
        variant.step_outputs_series(state, activation, length[:-1], 1e-3)
