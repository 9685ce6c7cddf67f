"""Scalar forms of the curves in wfm_core.curves, compiled for the per-muscle kernels.

Each returns (value, derivative) and follows its numpy original branch for branch (the
same formulas in the same order), so kernel and reference agree to rounding;
tests/test_kernels.py holds them to it.
"""

from __future__ import annotations

import math

import numpy as np

from wfm_core.curves import EXP_ARGUMENT_CAP
from wfm_core.kernels.jit import jit

# Layout of the active force-length coefficient array (`active_fl_coefficients`):
# [half_width, corner_0..corner_4, slope_change_0..slope_change_4].
FL_CORNERS = 5


@jit
def next_column(c, m):
    """The parameter column of the next muscle, from the previous one's: columns repeat
    every m muscles (m = 1: all muscles share one). Start from c = m - 1. (Cheaper than
    i % m, a 64-bit division, once per muscle and step.)"""
    c += 1
    return 0 if c == m else c


@jit
def clip(x, lo, hi):
    return min(max(x, lo), hi)


@jit
def capped_exp(z):
    zc = min(z, EXP_ARGUMENT_CAP)
    e = math.exp(zc)
    return e * (1.0 + (z - zc)), e


@jit
def smooth_ramp(z, h):
    if z <= -h:
        return 0.0, 0.0
    if z >= h:
        return z, 1.0
    return (z + h) ** 2 / (4.0 * h), (z + h) / (2.0 * h)


@jit
def active_force_length(l_norm, fl):
    value = 0.0
    slope = 0.0
    h = fl[0]
    for i in range(FL_CORNERS):
        r, dr = smooth_ramp(l_norm - fl[1 + i], h)
        ds = fl[1 + FL_CORNERS + i]
        value += ds * r
        slope += ds * dr
    if value > 0.0:
        return value, slope
    return 0.0, 0.0


@jit
def rising_part_implicit(value_old, slope_old, delta):
    rising = max(slope_old, 0.0)
    value = value_old + rising * delta
    if value > 0.0:
        return value, rising
    return 0.0, 0.0


@jit
def exponential_force_length(strain, strain_at_one, shape, denom):
    """`denom` is expm1(shape), computed once per parameter set (it costs as much as the
    rest of the curve)."""
    s = max(strain, 0.0)
    e, de = capped_exp(shape * s / strain_at_one)
    value = (e - 1.0) / denom
    if strain > 0.0:
        return value, de * shape / strain_at_one / denom
    return value, 0.0


@jit
def tendon_force_strain(strain, strain_at_one):
    toe = 0.5 * strain_at_one
    k = 1.0 / (strain_at_one - 0.5 * toe)
    s = max(strain, 0.0)
    if s < toe:
        value, slope = k * s * s / (2.0 * toe), k * s / toe
    else:
        value, slope = k * (s - 0.5 * toe), k
    return value, (slope if strain > 0.0 else 0.0)


@jit
def force_velocity(v_norm, curvature, eccentric_slope):
    if v_norm > 0.0:
        return 1.0 + eccentric_slope * v_norm, eccentric_slope
    vc = clip(v_norm, -1.0, 0.0)
    denom = 1.0 - vc / curvature
    value = (1.0 + vc) / denom
    if v_norm > -1.0:
        return value, (1.0 + 1.0 / curvature) / denom**2
    return value, 0.0


@jit
def saturating_force_velocity(v_norm, curvature, eccentric_slope, eccentric_max):
    """wfm_core.curves.SaturatingForceVelocity."""
    if v_norm > 0.0:
        rise = eccentric_max - 1.0
        v_half = rise / eccentric_slope
        return 1.0 + rise * v_norm / (v_norm + v_half), rise * v_half / (v_norm + v_half) ** 2
    return force_velocity(v_norm, curvature, eccentric_slope)


@jit
def exponential_titin(x, force_scale, rate):
    e, de = capped_exp(rate * max(x, 0.0))
    value = force_scale * (e - 1.0)
    return value, (force_scale * rate * de if x > 0.0 else 0.0)


@jit
def linear_titin(x, stiffness):
    if x > 0.0:
        return stiffness * x, stiffness
    return 0.0, 0.0


@jit
def smooth_step(x, centre, width):
    t = clip((x - centre) / width + 0.5, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t), 6.0 * t * (1.0 - t) / width


@jit
def decay_factors(p, rows, dt):
    """exp(-dt / tau) for the time constants at `rows` of each parameter column p[c],
    as out[k, c]: computed once per step rather than once per muscle (two exponentials
    saved per muscle)."""
    out = np.empty((len(rows), p.shape[0]))
    for k in range(len(rows)):
        for c in range(p.shape[0]):
            out[k, c] = math.exp(-dt / p[c, rows[k]])
    return out


@jit
def first_order_step(x_old, target, decay_rising, decay_falling):
    """Exact step of dx/dt = (target - x) / tau towards a held target, given
    exp(-dt / tau) for a rising and for a falling x (activation, titin binding)."""
    decay = decay_rising if target > x_old else decay_falling
    return target + (x_old - target) * decay
