"""The product's default muscle is the validation study's choice: the set ranked first
held out (wfm_core.validation.choice_table, docs/validation.md "The choice of model") is
the one muscle_node and the ramp protocol node start with, and the one the shipped node
files and the main job name."""

from __future__ import annotations

from pathlib import Path

import yaml

from tests.helpers import CONFIG, ROOT
from wfm_core.validation import choice_table
from wfm_ros.runtime.settings import DEFAULT_MODEL, DEFAULT_PARAMETER_SET


def test_the_default_set_is_the_study_s_first_choice():
    ranked = choice_table(ROOT / "docs" / "validation", CONFIG / "parameter_sets" / "fitted",
                          ROOT / "data" / "herzog_leonard_2002", lambda *args: None)
    assert ranked and Path(DEFAULT_PARAMETER_SET).stem == ranked[0]
    fitted = yaml.safe_load((CONFIG / DEFAULT_PARAMETER_SET).read_text())["fitted"]
    assert fitted["model"] == DEFAULT_MODEL


def test_the_node_files_and_the_main_job_name_the_default():
    for node in ("muscle_node", "ramp_protocol_node"):
        params = yaml.safe_load((CONFIG / "nodes" / f"{node}.yaml").read_text())
        assert params[node]["ros__parameters"]["parameter_set"] == DEFAULT_PARAMETER_SET
    main_job = (ROOT / "scripts" / "run_main.sh").read_text()
    assert f"--params {DEFAULT_PARAMETER_SET}" in main_job and f"--model {DEFAULT_MODEL}" in main_job
