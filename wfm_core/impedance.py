"""Muscle impedance under small random length perturbations (Kirsch, Boskov & Rymer
1994): the stiffness K and damping B of the spring-damper that best explains the force
response, and the variance it accounts for.

Protocol (their Methods, as summarised in data/README.md): Gaussian white
noise sampled at 333 Hz, low-passed by a 2nd-order Butterworth filter to the bandwidth,
scaled to the amplitude (here: the peak |length change|), applied about a constant mean
force at optimal length. The activation that holds the mean force is found first; the
first second of the response (the model settling onto the perturbation) is discarded.
"""

from __future__ import annotations

import csv
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.signal import butter, lfilter

from wfm_core.driver import simulate
from wfm_core.models.base import MuscleModel

NOISE_RATE_HZ = 333.0
DURATION_S = 6.0
SETTLE_S = 1.0
DT = 5e-4  # s: 6 steps per noise sample
MEAN_FORCE_TOLERANCE = 0.01  # of the target mean force
MEAN_FORCE_ITERATIONS = 5


@dataclass(frozen=True)
class Impedance:
    stiffness_N_per_mm: float
    damping_Ns_per_mm: float
    vaf: float  # variance accounted for, 0..1
    mean_force_N: float
    activation: float
    length_m: float


def identify_spring_damper(displacement: np.ndarray, velocity: np.ndarray, force: np.ndarray
                           ) -> tuple[float, float, float]:
    """Least-squares K [N/m], B [N s/m] of force - mean = K (x - mean) + B v, and the VAF."""
    x = displacement - displacement.mean()
    f = force - force.mean()
    design = np.column_stack([x, velocity - velocity.mean()])
    (k, b), *_ = np.linalg.lstsq(design, f, rcond=None)
    residual = f - design @ np.array([k, b])
    return float(k), float(b), float(1.0 - residual.var() / f.var())


def perturbation(amplitude_m: float, bandwidth_hz: float, seed: int = 0) -> tuple[np.ndarray, np.ndarray]:
    """Time [s] and length change [m] of the band-limited noise, sampled at 333 Hz."""
    if not 0.0 < bandwidth_hz < NOISE_RATE_HZ / 2:
        raise ValueError(f"--bandwidth: must lie in (0, {NOISE_RATE_HZ / 2:g}) Hz, got {bandwidth_hz:g}")
    if not amplitude_m > 0:
        raise ValueError("--amplitude: must be positive")
    n = int(DURATION_S * NOISE_RATE_HZ) + 1
    noise = np.random.default_rng(seed).standard_normal(n)
    b, a = butter(2, bandwidth_hz, fs=NOISE_RATE_HZ)
    shaped = lfilter(b, a, noise)
    shaped *= amplitude_m / np.abs(shaped).max()
    return np.arange(n) / NOISE_RATE_HZ, shaped


def optimal_length(model: MuscleModel) -> float:
    """Musculotendon length [m] of peak active isometric force (a scan of equilibria)."""
    p = model.p
    lengths = p["reference_length"] + np.linspace(-0.4, 1.0, 1401) * p["optimal_fiber_length"]
    active = model.outputs(model.initial_state(1.0, lengths), lengths)["total_force"]
    passive = model.outputs(model.initial_state(0.0, lengths), lengths)["total_force"]
    return float(lengths[np.argmax(active - passive)])


def isometric_force_curve(model: MuscleModel, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Activation [1] and isometric force [N] at `length`, on a grid of activations."""
    a = np.linspace(0.0, 1.0, 201)
    lengths = np.full(a.size, length)
    return a, model.outputs(model.initial_state(a, lengths), lengths)["total_force"]


def activation_for_force(model: MuscleModel, length: float, force: float) -> float:
    """Activation [1] whose isometric force at `length` is `force` [N] (interpolated scan)."""
    a, f = isometric_force_curve(model, length)
    if not f[0] <= force <= f[-1]:
        raise ValueError(f"--force: {force:g} N is outside what the muscle makes at optimal length "
                         f"({f[0]:.3g} to {f[-1]:.3g} N)")
    return float(np.interp(force, f, a))


def impedance(model: MuscleModel, force: float, amplitude_m: float, bandwidth_hz: float, seed: int = 0
              ) -> Impedance:
    """K, B and VAF of `model` about a mean force `force` [N] at optimal length."""
    length0 = optimal_length(model)
    act = activation_for_force(model, length0, force)
    t_noise, x_noise = perturbation(amplitude_m, bandwidth_hz, seed)
    t = np.arange(int(round(t_noise[-1] / DT)) + 1) * DT
    x = np.interp(t, t_noise, x_noise)  # the servo follows the 333 Hz samples linearly
    keep = t >= SETTLE_S
    # The perturbation shifts the mean force (the force-velocity and tendon curves are not
    # symmetric), so the activation is corrected until the perturbed mean is the target.
    grid_a, grid_f = isometric_force_curve(model, length0)
    for _ in range(MEAN_FORCE_ITERATIONS):
        f = simulate(model, t, np.full(t.size, act), length0 + x).outputs["total_force"][:, 0]
        error = force - f[keep].mean()
        if abs(error) <= MEAN_FORCE_TOLERANCE * force:
            break
        slope = np.interp(act, grid_a, np.gradient(grid_f, grid_a))  # N per unit activation
        act = float(np.clip(act + error / max(slope, 1e-9), 0.0, 1.0))
    k, b, vaf = identify_spring_damper(x[keep], np.gradient(x, t)[keep], f[keep])
    return Impedance(k * 1e-3, b * 1e-3, vaf, float(f[keep].mean()), act, length0)


def read_kirsch_curves(path: str | Path) -> dict[str, np.ndarray]:
    """The series of a Kirsch 1994 digitised file: {'Curve1': array (n, 2), ...}."""
    series: dict[str, list[list[float]]] = {}
    current = None
    with open(path, newline="", encoding="utf-8") as fh:
        for row in csv.reader(fh):
            if not row or not any(c.strip() for c in row):
                continue
            if row[0].strip() == "x":
                current = row[1].strip()
                series[current] = []
                continue
            if current is None:
                raise ValueError(f"{path}: data before the first 'x,CurveN' header")
            series[current].append([float(row[0]), float(row[1])])
    return {k: np.array(v) for k, v in series.items()}


KIRSCH_WINDOW_N = 0.75  # digitised points within this of a force are averaged [N]


def mean_near_force(points: np.ndarray, force_N: float, window_N: float = KIRSCH_WINDOW_N) -> float | None:
    """The mean value [column 1] of the digitised (force [N], value) points within
    window_N of force_N, or None when there are none (Kirsch 1994 Fig. 12 gives K and B
    as scattered points, not at the forces a model is asked about)."""
    near = points[np.abs(points[:, 0] - force_N) <= window_N, 1]
    return float(near.mean()) if near.size else None
