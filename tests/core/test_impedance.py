"""Impedance identification recovers K and B of a pure spring-damper; the Kirsch
files read; a muscle model gives a positive stiffness that grows with force."""

from __future__ import annotations

import numpy as np
import pytest

from wfm_core.impedance import gain_spectrum, identify_spring_damper, impedance, perturbation, read_kirsch_curves
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.resources import KIRSCH_DIR


def test_spring_damper_is_recovered_exactly():
    t, x = perturbation(0.8e-3, 35.0, seed=3)
    t_fine = np.arange(0, t[-1], 1e-4)
    x_fine = np.interp(t_fine, t, x)
    v = np.gradient(x_fine, t_fine)
    k_true, b_true = 2470.0, 20.0  # 2.47 N/mm and 0.020 N s/mm, Kirsch's soleus at 5 N
    force = 5.0 + k_true * x_fine + b_true * v
    k, b, vaf = identify_spring_damper(x_fine, v, force)
    assert k == pytest.approx(k_true, rel=1e-9) and b == pytest.approx(b_true, rel=1e-9)
    assert vaf == pytest.approx(1.0)


def test_perturbation_shape():
    t, x = perturbation(0.8e-3, 35.0)
    assert np.abs(x).max() == pytest.approx(0.8e-3)
    assert t[1] == pytest.approx(1 / 333.0)
    spectrum = np.abs(np.fft.rfft(x)) ** 2
    freqs = np.fft.rfftfreq(x.size, t[1])
    assert spectrum[freqs > 120].sum() < 0.01 * spectrum.sum()  # band-limited
    with pytest.raises(ValueError, match="--bandwidth"):
        perturbation(0.8e-3, 200.0)


def test_kirsch_files_read():
    curves = read_kirsch_curves(KIRSCH_DIR / "fig_KirschBoskovRymer1994_Fig12_K.csv")
    assert set(curves) == {"Curve1", "Curve2"}
    assert curves["Curve1"].shape[1] == 2 and curves["Curve1"][:, 0].max() > 10


def test_hill_impedance_grows_with_force(cat_params):
    model = make_model("hill", cat_params)
    low = impedance(model, 3.0, 0.8e-3, 35.0)
    high = impedance(model, 10.0, 0.8e-3, 35.0)
    assert low.mean_force_N == pytest.approx(3.0, rel=0.015)
    assert 0 < low.stiffness_N_per_mm < high.stiffness_N_per_mm
    assert high.vaf > 0.5


def test_impedance_command(capsys):
    from tests.helpers import CAT
    from wfm_core.cli import main

    assert main(["impedance", "--model", "hill", "--params", str(CAT), "--force", "5", "--amplitude", "0.8",
                 "--bandwidth", "35"]) == 0
    out = capsys.readouterr().out
    assert "K = " in out and "B = " in out and "VAF = " in out
    assert main(["impedance", "--model", "hill", "--params", str(CAT), "--force", "500"]) == 2


def test_the_impedance_table_says_which_forces_the_muscle_cannot_make_and_goes_on(capsys):
    """Kirsch's forces run from 1 N; a muscle whose passive force at optimal length is
    above that (the default set's, 1.02 N) gets a row saying so, and the rest of the
    table (the command stopped at the first such force)."""
    from tests.helpers import CONFIG
    from wfm_core.cli import main

    pset = CONFIG / "parameter_sets" / "fitted" / "wfm-linear_parallel_ce_memory_and_titin_slow_pool.yaml"
    assert main(["impedance-table", "--model", "wfm-linear", "--params", str(pset), "--forces", "1", "5", "500"]) == 0
    rows = capsys.readouterr().out.splitlines()[2:]
    assert len(rows) == 3
    assert rows[0].split()[:2] == ["1.00", "-"] and "1 N is outside what the muscle makes at optimal length" in rows[0]
    assert float(rows[1].split()[1]) > 0.0  # K at 5 N
    assert "500 N is outside" in rows[2]


def test_set_gives_the_figures_with_one_value_changed_and_says_so(capsys):
    """`--set NAME=VALUE` (the set's unit) changes that value alone: the K it prints is the
    model's with that value, the header names the change, and a name the set lacks, a
    value outside its bounds or not a number is refused in one line naming it."""
    from tests.helpers import CAT
    from wfm_core.cli import main

    command = ["impedance", "--model", "hill", "--params", str(CAT), "--force", "5"]
    assert main(command) == 0
    plain = capsys.readouterr().out
    assert main([*command, "--set", "tendon_strain_at_one_norm_force=0.03"]) == 0
    changed = capsys.readouterr().out
    assert "with tendon_strain_at_one_norm_force = 0.03" in changed and "with" not in plain
    stiffer = impedance(make_model("hill", load_parameter_set(CAT).with_values(tendon_strain_at_one_norm_force=0.03)),
                        5.0, 0.8e-3, 35.0)
    assert f"K = {stiffer.stiffness_N_per_mm:.4g} N/mm" in changed
    assert changed.split("K = ")[1] != plain.split("K = ")[1]
    for bad, says in (("nope=1", "has no parameter 'nope'"),
                      ("tendon_strain_at_one_norm_force=0.5", "outside its bounds")):
        assert main([*command, "--set", bad]) == 2
        err = capsys.readouterr().err
        assert says in err and len(err.strip().splitlines()) == 1
    for bad, says in (("tendon_strain_at_one_norm_force=nan", "finite"),
                      ("tendon_strain_at_one_norm_force", "NAME=VALUE")):
        with pytest.raises(SystemExit):  # argparse's own refusal, usage and one error line
            main([*command, "--set", bad])
        assert says in capsys.readouterr().err


def test_the_gain_spectrum_of_a_spring_damper_is_its_impedance_modulus():
    """|F / X| of F = K x + B v is sqrt(K^2 + (2 pi f B)^2), in the perturbation's band."""
    t, x = perturbation(1.6e-3, 90.0, seed=1)
    dt = 5e-4
    t_fine = np.arange(0, t[-1], dt)
    x_fine = np.interp(t_fine, t, x)
    k, b = 2470.0, 20.0  # N/m, N s/m
    force = 5.0 + k * x_fine + b * np.gradient(x_fine, t_fine)
    freqs, gain = gain_spectrum(x_fine, force, dt)
    band = (freqs >= 2.0) & (freqs <= 60.0)
    expected = np.hypot(k, 2 * np.pi * freqs[band] * b) * 1e-3
    np.testing.assert_allclose(gain[band], expected, rtol=0.03)


def test_frequency_response_command(capsys):
    from tests.helpers import CAT
    from wfm_core.cli import main

    assert main(["frequency-response", "--model", "hill", "--params", str(CAT)]) == 0
    rows = [line.split() for line in capsys.readouterr().out.splitlines()[2:]]
    assert [r[0] for r in rows].count("15") == 5 and [r[0] for r in rows].count("90") == 6
    assert all(float(r[2]) > 0 for r in rows)


def test_stiffness_falls_with_amplitude_where_force_velocity_saturates(capsys):
    """The series-titin set fitted to Kirsch's K: larger, faster perturbations reach
    further along the CE's saturating force-velocity curve, so K falls with amplitude,
    most in the widest band (its velocities are the largest); `wfm impedance-amplitude`
    prints that table."""
    from tests.helpers import CONFIG
    from wfm_core.cli import main
    from wfm_core.impedance import optimal_length
    from wfm_core.parameters import load_parameter_set

    path = CONFIG / "parameter_sets" / "fitted" / "series-titin_pevk_binding_impedance_w4.yaml"
    model = make_model("series-titin", load_parameter_set(path))
    length = optimal_length(model)
    k = {(band, mm): impedance(model, 5.0, mm * 1e-3, band, length_m=length).stiffness_N_per_mm
         for band in (15.0, 90.0) for mm in (0.4, 1.6)}
    ratio = {band: k[(band, 1.6)] / k[(band, 0.4)] for band in (15.0, 90.0)}
    assert ratio[15.0] < 1.0 and ratio[90.0] < ratio[15.0]
    assert main(["impedance-amplitude", "--model", "series-titin", "--params", str(path), "--amplitudes", "0.4",
                 "1.6", "--bandwidths", "90"]) == 0
    rows = [line.split() for line in capsys.readouterr().out.splitlines()[2:]]
    assert [row[:2] for row in rows] == [["90", "0.4"], ["90", "1.6"]]
    assert float(rows[1][3]) == pytest.approx(ratio[90.0], abs=1e-3)


def test_the_impedance_summary_is_what_the_single_commands_measure(tmp_path):
    """`wfm impedance-summary` writes one JSON per set, and each figure in it is what
    `impedance` gives for the same perturbation: Fig. 12's K and B at 5 N, the amplitude
    trend's K at 0.4 and 1.6 mm, Fig. 3's K; a force above the set's peak is reported
    unreached with the reason, not dropped."""
    import json

    from tests.helpers import CONFIG
    from wfm_core.cli import main
    from wfm_core.impedance import FIG12_FORCES_N, fig12_rows, optimal_length
    from wfm_core.parameters import load_parameter_set

    path = CONFIG / "parameter_sets" / "fitted" / "hill.yaml"
    assert main(["impedance-summary", "--params", str(path), "--out", str(tmp_path)]) == 0
    summary = json.loads((tmp_path / "hill.json").read_text())
    assert summary["parameter_set"] == "hill" and summary["model"] == "hill"
    model = make_model("hill", load_parameter_set(path))
    at_5 = impedance(model, 5.0, 0.8e-3, 35.0)
    row = next(r for r in summary["fig12"] if r["force_N"] == 5.0)
    assert [r["force_N"] for r in summary["fig12"]] == list(FIG12_FORCES_N)
    assert (row["K_N_per_mm"], row["B_Ns_per_mm"]) == (at_5.stiffness_N_per_mm, at_5.damping_Ns_per_mm)
    assert row["kirsch_K_N_per_mm"] == pytest.approx(2.709, abs=1e-3)  # the mean of Fig. 12's points near 5 N
    length = optimal_length(model)
    trend = {(r["bandwidth_hz"], r["amplitude_m"]): r for r in summary["amplitude"]}
    for band in (15.0, 90.0):
        small, large = (impedance(model, 5.0, a, band, length_m=length).stiffness_N_per_mm for a in (0.4e-3, 1.6e-3))
        assert trend[(band, 0.4e-3)]["K_N_per_mm"] == small and trend[(band, 1.6e-3)]["K_N_per_mm"] == large
        assert trend[(band, 1.6e-3)]["K_over_first"] == pytest.approx(large / small, rel=1e-12)
    fig3 = {r["bandwidth_hz"]: r for r in summary["fig3"]}
    assert fig3[90.0]["K_N_per_mm"] == impedance(model, 5.0, 1.6e-3, 90.0).stiffness_N_per_mm
    assert len(fig3[15.0]["gain_N_per_mm"]) == len(fig3[15.0]["kirsch_gain_N_per_mm"]) == 4
    too_strong = fig12_rows(model, KIRSCH_DIR, forces_N=(1e4,))
    assert "K_N_per_mm" not in too_strong[0] and too_strong[0]["unreached"]


def test_the_impedance_summary_refuses_what_it_cannot_write_or_read(tmp_path):
    from tests.helpers import CAT
    from wfm_core.cli import main

    assert main(["impedance-summary", "--params", str(CAT), "--out", str(tmp_path / "none")]) != 0
    assert main(["impedance-summary", "--params", str(CAT), "--out", str(tmp_path)]) != 0  # names no model
    assert list(tmp_path.iterdir()) == []


def test_a_kirsch_file_without_the_series_is_named(tmp_path):
    import shutil

    from tests.helpers import CONFIG
    from wfm_core.impedance import fig3_rows
    from wfm_core.parameters import load_parameter_set

    shutil.copytree(KIRSCH_DIR, tmp_path / "kirsch")
    gain = tmp_path / "kirsch" / "fig_KirschBoskovRymer1994_Fig3_gain.csv"
    gain.write_text(gain.read_text().replace("x,Curve1", "x,Curve3"))
    with pytest.raises(ValueError, match="Fig3_gain.csv: no series Curve1"):
        fig3_rows(make_model("hill", load_parameter_set(CONFIG / "parameter_sets" / "fitted" / "hill.yaml")),
                  tmp_path / "kirsch")


def test_the_optimal_length_does_not_jump_across_a_flat_peak(cat_params):
    """On the plateau of the force-length curve the peak is flat to rounding: the optimal
    length is the plateau's middle, so a change of 1e-15 in a parameter leaves it (and
    the impedance there) where it was, and a batch of muscles finds each one's own."""
    from wfm_core.impedance import optimal_length, optimal_lengths

    model = make_model("wfm-linear", cat_params, topology="parallel")
    shape = model.p["passive_shape"]
    nudged = [optimal_length(make_model("wfm-linear", cat_params, topology="parallel",
                                        overrides={"passive_shape": shape * (1.0 + eps)}))
              for eps in (0.0, 1e-15, -1e-15, 1e-12)]
    assert max(nudged) - min(nudged) < 1e-9  # m
    batch = make_model("wfm-linear", cat_params, topology="parallel",
                       overrides={"passive_shape": np.array([shape, 2.0 * shape])})
    alone = make_model("wfm-linear", cat_params, topology="parallel", overrides={"passive_shape": 2.0 * shape})
    assert list(optimal_lengths(batch)) == [optimal_length(model), optimal_length(alone)]
