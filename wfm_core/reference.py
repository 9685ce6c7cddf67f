"""Tight-tolerance reference solutions with scipy's stiff integrators.

The real-time stepper (backward Euler, fixed dt) is checked against these: the
continuous model's right-hand side (`MuscleModel.derivatives`) integrated by a stiff solver
between the protocol's discontinuities (stimulation edges, ramp corners), with the
algebraic rows of the state recomputed at every evaluation (`consistent`). BDF is the
default: the series-titin model's small masses make it very stiff, and BDF handled it
in 2 s where Radau took minutes (measured on the ramp_stretch protocol).
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

from wfm_core.models.base import MuscleModel
from wfm_core.protocols import Trial


def _breakpoints(trial: Trial) -> list[float]:
    points = {0.0, trial.duration}
    if trial.stimulation is not None:
        points |= {trial.stimulation.on, trial.stimulation.off}
    for start, end in trial.ramp_intervals():
        points |= {start, end}
    return sorted(p for p in points if 0.0 <= p <= trial.duration)


def reference_trial(model: MuscleModel, trial: Trial, t_eval: np.ndarray, *, rtol: float = 1e-9,
                    method: str = "BDF") -> dict[str, np.ndarray]:
    """Outputs [N] of `model` on one trial at times t_eval [s], integrated to rtol."""
    ref = float(np.mean(model.p["reference_length"]))
    length_at = lambda t: ref + trial.length_change(np.atleast_1d(t))  # noqa: E731
    state = model.initial_state(trial.activation(np.array([0.0])), length_at(0.0))[:, 0]
    diff = np.array([name not in model.algebraic_states for name in model.state_names])
    scale = np.maximum(np.abs(state[diff]), 1e-6)
    t_eval = np.asarray(t_eval, dtype=float)
    states = np.empty((model.n_states, t_eval.size))
    edges = _breakpoints(trial)
    for t0, t1 in zip(edges[:-1], edges[1:]):
        # Activation and the length's rate [m/s] are constant between edges. A time on an
        # edge takes the interval before it (its left limit, as the step ending there
        # has it): a damper in series makes the force jump where the rate does.
        command = trial.activation(np.array([0.5 * (t0 + t1)]))
        rate = trial.velocity(np.array([0.5 * (t0 + t1)]))

        def rhs(t, y, command=command, rate=rate, start=state):
            full = start.copy()
            full[diff] = y
            return model.derivatives(full[:, None], command, length_at(t), rate)[diff, 0]

        sol = solve_ivp(rhs, (t0, t1), state[diff], method=method, rtol=rtol, atol=rtol * scale,
                        dense_output=True)
        if not sol.success:
            raise RuntimeError(f"reference integration failed on [{t0}, {t1}] s: {sol.message}")
        after_start = t_eval >= t0 if t0 == edges[0] else t_eval > t0
        inside = after_start & (t_eval <= t1)
        for k in np.flatnonzero(inside):
            full = state.copy()
            full[diff] = sol.sol(t_eval[k])
            states[:, k] = model.consistent(full[:, None], command, length_at(t_eval[k]), rate)[:, 0]
        state = state.copy()
        state[diff] = sol.y[:, -1]
        state = model.consistent(state[:, None], command, length_at(t1), rate)[:, 0]
    return model.outputs(states, length_at(t_eval))
