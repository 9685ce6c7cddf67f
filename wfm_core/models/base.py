"""The one interface every muscle model implements.

A model is built from a validated `ParameterSet` and is otherwise stateless: the state
lives in a numpy array of shape (n_states, N), so one call steps N muscles at once.

Inputs per step (arrays of shape (N,) or scalars):
  activation  commanded activation u in [0, 1] (dimensionless). Every model filters it
              through first-order activation dynamics (`activation_dynamics_step`).
  length      musculotendon length L in m.
Outputs (`outputs`): forces in N, arrays of shape (N,); `titin_force`, `ce_force` and
`total_force` always, plus the model's elastic and damping parts (see OUTPUTS).

The real-time path is `step` (fixed dt, implicit, never returns NaN or inf for finite
inputs and in-bounds parameters). The offline path is the same step at a finer dt
(`wfm_core.driver.run_protocol(..., dt=...)`).

Each model defines its step and outputs in numpy (`reference_step`, `reference_outputs`)
and may provide a compiled path with the same results (`_compiled_path`, see
wfm_core.kernels); `step` and `outputs` use the compiled path when there is one.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping
from typing import ClassVar

import numpy as np

from wfm_core.kernels import CompiledPath, kernels_enabled
from wfm_core.parameters import ParameterSet

# Every output is a force in newtons. Descriptions say which part of the model it is.
OUTPUT_DESCRIPTIONS: Mapping[str, str] = {
    "total_force": "musculotendon force at the muscle end [N]",
    "titin_force": "titin force, elastic + damping [N] (0 for models without titin)",
    "titin_force_elastic": "elastic part of titin force [N]",
    "titin_force_damping": "damping part of titin force [N]",
    "ce_force": "contractile element (path) force [N]",
    "ce_force_active": "active (cross-bridge) part of CE force at zero CE velocity [N]",
    "ce_force_damping": "velocity-dependent part of CE force (damper / force-velocity) [N]",
    "passive_force": "parallel passive (ECM) force, its relaxation included where the model has one [N]",
    "series_force": "series elastic element / tendon force [N]",
}

# Input envelope: lengths outside [MIN, MAX] x reference length are clipped inside the
# step so that finite but absurd inputs (1e300 m) cannot overflow. Users see this as
# clamping in the ROS node's diagnostics; the core's protocol checks refuse them first.
LENGTH_ENVELOPE = (0.05, 20.0)


def activation_dynamics_step(a: np.ndarray, u: np.ndarray, dt: float,
                             tau_act: float, tau_deact: float) -> np.ndarray:
    """Exact step of da/dt = (u - a) / tau, tau = tau_act when rising, tau_deact when
    falling (Zajac 1989 first-order form). Exact exponentials are stable for any dt."""
    u = np.clip(u, 0.0, 1.0)
    tau = np.where(u > a, tau_act, tau_deact)
    return u + (a - u) * np.exp(-dt / tau)


class MuscleModel(ABC):
    """Interface: `initial_state`, `step`, `outputs`; vectorised over N muscles."""

    kind: ClassVar[str]
    state_names: ClassVar[tuple[str, ...]]
    output_names: ClassVar[tuple[str, ...]]
    required_parameters: ClassVar[tuple[str, ...]]

    def __init__(self, params: ParameterSet, overrides: Mapping[str, np.ndarray | float] | None = None):
        params.require(self.required_parameters, context=f"model {self.kind!r}")
        self.params = params
        values: dict[str, np.ndarray | float] = {k: params.si(k) for k in self.required_parameters}
        for key, value in (overrides or {}).items():
            if key not in values:
                raise KeyError(f"model {self.kind!r} has no parameter {key!r}")
            values[key] = np.asarray(value, dtype=float)
        self.p = values
        self._build()
        self._compiled = self._compiled_path() if kernels_enabled() else None

    @abstractmethod
    def _build(self) -> None:
        """Derive curves and constants from self.p."""

    def activation_step(self, a_old: np.ndarray, activation: np.ndarray, dt: float) -> np.ndarray:
        """The model's activation state after dt [s] of commanded `activation`."""
        return activation_dynamics_step(a_old, np.asarray(activation, dtype=float), dt,
                                        self.p["activation_time_constant"], self.p["deactivation_time_constant"])

    def activation_rate(self, a: np.ndarray, activation: np.ndarray) -> np.ndarray:
        """da/dt [1/s] of the same first-order dynamics (for `derivatives`)."""
        u = np.clip(np.asarray(activation, dtype=float), 0.0, 1.0)
        tau = np.where(u > a, self.p["activation_time_constant"], self.p["deactivation_time_constant"])
        return (u - a) / tau

    @property
    def n_states(self) -> int:
        return len(self.state_names)

    def state_index(self, name: str) -> int:
        return self.state_names.index(name)

    def clip_length(self, length: np.ndarray) -> np.ndarray:
        return np.clip(length, *self.length_envelope())

    @abstractmethod
    def rest_guess(self, activation: np.ndarray, length: np.ndarray) -> np.ndarray:
        """A cheap state near equilibrium, used to start `initial_state`."""

    def step(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray, dt: float) -> np.ndarray:
        """Advance every muscle by dt seconds; returns a new (n_states, N) array."""
        if self._compiled is None:
            return self.reference_step(state, activation, length, dt)
        return self._compiled.step(state, activation, length, dt)

    def outputs(self, state: np.ndarray, length: np.ndarray) -> dict[str, np.ndarray]:
        """Forces [N] of the state at musculotendon length `length` [m]."""
        if self._compiled is None:
            return self.reference_outputs(state, length)
        return dict(zip(self.output_names, self._compiled.outputs(state, length)))

    def total_force_series(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray,
                           dt: float) -> np.ndarray:
        """Total force [N], shape (T, N), from `state` (the first sample's) through T - 1
        steps of activation and length (T, N). Keeps no states: what fitting and sweeps
        need, without the memory of all T states."""
        if self._compiled is not None:
            return self._compiled.total_force_series(state, activation, length, dt)
        force = np.empty(np.shape(activation))
        force[0] = self.outputs(state, length[0])["total_force"]
        for k in range(1, force.shape[0]):
            state = self.step(state, activation[k], length[k], dt)
            force[k] = self.outputs(state, length[k])["total_force"]
        return force

    @property
    def compiled(self) -> bool:
        """Whether `step` and `outputs` run the compiled kernels."""
        return self._compiled is not None

    @abstractmethod
    def reference_step(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray,
                       dt: float) -> np.ndarray:
        """`step` in numpy: the definition the compiled kernel is held to."""

    @abstractmethod
    def reference_outputs(self, state: np.ndarray, length: np.ndarray) -> dict[str, np.ndarray]:
        """`outputs` in numpy, keyed by `output_names` in that order."""

    def _compiled_path(self) -> CompiledPath | None:
        """The model's compiled step and outputs, or None to use the reference path."""
        return None

    def _kernel_values(self, **derived) -> dict[str, np.ndarray | float]:
        """The model's parameters plus what every kernel reads (length envelope) and the
        model's own `derived` values, for `wfm_core.kernels.pack_parameters`."""
        length_min, length_max = self.length_envelope()
        return {**self.p, "length_min": length_min, "length_max": length_max,
                "passive_denominator": np.expm1(self.p["passive_shape"]), **derived}

    def length_envelope(self) -> tuple[np.ndarray, np.ndarray]:
        """Lowest and highest musculotendon length [m] the step accepts (`clip_length`)."""
        ref = self.p["reference_length"]
        return LENGTH_ENVELOPE[0] * ref, LENGTH_ENVELOPE[1] * ref

    # Rows of the state that are algebraic (fixed by the others and the inputs) rather
    # than integrated; `consistent` recomputes them, `derivatives` returns 0 for them.
    algebraic_states: ClassVar[tuple[str, ...]] = ()

    @abstractmethod
    def derivatives(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray) -> np.ndarray:
        """The pure right-hand side d(state)/dt of the continuous model (SI per second),
        for the offline reference integration with scipy (wfm_core.reference)."""

    def consistent(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray) -> np.ndarray:
        """`state` with its algebraic rows recomputed from the others."""
        return state

    def initial_state(self, activation: np.ndarray | float, length: np.ndarray | float,
                      n: int | None = None) -> np.ndarray:
        """Equilibrium at constant activation and length (pseudo-transient continuation).

        The implicit step is run with a geometrically growing dt until the state stops
        moving: backward Euler's fixed point at constant input is the equilibrium, and
        each step is as robust as the real-time one, so this cannot diverge. Activation
        starts at its commanded value, and titin starts unstretched (bound at rest).
        """
        a = np.asarray(activation, dtype=float)
        length = np.asarray(length, dtype=float)
        shape = np.broadcast_shapes(a.shape, length.shape, (n,) if n is not None else ())
        a = np.broadcast_to(np.clip(a, 0.0, 1.0), shape).astype(float).ravel()
        length = self.clip_length(np.broadcast_to(length, shape).astype(float).ravel())
        state = self.rest_guess(a, length)
        for dt in np.geomspace(1e-4, 1e2, 60):
            state = self.step(state, a, length, float(dt))
        return state
