"""The one protocol driver: runs any protocol (or any input series) on any model.

`simulate` steps a model through given input series at a fixed dt, N muscles at once.
`run_protocol` turns a protocol's trials into input series, runs all trials together
as N muscles of one vectorised simulation, and cuts the result back into trials.
The real-time path is dt = 1 ms; the accurate offline path is the same implicit
stepper at a finer dt (first-order convergence, see tests/core/models/test_convergence.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from wfm_core.models.base import MuscleModel
from wfm_core.protocols import Protocol, Trial

REALTIME_DT = 1e-3  # s


@dataclass(frozen=True)
class Simulation:
    """Time series of one simulation. Arrays are (T,) for time and (T, N) otherwise."""

    time: np.ndarray  # s
    activation: np.ndarray  # commanded activation, 1
    length: np.ndarray  # musculotendon length, m
    state: np.ndarray  # (T, n_states, N), model.state_names
    outputs: dict[str, np.ndarray]  # N


@dataclass(frozen=True)
class TrialRun:
    """One trial of a protocol run: inputs and every model output, 1-D over time."""

    trial: Trial
    time: np.ndarray  # s
    activation: np.ndarray  # 1
    length: np.ndarray  # m
    velocity: np.ndarray  # m/s, lengthening positive
    outputs: dict[str, np.ndarray]  # N
    state: np.ndarray  # (T, n_states), the model's state_names

    def state_of(self, model: MuscleModel, name: str) -> np.ndarray:
        return self.state[:, model.state_index(name)]


def _check_inputs(time: np.ndarray, activation: np.ndarray, length: np.ndarray) -> float:
    if time.ndim != 1 or time.size < 2:
        raise ValueError("time must be a 1-D array of at least two samples [s]")
    dts = np.diff(time)
    dt = float(dts.mean())
    if not (dt > 0 and np.allclose(dts, dt, rtol=1e-6, atol=1e-12)):
        raise ValueError("time must be uniformly spaced and increasing [s]")
    if activation.shape != length.shape or activation.shape[0] != time.size:
        raise ValueError("activation and length must both be (T,) or (T, N) with T = len(time)")
    if activation.size == 0:
        raise ValueError("activation and length have no columns: N must be at least one muscle")
    # Two reductions per array settle the common case (a sweep's inputs are 9 million
    # values): min and max are NaN if any value is, so every bad case fails these tests.
    a_lo, a_hi, l_lo, l_hi = activation.min(), activation.max(), length.min(), length.max()
    if 0.0 <= a_lo and a_hi <= 1.0 and l_lo > 0.0 and np.isfinite(l_hi):
        return dt
    for name, arr in (("activation", activation), ("length", length)):
        if not np.isfinite(arr).all():
            raise ValueError(f"{name} contains NaN or inf")
    if not (0.0 <= a_lo and a_hi <= 1.0):
        raise ValueError("activation must lie in [0, 1]")
    raise ValueError("length must be positive [m]")


def _series(time, activation, length) -> tuple[np.ndarray, np.ndarray, np.ndarray, float]:
    """Inputs as float arrays, (T,) series as one muscle (T, 1), checked; and dt [s]."""
    time = np.asarray(time, dtype=float)
    activation = np.asarray(activation, dtype=float)
    length = np.asarray(length, dtype=float)
    if activation.ndim == 1:
        activation, length = activation[:, None], length[:, None]
    return time, activation, length, _check_inputs(time, activation, length)


def simulate(model: MuscleModel, time: np.ndarray, activation: np.ndarray, length: np.ndarray) -> Simulation:
    """Run `model` from equilibrium at the first inputs through the whole series.

    time [s] (T,), activation [1] and length [m] (T,) or (T, N).
    """
    time, activation, length, dt = _series(time, activation, length)
    n_steps, n = activation.shape
    if n_steps * n > MAX_MUSCLE_SAMPLES:
        raise ValueError(f"{n_steps:,} samples of {n} muscles: at most {MAX_MUSCLE_SAMPLES:,} muscle-samples are "
                         "held (use simulate_total_force, or fewer samples)")
    states = np.empty((n_steps, model.n_states, n))
    state = model.initial_state(activation[0], length[0])
    states[0] = state
    for i in range(1, n_steps):
        state = model.step(state, activation[i], length[i], dt)
        states[i] = state
    # Outputs are pure functions of state and length: one vectorised call for all steps
    # (rows of shape (T, N), so per-muscle parameter arrays broadcast along N).
    outputs = model.outputs(states.transpose(1, 0, 2), length)
    return Simulation(time, activation, length, states, outputs)


def simulate_total_force(model: MuscleModel, time: np.ndarray, activation: np.ndarray,
                         length: np.ndarray) -> np.ndarray:
    """Total force [N], (T, N), of the same run as `simulate`, keeping nothing else: the
    fit's and the sweep's path (a sweep of 600 muscles over 15 s would otherwise hold
    360 MB of states). Compiled models run the series in one call per CPU core."""
    time, activation, length, dt = _series(time, activation, length)
    state = model.initial_state(activation[0], length[0])
    return model.total_force_series(state, activation, length, dt)


# The most samples one trial may take (10^4 s at 1 ms): a protocol or step that would
# need more (a trial of 1e9 s, --dt 1e-12) is refused before anything is allocated.
MAX_SAMPLES_PER_TRIAL = 10_000_000
# The most muscle-samples a simulation may hold (its states are some 60 bytes each).
MAX_MUSCLE_SAMPLES = 20_000_000


def sample_count(duration: float, dt: float, what: str) -> int:
    """Samples of a run of `duration` [s] at step `dt` [s], refusing absurd ones."""
    if not (np.isfinite(dt) and dt > 0):
        raise ValueError(f"{what}: the step must be a positive number of seconds")
    n = duration / dt + 1
    if not n <= MAX_SAMPLES_PER_TRIAL:
        raise ValueError(f"{what}: {duration:g} s at a step of {dt:g} s is {n:.3g} samples; at most "
                         f"{MAX_SAMPLES_PER_TRIAL:,} are run (a longer step or a shorter trial)")
    return int(round(duration / dt)) + 1


def check_lengths(model: MuscleModel, length: np.ndarray, what: str) -> None:
    """Refuse musculotendon lengths [m] the model's step would clamp (its envelope)."""
    lo = float(np.min(model.length_envelope()[0]))
    hi = float(np.max(model.length_envelope()[1]))
    if not (length.min() >= lo and length.max() <= hi):
        raise ValueError(f"{what}: lengths from {length.min() * 1e3:.6g} to {length.max() * 1e3:.6g} mm leave the "
                         f"model's range of {lo * 1e3:.6g} to {hi * 1e3:.6g} mm (0.05 to 20 reference lengths)")


# The sampled inputs of one trial: time [s], activation [1], length [m], velocity [m/s].
Series = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
TrialInputs = tuple[Trial, np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def trial_inputs(trial: Trial, reference_length: float, dt: float) -> Series:
    """Sampled time [s], activation [1], length [m], velocity [m/s] of one trial."""
    n = sample_count(trial.duration, dt, f"trial {trial.id}")
    t = np.arange(n) * dt
    return t, trial.activation(t), reference_length + trial.length_change(t), trial.velocity(t)


def run_protocol(model: MuscleModel, protocol: Protocol, dt: float = REALTIME_DT,
                 trial_ids: list[str] | None = None) -> list[TrialRun]:
    """Run the protocol's trials (all, or those named) on `model` at step dt [s]."""
    trials = [protocol.trial(i) for i in trial_ids] if trial_ids else list(protocol.trials)
    ref = float(np.mean(model.p["reference_length"]))
    inputs: list[TrialInputs] = [(tr, *trial_inputs(tr, ref, dt)) for tr in trials]
    for tr, _t, _a, length, _v in inputs:
        check_lengths(model, length, f"{protocol.source_path}: trial {tr.id}")
    return run_inputs(model, inputs)


def run_inputs(model: MuscleModel, inputs: list[TrialInputs]) -> list[TrialRun]:
    """Run trials given as (trial, time [s], activation [1], length [m], velocity [m/s])
    series on one time step, side by side as N muscles of one vectorised simulation;
    shorter trials hold their last input until the longest ends and are cut back."""
    dt = float(inputs[0][1][1] - inputs[0][1][0])
    n_steps = max(len(t) for _, t, *_ in inputs)
    time = np.arange(n_steps) * dt
    act = np.empty((n_steps, len(inputs)))
    length = np.empty((n_steps, len(inputs)))
    for j, (_, t, a, ln, _v) in enumerate(inputs):
        act[:, j] = np.concatenate([a, np.full(n_steps - len(t), a[-1])])
        length[:, j] = np.concatenate([ln, np.full(n_steps - len(t), ln[-1])])
    sim = simulate(model, time, act, length)
    runs = []
    for j, (tr, t, a, ln, v) in enumerate(inputs):
        k = len(t)
        outputs = {name: s[:k, j].copy() for name, s in sim.outputs.items()}
        runs.append(TrialRun(tr, t, a, ln, v, outputs, sim.state[:k, :, j].copy()))
    return runs
