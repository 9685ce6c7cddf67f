"""Hill-type baseline: CE (activation x force-length x force-velocity) with a parallel
elastic element and a small parallel damper, in series with an elastic tendon, with
pennation. Same curves as the series-titin model.

Fiber equilibrium along the tendon (Zajac 1989; damped form of Millard et al. 2013,
which keeps the model free of singularities as activation goes to zero):

    F_T(L, l) = [a f_o f_L(l) f_V(v) + f_o f_PE(l) + f_o beta v / (v_max l_o)] cos(alpha)

Implicit step: backward Euler in fiber length l with cos(alpha) and the falling part
of f_L's slope lagged (`rising_part_implicit`), so the residual is strictly increasing
in l (f_V, f_PE and the damper increase with l, the tendon force decreases) and the
safeguarded Newton iteration (physics.solver) always finds its one root.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from wfm_core.physics import muscle, musculotendon
from wfm_core.physics.curves import clip, first_order_step, force_velocity, rising_part_implicit
from wfm_core.physics.declare import Derived, ParameterSpec, layout, next_record
from wfm_core.physics.jit import jit
from wfm_core.physics.muscle import activation_rate, active_force_length, clip_length, passive_force_length
from wfm_core.physics.musculotendon import cos_pennation, fiber_length_at_slack_tendon, tendon_force
from wfm_core.physics.solver import MAX_ITERATIONS, STEP_XTOL, newton_iteration, unbracketed

DAMPER = (ParameterSpec("fiber_damping", "dimensionless", "parallel fiber damping, norm. force per norm. velocity"),)
DERIVED = (*muscle.DERIVED, *musculotendon.DERIVED,
           Derived("velocity_scale", "v_max l_opt [m/s], the velocity that normalises f_V"))
PARAMETER_GROUPS = (muscle.MUSCLE, muscle.FORCE_VELOCITY, musculotendon.TENDON, DAMPER)
LAYOUT = layout(*PARAMETER_GROUPS, DERIVED)
DECAYS = muscle.ACTIVATION_TIME_CONSTANTS

STATES = ("activation", "fiber_length", "fiber_velocity")
ALGEBRAIC = ("fiber_velocity",)
# Physical bounds of the states that have them (wfm_core.physics.wfm.STATE_BOUNDS).
STATE_BOUNDS = {"activation": (0.0, 1.0)}
OUTPUTS = ("total_force", "titin_force", "ce_force", "ce_force_active", "ce_force_damping", "passive_force",
           "series_force")
# Tolerance of the continuous form's velocity solve, relative to v_max l_opt.
REFERENCE_XTOL = 1e-13


def derived(p: Mapping[str, float | np.ndarray], variant: tuple = ()) -> dict[str, float | np.ndarray]:
    return {**muscle.derived(p), **musculotendon.derived(p),
            "velocity_scale": p["max_contraction_velocity"] * p["optimal_fiber_length"]}


@jit
def _residual(fiber, args):
    """Tendon force balance along the tendon at fiber length `fiber` [m]."""
    l_old, dt, fl_old, dfl_old, a_f, inv, cos_a, length, q = args
    f_max, l_opt, v_scale, beta = q["max_isometric_force"], q["optimal_fiber_length"], q["velocity_scale"], \
        q["fiber_damping"]
    v = (fiber - l_old) / dt
    fl, dfl = rising_part_implicit(fl_old, dfl_old, (fiber - l_old) / l_opt)
    fv, dfv = force_velocity(v / v_scale, q["fv_curvature"], q["fv_eccentric_slope"])
    fpe, dfpe = passive_force_length(fiber / l_opt - 1.0, q)
    damper = f_max * beta * v / v_scale
    ft, dft = tendon_force(length, fiber, q)
    g = (a_f * fl * fv + f_max * fpe + damper) * cos_a - ft
    d_active = a_f * (dfl / l_opt * fv + fl * dfv * inv)
    return g, (d_active + f_max * dfpe / l_opt + f_max * beta * inv) * cos_a - dft


@jit
def _solve(args, guess, step, xtol):
    """The root of _residual (solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def step_one(s, activation, length, dt, q, decay, variant):
    """One muscle's state after dt [s] (STATES); decay holds exp(-dt / tau) of DECAYS."""
    length = clip_length(length, q)
    a_old, l_old = s[0], s[1]
    l_opt, v_scale = q["optimal_fiber_length"], q["velocity_scale"]
    a = first_order_step(a_old, clip(activation, 0.0, 1.0), decay["activation_time_constant"],
                         decay["deactivation_time_constant"])
    fl_old, dfl_old = active_force_length(l_old / l_opt, q)
    args = (l_old, dt, fl_old, dfl_old, a * q["max_isometric_force"], 1.0 / (dt * v_scale), cos_pennation(l_old, q),
            length, q)
    fiber = _solve(args, l_old, v_scale * dt, STEP_XTOL * l_opt)
    return a, fiber, (fiber - l_old) / dt


@jit
def outputs_one(s, length, q, variant):
    """OUTPUTS [N] of one muscle in state s at musculotendon length `length` [m]."""
    length = clip_length(length, q)
    a, fiber, v = s[0], s[1], s[2]
    f_max, l_opt, v_scale = q["max_isometric_force"], q["optimal_fiber_length"], q["velocity_scale"]
    active = a * f_max * active_force_length(fiber / l_opt, q)[0]
    fv = force_velocity(v / v_scale, q["fv_curvature"], q["fv_eccentric_slope"])[0]
    passive = f_max * passive_force_length(fiber / l_opt - 1.0, q)[0]
    damper = f_max * q["fiber_damping"] * v / v_scale
    tendon = tendon_force(length, fiber, q)[0]
    ce = active * fv + damper
    return tendon, 0.0, ce, active, ce - active, passive, tendon


@jit
def total_force_one(s, length, q, variant):
    """The tendon force [N] at the state's fiber length."""
    return tendon_force(clip_length(length, q), s[1], q)[0]


@jit
def rest_one(a, length, q, variant):
    """A cheap state near equilibrium: the fiber at a slack tendon, at rest."""
    return a, fiber_length_at_slack_tendon(clip_length(length, q), q), 0.0


# ---- the continuous model, for the reference integration (wfm_core.reference) --------
@jit
def _velocity_residual(v, args):
    """The tendon force balance at fiber velocity v [m/s], the fiber length held."""
    active, passive, tendon, cos_a, q = args
    f_max, v_scale, beta = q["max_isometric_force"], q["velocity_scale"], q["fiber_damping"]
    fv, dfv = force_velocity(v / v_scale, q["fv_curvature"], q["fv_eccentric_slope"])
    g = (active * fv + passive + f_max * beta * v / v_scale) * cos_a - tendon
    return g, (active * dfv + f_max * beta) * cos_a / v_scale


@jit
def _solve_velocity(args, guess, step, xtol):
    """The root of _velocity_residual (solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _velocity_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def consistent_one(s, activation, length, length_rate, q, variant):
    """State s with its fiber velocity the one that balances the tendon force."""
    length = clip_length(length, q)
    a, fiber = s[0], s[1]
    f_max, l_opt, v_scale = q["max_isometric_force"], q["optimal_fiber_length"], q["velocity_scale"]
    active = a * f_max * active_force_length(fiber / l_opt, q)[0]
    passive = f_max * passive_force_length(fiber / l_opt - 1.0, q)[0]
    args = (active, passive, tendon_force(length, fiber, q)[0], cos_pennation(fiber, q), q)
    return a, fiber, _solve_velocity(args, 0.0, v_scale, REFERENCE_XTOL * v_scale)


@jit
def rates_one(s, activation, length, length_rate, q, variant):
    a, _, v = consistent_one(s, activation, length, length_rate, q, variant)
    return activation_rate(a, activation, q), v, 0.0


# ---- over muscles: records repeat every m muscles (declare.next_record) -------------
@jit
def _column(state, i):
    """Muscle i's state as a tuple (faster to pass than a column view)."""
    return state[0, i], state[1, i], state[2, i]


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
