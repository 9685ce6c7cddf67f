"""Compiled per-muscle step and outputs of the winding filament model
(wfm_core.models.wfm, which holds the derivation and the numpy reference).

Parameters arrive as a (M, len(PARAMETERS)) array, M = 1 or N (one row per muscle);
`spring` selects the titin law, `literal` the topology and `fv_law` the CE law (1:
force_velocity, 0: damper).
"""

from __future__ import annotations

import math

import numpy as np

from wfm_core.kernels.curves import (
    active_force_length,
    clip,
    decay_factors,
    exponential_force_length,
    exponential_titin,
    first_order_step,
    linear_titin,
    next_column,
    rising_part_implicit,
    saturating_force_velocity,
)
from wfm_core.kernels.jit import jit
from wfm_core.kernels.solver import MAX_ITERATIONS, newton_iteration, unbracketed
from wfm_core.solvers import STEP_XTOL

PARAMETERS = (
    "reference_length", "length_min", "length_max",
    "activation_time_constant", "deactivation_time_constant",
    "max_isometric_force", "optimal_fiber_length", "passive_strain_at_one_norm_force", "passive_shape",
    "passive_denominator",
    "f_ce_max", "titin_radius_ratio", "series_stiffness", "series_slack_length", "ce_damping",
    "titin_release_time_constant", "titin_binding_activation", "titin_binding_time_constant",
    "spring_a", "spring_b", "passive_relaxation_fraction", "passive_relaxation_time_constant",
    "max_contraction_velocity", "fv_curvature", "fv_eccentric_slope", "fv_eccentric_max",
)
(REF, L_MIN, L_MAX, TAU_ACT, TAU_DEACT, F_MAX, L_OPT, PE_STRAIN, PE_SHAPE, PE_DENOM, F_CE_MAX, RHO, K_SS, L_SS,
 C_PD, TAU_RELEASE, BIND_ACT, TAU_BIND, SPRING_A, SPRING_B, RELAX_FRACTION, TAU_RELAX, V_MAX, FV_CURV, FV_ECC,
 FV_ECC_MAX) = range(len(PARAMETERS))
# Time constants whose exp(-dt / tau) a step needs (kernels.curves.decay_factors).
DECAY_ROWS = (TAU_ACT, TAU_DEACT, TAU_BIND, TAU_RELEASE, TAU_RELAX)
# Below this bound fraction titin counts as unbound (models.wfm.UNBOUND_FRACTION).
UNBOUND_FRACTION = 1e-12
EXPONENTIAL, LINEAR = 0, 1
N_OUTPUTS = 9  # order of WindingFilamentModel.output_names


@jit
def titin_force(bound, stretch, spring, a, b):
    """Bound titin's force [N] at `stretch` [m] and d/d(stretch): F = c (exp(k x) - 1)
    (a = c, b = k) or F = K_ts x (a = K_ts)."""
    if spring == EXPONENTIAL:
        f, df = exponential_titin(stretch, a, b)
    else:
        f, df = linear_titin(stretch, a)
    return bound * f, bound * df


@jit
def _active_and_slope(ce, ce_old, fl_old, dfl_old, l_opt, a_f, fv_args):
    """a F f_L f_V at CE length ce and its derivative in ce (models.wfm reference_step's
    active_and_slope); fv_args = (fv_law, 1 / (dt v_max l_opt), curvature, slope, max)."""
    fv_law, inv_v_dt, curv, ecc, ecc_max = fv_args
    fl, dfl = rising_part_implicit(fl_old, dfl_old, (ce - ce_old) / l_opt)
    if not fv_law:
        return a_f * fl, a_f * dfl / l_opt
    fv, dfv = saturating_force_velocity((ce - ce_old) * inv_v_dt, curv, ecc, ecc_max)
    return a_f * fl * fv, a_f * (dfl / l_opt * fv + fl * dfv * inv_v_dt)


@jit
def _parallel_residual(x, args):
    bound, rest, rho, spring, sa, sb, fl_old, dfl_old, ce_old, l_opt, c_dt, a_f, k_ss, length, l_ss, fv_args = args
    f, df = titin_force(bound, rho * (x - rest), spring, sa, sb)
    active, d_active = _active_and_slope(x, ce_old, fl_old, dfl_old, l_opt, a_f, fv_args)
    g = c_dt * (x - ce_old) + active + f - k_ss * (length - x - l_ss)
    return g, c_dt + d_active + rho * df + k_ss


@jit
def _literal_residual(u, args):
    bound, rest, rho, spring, sa, sb, fl_old, dfl_old, ce_old, l_opt, c_dt, a_f, k_ss, length, l_ss, fv_args = args
    f, df = titin_force(bound, u - rest, spring, sa, sb)
    x_p = length - l_ss - (1.0 + rho) * f / k_ss
    ce = ((1.0 + rho) * x_p - u) / rho
    d_ce = -(1.0 + (1.0 + rho) ** 2 * df / k_ss) / rho
    active, d_active = _active_and_slope(ce, ce_old, fl_old, dfl_old, l_opt, a_f, fv_args)
    g = rho * f - active - c_dt * (ce - ce_old)
    return g, rho * df - (d_active + c_dt) * d_ce



@jit
def _solve_parallel(args, guess, step, xtol):
    """The root of _parallel_residual (kernels.solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _parallel_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)

@jit
def _solve_literal(args, guess, step, xtol):
    """The root of _literal_residual (kernels.solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _literal_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def binding_target(a, binding_activation):
    t = clip(a / binding_activation, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


@jit
def newly_bound_share(bound_old, bound):
    """models.wfm.newly_bound_share."""
    if bound > UNBOUND_FRACTION:
        return max(bound - bound_old, 0.0) / bound
    return 1.0


@jit
def step(state, activation, length, dt, p, fl, decay, spring, literal, fv_law, out):
    """decay: decay_factors(p, DECAY_ROWS, dt)."""
    m = p.shape[0]
    c = m - 1
    for i in range(state.shape[1]):
        c = next_column(c, m)
        length_i = clip(length[i], p[c, L_MIN], p[c, L_MAX])
        a_old, ce_old, rest_old, stretch_old, bound_old, relaxation_old, velocity_old = (
            state[0, i], state[1, i], state[2, i], state[3, i], state[4, i], state[5, i], state[6, i])
        l_opt, rho, k_ss, l_ss = p[c, L_OPT], p[c, RHO], p[c, K_SS], p[c, L_SS]
        a = first_order_step(a_old, clip(activation[i], 0.0, 1.0), decay[0, c], decay[1, c])
        fl_old, dfl_old = active_force_length(ce_old / l_opt, fl)
        a_f = a * p[c, F_CE_MAX]
        c_dt = p[c, C_PD] / dt
        target = binding_target(a, p[c, BIND_ACT])
        bound = first_order_step(bound_old, target, decay[2, c], decay[3, c])
        uptake = newly_bound_share(bound_old, bound)
        elastic = _passive(length_i, p, c)
        out[5, i] = elastic + (relaxation_old - elastic) * decay[4, c]
        sa, sb = p[c, SPRING_A], p[c, SPRING_B]
        fv_args = (fv_law, 1.0 / (dt * p[c, V_MAX] * l_opt), p[c, FV_CURV], p[c, FV_ECC], p[c, FV_ECC_MAX])
        if literal:
            rest = rest_old + stretch_old * uptake
            args = (bound, rest, rho, spring, sa, sb, fl_old, dfl_old, ce_old, l_opt, c_dt, a_f, k_ss, length_i, l_ss,
                    fv_args)
            # models.wfm._literal_guess: one Newton step on the pin's balance from the last titin length
            u_old = rest_old + stretch_old
            f_old, df_old = titin_force(bound, u_old - rest, spring, sa, sb)
            imbalance = k_ss * (length_i - l_ss - (u_old + rho * (ce_old + velocity_old * dt)) / (1.0 + rho)) \
                - (1.0 + rho) * f_old
            guess = u_old + imbalance / ((1.0 + rho) * df_old + k_ss / (1.0 + rho))
            u = _solve_literal(args, guess, 1e-3 * l_opt, STEP_XTOL * l_opt)
            f = titin_force(bound, u - rest, spring, sa, sb)[0]
            out[1, i] = ((1.0 + rho) * (length_i - l_ss - (1.0 + rho) * f / k_ss) - u) / rho
            out[3, i] = u - rest
        else:
            rest = rest_old + (ce_old - rest_old) * uptake
            args = (bound, rest, rho, spring, sa, sb, fl_old, dfl_old, ce_old, l_opt, c_dt, a_f, k_ss, length_i, l_ss,
                    fv_args)
            x = _solve_parallel(args, ce_old + velocity_old * dt, 1e-3 * l_opt, STEP_XTOL * l_opt)
            out[1, i] = x
            out[3, i] = rho * (x - rest)
        out[6, i] = (out[1, i] - ce_old) / dt
        out[0, i] = a
        out[2, i] = rest
        out[4, i] = bound


@jit
def _passive(length_i, p, c):
    """F_pe [N], the parallel element's elastic (unrelaxed) force, at musculotendon
    length length_i [m]."""
    strain = (length_i - p[c, L_SS]) / p[c, L_OPT] - 1.0
    return p[c, F_MAX] * exponential_force_length(strain, p[c, PE_STRAIN], p[c, PE_SHAPE], p[c, PE_DENOM])[0]


@jit
def _series_and_titin(ce, stretch, bound, length_i, p, c, spring, literal):
    """Series (pin) force and titin force [N]."""
    titin = titin_force(bound, stretch, spring, p[c, SPRING_A], p[c, SPRING_B])[0]
    if literal:
        return (1.0 + p[c, RHO]) * titin, titin
    return p[c, K_SS] * (length_i - ce - p[c, L_SS]), titin


@jit
def outputs(state, length, p, fl, spring, literal, fv_law, out):
    m = p.shape[0]
    c = m - 1
    for i in range(state.shape[1]):
        c = next_column(c, m)
        length_i = clip(length[i], p[c, L_MIN], p[c, L_MAX])
        a, ce, stretch, bound = state[0, i], state[1, i], state[3, i], state[4, i]
        active = a * p[c, F_CE_MAX] * active_force_length(ce / p[c, L_OPT], fl)[0]
        passive = _passive(length_i, p, c) - p[c, RELAX_FRACTION] * state[5, i]
        series, titin = _series_and_titin(ce, stretch, bound, length_i, p, c, spring, literal)
        ce_force = p[c, RHO] * titin if literal else series - titin
        out[0, i] = series + passive
        out[1, i] = titin
        out[2, i] = titin
        out[3, i] = 0.0
        out[4, i] = ce_force
        out[5, i] = active
        out[6, i] = ce_force - active
        out[7, i] = passive
        out[8, i] = series


@jit
def total_force(state, length, p, fl, spring, literal, fv_law, out):
    """outputs' row 0 alone, into out (N,)."""
    m = p.shape[0]
    c = m - 1
    for i in range(state.shape[1]):
        c = next_column(c, m)
        length_i = clip(length[i], p[c, L_MIN], p[c, L_MAX])
        series = _series_and_titin(state[1, i], state[3, i], state[4, i], length_i, p, c, spring, literal)[0]
        out[i] = series + _passive(length_i, p, c) - p[c, RELAX_FRACTION] * state[5, i]


@jit
def run(state, activation, length, dt, p, fl, flags, force):
    """Total force [N] into force (T, N) of T - 1 steps from `state` through activation
    and length (T, N); flags = (spring, literal, fv_law) (CompiledPath.total_force_series)."""
    spring, literal, fv_law = flags
    current = state.copy()
    following = np.empty_like(state)
    decay = decay_factors(p, DECAY_ROWS, dt)
    total_force(current, length[0], p, fl, spring, literal, fv_law, force[0])
    for k in range(1, activation.shape[0]):
        step(current, activation[k], length[k], dt, p, fl, decay, spring, literal, fv_law, following)
        current, following = following, current
        total_force(current, length[k], p, fl, spring, literal, fv_law, force[k])
