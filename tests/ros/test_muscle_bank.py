"""The muscles a node steps, without ROS (wfm_ros.muscle.bank): the replay's fast path gives
what stepping sample by sample gives, clock jumps re-base instead of integrating, and
a non-finite result is never handed out, and a muscle settles at the first length it
hears."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import CONFIG
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_ros.muscle.bank import MAX_CATCH_UP_S, MuscleBank

DT = 1e-3


def bank(warnings: list[str] | None = None, n: int = 2) -> MuscleBank:
    model = make_model("wfm-exp", load_parameter_set(CONFIG / "parameter_sets" / "fitted" / "wfm-exp_parallel.yaml"))
    return MuscleBank(model, n, DT, 0.5, 0.0, (warnings if warnings is not None else []).append)


def ramp(bank: MuscleBank, k: int):
    ref = float(bank.model.p["reference_length"])
    times_ns = (1_000_000_000 + np.arange(1, k + 1) * 1_000_000).astype(np.int64)
    activation = np.tile(np.linspace(0.2, 1.0, k)[:, None], (1, bank.n))
    length = ref + np.linspace(0.0, 3e-3, k)[:, None] * np.array([1.0, 0.5])[:bank.n]
    return times_ns, activation, length


def test_the_fast_path_gives_what_sample_by_sample_gives():
    fast, slow = bank(), bank()
    for b in (fast, slow):
        assert b.advance_to(1.0) == 0  # the timeline starts: model time set, nothing stepped
    times_ns, activation, length = ramp(fast, 200)
    columns = fast.step_through(times_ns, activation, length, 0.0)
    assert columns is not None
    steps, produced_ns, slow_columns = slow.samples_one_by_one(times_ns, activation, length,
                                                               np.zeros(len(times_ns)), 0.0)
    assert steps == 200 and produced_ns.tolist() == times_ns.tolist()
    for name, values in columns.items():
        np.testing.assert_array_equal(values, slow_columns[name], err_msg=name)
    np.testing.assert_array_equal(fast.state, slow.state)
    assert fast.model_time == slow.model_time  # the same additions, in the same order
    assert columns["force"][-1].min() > columns["force"][0].max()  # activated and stretched: more force


def test_the_fast_path_declines_what_it_cannot_do_and_changes_nothing():
    b = bank()
    b.advance_to(1.0)
    times_ns, activation, length = ramp(b, 10)
    before = b.state.copy()
    gapped = times_ns.copy()
    gapped[5:] += 3_000_000  # a jump of three steps inside the message
    assert b.step_through(gapped, activation, length, 0.0) is None
    out_of_range = activation.copy()
    out_of_range[3, 0] = 1.5
    assert b.step_through(times_ns, out_of_range, length, 0.0) is None
    np.testing.assert_array_equal(b.state, before)
    assert b.model_time == 1.0


def test_a_batch_with_a_non_finite_result_goes_sample_by_sample_and_is_held_back(monkeypatch):
    """The fast path checks the batch as a whole: a NaN anywhere in it declines the
    batch with nothing changed, and `step_samples` then holds the muscle back per step."""
    b = bank(n=2)
    b.advance_to(1.0)
    times_ns, activation, length = ramp(b, 10)
    real_step = b.model.step

    def step_with_a_nan(state, activation, length, dt):
        out = real_step(state, activation, length, dt)
        out[:, 1] = np.nan  # the second muscle's step fails
        return out

    def series_with_a_nan(state, activation, length, dt):
        last, forces = real_series(state, activation, length, dt)
        forces[4, 0, 1] = np.nan
        return last, forces

    real_series = b.model.step_outputs_series
    monkeypatch.setattr(b.model, "step_outputs_series", series_with_a_nan)
    before = b.state.copy()
    assert b.step_through(times_ns, activation, length, 0.0) is None
    np.testing.assert_array_equal(b.state, before)
    assert b.model_time == 1.0
    monkeypatch.setattr(b.model, "step", step_with_a_nan)
    steps, produced_ns, columns = b.step_samples(times_ns, activation, length, np.zeros(10), 0.0)
    assert steps == 10 and len(produced_ns) == 10
    # 10: the second muscle's step, held back each time; 2: both muscles' first length,
    # whose equilibrium the patched step cannot reach (its NaN stops the solve).
    assert np.isfinite(columns["force"]).all() and b.nonfinite_outputs == 10 + 2
    np.testing.assert_array_equal(b.state[:, 1], before[:, 1])


def test_a_clock_jump_rebases_without_integrating():
    warnings: list[str] = []
    b = bank(warnings)
    b.advance_to(5.0)
    state = b.state.copy()
    assert b.advance_to(5.0 + 2 * MAX_CATCH_UP_S) == 0  # far ahead: re-based, not stepped
    assert b.advance_to(1.0) == 0  # behind: re-based
    np.testing.assert_array_equal(b.state, state)
    assert b.clock_rebases == 2 and len(warnings) == 2 and "re-based" in warnings[0]
    assert b.advance_to(1.0 + 5 * DT) == 5 and b.model_time == pytest.approx(1.005, abs=1e-12)


def test_a_non_finite_result_is_held_back_per_muscle(monkeypatch):
    b = bank(n=2)
    good_state, good_force = b.state.copy(), b.outputs["total_force"].copy()
    real_step = b.model.step

    def step_with_a_nan(state, activation, length, dt):
        out = real_step(state, activation, length, dt)
        out[:, 1] = np.nan  # the second muscle's step fails
        return out

    monkeypatch.setattr(b.model, "step", step_with_a_nan)
    for _ in range(2):  # one step each: the held-back state is what the next step starts from
        b.advance(1)
    assert np.isfinite(b.state).all() and np.isfinite(b.outputs["total_force"]).all()
    np.testing.assert_array_equal(b.state[:, 1], good_state[:, 1])
    assert b.outputs["total_force"][1] == good_force[1]
    assert b.nonfinite_outputs == 2
    problems, figures = b.health(0.0)
    assert "non-finite outputs held" in problems and figures["nonfinite_outputs"] == 2


def test_a_length_far_outside_the_muscles_range_is_warned_about_and_counted():
    """A controller sending millimetres as metres, say: the node keeps stepping (the
    length is within the model's envelope) but reports it, with the range."""
    warnings: list[str] = []
    b = bank(warnings, n=2)
    ref, l_opt = float(b.model.p["reference_length"]), float(b.model.p["optimal_fiber_length"])
    problems, figures = b.health(0.0)
    assert figures["lengths_outside_physiological_range"] == 0 and not warnings
    b.offer("length", np.array([ref + 0.4 * l_opt, ref + 0.6 * l_opt]), slice(None), 0.0)
    problems, figures = b.health(0.0)
    assert figures["lengths_outside_physiological_range"] == 1 and figures["physiological_range_warnings"] == 1
    assert any("far outside" in p for p in problems)
    assert len(warnings) == 1 and f"{ref + 0.6 * l_opt:.6g} m" in warnings[0]
    b.offer("length", np.full(2, ref), slice(None), 0.0)
    assert b.health(0.0)[1]["lengths_outside_physiological_range"] == 0


def test_a_muscle_settles_at_the_first_length_it_hears_and_does_not_push():
    """Joined to a body 5 mm short of the reference length (the linear series spring
    compressed by 5 mm if the muscle were jerked there): the first step starts from the
    equilibrium at that length, under the activation held, so the force is that
    equilibrium's (it barely moves in a step) and never below zero."""
    b = bank(n=2)
    ref = float(b.model.p["reference_length"])
    short = np.array([ref - 5e-3, ref + 2e-3])
    b.offer("activation", np.full(2, 0.3), slice(None), 0.0)
    b.offer("length", short, slice(None), 0.0)
    b.advance(1)
    equilibrium = b.model.outputs(b.model.initial_state(np.full(2, 0.3), short), short)["total_force"]
    assert equilibrium.min() > 0.0
    np.testing.assert_allclose(b.outputs["total_force"], equilibrium, rtol=1e-6, atol=1e-6)
    jerked = bank(n=2)  # what settling prevents: the state of the reference length, stepped at the new one
    jerked.advance(1)  # (the bank's own first step: nothing heard, nothing settled)
    jerked_force = jerked.model.outputs(jerked.model.step(jerked.state, np.full(2, 0.3), short, DT), short)
    assert jerked_force["total_force"][0] < -1.0  # N: the compressed spring pushes


def test_settling_one_muscle_leaves_the_others_alone():
    """Per-muscle topics: muscle 0 hears its length first and is stepped; when muscle 1
    hears its own, muscle 0's state goes on as if muscle 1 had never been settled."""
    late, early = bank(n=2), bank(n=2)
    ref = float(late.model.p["reference_length"])
    late.offer("length", ref + 1e-3, 0, 0.0)
    early.offer("length", np.array([ref + 1e-3, ref - 1e-3]), slice(None), 0.0)
    for b in (late, early):
        b.offer("activation", np.full(2, 0.5), slice(None), 0.0)
        b.advance(3)
    late.offer("length", ref - 1e-3, 1, 0.0)
    for b in (late, early):
        b.advance(2)
    np.testing.assert_array_equal(late.state[:, 0], early.state[:, 0])
    settled = late.model.initial_state(np.full(2, 0.5), np.array([ref + 1e-3, ref - 1e-3]))
    np.testing.assert_allclose(late.state[:, 1], late.model.step(
        late.model.step(settled, 0.5, ref - 1e-3, DT), 0.5, ref - 1e-3, DT)[:, 1], rtol=1e-12, atol=1e-15)
    assert late.nonfinite_outputs == 0
