"""Hill-type baseline: CE (activation x force-length x force-velocity) with a parallel
elastic element and a small parallel damper, in series with an elastic tendon, with
pennation. Same curves as the series-titin model (wfm_core.curves).

Fibre equilibrium along the tendon (Zajac 1989; damped form of Millard et al. 2013,
which keeps the model free of singularities as activation goes to zero):

    F_T(L, l) = [a f_o f_L(l) f_V(v) + f_o f_PE(l) + f_o beta v / (v_max l_o)] cos(alpha)

Implicit step: backward Euler in fibre length l with cos(alpha) and the falling part
of f_L's slope lagged (`rising_part_implicit`), so the residual is strictly increasing
in l (f_V, f_PE and the damper increase with l, the tendon force decreases) and
`solve_increasing` always finds its one root.
"""

from __future__ import annotations

from typing import ClassVar

import numpy as np

from wfm_core.curves import rising_part_implicit
from wfm_core.models.base import MuscleModel
from wfm_core.models.common import (
    MUSCULOTENDON_PARAMETERS,
    active_force_length_from,
    force_velocity_from,
    passive_force_length_from,
)
from wfm_core.models.musculotendon import Musculotendon
from wfm_core.solvers import STEP_XTOL, solve_increasing


class HillModel(MuscleModel):
    kind = "hill"
    state_names: ClassVar[tuple[str, ...]] = ("activation", "fiber_length", "fiber_velocity")
    output_names: ClassVar[tuple[str, ...]] = (
        "total_force", "titin_force", "ce_force", "ce_force_active", "ce_force_damping",
        "passive_force", "series_force",
    )
    required_parameters = MUSCULOTENDON_PARAMETERS + ("fiber_damping",)

    def _build(self) -> None:
        p = self.p
        self.fl = active_force_length_from(p)
        self.fpe = passive_force_length_from(p)
        self.fv = force_velocity_from(p)
        self.mt = Musculotendon(p)
        self.v_scale = p["max_contraction_velocity"] * p["optimal_fiber_length"]  # m/s

    def _compiled_path(self):
        from wfm_core.kernels import CompiledPath, active_fl_coefficients, pack_parameters
        from wfm_core.kernels import hill as kernel

        values = self._kernel_values(velocity_scale=self.v_scale, **self.mt.kernel_values())
        return CompiledPath(kernel, pack_parameters(kernel.PARAMETERS, values), active_fl_coefficients(self.fl),
                            len(self.output_names))

    def fibre_to_tendon(self, state):
        """Factor from fibre force to tendon force at equilibrium: cos(alpha)."""
        return self.mt.cos_pennation(state[self.state_index("fiber_length")])

    def rest_guess(self, activation, length):
        fibre = self.mt.fibre_length_at_slack_tendon(length)
        return np.stack([activation, fibre, np.zeros_like(fibre)]).astype(float)

    def _fibre_parallel(self, fibre, velocity):
        """Passive force and damper force of the fibre [N], with d/d(fibre length)."""
        p = self.p
        f_max, l_opt = p["max_isometric_force"], p["optimal_fiber_length"]
        fpe, dfpe = self.fpe.value_and_derivative(fibre / l_opt - 1.0)
        damper = f_max * p["fiber_damping"] * velocity / self.v_scale
        return f_max * fpe, f_max * dfpe / l_opt, damper

    def reference_step(self, state, activation, length, dt):
        p = self.p
        f_max, l_opt = p["max_isometric_force"], p["optimal_fiber_length"]
        length = self.clip_length(np.asarray(length, dtype=float))
        a_old, l_old, _v_old = state
        a = self.activation_step(a_old, activation, dt)
        fl_old, dfl_old = self.fl.value_and_derivative(l_old / l_opt)
        a_f = a * f_max
        cos_a = self.mt.cos_pennation(l_old)
        inv = 1.0 / (dt * self.v_scale)

        def residual(fibre):
            v = (fibre - l_old) / dt
            fl, dfl = rising_part_implicit(fl_old, dfl_old, (fibre - l_old) / l_opt)
            fv, dfv = self.fv.value_and_derivative(v / self.v_scale)
            fpe, dfpe, damper = self._fibre_parallel(fibre, v)
            ft, dft = self.mt.tendon_force(length, fibre)
            g = (a_f * fl * fv + fpe + damper) * cos_a - ft
            d_active = a_f * (dfl / l_opt * fv + fl * dfv * inv)
            dg = (d_active + dfpe + f_max * p["fiber_damping"] * inv) * cos_a - dft
            return g, dg

        fibre = solve_increasing(residual, l_old, self.v_scale * dt, xtol=STEP_XTOL * l_opt)
        return np.stack([a, fibre, (fibre - l_old) / dt])

    algebraic_states = ("fiber_velocity",)

    def _fibre_velocity(self, a, fibre, length):
        """Fibre velocity [m/s] that balances the tendon force (continuous model)."""
        p = self.p
        f_max, l_opt = p["max_isometric_force"], p["optimal_fiber_length"]
        active = a * f_max * self.fl.value_and_derivative(fibre / l_opt)[0]
        cos_a = self.mt.cos_pennation(fibre)
        tendon = self.mt.tendon_force(length, fibre)[0]
        fpe = self._fibre_parallel(fibre, 0.0)[0]

        def residual(v):
            fv, dfv = self.fv.value_and_derivative(v / self.v_scale)
            g = (active * fv + fpe + f_max * p["fiber_damping"] * v / self.v_scale) * cos_a - tendon
            return g, (active * dfv + f_max * p["fiber_damping"]) * cos_a / self.v_scale

        return solve_increasing(residual, np.zeros_like(fibre), self.v_scale, xtol=1e-13 * self.v_scale)

    def consistent(self, state, activation, length):
        a, fibre, _ = state
        length = self.clip_length(np.asarray(length, dtype=float))
        return np.stack([a, fibre, self._fibre_velocity(a, fibre, length)])

    def derivatives(self, state, activation, length):
        a, _, v = self.consistent(state, activation, length)
        da = self.activation_rate(a, activation)
        return np.stack([da, v, np.zeros_like(v)])

    def reference_outputs(self, state, length):
        p = self.p
        length = self.clip_length(np.asarray(length, dtype=float))
        a, fibre, v = state
        active = a * p["max_isometric_force"] * self.fl.value_and_derivative(fibre / p["optimal_fiber_length"])[0]
        fv = self.fv.value_and_derivative(v / self.v_scale)[0]
        passive, _, damper = self._fibre_parallel(fibre, v)
        tendon = self.mt.tendon_force(length, fibre)[0]
        ce = active * fv + damper
        return {
            "total_force": tendon,
            "titin_force": np.zeros_like(tendon),
            "ce_force": ce,
            "ce_force_active": active,
            "ce_force_damping": ce - active,
            "passive_force": passive,
            "series_force": tendon,
        }



