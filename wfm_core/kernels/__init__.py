"""Compiled (numba) per-muscle kernels of each model's real-time step and outputs.

Why compiled: a numpy call costs about a microsecond whatever the array size, and one
implicit step is some hundred array operations (bracket search and Newton iterations
included), so for N up to a few thousand muscles the numpy step is overhead, not
arithmetic (bench/bench_step.py measures both side by side). The kernels loop over the
muscles in compiled code with one scalar monotone solve each.

The numpy code in wfm_core.models (`reference_step`, `reference_outputs`) stays the
readable definition of every model and the path for anything not time-critical;
tests/test_kernels.py holds each kernel to its reference. WFM_KERNELS=numpy in the
environment makes every model use the reference path.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor

import numpy as np

from wfm_core.curves import ActiveForceLength

# A series run is split across the CPU cores (the kernels release the GIL) only when
# every thread gets at least this many muscles; below that, thread start-up dominates.
MIN_MUSCLES_PER_THREAD = 32

KERNELS_ENV = "WFM_KERNELS"


def kernels_enabled() -> bool:
    """True unless WFM_KERNELS=numpy; any value other than numpy/compiled is an error."""
    choice = os.environ.get(KERNELS_ENV, "compiled")
    if choice not in ("compiled", "numpy"):
        raise ValueError(f"{KERNELS_ENV}={choice!r}: use 'compiled' or 'numpy'")
    return choice == "compiled"


def pack_parameters(names: Sequence[str], values: Mapping[str, float | np.ndarray]) -> np.ndarray:
    """Parameters as a (M, len(names)) float array, row c for muscle c: M = 1 when
    every value is a scalar (all muscles read row 0), else the number of muscles (a
    scalar is repeated down its column). A muscle's values are contiguous, so a step
    reads one or two cache lines of parameters, not one per parameter."""
    columns = [np.atleast_1d(np.asarray(values[name], dtype=float)) for name in names]
    width = max(col.size for col in columns)
    for name, col in zip(names, columns):
        if col.ndim != 1 or col.size not in (1, width):
            raise ValueError(f"parameter {name}: {col.size} values where 1 or {width} (one per muscle) are expected")
    packed = np.empty((width, len(names)))
    for k, col in enumerate(columns):
        packed[:, k] = col
    return packed


def active_fl_coefficients(fl: ActiveForceLength) -> np.ndarray:
    """The active force-length curve as the kernels read it (kernels.curves)."""
    return np.array([fl.half_width, *fl.corners, *fl.slope_changes], dtype=float)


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


class CompiledPath:
    """A model's compiled `step` and `outputs`, bound to its packed parameters.

    `kernel` is the model's kernel module: step(state, activation, length, dt, params,
    curve, decay, *flags, out), outputs(state, length, params, curve, *flags, out) and
    run(state, activation, length, dt, params, curve, flags, force) (the total force of
    a whole series), filling `out` in place; params is
    `pack_parameters`' array for kernel.PARAMETERS, curve `active_fl_coefficients`',
    decay the exp(-dt / tau) of kernel.DECAY_ROWS, cached per dt.
    """

    def __init__(self, kernel, params: np.ndarray, curve: np.ndarray, n_outputs: int,
                 flags: tuple[int, ...] = ()):
        self._step, self._outputs, self._run = kernel.step, kernel.outputs, kernel.run
        self._decay_rows = kernel.DECAY_ROWS
        self._decay_dt, self._decay = None, None
        self.params, self.curve, self.n_outputs, self.flags = params, curve, n_outputs, flags

    def _decay_for(self, dt: float) -> np.ndarray:
        if dt != self._decay_dt:
            from wfm_core.kernels.curves import decay_factors

            self._decay, self._decay_dt = decay_factors(self.params, self._decay_rows, dt), dt
        return self._decay

    def _check_width(self, n: int) -> None:
        width = self.params.shape[0]
        if width > 1 and n != width:
            raise ValueError(f"{n} muscles, but per-muscle parameters have {width} values")

    def step(self, state: np.ndarray, activation, length, dt: float) -> np.ndarray:
        if not (type(state) is np.ndarray and state.dtype == np.float64 and state.flags.c_contiguous):
            state = np.ascontiguousarray(state, dtype=float)
        n = state.shape[1]
        self._check_width(n)
        out = np.empty_like(state)
        dt = float(dt)
        self._step(state, _per_muscle(activation, n), _per_muscle(length, n), dt,
                   self.params, self.curve, self._decay_for(dt), *self.flags, out)
        return out

    def total_force_series(self, state: np.ndarray, activation: np.ndarray, length: np.ndarray,
                           dt: float) -> np.ndarray:
        """Total force [N], (T, N), of T - 1 steps from `state` through activation and
        length (T, N); the muscles are shared out among the CPU cores."""
        state = np.ascontiguousarray(state, dtype=float)
        activation = np.ascontiguousarray(activation, dtype=float)
        length = np.ascontiguousarray(length, dtype=float)
        n = state.shape[1]
        self._check_width(n)
        force = np.empty(activation.shape)
        threads = max(1, min(_threads(), n // MIN_MUSCLES_PER_THREAD))
        bounds = np.linspace(0, n, threads + 1).round().astype(int)

        def run(lo: int, hi: int) -> None:
            # Column views, not copies: a copy would be made while holding the GIL.
            params = self.params if self.params.shape[0] == 1 else self.params[lo:hi]
            self._run(np.ascontiguousarray(state[:, lo:hi]), activation[:, lo:hi], length[:, lo:hi], float(dt),
                      params, self.curve, self.flags, force[:, lo:hi])

        if threads == 1:
            run(0, n)
        else:
            with ThreadPoolExecutor(threads) as pool:
                list(pool.map(run, bounds[:-1], bounds[1:]))
        return force

    def outputs(self, state: np.ndarray, length) -> np.ndarray:
        """(n_outputs, *state.shape[1:]) forces [N]; the last axis is the muscle."""
        state = np.asarray(state, dtype=float)
        if state.ndim == 2 and state.flags.c_contiguous:  # the real-time case: one row per state
            n = state.shape[1]
            self._check_width(n)
            out = np.empty((self.n_outputs, n))
            self._outputs(state, _per_muscle(length, n), self.params, self.curve, *self.flags, out)
            return out
        shape = state.shape[1:]
        self._check_width(shape[-1] if shape else 1)
        flat = np.ascontiguousarray(state.reshape(state.shape[0], -1))
        lengths = np.ascontiguousarray(np.broadcast_to(np.asarray(length, dtype=float), shape).reshape(-1))
        out = np.empty((self.n_outputs, flat.shape[1]))
        self._outputs(flat, lengths, self.params, self.curve, *self.flags, out)
        return out.reshape((self.n_outputs, *shape))
