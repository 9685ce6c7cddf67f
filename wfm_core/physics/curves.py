"""The normalised constitutive curves, as compiled scalar functions.

Each takes a normalised argument and its shape constants and returns (value,
derivative): every implicit step needs both. All are finite for every finite input
(exponentials continue linearly beyond EXP_ARGUMENT_CAP) and C1 where the physics is
smooth.
"""

from __future__ import annotations

import math

from wfm_core.physics.jit import jit

# Exponentials are continued linearly (C1) beyond this argument so that no finite
# input can overflow; e^30 f_o is already far outside anything physical.
EXP_ARGUMENT_CAP = 30.0


@jit
def clip(x, lo, hi):
    return min(max(x, lo), hi)


@jit
def capped_exp(z):
    """exp(z) for z <= EXP_ARGUMENT_CAP, its tangent line beyond; value and derivative."""
    zc = min(z, EXP_ARGUMENT_CAP)
    e = math.exp(zc)
    return e * (1.0 + (z - zc)), e


@jit
def smooth_ramp(z, h):
    """max(z, 0) with its corner rounded by a parabola over |z| < h (C1)."""
    if z <= -h:
        return 0.0, 0.0
    if z >= h:
        return z, 1.0
    return (z + h) ** 2 / (4.0 * h), (z + h) / (2.0 * h)


@jit
def rising_part_implicit(value_old, slope_old, delta):
    """A force-length curve's value for an implicit step: f(x_old) + max(f'(x_old), 0)
    delta, floored at 0; and its derivative with delta.

    Taking the rising (stabilising) part of the slope implicitly and the falling part
    explicitly keeps every step's residual monotone (so it has one root) while making
    the step a Newton step on the ascending limb: a large dt then converges to the
    equilibrium instead of oscillating about it.
    """
    rising = max(slope_old, 0.0)
    value = value_old + rising * delta
    if value > 0.0:
        return value, rising
    return 0.0, 0.0


@jit
def exponential_force_length(strain, strain_at_one, shape, denominator):
    """Thelen's (2003, J Biomech Eng 125:70) exponential curve: (exp(shape strain /
    strain_at_one) - 1) / (exp(shape) - 1) for strain > 0, else 0. `denominator` is
    expm1(shape), computed once per parameter set (it costs as much as the rest)."""
    s = max(strain, 0.0)
    e, de = capped_exp(shape * s / strain_at_one)
    value = (e - 1.0) / denominator
    if strain > 0.0:
        return value, de * shape / strain_at_one / denominator
    return value, 0.0


@jit
def tendon_force_strain(strain, strain_at_one):
    """A quadratic toe up to half the strain at one normalised force, then linear (C1),
    zero in compression; 1 at `strain_at_one`."""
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
    """Hill's (1938) hyperbola when shortening, linear when lengthening (as the
    series-titin paper prescribes). Argument: fiber velocity / (v_max l_opt),
    lengthening positive; value 0 at and beyond v_max shortening, 1 isometric."""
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
    """`force_velocity` when shortening; when lengthening the hyperbola 1 + (f_ecc - 1) v
    / (v + v_half), v_half = (f_ecc - 1) / slope, which starts with `eccentric_slope` at
    zero velocity and levels off at `eccentric_max` (f_ecc): the lengthening force of
    muscle rises steeply at low speed and saturates (Katz 1939)."""
    if v_norm > 0.0:
        rise = eccentric_max - 1.0
        v_half = rise / eccentric_slope
        return 1.0 + rise * v_norm / (v_norm + v_half), rise * v_half / (v_norm + v_half) ** 2
    return force_velocity(v_norm, curvature, eccentric_slope)


@jit
def exponential_titin(x, force_scale, rate):
    """LeMoyne et al. (2014), eq. 1: F = c (exp(k x) - 1) for x >= 0, 0 below (titin is a
    filament: it cannot push). x in m, F in N."""
    e, de = capped_exp(rate * max(x, 0.0))
    value = force_scale * (e - 1.0)
    return value, (force_scale * rate * de if x > 0.0 else 0.0)


@jit
def stiffening_tendon(extension, slack_stiffness, per_force, toe_extension, linear_stiffness):
    """A series element whose stiffness grows with its force, k = k_s + beta F, from k_s
    at slack until it reaches the linear stiffness K_lin, beyond which it stays K_lin:
    F = (k_s / beta) (exp(beta x) - 1) over the toe 0 <= x < x_toe = ln(K_lin / k_s) /
    beta, then linear, C1 at x_toe (x_toe = 0: linear from slack). Slack in compression
    (x < 0: 0). x in m, F in N; returns F and dF/dx."""
    if extension <= 0.0:
        return 0.0, 0.0
    if extension < toe_extension:
        k = slack_stiffness * math.exp(per_force * extension)
        return (k - slack_stiffness) / per_force, k
    toe_force = (linear_stiffness - slack_stiffness) / per_force if toe_extension > 0.0 else 0.0
    return toe_force + linear_stiffness * (extension - toe_extension), linear_stiffness


@jit
def linear_titin(x, stiffness):
    """The earlier WFM's spring (Petak et al. 2013): F = K_ts x for x >= 0, in N."""
    if x > 0.0:
        return stiffness * x, stiffness
    return 0.0, 0.0


@jit
def smooth_step(x, centre, width):
    """C1 step 3t^2 - 2t^3 rising from 0 to 1 over [centre - width/2, centre + width/2]."""
    t = clip((x - centre) / width + 0.5, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t), 6.0 * t * (1.0 - t) / width


@jit
def first_order_step(x_old, target, decay_rising, decay_falling):
    """Exact step of dx/dt = (target - x) / tau towards a held target, given
    exp(-dt / tau) for a rising and for a falling x (activation, titin binding)."""
    decay = decay_rising if target > x_old else decay_falling
    return target + (x_old - target) * decay
