"""The WFM's hold mechanisms (options.wfm_hold_mechanism, docs/models.md): each does what
its description says, vanishes when its parameters make it vanish, and is refused where
it is not defined."""

from __future__ import annotations

import re

import numpy as np
import pytest

from tests.helpers.protocols import RAMP_END, RAMP_START, STIM_END, amplitude_series, cached_protocol, protocol_for
from wfm_core.driver import run_protocol
from wfm_core.models import make_model
from wfm_core.physics.wfm import titin_force

DT = 1e-3
MECHANISMS = ("titin_slip", "titin_activation", "ce_memory", "nonuniformity", "titin_slow_pool")
# Values at which each mechanism does nothing (the slip force far above any titin force
# of the harness's 6 mm stretch).
NEUTRAL = {"titin_slip": {"titin_slip_force": 1e6}, "titin_activation": {"titin_activation_stiffening": 0.0},
           "ce_memory": {"ce_memory_gain": 0.0}, "nonuniformity": {"nonuniformity_gain": 0.0},
           "titin_slow_pool": {"titin_slow_pool_share": 0.0}}


def _model(cat_params, mechanism="none", **overrides):
    return make_model("wfm-exp", cat_params.with_options(wfm_hold_mechanism=mechanism), overrides=overrides or None)


def _runs(model, protocol=None):
    return {r.trial.id: r for r in run_protocol(model, protocol or protocol_for(model), dt=DT)}


@pytest.fixture(scope="module")
def plain(cat_params):
    return _runs(_model(cat_params))


def _k(t):
    return int(round(t / DT))


@pytest.mark.parametrize("mechanism", MECHANISMS)
def test_a_mechanism_at_its_neutral_values_is_the_plain_model_to_the_last_bit(cat_params, plain, mechanism):
    runs = _runs(_model(cat_params, mechanism, **NEUTRAL[mechanism]))
    for trial, run in runs.items():
        for name, force in run.outputs.items():
            np.testing.assert_array_equal(force, plain[trial].outputs[name], err_msg=f"{trial} {name}")


def test_titin_slips_at_its_slip_force_and_keeps_what_it_slipped(cat_params, plain):
    slip_force = 0.8  # N, well below the plain model's titin force after the stretch
    model = _model(cat_params, "titin_slip", titin_slip_force=slip_force)
    stretch = _runs(model)["stretch"]
    assert plain["stretch"].outputs["titin_force"].max() > 2.0 * slip_force
    titin = stretch.outputs["titin_force"]
    bound = stretch.state_of(model, "titin_bound")
    assert np.all(titin <= bound * slip_force * (1.0 + 1e-9))
    assert titin.max() > 0.99 * slip_force
    assert np.all(stretch.state_of(model, "titin_stretch") <= model.records[0]["titin_slip_stretch"] * (1 + 1e-12))
    # Once titin is bound, the attachment moves only forward and only while titin is at
    # its slip stretch (in the ramp, and as the CE creeps longer in the hold).
    rest, titin_stretch = stretch.state_of(model, "titin_rest"), stretch.state_of(model, "titin_stretch")
    assert rest[_k(RAMP_END)] - rest[_k(RAMP_START)] > 1e-3
    bound_from = _k(RAMP_START - 0.5)
    moves = np.diff(rest[bound_from:])
    assert np.all(moves >= 0.0)
    moving = np.flatnonzero(moves > 0.0) + bound_from + 1
    np.testing.assert_allclose(titin_stretch[moving], model.records[0]["titin_slip_stretch"], rtol=1e-12)
    # What slipped is lost to passive force enhancement: less force after deactivation.
    after = _k(STIM_END + 0.4)
    assert stretch.outputs["total_force"][after] < plain["stretch"].outputs["total_force"][after] - 0.5


def test_activated_titin_is_stiffer_by_its_gain_and_relaxes_to_the_spring_at_rest(cat_params):
    gain = 2.0
    model = _model(cat_params, "titin_activation", titin_activation_stiffening=gain)
    run = _runs(model)["stretch"]
    a, bound, stretch = (run.state_of(model, n) for n in ("activation", "titin_bound", "titin_stretch"))
    spring = np.array([titin_force(b, x, model.records[0], model.variant[0])[0] for b, x in zip(bound, stretch)])
    np.testing.assert_allclose(run.outputs["titin_force"], (1.0 + gain * a) * spring, rtol=1e-12, atol=1e-15)
    k_hold = _k(STIM_END - 0.1)
    assert a[k_hold] > 0.99 and a[-1] < 0.1  # the check spans activation and rest
    assert spring[k_hold] > 0.1  # titin is stretched in the hold [N]


def test_the_ce_memory_builds_with_active_stretch_saturates_and_relaxes_with_its_time_constant(cat_params, plain):
    tau, m_max = 1.5, 0.3
    model = _model(cat_params, "ce_memory", ce_memory_gain=2.0, ce_memory_max=m_max, ce_memory_time_constant=tau)
    runs = _runs(model)
    memory = runs["stretch"].state_of(model, "ce_memory")
    assert np.all(memory <= m_max)
    # Isometric contractions are not stretches: at most what the CE's creep gives.
    assert runs["iso_long"].state_of(model, "ce_memory")[: _k(STIM_END)].max() < 0.02 * memory.max()
    # Built during the ramp: a 0.14 l_opt stretch at gain 2 gives at most 0.28.
    k_end = _k(RAMP_END)
    assert 0.1 < memory[k_end] <= 2.0 * 0.14
    # In the hold the CE stands nearly still, so the memory decays at its time constant.
    k0, k1 = _k(RAMP_END + 0.2), _k(STIM_END - 0.05)
    measured_tau = (k1 - k0) * DT / np.log(memory[k0] / memory[k1])
    assert measured_tau == pytest.approx(tau, rel=0.05)
    # It adds force in the hold, and less and less of it.
    extra = runs["stretch"].outputs["total_force"] - plain["stretch"].outputs["total_force"]
    assert extra[k0] > 0.5 and 0.0 < extra[k1] < extra[k0]
    # Gone with activation: after deactivation the force is nearly the plain model's.
    assert abs(extra[-1]) < 0.1 * extra[k0]


def test_the_ce_memory_is_lost_where_the_filaments_no_longer_overlap(cat_params):
    """Held by attached cross-bridges: pulled past filament overlap (f_L = 0) while
    active, the memory builds nothing and what it held is gone within milliseconds;
    where the filaments overlap it keeps its own time constant."""
    tau, m_max = 30.0, 0.3
    model = _model(cat_params, "ce_memory", ce_memory_gain=2.0, ce_memory_max=m_max, ce_memory_time_constant=tau)
    ref = float(model.p["reference_length"])
    index = model.state_index("ce_memory")
    for length, kept in ((ref, np.exp(-0.02 / tau)), (3.0 * ref, 0.0)):
        state = model.initial_state(1.0, length)
        state[index] = 0.5 * m_max
        for _ in range(20):  # 20 ms at full activation, the length held
            state = model.step(state, np.ones(1), np.full(1, length), DT)
        l_norm = float(state[model.state_index("ce_length"), 0] / model.p["optimal_fiber_length"])
        beyond = l_norm > float(model.p["active_fl_zero_long"])
        assert beyond == (length > ref), l_norm
        assert state[index, 0] == pytest.approx(0.5 * m_max * kept, rel=1e-3, abs=1e-6 * m_max)


def test_the_sarcomere_shift_grows_on_the_descending_limb_alone_and_evens_out_at_rest(cat_params, plain):
    model = _model(cat_params, "nonuniformity", nonuniformity_gain=0.5, nonuniformity_max=0.05,
                   nonuniformity_recovery_time_constant=0.3)
    runs = _runs(model)
    shift = runs["stretch"].state_of(model, "sarcomere_shift")
    k_end = _k(RAMP_END)
    assert 0.0 < shift[k_end] <= 0.05
    # While fully active the shift stays (the sarcomeres do not even out when stimulated).
    hold = shift[_k(RAMP_END + 0.1): _k(STIM_END)]
    assert np.ptp(hold) < 0.02 * hold[0]
    # It evens out once the muscle relaxes.
    relaxing = shift[_k(STIM_END + 0.1):]
    assert np.all(np.diff(relaxing) < 0.0) and relaxing[-1] < 0.5 * shift[_k(STIM_END)]
    # The overlapping sarcomeres are shorter: more active force on the descending limb.
    k = _k(STIM_END - 0.1)
    assert runs["stretch"].outputs["ce_force_active"][k] > plain["stretch"].outputs["ce_force_active"][k] + 0.2
    # A stretch wholly on the ascending limb (0.65 -> 0.79 l_opt) moves nothing.
    l_opt_mm = float(model.p["optimal_fiber_length"]) * 1e3
    ascending = cached_protocol(-0.35 * l_opt_mm, 6.0, round(l_opt_mm, 6))
    short = _runs(model, ascending)["stretch"]
    assert np.all(short.state_of(model, "sarcomere_shift") == 0.0)


def test_a_slow_pool_of_titin_keeps_bound_titin_and_passive_enhancement_longer(cat_params):
    """A 3 mm stretch at full activation, deactivation at 2 s, 6 s at rest. Once
    activation has fallen (titin's binding target below 1e-6), the bound fraction falls as
    (1 - phi) exp(-t / tau) + phi exp(-t / tau_slow) of its two pools, and the force
    above the same model without the slow pool grows as titin stays bound. Binding is
    one process: while stimulated, the bound fraction is the one-pool model's."""
    from wfm_core.driver import simulate
    from wfm_core.physics.binding import TITIN_BINDING_ACTIVATION

    phi, tau, tau_slow = 0.6, 0.8, 20.0
    slow_model = _model(cat_params, "titin_slow_pool", titin_slow_pool_share=phi,
                        titin_slow_pool_release_time_constant=tau_slow, titin_release_time_constant=tau)
    one_pool = _model(cat_params, titin_release_time_constant=tau)
    ref = cat_params.si("reference_length")
    t = np.arange(0.0, 8.0, DT)
    activation = np.where(t < 2.0, 1.0, 0.0)
    length = ref + np.clip((t - 1.0) / 0.3, 0.0, 1.0) * 3e-3
    runs = {name: simulate(m, t, activation, length) for name, m in (("slow", slow_model), ("one", one_pool))}
    bound = {name: r.state[:, slow_model.state_index("titin_bound"), 0] for name, r in runs.items()}
    slow = runs["slow"].state[:, slow_model.state_index("titin_bound_slow"), 0]
    k_off = _k(2.0)
    np.testing.assert_allclose(bound["slow"][:k_off], bound["one"][:k_off], rtol=0, atol=1e-12)
    a = runs["slow"].state[:, slow_model.state_index("activation"), 0]
    # From here on the binding target (3 x^2 - 2 x^3 of a over the threshold) is below 1e-6.
    k0 = int(np.argmax((t > 2.0) & (a < 6e-4 * TITIN_BINDING_ACTIVATION))) + 1
    k1 = len(t) - 1
    span = (k1 - k0) * DT
    fast0 = (bound["slow"][k0] - phi * slow[k0]) / (1.0 - phi)
    expected = (1.0 - phi) * fast0 * np.exp(-span / tau) + phi * slow[k0] * np.exp(-span / tau_slow)
    assert bound["slow"][k1] == pytest.approx(expected, rel=1e-3)
    assert bound["slow"][k1] > 50.0 * bound["one"][k1]
    gain = runs["slow"].outputs["total_force"][:, 0] - runs["one"].outputs["total_force"][:, 0]
    assert abs(gain[k_off - 1]) < 1e-9 and gain[k1] > 0.2


def test_with_a_shared_capacity_the_active_enhancement_gives_way_as_titin_bears_more(cat_params):
    """The muscle's FE - PFE falls from about 1.3 N after 3 mm to about 0 after 9 mm
    while PFE grows (docs/validation.md). On a synthetic series of 2-8 mm stretches the
    stretch memory alone makes FE - PFE grow with amplitude; sharing its capacity with
    titin's force makes it fall, to nearly nothing once titin fills the capacity, with
    PFE (titin bound after deactivation) the same."""
    amplitudes = (2.0, 4.0, 6.0, 8.0)
    protocol = amplitude_series(amplitudes)
    values = {"ce_memory_gain": 5.0, "ce_memory_max": 0.08}
    active, passive = {}, {}
    for option in ("ce_memory", "ce_memory+shared_capacity"):
        model = _model(cat_params, option, **values)
        runs = _runs(model, protocol)
        for a in amplitudes:
            force = {kind: runs[f"{kind} {a}"].outputs["total_force"] for kind in ("stretch", "isometric", "passive")}
            fe = force["stretch"][_k(STIM_END - 0.05)] - force["isometric"][_k(STIM_END - 0.05)]
            pfe = force["stretch"][_k(4.5)] - force["passive"][_k(4.5)]
            active[option, a], passive[option, a] = fe - pfe, pfe
    alone = [active["ce_memory", a] for a in amplitudes]
    shared = [active["ce_memory+shared_capacity", a] for a in amplitudes]
    assert np.all(np.diff(alone) > 0.0)  # the memory alone: more active enhancement, the more stretch
    assert np.all(np.diff(shared) < 0.0)  # shared: less, the more titin bears
    assert shared[0] > 0.5 and shared[-1] < 0.2 * shared[0]
    assert alone[-1] > 5.0 * shared[-1]
    # PFE is titin's after deactivation, where the memory has gone with activation: alike.
    for a in amplitudes:
        assert passive["ce_memory+shared_capacity", a] == pytest.approx(passive["ce_memory", a], abs=0.02)
    assert passive["ce_memory", amplitudes[-1]] > 4.0 * passive["ce_memory", amplitudes[0]]


def test_a_shared_capacity_with_no_memory_is_the_plain_model_and_alone_is_refused(cat_params, plain):
    """It changes the stretch memory only: at ce_memory_gain 0 the plain model to the last
    bit; without ce_memory it is refused, naming what it needs."""
    runs = _runs(_model(cat_params, "ce_memory+shared_capacity", ce_memory_gain=0.0))
    for trial, run in runs.items():
        for name, force in run.outputs.items():
            np.testing.assert_array_equal(force, plain[trial].outputs[name], err_msg=f"{trial} {name}")
    for option in ("shared_capacity", "titin_slip+shared_capacity"):
        with pytest.raises(ValueError, match="shared_capacity changes ce_memory and needs it too"):
            _model(cat_params, option)


def test_wound_titin_takes_up_its_slack_as_the_ce_shortens_and_bears_the_stretch_from_its_start(cat_params):
    """With a compliant series element (2 N/mm) the CE shortens by millimetres as force
    rises after activation, below the length titin bound at. Without winding the bound
    titin is slack until the stretch brings the CE back there; wound, its rest follows
    the shortening CE (its stretch never below 0), so it bears the whole stretch: more
    titin force in the hold, the same force before the ramp (titin's is 0 either way
    while the CE shortens)."""
    compliant = {"series_stiffness": 2000.0}  # [N/m]
    plain_model = _model(cat_params, **compliant)
    wound_model = _model(cat_params, "titin_winding", **compliant)
    plain_run, wound_run = _runs(plain_model)["stretch"], _runs(wound_model)["stretch"]
    k_ramp = _k(RAMP_START)
    ce, rest = (plain_run.state_of(plain_model, n) for n in ("ce_length", "titin_rest"))
    assert rest[k_ramp] - ce[k_ramp] > 1e-3  # the plain model's titin is over 1 mm slack at the ramp
    assert plain_run.outputs["titin_force"][k_ramp] == 0.0
    wound_stretch = wound_run.state_of(wound_model, "titin_stretch")
    assert np.all(wound_stretch >= 0.0)
    np.testing.assert_array_equal(wound_run.outputs["total_force"][:k_ramp], plain_run.outputs["total_force"][:k_ramp])
    k_hold = _k(STIM_END - 0.05)
    assert wound_run.outputs["titin_force"][k_hold] > plain_run.outputs["titin_force"][k_hold] + 1.0


def test_a_hold_mechanism_outside_the_parallel_topology_or_unknown_is_refused(cat_params):
    with pytest.raises(ValueError, match="options.wfm_hold_mechanism: 'ce_memory' needs the parallel topology"):
        make_model("wfm-exp", cat_params.with_options(wfm_hold_mechanism="ce_memory"), topology="literal")
    for bad in ("glue", "ce_memory+glue", "ce_memory+ce_memory", "none+ce_memory", ""):
        with pytest.raises(ValueError, match=re.escape(f"options.wfm_hold_mechanism: {bad!r} is not 'none' or one or")):
            _model(cat_params, bad)


def test_combined_mechanisms_add_both_parameter_groups_and_act_together(cat_params, hl_protocol):
    """A mechanism that does nothing (stiffening 0, a slip force never reached) leaves its
    partner's forces bit for bit; two that act both change them."""
    memory = _model(cat_params, "ce_memory")
    both = _model(cat_params, "titin_activation+ce_memory")  # order does not matter
    assert set(both.required_parameters) == set(memory.required_parameters) | {"titin_activation_stiffening"}
    trials = ["7A/50", "7A/44"]
    forces = {}
    for label, option, values in (("memory", "ce_memory", {}),
                                  ("memory, inert stiffening", "ce_memory+titin_activation",
                                   {"titin_activation_stiffening": 0.0}),
                                  ("memory, slip never reached", "titin_slip+ce_memory", {"titin_slip_force": 60.0}),
                                  ("memory and nonuniformity", "ce_memory+nonuniformity", {})):
        pset = cat_params.with_options(wfm_hold_mechanism=option)
        pset = pset.with_values(**values) if values else pset
        runs = run_protocol(make_model("wfm-exp", pset), hl_protocol, trial_ids=trials)
        forces[label] = np.concatenate([r.outputs["total_force"] for r in runs])
    assert np.array_equal(forces["memory"], forces["memory, inert stiffening"])
    assert np.array_equal(forces["memory"], forces["memory, slip never reached"])
    assert np.abs(forces["memory and nonuniformity"] - forces["memory"]).max() > 0.1


@pytest.mark.parametrize("mechanism", MECHANISMS)
def test_a_mechanism_adds_its_parameters_and_nothing_else(cat_params, mechanism):
    plain_names = set(_model(cat_params).required_parameters)
    added = set(_model(cat_params, mechanism).required_parameters) - plain_names
    assert added and all(name.startswith(mechanism) for name in added)
    assert all(cat_params[name].fit for name in added)  # the cat set frees them for the fit
