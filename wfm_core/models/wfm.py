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
bind the thin filament). A bound fraction b follows activation (target 1 above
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
         (tests/test_wfm_topology.py demonstrates it).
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
                (curves.SaturatingForceVelocity), with C_pd still in parallel.

F_pe is a passive parallel element on the fibre length L - l_ss (the paper has none;
passive muscle bears force, so every model here has one). Passive muscle relaxes under a
held stretch (Herzog & Leonard 2002's passive trials lose 12-14 % of their force within
5 s, scripts/validation_tables.py), so F_pe is quasi-linear viscoelastic with one relaxation term: force
F_pe(L) - g w, dw/dt = (F_pe(L) - w) / tau_r, g = passive_relaxation_fraction (0 makes
it elastic), tau_r = passive_relaxation_time_constant; at constant length it relaxes to
(1 - g) F_pe(L). F_ce,max is chosen so that
the peak active isometric force of the muscle equals max_isometric_force:
F_max rho / (1 + rho) in `literal`, F_max in `parallel`.

Implicit step: backward Euler with the falling part of f_L's slope lagged one step
(`rising_part_implicit`), which turns each step into one strictly increasing scalar
equation per muscle (in titin length for `literal`, in CE
length for `parallel`), solved by `solve_increasing`: f_V rises with velocity, so
f_L f_V still rises with the unknown. Binding, release, the rest coordinate and the
passive relaxation take exact exponential or explicit steps before the solve.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from wfm_core.curves import ExponentialTitinSpring, LinearTitinSpring, SaturatingForceVelocity, rising_part_implicit
from wfm_core.models.base import MuscleModel
from wfm_core.models.common import MUSCLE_PARAMETERS, active_force_length_from, passive_force_length_from
from wfm_core.solvers import STEP_XTOL, solve_increasing

TOPOLOGIES = ("literal", "parallel")
CE_LAWS = ("damper", "force_velocity")
DEFAULT_CE_LAW = "damper"  # a set without options.wfm_ce_law (LeMoyne's CE)
FORCE_VELOCITY_PARAMETERS = ("max_contraction_velocity", "fv_curvature", "fv_eccentric_slope", "fv_eccentric_max")

# Titin's N2A region binds actin whenever activation exceeds this fraction; below it
# the bound fraction's target falls smoothly to 0 at zero activation.
TITIN_BINDING_ACTIVATION = 0.1
# Below this bound fraction titin counts as unbound: its rest coordinate follows the
# filament (its force, b F_ts, is below 1e-12 of F_ts anyway).
UNBOUND_FRACTION = 1e-12
# In the continuous form (`derivatives`), unbound titin's rest coordinate follows the
# filament within this time [s]: the step does it at once.
UNBOUND_FOLLOW_TIME_CONSTANT = 1e-3
# Ca2+-triggered binding is fast against force development (s). It must be: in the
# literal topology nothing but titin resists the CE, which would shorten freely
# while titin is still unbound.
TITIN_BINDING_TIME_CONSTANT = 0.01

_COMMON = MUSCLE_PARAMETERS + (
    "series_stiffness", "series_slack_length", "ce_damping",
    "titin_radius_ratio", "titin_release_time_constant",
    "passive_relaxation_fraction", "passive_relaxation_time_constant",
)


def titin_binding_target(a: np.ndarray) -> np.ndarray:
    """Bound fraction titin tends to: 0 at zero activation, 1 at and above
    TITIN_BINDING_ACTIVATION, C1 in between."""
    t = np.clip(a / TITIN_BINDING_ACTIVATION, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


def newly_bound_share(bound_old: np.ndarray, bound: np.ndarray) -> np.ndarray:
    """The share of the bound titin that bound during the step (it binds unstretched):
    1 when nothing is bound, so that the rest coordinate then follows the filament."""
    return np.where(bound > UNBOUND_FRACTION, np.maximum(bound - bound_old, 0.0) / np.maximum(bound, UNBOUND_FRACTION),
                    1.0)


class WindingFilamentModel(MuscleModel):
    """WFM base: the titin spring law is chosen by the subclass, the topology by option."""

    state_names: ClassVar[tuple[str, ...]] = ("activation", "ce_length", "titin_rest", "titin_stretch", "titin_bound",
                                              "passive_relaxation", "ce_velocity")
    output_names: ClassVar[tuple[str, ...]] = (
        "total_force", "titin_force", "titin_force_elastic", "titin_force_damping",
        "ce_force", "ce_force_active", "ce_force_damping", "passive_force", "series_force",
    )

    def __init__(self, params, overrides=None, topology: str | None = None):
        self.topology = topology if topology is not None else params.option("wfm_topology")
        if self.topology not in TOPOLOGIES:
            raise ValueError(
                f"{params.source_path}: options.wfm_topology: {self.topology!r} is not one of {TOPOLOGIES}"
            )
        self.ce_law = params.options.get("wfm_ce_law", DEFAULT_CE_LAW)
        if self.ce_law not in CE_LAWS:
            raise ValueError(f"{params.source_path}: options.wfm_ce_law: {self.ce_law!r} is not one of {CE_LAWS}")
        # This instance's parameters: the class's, plus the force-velocity curve's when the
        # CE has one.
        if self.ce_law == "force_velocity":
            self.required_parameters = type(self).required_parameters + FORCE_VELOCITY_PARAMETERS
        super().__init__(params, overrides)

    def _titin_spring(self):
        raise NotImplementedError

    def _spring_constants(self) -> tuple[int, np.ndarray | float, np.ndarray | float]:
        """The titin law as the kernel reads it: (kind, a, b); see kernels.wfm.titin_force."""
        raise NotImplementedError

    def _compiled_path(self):
        from wfm_core.kernels import CompiledPath, active_fl_coefficients, pack_parameters
        from wfm_core.kernels import wfm as kernel

        spring, spring_a, spring_b = self._spring_constants()
        # Under the damper law the kernel never reads the force-velocity rows; they are
        # filled with a valid curve so that the packed array has one layout.
        fv = {} if self.ce_law == "force_velocity" else {"max_contraction_velocity": 1.0, "fv_curvature": 1.0,
                                                         "fv_eccentric_slope": 1.0, "fv_eccentric_max": 2.0}
        values = self._kernel_values(
            f_ce_max=self.f_ce_max, titin_binding_activation=TITIN_BINDING_ACTIVATION,
            titin_binding_time_constant=TITIN_BINDING_TIME_CONSTANT, spring_a=spring_a, spring_b=spring_b, **fv)
        return CompiledPath(kernel, pack_parameters(kernel.PARAMETERS, values), active_fl_coefficients(self.fl),
                            len(self.output_names),
                            (spring, int(self.topology == "literal"), int(self.ce_law == "force_velocity")))

    def _build(self) -> None:
        p = self.p
        self.fl = active_force_length_from(p)
        self.fpe = passive_force_length_from(p)
        self.titin = self._titin_spring()
        rho = p["titin_radius_ratio"]
        self.rho = rho
        self.f_ce_max = p["max_isometric_force"] * (rho / (1.0 + rho) if self.topology == "literal" else 1.0)
        self.fv = None
        if self.ce_law == "force_velocity":
            self.fv = SaturatingForceVelocity(p["fv_curvature"], p["fv_eccentric_slope"], p["fv_eccentric_max"])
            self.v_scale = p["max_contraction_velocity"] * p["optimal_fiber_length"]  # m/s

    # -- helpers --------------------------------------------------------------------
    def passive_force(self, length: np.ndarray) -> np.ndarray:
        """F_pe(L) [N], the passive element's elastic (unrelaxed) force."""
        p = self.p
        strain = (length - p["series_slack_length"]) / p["optimal_fiber_length"] - 1.0
        return p["max_isometric_force"] * self.fpe.value_and_derivative(strain)[0]

    def _force_velocity(self, velocity: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """f_V at CE velocity [m/s] and d f_V / d velocity [s/m]; (1, 0) under the damper law."""
        if self.fv is None:
            return np.ones_like(velocity), np.zeros_like(velocity)
        f, df = self.fv.value_and_derivative(velocity / self.v_scale)
        return f, df / self.v_scale

    def _active(self, a: np.ndarray, ce_length: np.ndarray) -> np.ndarray:
        return a * self.f_ce_max * self.fl.value_and_derivative(ce_length / self.p["optimal_fiber_length"])[0]

    def rest_guess(self, activation, length):
        p = self.p
        ce = length - p["series_slack_length"]
        # Titin unstretched at rest. Its rest coordinate is a titin length in `literal`
        # (X_ts = X_ce when theta = 0) and a CE length in `parallel`.
        bound = titin_binding_target(activation)
        zeros = np.zeros_like(ce)
        return np.stack([activation, ce, ce, zeros, bound, self.passive_force(length), zeros]).astype(float)

    def _binding_step(self, bound_old, a, dt):
        """Exact step of db/dt = (target - b) / tau: binding's tau rising, release's falling."""
        p = self.p
        target = titin_binding_target(a)
        tau = np.where(target > bound_old, TITIN_BINDING_TIME_CONSTANT, p["titin_release_time_constant"])
        return target + (bound_old - target) * np.exp(-dt / tau)

    def _relaxation_step(self, relaxation_old, length, dt):
        """Exact step of dw/dt = (F_pe(L) - w) / tau_r at the new length."""
        elastic = self.passive_force(length)
        return elastic + (relaxation_old - elastic) * np.exp(-dt / self.p["passive_relaxation_time_constant"])

    # -- the implicit step ----------------------------------------------------------
    def reference_step(self, state, activation, length, dt):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a_old, ce_old, rest_old, stretch_old, bound_old, relaxation_old, velocity_old = state
        a = self.activation_step(a_old, activation, dt)
        # f_L: rising part of its slope implicit, falling part lagged (keeps g monotone).
        fl_old, dfl_old = self.fl.value_and_derivative(ce_old / p["optimal_fiber_length"])
        a_f = a * self.f_ce_max
        C, K, rho, l_ss = p["ce_damping"], p["series_stiffness"], self.rho, p["series_slack_length"]
        c_dt = C / dt
        bound = self._binding_step(bound_old, a, dt)
        uptake = newly_bound_share(bound_old, bound)
        relaxation = self._relaxation_step(relaxation_old, length, dt)
        l_opt = p["optimal_fiber_length"]

        def active_and_slope(ce):
            """a F f_L f_V at CE length ce, and its derivative in ce."""
            fl, dfl = rising_part_implicit(fl_old, dfl_old, (ce - ce_old) / l_opt)
            fv, dfv = self._force_velocity((ce - ce_old) / dt)
            return a_f * fl * fv, a_f * (dfl / l_opt * fv + fl * dfv / dt)

        if self.topology == "literal":
            rest = rest_old + stretch_old * uptake

            def residual(u):
                f, df = self._titin_force(bound, u - rest)
                x_p = length - l_ss - (1.0 + rho) * f / K
                ce = ((1.0 + rho) * x_p - u) / rho
                d_ce = -(1.0 + (1.0 + rho) ** 2 * df / K) / rho  # d(ce)/du < 0
                active, d_active = active_and_slope(ce)
                g = rho * f - active - c_dt * (ce - ce_old)
                dg = rho * df - (d_active + c_dt) * d_ce
                return g, dg

            # First guess: the CE keeps its velocity, and the pin's force balance at the new
            # length, with titin's force linearised about its last length, gives the titin
            # length (`_literal_guess`).
            u = solve_increasing(residual, self._literal_guess(bound, rest, rest_old + stretch_old,
                                                               ce_old + velocity_old * dt, length),
                                 1e-3 * l_opt, xtol=STEP_XTOL * l_opt)
            f = self._titin_force(bound, u - rest)[0]
            ce = ((1.0 + rho) * (length - l_ss - (1.0 + rho) * f / K) - u) / rho
            return np.stack([a, ce, rest, u - rest, bound, relaxation, (ce - ce_old) / dt])

        rest = rest_old + (ce_old - rest_old) * uptake

        def residual(x):
            f, df = self._titin_force(bound, rho * (x - rest))
            active, d_active = active_and_slope(x)
            g = c_dt * (x - ce_old) + active + f - K * (length - x - l_ss)
            return g, c_dt + d_active + rho * df + K

        # The CE keeps its last velocity to first order: the guess that saves Newton the
        # walk along f_V's steep lengthening branch (half the residual evaluations).
        x = solve_increasing(residual, ce_old + velocity_old * dt, 1e-3 * l_opt, xtol=STEP_XTOL * l_opt)
        return np.stack([a, x, rest, rho * (x - rest), bound, relaxation, (x - ce_old) / dt])

    # The CE velocity is the step's (X_ce - X_ce,old) / dt, and in the continuous form
    # dX_ce/dt itself; the step reads it only as its first guess.
    algebraic_states = ("titin_stretch", "ce_velocity")

    def _titin_force(self, bound, stretch):
        """Force [N] of the bound fraction of titin at `stretch` [m], and d/d(stretch)."""
        f, df = self.titin.value_and_derivative(stretch)
        return bound * f, bound * df

    def _literal_guess(self, bound, rest, u_old, ce, length):
        """Titin length u [m] (literal) at CE length ce and musculotendon length L: one
        Newton step from the last titin length u_old on the pin's force balance (K),
        K_ss (L - X_p - l_ss) = (1 + rho) F(u) with X_p = (u + rho X_ce) / (1 + rho), F the
        step's titin force b F_ts(u - rest). Its slope comes with the same exponential as
        its value, so the guess costs no more than one at constant titin force (what it
        reduces to where titin is slack)."""
        p, r1 = self.p, 1.0 + self.rho
        K, l_ss = p["series_stiffness"], p["series_slack_length"]
        f, df = self._titin_force(bound, u_old - rest)
        imbalance = K * (length - l_ss - (u_old + self.rho * ce) / r1) - r1 * f
        return u_old + imbalance / (r1 * df + K / r1)

    def _literal_titin_stretch(self, ce, rest, bound, length):
        """Titin stretch from the pin's force balance at given CE length (literal)."""
        p = self.p
        K, rho, l_ss = p["series_stiffness"], self.rho, p["series_slack_length"]

        def residual(u):  # K (L - X_p - l_ss) - (1 + rho) F_ts, X_p = (u + rho X_ce) / (1 + rho)
            f, df = self._titin_force(bound, u - rest)
            return (1.0 + rho) * f - K * (length - l_ss - (u + rho * ce) / (1.0 + rho)), \
                (1.0 + rho) * df + K / (1.0 + rho)

        guess = (1.0 + rho) * (length - l_ss) - rho * ce
        u = solve_increasing(residual, guess, 1e-3 * p["optimal_fiber_length"],
                             xtol=1e-13 * p["optimal_fiber_length"])
        return u - rest

    def consistent(self, state, activation, length):
        a, ce, rest, _, bound, relaxation, _ = state
        length = self.clip_length(np.asarray(length, dtype=float))
        if self.topology == "literal":
            stretch = self._literal_titin_stretch(ce, rest, bound, length)
            velocity = self._ce_velocity(self.rho * self._titin_force(bound, stretch)[0], ce, a)
        else:
            stretch = self.rho * (ce - rest)
            series = self.p["series_stiffness"] * (length - ce - self.p["series_slack_length"])
            velocity = self._ce_velocity(series - self._titin_force(bound, stretch)[0], ce, a)
        return np.stack([a, ce, rest, stretch, bound, relaxation, velocity])

    def _ce_velocity(self, path_force, ce, a):
        """CE velocity [m/s] at which a F f_L f_V(v) + C_pd v equals `path_force` [N]
        (the force the CE path carries); closed form under the damper law."""
        active = self._active(a, ce)
        C = self.p["ce_damping"]
        if self.fv is None:
            return (path_force - active) / C

        def residual(v):
            fv, dfv = self._force_velocity(v)
            return active * fv + C * v - path_force, active * dfv + C

        return solve_increasing(residual, np.zeros_like(ce), 1e-3 * self.v_scale, xtol=1e-13 * self.v_scale)

    def derivatives(self, state, activation, length):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a, ce, rest, stretch, bound, relaxation, dce = self.consistent(state, activation, length)
        da = self.activation_rate(a, activation)
        target = titin_binding_target(a)
        dbound = (target - bound) / np.where(target > bound, TITIN_BINDING_TIME_CONSTANT,
                                             p["titin_release_time_constant"])
        rate = np.where(bound > UNBOUND_FRACTION, np.maximum(dbound, 0.0) / np.maximum(bound, UNBOUND_FRACTION),
                        1.0 / UNBOUND_FOLLOW_TIME_CONSTANT)
        drest = rate * (stretch if self.topology == "literal" else ce - rest)
        drelax = (self.passive_force(length) - relaxation) / p["passive_relaxation_time_constant"]
        zeros = np.zeros_like(dce)
        return np.stack([da, dce, drest, zeros, dbound, drelax, zeros])

    def reference_outputs(self, state, length):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a, ce, _rest, stretch, bound, relaxation, _velocity = state
        active = self._active(a, ce)
        passive = self.passive_force(length) - p["passive_relaxation_fraction"] * relaxation
        titin = self._titin_force(bound, stretch)[0]
        if self.topology == "literal":
            ce_force = self.rho * titin
            series = (1.0 + self.rho) * titin
        else:
            series = p["series_stiffness"] * (length - ce - p["series_slack_length"])
            ce_force = series - titin
        zeros = np.zeros_like(titin)
        return {
            "total_force": series + passive,
            "titin_force": titin,
            "titin_force_elastic": titin,
            "titin_force_damping": zeros,
            "ce_force": ce_force,
            "ce_force_active": active,
            "ce_force_damping": ce_force - active,
            "passive_force": passive,
            "series_force": series,
        }


class ExponentialWFM(WindingFilamentModel):
    """WFM with titin F = c (exp(k x) - 1) (LeMoyne et al. 2014, eq. 1)."""

    kind = "wfm-exp"
    required_parameters = _COMMON + ("titin_exp_force_scale", "titin_exp_rate")

    def _titin_spring(self):
        return ExponentialTitinSpring(self.p["titin_exp_force_scale"], self.p["titin_exp_rate"])

    def _spring_constants(self):
        from wfm_core.kernels.wfm import EXPONENTIAL

        return EXPONENTIAL, self.p["titin_exp_force_scale"], self.p["titin_exp_rate"]


class LinearWFM(WindingFilamentModel):
    """WFM with titin F = K_ts x (Petak et al. 2013)."""

    kind = "wfm-linear"
    required_parameters = _COMMON + ("titin_linear_stiffness",)

    def _titin_spring(self):
        return LinearTitinSpring(self.p["titin_linear_stiffness"])

    def _spring_constants(self):
        from wfm_core.kernels.wfm import LINEAR

        return LINEAR, self.p["titin_linear_stiffness"], 0.0
