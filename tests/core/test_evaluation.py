"""`wfm evaluate`: a model scored against data it produced itself scores R^2 = 1 and the
same enhancement; on the real files the JSON has the documented shape."""

from __future__ import annotations

import json
from dataclasses import replace

import numpy as np
import pytest

from tests.helpers import CAT, CONFIG
from tests.helpers.recordings import self_recorded_file, synthetic_file, write_file
from wfm_core.cli import main
from wfm_core.evaluation import (
    amplitude_interpolation,
    evaluate,
    evaluate_forces,
    load_experiments,
    partner,
    recordings_baseline,
    simulate_experiments,
)
from wfm_core.experiments import ExperimentFileError, load_herzog_leonard
from wfm_core.metrics import kept_fraction
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set


def test_model_scores_perfectly_against_itself(tmp_path):
    model = make_model("wfm-exp", load_parameter_set(CAT), topology="parallel")
    experiments = load_experiments([str(self_recorded_file(tmp_path, model))], stim_on=1.0, stim_off=6.0)
    assert [e.trial.kind for e in experiments] == ["active_stretch", "isometric", "passive_stretch"]
    result = evaluate("wfm-exp", experiments, simulate_experiments(model, experiments))
    stretch = result["trials"][0]
    for key in ("r2_stretch", "r2_hold", "r2_stimulated"):
        assert stretch[key] > 0.99999, key
    assert stretch["fe_simulated_N"] == pytest.approx(stretch["fe_measured_N"], abs=1e-6)
    assert stretch["fe_measured_N"] > 0.5  # the parallel WFM enhances force
    assert stretch["pfe_simulated_N"] == pytest.approx(stretch["pfe_measured_N"], abs=1e-6)


def test_the_length_filter_barely_changes_a_clean_record(tmp_path):
    """Driven by exact ramps the model makes the 'measurement'; driven by the low-passed
    record (experiments.LENGTH_CUTOFF_HZ) it must reproduce it closely. The hold window
    is the sensitive one: its force barely varies, so the ramp corner's rounding (tens
    of ms) shows most there; and the CE's force-velocity curve (wfm_ce_law) feels the
    rounded velocity during the stretch. Measured with the cat starting set: R^2 stretch
    0.9969, hold 0.974, stimulated 0.9998 at the 10 Hz cutoff; a 7 Hz cutoff would give
    0.991, 0.948 and fail."""
    model = make_model("wfm-exp", load_parameter_set(CAT), topology="parallel")
    assert model.ce_law == "force_velocity"
    experiments = load_experiments([str(synthetic_file(tmp_path, model))], stim_on=1.0, stim_off=6.0)
    stretch = evaluate("wfm-exp", experiments, simulate_experiments(model, experiments))["trials"][0]
    assert stretch["r2_stretch"] > 0.995 and stretch["r2_stimulated"] > 0.999
    assert stretch["r2_hold"] > 0.95
    assert stretch["fe_simulated_N"] == pytest.approx(stretch["fe_measured_N"], abs=0.05)
    assert stretch["pfe_simulated_N"] == pytest.approx(stretch["pfe_measured_N"], abs=0.05)


def test_evaluate_json_on_the_real_files(hl_files, capsys):
    assert main(["evaluate", "--model", "hill", "--params", str(CAT), "--data", *map(str, hl_files), "--json"]) == 0
    result = json.loads(capsys.readouterr().out)
    assert result["model"] == "hill"
    assert len(result["trials"]) == 12
    keys = {"file", "trial", "kind", "speed_mm_s", "r2_stretch", "r2_hold", "r2_stimulated",
            "fe_measured_N", "fe_simulated_N", "pfe_measured_N", "pfe_simulated_N", "hold_rmse_N",
            "r2_hold_offset_removed", "fe_error_N", "pfe_error_N"}
    for row in result["trials"]:
        assert keys <= set(row)
        if row["kind"] == "active_stretch":
            # Herzog & Leonard: force after the stretch stays above the 9 mm isometric force.
            assert row["fe_measured_N"] > 1.0
    assert set(result["mean"]) == set(result["worst"]) == {"r2_stretch", "r2_hold", "r2_stimulated",
                                                           "r2_hold_offset_removed", "hold_rmse_N",
                                                           "fe_error_N", "pfe_error_N", "pfe_end_error_N"}
    assert all(np.isfinite(v) for v in result["mean"].values())
    for row in result["trials"]:
        if row["fe_error_N"] is not None:
            assert row["fe_error_N"] == pytest.approx(row["fe_simulated_N"] - row["fe_measured_N"], abs=1e-12)
    assert result["worst"]["fe_error_N"] == max(abs(r["fe_error_N"]) for r in result["trials"]
                                                if r["fe_error_N"] is not None)


def test_pfe_is_read_2_s_after_deactivation_and_at_the_records_end(hl_files):
    """A planted record: the measured traces as the 'simulation', but the 9 mm stretch's
    force fading by 0.2 N/s from deactivation. Its PFE error is the fade at 2 s and at
    the end both records cover; the kept fractions are the measured one (82.5 % for
    7A/50: 4.35 N at 2 s, 3.59 N at the end) and the planted one."""
    experiments = load_experiments([str(hl_files[0])])
    ids = [e.trial.id for e in experiments]
    i = ids.index("7A/50")
    k = partner(experiments[i], experiments, "passive_stretch")
    t = experiments[i].measured.time - experiments[i].measured.time[0]
    tk = experiments[k].measured.time - experiments[k].measured.time[0]
    off = experiments[i].trial.stimulation.off
    forces = [e.measured.force.copy() for e in experiments]
    forces[i] -= np.where(t > off, 0.2 * (t - off), 0.0)
    row = evaluate_forces("planted", experiments, forces)["trials"][i]
    dt = t[1] - t[0]
    end = min(t[-1], tk[-1]) - 0.1
    assert row["pfe_error_N"] == pytest.approx(-0.2 * (2.05 - dt / 2), abs=2e-3)
    assert row["pfe_end_error_N"] == pytest.approx(-0.2 * (end + 0.05 - dt / 2 - off), abs=2e-3)
    assert row["pfe_measured_N"] == pytest.approx(4.35, abs=0.01)
    assert row["pfe_end_measured_N"] == pytest.approx(3.59, abs=0.01)
    assert row["pfe_kept_measured"] == pytest.approx(0.825, abs=0.005)
    assert row["pfe_kept_simulated"] == pytest.approx(
        (row["pfe_end_measured_N"] + row["pfe_end_error_N"]) / (row["pfe_measured_N"] + row["pfe_error_N"]), rel=1e-12)
    assert row["pfe_kept_simulated"] < row["pfe_kept_measured"] - 0.05
    # Too little early enhancement to form a ratio of (below 0.2 N), or none: no fraction.
    assert kept_fraction(0.19, 0.18) is None and kept_fraction(None, 1.0) is None
    assert kept_fraction(-0.5, -0.25) == 0.5


def test_partner_finds_the_reference_at_the_final_or_a_given_length(hl_files):
    experiments = load_experiments([str(hl_files[0])])
    ids = [e.trial.id for e in experiments]
    stretch = experiments[ids.index("7A/50")]  # 0 -> 9 mm
    assert ids[partner(stretch, experiments, "isometric")] == "7A/44"  # at 9 mm
    assert ids[partner(stretch, experiments, "isometric", stretch.trial.start_length_change)] == "7A/43"  # at 0 mm
    assert ids[partner(stretch, experiments, "passive_stretch")] == "7A/49"
    assert partner(stretch, experiments, "isometric", 20e-3) is None
    # A trial is not its own partner.
    assert partner(experiments[ids.index("7A/43")], experiments, "isometric") is None


def test_a_model_against_itself_has_no_errors_and_every_summary(tmp_path):
    model = make_model("wfm-exp", load_parameter_set(CAT), topology="parallel")
    experiments = load_experiments([str(self_recorded_file(tmp_path, model))], stim_on=1.0, stim_off=6.0)
    result = evaluate("wfm-exp", experiments, simulate_experiments(model, experiments))
    stretch = result["trials"][0]
    assert abs(stretch["fe_error_N"]) < 1e-6 and abs(stretch["pfe_error_N"]) < 1e-6
    assert stretch["hold_rmse_N"] < 1e-3 and stretch["r2_hold_offset_removed"] > 0.99999
    assert set(result["mean"]) == set(result["worst"]) >= {"r2_stretch", "r2_hold", "r2_stimulated",
                                                          "hold_rmse_N", "fe_error_N", "pfe_error_N"}
    assert result["worst"]["hold_rmse_N"] >= result["mean"]["hold_rmse_N"]


def test_the_recordings_alone_baseline_of_an_identical_session_is_exact(tmp_path):
    """Two sessions with the same traces: each predicts the other perfectly; a trial the
    other session lacks is not scored."""
    model = make_model("wfm-exp", load_parameter_set(CAT), topology="parallel")
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    a = load_experiments([str(synthetic_file(tmp_path / "a", model))])
    b = load_experiments([str(synthetic_file(tmp_path / "b", model))])
    result = evaluate_forces("recordings alone", a, recordings_baseline(a, b))
    for row in result["trials"]:
        for key in ("r2_stretch", "r2_hold", "r2_stimulated"):
            assert row[key] is None or row[key] == pytest.approx(1.0, abs=1e-12), (row["trial"], key)
    assert result["worst"]["hold_rmse_N"] == pytest.approx(0.0, abs=1e-12)
    assert result["worst"]["fe_error_N"] == pytest.approx(0.0, abs=1e-12)
    # The pool never predicts a file from itself, and a missing trial gives no score.
    alone = evaluate_forces("itself", a, recordings_baseline(a, a))
    assert all(row["r2_stimulated"] is None for row in alone["trials"])


def test_the_baseline_warps_a_session_whose_events_come_later(tmp_path):
    """The other session's trial ran 1 s later: its trace, warped onto this session's
    events, predicts the hold as well as an unshifted copy would."""
    t = np.arange(0.0, 12.0, 0.01)
    def record(delay):
        on, ramp, off = 1.0 + delay, 3.0 + delay, 8.0 + delay
        length = np.clip((t - ramp) * 9.0, 0.0, 9.0) * 1e-3
        force = np.where((t >= on) & (t < off), 20.0 + 3.0 * np.exp(-np.clip(t - ramp - 1.0, 0.0, None)), 0.5)
        return force, length
    f0, l0 = record(0.0)
    f1, l1 = record(1.0)
    here = load_experiments([str(write_file(tmp_path / "here.csv", t, {"1": f0}, {"1": l0}))])
    there = load_experiments([str(write_file(tmp_path / "there.csv", t, {"1": f1}, {"1": l1}))])
    predicted = recordings_baseline(here, there)[0]
    result = evaluate_forces("recordings alone", here, [predicted])
    assert result["trials"][0]["r2_hold"] > 0.99


def _stretch_session(path, speed_mm_s, strength=1.0, amplitudes=(3.0, 6.0, 9.0)):
    """A session of stretches to 9 mm at `speed_mm_s`, each ending together, whose
    force is linear in the amplitude (an enhancement of 0.5 N per mm stretched, decaying
    in the hold), with an isometric trial at 9 mm; every force times `strength`."""
    t = np.arange(0.0, 12.0, 0.01)
    on, off, ramp_end = 1.0, 8.0, 5.0
    rise = np.where(t >= on, 1.0 - np.exp(-np.clip(t - on, 0.0, None) / 0.1), 0.0)
    active = np.where(t < off, rise, rise * np.exp(-np.clip(t - off, 0.0, None) / 0.1))  # activation, 1
    forces, lengths = {}, {}
    for n, amplitude in enumerate(amplitudes, start=1):
        start = 9.0 - amplitude
        length = np.clip(start + (t - (ramp_end - amplitude / speed_mm_s)) * speed_mm_s, start, 9.0)
        # Enhancement: 0.5 N per mm stretched so far, decaying in the hold.
        extra = 0.5 * (length - start) * np.exp(-np.clip(t - ramp_end, 0.0, None) / 2.0)
        forces[str(n)] = strength * (0.5 + active * (19.5 + extra) + 0.3 * length)
        lengths[str(n)] = length * 1e-3
    forces["9"] = strength * (0.5 + active * 19.5 + 0.3 * 9.0)
    lengths["9"] = np.full(t.shape, 9e-3)
    return write_file(path, t, forces, lengths)


def test_the_baseline_refuses_traces_at_another_speed_unless_asked(tmp_path):
    slow = load_experiments([str(_stretch_session(tmp_path / "slow.csv", 3.0))])
    fast = load_experiments([str(_stretch_session(tmp_path / "fast.csv", 27.0))])
    near = load_experiments([str(_stretch_session(tmp_path / "near.csv", 3.6))])
    with pytest.raises(ValueError, match=r"fast.csv: trial fast/1 was stretched at 27 mm/s, 9 times trial slow/1's"
                                         r" 3 mm/s: a prediction across speeds is extrapolation"):
        recordings_baseline(slow, fast)
    assert np.isfinite(recordings_baseline(slow, fast, across_speeds=True)[0]).all()
    assert np.isfinite(recordings_baseline(slow, near)[0]).all()  # 1.2 times: the same condition


def test_the_strength_scaled_baseline_scores_a_weaker_session_as_itself(tmp_path):
    strong = load_experiments([str(_stretch_session(tmp_path / "strong.csv", 3.0))])
    weak = load_experiments([str(_stretch_session(tmp_path / "weak.csv", 3.0, strength=0.9))])
    plain = evaluate_forces("plain", strong, recordings_baseline(strong, weak))
    scaled = evaluate_forces("scaled", strong, recordings_baseline(strong, weak, strength_scaled=True))
    assert plain["worst"]["hold_rmse_N"] > 1.0
    assert scaled["worst"]["hold_rmse_N"] == pytest.approx(0.0, abs=1e-6)  # the CSV keeps 9 digits of ~25 N
    assert scaled["worst"]["r2_stimulated"] == pytest.approx(1.0, abs=1e-12)
    no_isometric = [e for e in weak if e.trial.kind != "isometric"]
    with pytest.raises(ValueError, match="no stimulated isometric trial at a length both sessions have"):
        recordings_baseline(strong, no_isometric, strength_scaled=True)


def test_amplitude_interpolation_predicts_a_force_linear_in_amplitude(tmp_path, capsys):
    """Up to the time warp (each trace's events, read from its own record, fall within a
    sample or two of the scored trial's), a force linear in amplitude is predicted."""
    path = _stretch_session(tmp_path / "session.csv", 3.0)
    experiments = load_experiments([str(path)])
    held = [i for i, e in enumerate(experiments) if e.trial.id == "session/2"]  # the 6 mm stretch
    result = evaluate_forces("interpolated", experiments, amplitude_interpolation(experiments, held), held)
    (row,) = result["trials"]
    assert row["trial"] == "session/2"
    for key in ("r2_stretch", "r2_hold", "r2_stimulated"):
        assert row[key] > 0.999, key
    # Read from 100 Hz records, a ramp's end is known to a sample: 10 ms of a 2 s decay.
    assert abs(row["fe_error_N"]) < 0.01 and row["fe_measured_N"] > 0.5
    # Nothing brackets the smallest amplitude: no prediction, no score.
    lowest = [i for i, e in enumerate(experiments) if e.trial.id == "session/1"]
    assert np.isnan(amplitude_interpolation(experiments, lowest)[lowest[0]]).all()
    # The command: the same, scored from the file alone.
    assert main(["baseline", "--data", str(path), "--interpolate-stretch", "6", "--json"]) == 0
    scored = json.loads(capsys.readouterr().out)
    assert [r["trial"] for r in scored["trials"]] == ["session/2"]
    assert main(["baseline", "--data", str(path), "--interpolate-stretch", "4"]) == 2
    assert "no active stretch of 4 mm" in capsys.readouterr().err


# ---- passive-subtracted records ---------------------------------------------------------
def test_a_passive_subtracted_record_is_scored_against_total_minus_a_passive_run(tmp_path):
    """A record made from a model with its passive run subtracted, and saying so, scores
    the model exactly, enhancement included; the same numbers read as total force do not
    (the fitted cat soleus set: 6 N of passive force at 9 mm)."""
    model = make_model("wfm-exp", load_parameter_set(CONFIG / "parameter_sets" / "fitted" / "wfm-exp_parallel.yaml"))
    path = self_recorded_file(tmp_path, model, passive_subtracted=True)
    experiments = load_experiments([str(path)], stim_on=1.0, stim_off=6.0)
    assert all(e.measured.passive_subtracted for e in experiments)
    assert abs(experiments[2].measured.force).max() < 1e-6  # the passive stretch: nothing left
    result = evaluate("wfm-exp", experiments, simulate_experiments(model, experiments))
    stretch = result["trials"][0]
    for key in ("r2_stretch", "r2_hold", "r2_stimulated"):
        assert stretch[key] > 0.99999, key
    assert stretch["fe_measured_N"] > 0.5 and abs(stretch["fe_error_N"]) < 1e-6
    assert stretch["pfe_measured_N"] > 0.2 and abs(stretch["pfe_error_N"]) < 1e-6
    # Undeclared, the same record is taken for total force: far off, and its FE left out.
    undeclared = tmp_path / "undeclared.csv"
    undeclared.write_text("\n".join(line for line in path.read_text().splitlines() if not line.startswith("#")))
    plain = load_experiments([str(undeclared)], stim_on=1.0, stim_off=6.0)
    with pytest.warns(UserWarning, match=r"declare it with '# wfm.force: passive_subtracted'"):
        scored = evaluate("wfm-exp", plain, simulate_experiments(model, plain))
    assert scored["trials"][0]["hold_rmse_N"] > 1.0 and scored["trials"][0]["fe_measured_N"] is None


def test_a_fit_to_a_passive_subtracted_record_recovers_planted_parameters(tmp_path):
    from wfm_core.fitting import fit

    # (The passive curve itself is what such a record takes out: it is not among them.)
    start = load_parameter_set(CAT)
    truth = {"titin_exp_rate": 260.0, "activation_time_constant": 0.09}
    free = start.with_free(*truth)
    path = self_recorded_file(tmp_path, make_model("wfm-exp", start.with_values(**truth), topology="parallel"),
                              passive_subtracted=True)
    experiments = load_experiments([str(path)], stim_on=1.0, stim_off=6.0)
    result = fit("wfm-exp", free, experiments, topology="parallel", progress=None)
    assert result.converged and result.rms_N < 1e-3
    for name, value in truth.items():
        assert result.params.si(name) == pytest.approx(value, rel=0.01), name


def test_a_run_without_its_passive_run_is_refused_for_a_subtracted_record(tmp_path):
    from wfm_core.evaluation import compared_force

    model = make_model("wfm-exp", load_parameter_set(CAT), topology="parallel")
    experiments = load_experiments([str(self_recorded_file(tmp_path, model, passive_subtracted=True))],
                                   stim_on=1.0, stim_off=6.0)
    run = simulate_experiments(model, experiments[:1])[0]
    bare = replace(run, outputs={"total_force": run.outputs["total_force"]})  # as a bag's records hold it
    with pytest.raises(ValueError, match="the record is passive-subtracted, and this run has no passive run"):
        compared_force(experiments[0], bare)


@pytest.mark.parametrize(("preamble", "message"), [
    ("# wfm.froce: passive_subtracted\n", r"line 1: unknown declaration \(wfm.force are known\) \(did you mean "
                                          r"wfm.force\?\)"),
    ("# a comment\n# wfm.force: active\n", "line 2: wfm.force: expected one of total, passive_subtracted"),
    ("# wfm.force: total\n# wfm.force: total\n", "line 2: wfm.force: declared twice"),
])
def test_bad_declarations_are_refused_naming_the_line(tmp_path, preamble, message):
    t = np.arange(0.0, 3.0, 0.01)
    path = write_file(tmp_path / "bad.csv", t, {"1": np.ones_like(t)}, {"1": np.zeros_like(t)}, preamble)
    with pytest.raises(ExperimentFileError, match=message):
        load_herzog_leonard(path)


def test_rows_keep_their_line_numbers_after_a_preamble(tmp_path):
    t = np.arange(0.0, 3.0, 0.01)
    path = write_file(tmp_path / "rows.csv", t, {"1": np.ones_like(t)}, {"1": np.zeros_like(t)},
                      "# one\n# wfm.force: total\n")
    lines = path.read_text().splitlines()
    lines[9] = lines[9].replace(lines[9].split(",")[1], "x", 1)  # line 10 of the file
    path.write_text("\n".join(lines) + "\n")
    with pytest.raises(ExperimentFileError, match="row 10: a value that is not a number"):
        load_herzog_leonard(path)
