"""The stiffening series element (options.wfm_series_element = stiffening_tendon): its
force law (stiffness k_s + beta F over the toe, then linear, C1 where they meet, slack
in compression), its parameters from Kirsch et al. 1994's line and the tendon's data,
and what it does to the muscle: a stiffness that grows with force where a linear
tendon's stays flat, and no push."""

from __future__ import annotations

import math

import numpy as np
import pytest

from wfm_core.impedance import impedance, kirsch_stiffness_line
from wfm_core.models import make_model
from wfm_core.physics.curves import stiffening_tendon
from wfm_core.resources import KIRSCH_DIR
from wfm_core.validation import control_start

SLACK, PER_FORCE, LINEAR = 275.0, 440.0, 15000.0  # N/m, 1/m, N/m: Kirsch's line, a cat tendon
TOE = math.log(LINEAR / SLACK) / PER_FORCE


def test_the_toe_stiffens_with_force_then_the_tendon_is_linear():
    for x in np.linspace(1e-5, 0.999 * TOE, 7):
        force, stiffness = stiffening_tendon(x, SLACK, PER_FORCE, TOE, LINEAR)
        assert stiffness == pytest.approx(SLACK + PER_FORCE * force, rel=1e-12)
    below, above = (stiffening_tendon(TOE * (1.0 + s * 1e-9), SLACK, PER_FORCE, TOE, LINEAR) for s in (-1, 1))
    assert below[0] == pytest.approx(above[0], rel=1e-7) and below[1] == pytest.approx(above[1], rel=1e-6)
    far = stiffening_tendon(2.0 * TOE, SLACK, PER_FORCE, TOE, LINEAR)
    assert far[1] == LINEAR and far[0] == pytest.approx(above[0] + LINEAR * TOE, rel=1e-6)
    assert stiffening_tendon(-1e-3, SLACK, PER_FORCE, TOE, LINEAR) == (0.0, 0.0)  # slack: it never pushes
    # Slack stiffness at or above the linear one: no toe, linear from slack.
    assert stiffening_tendon(1e-3, LINEAR, PER_FORCE, 0.0, LINEAR) == pytest.approx((LINEAR * 1e-3, LINEAR))


def test_kirsch_line_is_the_least_squares_line_through_fig12(tmp_path):
    intercept, slope = kirsch_stiffness_line(KIRSCH_DIR)
    assert 0.0 < intercept < 1.0 and 0.3 < slope < 0.6  # N/mm and 1/mm: K about F / 2 mm
    planted = tmp_path / "fig_KirschBoskovRymer1994_Fig12_K.csv"
    planted.write_text("x,Curve1\n1,0.7\n3,1.5\n5,2.3\n\nx,Curve2\n1,9\n2,9\n")
    assert kirsch_stiffness_line(tmp_path) == pytest.approx((0.3, 0.4))
    planted.write_text("x,Curve1\n5,2.3\n5,2.5\n")
    with pytest.raises(ValueError, match="two forces or more"):
        kirsch_stiffness_line(tmp_path)


def test_the_start_set_takes_kirsch_line_and_the_control_holds_the_tendon(cat_params):
    intercept, slope = kirsch_stiffness_line(KIRSCH_DIR)
    assert cat_params.si("series_slack_stiffness") == pytest.approx(intercept * 1e3, rel=1e-3)
    assert cat_params.si("series_stiffness_per_force") == pytest.approx(slope * 1e3, rel=1e-3)
    start = control_start(cat_params, series_element="stiffening_tendon")
    tendon = cat_params.si("max_isometric_force") / (cat_params.si("tendon_strain_at_one_norm_force")
                                                    * cat_params.si("tendon_slack_length"))
    held = start["series_stiffness"]
    assert held.value == pytest.approx(tendon) and not held.fit and held.source_kind == "derived"
    assert start.options["wfm_series_element"] == "stiffening_tendon"
    with pytest.raises(ValueError, match="'stiffening_tendon' needs the parallel topology"):
        make_model("wfm-linear", start, topology="literal")


def test_the_muscle_stiffens_with_force_where_a_linear_tendon_does_not(cat_params):
    """Kirsch's perturbation (0.8 mm, 35 Hz) at 2 and 8 N: with the stiffening element K
    grows about as Kirsch's line does, with a linear tendon of the same stiffness at 5 N
    it barely grows."""
    stiffening = make_model("wfm-linear", cat_params.with_options(wfm_series_element="stiffening_tendon"),
                            topology="parallel")
    k_low, k_high = (impedance(stiffening, f, 0.8e-3, 35.0).stiffness_N_per_mm for f in (2.0, 8.0))
    intercept, slope = kirsch_stiffness_line(KIRSCH_DIR)
    assert k_high / k_low > 0.85 * (intercept + slope * 8.0) / (intercept + slope * 2.0)
    at_5N = (SLACK + PER_FORCE * 5.0) * 1e-3  # N/mm
    linear = make_model("wfm-linear", cat_params.with_options(wfm_series_element="tendon").with_values(
        series_stiffness=at_5N * 1e3), topology="parallel")
    k_low, k_high = (impedance(linear, f, 0.8e-3, 35.0).stiffness_N_per_mm for f in (2.0, 8.0))
    assert k_high / k_low < 1.3


def test_a_stiffening_tendon_never_pushes(cat_params):
    """Out to 0.15 m and back at half activation: the series force stays >= 0."""
    model = make_model("wfm-linear", cat_params.with_options(wfm_series_element="stiffening_tendon"),
                       topology="parallel")
    ref = float(model.p["reference_length"])
    dt = 1e-3
    n = int(round(5.0 / dt))
    length = np.full(n, ref)
    length[int(1.0 / dt):int(2.0 / dt)] = 0.15
    state = model.initial_state(0.5, ref)
    lowest = math.inf
    for k in range(n):
        state = model.step(state, 0.5, length[k], dt)
        lowest = min(lowest, float(np.min(model.outputs(state, length[k])["series_force"])))
    assert lowest >= 0.0
