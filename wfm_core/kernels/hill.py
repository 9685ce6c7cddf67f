"""Compiled per-muscle step and outputs of the Hill-type baseline
(wfm_core.models.hill holds the equations and the numpy reference)."""

from __future__ import annotations

import math

import numpy as np

from wfm_core.kernels.curves import (
    active_force_length,
    clip,
    decay_factors,
    exponential_force_length,
    first_order_step,
    force_velocity,
    next_column,
    rising_part_implicit,
)
from wfm_core.kernels.jit import jit
from wfm_core.kernels.musculotendon import (
    F_MAX,
    L_MAX,
    L_MIN,
    MIN_FIBRE,
    MUSCULOTENDON_PARAMETERS,
    T_SLACK,
    T_STRAIN,
    THICK,
    cos_pennation,
    tendon_force,
    tendon_force_of,
    total_force,
)
from wfm_core.kernels.solver import MAX_ITERATIONS, newton_iteration, unbracketed
from wfm_core.solvers import STEP_XTOL

PARAMETERS = MUSCULOTENDON_PARAMETERS + (
    "activation_time_constant", "deactivation_time_constant",
    "optimal_fiber_length", "passive_strain_at_one_norm_force", "passive_shape", "passive_denominator",
    "fv_curvature", "fv_eccentric_slope", "velocity_scale", "fiber_damping",
)
(TAU_ACT, TAU_DEACT, L_OPT, PE_STRAIN, PE_SHAPE, PE_DENOM, FV_CURV, FV_ECC, V_SCALE,
 BETA) = range(len(MUSCULOTENDON_PARAMETERS), len(PARAMETERS))
# Time constants whose exp(-dt / tau) a step needs (kernels.curves.decay_factors).
DECAY_ROWS = (TAU_ACT, TAU_DEACT)
N_OUTPUTS = 7  # order of HillModel.output_names


@jit
def _residual(fibre, args):
    (l_old, dt, fl_old, dfl_old, l_opt, a_f, f_max, v_scale, inv, cos_a, curv, ecc, pe_strain, pe_shape,
     pe_denom, beta, length, thick, min_fibre, t_slack, t_strain) = args
    v = (fibre - l_old) / dt
    fl, dfl = rising_part_implicit(fl_old, dfl_old, (fibre - l_old) / l_opt)
    fv, dfv = force_velocity(v / v_scale, curv, ecc)
    fpe, dfpe = exponential_force_length(fibre / l_opt - 1.0, pe_strain, pe_shape, pe_denom)
    damper = f_max * beta * v / v_scale
    ft, dft = tendon_force(length, fibre, thick, min_fibre, t_slack, t_strain, f_max)
    g = (a_f * fl * fv + f_max * fpe + damper) * cos_a - ft
    d_active = a_f * (dfl / l_opt * fv + fl * dfv * inv)
    return g, (d_active + f_max * dfpe / l_opt + f_max * beta * inv) * cos_a - dft



@jit
def _solve(args, guess, step, xtol):
    """The root of _residual (kernels.solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def step(state, activation, length, dt, p, fl, decay, out):
    """decay: decay_factors(p, DECAY_ROWS, dt)."""
    m = p.shape[0]
    c = m - 1
    for i in range(state.shape[1]):
        c = next_column(c, m)
        length_i = clip(length[i], p[c, L_MIN], p[c, L_MAX])
        a_old, l_old = state[0, i], state[1, i]
        f_max, l_opt, v_scale = p[c, F_MAX], p[c, L_OPT], p[c, V_SCALE]
        a = first_order_step(a_old, clip(activation[i], 0.0, 1.0), decay[0, c], decay[1, c])
        fl_old, dfl_old = active_force_length(l_old / l_opt, fl)
        cos_a = cos_pennation(l_old, p[c, THICK], p[c, MIN_FIBRE])
        args = (l_old, dt, fl_old, dfl_old, l_opt, a * f_max, f_max, v_scale, 1.0 / (dt * v_scale), cos_a,
                p[c, FV_CURV], p[c, FV_ECC], p[c, PE_STRAIN], p[c, PE_SHAPE], p[c, PE_DENOM], p[c, BETA], length_i,
                p[c, THICK], p[c, MIN_FIBRE], p[c, T_SLACK], p[c, T_STRAIN])
        fibre = _solve(args, l_old, v_scale * dt, STEP_XTOL * l_opt)
        out[0, i] = a
        out[1, i] = fibre
        out[2, i] = (fibre - l_old) / dt


@jit
def outputs(state, length, p, fl, out):
    m = p.shape[0]
    c = m - 1
    for i in range(state.shape[1]):
        c = next_column(c, m)
        length_i = clip(length[i], p[c, L_MIN], p[c, L_MAX])
        a, fibre, v = state[0, i], state[1, i], state[2, i]
        f_max, l_opt, v_scale = p[c, F_MAX], p[c, L_OPT], p[c, V_SCALE]
        active = a * f_max * active_force_length(fibre / l_opt, fl)[0]
        fv = force_velocity(v / v_scale, p[c, FV_CURV], p[c, FV_ECC])[0]
        passive = f_max * exponential_force_length(fibre / l_opt - 1.0, p[c, PE_STRAIN], p[c, PE_SHAPE],
                                                   p[c, PE_DENOM])[0]
        damper = f_max * p[c, BETA] * v / v_scale
        tendon = tendon_force_of(length_i, fibre, p, c)[0]
        ce = active * fv + damper
        out[0, i] = tendon
        out[1, i] = 0.0
        out[2, i] = ce
        out[3, i] = active
        out[4, i] = ce - active
        out[5, i] = passive
        out[6, i] = tendon


@jit
def run(state, activation, length, dt, p, fl, flags, force):
    """Total force [N] into force (T, N) of T - 1 steps from `state` through activation
    and length (T, N); flags = () (CompiledPath.total_force_series)."""
    current = state.copy()
    following = np.empty_like(state)
    decay = decay_factors(p, DECAY_ROWS, dt)
    total_force(current, length[0], p, fl, force[0])
    for k in range(1, activation.shape[0]):
        step(current, activation[k], length[k], dt, p, fl, decay, following)
        current, following = following, current
        total_force(current, length[k], p, fl, force[k])
