"""scripts/variant_start.py writes the validation controls' starting sets: only the
asked-for change, in a set every command accepts."""

from __future__ import annotations

import subprocess
import sys

from tests.conftest import CAT, ROOT
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.physics.wfm import titin_force

SCRIPT = ROOT / "scripts" / "variant_start.py"


def _variant(tmp_path, *args):
    out = tmp_path / "variant.yaml"
    subprocess.run([sys.executable, str(SCRIPT), str(CAT), str(out), *args], check=True, capture_output=True)
    return load_parameter_set(out)


def test_ce_law_variant_changes_the_option_and_nothing_else(tmp_path):
    base, variant = load_parameter_set(CAT), _variant(tmp_path, "--ce-law", "damper")
    assert variant.options["wfm_ce_law"] == "damper"
    assert {k: (p.value, p.fit) for k, p in variant.parameters.items()} == {
        k: (p.value, p.fit) for k, p in base.parameters.items()}
    assert make_model("wfm-exp", variant).ce_law == "damper"


def test_titin_off_variant_holds_titin_at_its_lower_bound_and_leaves_it_out_of_the_fit(tmp_path):
    base, variant = load_parameter_set(CAT), _variant(tmp_path, "--titin-off")
    for name in ("titin_exp_force_scale", "titin_exp_rate", "titin_linear_stiffness"):
        assert variant.si(name) == base[name].lower and not variant[name].fit
    assert not variant["titin_release_time_constant"].fit
    free = variant.free_parameters(make_model("wfm-linear", variant).required_parameters)
    assert not any(name.startswith("titin") for name in free)
    assert variant.options == base.options
    # Titin then carries almost nothing over a 9 mm stretch: under 0.01 N for the linear
    # spring, far less for the exponential one.
    for kind in ("wfm-linear", "wfm-exp"):
        model = make_model(kind, variant)
        assert titin_force(1.0, 9e-3, model.records[0], model.variant[0])[0] <= 0.0091
