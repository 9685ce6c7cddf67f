"""Each model's one compiled source (wfm_core.physics) on the paths around it: one
parameter record per muscle, outputs over a whole simulation, the series runner split
across threads, the input checks, the parameter layout taken from the declaration, the
on-disk cache keyed by every source, and the same numbers with the compiler off."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import numpy as np
import pytest

from tests.helpers import CAT, ROOT, VARIANT_IDS, VARIANTS, params_for
from wfm_core.driver import simulate, simulate_total_force
from wfm_core.models import MODEL_CLASSES, make_model
from wfm_core.models.base import MIN_MUSCLES_PER_THREAD
from wfm_core.parameters import SCHEMA
from wfm_core.physics import MODEL_PHYSICS


@pytest.mark.parametrize(("kind", "topology"), VARIANTS, ids=VARIANT_IDS)
def test_each_muscle_reads_its_own_parameter_record(kind, topology):
    """Fitting batches muscles with different parameters: each muscle's column is its own."""
    pset = params_for(kind, topology)
    f_max = pset.si("max_isometric_force") * np.array([0.5, 1.0, 2.0])
    batched = make_model(kind, pset, topology=topology, overrides={"max_isometric_force": f_max})
    ref = pset.si("reference_length")
    length = ref + np.array([-2e-3, 0.0, 1e-3])
    state = batched.initial_state(1.0, length)
    for k in range(50):
        state = batched.step(state, np.ones(3), length + 1e-4 * k, 1e-3)
    for j in range(3):
        single = make_model(kind, pset, topology=topology, overrides={"max_isometric_force": f_max[j]})
        alone = single.initial_state(1.0, length[j:j + 1])
        for k in range(50):
            alone = single.step(alone, np.ones(1), length[j:j + 1] + 1e-4 * k, 1e-3)
        np.testing.assert_allclose(state[:, j], alone[:, 0], rtol=1e-12, atol=1e-15)


def test_outputs_cover_a_whole_simulation(variant):
    """outputs() on (n_states, T, N) states, as the driver calls it, gives each sample
    what outputs() of that sample's (n_states, N) state gives."""
    ref = np.mean(variant.p["reference_length"])
    length = ref + np.linspace(-1e-3, 1e-3, 4)
    states = np.stack([variant.initial_state(a, length) for a in (0.0, 0.5, 1.0)], axis=1)  # (S, 3, 4)
    lengths = np.broadcast_to(length, (3, 4))
    whole = variant.outputs(states, lengths)
    for k in range(3):
        alone = variant.outputs(np.ascontiguousarray(states[:, k]), length)
        for name in variant.output_names:
            assert whole[name].shape == (3, 4)
            np.testing.assert_array_equal(whole[name][k], alone[name], err_msg=name)


def test_mismatched_per_muscle_parameters_are_refused(cat_params):
    model = make_model("wfm-exp", cat_params, overrides={"max_isometric_force": np.array([20.0, 30.0])})
    with pytest.raises(ValueError, match="3 muscles, but per-muscle parameters have 2 values"):
        model.step(np.full((model.n_states, 3), 0.04), 1.0, 0.07, 1e-3)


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


def test_the_cache_is_keyed_by_every_source_the_physics_compiles_from(tmp_path):
    """numba re-validates a cached function against its own file only; the physics'
    cache directory is named by a digest of all of its sources, so an edit to a helper
    in another file (physics/curves.py, say) cannot leave stale code running."""
    from wfm_core.physics import hill, wfm
    from wfm_core.physics.jit import PHYSICS_SOURCES, SOURCE_DIGEST, PhysicsCacheLocator, cache_root, source_digest

    assert {p.name for p in PHYSICS_SOURCES} >= {"curves.py", "solver.py", "wfm.py", "muscle.py", "__init__.py"}
    for dispatcher in (wfm.step, wfm.run, hill.outputs):
        locator = dispatcher._cache._impl.locator
        assert isinstance(locator, PhysicsCacheLocator)
        assert locator.get_cache_path().startswith(str(cache_root() / SOURCE_DIGEST))
    a, b = tmp_path / "a.py", tmp_path / "b.py"
    a.write_text("x = 1\n")
    b.write_text("y = 2\n")
    before = source_digest([a, b])
    b.write_text("y = 3\n")
    assert source_digest([a, b]) != before
    # Functions outside wfm_core/physics keep numba's own cache locations.
    assert PhysicsCacheLocator.from_function(test_outputs_cover_a_whole_simulation, str(a)) is None


def test_every_declared_parameter_is_a_field_of_its_models_record():
    """The record layout is the declaration: each model's fields are its parameter
    groups and derived values in order, each once; every parameter a file may give is
    declared by some model, and each model reads only declared names."""
    declared = set(SCHEMA)
    for physics in MODEL_PHYSICS:
        groups = [spec.name for group in physics.PARAMETER_GROUPS for spec in group]
        assert list(physics.LAYOUT[:len(set(groups))]) == list(dict.fromkeys(groups))
        assert len(set(physics.LAYOUT)) == len(physics.LAYOUT)
        derived = [d.name for d in physics.DERIVED]
        assert set(physics.LAYOUT) == set(groups) | set(derived)
        assert set(groups) <= declared
        assert set(physics.DECAYS) <= set(physics.LAYOUT)
    assert declared == {spec.name for physics in MODEL_PHYSICS for group in physics.PARAMETER_GROUPS
                        for spec in group}


def test_models_of_one_physics_share_one_record_type(cat_params):
    """Numba finds a compiled function by the identity of its record argument's dtype:
    every set, variant and per-muscle width of one physics must hand it the same dtype
    object, or each call is typed afresh (the one-muscle step took 1.6-2.5x as long)."""
    for kind in MODEL_CLASSES:
        models = [make_model(kind, cat_params, overrides={"max_isometric_force": np.array([20.0, 21.0])})]
        models += [make_model(kind, cat_params.with_options(**options))
                   for options in (({}, {"wfm_ce_law": "damper"}) if kind.startswith("wfm") else ({},))]
        if kind.startswith("wfm"):
            models.append(make_model(kind, cat_params, topology="literal"))
        assert all(m.records.dtype is models[0].records.dtype for m in models), kind
        assert all(m._decay_for(1e-3).dtype is models[0]._decay_for(2e-3).dtype for m in models), kind
    layouts = {make_model(kind, cat_params).records.dtype for kind in MODEL_CLASSES}
    assert len(layouts) == len(MODEL_PHYSICS)  # the two WFM spring laws share one physics


@pytest.mark.parametrize("kind", sorted(MODEL_CLASSES))
def test_a_variant_reads_no_field_its_set_leaves_empty(cat_params, kind):
    """Fields a variant does not read are NaN in its record (the other titin spring,
    say): a variant that read one would give NaN, and none does."""
    for options in ({}, {"wfm_ce_law": "damper"}) if kind.startswith("wfm") else ({},):
        model = make_model(kind, cat_params.with_options(**options))
        empty = [name for name in model.records.dtype.names if np.isnan(model.records[name]).any()]
        if kind == "wfm-exp":
            assert "titin_linear_stiffness" in empty
        ref = cat_params.si("reference_length")
        state = model.initial_state(1.0, ref + np.array([-3e-3, 0.0, 3e-3]))
        for k in range(20):
            state = model.step(state, np.ones(3), ref + 1e-4 * k, 1e-3)
        forces = model.outputs(state, ref + 2e-3)
        assert np.isfinite(state).all() and all(np.isfinite(v).all() for v in forces.values()), (kind, empty)


NO_JIT_SCRIPT = """
import json, sys
import numpy as np
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.models.warm import VARIANTS, variant_label
params = load_parameter_set(sys.argv[1])
out = {}
for kind, options in VARIANTS:
    model = make_model(kind, params.with_options(**options))
    ref = params.si("reference_length")
    t = np.arange(60) * 1e-3
    activation = np.where(t > 0.01, 1.0, 0.0)[:, None] * np.ones(2)
    length = ref + 3e-3 * np.minimum(t, 0.03)[:, None] * np.array([10.0, 20.0])
    state = model.initial_state(0.0, length[0])
    out[variant_label(kind, options)] = model.total_force_series(state, activation, length, 1e-3).tolist()
print(json.dumps(out))
"""


def test_the_same_source_runs_as_plain_python():
    """NUMBA_DISABLE_JIT=1 runs the physics as Python (for a debugger): every variant
    gives the compiled forces to the last bit."""
    runs = {}
    for disabled in ("0", "1"):
        env = {**os.environ, "NUMBA_DISABLE_JIT": disabled}
        result = subprocess.run([sys.executable, "-c", NO_JIT_SCRIPT, str(CAT)], cwd=ROOT, env=env,
                                capture_output=True, text=True, timeout=600)
        assert result.returncode == 0, result.stderr
        runs[disabled] = json.loads(result.stdout)
    assert runs["0"].keys() == runs["1"].keys() and len(runs["0"]) == 10
    for label in runs["0"]:
        np.testing.assert_array_equal(np.array(runs["1"][label]), np.array(runs["0"][label]), err_msg=label)
