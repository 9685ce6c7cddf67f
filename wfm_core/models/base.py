"""The one interface every muscle model implements, over its physics module.

A model is built from a validated `ParameterSet` and is otherwise stateless: the state
lives in a numpy array of shape (n_states, N), so one call steps N muscles at once.

Inputs per step (arrays of shape (N,) or scalars):
  activation  commanded activation in [0, 1] (dimensionless), filtered by every
              model's first-order activation dynamics.
  length      musculotendon length L in m.
Outputs (`outputs`): forces in N, arrays of shape (N,); `titin_force`, `ce_force` and
`total_force` always, plus the model's elastic and damping parts (OUTPUT_DESCRIPTIONS).

Each model's physics is written once, in its module of wfm_core.physics: compiled
scalar functions of one muscle, and thin loops over muscles that this class calls. The
real-time path is `step` (fixed dt, implicit, never returns NaN or inf for finite
inputs and in-bounds parameters); the offline path is the same step at a finer dt
(`wfm_core.driver.run_protocol(..., dt=...)`); `derivatives` is the continuous model
the step discretises, for the reference integration (wfm_core.reference).
"""

from __future__ import annotations

import os
from collections.abc import Callable, Mapping
from concurrent.futures import ThreadPoolExecutor
from types import ModuleType
from typing import ClassVar

import numpy as np

from wfm_core.parameters import ParameterSet
from wfm_core.physics.declare import decay_factors, pack
from wfm_core.physics.muscle import LENGTH_ENVELOPE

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

# A series run is split across the CPU cores (the loops release the GIL) only when
# every thread gets at least this many muscles; below that, thread start-up dominates.
MIN_MUSCLES_PER_THREAD = 32


class MuscleModel:
    """`initial_state`, `step`, `outputs`, `total_force_series`, vectorised over N
    muscles; a subclass names its physics module and chooses its variant."""

    kind: ClassVar[str]
    physics: ClassVar[ModuleType]
    # Whether the muscle's tension can go below zero (it pushes): only where a spring in
    # series with the CE keeps its stiffness in compression (the WFM papers' series spring).
    can_push: bool = False

    def __init__(self, params: ParameterSet, overrides: Mapping[str, np.ndarray | float] | None = None,
                 variant: tuple[int, ...] = ()):
        self.variant = variant
        self.required_parameters: tuple[str, ...] = self._required_parameters()
        params.require(self.required_parameters, context=f"model {self.kind!r}")
        self.params = params
        values: dict[str, np.ndarray | float] = {k: params.si(k) for k in self.required_parameters}
        for key, value in (overrides or {}).items():
            if key not in values:
                raise KeyError(f"model {self.kind!r} has no parameter {key!r}")
            values[key] = np.asarray(value, dtype=float)
        self.p = values
        try:
            derived = self.physics.derived(values, variant)
        except ValueError as exc:
            raise ValueError(f"{params.source_path}: {exc}") from None
        self.records = pack(self.physics.LAYOUT, {**values, **derived})
        self._decay_dt: float | None = None
        self._decay: np.ndarray | None = None

    def with_values(self, values: Mapping[str, np.ndarray | float]) -> MuscleModel:
        """The same model (class, parameter set, options) with `values` [SI], scalars or
        one per muscle, in place of its own: how a batch of muscles is cut or repeated."""
        return type(self)(self.params, values, **self._build_options())

    def _build_options(self) -> dict:
        """Constructor arguments beyond the set and the values (a subclass's)."""
        return {}

    def _required_parameters(self) -> tuple[str, ...]:
        """The parameters this variant reads, in the order fitting frees them."""
        return tuple(spec.name for group in self.physics.PARAMETER_GROUPS for spec in group)

    @property
    def state_names(self) -> tuple[str, ...]:
        return self.physics.STATES

    @property
    def output_names(self) -> tuple[str, ...]:
        return self.physics.OUTPUTS

    @property
    def algebraic_states(self) -> tuple[str, ...]:
        """Rows of the state fixed by the others and the inputs rather than integrated;
        `consistent` recomputes them, `derivatives` returns 0 for them."""
        return self.physics.ALGEBRAIC

    def state_bounds(self) -> dict[str, tuple[np.ndarray | float, np.ndarray | float]]:
        """Physical bounds of the states that have them (the physics' STATE_BOUNDS), as
        values: a bound that names a parameter this variant lacks is 0 (the state is
        that mechanism's, and stays 0 without it)."""
        def value(bound: float | str) -> np.ndarray | float:
            return bound if not isinstance(bound, str) else self.p.get(bound, 0.0)
        return {name: (value(lo), value(hi)) for name, (lo, hi) in self.physics.STATE_BOUNDS.items()}

    @property
    def n_states(self) -> int:
        return len(self.state_names)

    def state_index(self, name: str) -> int:
        return self.state_names.index(name)

    def length_envelope(self) -> tuple[np.ndarray | float, np.ndarray | float]:
        """Lowest and highest musculotendon length [m] the step accepts (`clip_length`)."""
        ref = self.p["reference_length"]
        return LENGTH_ENVELOPE[0] * ref, LENGTH_ENVELOPE[1] * ref

    def clip_length(self, length: np.ndarray) -> np.ndarray:
        return np.clip(length, *self.length_envelope())

    # ---- the compiled loops, fed contiguous float64 arrays ------------------------------
    def _width(self, n: int) -> None:
        width = self.records.shape[0]
        if width > 1 and n != width:
            raise ValueError(f"{n} muscles, but per-muscle parameters have {width} values")

    def _decay_for(self, dt: float) -> np.ndarray:
        decay = self._decay
        if decay is None or dt != self._decay_dt:
            decay = self._decay = decay_factors(self.records, self.physics.DECAYS, dt)
            self._decay_dt = dt
        return decay

    def step(self, state: np.ndarray, activation, length, dt: float, out: np.ndarray | None = None) -> np.ndarray:
        """Advance every muscle by dt seconds; returns a new (n_states, N) array, or fills
        `out` (an array of the state's shape, not the state itself) for a loop that keeps
        two and swaps them."""
        state, out, n = self._step_arrays(state, out)
        dt = float(dt)
        self.physics.step(state, _per_muscle(activation, n), _per_muscle(length, n), dt, self.records,
                          self._decay_for(dt), self.variant, out)
        return out

    def step_outputs(self, state: np.ndarray, activation, length, dt: float, out: np.ndarray,
                     forces: np.ndarray) -> np.ndarray:
        """`step` into `out`, then the new state's outputs at `length` into `forces`
        ((len(output_names), N)), in one compiled call: the same numbers as the two
        calls, for a loop that needs both at every step. Returns `out`."""
        state, out, n = self._step_arrays(state, out)
        if not (type(forces) is np.ndarray and forces.shape == (len(self.output_names), n)
                and forces.dtype == np.float64 and forces.flags.c_contiguous):
            raise ValueError(f"forces must be a contiguous float64 array of shape ({len(self.output_names)}, {n})")
        dt = float(dt)
        self.physics.step_outputs(state, _per_muscle(activation, n), _per_muscle(length, n), dt, self.records,
                                  self._decay_for(dt), self.variant, out, forces)
        return out

    def stepper(self, n: int, dt: float) -> Callable[[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray],
                                                     None]:
        """`step_outputs` bound to n muscles and dt [s], for a loop that owns its arrays
        and steps at every call (a body's step): f(state, activation, length, out, forces)
        with contiguous float64 arrays, state and out (n_states, n) and apart, activation
        and length (n,), forces (len(output_names), n). Only shapes and apartness are
        checked per call (what would let the compiled step read or write out of bounds,
        or read what it writes); `step_outputs` checks everything, at every call."""
        self._width(n)
        dt = float(dt)
        physics_step, records, decay, variant = self.physics.step_outputs, self.records, self._decay_for(dt), \
            self.variant
        state_shape, forces_shape, input_shape = (self.n_states, n), (len(self.output_names), n), (n,)

        def step(state: np.ndarray, activation: np.ndarray, length: np.ndarray, out: np.ndarray,
                 forces: np.ndarray) -> None:
            if not (state.shape == out.shape == state_shape and forces.shape == forces_shape
                    and activation.shape == length.shape == input_shape and out is not state):
                raise ValueError(f"stepper: expected state and out {state_shape} (apart), activation and length "
                                 f"{input_shape}, forces {forces_shape}")
            physics_step(state, activation, length, dt, records, decay, variant, out, forces)
        return step

    def step_outputs_series(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray,
                            dt: float) -> tuple[np.ndarray, np.ndarray]:
        """K steps of dt from `state` through activation and length (K, N): returns the
        last state (n_states, N) and every step's outputs (K, len(output_names), N), the
        same numbers as K calls of `step_outputs`. The arguments are checked once, not
        at every step: a replay's batch of samples costs the compiled step and little
        more."""
        state, following, n = self._step_arrays(state, None)
        activation = np.ascontiguousarray(activation, dtype=float)
        length = np.ascontiguousarray(length, dtype=float)
        if activation.ndim != 2 or activation.shape[1] != n or length.shape != activation.shape:
            raise ValueError(f"activation and length must both be (K, {n}), got {activation.shape} and {length.shape}")
        dt = float(dt)
        physics_step, records, decay, variant = self.physics.step_outputs, self.records, self._decay_for(dt), \
            self.variant
        current = state.copy()
        forces = np.empty((activation.shape[0], len(self.output_names), n))
        for k in range(activation.shape[0]):
            physics_step(current, activation[k], length[k], dt, records, decay, variant, following, forces[k])
            current, following = following, current
        return current, forces

    def _step_arrays(self, state: np.ndarray, out: np.ndarray | None) -> tuple[np.ndarray, np.ndarray, int]:
        """The state as a contiguous float64 array, the array the next state goes into
        (`out`, checked, or a new one) and the number of muscles."""
        if not (type(state) is np.ndarray and state.dtype == np.float64 and state.flags.c_contiguous):
            state = np.ascontiguousarray(state, dtype=float)
        n = state.shape[1]
        self._width(n)
        if out is None:
            out = np.empty_like(state)
        elif not (type(out) is np.ndarray and out.shape == state.shape and out.dtype == np.float64
                  and out.flags.c_contiguous) or np.may_share_memory(out, state):
            raise ValueError("out must be a contiguous float64 array of the state's shape, apart from the state")
        return state, out, n

    def outputs(self, state: np.ndarray, length, out: np.ndarray | None = None) -> dict[str, np.ndarray]:
        """Forces [N] of the state at musculotendon length `length` [m], keyed by
        `output_names`; any leading shape of the state's muscle axes is kept. For a (n_states,
        N) state, `out` ((len(output_names), N)) is filled instead of a new array, and the
        dict's values are its rows."""
        state = np.asarray(state, dtype=float)
        if state.ndim == 2 and state.flags.c_contiguous:  # the real-time case: one row per state
            n = state.shape[1]
            self._width(n)
            if out is None:
                out = np.empty((len(self.output_names), n))
            elif not (type(out) is np.ndarray and out.shape == (len(self.output_names), n)
                      and out.dtype == np.float64 and out.flags.c_contiguous):
                raise ValueError(f"out must be a contiguous float64 array of shape ({len(self.output_names)}, {n})")
            self.physics.outputs(state, _per_muscle(length, n), self.records, self.variant, out)
            return dict(zip(self.output_names, out))
        if out is not None:
            raise ValueError("out is for a (n_states, N) state only")
        shape = state.shape[1:]
        self._width(shape[-1] if shape else 1)
        flat = np.ascontiguousarray(state.reshape(state.shape[0], -1))
        lengths = np.ascontiguousarray(np.broadcast_to(np.asarray(length, dtype=float), shape).reshape(-1))
        out = np.empty((len(self.output_names), flat.shape[1]))
        self.physics.outputs(flat, lengths, self.records, self.variant, out)
        return dict(zip(self.output_names, out.reshape((len(self.output_names), *shape))))

    def total_force_series(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray,
                           dt: float) -> np.ndarray:
        """Total force [N], shape (T, N), from `state` (the first sample's) through T - 1
        steps of activation and length (T, N). Keeps no states: what fitting and sweeps
        need, without the memory of all T states. The muscles are shared out among the
        CPU cores."""
        state = np.ascontiguousarray(state, dtype=float)
        activation = np.ascontiguousarray(activation, dtype=float)
        length = np.ascontiguousarray(length, dtype=float)
        n = state.shape[1]
        self._width(n)
        dt = float(dt)
        decay = self._decay_for(dt)
        force = np.empty(activation.shape)
        threads = max(1, min(_threads(), n // MIN_MUSCLES_PER_THREAD))
        bounds = np.linspace(0, n, threads + 1).round().astype(int)

        def run(lo: int, hi: int) -> None:
            # Column views, not copies: a copy would be made while holding the GIL.
            shared = self.records.shape[0] == 1
            records = self.records if shared else self.records[lo:hi]
            self.physics.run(np.ascontiguousarray(state[:, lo:hi]), activation[:, lo:hi], length[:, lo:hi], dt,
                             records, decay if shared else decay[lo:hi], self.variant, force[:, lo:hi])

        if threads == 1:
            run(0, n)
        else:
            with ThreadPoolExecutor(threads) as pool:
                list(pool.map(run, bounds[:-1], bounds[1:]))
        return force

    def rest_guess(self, activation: np.ndarray, length: np.ndarray) -> np.ndarray:
        """A cheap state near equilibrium, used to start `initial_state`."""
        n = np.shape(length)[0]
        return self._each_muscle(lambda i, a, length, q: self.physics.rest_one(a, length, q, self.variant),
                                 n, activation, length)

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

    # ---- the continuous model ---------------------------------------------------------
    def consistent(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray,
                   length_rate: np.ndarray) -> np.ndarray:
        """`state` with its algebraic rows recomputed from the others, at musculotendon
        length `length` [m] changing at `length_rate` [m/s]."""
        return self._each_muscle(lambda i, a, length, rate, q: self.physics.consistent_one(
            tuple(state[:, i]), a, length, rate, q, self.variant), state.shape[1], activation, length, length_rate)

    def derivatives(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray,
                    length_rate: np.ndarray) -> np.ndarray:
        """The right-hand side d(state)/dt of the continuous model (SI per second) at
        `length` [m] changing at `length_rate` [m/s] (a damper in series turns the rate
        into force), for the offline reference integration with scipy (wfm_core.reference)."""
        return self._each_muscle(lambda i, a, length, rate, q: self.physics.rates_one(
            tuple(state[:, i]), a, length, rate, q, self.variant), state.shape[1], activation, length, length_rate)

    def _each_muscle(self, one, n: int, *inputs) -> np.ndarray:
        """(n_states, n): one(i, *inputs_i, record_i) for each muscle, each of `inputs` a
        value or one per muscle; called from Python (a few microseconds each: for what is
        not in the real-time loop)."""
        self._width(n)
        columns = [_per_muscle(x, n) for x in inputs]
        out = np.empty((self.n_states, n))
        shared = self.records.shape[0] == 1
        for i in range(n):
            out[:, i] = one(i, *(x[i] for x in columns), self.records[0 if shared else i])
        return out


def _threads() -> int:
    return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)


def _per_muscle(values, n: int) -> np.ndarray:
    """values as a contiguous float64 (n,) array; the common case (already one) costs a
    few attribute checks, where broadcasting would cost microseconds at every step."""
    if type(values) is np.ndarray and values.shape == (n,) and values.dtype == np.float64 \
            and values.flags.c_contiguous:
        return values
    if np.ndim(values) == 0:
        return np.full(n, float(values))
    return np.ascontiguousarray(np.broadcast_to(np.asarray(values, dtype=float), (n,)))
