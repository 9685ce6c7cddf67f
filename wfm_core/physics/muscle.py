"""What every model shares: the muscle's size, its activation dynamics, its active and
passive force-length curves, and the force-velocity parameters of the models that have
one; with the values derived from them and the length envelope of every step.

Activation: first-order dynamics da/dt = (command - a) / tau, tau the activation time
constant when rising and the deactivation one when falling (Zajac 1989), stepped
exactly (exponential decay factors), so stable at any dt.

Active force-length: the five corner lengths of Gordon, Huxley and Julian (1966) as
used for cat soleus by Millard et al. (2023): zero below `active_fl_zero_short`, a steep
then a shallow ascending limb, a plateau of 1 between `active_fl_plateau_start` and
`active_fl_plateau_end`, a linear descending limb to zero at `active_fl_zero_long`;
each corner rounded by a parabola (C1), the plateau exactly 1 at its centre. Argument:
fiber length / optimal fiber length.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Mapping

import numpy as np

from wfm_core.physics.curves import exponential_force_length, smooth_ramp
from wfm_core.physics.declare import Derived, ParameterSpec
from wfm_core.physics.jit import jit

_S = ParameterSpec
MUSCLE = (
    _S("max_isometric_force", "force", "peak active isometric force of the muscle f_o"),
    _S("optimal_fiber_length", "length", "fiber (CE) length at which active force peaks"),
    _S("reference_length", "length", "musculotendon length at a protocol's zero length change"),
    _S("activation_time_constant", "time", "first-order activation time constant"),
    _S("deactivation_time_constant", "time", "first-order deactivation time constant"),
    _S("active_fl_zero_short", "dimensionless", "norm. fiber length where active force reaches zero (short side)"),
    _S("active_fl_shallow_start", "dimensionless", "norm. length where the steep ascending limb turns shallow"),
    _S("active_fl_plateau_start", "dimensionless", "norm. length where the plateau starts"),
    _S("active_fl_plateau_end", "dimensionless", "norm. length where the plateau ends"),
    _S("active_fl_zero_long", "dimensionless", "norm. length where active force reaches zero (long side)"),
    _S("active_fl_shallow_slope", "dimensionless", "slope of the shallow ascending limb (norm. force per norm. "
       "length)", 0.0, math.inf, True),
    _S("passive_strain_at_one_norm_force", "dimensionless", "fiber strain at which passive force equals f_o"),
    _S("passive_shape", "dimensionless", "exponential shape factor of the passive force-length curve"),
)
FORCE_VELOCITY = (
    _S("max_contraction_velocity", "optimal_lengths_per_second", "maximum shortening velocity v_max"),
    _S("fv_curvature", "dimensionless", "Hill's a/f_o, curvature of the shortening hyperbola"),
    _S("fv_eccentric_slope", "dimensionless", "slope of the lengthening side (norm. force per norm. velocity)"),
)

CORNERS = ("active_fl_zero_short", "active_fl_shallow_start", "active_fl_plateau_start", "active_fl_plateau_end",
           "active_fl_zero_long")
DERIVED = (
    Derived("length_min", "shortest musculotendon length a step accepts [m] (LENGTH_ENVELOPE)"),
    Derived("length_max", "longest musculotendon length a step accepts [m] (LENGTH_ENVELOPE)"),
    Derived("passive_denominator", "expm1(passive_shape) [1], the passive curve's normalisation"),
    Derived("active_fl_half_width", "half width of the parabolas rounding the active curve's corners [1]"),
    *(Derived(f"{corner}_slope_change", f"change of the active curve's slope at {corner} [1]") for corner in CORNERS),
)
# Lengths outside [MIN, MAX] x reference length are clipped inside the step, so that
# finite but absurd inputs (1e300 m) cannot overflow. Users see this as clamping in the
# ROS node's diagnostics; the core's protocol checks refuse such lengths first.
LENGTH_ENVELOPE = (0.05, 20.0)
# The time constants of activation, in the order first_order_step takes them.
ACTIVATION_TIME_CONSTANTS = ("activation_time_constant", "deactivation_time_constant")


def check_active_force_length(p: Mapping[str, float | np.ndarray]) -> None:
    """Refuse an active curve (its CORNERS and shallow slope, one value or one per
    muscle) whose corners do not rise, whose plateau misses the optimal length, or whose
    shallow limb leaves [0, 1)."""
    corners = [p[name] for name in CORNERS]
    if not all(np.all(a < b) for a, b in zip(corners, corners[1:])):
        raise ValueError(f"active force-length corners must increase strictly: {tuple(corners)}")
    if not (np.all(p["active_fl_plateau_start"] < 1.0) and np.all(1.0 < p["active_fl_plateau_end"])):
        raise ValueError("the plateau must contain the optimal length 1.0")
    shallow_drop = p["active_fl_shallow_slope"] * (p["active_fl_plateau_start"] - p["active_fl_shallow_start"])
    if not (np.all(0.0 <= shallow_drop) and np.all(shallow_drop < 1.0)):
        raise ValueError("the shallow ascending limb must stay between 0 and 1")


def derived(p: Mapping[str, float | np.ndarray]) -> dict[str, float | np.ndarray]:
    """The DERIVED values of a model's SI parameters `p` (check_active_force_length first)."""
    check_active_force_length(p)
    corners = [p[name] for name in CORNERS]
    zero_short, shallow_start, plateau_start, plateau_end, zero_long = corners
    shallow_value = 1.0 - p["active_fl_shallow_slope"] * (plateau_start - shallow_start)
    steep = shallow_value / (shallow_start - zero_short)
    descending = -1.0 / (zero_long - plateau_end)
    slopes = (0.0, steep, p["active_fl_shallow_slope"], 0.0, descending, 0.0)
    ref = p["reference_length"]
    values = {
        "length_min": LENGTH_ENVELOPE[0] * ref,
        "length_max": LENGTH_ENVELOPE[1] * ref,
        "passive_denominator": np.expm1(p["passive_shape"]),
        "active_fl_half_width": 0.3 * functools.reduce(np.minimum, [b - a for a, b in zip(corners, corners[1:])]),
    }
    for corner, before, after in zip(CORNERS, slopes, slopes[1:]):
        values[f"{corner}_slope_change"] = after - before
    return values


@jit
def _corner(value, slope, l_norm, corner, half_width, change):
    r, dr = smooth_ramp(l_norm - corner, half_width)
    return value + change * r, slope + change * dr


@jit
def active_force_length(l_norm, q):
    """Normalised active force at normalised fiber length `l_norm`, and its slope: the
    sum of the rounded slope changes at each corner, floored at 0."""
    h = q["active_fl_half_width"]
    value, slope = _corner(0.0, 0.0, l_norm, q["active_fl_zero_short"], h, q["active_fl_zero_short_slope_change"])
    value, slope = _corner(value, slope, l_norm, q["active_fl_shallow_start"], h,
                           q["active_fl_shallow_start_slope_change"])
    value, slope = _corner(value, slope, l_norm, q["active_fl_plateau_start"], h,
                           q["active_fl_plateau_start_slope_change"])
    value, slope = _corner(value, slope, l_norm, q["active_fl_plateau_end"], h,
                           q["active_fl_plateau_end_slope_change"])
    value, slope = _corner(value, slope, l_norm, q["active_fl_zero_long"], h, q["active_fl_zero_long_slope_change"])
    if value > 0.0:
        return value, slope
    return 0.0, 0.0


@jit
def passive_force_length(strain, q):
    """Normalised passive (parallel, ECM) force at fiber strain `strain`, and its slope."""
    return exponential_force_length(strain, q["passive_strain_at_one_norm_force"], q["passive_shape"],
                                    q["passive_denominator"])


@jit
def clip_length(length, q):
    return min(max(length, q["length_min"]), q["length_max"])


@jit
def activation_rate(a, command, q):
    """da/dt [1/s] of activation a under the commanded activation (clipped to [0, 1])."""
    command = min(max(command, 0.0), 1.0)
    tau = q["activation_time_constant"] if command > a else q["deactivation_time_constant"]
    return (command - a) / tau
