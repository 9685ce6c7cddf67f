"""`wfm evaluate`: a model scored against data it produced itself scores R^2 = 1 and the
same enhancement; on the real files the JSON has the documented shape."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.conftest import CAT
from wfm_core.cli import main
from wfm_core.driver import run_protocol
from wfm_core.evaluation import evaluate, load_experiments, partner, simulate_experiments
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.protocols import protocol_from_document


def _q(v, u):
    return {"value": v, "unit": u}


def _write_file(path, time, forces, length_changes):
    """A Herzog & Leonard style CSV: time [s], then F<id> [N] and L<id> [mm] per trial."""
    header, cols = ["Time (s)"], [time]
    for trial_id in forces:
        header += [f"F{trial_id} (N)", f"L{trial_id} (mm)"]
        cols += [forces[trial_id], length_changes[trial_id] * 1e3]
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=",".join(header), comments="", fmt="%.9g")
    return path


def _synthetic_file(tmp_path, model):
    """A Herzog & Leonard style file (100 Hz) recorded from the model itself, driven by
    exact ramps."""
    stim = {"start": _q(1.0, "s"), "end": _q(6.0, "s"), "activation": 1.0}
    ramp = [{"start": _q(2.5, "s"), "velocity": _q(9.0, "mm/s"), "end_length_change": _q(9.0, "mm")}]
    trials = [
        {"id": "1", "kind": "active_stretch", "duration": _q(9.0, "s"), "start_length_change": _q(0, "mm"),
         "stimulation": stim, "ramps": ramp},
        {"id": "2", "kind": "isometric", "duration": _q(9.0, "s"), "start_length_change": _q(9, "mm"),
         "stimulation": stim, "ramps": []},
        {"id": "3", "kind": "passive_stretch", "duration": _q(9.0, "s"), "start_length_change": _q(0, "mm"),
         "stimulation": None, "ramps": ramp},
    ]
    protocol = protocol_from_document({"name": "synthetic", "sample_rate": _q(100, "Hz"),
                                       "rest_between_trials": _q(1, "s"), "trials": trials}, "<synthetic>")
    runs = run_protocol(model, protocol, dt=1e-3)
    ref = model.p["reference_length"]
    return _write_file(tmp_path / "synthetic.csv", runs[0].time[::10],
                       {r.trial.id: r.outputs["total_force"][::10] for r in runs},
                       {r.trial.id: r.length[::10] - ref for r in runs})


def _self_recorded_file(tmp_path, model):
    """The synthetic file's length records with the forces the model gives when driven
    the way `evaluate` drives it (the low-passed record): scoring must then be exact."""
    path = _synthetic_file(tmp_path, model)
    experiments = load_experiments([str(path)], stim_on=1.0, stim_off=6.0)
    runs = simulate_experiments(model, experiments)
    return _write_file(tmp_path / "self_recorded.csv", experiments[0].measured.time,
                       {e.trial.id.split("/")[-1]: r.outputs["total_force"][::10] for e, r in zip(experiments, runs)},
                       {e.trial.id.split("/")[-1]: e.measured.length_change for e in experiments})


def test_model_scores_perfectly_against_itself(tmp_path):
    model = make_model("wfm-exp", load_parameter_set(CAT), topology="parallel")
    experiments = load_experiments([str(_self_recorded_file(tmp_path, model))], stim_on=1.0, stim_off=6.0)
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
    experiments = load_experiments([str(_synthetic_file(tmp_path, model))], stim_on=1.0, stim_off=6.0)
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
            "fe_measured_N", "fe_simulated_N"}
    for row in result["trials"]:
        assert keys <= set(row)
        if row["kind"] == "active_stretch":
            # Herzog & Leonard: force after the stretch stays above the 9 mm isometric force.
            assert row["fe_measured_N"] > 1.0
    assert set(result["mean"]) == {"r2_stretch", "r2_hold", "r2_stimulated"}
    assert all(np.isfinite(v) for v in result["mean"].values())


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
