"""`wfm evaluate`: a model scored against data it produced itself scores R^2 = 1 and the
same enhancement; on the real files the JSON has the documented shape."""

from __future__ import annotations

import json

import numpy as np
import pytest

from tests.helpers import CAT
from tests.helpers.recordings import self_recorded_file, synthetic_file
from wfm_core.cli import main
from wfm_core.evaluation import evaluate, load_experiments, partner, simulate_experiments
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
