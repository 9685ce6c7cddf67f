"""The compiled kernels (wfm_core.kernels) against the numpy reference of every model:
the same step from the same state, and the same outputs, for any in-bounds parameter
set and any finite trajectory (the property strategies of test_properties), for
per-muscle parameters, for outputs over a whole simulation, and for the compiled time
loop the fit and the sweep use."""

from __future__ import annotations

import numpy as np
import pytest

from tests.conftest import CAT, VARIANT_IDS, VARIANTS, params_for
from tests.test_properties import for_any_model_and_trajectory
from wfm_core.driver import simulate, simulate_total_force
from wfm_core.kernels import KERNELS_ENV, MIN_MUSCLES_PER_THREAD, kernels_enabled
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set

# Each solve stops within 1e-12 of its scale (wfm_core.solvers); the two paths may stop
# at different iterates (and series-titin's kernel solves its pair jointly), so steps
# are compared at 1e-9 of each state's scale and forces at 1e-9 f_o, or 1e-9 of the
# value itself for the huge forces at the ends of the length envelope.
AGREEMENT = 1e-9


def state_scales(model, dt: float) -> np.ndarray:
    """The scale of each state row: 1 for activation and bound fraction, l_opt for
    lengths [m], v_max l_opt for velocities [m/s], f_o for forces [N]. The WFM's
    ce_velocity is the step's (X_ce - X_ce,old) / dt, as exact as X_ce over dt: l_opt / dt
    (the literal topology solves for titin length, and X_ce inherits its tolerance
    amplified by the pulley's gearing)."""
    l_opt = np.max(model.p["optimal_fiber_length"])
    velocity = l_opt * np.max(model.p.get("max_contraction_velocity", 10.0))
    f_max = np.max(model.p["max_isometric_force"])
    scales = {"activation": 1.0, "titin_bound": 1.0, "passive_relaxation": f_max, "ce_velocity": l_opt / dt}
    return np.array([scales.get(name, velocity if "velocity" in name else l_opt) for name in model.state_names])


def assert_paths_agree(model, state, activation, length, dt):
    compiled = model.step(state, activation, length, dt)
    reference = model.reference_step(state, activation, length, dt)
    scale = state_scales(model, dt)[:, None]
    worst = np.max(np.abs(compiled - reference) / np.maximum(scale, np.abs(reference)))
    assert worst <= AGREEMENT, f"step differs by {worst:.3g} of scale"
    out_c, out_r = model.outputs(compiled, length), model.reference_outputs(compiled, length)
    assert list(out_c) == list(out_r) == list(model.output_names)
    f_max = np.max(model.p["max_isometric_force"])
    for name in model.output_names:
        np.testing.assert_allclose(out_c[name], out_r[name], rtol=AGREEMENT, atol=AGREEMENT * f_max, err_msg=name)
    return compiled


@pytest.mark.parametrize(("kind", "topology"), VARIANTS, ids=VARIANT_IDS)
def test_kernel_matches_reference_on_any_model_and_trajectory(kind, topology):
    def check_step(model, state, activation, length, dt):
        assert model.compiled
        return assert_paths_agree(model, state, np.atleast_1d(activation), np.atleast_1d(length), dt)

    for_any_model_and_trajectory(kind, topology, check_step)


@pytest.mark.parametrize(("kind", "topology", "ce_law"), [
    ("wfm-exp", "parallel", "damper"), ("wfm-linear", "parallel", "damper"),
    ("wfm-exp", "literal", "force_velocity"), ("wfm-linear", "literal", "force_velocity")])
def test_kernel_matches_reference_under_the_other_ce_law(kind, topology, ce_law):
    """VARIANTS run each topology under its set's own CE law (cat: force_velocity,
    mouse: damper); here the other pairing, on a fixed trajectory: activation on, ramps
    both ways, a length jump, release, at three step sizes."""
    # The force-velocity curve's values are in the cat set only.
    pset = (load_parameter_set(CAT) if ce_law == "force_velocity" else params_for(kind, topology)).with_options(
        wfm_ce_law=ce_law)
    model = make_model(kind, pset, topology=topology)
    assert model.ce_law == ce_law
    ref = pset.si("reference_length")
    t = np.linspace(0.0, 1.0, 41)
    activation = np.where((t > 0.05) & (t < 0.8), 1.0, 0.0)
    length = ref + np.interp(t, [0, 0.3, 0.45, 0.6, 0.61, 1.0], [0, 0, 6e-3, 2e-3, 8e-3, 8e-3])
    for dt in (1e-4, 1e-3, 1e-2):
        state = model.initial_state(activation[0], length[0])
        for k in range(1, t.size):
            state = assert_paths_agree(model, state, activation[k:k + 1], length[k:k + 1], dt)


@pytest.mark.parametrize(("kind", "topology"), VARIANTS, ids=VARIANT_IDS)
def test_kernel_takes_one_parameter_value_per_muscle(kind, topology):
    """Fitting batches muscles with different parameters: each muscle's column is its own."""
    pset = params_for(kind, topology)
    f_max = pset.si("max_isometric_force") * np.array([0.5, 1.0, 2.0])
    batched = make_model(kind, pset, topology=topology, overrides={"max_isometric_force": f_max})
    ref = pset.si("reference_length")
    length = ref + np.array([-2e-3, 0.0, 1e-3])
    state = batched.initial_state(1.0, length)
    for k in range(50):
        state = assert_paths_agree(batched, state, np.ones(3), length + 1e-4 * k, 1e-3)
    for j in range(3):
        single = make_model(kind, pset, topology=topology, overrides={"max_isometric_force": f_max[j]})
        alone = single.initial_state(1.0, length[j:j + 1])
        for k in range(50):
            alone = single.step(alone, np.ones(1), length[j:j + 1] + 1e-4 * k, 1e-3)
        np.testing.assert_allclose(state[:, j], alone[:, 0], rtol=1e-12, atol=1e-15)


def test_kernel_outputs_cover_a_whole_simulation(variant):
    """outputs() on (n_states, T, N) states, as the driver calls it."""
    ref = np.mean(variant.p["reference_length"])
    length = ref + np.linspace(-1e-3, 1e-3, 4)
    states = np.stack([variant.initial_state(a, length) for a in (0.0, 0.5, 1.0)], axis=1)  # (S, 3, 4)
    lengths = np.broadcast_to(length, (3, 4))
    compiled, reference = variant.outputs(states, lengths), variant.reference_outputs(states, lengths)
    for name in variant.output_names:
        assert compiled[name].shape == (3, 4)
        np.testing.assert_allclose(compiled[name], reference[name], rtol=0, atol=1e-12, err_msg=name)


def test_mismatched_per_muscle_parameters_are_refused(cat_params):
    model = make_model("wfm-exp", cat_params, overrides={"max_isometric_force": np.array([20.0, 30.0])})
    with pytest.raises(ValueError, match="3 muscles, but per-muscle parameters have 2 values"):
        model.step(np.full((model.n_states, 3), 0.04), 1.0, 0.07, 1e-3)


def test_the_reference_path_can_be_chosen(cat_params, monkeypatch):
    monkeypatch.setenv(KERNELS_ENV, "numpy")
    assert not make_model("hill", cat_params).compiled
    monkeypatch.setenv(KERNELS_ENV, "fast")
    with pytest.raises(ValueError, match="WFM_KERNELS='fast'"):
        kernels_enabled()


@pytest.mark.parametrize(("kind", "topology"), VARIANTS, ids=VARIANT_IDS)
def test_series_runner_matches_step_by_step(kind, topology):
    """The compiled time loop (split across threads above MIN_MUSCLES_PER_THREAD muscles,
    per-muscle parameters included) gives the forces of stepping one call at a time."""
    pset = params_for(kind, topology)
    n = 2 * MIN_MUSCLES_PER_THREAD + 5
    f_max = pset.si("max_isometric_force") * np.linspace(0.5, 1.5, n)
    model = make_model(kind, pset, topology=topology, overrides={"max_isometric_force": f_max})
    time = np.arange(400) * 1e-3
    activation = np.where((time > 0.05) & (time < 0.3), 1.0, 0.0)[:, None] * np.linspace(0.2, 1.0, n)
    length = pset.si("reference_length") + 2e-3 * np.sin(2 * np.pi * 3.0 * time)[:, None] * np.ones(n)
    stepped = simulate(model, time, activation, length).outputs["total_force"]
    series = simulate_total_force(model, time, activation, length)
    np.testing.assert_allclose(series, stepped, rtol=1e-12, atol=1e-12)
    assert np.ptp(series[:, 0]) > 0.01 * f_max[0]  # the run does exercise the muscle


@pytest.mark.parametrize(("change", "message"), [
    ({"activation": np.nan}, "activation contains NaN or inf"),
    ({"length": np.inf}, "length contains NaN or inf"),
    ({"activation": 1.5}, r"activation must lie in \[0, 1\]"),
    ({"activation": -0.1}, r"activation must lie in \[0, 1\]"),
    ({"length": 0.0}, r"length must be positive \[m\]"),
])
def test_the_driver_refuses_bad_inputs_with_their_reason(cat_params, change, message):
    """Both driver entry points (all states, force only) check the series the same way."""
    model = make_model("hill", cat_params)
    time = np.arange(5) * 1e-3
    inputs = {"activation": np.full((5, 3), 0.5), "length": np.full((5, 3), 0.07)}
    for name, value in change.items():
        inputs[name][3, 1] = value
    for run in (simulate, simulate_total_force):
        with pytest.raises(ValueError, match=message):
            run(model, time, inputs["activation"], inputs["length"])
        with pytest.raises(ValueError, match="N must be at least one muscle"):
            run(model, time, np.empty((5, 0)), np.empty((5, 0)))


def test_kernel_cache_is_keyed_by_every_source_the_kernels_compile_from(tmp_path):
    """numba re-validates a cached function against its own file only; the kernels'
    cache directory is named by a digest of all of their sources, so an edit to a
    helper in another file (kernels/curves.py, say) cannot leave stale code running."""
    from wfm_core.kernels import hill, wfm
    from wfm_core.kernels.jit import KERNEL_SOURCES, SOURCE_DIGEST, KernelCacheLocator, cache_root, source_digest

    assert {p.name for p in KERNEL_SOURCES} >= {"curves.py", "solver.py", "wfm.py", "solvers.py", "__init__.py"}
    for dispatcher in (wfm.step, wfm.run, hill.outputs):
        locator = dispatcher._cache._impl.locator
        assert isinstance(locator, KernelCacheLocator)
        assert locator.get_cache_path().startswith(str(cache_root() / SOURCE_DIGEST))
    a, b = tmp_path / "a.py", tmp_path / "b.py"
    a.write_text("x = 1\n")
    b.write_text("y = 2\n")
    before = source_digest([a, b])
    b.write_text("y = 3\n")
    assert source_digest([a, b]) != before
    # Functions outside wfm_core/kernels keep numba's own cache locations.
    assert KernelCacheLocator.from_function(test_the_reference_path_can_be_chosen, str(a)) is None
