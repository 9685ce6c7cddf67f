"""Series-titin model ("A continuous and differentiable mechanical model of muscle force
and impedance").

Topology along the fiber, from the Z-line (origin) outwards:
    Z-line --[titin: spring-damper, eq. 1]-- m^N1 --[cross-bridges, eq. 2]-- m^M --[tendon]-- L
with the extracellular matrix (ECM) in parallel with the whole fiber, pennation at
constant thickness, and first-order activation dynamics.

State: fiber length x_M (Z-line to m^M), its velocity v_M, titin length x_N (Z-line to
m^N1), its velocity v_N, activation a.

    f^N  = f_o (f^K(e_N) + f^D(e_N) beta v_N / l_s^N),  e_N = x_N / l_s^N - 1       (1)
    f^CE = f_o a f^L(l_eq / l_o) f^V((v_M - v_N) / (v_max l_o))                      (2)
    m^M  dv_M/dt = f^T cos(alpha) - f^CE - f^ECM + f^Z                               (3)
    m^N1 dv_N/dt = f^CE - f^N                                                        (4)

The active-force surface f^L(l^N1, l^M) counts the cross-bridge sites available given
the actin-myosin overlap. Actin moves with m^N1 rather than with the Z-line, so the
overlap is that of a sarcomere of equivalent length l_eq = x_M - (x_N - l_s^N): the
fiber length less titin's stretch. f^Z is the Z-line contact force that appears when
myosin reaches the Z-line (fiber shorter than active_fl_zero_short l_o):
f^Z = f_o k_Z max(0, l_z - x_M / l_o)^2. Titin is a filament, so (1) is floored at 0.
In eq. 4 the paper's f^N2 (titin of the neighbouring half-sarcomere) is absorbed by the
symmetry assumption of its Fig. 2C; this model scales one half-sarcomere to the fiber.

Variant (options.series_titin_variant): `as_written`, the equations above; its unique
equilibrium at each length and activation leaves no force enhancement once a stretch's
transient has passed. `pevk_binding`, the same authors' later mechanism (Millard,
Franklin & Herzog 2023, the VEXAT model): when activated, titin's PEVK segment binds
actin, so titin's distal part, from the bond to the myosin, is stretched by the
filaments' sliding from where it bound, in parallel with the cross-bridges:

    f^P = b f_o k_P max(x_M - x_N - r, 0) / l_opt

with b the bound fraction (binding.binding_target of activation, bound within
binding.TITIN_BINDING_TIME_CONSTANT, released with pevk_release_time_constant) and r
the sliding coordinate x_M - x_N at which the bound titin is unstretched (the newly
bound share binds unstretched, as in the WFM). Bound titin does not push: where the
filaments slide back past r (the CE shortening as force develops) it is slack and r
follows them, the PEVK binding anew where it finds actin; so titin is stretched by
sliding beyond the shortest the filaments reached while bound. f^P joins f^CE in eqs.
(3) and (4). It depends on the sliding alone and rises with it, so the step keeps its
M-matrix.

Implicit step: backward Euler on (x, v) for both masses, cos(alpha) and the falling
part of f^L's slope lagged (`rising_part_implicit`), so f^CE increases with sliding.
Eq. 4 is strictly increasing in v_N and decreasing in v_M, so v_N*(v_M) is unique; eq.
3 along that curve is strictly increasing in v_M: the pair's Jacobian [[A, -c], [-c,
B]] is an M-matrix (A, B > c >= 0). The step takes Newton's method on the pair from the
old velocities and, should it not converge within NEWTON_2D_ITERATIONS, the two nested
scalar monotone solves, which cannot diverge. The root is unique, so both routes end
within the solver tolerance of the same point.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from wfm_core.physics import muscle, musculotendon
from wfm_core.physics.binding import (
    TITIN_BINDING_TIME_CONSTANT,
    UNBOUND_FOLLOW_TIME_CONSTANT,
    UNBOUND_FRACTION,
    binding_target,
    newly_bound_share,
)
from wfm_core.physics.curves import (
    clip,
    exponential_force_length,
    first_order_step,
    force_velocity,
    rising_part_implicit,
    smooth_step,
)
from wfm_core.physics.declare import Derived, ParameterSpec, layout, next_record
from wfm_core.physics.jit import jit
from wfm_core.physics.muscle import activation_rate, active_force_length, clip_length, passive_force_length
from wfm_core.physics.musculotendon import cos_pennation, fiber_length_at_slack_tendon, tendon_force
from wfm_core.physics.solver import MAX_ITERATIONS, newton_iteration, unbracketed

_S = ParameterSpec
TITIN = (
    _S("titin_slack_length", "length", "titin slack length l_s^N"),
    _S("titin_strain_at_one_norm_force", "dimensionless", "titin strain at which titin force equals f_o"),
    _S("titin_shape", "dimensionless", "exponential shape factor of the titin force-length curve f^K"),
    _S("titin_damping", "time", "titin damping beta (norm. force per titin slack lengths per second)"),
    _S("titin_damping_onset_strain", "dimensionless", "titin strain at the middle of the damping step f^D",
       0.0, math.inf, True),
    _S("titin_damping_step_width", "dimensionless", "titin strain over which f^D rises from 0 to 1"),
    _S("myosin_mass", "mass", "mass m^M between myosin and the tendon"),
    _S("titin_actin_mass", "mass", "mass m^N1 between titin and the neighbouring actin"),
    _S("zline_contact_stiffness", "dimensionless", "Z-line contact stiffness, norm. force per norm. length squared"),
)
PEVK_BINDING = (
    _S("pevk_stiffness", "dimensionless", "stiffness k_P of titin's distal part once its PEVK segment binds actin, "
       "norm. force per optimal length of sliding (series-titin pevk_binding)"),
    _S("pevk_release_time_constant", "time", "time constant of the PEVK-actin bond's release after deactivation "
       "(series-titin pevk_binding)"),
)
# What the paper's equations read; pevk_binding adds its group.
AS_WRITTEN_GROUPS = (muscle.MUSCLE, muscle.FORCE_VELOCITY, musculotendon.TENDON, TITIN)
PARAMETER_GROUPS = (*AS_WRITTEN_GROUPS, PEVK_BINDING)
DERIVED = (*muscle.DERIVED, *musculotendon.DERIVED,
           Derived("titin_binding_time_constant", "time constant of the PEVK-actin binding [s] "
                   "(binding.TITIN_BINDING_TIME_CONSTANT)"),
           Derived("velocity_scale", "v_max l_opt [m/s], the velocity that normalises f^V"),
           Derived("titin_denominator", "expm1(titin_shape) [1], f^K's normalisation"),
           Derived("zline_length", "normalised fiber length l_z at which myosin meets the Z-line [1] "
                   "(active_fl_zero_short)"))
LAYOUT = layout(*PARAMETER_GROUPS, DERIVED)
DECAYS = (*muscle.ACTIVATION_TIME_CONSTANTS, "titin_binding_time_constant", "pevk_release_time_constant")

STATES = ("activation", "fiber_length", "fiber_velocity", "titin_length", "titin_velocity", "pevk_bound",
          "pevk_rest")
ALGEBRAIC = ()
# Physical bounds of the states that have them (wfm_core.physics.wfm.STATE_BOUNDS).
STATE_BOUNDS = {"activation": (0.0, 1.0), "pevk_bound": (0.0, 1.0)}
OUTPUTS = ("total_force", "titin_force", "titin_force_elastic", "titin_force_damping", "ce_force",
           "ce_force_active", "ce_force_damping", "passive_force", "series_force")
# The variant (a tuple of one flag):
AS_WRITTEN, PEVK_BOUND = 0, 1
NEWTON_2D_ITERATIONS = 12
# The velocity solves' tolerance, relative to v_max l_opt.
VELOCITY_XTOL = 1e-12


def derived(p: Mapping[str, float | np.ndarray], variant: tuple = ()) -> dict[str, float | np.ndarray]:
    return {**muscle.derived(p), **musculotendon.derived(p),
            "titin_binding_time_constant": TITIN_BINDING_TIME_CONSTANT,
            "velocity_scale": p["max_contraction_velocity"] * p["optimal_fiber_length"],
            "titin_denominator": np.expm1(p["titin_shape"]), "zline_length": p["active_fl_zero_short"]}


# ---- elements ------------------------------------------------------------------------
@jit
def titin(x_n, v_n, q):
    """Titin force [N] (eq. 1): elastic, damping, total, and d(total)/dx, d(total)/dv."""
    f_max, slack, damping = q["max_isometric_force"], q["titin_slack_length"], q["titin_damping"]
    strain = x_n / slack - 1.0
    fk, dfk = exponential_force_length(strain, q["titin_strain_at_one_norm_force"], q["titin_shape"],
                                       q["titin_denominator"])
    fd, dfd = smooth_step(strain, q["titin_damping_onset_strain"], q["titin_damping_step_width"])
    beta_v = damping * v_n / slack
    elastic = f_max * fk
    raw = elastic + f_max * fd * beta_v
    if raw > 0.0:
        return elastic, raw - elastic, raw, f_max * (dfk + dfd * beta_v) / slack, f_max * fd * damping / slack
    return elastic, -elastic, 0.0, 0.0, 0.0


@jit
def fiber_parallel(x_m, q):
    """ECM force, Z-line contact force [N], and d(ECM - contact)/dx_M."""
    f_max, l_opt = q["max_isometric_force"], q["optimal_fiber_length"]
    ecm, decm = passive_force_length(x_m / l_opt - 1.0, q)
    gap = max(q["zline_length"] - x_m / l_opt, 0.0)
    k_z = q["zline_contact_stiffness"]
    zline = f_max * k_z * gap * gap
    d_zline = -2.0 * f_max * k_z * gap / l_opt
    return f_max * ecm, zline, f_max * decm / l_opt - d_zline


@jit
def pevk_force(k_p, gap):
    """f^P [N] of bound titin's distal part at `gap` = x_M - x_N - r [m], stiffness k_p
    = b f_o k_P / l_opt [N/m] (a filament: no push), and d/d(gap)."""
    if gap > 0.0:
        return k_p * gap, k_p
    return 0.0, 0.0


@jit
def _sliding_forces(v_m, v_n, q, fl_old, dfl_old, xb, dt):
    """What acts between actin and myosin in the step: f^CE [N] (eq. 2), plus f^P with
    pevk_binding, and its derivative with the sliding velocity v_m - v_n. xb is (a f_o,
    k_p, x_M - x_N - r at the step's start)."""
    a_f, k_p, gap_old = xb
    l_opt, vs = q["optimal_fiber_length"], q["velocity_scale"]
    sliding = v_m - v_n
    fl, dfl = rising_part_implicit(fl_old, dfl_old, dt * sliding / l_opt)
    fv, dfv = force_velocity(sliding / vs, q["fv_curvature"], q["fv_eccentric_slope"])
    f, df = a_f * fl * fv, a_f * (dfl * dt / l_opt * fv + fl * dfv / vs)
    if k_p > 0.0:
        f_p, df_p = pevk_force(k_p, gap_old + dt * sliding)
        return f + f_p, df + df_p * dt
    return f, df


# ---- the implicit step ---------------------------------------------------------------
@jit
def _titin_balance(v_n, v_m, q, fl_old, dfl_old, xb, dt, xn_old, vn_old):
    """Eq. 4's residual, its derivative with v_n, and the sliding forces (f^CE, with
    f^P) and their derivative with the sliding."""
    f_ce, c_ce = _sliding_forces(v_m, v_n, q, fl_old, dfl_old, xb, dt)
    _, _, force, d_dx, d_dv = titin(xn_old + dt * v_n, v_n, q)
    m_n_dt = q["titin_actin_mass"] / dt
    return m_n_dt * (v_n - vn_old) - f_ce + force, m_n_dt + c_ce + dt * d_dx + d_dv, f_ce, c_ce


@jit
def _titin_residual(v_n, args):
    v_m, q, fl_old, dfl_old, xb, dt, xn_old, vn_old = args
    g, dg, _, _ = _titin_balance(v_n, v_m, q, fl_old, dfl_old, xb, dt, xn_old, vn_old)
    return g, dg


@jit
def _solve_titin(args, guess, step, xtol):
    """The root of _titin_residual (solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _titin_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def _titin_velocity(v_m, q, fl_old, dfl_old, xb, dt, xn_old, vn_old):
    """v_N solving eq. 4 at myosin velocity v_m."""
    vs = q["velocity_scale"]
    return _solve_titin((v_m, q, fl_old, dfl_old, xb, dt, xn_old, vn_old), vn_old, vs, VELOCITY_XTOL * vs)


@jit
def _myosin_residual(v_m, args):
    """Eq. 3 along v_N*(v_m), with its total derivative."""
    q, fl_old, dfl_old, xb, dt, xn_old, vn_old, xm_old, vm_old, cos_a, length = args
    v_n = _titin_velocity(v_m, q, fl_old, dfl_old, xb, dt, xn_old, vn_old)
    _, g2_dvn, f_ce, c_ce = _titin_balance(v_n, v_m, q, fl_old, dfl_old, xb, dt, xn_old, vn_old)
    x_m = xm_old + dt * v_m
    force, d_tendon = tendon_force(length, x_m, q)
    ecm, zline, d_par = fiber_parallel(x_m, q)
    m_m_dt = q["myosin_mass"] / dt
    g = m_m_dt * (v_m - vm_old) - force * cos_a + f_ce + ecm - zline
    return g, m_m_dt - dt * d_tendon * cos_a + c_ce + dt * d_par - c_ce * c_ce / g2_dvn


@jit
def _solve_myosin(args, guess, step, xtol):
    """The root of _myosin_residual (solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _myosin_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def _newton_2d(q, fl_old, dfl_old, xb, dt, xn_old, vn_old, xm_old, vm_old, cos_a, length):
    """(v_M, v_N, converged) by Newton's method on eqs. (3) and (4) from the old velocities."""
    xtol = VELOCITY_XTOL * q["velocity_scale"]
    v_m, v_n = vm_old, vn_old
    m_m_dt = q["myosin_mass"] / dt
    for _ in range(NEWTON_2D_ITERATIONS):
        g2, b, f_ce, c_ce = _titin_balance(v_n, v_m, q, fl_old, dfl_old, xb, dt, xn_old, vn_old)
        x_m = xm_old + dt * v_m
        force, d_tendon = tendon_force(length, x_m, q)
        ecm, zline, d_par = fiber_parallel(x_m, q)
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
def step_one(s, activation, length, dt, q, decay, variant):
    """One muscle's state after dt [s] (STATES); decay holds exp(-dt / tau) of DECAYS."""
    length = clip_length(length, q)
    a_old, xm_old, vm_old, xn_old, vn_old, bound_old, rest_old = s
    a = first_order_step(a_old, clip(activation, 0.0, 1.0), decay["activation_time_constant"],
                         decay["deactivation_time_constant"])
    l_eq = xm_old - (xn_old - q["titin_slack_length"])
    fl_old, dfl_old = active_force_length(l_eq / q["optimal_fiber_length"], q)
    a_f = a * q["max_isometric_force"]
    bound, rest = bound_old, rest_old
    k_p = 0.0
    if variant[0] == PEVK_BOUND:
        bound = first_order_step(bound_old, binding_target(a), decay["titin_binding_time_constant"],
                                 decay["pevk_release_time_constant"])
        # The newly bound share binds unstretched, at the sliding coordinate it finds.
        rest = rest_old + (xm_old - xn_old - rest_old) * newly_bound_share(bound_old, bound)
        k_p = bound * q["max_isometric_force"] * q["pevk_stiffness"] / q["optimal_fiber_length"]
    xb = (a_f, k_p, xm_old - xn_old - rest)
    cos_a = cos_pennation(xm_old, q)
    v_m, v_n, converged = _newton_2d(q, fl_old, dfl_old, xb, dt, xn_old, vn_old, xm_old, vm_old, cos_a, length)
    if not converged:
        vs = q["velocity_scale"]
        args = (q, fl_old, dfl_old, xb, dt, xn_old, vn_old, xm_old, vm_old, cos_a, length)
        v_m = _solve_myosin(args, vm_old, vs, VELOCITY_XTOL * vs)
        v_n = _titin_velocity(v_m, q, fl_old, dfl_old, xb, dt, xn_old, vn_old)
    x_m, x_n = xm_old + dt * v_m, xn_old + dt * v_n
    if variant[0] == PEVK_BOUND and x_m - x_n < rest:
        rest = x_m - x_n  # slack bound titin takes up its slack: the PEVK binds anew where it is
    return a, x_m, v_m, x_n, v_n, bound, rest


# ---- forces ----------------------------------------------------------------------------
@jit
def outputs_one(s, length, q, variant):
    """OUTPUTS [N] of one muscle in state s at musculotendon length `length` [m]."""
    length = clip_length(length, q)
    a, x_m, v_m, x_n, v_n = s[0], s[1], s[2], s[3], s[4]
    l_eq = x_m - (x_n - q["titin_slack_length"])
    active = a * q["max_isometric_force"] * active_force_length(l_eq / q["optimal_fiber_length"], q)[0]
    ce = active * force_velocity((v_m - v_n) / q["velocity_scale"], q["fv_curvature"], q["fv_eccentric_slope"])[0]
    # Titin's force is its series part's, f^N: with pevk_binding that carries f^P too.
    elastic, damping, force, _, _ = titin(x_n, v_n, q)
    ecm = fiber_parallel(x_m, q)[0]
    tendon = tendon_force(length, x_m, q)[0]
    return tendon, force, elastic, damping, ce, active, ce - active, ecm, tendon


@jit
def total_force_one(s, length, q, variant):
    """The tendon force [N] at the state's fiber length."""
    return tendon_force(clip_length(length, q), s[1], q)[0]


@jit
def rest_one(a, length, q, variant):
    """A cheap state near equilibrium: the fiber at a slack tendon, titin slack, at rest
    (with pevk_binding: bound as activation asks, unstretched)."""
    x_m = fiber_length_at_slack_tendon(clip_length(length, q), q)
    bound = binding_target(a) if variant[0] == PEVK_BOUND else 0.0
    return a, x_m, 0.0, q["titin_slack_length"], 0.0, bound, x_m - q["titin_slack_length"]


# ---- the continuous model, for the reference integration (wfm_core.reference) --------
@jit
def consistent_one(s, activation, length, length_rate, q, variant):
    """Every row is integrated: the state as it is."""
    return s[0], s[1], s[2], s[3], s[4], s[5], s[6]


@jit
def rates_one(s, activation, length, length_rate, q, variant):
    """Eqs. (3) and (4) with the activation dynamics."""
    length = clip_length(length, q)
    a, x_m, v_m, x_n, v_n, bound, rest = s
    l_eq = x_m - (x_n - q["titin_slack_length"])
    f_ce = a * q["max_isometric_force"] * active_force_length(l_eq / q["optimal_fiber_length"], q)[0] * \
        force_velocity((v_m - v_n) / q["velocity_scale"], q["fv_curvature"], q["fv_eccentric_slope"])[0]
    d_bound = d_rest = 0.0
    if variant[0] == PEVK_BOUND:
        target = binding_target(a)
        tau = TITIN_BINDING_TIME_CONSTANT if target > bound else q["pevk_release_time_constant"]
        d_bound = (target - bound) / tau
        gap = x_m - x_n - rest
        rate = max(d_bound, 0.0) / bound if bound > UNBOUND_FRACTION else 1.0 / UNBOUND_FOLLOW_TIME_CONSTANT
        d_rest = rate * gap
        if gap < 0.0:
            d_rest += gap / UNBOUND_FOLLOW_TIME_CONSTANT  # slack: the attachment follows (the step: at once)
        f_ce += pevk_force(bound * q["max_isometric_force"] * q["pevk_stiffness"] / q["optimal_fiber_length"],
                           gap)[0]
    force = titin(x_n, v_n, q)[2]
    ecm, zline, _ = fiber_parallel(x_m, q)
    tendon = tendon_force(length, x_m, q)[0]
    dv_m = (tendon * cos_pennation(x_m, q) - f_ce - ecm + zline) / q["myosin_mass"]
    dv_n = (f_ce - force) / q["titin_actin_mass"]
    return activation_rate(a, activation, q), v_m, dv_m, v_n, dv_n, d_bound, d_rest


# ---- over muscles: records repeat every m muscles (declare.next_record) -------------
@jit
def _column(state, i):
    """Muscle i's state as a tuple (faster to pass than a column view)."""
    return state[0, i], state[1, i], state[2, i], state[3, i], state[4, i], state[5, i], state[6, i]


@jit
def step(state, activation, length, dt, p, decay, variant, out):
    m = p.shape[0]
    row = m - 1
    for i in range(state.shape[1]):
        row = next_record(row, m)
        new = step_one(_column(state, i), activation[i], length[i], dt, p[row], decay[row], variant)
        for k in range(len(new)):
            out[k, i] = new[k]


@jit
def outputs(state, length, p, variant, out):
    m = p.shape[0]
    row = m - 1
    for i in range(state.shape[1]):
        row = next_record(row, m)
        forces = outputs_one(_column(state, i), length[i], p[row], variant)
        for k in range(len(forces)):
            out[k, i] = forces[k]


@jit
def step_outputs(state, activation, length, dt, p, decay, variant, out, forces):
    """`step` into `out`, then `outputs` of that new state into `forces`: one call for a
    loop that needs both at every step (a body's), one dispatch fewer."""
    step(state, activation, length, dt, p, decay, variant, out)
    outputs(out, length, p, variant, forces)


@jit
def total_force(state, length, p, variant, out):
    m = p.shape[0]
    row = m - 1
    for i in range(state.shape[1]):
        row = next_record(row, m)
        out[i] = total_force_one(_column(state, i), length[i], p[row], variant)


@jit
def run(state, activation, length, dt, p, decay, variant, force):
    """Total force [N] into force (T, N) of T - 1 steps from `state` through activation
    and length (T, N)."""
    current = state.copy()
    following = np.empty_like(state)
    total_force(current, length[0], p, variant, force[0])
    for k in range(1, activation.shape[0]):
        step(current, activation[k], length[k], dt, p, decay, variant, following)
        current, following = following, current
        total_force(current, length[k], p, variant, force[k])
