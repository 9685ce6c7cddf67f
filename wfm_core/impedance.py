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
import math
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.signal import butter, csd, lfilter, welch

from wfm_core.driver import simulate_total_force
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


def muscle_count(model: MuscleModel) -> int:
    """How many muscles `model`'s per-muscle parameter values describe (1 when every value
    is a scalar: a model of one parameter set, at any number of muscles)."""
    sizes = {int(np.size(v)) for v in model.p.values() if np.ndim(v) > 0}
    if len(sizes) > 1:
        raise ValueError(f"per-muscle parameter values of {sorted(sizes)} muscles in one model")
    return sizes.pop() if sizes else 1


def _with_muscle_values(model: MuscleModel, pick) -> MuscleModel:
    """`model` with pick(values) for each per-muscle value (k,), scalars kept; a model of
    one parameter set is returned as it is (it serves any number of muscles)."""
    if all(np.ndim(v) == 0 for v in model.p.values()):
        return model
    k = muscle_count(model)
    return model.with_values({n: pick(np.broadcast_to(v, (k,))) if np.ndim(v) > 0 else v
                              for n, v in model.p.items()})


def repeat_muscles(model: MuscleModel, repeats: int) -> MuscleModel:
    """`model` with each of its muscles (`muscle_count`) repeated `repeats` times in a
    row: muscle i becomes muscles i * repeats ... (i + 1) * repeats - 1."""
    return _with_muscle_values(model, lambda v: np.repeat(v, repeats))


def take_muscles(model: MuscleModel, index: np.ndarray) -> MuscleModel:
    """`model` with only its muscles at `index`."""
    return _with_muscle_values(model, lambda v: v[index])


LENGTH_SCAN = np.linspace(-0.4, 1.0, 1401)  # optimal fiber lengths about the reference length
ACTIVATION_SCAN = np.linspace(0.0, 1.0, 201)
PEAK_TOLERANCE = 1e-9  # of the peak active force: what rounding cannot reach


def optimal_lengths(model: MuscleModel) -> np.ndarray:
    """Musculotendon length [m] of peak active isometric force (a scan of equilibria; the
    middle of the peak where it is flat), per muscle of `model` (`muscle_count`)."""
    k, n = muscle_count(model), LENGTH_SCAN.size
    scan = repeat_muscles(model, n)
    p = model.p
    ref = np.repeat(np.broadcast_to(p["reference_length"], (k,)), n)
    lengths = ref + np.tile(LENGTH_SCAN, k) * np.repeat(np.broadcast_to(p["optimal_fiber_length"], (k,)), n)
    active = scan.outputs(scan.initial_state(1.0, lengths), lengths)["total_force"]
    passive = scan.outputs(scan.initial_state(0.0, lengths), lengths)["total_force"]
    # A CE on the plateau of its force-length curve makes the same force over a range of
    # lengths, to rounding: the middle of the lengths within PEAK_TOLERANCE of the peak,
    # not the first, so that the length (and the impedance there) moves continuously with
    # the parameters instead of jumping across the plateau on a change of 1e-15.
    net = (active - passive).reshape(k, n)
    lengths = lengths.reshape(k, n)
    top = net >= net.max(axis=1, keepdims=True) - PEAK_TOLERANCE * np.abs(net).max(axis=1, keepdims=True)
    first, last = np.argmax(top, axis=1), n - 1 - np.argmax(top[:, ::-1], axis=1)
    rows = np.arange(k)
    return 0.5 * (lengths[rows, first] + lengths[rows, last])


def optimal_length(model: MuscleModel) -> float:
    """Musculotendon length [m] of peak active isometric force of a one-set model."""
    return float(optimal_lengths(model)[0])


def isometric_force_curves(model: MuscleModel, lengths: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Activation grid [1] (A,) and isometric force [N] (k, A) of each muscle of `model`
    at its own length of `lengths` [m] (k,)."""
    k, n = muscle_count(model), ACTIVATION_SCAN.size
    scan = repeat_muscles(model, n)
    at = np.repeat(np.broadcast_to(np.asarray(lengths, dtype=float), (k,)), n)
    activation = np.tile(ACTIVATION_SCAN, k)
    force = scan.outputs(scan.initial_state(activation, at), at)["total_force"]
    return ACTIVATION_SCAN, force.reshape(k, n)


def isometric_force_curve(model: MuscleModel, length: float) -> tuple[np.ndarray, np.ndarray]:
    """Activation [1] and isometric force [N] at `length` of a one-set model, on a grid
    of activations."""
    a, f = isometric_force_curves(model, np.array([length]))
    return a, f[0]


@dataclass(frozen=True)
class Response:
    """A perturbed run after its first SETTLE_S: time [s], length change [m], force [N]."""

    time: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    force: np.ndarray
    activation: float
    length_m: float


@dataclass(frozen=True)
class Responses:
    """Perturbed runs of k muscles at m mean forces each, after their first SETTLE_S: time
    [s] (T,), length change [m] and its rate [m/s] (T,), force [N] (T, k, m), and each
    run's activation [1] and length [m] (k, m)."""

    time: np.ndarray
    displacement: np.ndarray
    velocity: np.ndarray
    force: np.ndarray
    activation: np.ndarray
    length_m: np.ndarray

    def one(self, muscle: int, j: int) -> Response:
        return Response(self.time, self.displacement, self.velocity, self.force[:, muscle, j],
                        float(self.activation[muscle, j]), float(self.length_m[muscle, j]))


def perturbed_responses(model: MuscleModel, forces_N: np.ndarray, amplitude_m: float, bandwidth_hz: float,
                        seed: int = 0, lengths_m: np.ndarray | None = None,
                        curves: tuple[np.ndarray, np.ndarray] | None = None) -> Responses:
    """Each muscle of `model` (`muscle_count`: k) held at its optimal length (or its
    `lengths_m` [m], (k,), with `curves` its isometric force curves there,
    `isometric_force_curves`, when they are known already) at each mean force of
    `forces_N` [N] ((m,) or (k, m)) under the same perturbation, in one simulation of
    k m muscles: each run is its muscle's alone, as if simulated by itself. Every force
    must be one the muscle makes at that length."""
    k = muscle_count(model)
    lengths = optimal_lengths(model) if lengths_m is None else np.broadcast_to(np.asarray(lengths_m, float), (k,))
    grid_a, grid_f = isometric_force_curves(model, lengths) if curves is None else curves
    forces = np.broadcast_to(np.asarray(forces_N, dtype=float), (k, np.shape(forces_N)[-1])).copy()
    m = forces.shape[1]
    outside = (forces < grid_f[:, :1]) | (forces > grid_f[:, -1:])
    if outside.any():
        i, j = np.argwhere(outside)[0]
        raise ValueError(f"--force: {forces[i, j]:g} N is outside what the muscle makes at optimal length "
                         f"({grid_f[i, 0]:.3g} to {grid_f[i, -1]:.3g} N)")
    act = np.array([[np.interp(f, grid_f[i], grid_a) for f in forces[i]] for i in range(k)])
    t_noise, x_noise = perturbation(amplitude_m, bandwidth_hz, seed)
    t = np.arange(int(round(t_noise[-1] / DT)) + 1) * DT
    x = np.interp(t, t_noise, x_noise)  # the servo follows the 333 Hz samples linearly
    keep = t >= SETTLE_S
    first_kept = int(np.argmax(keep))
    runs = repeat_muscles(model, m)  # run (i, j) is muscle i * m + j
    length = np.repeat(lengths, m)[None, :] + x[:, None]
    slopes = [np.gradient(grid_f[i], grid_a) for i in range(k)]  # N per unit activation
    force = np.empty((t.size, k * m))
    target, act = forces.ravel(), act.ravel()
    open_runs = np.arange(k * m)
    # The perturbation shifts the mean force (the force-velocity and tendon curves are not
    # symmetric), so each run's activation is corrected until its perturbed mean is its
    # target; a run that got there is not simulated again.
    for _ in range(MEAN_FORCE_ITERATIONS):
        model_open = take_muscles(runs, open_runs)
        steady = np.broadcast_to(act[open_runs], (t.size, open_runs.size))  # each run's activation, held
        force[:, open_runs] = simulate_total_force(model_open, t, steady, length[:, open_runs])
        error = target[open_runs] - force[first_kept:, open_runs].mean(axis=0)
        done = np.abs(error) <= MEAN_FORCE_TOLERANCE * target[open_runs]
        for run, e in zip(open_runs[~done], error[~done]):
            i = run // m
            slope = np.interp(act[run], grid_a, slopes[i])
            act[run] = float(np.clip(act[run] + e / max(slope, 1e-9), 0.0, 1.0))
        open_runs = open_runs[~done]
        if not open_runs.size:
            break
    return Responses(t[keep], x[keep], np.gradient(x, t)[keep], force[first_kept:].reshape(-1, k, m),
                     act.reshape(k, m), np.repeat(lengths, m).reshape(k, m))


def perturbed_response(model: MuscleModel, force: float, amplitude_m: float, bandwidth_hz: float, seed: int = 0,
                       length_m: float | None = None,
                       curve: tuple[np.ndarray, np.ndarray] | None = None) -> Response:
    """`model` (one set) held at optimal length (or `length_m` [m], with `curve` its
    isometric force curve there, when they are known already) with the activation that
    makes a mean force of `force` [N] under the perturbation, and its response."""
    lengths = None if length_m is None else np.array([length_m])
    curves = None if curve is None else (curve[0], np.asarray(curve[1])[None, :])
    return perturbed_responses(model, np.array([force]), amplitude_m, bandwidth_hz, seed, lengths, curves).one(0, 0)


def spring_damper(r: Response) -> Impedance:
    """K, B and VAF of the spring-damper that best explains a perturbed response."""
    k, b, vaf = identify_spring_damper(r.displacement, r.velocity, r.force)
    return Impedance(k * 1e-3, b * 1e-3, vaf, float(r.force.mean()), r.activation, r.length_m)


def impedance(model: MuscleModel, force: float, amplitude_m: float, bandwidth_hz: float, seed: int = 0,
              length_m: float | None = None, curve: tuple[np.ndarray, np.ndarray] | None = None) -> Impedance:
    """K, B and VAF of `model` about a mean force `force` [N] at optimal length (or at
    `length_m` [m] with its isometric force curve `curve`, found already)."""
    return spring_damper(perturbed_response(model, force, amplitude_m, bandwidth_hz, seed, length_m, curve))


SEGMENT_S = 1.0  # Welch segments of the frequency response: 1 Hz resolution


def frequency_response(r: Response, bandwidth_hz: float) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies [Hz] up to 1.2 x the perturbation's bandwidth and gain [N/mm] of force
    over length, |P_xf / P_xx| (Welch estimates over SEGMENT_S segments), of a perturbed
    response, as Kirsch et al. 1994 Fig. 3 shows it."""
    freqs, gain = gain_spectrum(r.displacement, r.force, DT)
    band = freqs <= bandwidth_hz * 1.2
    return freqs[band], gain[band]


def gain_spectrum(displacement: np.ndarray, force: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies [Hz] above 0 and |P_xf / P_xx| [N/mm] of force [N] over displacement
    [m] sampled every dt [s] (Welch estimates over SEGMENT_S segments)."""
    fs = 1.0 / dt
    n = int(round(SEGMENT_S * fs))
    freqs, p_xf = csd(displacement, force, fs=fs, nperseg=n)
    _, p_xx = welch(displacement, fs=fs, nperseg=n)
    keep = freqs > 0.0
    return freqs[keep], np.abs(p_xf[keep] / p_xx[keep]) * 1e-3


def read_kirsch_curves(path: str | Path) -> dict[str, np.ndarray]:
    """The series of a Kirsch 1994 digitised file: {'Curve1': array (n, 2), ...}, read
    through the bounded reader; a malformed line is an error naming the file and the
    line (never its content)."""
    import io

    from wfm_core.safe_io import MAX_CONFIG_BYTES, read_text

    series: dict[str, list[list[float]]] = {}
    current = None
    try:
        rows = list(csv.reader(io.StringIO(read_text(path, MAX_CONFIG_BYTES), newline="")))
    except csv.Error as exc:
        raise ValueError(f"{path}: not CSV ({exc})") from None
    for line, row in enumerate(rows, start=1):
        if not row or not any(c.strip() for c in row):
            continue
        if len(row) != 2:
            raise ValueError(f"{path}: line {line}: expected two columns (x, y)")
        if row[0].strip() == "x":
            current = row[1].strip()
            if not current.startswith("Curve") or current in series:
                raise ValueError(f"{path}: line {line}: expected a header 'x,CurveN' naming a new series")
            series[current] = []
            continue
        if current is None:
            raise ValueError(f"{path}: line {line}: data before the first 'x,CurveN' header")
        try:
            point = [float(row[0]), float(row[1])]
        except ValueError:
            raise ValueError(f"{path}: line {line}: a value that is not a number") from None
        if not all(math.isfinite(v) for v in point):
            raise ValueError(f"{path}: line {line}: a value that is not finite")
        series[current].append(point)
    if not series or any(not points for points in series.values()):
        raise ValueError(f"{path}: no series of digitised points ('x,CurveN' then x,y rows)")
    return {k: np.array(v) for k, v in series.items()}


def kirsch_series(path: str | Path, name: str) -> np.ndarray:
    """One series (n, 2) of a Kirsch 1994 digitised file; a file without it is an error
    naming the file and the series."""
    series = read_kirsch_curves(path)
    if name not in series:
        raise ValueError(f"{path}: no series {name} (it has {', '.join(series) or 'none'})")
    return series[name]


SOLEUS = "Curve1"  # the soleus series of Fig. 12 (data/README.md)
KIRSCH_WINDOW_N = 0.75  # digitised points within this of a force are averaged [N]
KIRSCH_STIFFNESS = "fig_KirschBoskovRymer1994_Fig12_K.csv"
KIRSCH_DAMPING = "fig_KirschBoskovRymer1994_Fig12_D.csv"
# Kirsch et al. 1994 Fig. 12's perturbation (data/README.md).
KIRSCH_AMPLITUDE_M = 0.8e-3
KIRSCH_BANDWIDTH_HZ = 35.0


@dataclass(frozen=True)
class ImpedanceTargets:
    """Stiffness [N/mm] and damping [N s/mm] a model should show under a perturbation
    (amplitude [m], bandwidth [Hz]) at each mean force [N]: what `wfm fit` weighs beside
    the ramps (wfm_core.fitting)."""

    forces_N: tuple[float, ...]
    stiffness_N_per_mm: tuple[float, ...]
    damping_Ns_per_mm: tuple[float, ...]
    amplitude_m: float = KIRSCH_AMPLITUDE_M
    bandwidth_hz: float = KIRSCH_BANDWIDTH_HZ
    source: str = ""


def kirsch_targets(directory: str | Path, forces_N: Sequence[float]) -> ImpedanceTargets:
    """Kirsch et al. 1994 Fig. 12 (soleus) at `forces_N`: the mean of the digitised K and
    B points within KIRSCH_WINDOW_N of each force; a force with no point near it is an
    error naming it."""
    directory = Path(directory)
    k_data = kirsch_series(directory / KIRSCH_STIFFNESS, SOLEUS)
    b_data = kirsch_series(directory / KIRSCH_DAMPING, SOLEUS)
    if not forces_N:
        raise ValueError("impedance targets: give at least one force")
    stiffness, damping = [], []
    for force in forces_N:
        k, b = mean_near_force(k_data, force), mean_near_force(b_data, force)
        if k is None or b is None:
            raise ValueError(f"impedance targets: Kirsch 1994 Fig. 12 has no point within {KIRSCH_WINDOW_N:g} N "
                             f"of {force:g} N")
        stiffness.append(k)
        damping.append(b)
    return ImpedanceTargets(tuple(float(f) for f in forces_N), tuple(stiffness), tuple(damping),
                            source=f"Kirsch et al. 1994 Fig. 12 ({directory})")


def kirsch_stiffness_line(directory: str | Path) -> tuple[float, float]:
    """The least-squares line K = K_0 + beta F through Kirsch et al. 1994 Fig. 12's
    digitised soleus stiffness points: (K_0 [N/mm], beta [1/mm]). The whole muscle's
    stiffness grows about in proportion to its force; the stiffening series element
    (options.wfm_series_element = stiffening_tendon) takes K_0 and beta from it."""
    points = kirsch_series(Path(directory) / KIRSCH_STIFFNESS, SOLEUS)
    if points.shape[0] < 2 or np.ptp(points[:, 0]) <= 0.0:
        raise ValueError(f"{directory}: Kirsch 1994 Fig. 12 needs points at two forces or more for a line")
    slope, intercept = np.polyfit(points[:, 0], points[:, 1], 1)
    return float(intercept), float(slope)


def kirsch_damping_time_constant(directory: str | Path) -> float:
    """tau_d [s] of the least-squares B = tau_d (K_0 + beta F) through Kirsch et al. 1994
    Fig. 12's digitised soleus damping points, K_0 + beta F their stiffness line
    (kirsch_stiffness_line): B / K is about 8 ms at every force of the figure, and the
    damper across the stiffening series element (damped_viscoelastic_tendon) takes it."""
    intercept, slope = kirsch_stiffness_line(directory)
    points = kirsch_series(Path(directory) / KIRSCH_DAMPING, SOLEUS)
    stiffness = (intercept + slope * points[:, 0]) * 1e3  # N/m
    return float(points[:, 1] * 1e3 @ stiffness / (stiffness @ stiffness))


def mean_near_force(points: np.ndarray, force_N: float, window_N: float = KIRSCH_WINDOW_N) -> float | None:
    """The mean value [column 1] of the digitised (force [N], value) points within
    window_N of force_N, or None when there are none (Kirsch 1994 Fig. 12 gives K and B
    as scattered points, not at the forces a model is asked about)."""
    near = points[np.abs(points[:, 0] - force_N) <= window_N, 1]
    return float(near.mean()) if near.size else None


# ---- the comparisons with Kirsch et al. 1994, written once for the commands and the study
# Fig. 3's two series (data/README.md): (series, bandwidth [Hz], frequencies compared [Hz]).
FIG3_SERIES = (("Curve2", 15.0, (2.0, 5.0, 10.0, 15.0)), ("Curve1", 90.0, (2.0, 10.0, 30.0, 60.0, 90.0)))
FIG3_AMPLITUDE_M, FIG3_FORCE_N = 1.6e-3, 5.0
KIRSCH_GAIN = "fig_KirschBoskovRymer1994_Fig3_gain.csv"
FIG12_FORCES_N = (1.0, 2.0, 3.0, 5.0, 7.0, 9.0, 11.0)  # across Fig. 12's soleus points
# Kirsch et al. 1994 describe K falling with amplitude over 0.4-1.6 mm, widening with bandwidth.
AMPLITUDES_M = (0.4e-3, 0.8e-3, 1.2e-3, 1.6e-3)
BANDWIDTHS_HZ = (15.0, 35.0, 90.0)
AMPLITUDE_FORCE_N = 5.0


def fig12_rows(model: MuscleModel, directory: str | Path, forces_N: Sequence[float] = FIG12_FORCES_N,
               amplitude_m: float = KIRSCH_AMPLITUDE_M, bandwidth_hz: float = KIRSCH_BANDWIDTH_HZ,
               seed: int = 0) -> list[dict]:
    """Per mean force [N]: the model's K [N/mm], B [N s/mm] and VAF beside Kirsch Fig. 12's
    (None where no digitised point lies within KIRSCH_WINDOW_N); a force the model cannot
    hold at optimal length has `unreached` saying why instead of K, B and VAF."""
    k_data = kirsch_series(Path(directory) / KIRSCH_STIFFNESS, SOLEUS)
    b_data = kirsch_series(Path(directory) / KIRSCH_DAMPING, SOLEUS)
    rows = []
    for force in forces_N:
        row: dict = {"force_N": float(force), "kirsch_K_N_per_mm": mean_near_force(k_data, force),
                     "kirsch_B_Ns_per_mm": mean_near_force(b_data, force)}
        try:
            r = impedance(model, force, amplitude_m, bandwidth_hz, seed=seed)
        except ValueError as exc:  # below the passive force at optimal length, or above the peak
            rows.append({**row, "unreached": str(exc).removeprefix("--force: ")})
            continue
        rows.append({**row, "mean_force_N": r.mean_force_N, "K_N_per_mm": r.stiffness_N_per_mm,
                     "B_Ns_per_mm": r.damping_Ns_per_mm, "vaf": r.vaf})
    return rows


def amplitude_rows(model: MuscleModel, force_N: float = AMPLITUDE_FORCE_N,
                   amplitudes_m: Sequence[float] = AMPLITUDES_M, bandwidths_hz: Sequence[float] = BANDWIDTHS_HZ,
                   seed: int = 0) -> list[dict]:
    """K [N/mm], B [N s/mm] and VAF at `force_N` [N], optimal length, per bandwidth [Hz]
    and amplitude [m], with K over K at the first amplitude of the same band."""
    length = optimal_length(model)
    rows = []
    for band in bandwidths_hz:
        first = None
        for amplitude in amplitudes_m:
            r = impedance(model, force_N, amplitude, band, seed=seed, length_m=length)
            first = first or r.stiffness_N_per_mm
            rows.append({"bandwidth_hz": float(band), "amplitude_m": float(amplitude),
                         "K_N_per_mm": r.stiffness_N_per_mm, "K_over_first": r.stiffness_N_per_mm / first,
                         "B_Ns_per_mm": r.damping_Ns_per_mm, "vaf": r.vaf})
    return rows


def fig3_rows(model: MuscleModel, directory: str | Path, force_N: float = FIG3_FORCE_N,
              amplitude_m: float = FIG3_AMPLITUDE_M, seed: int = 0) -> list[dict]:
    """Per Fig. 3 band: the model's gain [N/mm] at Fig. 3's frequencies beside Kirsch's
    (digitised, interpolated), and the spring-damper K [N/mm] and B [N s/mm] of the run."""
    rows = []
    for curve, band, freqs in FIG3_SERIES:
        response = perturbed_response(model, force_N, amplitude_m, band, seed=seed)
        f_model, g_model = frequency_response(response, band)
        points = kirsch_series(Path(directory) / KIRSCH_GAIN, curve)
        kirsch = points[np.argsort(points[:, 0])]
        r = spring_damper(response)
        rows.append({"bandwidth_hz": band, "frequencies_hz": list(freqs),
                     "gain_N_per_mm": [float(np.interp(f, f_model, g_model)) for f in freqs],
                     "kirsch_gain_N_per_mm": [float(np.interp(f, kirsch[:, 0], kirsch[:, 1])) for f in freqs],
                     "K_N_per_mm": r.stiffness_N_per_mm, "B_Ns_per_mm": r.damping_Ns_per_mm})
    return rows


def impedance_summary(model: MuscleModel, directory: str | Path, seed: int = 0) -> dict:
    """Everything the study compares with Kirsch et al. 1994 for one model: Fig. 12's
    forces (fig12_rows), the amplitude and bandwidth trend at 5 N (amplitude_rows; None
    when the model cannot hold 5 N, with why) and Fig. 3's gains (fig3_rows)."""
    summary: dict = {"fig12": fig12_rows(model, directory, seed=seed)}
    try:
        summary["amplitude"] = amplitude_rows(model, seed=seed)
        summary["fig3"] = fig3_rows(model, directory, seed=seed)
    except ValueError as exc:
        summary.update(amplitude=None, fig3=None, unreached=str(exc).removeprefix("--force: "))
    return summary
