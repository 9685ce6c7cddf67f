"""Sessions fitted as sessions: what a session's isometric trials decide (strength,
activation and deactivation time constants) is fitted once per data file and the
mechanism shared (`wfm fit --per-session`); a new session is predicted from its own
isometric trials (`wfm evaluate --calibrate-session`)."""

from __future__ import annotations

import json
import shutil

import pytest
import yaml

from tests.core.test_fitting import _start_set
from tests.helpers.recordings import self_recorded_file
from wfm_core.cli import main
from wfm_core.evaluation import load_experiments
from wfm_core.fitting import SESSION_PARAMETERS, FitProblem, calibrate_session, fit, multistart_fit, session_sets
from wfm_core.models import make_model
from wfm_core.parameters import ParameterFileError, load_parameter_set, parameter_set_from_document

SHARED = {"titin_exp_rate": 260.0}  # the mechanism both sessions share [1/m]
# Two sessions of one muscle: a weaker, slower one and a stronger, faster one [SI].
SESSIONS = {"session_a.csv": {"max_isometric_force": 20.0, "activation_time_constant": 0.045,
                              "deactivation_time_constant": 0.09},
            "session_b.csv": {"max_isometric_force": 23.0, "activation_time_constant": 0.02,
                              "deactivation_time_constant": 0.16}}


def _free_set(folder, names):
    """The cat set with exactly `names` free."""
    return _start_set(folder).with_free(*names)


@pytest.fixture(scope="module")
def sessions(tmp_path_factory):
    """Both sessions recorded from the model itself, with the shared value planted."""
    folder = tmp_path_factory.mktemp("sessions")
    start = _free_set(folder, (*SHARED, *SESSION_PARAMETERS))
    files = []
    for name, own in SESSIONS.items():
        sub = folder / name.removesuffix(".csv")
        sub.mkdir()
        truth = start.with_values(**SHARED, **own)
        recorded = self_recorded_file(sub, make_model("wfm-exp", truth, topology="parallel"))
        files.append(str(shutil.move(recorded, folder / name)))
    return start, files


def test_a_per_session_fit_recovers_each_sessions_values_and_the_shared_mechanism(sessions):
    start, files = sessions
    experiments = load_experiments(files, stim_on=1.0, stim_off=6.0)
    result = fit("wfm-exp", start, experiments, topology="parallel", dt=1e-3, per_session=SESSION_PARAMETERS,
                 progress=None)
    assert result.converged and result.rms_N < 0.01
    assert result.params.si("titin_exp_rate") == pytest.approx(SHARED["titin_exp_rate"], rel=0.01)
    assert set(result.sessions) == set(SESSIONS)  # by file name
    for file, own in result.sessions.items():
        for name, value in SESSIONS[file].items():
            assert own[name] == pytest.approx(value, rel=0.01), (file, name)
    # The set's own value of a per-session parameter is the sessions' mean.
    assert result.params.si("max_isometric_force") == pytest.approx(21.5, rel=0.01)
    # One strength for both sessions cannot make both: the shared fit is worse, and its
    # mechanism drifts to make up for the strength it lacks.
    shared = fit("wfm-exp", start, experiments, topology="parallel", dt=1e-3, progress=None)
    assert shared.rms_N > 10 * result.rms_N


def test_a_per_session_multistart_fit_is_the_same_inline_and_its_labels_name_each_file(sessions):
    start, files = sessions
    experiments = load_experiments(files, stim_on=1.0, stim_off=6.0)
    problem = FitProblem("wfm-exp", start, experiments, "parallel", 1e-3, per_session=SESSION_PARAMETERS)
    free = start.free_parameters(make_model("wfm-exp", start, topology="parallel").required_parameters)
    expanded = [[f"{n}@{f}" for f in SESSIONS] if n in SESSION_PARAMETERS else [n] for n in free]
    assert problem.free() == [label for labels in expanded for label in labels]
    result = multistart_fit(problem, starts=2, seed=0, progress=None)
    assert result.params.si("titin_exp_rate") == pytest.approx(SHARED["titin_exp_rate"], rel=0.01)
    assert result.sessions["session_b.csv"]["max_isometric_force"] == pytest.approx(23.0, rel=0.01)
    assert set(result.starts.spread) == set(problem.free())


def test_with_one_session_a_per_session_fit_is_the_shared_fit(sessions):
    start, files = sessions
    experiments = load_experiments([files[1]], stim_on=1.0, stim_off=6.0)
    shared = multistart_fit(FitProblem("wfm-exp", start, experiments, "parallel", 1e-3), starts=2, seed=3,
                            progress=None)
    own = multistart_fit(FitProblem("wfm-exp", start, experiments, "parallel", 1e-3,
                                    per_session=SESSION_PARAMETERS), starts=2, seed=3, progress=None)
    assert own.cost == shared.cost
    assert dict(own.params.parameters) == dict(shared.params.parameters)
    assert own.sessions == {"session_b.csv": {n: shared.params.si(n) for n in SESSION_PARAMETERS}}


def test_a_per_session_parameter_must_be_free_and_sessions_need_distinct_names(sessions, tmp_path):
    start, files = sessions
    experiments = load_experiments(files, stim_on=1.0, stim_off=6.0)
    held = _free_set(tmp_path, ("titin_exp_rate",))
    with pytest.raises(ValueError, match="per-session parameters must be free .*max_isometric_force"):
        fit("wfm-exp", held, experiments, topology="parallel", per_session=("max_isometric_force",), progress=None)
    twin = tmp_path / "twin"
    twin.mkdir()
    copy = shutil.copy(files[0], twin / "session_a.csv")
    with pytest.raises(ValueError, match="two data files share a file name"):
        fit("wfm-exp", start, load_experiments([files[0], str(copy)], stim_on=1.0, stim_off=6.0),
            topology="parallel", per_session=SESSION_PARAMETERS, progress=None)


def test_calibrating_a_session_recovers_its_activation_dynamics_from_the_isometric_trials(sessions):
    start, files = sessions
    experiments = load_experiments([files[0]], stim_on=1.0, stim_off=6.0)
    mechanism = start.with_values(**SHARED)  # the session's values are the set's defaults
    (file, result), = calibrate_session("wfm-exp", mechanism, experiments, topology="parallel", dt=1e-3,
                                        progress=None).items()
    assert file == files[0]
    for name, value in SESSIONS["session_a.csv"].items():
        assert result.params.si(name) == pytest.approx(value, rel=0.01), name
    assert result.params.si("titin_exp_rate") == mechanism.si("titin_exp_rate")  # the mechanism is not touched


def test_wfm_fit_per_session_writes_each_session_and_evaluate_scores_each_as_fitted(sessions, tmp_path, capsys):
    start, files = sessions
    doc = start.to_document()
    params = tmp_path / "start.yaml"
    params.write_text(yaml.safe_dump(doc))
    out = tmp_path / "fitted.yaml"
    common = ["--model", "wfm-exp", "--topology", "parallel", "--data", *files, "--stim-on", "1", "--stim-off", "6"]
    assert main(["fit", *common, "--params", str(params), "--out", str(out), "--starts", "1", "--per-session"]) == 0
    capsys.readouterr()
    fitted = load_parameter_set(out)
    record = fitted.extra["fitted"]
    assert record["command"].endswith("--per-session")
    assert set(record["sessions"]) == set(SESSIONS)
    assert record["sessions"]["session_b.csv"]["max_isometric_force"]["unit"] == fitted["max_isometric_force"].unit
    assert "once per session" in fitted["activation_time_constant"].source
    by_session = session_sets(fitted)
    assert by_session["session_a.csv"].si("activation_time_constant") == pytest.approx(0.045, rel=0.01)
    # As fitted, each session with its own values: every trial is reproduced.
    assert main(["evaluate", *common, "--params", str(out), "--json"]) == 0
    scored = json.loads(capsys.readouterr().out)
    assert scored["mean"]["r2_stimulated"] > 0.9999
    # The same files calibrated from the sessions' mean: the isometric trials decide them again.
    assert main(["evaluate", *common, "--params", str(out), "--json", "--calibrate-session"]) == 0
    calibrated = json.loads(capsys.readouterr().out)
    assert calibrated["mean"]["r2_stimulated"] > 0.9999
    (a, b) = calibrated["calibration"]
    assert a["value_N"] == pytest.approx(20.0, rel=0.01) and b["value_N"] == pytest.approx(23.0, rel=0.01)
    assert b["time_constants_s"]["activation_time_constant"] == pytest.approx(0.02, rel=0.01)


@pytest.mark.parametrize("sessions_block, message", [
    ([1, 2], "expected a mapping of data file name"),
    ({}, "expected a mapping of data file name"),
    ({"a.csv": 3}, "expected file name -> "),
    ({"a.csv": {"no_such_parameter": {"value": 1, "unit": "N"}}}, r"a.csv.no_such_parameter: expected a parameter"),
    ({"a.csv": {"max_isometric_force": {"value": "lots", "unit": "N"}}}, "value must be a number"),
    ({"a.csv": {"max_isometric_force": {"value": True, "unit": "N"}}}, "value must be a number"),
    ({"a.csv": {"max_isometric_force": {"value": 20, "unit": "s"}}}, r"a.csv.max_isometric_force: .*\bs\b"),
    ({"a.csv": {"max_isometric_force": {"value": 1e9, "unit": "N"}}}, r"a.csv.max_isometric_force: .*outside"),
    ({"a.csv": {"max_isometric_force": {"value": float("nan"), "unit": "N"}}}, r"a.csv.max_isometric_force: .*outside"),
    ({"a.csv": {"max_isometric_force": {"value": 20, "unit": "N", "extra": 1}}}, "expected a parameter"),
])
def test_a_hostile_sessions_block_is_refused_at_load_naming_the_key(tmp_path, sessions_block, message):
    """A set is refused when it is read, by whatever reads it (the CLI, the nodes), not
    when a session is first used."""
    doc = _start_set(tmp_path).to_document()
    doc["fitted"] = {"model": "wfm-exp", "sessions": sessions_block}
    with pytest.raises(ParameterFileError, match=r"hostile.yaml: fitted.sessions.*" + message):
        parameter_set_from_document(doc, "hostile.yaml")
