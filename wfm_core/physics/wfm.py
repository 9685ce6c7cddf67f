"""Winding filament model (WFM), with an exponential (LeMoyne et al. 2014) or linear
(Petak et al. 2013) titin spring, in two topologies: `literal` and `parallel`.

The full derivation is in docs/wfm_derivation.md (what the paper states and what we
added, marked so); the short form:

Elements (LeMoyne 2014, Fig. 2): a contractile element (CE) in parallel with a viscous
damper C_pd pulls on a geared pulley at radius r_ce; the titin spring pulls on the
pulley at radius r_ts; the pulley's pin centre X_p is joined by a series spring K_ss to
the muscle end X_m = L. Positions are measured from the fixed muscle origin; rho =
r_ts / r_ce. CE and titin strands leave the pulley on opposite sides, so a rotation
theta gives X_ce = X_p - r_ce theta and X_ts = X_p + r_ts theta, that is

    X_ts = (1 + rho) X_p - rho X_ce.                                   (kinematics)

Titin engages at activation (winding filament hypothesis: Ca2+ makes titin's N2A region
bind the thin filament; physics.binding). A bound fraction b follows activation (target 1 above
TITIN_BINDING_ACTIVATION, 0 at rest) with TITIN_BINDING_TIME_CONSTANT as it rises and
titin_release_time_constant as it falls; titin's force is b F_ts(x). Unbound titin
carries no force. X_b is the mean rest coordinate of the bound titin: titin binds
unstretched, so binding moves X_b towards the current coordinate by the newly bound
share, dX_b/dt = max(db/dt, 0) / b (X - X_b), and release leaves it where it is (the
strands that stay bound keep their stretch). With nothing bound X_b follows X. So
titin bound at activation keeps the rest length it had then, through the whole hold
and after deactivation until it lets go.

literal  (massless pulley, everything as drawn). Torque balance F_ts r_ts = F_path r_ce
         and force balance on the pin K_ss (L - X_p - l_ss) = F_path + F_ts give
           C_pd dX_ce/dt = rho F_ts(X_ts - X_b) - a F_ce,max f_L(X_ce / l_opt)
           total force   = (1 + rho) F_ts + F_pe(L).
         Titin force is tied to the CE force, so total = F_CE (1 + 1/rho): after a
         stretch on the descending limb the CE settles longer than in the isometric
         reference and the model shows force depression, not enhancement
         (tests/core/models/test_wfm_topology.py demonstrates it).
parallel (the variant the hypothesis implies). Cross-bridges hold the pulley's rotation
         to the CE's sliding, so titin's torque is carried by the thin filament and its
         force reaches the pin in parallel with the CE path. Titin is wound by
         rho * (X_ce - X_b); X_p = X_ce:
           C_pd dX_ce/dt = K_ss (L - X_ce - l_ss) - a F_max f_L(X_ce/l_opt) - F_ts(rho (X_ce - X_b))
           total force   = K_ss (L - X_ce - l_ss) + F_pe(L).

Contractile element law (options.wfm_ce_law; the paper gives the CE no force law):
damper          the CE's force is a F_max f_L(X_ce / l_opt); all velocity dependence is
                the damper C_pd (LeMoyne 2014 as drawn; the default).
force_velocity  a F_max f_L f_V(v), v = dX_ce/dt / (v_max l_opt), f_V Hill's hyperbola
                when shortening and a saturating hyperbola when lengthening
                (curves.saturating_force_velocity), with C_pd still in parallel.

F_pe is a passive parallel element on the fiber length L - l_ss (the paper has none;
passive muscle bears force, so every model here has one). Passive muscle relaxes under
a held stretch (Herzog & Leonard 2002's passive trials lose 12-14 % of their force
within 5 s, `wfm validation-tables`), so F_pe is quasi-linear viscoelastic with one relaxation
term: force F_pe(L) - g w, dw/dt = (F_pe(L) - w) / tau_r, g =
passive_relaxation_fraction (0 makes it elastic), tau_r =
passive_relaxation_time_constant; at constant length it relaxes to (1 - g) F_pe(L).
F_ce,max is chosen so that the peak active isometric force of the muscle equals
max_isometric_force: F_max rho / (1 + rho) in `literal`, F_max in `parallel`.

Implicit step: backward Euler with the falling part of f_L's slope lagged one step
(`rising_part_implicit`), which turns each step into one strictly increasing scalar
equation per muscle (in titin length for `literal`, in CE length for `parallel`),
solved by the safeguarded Newton iteration (physics.solver): f_V rises with velocity,
so f_L f_V still rises with the unknown. Binding, release, the rest coordinate and the
passive relaxation take exact exponential or explicit steps before the solve.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from wfm_core.physics import muscle
from wfm_core.physics.binding import (
    TITIN_BINDING_TIME_CONSTANT,
    UNBOUND_FOLLOW_TIME_CONSTANT,
    UNBOUND_FRACTION,
    binding_target,
    newly_bound_share,
)
from wfm_core.physics.curves import (
    clip,
    exponential_titin,
    first_order_step,
    linear_titin,
    rising_part_implicit,
    saturating_force_velocity,
    stiffening_tendon,
)
from wfm_core.physics.declare import Derived, ParameterSpec, layout, next_record
from wfm_core.physics.jit import jit
from wfm_core.physics.muscle import activation_rate, active_force_length, clip_length, passive_force_length
from wfm_core.physics.solver import MAX_ITERATIONS, STEP_XTOL, newton_iteration, unbracketed

_S = ParameterSpec
STRUCTURE = (
    _S("series_stiffness", "stiffness", "series spring K_ss"),
    _S("series_slack_length", "length", "series spring slack length"),
    _S("ce_damping", "damping", "viscous damper C_pd in parallel with the CE"),
    _S("titin_radius_ratio", "dimensionless", "pulley radius ratio r_ts / r_ce"),
    _S("titin_release_time_constant", "time", "time constant of titin unbinding after deactivation (WFM)"),
    _S("passive_relaxation_fraction", "dimensionless", "fraction of the passive force that relaxes at constant "
       "length (WFM; 0: elastic)", 0.0, 1.0, True),
    _S("passive_relaxation_time_constant", "time", "time constant of passive stress relaxation (WFM)"),
)
# The series element as a stiffening tendon (options.wfm_series_element =
# stiffening_tendon): its stiffness grows with its force from the slack stiffness until it
# reaches series_stiffness, as the whole muscle's stiffness grows with force (Kirsch et
# al. 1994: about in proportion), from the tendon's toe and from the cross-bridges in
# series, whose number, and so stiffness, grows with the force they bear.
STIFFENING_SERIES = (
    _S("series_slack_stiffness", "stiffness", "stiffness of the stiffening series element at slack "
       "(stiffening_tendon)"),
    _S("series_stiffness_per_force", "inverse_length", "growth of the stiffening series element's stiffness "
       "with its force, dK/dF, until it reaches series_stiffness (stiffening_tendon)"),
)
# A Kelvin-Voigt element in series with the stiffening tendon (options.wfm_series_element
# = viscoelastic_tendon): a spring and a damper side by side, whose compliance the slow
# changes of force (an isometric onset, the hold after a stretch) see and Kirsch's fast
# perturbations do not. Kirsch et al. 1994's 15-90 Hz stiffness is the tendon's, from
# the line through Fig. 12; the ramps' onsets want the series path about four times as
# compliant at 20 N (docs/validation.md, the stiffening candidate). Nothing measured
# here fixes the element, so both of its parameters are fitted.
KELVIN_VOIGT_SERIES = (
    _S("series_viscous_stiffness", "stiffness", "stiffness of the Kelvin-Voigt element in series with the "
       "stiffening tendon (viscoelastic_tendon)"),
    _S("series_viscous_time_constant", "time", "time constant damping / stiffness of the Kelvin-Voigt element in "
       "series (viscoelastic_tendon)"),
)
# A damper across the stiffening element (options.wfm_series_element =
# damped_viscoelastic_tendon), its coefficient the element's stiffness times a time
# constant: the whole muscle's 15-90 Hz impedance is not elastic, Kirsch et al. 1994's
# damping B grows with force as K does, B / K about 8 ms at every force of Fig. 12
# (the cross-bridges' viscoelasticity), and an elastic element caps the gain of Fig. 3
# at its own stiffness where Kirsch's rises with frequency.
SERIES_DAMPER = (
    _S("series_damping_time_constant", "time", "time constant damping / stiffness of the damper across the "
       "stiffening series element (damped_viscoelastic_tendon)"),
)
EXPONENTIAL_SPRING = (
    _S("titin_exp_force_scale", "force", "c of the exponential titin spring c(exp(kx)-1)"),
    _S("titin_exp_rate", "inverse_length", "k of the exponential titin spring c(exp(kx)-1)"),
)
LINEAR_SPRING = (_S("titin_linear_stiffness", "stiffness", "K_ts of the linear titin spring (Petak 2013)"),)
FORCE_VELOCITY_CE = (*muscle.FORCE_VELOCITY, _S(
    "fv_eccentric_max", "dimensionless", "norm. force the lengthening side levels off at (WFM force_velocity CE)",
    1.0))
# Hold mechanisms (options.wfm_hold_mechanism, parallel topology only): candidates for
# what the plain model gets wrong in the hold after a stretch (docs/models.md).
TITIN_SLIP = (_S("titin_slip_force", "force", "force of fully bound titin above which its actin attachment "
                 "slips (WFM titin_slip)"),)
TITIN_ACTIVATION = (_S("titin_activation_stiffening", "dimensionless", "titin force gained at full activation, "
                       "F_ts (1 + g a) (WFM titin_activation)", 0.0, math.inf, True),)
CE_MEMORY = (
    _S("ce_memory_gain", "dimensionless", "norm. CE force gained per optimal length of active lengthening "
       "(WFM ce_memory)"),
    _S("ce_memory_max", "dimensionless", "norm. CE force the stretch memory saturates at (WFM ce_memory)"),
    _S("ce_memory_time_constant", "time", "time constant of the stretch memory's relaxation (WFM ce_memory)"),
)
NONUNIFORMITY = (
    _S("nonuniformity_gain", "dimensionless", "share of active lengthening on the descending limb taken up by "
       "overstretched sarcomeres (WFM nonuniformity)", 0.0, 1.0),
    _S("nonuniformity_max", "dimensionless", "largest shortening of the still-overlapping sarcomeres, in "
       "optimal lengths (WFM nonuniformity)"),
    _S("nonuniformity_recovery_time_constant", "time", "time constant over which relaxed sarcomeres even out "
       "(WFM nonuniformity)"),
)
TITIN_SLOW_POOL = (
    _S("titin_slow_pool_share", "dimensionless", "share of bound titin in the pool that releases slowly after "
       "deactivation (WFM titin_slow_pool)", 0.0, 1.0, True),
    _S("titin_slow_pool_release_time_constant", "time", "time constant of the slow pool's unbinding after "
       "deactivation (WFM titin_slow_pool)"),
)
DERIVED = (
    *muscle.DERIVED,
    Derived("f_ce_max", "the CE's peak force [N]: max_isometric_force rho / (1 + rho) literal, itself parallel"),
    Derived("titin_binding_time_constant", "time constant of titin binding [s] (TITIN_BINDING_TIME_CONSTANT)"),
    Derived("titin_slip_stretch", "titin stretch [m] at which the spring's force is titin_slip_force (NaN "
            "without titin_slip)"),
    Derived("series_toe_extension", "extension [m] at which the stiffening series element's stiffness reaches "
            "series_stiffness (NaN but with stiffening_tendon)"),
)
# Every group any variant reads (a variant's parameter set gives those it uses), and
# the record's fields.
PARAMETER_GROUPS = (muscle.MUSCLE, STRUCTURE, STIFFENING_SERIES, KELVIN_VOIGT_SERIES, SERIES_DAMPER,
                    EXPONENTIAL_SPRING,
                    LINEAR_SPRING,
                    FORCE_VELOCITY_CE, TITIN_SLIP, TITIN_ACTIVATION, CE_MEMORY, NONUNIFORMITY, TITIN_SLOW_POOL)
LAYOUT = layout(*PARAMETER_GROUPS, DERIVED)
DECAYS = (*muscle.ACTIVATION_TIME_CONSTANTS, "titin_binding_time_constant", "titin_release_time_constant",
          "passive_relaxation_time_constant", "titin_slow_pool_release_time_constant")

STATES = ("activation", "ce_length", "titin_rest", "titin_stretch", "titin_bound", "passive_relaxation",
          "ce_velocity", "ce_memory", "sarcomere_shift", "titin_bound_slow", "series_viscous_extension",
          "series_tendon_extension", "series_damper_force")
# The CE velocity is the step's (X_ce - X_ce,old) / dt, and in the continuous form
# dX_ce/dt itself; the step reads it only as its first guess. The stiffening element's
# extension [m] and its damper's force [N] (0 but with damped_viscoelastic_tendon) follow
# from the others and the length (and its rate); the step reads the extension as the
# damper's start.
ALGEBRAIC = ("titin_stretch", "ce_velocity", "series_tendon_extension", "series_damper_force")
# The physical bounds of the states that have them (a number, or a parameter's name; a
# parameter the variant lacks means its state stays 0). Each state's step keeps it
# inside by construction: exact exponential steps towards targets inside the bounds.
# The passive relaxation has its own, length-dependent upper bound (relaxation_step).
STATE_BOUNDS = {"activation": (0.0, 1.0), "titin_bound": (0.0, 1.0), "ce_memory": (0.0, "ce_memory_max"),
                "sarcomere_shift": (0.0, "nonuniformity_max"), "passive_relaxation": (0.0, math.inf),
                "titin_bound_slow": (0.0, 1.0), "series_viscous_extension": (0.0, math.inf)}
OUTPUTS = ("total_force", "titin_force", "titin_force_elastic", "titin_force_damping", "ce_force",
           "ce_force_active", "ce_force_damping", "passive_force", "series_force")

# The variant, a tuple of four flags (spring law, topology, CE law, hold mechanisms);
# the hold mechanisms are bits, so that several combine (SLIP | MEMORY).
EXPONENTIAL, LINEAR = 0, 1
PARALLEL, LITERAL = 0, 1
DAMPER, FORCE_VELOCITY = 0, 1
NO_HOLD_MECHANISM, SLIP, ACTIVATION_STIFFENING, MEMORY, NONUNIFORM, SLOW_POOL = 0, 1, 2, 4, 8, 16
# A structural bit beside them (options.wfm_series_element = tendon): the series element
# is a tendon, slack in compression, not a spring that pushes as it is compressed.
SLACK_TENDON = 32
# With it (options.wfm_series_element = stiffening_tendon): the tendon's stiffness grows
# with its force (STIFFENING_SERIES, curves.stiffening_tendon).
STIFFENING = 256
# With it (options.wfm_series_element = viscoelastic_tendon): a Kelvin-Voigt element in
# series with the stiffening tendon (KELVIN_VOIGT_SERIES); its extension is a state.
KELVIN_VOIGT = 512
# With it (options.wfm_series_element = damped_viscoelastic_tendon): a damper across the
# stiffening tendon (SERIES_DAMPER).
DAMPED = 1024
# A change to the stretch memory (MEMORY): bound titin's force takes its share of the
# memory's capacity (occupied_capacity).
SHARED_CAPACITY = 64
# Bound titin winds on the thin filament as the CE shortens: it takes up its slack
# instead of going slack (titin_winding).
WINDING = 128
# In the continuous form, how fast wound titin takes up its slack [s]: a stiff but
# continuous rate (a switched one lets the integrator keep the slack it crossed into),
# far below any time of the muscle (a CE shortening at 30 mm/s lags 3e-5 mm).
WINDING_FOLLOW_TIME_CONSTANT = 1e-6

# The stretch memory (ce_memory) is held by the attached cross-bridges: where the thick
# and thin filaments no longer overlap (f_L = 0) there are none, so active lengthening
# there builds no memory and what was built is lost at the cross-bridges' detachment
# rate, within about this time [s]. (No recording here goes beyond overlap; a muscle
# pulled past it and back otherwise kept its enhancement for the memory's 30 s.)
UNOVERLAPPED_MEMORY_TIME_CONSTANT = 1e-3

# Tolerance of the continuous form's algebraic solves, relative to l_opt (and to
# v_max l_opt for velocities): far below the step's, as a reference should be.
REFERENCE_XTOL = 1e-13


def derived(p: Mapping[str, float | np.ndarray], variant: tuple[int, int, int, int]) -> dict[str, float | np.ndarray]:
    rho = p["titin_radius_ratio"]
    literal = variant[1] == LITERAL
    return {**muscle.derived(p), "f_ce_max": p["max_isometric_force"] * (rho / (1.0 + rho) if literal else 1.0),
            "titin_binding_time_constant": TITIN_BINDING_TIME_CONSTANT,
            "titin_slip_stretch": _slip_stretch(p, variant[0]) if variant[3] & SLIP else math.nan,
            "series_toe_extension": _toe_extension(p) if variant[3] & STIFFENING else math.nan}


def _toe_extension(p: Mapping[str, float | np.ndarray]) -> float | np.ndarray:
    """The extension [m] at which the stiffening series element reaches series_stiffness
    (0 when its slack stiffness is already that)."""
    ratio = np.asarray(p["series_stiffness"]) / np.asarray(p["series_slack_stiffness"])
    return np.log(np.maximum(ratio, 1.0)) / p["series_stiffness_per_force"]


def _slip_stretch(p: Mapping[str, float | np.ndarray], spring_law: int) -> float | np.ndarray:
    """The titin stretch [m] at which the spring's force reaches titin_slip_force."""
    if spring_law == EXPONENTIAL:
        return np.log1p(p["titin_slip_force"] / p["titin_exp_force_scale"]) / p["titin_exp_rate"]
    return p["titin_slip_force"] / p["titin_linear_stiffness"]


# ---- elements ------------------------------------------------------------------------
@jit
def titin_force(bound, stretch, q, spring_law):
    """Force [N] of the bound fraction of titin at `stretch` [m], and d/d(stretch)."""
    if spring_law == EXPONENTIAL:
        f, df = exponential_titin(stretch, q["titin_exp_force_scale"], q["titin_exp_rate"])
    else:
        f, df = linear_titin(stretch, q["titin_linear_stiffness"])
    return bound * f, bound * df


@jit
def bound_titin_force(bound, stretch, a, q, variant):
    """titin_force with the hold mechanism's change to it, at activation a: held at
    the slip force beyond the slip stretch (titin_slip: the step then moves the
    attachment, so the stretch never stays beyond it), or stiffened by activation
    (titin_activation)."""
    f, df = titin_force(bound, stretch, q, variant[0])
    if variant[3] & SLIP and stretch > q["titin_slip_stretch"]:
        f, df = bound * q["titin_slip_force"], 0.0
    if variant[3] & ACTIVATION_STIFFENING:
        gain = 1.0 + q["titin_activation_stiffening"] * a
        return f * gain, df * gain
    return f, df


@jit
def titin_binding_step(bound_old, slow_old, target, q, decay, variant):
    """The bound fraction b after a step, and the slow pool's own bound fraction: one
    exact first-order step towards the binding target, binding with
    titin_binding_time_constant and releasing with titin_release_time_constant; with
    titin_slow_pool a share phi of the titin releases with the slow pool's time
    constant instead, b = (1 - phi) b_fast + phi b_slow (the slow pool is 0 without it).
    The muscle keeps 80-91 % of its passive force enhancement from 2 s after
    deactivation to about 5 s after it, where one release time constant that lets PFE
    fall as it does in the first 2 s keeps 30-70 %."""
    bind = decay["titin_binding_time_constant"]
    if not variant[3] & SLOW_POOL:
        return first_order_step(bound_old, target, bind, decay["titin_release_time_constant"]), 0.0
    share = q["titin_slow_pool_share"]
    fast_old = (bound_old - share * slow_old) / (1.0 - share) if share < 1.0 else bound_old
    fast = first_order_step(min(max(fast_old, 0.0), 1.0), target, bind, decay["titin_release_time_constant"])
    slow = first_order_step(slow_old, target, bind, decay["titin_slow_pool_release_time_constant"])
    return (1.0 - share) * fast + share * slow, slow


@jit
def titin_binding_rates(bound, slow, target, q, variant):
    """d/dt of titin_binding_step's b and slow pool (the continuous form)."""
    if not variant[3] & SLOW_POOL:
        return _first_order_rate(bound, target, q["titin_release_time_constant"]), 0.0
    share = q["titin_slow_pool_share"]
    fast = (bound - share * slow) / (1.0 - share) if share < 1.0 else bound
    d_slow = _first_order_rate(slow, target, q["titin_slow_pool_release_time_constant"])
    return (1.0 - share) * _first_order_rate(fast, target, q["titin_release_time_constant"]) + share * d_slow, d_slow


@jit
def _first_order_rate(x, target, tau_falling):
    """(target - x) / tau: binding (TITIN_BINDING_TIME_CONSTANT) or releasing."""
    return (target - x) / (TITIN_BINDING_TIME_CONSTANT if target > x else tau_falling)


@jit
def saturating_memory_step(m_old, drive, m_max, recovery_rate, dt, occupied):
    """Exact step over dt of dm/dt = drive (1 - (m + occupied) / m_max) - recovery_rate m,
    drive, recovery rate [1/s] and the capacity others occupy held, never below 0: the
    CE's stretch memory (which titin's force shares, shared_capacity) and the sarcomere
    shift (occupied 0). Once more than the whole capacity is occupied, active
    lengthening lowers the memory instead of raising it."""
    rate = drive / m_max + recovery_rate
    if rate <= 0.0:
        return m_old
    settled = drive * (1.0 - occupied / m_max) / rate
    return max(settled + (m_old - settled) * math.exp(-rate * dt), 0.0)


@jit
def _lengthening_drive(gain, a, ce, ce_velocity, shift, q, descending_only):
    """What active CE lengthening [m/s] adds per second, before saturation, to the
    stretch memory (ce_memory) or, `descending_only`, to the sarcomere shift
    (nonuniformity: only where the overlapping sarcomeres are on the descending limb,
    where stretch makes them unstable) [1/s]."""
    l_opt = q["optimal_fiber_length"]
    if descending_only and active_force_length(ce / l_opt - shift, q)[1] >= 0.0:
        return 0.0
    return gain * a * max(ce_velocity, 0.0) / l_opt


@jit
def occupied_capacity(titin, q, variant):
    """The share of the stretch memory's capacity (ce_memory_max) that bound titin's
    force `titin` [N] takes, in units of max_isometric_force (shared_capacity; else 0):
    the muscle's FE saturates with stretch amplitude while its PFE keeps growing (after
    a 9 mm stretch nearly all FE is passive), so the active enhancement must give way
    as titin bears more."""
    if not variant[3] & SHARED_CAPACITY:
        return 0.0
    return max(titin, 0.0) / q["max_isometric_force"]


@jit
def _memory_drive_and_recovery(a, ce, ce_velocity, shift, q):
    """The stretch memory's drive [1/s] and recovery rate [1/s] at CE length ce: active
    lengthening's drive and 1 / ce_memory_time_constant where the filaments overlap;
    beyond overlap no drive, and the memory lost (UNOVERLAPPED_MEMORY_TIME_CONSTANT)."""
    recovery = 1.0 / q["ce_memory_time_constant"]
    # Past the long corner of f_L and its rounding, where f_L is 0 (by length: its sum of
    # corners leaves rounding noise of 1e-16 there).
    if ce / q["optimal_fiber_length"] - shift >= q["active_fl_zero_long"] + q["active_fl_half_width"]:
        return 0.0, recovery + 1.0 / UNOVERLAPPED_MEMORY_TIME_CONSTANT
    return _lengthening_drive(q["ce_memory_gain"], a, ce, ce_velocity, shift, q, False), recovery


@jit
def hold_states_step(memory, shift, a, ce, ce_velocity, titin, dt, q, variant):
    """The stretch memory and sarcomere shift after dt, driven by the last step's CE
    velocity (and, shared_capacity, its titin force `titin` [N]): the memory relaxes
    with its time constant, the shift only as activation falls (relaxed sarcomeres even
    out)."""
    if variant[3] & MEMORY:
        drive, recovery = _memory_drive_and_recovery(a, ce, ce_velocity, shift, q)
        memory = saturating_memory_step(memory, drive, q["ce_memory_max"], recovery, dt,
                                        occupied_capacity(titin, q, variant))
    if variant[3] & NONUNIFORM:
        drive = _lengthening_drive(q["nonuniformity_gain"], a, ce, ce_velocity, shift, q, True)
        shift = saturating_memory_step(shift, drive, q["nonuniformity_max"],
                                       (1.0 - a) / q["nonuniformity_recovery_time_constant"], dt, 0.0)
    return memory, shift


@jit
def hold_states_rates(memory, shift, a, ce, ce_velocity, titin, q, variant):
    """d/dt of the stretch memory and the sarcomere shift (continuous form), titin's
    force `titin` [N] taking its share of the memory's capacity (shared_capacity)."""
    d_memory = d_shift = 0.0
    if variant[3] & MEMORY:
        drive, recovery = _memory_drive_and_recovery(a, ce, ce_velocity, shift, q)
        occupied = occupied_capacity(titin, q, variant)
        d_memory = drive * (1.0 - (memory + occupied) / q["ce_memory_max"]) - recovery * memory
        if memory <= 0.0 and d_memory < 0.0:
            d_memory = 0.0  # the memory's floor (saturating_memory_step)
    if variant[3] & NONUNIFORM:
        drive = _lengthening_drive(q["nonuniformity_gain"], a, ce, ce_velocity, shift, q, True)
        d_shift = drive * (1.0 - shift / q["nonuniformity_max"]) - \
            (1.0 - a) * shift / q["nonuniformity_recovery_time_constant"]
    return d_memory, d_shift


@jit
def passive_elastic(length, q):
    """F_pe [N], the parallel element's elastic (unrelaxed) force, at musculotendon
    length `length` [m] (its fiber length is L - l_ss)."""
    strain = (length - q["series_slack_length"]) / q["optimal_fiber_length"] - 1.0
    return q["max_isometric_force"] * passive_force_length(strain, q)[0]


@jit
def series_spring(span, q, variant):
    """Force [N] of the series element over `span` [m] (pin to muscle end, its slack
    length included), and d/d(span): K_ss times its extension, which the linear spring
    of the WFM papers keeps in compression too (a negative force: the muscle pushes,
    after its end moved in faster than the CE could follow). As a tendon
    (SLACK_TENDON) it is slack there: 0; a stiffening tendon (STIFFENING) stiffens with
    its force up to K_ss (curves.stiffening_tendon)."""
    extension = span - q["series_slack_length"]
    if variant[3] & STIFFENING:
        return stiffening_tendon(extension, q["series_slack_stiffness"], q["series_stiffness_per_force"],
                                 q["series_toe_extension"], q["series_stiffness"])
    if extension < 0.0 and variant[3] & SLACK_TENDON:
        return 0.0, 0.0
    return q["series_stiffness"] * extension, q["series_stiffness"]


@jit
def _kelvin_voigt_coefficients(viscous_old, dt, q):
    """Backward Euler of k y + k tau dy/dt = F: F = c y - h, with c = k (1 + tau / dt)
    [N/m] and h = k tau / dt y_old [N]."""
    k = q["series_viscous_stiffness"]
    c = k * (1.0 + q["series_viscous_time_constant"] / dt)
    return c, (c - k) * viscous_old


@jit
def _viscous_residual(y, args):
    """The Kelvin-Voigt element's backward-Euler force at its extension y [m] minus the
    tendon's over the rest of the series span `span` [m]: increasing in y."""
    span, stiffness_dt, history, q, variant = args
    f, df = series_spring(span - y, q, variant)
    return stiffness_dt * y - history - f, stiffness_dt + df


@jit
def _solve_viscous(args, guess, step, xtol):
    """The root of _viscous_residual (solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _viscous_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def series_path_step(span, viscous_old, dt, q, variant):
    """Force [N] of the series path over `span` [m] (pin to muscle end) after a step
    dt, d/d(span), and the Kelvin-Voigt element's extension y [m]: the tendon (series_spring)
    over span - y and the element, k y + b dy/dt, bear the same force, dy/dt by backward
    Euler from viscous_old. Without the element (KELVIN_VOIGT unset) the tendon alone, y = 0."""
    if not variant[3] & KELVIN_VOIGT:
        f, df = series_spring(span, q, variant)
        return f, df, 0.0
    stiffness_dt, history = _kelvin_voigt_coefficients(viscous_old, dt, q)
    y = max(_solve_viscous((span, stiffness_dt, history, q, variant), viscous_old,
                           1e-3 * q["optimal_fiber_length"], STEP_XTOL * q["optimal_fiber_length"]), 0.0)
    f, df = series_spring(span - y, q, variant)
    # Both carry f: dy/d(span) = df / (df + stiffness_dt), so the path's stiffness is the
    # two in series, df stiffness_dt / (df + stiffness_dt).
    return f, df * stiffness_dt / (df + stiffness_dt), y


@jit
def tendon_continued(extension, q):
    """The stiffening tendon's force [N] at `extension` [m] and d(force)/d(extension);
    below slack continued with the slack stiffness (a negative force), so that the
    step's solve in the extension is smooth there (a root below slack tells it the
    tendon is slack)."""
    if extension <= 0.0:
        return q["series_slack_stiffness"] * extension, q["series_slack_stiffness"]
    return stiffening_tendon(extension, q["series_slack_stiffness"], q["series_stiffness_per_force"],
                             q["series_toe_extension"], q["series_stiffness"])


@jit
def viscous_rate(force, viscous, q, variant):
    """dy/dt of the Kelvin-Voigt element (continuous form) bearing the series path's
    force `force` [N]: (F - k y) / b."""
    if not variant[3] & KELVIN_VOIGT:
        return 0.0
    k = q["series_viscous_stiffness"]
    return (force - k * viscous) / (k * q["series_viscous_time_constant"])


@jit
def damper_per_step(tendon_old, dt, q, variant):
    """The damper across the stiffening tendon over a step dt, as a stiffness [N/m]:
    tau_d k_t(e_old) / dt, its coefficient taken at the step's start so that the step's
    equation stays increasing in the extension for any jump of length (0 without the
    damper)."""
    if not variant[3] & DAMPED:
        return 0.0
    return q["series_damping_time_constant"] * tendon_continued(tendon_old, q)[1] / dt


@jit
def damped_tendon(extension, tendon_old, damper_dt, q):
    """The stiffening tendon's force with its damper's [N] at `extension` [m] after a
    step from `tendon_old` (backward Euler, damper_dt from damper_per_step), and
    d/d(extension)."""
    force, k_t = tendon_continued(extension, q)
    return force + damper_dt * (extension - tendon_old), k_t + damper_dt


@jit
def passive_force(length, relaxation, q):
    """The parallel element's force [N] at musculotendon length `length` [m] with
    relaxation state `relaxation` [N]: F_pe - g w, never below 0 (a relaxed tissue
    shortened quickly goes slack; it does not push)."""
    return max(passive_elastic(length, q) - q["passive_relaxation_fraction"] * relaxation, 0.0)


@jit
def relaxation_step(relaxation_old, elastic, decay, q):
    """The relaxation state w [N] after a step: the exact exponential step of dw/dt =
    (F_pe - w) / tau_r towards the elastic force `elastic` [N] at the new length, then
    at most F_pe / g, where the relaxed force F_pe - g w reaches 0. Beyond that the
    tissue is slack: linear viscoelasticity would make its force negative after a quick
    shortening from a long stretch (-1.6e7 N after 1 s at twice the reference length),
    and a slack tissue keeps no memory of the load it shed, so the state is cut back."""
    relaxation = elastic + (relaxation_old - elastic) * decay
    g = q["passive_relaxation_fraction"]
    if relaxation * g > elastic:
        return elastic / g
    return relaxation


@jit
def force_velocity(v_norm, q, ce_law):
    """f_V at normalised CE velocity and its derivative; (1, 0) under the damper law."""
    if ce_law == DAMPER:
        return 1.0, 0.0
    return saturating_force_velocity(v_norm, q["fv_curvature"], q["fv_eccentric_slope"], q["fv_eccentric_max"])


@jit
def _active_and_slope(ce, ce_old, fl_old, dfl_old, a_f, inv_v_dt, memory, q, ce_law):
    """a F f_L (f_V + m) at CE length ce in the step, and its derivative in ce; inv_v_dt
    is 1 / (dt v_max l_opt), m the stretch memory (0 but with ce_memory)."""
    l_opt = q["optimal_fiber_length"]
    fl, dfl = rising_part_implicit(fl_old, dfl_old, (ce - ce_old) / l_opt)
    if ce_law == DAMPER:
        return a_f * fl * (1.0 + memory), a_f * dfl / l_opt * (1.0 + memory)
    fv, dfv = force_velocity((ce - ce_old) * inv_v_dt, q, ce_law)
    return a_f * fl * (fv + memory), a_f * (dfl / l_opt * (fv + memory) + fl * dfv * inv_v_dt)


# ---- the implicit step ---------------------------------------------------------------
@jit
def _extension_residual(extension, args):
    """The CE's force balance (parallel, with the Kelvin-Voigt element) with the tendon's
    extension e as the unknown: the tendon's force F follows (tendon_continued, an
    exponential where the inverse would be a logarithm, with its damper's force when it
    has one, damped_tendon), the element's extension from F (backward Euler, linear in
    F), and with them the CE length; increasing in e."""
    bound, rest, fl_old, dfl_old, ce_old, c_dt, a, a_f, inv_v_dt, memory, length, viscous_old, tendon_old, \
        damper_dt, dt, q, variant = args
    c, h = _kelvin_voigt_coefficients(viscous_old, dt, q)
    force, k_t = damped_tendon(extension, tendon_old, damper_dt, q)
    x = length - q["series_slack_length"] - extension - (force + h) / c
    rho = q["titin_radius_ratio"]
    f, df = bound_titin_force(bound, rho * (x - rest), a, q, variant)
    active, d_active = _active_and_slope(x, ce_old, fl_old, dfl_old, a_f, inv_v_dt, memory, q, variant[2])
    # dx/de = -(1 + k_t / c): the balance's slope in x times that, with the tendon's own
    # k_t (and its damper's, when it has one).
    return force - (c_dt * (x - ce_old) + active + f), k_t + (c_dt + d_active + rho * df) * (1.0 + k_t / c)


@jit
def _solve_extension(args, guess, step, xtol):
    """The root of _extension_residual (solver.newton_iteration), continued below slack
    (tendon_continued): a root below 0 says the tendon is slack."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _extension_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def _viscous_series_step(args, guess_ce, l_opt, q):
    """CE length, the Kelvin-Voigt element's extension, the tendon's extension and its
    damper's force after the step (parallel, with the element). The step solves in the
    tendon's extension (one scalar equation, no solve inside it: the tendon's force is
    explicit in its extension, the element's extension linear in that force). A root
    below slack, or one where the damper would make the path push, means the path is
    slack: its force is 0 (the muscle never pushes; a slack tendon's damper bears
    nothing) and the CE balances alone (the CE-length residual, whose inner solve of the
    element is then linear). Both solve the same backward-Euler equations."""
    length, viscous_old, tendon_old, damper_dt, dt, variant = args[10], args[11], args[12], args[13], args[14], \
        args[16]
    c, h = _kelvin_voigt_coefficients(viscous_old, dt, q)
    # The extension that puts the CE at guess_ce: e + (F(e) + h) / c = span, one Newton
    # step from the element's old extension (it moves within the step: its damper bears
    # the tendon's force less its spring's, 8 N in bench_step's 2 Hz oscillation).
    span = length - q["series_slack_length"] - guess_ce
    held = span - viscous_old
    force, k_t = damped_tendon(held, tendon_old, damper_dt, q)
    guess = held - (force + h - c * viscous_old) / (c + k_t)
    # Converged in e to what moves the CE length by at most STEP_XTOL l_opt: |dx/de| is at
    # most 1 + (K_lin + d) / c, the tendon's stiffness at most its linear one.
    xtol = STEP_XTOL * l_opt / (1.0 + (q["series_stiffness"] + damper_dt) / c)
    extension = _solve_extension(args, guess, 1e-3 * l_opt, xtol)
    force = damped_tendon(extension, tendon_old, damper_dt, q)[0]
    if extension <= 0.0 or force <= 0.0:
        ce = _solve_parallel(args, guess_ce, 1e-3 * l_opt, STEP_XTOL * l_opt)
        viscous = series_path_step(length - ce, viscous_old, dt, q, variant)[2]
        return ce, viscous, length - q["series_slack_length"] - ce - viscous, 0.0
    viscous = (force + h) / c
    return length - q["series_slack_length"] - extension - viscous, viscous, extension, \
        damper_dt * (extension - tendon_old)


@jit
def _parallel_residual(x, args):
    """Force balance on the CE at CE length x (parallel)."""
    bound, rest, fl_old, dfl_old, ce_old, c_dt, a, a_f, inv_v_dt, memory, length, viscous_old, _tendon_old, \
        _damper_dt, dt, q, variant = args
    rho = q["titin_radius_ratio"]
    f, df = bound_titin_force(bound, rho * (x - rest), a, q, variant)
    active, d_active = _active_and_slope(x, ce_old, fl_old, dfl_old, a_f, inv_v_dt, memory, q, variant[2])
    series, d_series, _viscous = series_path_step(length - x, viscous_old, dt, q, variant)
    return c_dt * (x - ce_old) + active + f - series, c_dt + d_active + rho * df + d_series


@jit
def _literal_residual(u, args):
    """Torque balance on the pulley at titin length u (literal): the pin's force balance
    gives X_p, the kinematics X_ce."""
    bound, rest, fl_old, dfl_old, ce_old, c_dt, a, a_f, inv_v_dt, memory, length, _viscous, _tendon_old, \
        _damper_dt, _dt, q, variant = args
    rho, k_ss = q["titin_radius_ratio"], q["series_stiffness"]
    f, df = titin_force(bound, u - rest, q, variant[0])
    x_p = length - q["series_slack_length"] - (1.0 + rho) * f / k_ss
    ce = ((1.0 + rho) * x_p - u) / rho
    d_ce = -(1.0 + (1.0 + rho) ** 2 * df / k_ss) / rho  # d(ce)/du < 0
    active, d_active = _active_and_slope(ce, ce_old, fl_old, dfl_old, a_f, inv_v_dt, memory, q, variant[2])
    g = rho * f - active - c_dt * (ce - ce_old)
    return g, rho * df - (d_active + c_dt) * d_ce


@jit
def _solve_parallel(args, guess, step, xtol):
    """The root of _parallel_residual (solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _parallel_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def _solve_literal(args, guess, step, xtol):
    """The root of _literal_residual (solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _literal_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def literal_guess(bound, rest, u_old, ce, length, q, spring_law):
    """Titin length u [m] (literal) at CE length ce and musculotendon length L: one
    Newton step from the last titin length u_old on the pin's force balance,
    K_ss (L - X_p - l_ss) = (1 + rho) F(u) with X_p = (u + rho X_ce) / (1 + rho), F the
    step's titin force b F_ts(u - rest). Its slope comes with the same exponential as
    its value, so the guess costs no more than one at constant titin force (what it
    reduces to where titin is slack)."""
    rho, k_ss = q["titin_radius_ratio"], q["series_stiffness"]
    f_old, df_old = titin_force(bound, u_old - rest, q, spring_law)
    imbalance = k_ss * (length - q["series_slack_length"] - (u_old + rho * ce) / (1.0 + rho)) - (1.0 + rho) * f_old
    return u_old + imbalance / ((1.0 + rho) * df_old + k_ss / (1.0 + rho))


@jit
def step_one(s, activation, length, dt, q, decay, variant):
    """One muscle's state after dt [s] of `activation` [1] at musculotendon length
    `length` [m], from state s (STATES); decay holds exp(-dt / tau) of DECAYS."""
    length = clip_length(length, q)
    a_old, ce_old, rest_old, stretch_old, bound_old, relaxation_old, velocity_old, memory_old, shift_old, slow_old, \
        viscous_old, tendon_old, _damper_old = s
    l_opt = q["optimal_fiber_length"]
    a = first_order_step(a_old, clip(activation, 0.0, 1.0), decay["activation_time_constant"],
                         decay["deactivation_time_constant"])
    titin_old = bound_titin_force(bound_old, stretch_old, a_old, q, variant)[0] if variant[3] & SHARED_CAPACITY else 0.0
    memory, shift = hold_states_step(memory_old, shift_old, a, ce_old, velocity_old, titin_old, dt, q, variant)
    # f_L (of the still-overlapping sarcomeres, `shift` shorter than the CE's mean): rising
    # part of its slope implicit, falling part lagged (keeps the residual monotone).
    fl_old, dfl_old = active_force_length(ce_old / l_opt - shift, q)
    a_f = a * q["f_ce_max"]
    c_dt = q["ce_damping"] / dt
    bound, slow = titin_binding_step(bound_old, slow_old, binding_target(a), q, decay, variant)
    uptake = newly_bound_share(bound_old, bound)
    elastic = passive_elastic(length, q)
    relaxation = relaxation_step(relaxation_old, elastic, decay["passive_relaxation_time_constant"], q)
    inv_v_dt = 1.0 / (dt * q["max_contraction_velocity"] * l_opt)
    if variant[1] == LITERAL:
        rest = rest_old + stretch_old * uptake
        args = (bound, rest, fl_old, dfl_old, ce_old, c_dt, a, a_f, inv_v_dt, memory, length, 0.0, 0.0, 0.0, dt, q,
                variant)
        # First guess: the CE keeps its velocity, and the pin's balance at the new length
        # with titin's force linearised about its last length gives the titin length.
        guess = literal_guess(bound, rest, rest_old + stretch_old, ce_old + velocity_old * dt, length, q, variant[0])
        u = _solve_literal(args, guess, 1e-3 * l_opt, STEP_XTOL * l_opt)
        rho = q["titin_radius_ratio"]
        f = titin_force(bound, u - rest, q, variant[0])[0]
        ce = ((1.0 + rho) * (length - q["series_slack_length"] - (1.0 + rho) * f / q["series_stiffness"]) - u) / rho
        stretch = u - rest
        viscous = tendon = damper = 0.0
    else:
        rest = rest_old + (ce_old - rest_old) * uptake
        # The damper acts across a taut tendon: one slack before the step starts from slack.
        tendon_old = max(tendon_old, 0.0)
        args = (bound, rest, fl_old, dfl_old, ce_old, c_dt, a, a_f, inv_v_dt, memory, length, viscous_old, tendon_old,
                damper_per_step(tendon_old, dt, q, variant), dt, q, variant)
        # The CE keeps its last velocity to first order: the guess that saves Newton the
        # walk along f_V's steep lengthening branch (half the residual evaluations).
        if variant[3] & KELVIN_VOIGT:
            ce, viscous, tendon, damper = _viscous_series_step(args, ce_old + velocity_old * dt, l_opt, q)
            ce = max(ce, shortest_ce(q))
        else:
            ce, viscous, tendon, damper = max(_solve_parallel(args, ce_old + velocity_old * dt, 1e-3 * l_opt,
                                                              STEP_XTOL * l_opt), shortest_ce(q)), 0.0, 0.0, 0.0
        stretch = q["titin_radius_ratio"] * (ce - rest)
        if variant[3] & SLIP and stretch > q["titin_slip_stretch"]:
            # The attachment slips along actin: the bound titin keeps the slip stretch.
            stretch = q["titin_slip_stretch"]
            rest = ce - stretch / q["titin_radius_ratio"]
        if variant[3] & WINDING and stretch < 0.0:
            # The CE shortened past titin's rest: the rotating thin filament winds the
            # slack up (titin's force is 0 at and below its rest, so the solve is the same).
            stretch, rest = 0.0, ce
    return a, ce, rest, stretch, bound, relaxation, (ce - ce_old) / dt, memory, shift, slow, viscous, tendon, damper


# ---- forces ----------------------------------------------------------------------------
@jit
def _series_and_titin(s, length, q, variant):
    """Series (pin) force and titin force [N] in state s: the series element over the
    span the CE and the Kelvin-Voigt element leave (its extension 0 without it), with the
    tendon's damper's force, never below 0 (the path is slack, it does not push)."""
    a, ce, stretch, bound, viscous = s[0], s[1], s[3], s[4], s[10]
    titin = bound_titin_force(bound, stretch, a, q, variant)[0]
    if variant[1] == LITERAL:
        return (1.0 + q["titin_radius_ratio"]) * titin, titin
    series = series_spring(length - ce - viscous, q, variant)[0]
    if variant[3] & DAMPED:
        return max(series + s[12], 0.0), titin
    return series, titin


@jit
def outputs_one(s, length, q, variant):
    """OUTPUTS [N] of one muscle in state s at musculotendon length `length` [m]."""
    length = clip_length(length, q)
    a, ce, memory, shift = s[0], s[1], s[7], s[8]
    active = a * q["f_ce_max"] * active_force_length(ce / q["optimal_fiber_length"] - shift, q)[0] * (1.0 + memory)
    passive = passive_force(length, s[5], q)
    series, titin = _series_and_titin(s, length, q, variant)
    ce_force = q["titin_radius_ratio"] * titin if variant[1] == LITERAL else series - titin
    return series + passive, titin, titin, 0.0, ce_force, active, ce_force - active, passive, series


@jit
def total_force_one(s, length, q, variant):
    """outputs_one's total force alone."""
    length = clip_length(length, q)
    series = _series_and_titin(s, length, q, variant)[0]
    return series + passive_force(length, s[5], q)


@jit
def rest_one(a, length, q, variant):
    """A cheap state near equilibrium at activation a and length L: titin unstretched,
    bound as activation asks; its rest coordinate is a titin length in `literal`
    (X_ts = X_ce when theta = 0) and a CE length in `parallel`."""
    length = clip_length(length, q)
    ce = max(length - q["series_slack_length"], shortest_ce(q))
    slow = binding_target(a) if variant[3] & SLOW_POOL else 0.0
    return a, ce, ce, 0.0, binding_target(a), passive_elastic(length, q), 0.0, 0.0, 0.0, slow, 0.0, 0.0, 0.0


@jit
def shortest_ce(q):
    """The shortest CE length [m]: where active force reaches zero on the short side, as
    short as sarcomeres go (thick filaments against the Z-discs). A musculotendon
    shorter than its tendon's slack length would otherwise put the CE at a negative
    length (and titin's rest coordinate with it, whose stretch back to a real length
    then held the force up for minutes)."""
    return q["active_fl_zero_short"] * q["optimal_fiber_length"]


# ---- the continuous model, for the reference integration (wfm_core.reference) --------
@jit
def _pin_residual(u, args):
    """K_ss (L - X_p - l_ss) = (1 + rho) F_ts at titin length u, X_p = (u + rho X_ce) / (1 + rho)."""
    ce, rest, bound, length, q, spring_law = args
    rho, k_ss = q["titin_radius_ratio"], q["series_stiffness"]
    f, df = titin_force(bound, u - rest, q, spring_law)
    return (1.0 + rho) * f - k_ss * (length - q["series_slack_length"] - (u + rho * ce) / (1.0 + rho)), \
        (1.0 + rho) * df + k_ss / (1.0 + rho)


@jit
def _solve_pin(args, guess, step, xtol):
    """The root of _pin_residual (solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _pin_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def _ce_residual(v, args):
    """a F f_L f_V(v) + C v - F_path at CE velocity v [m/s], C the damping the CE's
    velocity meets (C_pd, and the series damper's share)."""
    active, path_force, v_scale, damping, q, ce_law = args
    fv, dfv = force_velocity(v / v_scale, q, ce_law)
    return active * fv + damping * v - path_force, active * dfv / v_scale + damping


@jit
def _solve_ce(args, guess, step, xtol):
    """The root of _ce_residual (solver.newton_iteration)."""
    x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = _ce_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


@jit
def _ce_velocity(path_force, damping, ce, a, memory, shift, q, ce_law):
    """CE velocity [m/s] at which a F f_L (f_V(v) + m) + C v equals `path_force` [N], the
    force the CE path carries at v = 0, C = C_pd plus `damping` [N s/m], the series
    path's loss of force per CE velocity; closed form under the damper law."""
    active = a * q["f_ce_max"] * active_force_length(ce / q["optimal_fiber_length"] - shift, q)[0]
    damping += q["ce_damping"]
    if ce_law == DAMPER:
        return (path_force - active * (1.0 + memory)) / damping
    v_scale = q["max_contraction_velocity"] * q["optimal_fiber_length"]
    return _solve_ce((active, path_force - active * memory, v_scale, damping, q, ce_law), 0.0, 1e-3 * v_scale,
                     REFERENCE_XTOL * v_scale)


@jit
def _damped_path(tendon, viscous, length_rate, q):
    """The series path's force [N] at CE velocity 0 and its loss per CE velocity [N s/m]
    (continuous form, with the damper across the tendon): the tendon and its damper,
    F = F_t + c_d de/dt, c_d = tau_d k_t, and the Kelvin-Voigt element, F = k y + b dy/dt,
    bear the same force while de/dt = dL/dt - v - dy/dt, so F = (F_t + c_d (dL/dt + k y / b
    - v)) / (1 + c_d / b): the damper turns the length's rate into force."""
    force, k_t = tendon_continued(tendon, q)
    c_d = q["series_damping_time_constant"] * k_t
    b = q["series_viscous_stiffness"] * q["series_viscous_time_constant"]
    share = 1.0 / (1.0 + c_d / b)
    return share * (force + c_d * (length_rate + q["series_viscous_stiffness"] * viscous / b)), share * c_d


@jit
def consistent_one(s, activation, length, length_rate, q, variant):
    """State s with its ALGEBRAIC rows (titin stretch, CE velocity, the tendon's
    extension and its damper's force) recomputed, at musculotendon length `length` [m]
    lengthening at `length_rate` [m/s] (which only the tendon's damper reads)."""
    length = clip_length(length, q)
    a, ce, rest, bound, memory, shift, viscous = s[0], s[1], s[2], s[4], s[7], s[8], s[10]
    tendon = damper = 0.0
    if variant[1] == LITERAL:
        guess = (1.0 + q["titin_radius_ratio"]) * (length - q["series_slack_length"]) - q["titin_radius_ratio"] * ce
        l_opt = q["optimal_fiber_length"]
        u = _solve_pin((ce, rest, bound, length, q, variant[0]), guess, 1e-3 * l_opt, REFERENCE_XTOL * l_opt)
        stretch = u - rest
        return a, ce, rest, stretch, bound, s[5], _ce_velocity(
            q["titin_radius_ratio"] * titin_force(bound, stretch, q, variant[0])[0], 0.0, ce, a, memory, shift, q,
            variant[2]), memory, shift, s[9], viscous, tendon, damper
    stretch = q["titin_radius_ratio"] * (ce - rest)
    titin = bound_titin_force(bound, stretch, a, q, variant)[0]
    if variant[3] & KELVIN_VOIGT:
        tendon = length - q["series_slack_length"] - ce - viscous
    if variant[3] & DAMPED and tendon > 0.0:
        path, loss = _damped_path(tendon, viscous, length_rate, q)
        velocity = _ce_velocity(path - titin, loss, ce, a, memory, shift, q, variant[2])
        force = path - loss * velocity
        if force < 0.0:  # the damper would make the path push: it is slack, as in the step
            force, velocity = 0.0, _ce_velocity(-titin, 0.0, ce, a, memory, shift, q, variant[2])
        damper = force - tendon_continued(tendon, q)[0]
    else:
        velocity = _ce_velocity(series_spring(length - ce - viscous, q, variant)[0] - titin, 0.0, ce, a, memory,
                                shift, q, variant[2])
    return a, ce, rest, stretch, bound, s[5], velocity, memory, shift, s[9], viscous, tendon, damper


@jit
def rates_one(s, activation, length, length_rate, q, variant):
    """d(state)/dt of the continuous model (0 for the ALGEBRAIC rows)."""
    a, ce, rest, stretch, bound, relaxation, velocity, memory, shift, slow, viscous, tendon, damper = \
        consistent_one(s, activation, length, length_rate, q, variant)
    length = clip_length(length, q)
    d_bound, d_slow = titin_binding_rates(bound, slow, binding_target(a), q, variant)
    rate = max(d_bound, 0.0) / bound if bound > UNBOUND_FRACTION else 1.0 / UNBOUND_FOLLOW_TIME_CONSTANT
    d_rest = rate * (stretch if variant[1] == LITERAL else ce - rest)
    if variant[3] & SLIP and stretch >= q["titin_slip_stretch"] and velocity > 0.0:
        d_rest += velocity  # slipping: the attachment moves with the filament
    if variant[3] & WINDING:
        d_rest += min(ce - rest, 0.0) / WINDING_FOLLOW_TIME_CONSTANT  # winding (the step: at once)
    d_relaxation = (passive_elastic(length, q) - relaxation) / q["passive_relaxation_time_constant"]
    titin = bound_titin_force(bound, stretch, a, q, variant)[0] if variant[3] & SHARED_CAPACITY else 0.0
    d_memory, d_shift = hold_states_rates(memory, shift, a, ce, velocity, titin, q, variant)
    return activation_rate(a, activation, q), velocity, d_rest, 0.0, d_bound, d_relaxation, 0.0, d_memory, d_shift, \
        d_slow, viscous_rate(series_spring(length - ce - viscous, q, variant)[0] + damper, viscous, q, variant), \
        0.0, 0.0


# ---- over muscles: records repeat every m muscles (declare.next_record) -------------
@jit
def _column(state, i):
    """Muscle i's state as a tuple (faster to pass than a column view)."""
    return state[0, i], state[1, i], state[2, i], state[3, i], state[4, i], state[5, i], state[6, i], state[7, i], \
        state[8, i], state[9, i], state[10, i], state[11, i], state[12, i]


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
