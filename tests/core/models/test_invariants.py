"""Physical invariants of every model and mechanism, after any input history: a muscle
never pushes, its state stays inside its physical bounds, and after an excursion it
returns to the force of the condition it is held at.

The committed fitted sets are the product's muscles (muscle_node's default among them);
the hypothesis test drives every one of them, and the starting set of each variant,
through random length and activation histories.

One invariant does not hold for every set, and its tests say so (strict xfail: they fail
once it holds): the parallel WFM's series element as the papers have it, a spring linear
in compression too, pushes after a quick return from a long stretch until the CE has
shortened (-67 N for wfm-exp_parallel_nonuniformity after 1 s at 0.15 m). As a tendon
(options.wfm_series_element: tendon) it never pushes, and its sets are held to that; the
fits with the spring use up to 0.37 N of push at rest, so they keep it until refitted."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from tests.helpers import CONFIG, VARIANT_IDS, VARIANTS, params_for
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.physics.muscle import LENGTH_ENVELOPE

FITTED = sorted((CONFIG / "parameter_sets" / "fitted").glob("*.yaml"))
# Forces that are never negative in every model, and the numerical tolerance they are
# held to [N] (the solvers' tolerances are far below it).
NEVER_NEGATIVE = ("passive_force", "titin_force", "ce_force_active")
# The tendon's force: never negative either, but for the parallel WFM (module docstring).
TENDON = ("total_force", "series_force")
TOLERANCE_N = 1e-9
DT = 1e-3
# After the long rest the total force is within this share of the muscle's peak force
# of the undisturbed rest force: the state has forgotten the history.
RECOVERED = 0.01


def _fitted_model(path: Path):
    pset = load_parameter_set(path)
    return make_model(pset.extra["fitted"]["model"], pset)


def _run(model, state, activation, length, dt):
    """Every step's state (K, n_states, 1) and outputs (K, n_outputs, 1) from `state`
    through the inputs (K,)."""
    states = np.empty((activation.size, *state.shape))
    forces = np.empty((activation.size, len(model.output_names), state.shape[1]))
    for k in range(activation.size):
        state = model.step_outputs(state, activation[k], length[k], dt, np.empty_like(state), forces[k])
        states[k] = state
    return states, forces


def _negative(model, forces, names):
    """The most negative of the forces `names` [N] over a run (0 if none is)."""
    rows = [model.output_names.index(n) for n in names if n in model.output_names]
    return min(0.0, float(forces[:, rows].min()))


def _out_of_bounds(model, states) -> list[str]:
    """The states that left their bounds (or were not finite) anywhere in a run."""
    bad = [] if np.isfinite(states).all() else ["a state not finite"]
    for name, (lo, hi) in model.state_bounds().items():
        row = states[:, model.state_index(name)]
        if not (np.all(row >= np.asarray(lo) - 1e-12) and np.all(row <= np.asarray(hi) + 1e-12)):
            bad.append(f"{name} in [{row.min():.6g}, {row.max():.6g}], bounds [{lo}, {hi}]")
    return bad


def _excursion(path, far):
    """Half activation at the reference length for 2 s, 1 s at `far`, back for 4 s: the
    run's total force, and the undisturbed isometric force 3 s after the return."""
    model = _fitted_model(path)
    ref = float(model.p["reference_length"])
    n = int(round(7.0 / DT))
    length = np.full(n, ref)
    length[int(2.0 / DT):int(3.0 / DT)] = far
    state = model.initial_state(0.5, ref)
    states, forces = _run(model, state, np.full(n, 0.5), length, DT)
    isometric = _run(model, state, np.full(n, 0.5), np.full(n, ref), DT)[1]
    total = model.output_names.index("total_force")
    return model, states, forces, forces[:, total, 0], isometric[int(6.0 / DT), total, 0]


FAR = pytest.mark.parametrize("far", [0.15, 1e300], ids=["0.15m", "1e300m"])


@pytest.mark.parametrize("path", FITTED, ids=[p.stem for p in FITTED])
@FAR
def test_an_excursion_keeps_the_state_bounded_and_the_tissues_pulling(path, far):
    """The red-team case (1 s at twice the reference length, or at an absurd length the
    step clamps, then back): every state stays inside its bounds and the passive
    element, titin and the active CE never push (the passive element's relaxation gave
    -1.6e7 N here), and the tendon never pushes where its spring is slack in compression."""
    model, states, forces, total, _ = _excursion(path, far)
    assert _out_of_bounds(model, states) == []
    assert _negative(model, forces, NEVER_NEGATIVE) >= -TOLERANCE_N
    if not model.can_push:
        assert _negative(model, forces, TENDON) >= -TOLERANCE_N


PARALLEL_WFM = [p for p in FITTED if _fitted_model(p).can_push]


@pytest.mark.xfail(strict=True, reason="the parallel WFM's series spring pushes in compression (module docstring)")
@pytest.mark.parametrize("path", PARALLEL_WFM[:1], ids=[p.stem for p in PARALLEL_WFM[:1]])
def test_the_parallel_wfm_tendon_never_pushes_after_an_excursion(path):
    """The invariant the parallel WFM does not meet yet: it fails (xfail) while the
    tendon pushes, and passes (so strict xfail fails) once it no longer does."""
    model, _, forces, _, _ = _excursion(path, 0.15)
    assert _negative(model, forces, TENDON) >= -1.0


def _recovers(path) -> bool:
    """The literal WFM cannot come back from beyond filament overlap: its CE there
    carries no force at any velocity, and nothing acting on the CE alone recoils it
    (its passive element spans the whole musculotendon length)."""
    return getattr(_fitted_model(path), "topology", None) != "literal"


@pytest.mark.parametrize("path", [pytest.param(p, marks=[] if _recovers(p) else pytest.mark.xfail(
    strict=True, reason=_recovers.__doc__)) for p in FITTED], ids=[p.stem for p in FITTED])
@FAR
def test_after_an_excursion_the_force_returns_within_20_percent_in_3_s(path, far):
    """3 s after the return the total force is within 20 % of the undisturbed isometric
    force at the same activation and length."""
    _, _, _, total, isometric = _excursion(path, far)
    assert abs(total[int(6.0 / DT)] - isometric) <= 0.2 * isometric, \
        f"3 s after: {total[int(6.0 / DT)]:.4g} N, isometric {isometric:.4g} N"


def _histories(reference_length):
    """An activation and length history: 1-6 holds, ramps and jumps, each 1-300 ms,
    between the ends of the length envelope (which the step clamps to)."""
    lo, hi = LENGTH_ENVELOPE[0] * reference_length, LENGTH_ENVELOPE[1] * reference_length
    lengths = st.one_of(st.floats(lo, hi), st.sampled_from([lo, hi, reference_length, 2.0 * reference_length]),
                        st.floats(0.7 * reference_length, 1.3 * reference_length))
    segment = st.tuples(st.integers(1, 300), st.booleans(), st.floats(0.0, 1.0), st.floats(0.0, 1.0),
                        lengths, lengths)
    return st.lists(segment, min_size=1, max_size=6)


def _inputs(segments):
    act, length = [], []
    for steps, ramp, a0, a1, l0, l1 in segments:
        act.append(np.linspace(a0, a1, steps) if ramp else np.full(steps, a0))
        length.append(np.linspace(l0, l1, steps) if ramp else np.full(steps, l0))
    return np.concatenate(act), np.concatenate(length)


MODELS = [*(("fitted", p) for p in FITTED), *(("start", v) for v in VARIANTS)]
MODEL_IDS = [*(p.stem for p in FITTED), *(f"start-{i}" for i in VARIANT_IDS)]


def _model(source, what):
    if source == "fitted":
        return _fitted_model(what)
    kind, topology = what
    return make_model(kind, params_for(kind, topology), topology=topology)


def _longest_time_constant(model) -> float:
    return max(float(np.max(model.p[name])) for name in model.p if name.endswith("time_constant"))


@pytest.mark.parametrize(("source", "what"), MODELS, ids=MODEL_IDS)
def test_any_history_keeps_the_invariants_and_a_long_rest_forgets_it(source, what):
    """Random histories (hypothesis): at every step every state is inside its bounds and
    no force that can only pull is below 0; then, relaxed at the reference length for
    ten of the model's longest time constants, the force is the undisturbed rest force
    within RECOVERED of the peak force (the literal WFM only where its CE stayed within
    filament overlap: _recovers)."""
    model = _model(source, what)
    ref = float(model.p["reference_length"])
    rest = model.initial_state(0.0, ref)
    rest_force = model.outputs(rest, ref)["total_force"][0]
    longest = _longest_time_constant(model)
    rest_dt = min(0.05, longest / 200)
    rest_steps = int(10 * longest / rest_dt)
    # The CE length [m] where filament overlap ends (active f_L reaches 0; its rounded
    # corner ends a little beyond).
    overlap_end = float(np.max(model.p["optimal_fiber_length"] * model.p["active_fl_zero_long"]))

    @settings(max_examples=10, deadline=None, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
    @given(segments=_histories(ref))
    def check(segments):
        act, length = _inputs(segments)
        states, forces = _run(model, model.initial_state(act[0], length[0]), act, length, DT)
        assert _out_of_bounds(model, states) == []
        assert _negative(model, forces, NEVER_NEGATIVE) >= -TOLERANCE_N
        if not model.can_push:
            assert _negative(model, forces, TENDON) >= -TOLERANCE_N
        after, rested = _run(model, states[-1], np.zeros(rest_steps), np.full(rest_steps, ref), rest_dt)
        assert _out_of_bounds(model, after) == []
        literal = getattr(model, "topology", None) == "literal"
        if literal and states[:, model.state_index("ce_length")].max() >= overlap_end:
            return
        recovered = rested[-1, model.output_names.index("total_force"), 0]
        assert abs(recovered - rest_force) <= RECOVERED * float(np.max(model.p["max_isometric_force"])), \
            f"after the rest {recovered:.6g} N, at rest {rest_force:.6g} N"

    check()


def test_a_tendon_never_pushes_where_the_papers_spring_does(cat_params):
    """The cat set through the excursion, its series element a spring and a tendon: the
    spring pushes after the return, the tendon never does; both agree before the
    excursion, where the element is taut; a tendon on the literal topology is refused."""
    spring = make_model("wfm-exp", cat_params)
    tendon = make_model("wfm-exp", cat_params.with_options(wfm_series_element="tendon"))
    ref = float(spring.p["reference_length"])
    n = int(round(7.0 / DT))
    length = np.full(n, ref)
    length[int(2.0 / DT):int(3.0 / DT)] = 0.15
    runs = {}
    for name, model in (("spring", spring), ("tendon", tendon)):
        runs[name] = _run(model, model.initial_state(0.5, ref), np.full(n, 0.5), length, DT)[1]
    row = spring.output_names.index("series_force")
    assert spring.can_push and not tendon.can_push  # what the nodes warn about, and the choice ranks
    assert runs["spring"][:, row].min() < -1.0
    assert runs["tendon"][:, row].min() >= 0.0
    taut = int(2.0 / DT)
    np.testing.assert_array_equal(runs["tendon"][:taut], runs["spring"][:taut])
    with pytest.raises(ValueError, match="wfm_series_element: 'tendon' needs the parallel topology"):
        make_model("wfm-exp", cat_params.with_options(wfm_series_element="tendon"), topology="literal")
    with pytest.raises(ValueError, match="wfm_series_element: 'rope' is not one of"):
        make_model("wfm-exp", cat_params.with_options(wfm_series_element="rope"))
    for hostile in (["tendon"], float("nan"), 1e300):  # a list was a TypeError (unhashable)
        with pytest.raises(ValueError, match="wfm_series_element: .* is not one of"):
            make_model("wfm-exp", cat_params.with_options(wfm_series_element=hostile))
