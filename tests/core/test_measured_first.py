"""Measured first: what the isometric and passive trials decide (the passive element, the
reference length, each session's strength and activation dynamics) is fitted to them
alone, then held while the stretches decide the mechanism (`wfm fit --measured-first`)."""

from __future__ import annotations

import shutil

import numpy as np
import pytest
import yaml

from tests.core.test_fitting import _start_set
from tests.helpers.recordings import self_recorded_file, write_file
from wfm_core.cli import main
from wfm_core.evaluation import load_experiments
from wfm_core.fitting import SESSION_PARAMETERS, FitProblem, fit, measured_first_fit, measured_first_split
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set

PASSIVE = {"passive_strain_at_one_norm_force": 0.55, "passive_shape": 4.0}  # the passive element [1]
MECHANISM = {"titin_exp_rate": 260.0}  # what only the stretch shows [1/m]
SESSIONS = {"session_a.csv": {"max_isometric_force": 20.0, "activation_time_constant": 0.045,
                              "deactivation_time_constant": 0.09},
            "session_b.csv": {"max_isometric_force": 23.0, "activation_time_constant": 0.02,
                              "deactivation_time_constant": 0.16}}
FREE = (*PASSIVE, *MECHANISM, *SESSION_PARAMETERS)


@pytest.fixture(scope="module")
def planted(tmp_path_factory):
    """Two sessions recorded from the model itself (an active stretch, an isometric and a
    passive trial each), with the passive element and the mechanism planted."""
    folder = tmp_path_factory.mktemp("planted")
    start = _start_set(folder).with_free(*FREE)
    files = []
    for name, own in SESSIONS.items():
        sub = folder / name.removesuffix(".csv")
        sub.mkdir()
        truth = start.with_values(**PASSIVE, **MECHANISM, **own)
        recorded = self_recorded_file(sub, make_model("wfm-exp", truth, topology="parallel"))
        files.append(str(shutil.move(recorded, folder / name)))
    return start, files


def _problem(start, files):
    experiments = load_experiments(files, stim_on=1.0, stim_off=6.0)
    return FitProblem("wfm-exp", start, experiments, "parallel", 1e-3, per_session=SESSION_PARAMETERS)


def test_the_split_puts_what_the_isometric_and_passive_trials_decide_first(planted):
    start, files = planted
    first, second = measured_first_split(_problem(start, files))
    assert set(first) == {*PASSIVE, *SESSION_PARAMETERS} and second == list(MECHANISM)


def test_a_measured_first_fit_recovers_the_planted_passive_element_sessions_and_mechanism(planted):
    start, files = planted
    result = measured_first_fit(_problem(start, files), starts=1, progress=None)
    assert result.converged and result.rms_N < 0.01
    for name, value in {**PASSIVE, **MECHANISM}.items():
        assert result.params.si(name) == pytest.approx(value, rel=0.01), name
    for file, own in SESSIONS.items():
        for name, value in own.items():
            assert result.sessions[file][name] == pytest.approx(value, rel=0.01), (file, name)
    stage = result.first_stage
    assert stage is not None and stage["trials"] == ["session_a/2", "session_a/3", "session_b/2", "session_b/3"]
    assert set(stage["parameters"]) == set(PASSIVE) and set(stage["per_session"]) == set(SESSION_PARAMETERS)
    assert stage["convergence"]["converged"]
    # The set has every parameter the problem had free free again: a refit starts from it.
    assert {n for n, p in result.params.parameters.items() if p.fit} == set(FREE)


def test_the_stretches_cannot_move_what_the_first_stage_decided(planted, tmp_path):
    """The active stretch's force changed by a tenth: the passive element and the
    sessions stay as the isometric and passive trials put them, to the bit; only the
    mechanism moves (where a one-stage fit moves everything)."""
    start, files = planted
    changed = []
    for file in files:
        experiments = load_experiments([file], stim_on=1.0, stim_off=6.0)
        forces = {e.trial.id.split("/")[-1]: e.measured.force * (1.1 if e.trial.kind == "active_stretch" else 1.0)
                  for e in experiments}
        lengths = {e.trial.id.split("/")[-1]: e.measured.length_change for e in experiments}
        sub = tmp_path / f"changed_{len(changed)}"
        sub.mkdir()
        changed.append(str(write_file(sub / file.rsplit("/", 1)[-1], experiments[0].measured.time, forces, lengths)))
    original = measured_first_fit(_problem(start, files), starts=1, progress=None)
    moved = measured_first_fit(_problem(start, changed), starts=1, progress=None)
    for name in PASSIVE:
        assert moved.params.si(name) == original.params.si(name), name
    assert moved.sessions == original.sessions
    assert moved.params.si("titin_exp_rate") != pytest.approx(original.params.si("titin_exp_rate"), rel=0.01)
    one_stage = fit("wfm-exp", start, _problem(start, changed).experiments, topology="parallel", dt=1e-3,
                    per_session=SESSION_PARAMETERS, progress=None)
    assert one_stage.params.si("passive_shape") != original.params.si("passive_shape")


def test_a_measured_first_fit_refuses_what_it_cannot_do(planted, tmp_path):
    start, files = planted
    problem = _problem(start, files)
    no_passive = FitProblem("wfm-exp", start, [e for e in problem.experiments if e.trial.kind != "passive_stretch"],
                            "parallel", 1e-3)
    with pytest.raises(ValueError, match="needs an isometric and a passive trial"):
        measured_first_fit(no_passive, starts=1, progress=None)
    only_first = FitProblem("wfm-exp", start.with_free(*PASSIVE), problem.experiments, "parallel", 1e-3)
    with pytest.raises(ValueError, match="without --measured-first"):
        measured_first_fit(only_first, starts=1, progress=None)
    only_mechanism = FitProblem("wfm-exp", start.with_free(*MECHANISM), problem.experiments, "parallel", 1e-3)
    with pytest.raises(ValueError, match="needs one of reference_length"):
        measured_first_fit(only_mechanism, starts=1, progress=None)


def test_held_sessions_cannot_also_be_searched(planted):
    start, files = planted
    problem = _problem(start, files)
    with pytest.raises(ValueError, match="both searched and held: max_isometric_force"):
        fit("wfm-exp", start, problem.experiments, topology="parallel", per_session=SESSION_PARAMETERS,
            held_sessions={"session_a.csv": {"max_isometric_force": 20.0}}, progress=None)


def test_wfm_fit_measured_first_writes_the_first_stage_and_each_parameters_source(planted, tmp_path, capsys):
    start, files = planted
    params = tmp_path / "start.yaml"
    params.write_text(yaml.safe_dump(start.to_document()))
    out = tmp_path / "fitted.yaml"
    assert main(["fit", "--model", "wfm-exp", "--topology", "parallel", "--data", *files, "--stim-on", "1",
                 "--stim-off", "6", "--params", str(params), "--out", str(out), "--starts", "1", "--per-session",
                 "--measured-first"]) == 0
    printed = capsys.readouterr().out
    assert "first stage (" in printed and "session_a/3" in printed
    fitted = load_parameter_set(out)
    record = fitted.extra["fitted"]
    assert record["command"].endswith("--per-session --measured-first")
    assert record["first_stage"]["trials"] == ["session_a/2", "session_a/3", "session_b/2", "session_b/3"]
    assert "isometric and passive trials" in fitted["passive_shape"].source
    assert "measured first" in fitted["max_isometric_force"].source
    assert "isometric and passive" not in fitted["titin_exp_rate"].source
    # Where each value comes from, read back from its source.
    assert fitted["passive_shape"].source_kind == "fitted: isometric and passive"
    assert fitted["titin_exp_rate"].source_kind == "fitted"
    assert fitted["optimal_fiber_length"].source_kind == "literature"  # Millard et al. 2023
    assert fitted["fv_curvature"].source_kind == "derived"
    assert fitted.si("passive_shape") == pytest.approx(PASSIVE["passive_shape"], rel=0.01)
    assert np.isfinite(record["first_stage"]["rms_residual_N"])
