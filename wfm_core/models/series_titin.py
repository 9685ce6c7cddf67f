"""Series-titin model ("A continuous and differentiable mechanical model of muscle force
and impedance", papers/series_titin_continuous_differentiable_model.txt).

Topology along the fibre, from the Z-line (origin) outwards:
    Z-line --[titin: spring-damper, eq. 1]-- m^N1 --[cross-bridges, eq. 2]-- m^M --[tendon]-- L
with the extracellular matrix (ECM) in parallel with the whole fibre, pennation at
constant thickness, and first-order activation dynamics.

State: fibre length x_M (Z-line to m^M), its velocity v_M, titin length x_N (Z-line to
m^N1), its velocity v_N, activation a.

    f^N  = f_o (f^K(e_N) + f^D(e_N) beta v_N / l_s^N),  e_N = x_N / l_s^N - 1       (1)
    f^CE = f_o a f^L(l_eq / l_o) f^V((v_M - v_N) / (v_max l_o))                      (2)
    m^M  dv_M/dt = f^T cos(alpha) - f^CE - f^ECM + f^Z                               (3)
    m^N1 dv_N/dt = f^CE - f^N                                                        (4)

The active-force surface f^L(l^N1, l^M) counts the cross-bridge sites available given
the actin-myosin overlap. Actin moves with m^N1 rather than with the Z-line, so the
overlap is that of a sarcomere of equivalent length l_eq = x_M - (x_N - l_s^N): the
fibre length less titin's stretch. f^Z is the Z-line contact force that appears when
myosin reaches the Z-line (fibre shorter than active_fl_zero_short l_o):
f^Z = f_o k_Z max(0, l_z - x_M / l_o)^2. Titin is a filament, so (1) is floored at 0.
In eq. 4 the paper's f^N2 (titin of the neighbouring half-sarcomere) is absorbed by the
symmetry assumption of its Fig. 2C; this model scales one half-sarcomere to the fibre.

Implicit step: backward Euler on (x, v) for both masses, cos(alpha) and the falling
part of f^L's slope lagged (`rising_part_implicit`), so f^CE increases with sliding.
Eq. 4 is strictly increasing in v_N and decreasing in v_M, so v_N*(v_M) is unique;
eq. 3 along that curve is strictly increasing in v_M (its Jacobian is an M-matrix).
Each step is therefore two nested scalar monotone solves, which cannot diverge.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from wfm_core.curves import ExponentialForceLength, rising_part_implicit, smooth_step
from wfm_core.models.base import MuscleModel
from wfm_core.models.common import (
    MUSCULOTENDON_PARAMETERS,
    active_force_length_from,
    force_velocity_from,
    passive_force_length_from,
)
from wfm_core.models.musculotendon import Musculotendon
from wfm_core.solvers import solve_increasing


class SeriesTitinModel(MuscleModel):
    kind = "series-titin"
    state_names: ClassVar[tuple[str, ...]] = (
        "activation", "fiber_length", "fiber_velocity", "titin_length", "titin_velocity",
    )
    output_names: ClassVar[tuple[str, ...]] = (
        "total_force", "titin_force", "titin_force_elastic", "titin_force_damping",
        "ce_force", "ce_force_active", "ce_force_damping", "passive_force", "series_force",
    )
    required_parameters = MUSCULOTENDON_PARAMETERS + (
        "titin_slack_length", "titin_strain_at_one_norm_force", "titin_shape", "titin_damping",
        "titin_damping_onset_strain", "titin_damping_step_width",
        "myosin_mass", "titin_actin_mass", "zline_contact_stiffness",
    )

    def _build(self) -> None:
        p = self.p
        self.fl = active_force_length_from(p)
        self.fecm = passive_force_length_from(p)
        self.fv = force_velocity_from(p)
        self.fk = ExponentialForceLength(p["titin_strain_at_one_norm_force"], p["titin_shape"])
        self.mt = Musculotendon(p)
        self.v_scale = p["max_contraction_velocity"] * p["optimal_fiber_length"]
        self.zline = float(p["active_fl_zero_short"])

    def _compiled_path(self):
        from wfm_core.kernels import CompiledPath, active_fl_coefficients, pack_parameters
        from wfm_core.kernels import series_titin as kernel

        values = self._kernel_values(velocity_scale=self.v_scale, zline_length=self.zline,
                                     titin_denominator=np.expm1(self.p["titin_shape"]),
                                     **self.mt.kernel_values())
        return CompiledPath(kernel, pack_parameters(kernel.PARAMETERS, values), active_fl_coefficients(self.fl),
                            len(self.output_names))

    def fibre_to_tendon(self, state):
        """Factor from fibre force to tendon force at equilibrium: 1 / cos(alpha), because
        eq. 3 balances the tendon force's component along the fibre, f^T cos(alpha).
        (The Hill model balances the fibre force's component along the tendon instead,
        factor cos(alpha); the two factors differ by 1 / cos^2(alpha), 1.5 % at 7 deg.)"""
        return 1.0 / self.mt.cos_pennation(state[self.state_index("fiber_length")])

    def rest_guess(self, activation, length):
        fibre = self.mt.fibre_length_at_slack_tendon(length)
        titin = np.full_like(fibre, 1.0) * self.p["titin_slack_length"]
        zeros = np.zeros_like(fibre)
        return np.stack([activation, fibre, zeros, titin, zeros]).astype(float)

    # -- element forces, each with the derivative the step needs ------------------------
    def _titin(self, x_n, v_n):
        """Titin force [N] (elastic, damping, total) and d(total)/dx, d(total)/dv."""
        p = self.p
        f_max, slack = p["max_isometric_force"], p["titin_slack_length"]
        strain = x_n / slack - 1.0
        fk, dfk = self.fk.value_and_derivative(strain)
        fd, dfd = smooth_step(strain, p["titin_damping_onset_strain"], p["titin_damping_step_width"])
        beta_v = p["titin_damping"] * v_n / slack
        elastic = f_max * fk
        raw = elastic + f_max * fd * beta_v
        pulling = raw > 0.0
        d_dx = np.where(pulling, f_max * (dfk + dfd * beta_v) / slack, 0.0)
        d_dv = np.where(pulling, f_max * fd * p["titin_damping"] / slack, 0.0)
        total = np.maximum(raw, 0.0)
        return elastic, total - elastic, total, d_dx, d_dv

    def _fibre_parallel(self, x_m):
        """ECM force minus Z-line contact force [N], and its derivative with x_M."""
        p = self.p
        f_max, l_opt = p["max_isometric_force"], p["optimal_fiber_length"]
        ecm, decm = self.fecm.value_and_derivative(x_m / l_opt - 1.0)
        gap = np.maximum(self.zline - x_m / l_opt, 0.0)
        k_z = p["zline_contact_stiffness"]
        zline = f_max * k_z * gap * gap
        d_zline = -2.0 * f_max * k_z * gap / l_opt
        return f_max * ecm, zline, f_max * decm / l_opt - d_zline

    def reference_step(self, state, activation, length, dt):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a_old, xm_old, vm_old, xn_old, vn_old = state
        a = self.activation_step(a_old, activation, dt)
        f_max, l_opt = p["max_isometric_force"], p["optimal_fiber_length"]
        l_eq = xm_old - (xn_old - p["titin_slack_length"])
        fl_old, dfl_old = self.fl.value_and_derivative(l_eq / l_opt)
        a_f = a * f_max
        cos_a = self.mt.cos_pennation(xm_old)
        m_m_dt, m_n_dt = p["myosin_mass"] / dt, p["titin_actin_mass"] / dt
        vs = self.v_scale

        def cross_bridges(v_m, v_n):
            """f^CE [N] and its derivative with the sliding velocity v_m - v_n."""
            sliding = v_m - v_n
            fl, dfl = rising_part_implicit(fl_old, dfl_old, dt * sliding / l_opt)
            fv, dfv = self.fv.value_and_derivative(sliding / vs)
            return a_f * fl * fv, a_f * (dfl * dt / l_opt * fv + fl * dfv / vs)

        def titin_residual(v_n, v_m):
            f_ce, c_ce = cross_bridges(v_m, v_n)
            _, _, titin, d_dx, d_dv = self._titin(xn_old + dt * v_n, v_n)
            g = m_n_dt * (v_n - vn_old) - f_ce + titin
            return g, m_n_dt + c_ce + dt * d_dx + d_dv, c_ce

        def titin_velocity(v_m):
            return solve_increasing(lambda v_n: titin_residual(v_n, v_m)[:2], vn_old, vs, xtol=1e-12 * vs)

        def myosin_residual(v_m):
            v_n = titin_velocity(v_m)
            g2_dvn, c_ce = titin_residual(v_n, v_m)[1:]
            f_ce = cross_bridges(v_m, v_n)[0]
            x_m = xm_old + dt * v_m
            tendon, d_tendon = self.mt.tendon_force(length, x_m)
            ecm, zline, d_par = self._fibre_parallel(x_m)
            g = m_m_dt * (v_m - vm_old) - tendon * cos_a + f_ce + ecm - zline
            dg = m_m_dt - dt * d_tendon * cos_a + c_ce + dt * d_par - c_ce * c_ce / g2_dvn
            return g, dg

        v_m = solve_increasing(myosin_residual, vm_old, vs, xtol=1e-12 * vs)
        v_n = titin_velocity(v_m)
        return np.stack([a, xm_old + dt * v_m, v_m, xn_old + dt * v_n, v_n])

    def derivatives(self, state, activation, length):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a, x_m, v_m, x_n, v_n = state
        da = self.activation_rate(a, activation)
        f_max, l_opt = p["max_isometric_force"], p["optimal_fiber_length"]
        l_eq = x_m - (x_n - p["titin_slack_length"])
        f_ce = a * f_max * self.fl.value_and_derivative(l_eq / l_opt)[0] * \
            self.fv.value_and_derivative((v_m - v_n) / self.v_scale)[0]
        titin = self._titin(x_n, v_n)[2]
        ecm, zline, _ = self._fibre_parallel(x_m)
        tendon = self.mt.tendon_force(length, x_m)[0]
        dv_m = (tendon * self.mt.cos_pennation(x_m) - f_ce - ecm + zline) / p["myosin_mass"]
        dv_n = (f_ce - titin) / p["titin_actin_mass"]
        return np.stack([da, v_m, dv_m, v_n, dv_n])

    def reference_outputs(self, state, length):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a, x_m, v_m, x_n, v_n = state
        f_max, l_opt = p["max_isometric_force"], p["optimal_fiber_length"]
        l_eq = x_m - (x_n - p["titin_slack_length"])
        active = a * f_max * self.fl.value_and_derivative(l_eq / l_opt)[0]
        ce = active * self.fv.value_and_derivative((v_m - v_n) / self.v_scale)[0]
        elastic, damping, titin, _, _ = self._titin(x_n, v_n)
        ecm, _, _ = self._fibre_parallel(x_m)
        tendon = self.mt.tendon_force(length, x_m)[0]
        return {
            "total_force": tendon,
            "titin_force": titin,
            "titin_force_elastic": elastic,
            "titin_force_damping": damping,
            "ce_force": ce,
            "ce_force_active": active,
            "ce_force_damping": ce - active,
            "passive_force": ecm,
            "series_force": tendon,
        }
