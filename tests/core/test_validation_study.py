"""The validation study's own code (wfm_core.validation): `wfm control-start` writes the
controls' starting sets, only the asked-for change, in a set every command accepts;
`wfm validation-tables` prints the tables docs/validation.md shows."""

from __future__ import annotations

import json

import pytest

from tests.helpers import CAT, ROOT
from wfm_core.cli import main as wfm
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.physics.wfm import titin_force
from wfm_core.validation import TABLES_PREAMBLE


def _variant(tmp_path, *args):
    out = tmp_path / "variant.yaml"
    assert wfm(["control-start", str(CAT), str(out), *args]) == 0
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


@pytest.mark.parametrize("mechanism", ["titin_slip", "titin_activation", "ce_memory", "nonuniformity"])
def test_hold_mechanism_candidate_sets_the_option_and_frees_its_parameters(tmp_path, mechanism):
    base, variant = load_parameter_set(CAT), _variant(tmp_path, "--hold-mechanism", mechanism)
    assert variant.options == {**base.options, "wfm_hold_mechanism": mechanism}
    assert {k: (p.value, p.fit) for k, p in variant.parameters.items()} == {
        k: (p.value, p.fit) for k, p in base.parameters.items()}
    plain, candidate = make_model("wfm-exp", base), make_model("wfm-exp", variant)
    added = set(variant.free_parameters(candidate.required_parameters)) - set(
        base.free_parameters(plain.required_parameters))
    assert added and all(name.startswith(mechanism) for name in added)


def test_series_titin_variant_candidate_sets_the_option_and_frees_the_pevk_parameters(tmp_path):
    base, variant = load_parameter_set(CAT), _variant(tmp_path, "--series-titin-variant", "pevk_binding")
    assert variant.options == {**base.options, "series_titin_variant": "pevk_binding"}
    free = set(variant.free_parameters(make_model("series-titin", variant).required_parameters))
    assert {"pevk_stiffness", "pevk_release_time_constant"} <= free
    assert not {"pevk_stiffness", "pevk_release_time_constant"} & set(
        base.free_parameters(make_model("series-titin", base).required_parameters))


def test_free_fits_a_held_parameter_with_its_reason_and_nothing_else(tmp_path, capsys):
    """`--free fv_curvature` frees that parameter alone (every other one keeps its `fit`
    and value), its source keeps what it said and adds why it is freed; a name not in
    FREEABLE is refused in one line and nothing is written."""
    from wfm_core.validation import FREEABLE

    base = load_parameter_set(CAT)
    assert not base["fv_curvature"].fit
    variant = _variant(tmp_path, "--free", "fv_curvature")
    assert variant["fv_curvature"].fit and variant.si("fv_curvature") == base.si("fv_curvature")
    assert variant["fv_curvature"].source == f"{base['fv_curvature'].source}; {FREEABLE['fv_curvature']}"
    assert {n: (p.fit, p.value) for n, p in variant.parameters.items() if n != "fv_curvature"} == \
        {n: (p.fit, p.value) for n, p in base.parameters.items() if n != "fv_curvature"}
    assert wfm(["control-start", str(CAT), str(tmp_path / "bad.yaml"), "--free", "max_isometric_force"]) == 2
    err = capsys.readouterr().err
    assert "--free: max_isometric_force: not one of fv_curvature" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "bad.yaml").exists()


def test_kirsch_forces_met_counts_what_is_within_25_percent_and_misses_the_unreached(tmp_path):
    """The choice's second criterion: forces of Fig. 12 with K within 25 % of Kirsch's,
    over the forces compared (a force without a Kirsch point is not compared, one the set
    cannot make is missed); None without a summary; a summary of another shape refused
    naming its file."""
    from wfm_core.safe_io import InputFileError
    from wfm_core.validation import kirsch_forces_met

    (tmp_path / "impedance").mkdir()
    rows = [{"force_N": 1.0, "kirsch_K_N_per_mm": 1.0, "K_N_per_mm": 1.25},  # at the limit: met
            {"force_N": 2.0, "kirsch_K_N_per_mm": 2.0, "K_N_per_mm": 1.4},  # 0.70: missed
            {"force_N": 3.0, "kirsch_K_N_per_mm": None, "K_N_per_mm": 9.0},  # no Kirsch point: not compared
            {"force_N": 9.0, "kirsch_K_N_per_mm": 4.0, "unreached": "9 N is outside what the muscle makes"}]
    (tmp_path / "impedance" / "some_set.json").write_text(json.dumps({"fig12": rows, "amplitude": None, "fig3": None}))
    assert kirsch_forces_met(tmp_path, "some_set") == (1, 3)
    assert kirsch_forces_met(tmp_path, "no_such_set") is None
    (tmp_path / "impedance" / "other.json").write_text(json.dumps({"fig3": []}))
    with pytest.raises(InputFileError, match="other.json"):
        kirsch_forces_met(tmp_path, "other")
    rows[0]["K_N_per_mm"] = float("nan")  # a NaN is refused, not counted as a miss
    (tmp_path / "impedance" / "nan.json").write_text(json.dumps({"fig12": rows, "amplitude": None, "fig3": None}))
    with pytest.raises(InputFileError, match="nan.json"):
        kirsch_forces_met(tmp_path, "nan")


def test_targets_are_counted_at_their_limits_and_scored_continuously():
    """At every limit: all six met, score 1. Just past each: none met, and the score
    moves by as little as the values did (a count would drop by six)."""
    from wfm_core.validation import TARGETS, held_out_score, targets_met

    at_limits = {"mean": {"r2_stimulated": 0.97, "r2_hold": 0.9, "hold_rmse_N": 0.5},
                 "worst": {"fe_error_N": 0.5, "pfe_error_N": 0.8, "pfe_end_error_N": 0.8}}
    assert targets_met(at_limits) == len(TARGETS) == 6
    assert held_out_score(at_limits) == pytest.approx(1.0, abs=1e-12)
    just_out = {"mean": {"r2_stimulated": 0.9699, "r2_hold": 0.8999, "hold_rmse_N": 0.5001},
                "worst": {"fe_error_N": 0.5001, "pfe_error_N": 0.8001, "pfe_end_error_N": None}}
    assert targets_met(just_out) == 0
    assert 1.0 < held_out_score(just_out) < 1.004
    # Half the allowed unexplained variance and half each allowed error: 0.5.
    half = {"mean": {"r2_stimulated": 0.985, "r2_hold": 0.95, "hold_rmse_N": 0.25},
            "worst": {"fe_error_N": 0.25, "pfe_error_N": 0.4, "pfe_end_error_N": 0.4}}
    assert held_out_score(half) == pytest.approx(0.5, abs=1e-12)


def test_a_control_without_a_change_is_refused(tmp_path, capsys):
    assert wfm(["control-start", str(CAT), str(tmp_path / "same.yaml")]) == 2
    assert "nothing to change" in capsys.readouterr().err
    assert not (tmp_path / "same.yaml").exists()


def test_the_tables_file_is_what_the_command_writes_and_the_docs_quote_it(tmp_path, capsys):
    """docs/validation/tables.md is what `wfm validation-tables --out` writes from the
    committed results, byte for byte (a re-run of scripts/validate.sh that moves a
    number makes this fail until the file is written again), and each row of a table
    docs/validation.md shows from it stands in it as printed."""
    written = tmp_path / "tables.md"
    assert wfm(["validation-tables", "--out", str(written)]) == 0
    committed = (ROOT / "docs" / "validation" / "tables.md").read_text()
    assert written.read_text() == committed
    assert capsys.readouterr().out.strip() == f"wrote {written}"
    assert wfm(["validation-tables"]) == 0
    printed = capsys.readouterr().out
    assert committed == TABLES_PREAMBLE + printed
    rows = {line for line in printed.splitlines() if line.startswith("|")}
    assert len(rows) > 50
    # A table of docs/validation.md whose header the command prints is quoted whole.
    tables: list[list[str]] = []
    previous = ""
    for line in (ROOT / "docs" / "validation.md").read_text().splitlines():
        if line.startswith("|"):
            if not previous.startswith("|"):
                tables.append([])
            tables[-1].append(line)
        previous = line
    from_command = [t for t in tables if t[0] in rows]
    assert len(from_command) >= 5
    assert [row for t in from_command for row in t if row not in rows] == []


def _committed_fitted_sets():
    return sorted([*(ROOT / "config" / "parameter_sets" / "fitted").glob("*.yaml"),
                   *(ROOT / "docs" / "validation" / "loso").glob("*.yaml"),
                   *(ROOT / "docs" / "validation" / "loao").glob("*.yaml")])


def test_every_committed_fitted_set_is_a_converged_multi_start_fit():
    """Each fitted set the study commits (in-sample, leave-one-speed-out and
    leave-one-amplitude-out) ran 16 starts or more, each to scipy's stopping rule, and
    says so in its convergence record."""
    import yaml

    sets = _committed_fitted_sets()
    assert len(sets) >= 3 * 18
    for path in sets:
        record = yaml.safe_load(path.read_text())["fitted"].get("convergence")
        assert record is not None, f"{path.name}: no convergence record"
        assert record["converged"] is True and record["starts"] >= 16, path.name
        assert record["starts_converged"] >= 1 and record["evaluations"] < 500, path.name


def test_the_bootstrap_is_set_beside_the_single_session_fits(tmp_path):
    """A single-session value outside the both-session interval is marked and counted;
    one on an interval's end to floating-point precision is inside; refits that did not
    converge are named."""
    import shutil

    from wfm_core.parameters import load_parameter_set
    from wfm_core.validation import bootstrap_session_table

    name = "wfm-exp_parallel_nonuniformity"
    for mm in (3, 27):
        shutil.copy(ROOT / "docs" / "validation" / "loso" / f"{name}_fit-{mm}mm_s.yaml", tmp_path)
    slow = load_parameter_set(tmp_path / f"{name}_fit-3mm_s.yaml")
    fast = load_parameter_set(tmp_path / f"{name}_fit-27mm_s.yaml")
    rates, force = sorted([slow.si("titin_exp_rate"), fast.si("titin_exp_rate")]), fast.si("max_isometric_force")
    summary = {"replicates": 10, "not_converged": [7], "parameters": {
        # both sessions' values inside, the larger one at the upper end but for rounding
        "titin_exp_rate": {"unit": "1/m", "point": rates[0], "low": rates[0] - 1.0, "high": rates[1] * (1 - 1e-12)},
        # the 27 mm/s session's strength far above the interval
        "max_isometric_force": {"unit": "N", "point": force, "low": force / 2 - 1.0, "high": force / 2},
    }}
    bootstrap = tmp_path / f"bootstrap_{name}.json"
    bootstrap.write_text(json.dumps({"summary": summary}))
    lines: list[str] = []
    bootstrap_session_table(bootstrap, tmp_path, name, lambda text="": lines.append(text))
    rows = {line.split("|")[1].strip(): line for line in lines if line.startswith("| `")}
    assert "(outside)" not in rows["`titin_exp_rate`"]
    assert rows["`max_isometric_force`"].count("(outside)") == 2
    assert "- 2 of 4 single-session values fall outside" in "\n".join(lines)
    assert "9 of 10 refits converged (not: replicates 7)" in "\n".join(lines)


def test_tables_without_results_say_so(tmp_path, capsys):
    assert wfm(["validation-tables", "--results", str(tmp_path)]) == 2
    assert "no results" in capsys.readouterr().err


@pytest.mark.parametrize("flag", ["--titin-off", "--ce-law=damper", "--hold-mechanism=ce_memory"])
def test_the_description_names_the_command(tmp_path, flag):
    assert "(wfm control-start)" in _variant(tmp_path, flag).description


def test_hold_predictions_tell_titin_from_no_titin(hl_protocol, cat_params):
    """Over a 20 s stimulated hold: the Hill model has no FE and no PFE at any time; the
    parallel WFM keeps titin's PFE after deactivation."""
    from wfm_core.models import make_model
    from wfm_core.validation import hold_predictions

    times = (2.0, 10.0, 20.0)
    hill = hold_predictions(make_model("hill", cat_params), hl_protocol, 20.0, times)
    assert all(abs(x) < 0.1 for x in hill["fe_N"] + hill["pfe_N"])
    wfm = hold_predictions(make_model("wfm-exp", cat_params, topology="parallel"), hl_protocol, 20.0, times)
    assert wfm["pfe_N"][0] > 1.0 and all(x > 0.5 for x in wfm["fe_N"])
    with pytest.raises(ValueError, match="times must lie"):
        hold_predictions(make_model("hill", cat_params), hl_protocol, 20.0, (25.0,))


def test_the_hold_prediction_command_reads_the_model_from_a_fitted_set(capsys):
    fitted = ROOT / "config" / "parameter_sets" / "fitted"
    assert wfm(["hold-prediction", "--params", str(fitted / "hill.yaml"), "--hold", "6", "--times", "3", "6"]) == 0
    rows = [line for line in capsys.readouterr().out.splitlines() if line.startswith("| hill")]
    assert len(rows) == 1 and rows[0].count("|") == 6
    assert wfm(["hold-prediction", "--params", str(CAT)]) == 2  # a starting set names no model


def test_the_impedance_table_counts_kirsch_within_25_percent_and_says_what_was_not_reached(tmp_path):
    """One row per summary, the ranked sets first: K within 25 % of Kirsch over the forces
    Fig. 12 has points at (a force not reached counts as not within, and is said), the
    ranges of K / Kirsch and B / Kirsch, K's fall per band and the Fig. 3 gain ratios."""
    from wfm_core.validation import impedance_table

    def fig12(force, k, kirsch_k, b=0.01, kirsch_b=0.02):
        return {"force_N": force, "kirsch_K_N_per_mm": kirsch_k, "kirsch_B_Ns_per_mm": kirsch_b, "K_N_per_mm": k,
                "B_Ns_per_mm": b}

    (tmp_path / "impedance").mkdir()
    good = {"fig12": [fig12(1.0, 0.5, 0.5), fig12(5.0, 3.0, 2.5), fig12(11.0, 6.0, 4.6),
                      {"force_N": 13.0, "kirsch_K_N_per_mm": None, "kirsch_B_Ns_per_mm": None, "unreached": "x"}],
            "amplitude": [{"bandwidth_hz": band, "amplitude_m": a, "K_over_first": ratio}
                          for band in (15.0, 35.0, 90.0) for a, ratio in ((0.4e-3, 1.0), (1.6e-3, band / 100))],
            "fig3": [{"gain_N_per_mm": [1.0, 2.0], "kirsch_gain_N_per_mm": [2.0, 2.0]},
                     {"gain_N_per_mm": [3.0], "kirsch_gain_N_per_mm": [2.0]}]}
    weak = {"fig12": [fig12(1.0, 0.5, 0.5), {"force_N": 5.0, "kirsch_K_N_per_mm": 2.5, "kirsch_B_Ns_per_mm": 0.02,
                                             "unreached": "above the peak"}],
            "amplitude": None, "fig3": None, "unreached": "above the peak"}
    (tmp_path / "impedance" / "good.json").write_text(json.dumps(good))
    (tmp_path / "impedance" / "weak.json").write_text(json.dumps(weak))
    lines: list[str] = []
    impedance_table(tmp_path, ["weak"], lambda line="": lines.append(line))
    assert lines[2] == "| weak | 1 of 2 (1 not reached) | 1.00-1.00 | 0.50-0.50 | - (5 N not reached) | - | - |"
    # 5 N: 3.0 / 2.5 = 1.2 within; 11 N: 6.0 / 4.6 = 1.30 not: 2 of the 3 forces Fig. 12 has.
    assert lines[3] == "| good | 2 of 3 | 1.00-1.30 | 0.50-0.50 | 0.15 / 0.35 / 0.90 | 0.50-1.00 | 1.50-1.50 |"
    assert lines[-1] == ""
    empty: list[str] = []
    impedance_table(tmp_path / "nothing", [], empty.append)
    assert empty == []


@pytest.mark.parametrize("content", ["fifo", '{"fig12": [', "[1, 2]", "nan"])
def test_a_bad_impedance_summary_is_refused_in_one_line_naming_it(tmp_path, content):
    """A FIFO (which would block its reader), a cut JSON, another shape, a NaN figure."""
    import os

    from wfm_core.safe_io import InputFileError
    from wfm_core.validation import impedance_table

    (tmp_path / "impedance").mkdir()
    bad = tmp_path / "impedance" / "bad.json"
    if content == "fifo":
        os.mkfifo(bad)
    elif content == "nan":
        bad.write_text(json.dumps({"fig12": [{"force_N": 5.0, "kirsch_K_N_per_mm": 2.5, "kirsch_B_Ns_per_mm": 0.02,
                                              "K_N_per_mm": float("nan"), "B_Ns_per_mm": 0.01}],
                                   "amplitude": None, "fig3": None}))
    else:
        bad.write_text(content)
    with pytest.raises(InputFileError, match=str(bad)) as caught:
        impedance_table(tmp_path, [], lambda line="": None)
    assert "\n" not in str(caught.value)
