"""Compiled per-muscle step and outputs of the series-titin model
(wfm_core.models.series_titin holds the equations and the numpy reference).

The step solves the same backward-Euler equations (3) and (4) for (v_M, v_N). The
reference nests two monotone solves (v_N inside v_M: about 28 residual evaluations a
step, measured); this kernel first tries Newton's method on the pair, whose Jacobian
[[A, -c], [-c, B]] is an M-matrix (A, B > c >= 0), and falls back to the nested solves
when Newton has not converged within NEWTON_2D_ITERATIONS. The root is unique, so both
routes end within the solver tolerance of the same point.
"""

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
    smooth_step,
)
from wfm_core.kernels.jit import jit
from wfm_core.kernels.musculotendon import (
    F_MAX,
    L_MAX,
    L_MIN,
    MIN_FIBRE,
    MUSCULOTENDON_PARAMETERS,
    THICK,
    cos_pennation,
    tendon_force_of,
    total_force,
)
from wfm_core.kernels.solver import MAX_ITERATIONS, newton_iteration, unbracketed

PARAMETERS = MUSCULOTENDON_PARAMETERS + (
    "activation_time_constant", "deactivation_time_constant",
    "optimal_fiber_length", "passive_strain_at_one_norm_force", "passive_shape", "passive_denominator",
    "fv_curvature", "fv_eccentric_slope", "velocity_scale",
    "titin_slack_length", "titin_strain_at_one_norm_force", "titin_shape", "titin_denominator", "titin_damping",
    "titin_damping_onset_strain", "titin_damping_step_width", "myosin_mass", "titin_actin_mass",
    "zline_contact_stiffness", "zline_length",
)
(TAU_ACT, TAU_DEACT, L_OPT, PE_STRAIN, PE_SHAPE, PE_DENOM, FV_CURV, FV_ECC, V_SCALE, N_SLACK, N_STRAIN, N_SHAPE,
 N_DENOM, N_DAMPING, N_ONSET, N_WIDTH, M_MYOSIN, M_TITIN, K_Z, Z_LINE) = range(len(MUSCULOTENDON_PARAMETERS),
                                                                             len(PARAMETERS))
# Time constants whose exp(-dt / tau) a step needs (kernels.curves.decay_factors).
DECAY_ROWS = (TAU_ACT, TAU_DEACT)
N_OUTPUTS = 9  # order of SeriesTitinModel.output_names


@jit
def titin(x_n, v_n, p, c):
    """Titin force [N]: elastic, damping, total, and d(total)/dx, d(total)/dv (eq. 1)."""
    f_max, slack, damping = p[c, F_MAX], p[c, N_SLACK], p[c, N_DAMPING]
    strain = x_n / slack - 1.0
    fk, dfk = exponential_force_length(strain, p[c, N_STRAIN], p[c, N_SHAPE], p[c, N_DENOM])
    fd, dfd = smooth_step(strain, p[c, N_ONSET], p[c, N_WIDTH])
    beta_v = damping * v_n / slack
    elastic = f_max * fk
    raw = elastic + f_max * fd * beta_v
    if raw > 0.0:
        return elastic, raw - elastic, raw, f_max * (dfk + dfd * beta_v) / slack, f_max * fd * damping / slack
    return elastic, -elastic, 0.0, 0.0, 0.0


@jit
def fibre_parallel(x_m, p, c):
    """ECM force, Z-line contact force [N], and d(ECM - contact)/dx_M."""
    f_max, l_opt = p[c, F_MAX], p[c, L_OPT]
    ecm, decm = exponential_force_length(x_m / l_opt - 1.0, p[c, PE_STRAIN], p[c, PE_SHAPE], p[c, PE_DENOM])
    gap = max(p[c, Z_LINE] - x_m / l_opt, 0.0)
    zline = f_max * p[c, K_Z] * gap * gap
    d_zline = -2.0 * f_max * p[c, K_Z] * gap / l_opt
    return f_max * ecm, zline, f_max * decm / l_opt - d_zline


@jit
def _cross_bridges(v_m, v_n, p, c, fl_old, dfl_old, a_f, dt):
    """f^CE [N] and its derivative with the sliding velocity v_m - v_n (eq. 2)."""
    l_opt, vs = p[c, L_OPT], p[c, V_SCALE]
    sliding = v_m - v_n
    fl, dfl = rising_part_implicit(fl_old, dfl_old, dt * sliding / l_opt)
    fv, dfv = force_velocity(sliding / vs, p[c, FV_CURV], p[c, FV_ECC])
    return a_f * fl * fv, a_f * (dfl * dt / l_opt * fv + fl * dfv / vs)


@jit
def _titin_balance(v_n, v_m, p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old):
    """Eq. 4 residual, its derivative with v_n, f^CE and d(f^CE)/d(sliding)."""
    f_ce, c_ce = _cross_bridges(v_m, v_n, p, c, fl_old, dfl_old, a_f, dt)
    _, _, force, d_dx, d_dv = titin(xn_old + dt * v_n, v_n, p, c)
    m_n_dt = p[c, M_TITIN] / dt
    return m_n_dt * (v_n - vn_old) - f_ce + force, m_n_dt + c_ce + dt * d_dx + d_dv, f_ce, c_ce


@jit
def _titin_residual(v_n, args):
    v_m, p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old = args
    g, dg, _, _ = _titin_balance(v_n, v_m, p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old)
    return g, dg



@jit
def _solve_titin(args, guess, step, xtol):
    """The root of _titin_residual (kernels.solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _titin_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def _titin_velocity(v_m, p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old):
    vs = p[c, V_SCALE]
    return _solve_titin((v_m, p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old), vn_old, vs, 1e-12 * vs)


@jit
def _myosin_residual(v_m, args):
    p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old, xm_old, vm_old, cos_a, length = args
    v_n = _titin_velocity(v_m, p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old)
    _, g2_dvn, f_ce, c_ce = _titin_balance(v_n, v_m, p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old)
    x_m = xm_old + dt * v_m
    force, d_tendon = tendon_force_of(length, x_m, p, c)
    ecm, zline, d_par = fibre_parallel(x_m, p, c)
    m_m_dt = p[c, M_MYOSIN] / dt
    g = m_m_dt * (v_m - vm_old) - force * cos_a + f_ce + ecm - zline
    return g, m_m_dt - dt * d_tendon * cos_a + c_ce + dt * d_par - c_ce * c_ce / g2_dvn



@jit
def _solve_myosin(args, guess, step, xtol):
    """The root of _myosin_residual (kernels.solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _myosin_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)

NEWTON_2D_ITERATIONS = 12


@jit
def _newton_2d(p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old, xm_old, vm_old, cos_a, length):
    """(v_M, v_N, converged) by Newton's method on eqs. (3) and (4) from the old velocities."""
    vs = p[c, V_SCALE]
    xtol = 1e-12 * vs
    v_m, v_n = vm_old, vn_old
    m_m_dt = p[c, M_MYOSIN] / dt
    for _ in range(NEWTON_2D_ITERATIONS):
        g2, b, f_ce, c_ce = _titin_balance(v_n, v_m, p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old)
        x_m = xm_old + dt * v_m
        force, d_tendon = tendon_force_of(length, x_m, p, c)
        ecm, zline, d_par = fibre_parallel(x_m, p, c)
        g1 = m_m_dt * (v_m - vm_old) - force * cos_a + f_ce + ecm - zline
        a = m_m_dt - dt * d_tendon * cos_a + c_ce + dt * d_par
        det = a * b - c_ce * c_ce
        if not (det > 0.0 and math.isfinite(det)):
            return v_m, v_n, False
        d_m = -(b * g1 + c_ce * g2) / det
        d_n = -(c_ce * g1 + a * g2) / det
        if abs(d_m) <= xtol and abs(d_n) <= xtol:
            return v_m, v_n, True
        v_m += d_m
        v_n += d_n
    return v_m, v_n, False


@jit
def step(state, activation, length, dt, p, fl, decay, out):
    """decay: decay_factors(p, DECAY_ROWS, dt)."""
    m = p.shape[0]
    c = m - 1
    for i in range(state.shape[1]):
        c = next_column(c, m)
        length_i = clip(length[i], p[c, L_MIN], p[c, L_MAX])
        a_old, xm_old, vm_old, xn_old, vn_old = state[0, i], state[1, i], state[2, i], state[3, i], state[4, i]
        a = first_order_step(a_old, clip(activation[i], 0.0, 1.0), decay[0, c], decay[1, c])
        l_eq = xm_old - (xn_old - p[c, N_SLACK])
        fl_old, dfl_old = active_force_length(l_eq / p[c, L_OPT], fl)
        a_f = a * p[c, F_MAX]
        cos_a = cos_pennation(xm_old, p[c, THICK], p[c, MIN_FIBRE])
        args = (p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old, xm_old, vm_old, cos_a, length_i)
        v_m, v_n, converged = _newton_2d(*args)
        if not converged:
            vs = p[c, V_SCALE]
            v_m = _solve_myosin(args, vm_old, vs, 1e-12 * vs)
            v_n = _titin_velocity(v_m, p, c, fl_old, dfl_old, a_f, dt, xn_old, vn_old)
        out[0, i] = a
        out[1, i] = xm_old + dt * v_m
        out[2, i] = v_m
        out[3, i] = xn_old + dt * v_n
        out[4, i] = v_n


@jit
def outputs(state, length, p, fl, out):
    m = p.shape[0]
    c = m - 1
    for i in range(state.shape[1]):
        c = next_column(c, m)
        length_i = clip(length[i], p[c, L_MIN], p[c, L_MAX])
        a, x_m, v_m, x_n, v_n = state[0, i], state[1, i], state[2, i], state[3, i], state[4, i]
        f_max, l_opt = p[c, F_MAX], p[c, L_OPT]
        l_eq = x_m - (x_n - p[c, N_SLACK])
        active = a * f_max * active_force_length(l_eq / l_opt, fl)[0]
        ce = active * force_velocity((v_m - v_n) / p[c, V_SCALE], p[c, FV_CURV], p[c, FV_ECC])[0]
        elastic, damping, force, _, _ = titin(x_n, v_n, p, c)
        ecm = fibre_parallel(x_m, p, c)[0]
        tendon = tendon_force_of(length_i, x_m, p, c)[0]
        out[0, i] = tendon
        out[1, i] = force
        out[2, i] = elastic
        out[3, i] = damping
        out[4, i] = ce
        out[5, i] = active
        out[6, i] = ce - active
        out[7, i] = ecm
        out[8, i] = tendon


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
