"""`wfm fit` with impedance targets (Kirsch 1994 Fig. 12) beside the ramps: the joint
objective's targets, its weighting, and that it finds what it is pointed at."""

from __future__ import annotations

import numpy as np
import pytest

from tests.helpers import ROOT
from wfm_core.evaluation import load_experiments
from wfm_core.fitting import BatchedSimulator, ImpedanceObjective, fit
from wfm_core.impedance import (
    KIRSCH_AMPLITUDE_M,
    KIRSCH_BANDWIDTH_HZ,
    ImpedanceTargets,
    impedance,
    isometric_force_curve,
    kirsch_targets,
    optimal_length,
)
from wfm_core.models import make_model

KIRSCH = ROOT / "data" / "kirsch_1994"
FREE = "titin_strain_at_one_norm_force"  # the series titin's compliance: it sets K


@pytest.fixture(scope="module")
def isometric(hl_files):
    """One short trial: the force part of the objective, kept small."""
    return [e for e in load_experiments([str(hl_files[0])]) if e.trial.id == "7A/44"]


def test_kirsch_targets_are_the_digitised_points_near_each_force():
    t = kirsch_targets(KIRSCH, [1.0, 11.0])
    assert t.forces_N == (1.0, 11.0)
    assert t.stiffness_N_per_mm == pytest.approx((0.545, 4.595), abs=1e-3)  # docs/validation.md, Impedance
    assert t.damping_Ns_per_mm[1] > t.damping_Ns_per_mm[0] > 0.0
    with pytest.raises(ValueError, match="no point within 0.75 N of 40 N"):
        kirsch_targets(KIRSCH, [40.0])


def _targets_of(model, forces):
    found = [impedance(model, f, KIRSCH_AMPLITUDE_M, KIRSCH_BANDWIDTH_HZ) for f in forces]
    return ImpedanceTargets(tuple(forces), tuple(r.stiffness_N_per_mm for r in found),
                            tuple(r.damping_Ns_per_mm for r in found))


def test_the_impedance_residuals_are_relative_errors_scaled_by_the_weight(cat_params, isometric):
    params = cat_params.with_free(FREE)
    model = make_model("series-titin", params)
    targets = _targets_of(model, [5.0])
    sim = BatchedSimulator("series-titin", params, [FREE], isometric, None, 1e-3)
    x0 = np.array([[c.to_unit(params.si(FREE)) for c in sim.coords]])
    objective = ImpedanceObjective(sim, targets, weight=2.0)
    np.testing.assert_allclose(objective.residuals(x0), 0.0, atol=1e-9)  # its own impedance: no error
    assert objective.scale == pytest.approx(2.0 * np.sqrt(sim.measured.size / 2))
    halved = ImpedanceTargets((5.0,), (targets.stiffness_N_per_mm[0] / 2,), targets.damping_Ns_per_mm)
    assert ImpedanceObjective(sim, halved, 2.0).residuals(x0)[0, 0] == pytest.approx(objective.scale * 1.0)
    with pytest.raises(ValueError, match="impedance weight: must be positive"):
        ImpedanceObjective(sim, targets, 0.0)


def test_a_heavily_weighted_joint_fit_recovers_the_planted_impedance(cat_params, isometric):
    """Targets made by the model at a planted titin compliance: the joint fit, weighted
    to the impedance, finds the compliance from another start."""
    planted = 1.6
    truth = make_model("series-titin", cat_params, overrides={FREE: planted})
    targets = _targets_of(truth, [5.0, 9.0])
    start = cat_params.with_values(**{FREE: 2.0}).with_free(FREE)
    result = fit("series-titin", start, isometric, impedance_targets=targets, impedance_weight=100.0,
                 max_evaluations=12, progress=None)
    assert result.params.si(FREE) == pytest.approx(planted, rel=0.02)
    np.testing.assert_allclose(result.impedance["stiffness_N_per_mm"], targets.stiffness_N_per_mm, rtol=0.02)


def test_a_target_force_the_muscle_cannot_hold_counts_as_its_shortfall(cat_params, isometric):
    """The cat set's series-titin muscle bears more than 1 N passively at optimal length:
    a 1 N target is measured at that passive force, and the shortfall is an error."""
    params = cat_params.with_free(FREE)
    sim = BatchedSimulator("series-titin", params, [FREE], isometric, None, 1e-3)
    x0 = np.array([[c.to_unit(params.si(FREE)) for c in sim.coords]])
    targets = ImpedanceTargets((1.0, 9.0), (1.0, 1.0), (0.01, 0.01))
    objective = ImpedanceObjective(sim, targets, weight=1.0)
    _, forces = isometric_force_curve(make_model("series-titin", params),
                                      optimal_length(make_model("series-titin", params)))
    assert forces[0] > 1.0
    r = objective.residuals(x0)[0]
    np.testing.assert_allclose(r[4:], objective.scale * np.array([forces[0] - 1.0, 0.0]), rtol=1e-9)


def test_every_vector_of_a_batch_gets_the_impedance_it_has_alone(cat_params, isometric):
    """The objective measures all parameter vectors in one simulation: each row's K and B
    are those of a model made of that row's values alone, to the bit."""
    params = cat_params.with_free(FREE)
    sim = BatchedSimulator("series-titin", params, [FREE], isometric, None, 1e-3)
    targets = ImpedanceTargets((8.0, 12.0), (1.0, 2.0), (0.01, 0.02))
    objective = ImpedanceObjective(sim, targets, weight=1.0)
    x = np.array([[0.4], [0.5], [0.6]])
    k, b, _ = objective.measure(x)
    for row, value in enumerate(sim.values(x)[FREE]):
        alone = make_model("series-titin", params, overrides={FREE: float(value)})
        found = [impedance(alone, f, targets.amplitude_m, targets.bandwidth_hz) for f in targets.forces_N]
        assert list(k[row]) == [r.stiffness_N_per_mm for r in found]
        assert list(b[row]) == [r.damping_Ns_per_mm for r in found]
    assert k[0, 0] != k[2, 0]  # the rows differ: the batch does not repeat one muscle


def test_a_per_session_joint_fit_measures_the_impedance_at_the_sessions_mean(cat_params, hl_files):
    """Kirsch's muscle is none of the sessions: the impedance of a per-session set is its
    own (the sessions' mean strength), as a node runs it."""
    experiments = [e for e in load_experiments([str(f) for f in hl_files]) if e.trial.id in ("7A/44", "7C/60")]
    params = cat_params.with_free("max_isometric_force")
    names = ["max_isometric_force@" + f.name for f in hl_files]
    sim = BatchedSimulator("series-titin", params, names, experiments, None, 1e-3)
    targets = ImpedanceTargets((5.0,), (1.0,), (0.01,))
    objective = ImpedanceObjective(sim, targets, weight=1.0)
    x = np.array([[0.2, 0.6]])
    values = sim.values(x)
    mean = 0.5 * (values[names[0]][0] + values[names[1]][0])
    assert objective.set_values(x)["max_isometric_force"][0] == pytest.approx(mean, rel=1e-15)
    k, _, _ = objective.measure(x)
    at_mean = make_model("series-titin", params, overrides={"max_isometric_force": mean})
    assert k[0, 0] == impedance(at_mean, 5.0, targets.amplitude_m, targets.bandwidth_hz).stiffness_N_per_mm
    result = fit("series-titin", params, experiments, impedance_targets=targets, per_session=["max_isometric_force"],
                 max_evaluations=3, progress=None)
    assert set(result.sessions) == {f.name for f in hl_files} and result.impedance["stiffness_N_per_mm"]
