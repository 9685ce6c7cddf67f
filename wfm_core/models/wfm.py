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
carries no force: its rest length X_b follows the titin length within
TITIN_TRACKING_TIME_CONSTANT, slowed by the bound fraction (dX_b/dt = (1 - b)(X_ts -
X_b) / tau_track), so bound titin keeps the rest length it had at activation.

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

F_pe is a passive parallel element on the fibre length L - l_ss (the paper has none;
passive muscle bears force, so every model here has one). F_ce,max is chosen so that
the peak active isometric force of the muscle equals max_isometric_force:
F_max rho / (1 + rho) in `literal`, F_max in `parallel`.

Implicit step: backward Euler with the falling part of f_L's slope lagged one step
(`rising_part_implicit`), which turns each step into one strictly increasing scalar
equation per muscle (in titin length for `literal`, in CE
length for `parallel`), solved by `solve_increasing`.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from wfm_core.curves import ExponentialTitinSpring, LinearTitinSpring, rising_part_implicit
from wfm_core.models.base import MuscleModel
from wfm_core.models.common import MUSCLE_PARAMETERS, active_force_length_from, passive_force_length_from
from wfm_core.solvers import solve_increasing

TOPOLOGIES = ("literal", "parallel")

# Titin's N2A region binds actin whenever activation exceeds this fraction; below it
# the bound fraction's target falls smoothly to 0 at zero activation.
TITIN_BINDING_ACTIVATION = 0.1
# Unbound titin's rest length follows the filament within this time (s): short against
# any stretch, so unbound titin stays unloaded; an exact exponential keeps it stable.
TITIN_TRACKING_TIME_CONSTANT = 0.01
# Ca2+-triggered binding is fast against force development (s). It must be: in the
# literal topology nothing but titin resists the CE, which would shorten freely
# while titin is still unbound.
TITIN_BINDING_TIME_CONSTANT = 0.01

_COMMON = MUSCLE_PARAMETERS + (
    "series_stiffness", "series_slack_length", "ce_damping",
    "titin_radius_ratio", "titin_release_time_constant",
)


def titin_binding_target(a: np.ndarray) -> np.ndarray:
    """Bound fraction titin tends to: 0 at zero activation, 1 at and above
    TITIN_BINDING_ACTIVATION, C1 in between."""
    t = np.clip(a / TITIN_BINDING_ACTIVATION, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


class WindingFilamentModel(MuscleModel):
    """WFM base: the titin spring law is chosen by the subclass, the topology by option."""

    state_names: ClassVar[tuple[str, ...]] = ("activation", "ce_length", "titin_rest", "titin_stretch", "titin_bound")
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
        values = self._kernel_values(
            f_ce_max=self.f_ce_max, titin_binding_activation=TITIN_BINDING_ACTIVATION,
            titin_binding_time_constant=TITIN_BINDING_TIME_CONSTANT,
            titin_tracking_time_constant=TITIN_TRACKING_TIME_CONSTANT, spring_a=spring_a, spring_b=spring_b)
        return CompiledPath(kernel, pack_parameters(kernel.PARAMETERS, values), active_fl_coefficients(self.fl),
                            len(self.output_names), (spring, int(self.topology == "literal")))

    def _build(self) -> None:
        p = self.p
        self.fl = active_force_length_from(p)
        self.fpe = passive_force_length_from(p)
        self.titin = self._titin_spring()
        rho = p["titin_radius_ratio"]
        self.rho = rho
        self.f_ce_max = p["max_isometric_force"] * (rho / (1.0 + rho) if self.topology == "literal" else 1.0)

    # -- helpers --------------------------------------------------------------------
    def passive_force(self, length: np.ndarray) -> np.ndarray:
        p = self.p
        strain = (length - p["series_slack_length"]) / p["optimal_fiber_length"] - 1.0
        return p["max_isometric_force"] * self.fpe.value_and_derivative(strain)[0]

    def _active(self, a: np.ndarray, ce_length: np.ndarray) -> np.ndarray:
        return a * self.f_ce_max * self.fl.value_and_derivative(ce_length / self.p["optimal_fiber_length"])[0]

    def rest_guess(self, activation, length):
        p = self.p
        ce = length - p["series_slack_length"]
        # Titin unstretched at rest. Its rest coordinate is a titin length in `literal`
        # (X_ts = X_ce when theta = 0) and a CE length in `parallel`.
        bound = titin_binding_target(activation)
        return np.stack([activation, ce, ce, np.zeros_like(ce), bound]).astype(float)

    def _binding_step(self, bound_old, a, dt):
        """Exact step of db/dt = (target - b) / tau: binding's tau rising, release's falling."""
        p = self.p
        target = titin_binding_target(a)
        tau = np.where(target > bound_old, TITIN_BINDING_TIME_CONSTANT, p["titin_release_time_constant"])
        return target + (bound_old - target) * np.exp(-dt / tau)

    def _tracking(self, bound, dt):
        """Fraction of the gap to the titin length that the rest length closes in dt."""
        return 1.0 - np.exp(-(1.0 - bound) * dt / TITIN_TRACKING_TIME_CONSTANT)

    # -- the implicit step ----------------------------------------------------------
    def reference_step(self, state, activation, length, dt):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a_old, ce_old, rest_old, stretch_old, bound_old = state
        a = self.activation_step(a_old, activation, dt)
        # f_L: rising part of its slope implicit, falling part lagged (keeps g monotone).
        fl_old, dfl_old = self.fl.value_and_derivative(ce_old / p["optimal_fiber_length"])
        a_f = a * self.f_ce_max
        C, K, rho, l_ss = p["ce_damping"], p["series_stiffness"], self.rho, p["series_slack_length"]
        c_dt = C / dt
        bound = self._binding_step(bound_old, a, dt)
        track = self._tracking(bound, dt)
        l_opt = p["optimal_fiber_length"]

        if self.topology == "literal":
            rest = rest_old + stretch_old * track

            def residual(u):
                f, df = self._titin_force(bound, u - rest)
                x_p = length - l_ss - (1.0 + rho) * f / K
                ce = ((1.0 + rho) * x_p - u) / rho
                d_ce = -(1.0 + (1.0 + rho) ** 2 * df / K) / rho  # d(ce)/du < 0
                fl, dfl = rising_part_implicit(fl_old, dfl_old, (ce - ce_old) / l_opt)
                g = rho * f - a_f * fl - c_dt * (ce - ce_old)
                dg = rho * df - (a_f * dfl / l_opt + c_dt) * d_ce
                return g, dg

            u = solve_increasing(residual, rest_old + stretch_old, 1e-3 * l_opt, xtol=1e-12 * l_opt)
            f = self._titin_force(bound, u - rest)[0]
            ce = ((1.0 + rho) * (length - l_ss - (1.0 + rho) * f / K) - u) / rho
            return np.stack([a, ce, rest, u - rest, bound])

        rest = rest_old + (ce_old - rest_old) * track

        def residual(x):
            f, df = self._titin_force(bound, rho * (x - rest))
            fl, dfl = rising_part_implicit(fl_old, dfl_old, (x - ce_old) / l_opt)
            g = c_dt * (x - ce_old) + a_f * fl + f - K * (length - x - l_ss)
            return g, c_dt + a_f * dfl / l_opt + rho * df + K

        x = solve_increasing(residual, ce_old, 1e-3 * l_opt, xtol=1e-12 * l_opt)
        return np.stack([a, x, rest, rho * (x - rest), bound])

    algebraic_states = ("titin_stretch",)

    def _titin_force(self, bound, stretch):
        """Force [N] of the bound fraction of titin at `stretch` [m], and d/d(stretch)."""
        f, df = self.titin.value_and_derivative(stretch)
        return bound * f, bound * df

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
        a, ce, rest, _, bound = state
        if self.topology == "literal":
            stretch = self._literal_titin_stretch(ce, rest, bound, self.clip_length(np.asarray(length, dtype=float)))
        else:
            stretch = self.rho * (ce - rest)
        return np.stack([a, ce, rest, stretch, bound])

    def derivatives(self, state, activation, length):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a, ce, rest, stretch, bound = self.consistent(state, activation, length)
        da = self.activation_rate(a, activation)
        target = titin_binding_target(a)
        dbound = (target - bound) / np.where(target > bound, TITIN_BINDING_TIME_CONSTANT,
                                             p["titin_release_time_constant"])
        rate = (1.0 - bound) / TITIN_TRACKING_TIME_CONSTANT
        titin = self._titin_force(bound, stretch)[0]
        active = self._active(a, ce)
        if self.topology == "literal":
            dce = (self.rho * titin - active) / p["ce_damping"]
            drest = rate * stretch
        else:
            series = p["series_stiffness"] * (length - ce - p["series_slack_length"])
            dce = (series - active - titin) / p["ce_damping"]
            drest = rate * (ce - rest)
        return np.stack([da, dce, drest, np.zeros_like(dce), dbound])

    def reference_outputs(self, state, length):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a, ce, _rest, stretch, bound = state
        active = self._active(a, ce)
        passive = self.passive_force(length)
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
