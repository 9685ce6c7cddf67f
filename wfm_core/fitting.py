"""Fit a model's free parameters (those marked `fit: true` in its parameter set, within
their bounds) to measured trials, all at once, with scipy.optimize.least_squares.

Residuals are simulated minus measured force [N] at every measured sample of every
trial (active stretches, isometric and passive trials alike). With impedance targets
(`impedance.ImpedanceTargets`, Kirsch 1994 Fig. 12) the objective is joint: beside
them, for each target force, the relative errors of the model's stiffness K and
damping B under the targets' perturbation, each multiplied by w sqrt(n / (2 m)) N, with
n the number of force samples, m the number of target forces and w the weight. So at
weight 1, a relative impedance error e on every target costs as much as an RMS force
error of e newtons on every sample (25 % as much as 0.25 N, about a quarter of what a
fitted WFM leaves on these recordings). A target force the muscle cannot hold at
optimal length (below its passive force there, or above its peak) is measured at the
nearest force it can hold, and the relative shortfall is a third error of that target,
scaled alike: the fit is pushed towards muscles that reach every target. Every
parameter vector's perturbations at every target force are one batched simulation. In a
per-session fit the impedance is the set's own, each per-session parameter at the
sessions' mean (Kirsch's muscle is none of the sessions). Parameters are searched
in [0, 1] per parameter (log-scaled where the bounds span more than a factor of 20), so
one step size suits them all. The finite-difference Jacobian is evaluated in one
vectorised simulation: every perturbed parameter set is a muscle of its own, next to
the others (`overrides` arrays).

Every fit runs to scipy's own stopping rule (FTOL, XTOL, GTOL) within a budget of
residual evaluations far beyond what a start needs here (DEFAULT_MAX_EVALUATIONS), and
says whether it got there (`Convergence`: scipy's status, the first-order optimality,
the parameters that end on a bound). `multistart_fit` runs it from several starts (the
set's own values, then a Latin hypercube over the declared bounds in the search
coordinates, `start_points`) as tasks on the Dask cluster of wfm_core.cluster; the
lowest cost wins, ties to the earlier start, so the result is the same on any number of
workers. `measured_first_fit` fits what the isometric and passive trials decide to
them alone first, then the rest with those held. Deterministic throughout: seeded
starts, fixed step sizes.
"""

from __future__ import annotations

import sys
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import TextIO

import numpy as np
from scipy.optimize import least_squares

from wfm_core.driver import REALTIME_DT, sample_count, simulate_total_force
from wfm_core.evaluation import Experiment, measured_length_change
from wfm_core.impedance import (
    ImpedanceTargets,
    isometric_force_curves,
    optimal_lengths,
    perturbed_responses,
    spring_damper,
)
from wfm_core.models import make_model
from wfm_core.parameters import Parameter, ParameterSet, session_values
from wfm_core.progress import progress as progress_bar

JACOBIAN_STEP = 1e-3  # in the [0, 1] search coordinates
LOG_SCALE_RATIO = 20.0
# scipy.optimize.least_squares' stopping rule: relative change of the cost (ftol), step
# size in the [0, 1] coordinates (xtol), scaled gradient (gtol).
FTOL, XTOL, GTOL = 1e-8, 1e-6, 1e-8
# Residual evaluations a start may take. Starts on the Herzog & Leonard recordings reach
# the stopping rule within 15-60 (docs/validation.md); a fit that uses this budget up
# has not converged, and says so.
DEFAULT_MAX_EVALUATIONS = 500
DEFAULT_STARTS = 16
# A parameter whose search coordinate ends within this share of its range of 0 or 1
# sits on its bound: within 1 %, the data push it there and the bound, not the data,
# decides its value.
AT_BOUND = 0.01
# Starts whose cost is within this share of the best reached the same minimum.
SAME_MINIMUM = 1e-4
# Starts within this share of the best cost fit the data as well as it, to what the data
# can tell; a parameter they spread over more than UNIDENTIFIED_SPREAD of its range (in
# the search coordinate) is not decided by the data.
NEAR_BEST = 0.01
UNIDENTIFIED_SPREAD = 0.1
# A parameter fitted once per session (`fit(per_session=...)`) is searched as one
# coordinate per data file, labelled NAME@FILE_NAME: a session is named by its file's
# name (the fitted set's `fitted.sessions` keys).
SESSION_MARK = "@"


def session_label(name: str, file: str) -> str:
    return f"{name}{SESSION_MARK}{file}"


def split_label(label: str) -> tuple[str, str | None]:
    """(parameter name, data file name) of a search label; the file is None for a parameter
    the sessions share. Parameter names never hold SESSION_MARK, so the first one splits."""
    name, mark, file = label.partition(SESSION_MARK)
    return name, (file if mark else None)


def search_labels(free: Sequence[str], per_session: Sequence[str], experiments: Sequence[Experiment]) -> list[str]:
    """The fit's search coordinates, in the free parameters' order: a shared one as its
    name, one of `per_session` as one label per data file of `experiments` (in the
    files' order). So with one file the coordinates are the shared fit's, in its order,
    and the fit is the same. Each of `per_session` must be free; two files with one name
    would be one session's name for two recordings, and are refused."""
    not_free = [n for n in per_session if n not in free]
    if not_free:
        raise ValueError(f"per-session parameters must be free (fit: true) in the set: {', '.join(not_free)}")
    files = list(dict.fromkeys(e.file for e in experiments))
    names = list(dict.fromkeys(Path(f).name for f in files))
    if per_session and len(names) < len(files):
        raise ValueError(f"per-session fit: two data files share a file name ({', '.join(files)}); a session is "
                         "named by its file's name")
    return [label for n in free for label in ([session_label(n, f) for f in names] if n in per_session else [n])]


def assemble(params: ParameterSet, values: dict[str, float]) -> tuple[ParameterSet, dict[str, dict[str, float]]]:
    """The set of a fit's search values [SI, by label], and its sessions' own values
    ({file name: {name: SI value}}, empty without per-session parameters). A per-session
    parameter's value in the set is the mean over the sessions: what a session not yet
    calibrated starts from."""
    shared = {n: v for n, v in values.items() if split_label(n)[1] is None}
    sessions: dict[str, dict[str, float]] = {}
    for label, v in values.items():
        name, file = split_label(label)
        if file is not None:
            sessions.setdefault(file, {})[name] = float(v)
    names = {n for own in sessions.values() for n in own}
    means = {n: float(np.mean([own[n] for own in sessions.values()])) for n in names}
    return params.with_values(**shared, **means), sessions


@dataclass(frozen=True)
class Coordinate:
    """Maps one parameter's SI value to the search interval [0, 1] and back."""

    param: Parameter

    @property
    def logarithmic(self) -> bool:
        return self.param.lower > 0 and self.param.upper / self.param.lower > LOG_SCALE_RATIO

    def to_unit(self, value: float) -> float:
        lo, hi = self.param.lower, self.param.upper
        if self.logarithmic:
            return float(np.log(value / lo) / np.log(hi / lo))
        return float((value - lo) / (hi - lo))

    def from_unit(self, x: np.ndarray) -> np.ndarray:
        lo, hi = self.param.lower, self.param.upper
        x = np.clip(x, 0.0, 1.0)
        return lo * (hi / lo) ** x if self.logarithmic else lo + x * (hi - lo)


def _sides(coordinates) -> dict[str, str]:
    """{name: "lower" | "upper"} of the (name, search coordinate) pairs within AT_BOUND
    of a bound."""
    return {n: ("lower" if x <= AT_BOUND else "upper") for n, x in coordinates if x <= AT_BOUND or x >= 1.0 - AT_BOUND}


def bounds_reached(params: ParameterSet, names: Sequence[str]) -> dict[str, str]:
    """The parameters of `names` whose value in `params` sits on a bound (AT_BOUND, in
    the search coordinate the fit moves them in), and which bound."""
    return _sides((n, Coordinate(params[n]).to_unit(params.si(n))) for n in names)


@dataclass(frozen=True)
class Convergence:
    """How one start of a fit ended."""

    converged: bool  # scipy's stopping rule was met (not the budget)
    status: int  # least_squares' status: 0 budget used up, 1 gtol, 2 ftol, 3 xtol, 4 ftol and xtol
    message: str
    optimality: float  # first-order optimality (scaled gradient, inf-norm) in the search coordinates
    at_bounds: dict[str, str]  # parameter -> "lower" or "upper", those that end on a bound

    def record(self) -> dict:
        return {"converged": self.converged, "status": self.status, "message": self.message,
                "first_order_optimality": float(f"{self.optimality:.6g}"), "at_bounds": dict(self.at_bounds)}


@dataclass(frozen=True)
class Starts:
    """A multi-start fit: where each start ended."""

    design: str
    seed: int
    costs: tuple[float | None, ...]  # 0.5 * sum of squares [N^2] per start; None: the start failed
    converged: tuple[bool, ...]
    failures: tuple[str, ...]  # why each failed start failed ("" for the others)
    best: int  # index of the start that won
    # Over the starts within NEAR_BEST of the best cost, per free parameter: the lowest
    # and highest value (SI) and their distance as a share of its range (search coordinate).
    spread: dict[str, tuple[float, float, float]] | None = None

    def record(self) -> dict:
        best = self.costs[self.best]
        same = sum(1 for c in self.costs if c is not None and best is not None and c <= best * (1 + SAME_MINIMUM))
        return {"starts": len(self.costs), "design": self.design, "seed": self.seed, "best_start": self.best,
                "starts_converged": sum(self.converged), "starts_failed": sum(1 for c in self.costs if c is None),
                "starts_at_best": same,
                "start_costs_N2": [None if c is None else float(f"{c:.9g}") for c in self.costs],
                **({"failures": {str(i): f for i, f in enumerate(self.failures) if f}} if any(self.failures) else {}),
                **({} if self.spread is None else self._spread_record())}

    def _spread_record(self) -> dict:
        assert self.spread is not None
        best = self.costs[self.best]
        near = sum(1 for c in self.costs if c is not None and best is not None and c <= best * (1 + NEAR_BEST))
        return {"starts_within_1_percent_of_best": near,
                "spread_within_1_percent_of_best": {n: {"low": float(f"{lo:.6g}"), "high": float(f"{hi:.6g}"),
                                                        "share_of_range": round(share, 4)}
                                                    for n, (lo, hi, share) in self.spread.items()},
                "unidentified": [n for n, (_, _, share) in self.spread.items() if share > UNIDENTIFIED_SPREAD]}


@dataclass(frozen=True)
class FitResult:
    params: ParameterSet
    cost: float  # 0.5 * sum of squared residuals [N^2]
    rms_N: float
    evaluations: int  # residual evaluations (the budget `max_evaluations` counts these)
    message: str
    jacobians: int = 0  # finite-difference Jacobians (one batched simulation each, not budgeted)
    # With impedance targets: per target force, the fitted model's K [N/mm] and B [N s/mm].
    impedance: dict | None = None
    convergence: Convergence | None = None
    starts: Starts | None = None
    values: dict[str, float] | None = None  # the search values [SI] by label (`search_labels`)
    # per data file name, its per-session parameters' own values [SI]; empty when none
    sessions: dict[str, dict[str, float]] = field(default_factory=dict)
    # A measured-first fit (`measured_first_fit`): its first stage (parameters, trials, rms, convergence).
    first_stage: dict | None = None

    @property
    def converged(self) -> bool:
        return self.convergence is not None and self.convergence.converged

    def record(self) -> dict:
        """The convergence record a fitted set and `evaluate --json` carry."""
        out = {"evaluations": self.evaluations, "jacobians": self.jacobians}
        if self.convergence is not None:
            out = {**self.convergence.record(), **out}
        out.update(self.starts.record() if self.starts is not None else {"starts": 1})
        return out


class BatchedSimulator:
    """Simulates every experiment for several parameter vectors in one call."""

    def __init__(self, kind: str, params: ParameterSet, names: list[str], experiments: list[Experiment],
                 topology: str | None, dt: float, held_sessions: dict[str, dict[str, float]] | None = None):
        self.kind, self.params, self.names, self.topology, self.dt = kind, params, names, topology, dt
        # per data file name, per-session values [SI] held (not searched): a measured-first
        # fit's first stage decided them
        self.held_sessions = held_sessions or {}
        self.experiments = experiments
        self.coords = [Coordinate(params[split_label(n)[0]]) for n in names]
        durations = [e.trial.duration for e in experiments]
        self.time = np.arange(sample_count(max(durations), dt, "the fitted trials")) * dt
        # A passive-subtracted record is fitted by total force minus the same muscle's
        # passive run on its length record (wfm_core.evaluation.compared_force): those
        # runs are columns after the experiments', one per such record.
        self.subtracted = [j for j, e in enumerate(experiments) if e.measured.passive_subtracted]
        n_exp = len(experiments) + len(self.subtracted)
        # the session (data file name) of every simulated column
        self.column_files = [Path(e.file).name for e in experiments] + [Path(experiments[j].file).name
                                                                         for j in self.subtracted]
        self.activation = np.empty((self.time.size, n_exp))
        self.change = np.empty((self.time.size, n_exp))
        for j, e in enumerate(experiments):
            t_rel = np.minimum(self.time, e.trial.duration)  # hold the last input past a trial's end
            self.activation[:, j] = e.trial.activation(t_rel)
            self.change[:, j] = measured_length_change(e, t_rel)
        for column, j in enumerate(self.subtracted, start=len(experiments)):
            self.activation[:, column] = 0.0
            self.change[:, column] = self.change[:, j]
        # measured samples, as indices into the simulation's time grid
        self.sample_index = [np.clip(np.round((e.measured.time - e.measured.time[0]) / dt).astype(int), 0,
                                     self.time.size - 1) for e in experiments]
        self.measured = np.concatenate([e.measured.force for e in experiments])

    def values(self, x: np.ndarray) -> dict[str, np.ndarray]:
        """SI values of each search label for the rows of x (shape (K, P))."""
        return {n: c.from_unit(x[:, i]) for i, (n, c) in enumerate(zip(self.names, self.coords))}

    def overrides(self, x: np.ndarray) -> dict[str, np.ndarray]:
        """Per parameter, its SI value in every simulated column for the rows of x: row
        after row, each row's columns in order; a per-session label sets its file's
        columns alone."""
        k, columns = x.shape[0], len(self.column_files)
        files = np.array(self.column_files, dtype=object)
        grids: dict[str, np.ndarray] = {}
        for name in {n for own in self.held_sessions.values() for n in own}:
            grids[name] = np.tile([self.held_sessions.get(f, {}).get(name, self.params.si(name))
                                   for f in self.column_files], (k, 1))
        for label, v in self.values(x).items():
            name, file = split_label(label)
            grid = grids.setdefault(name, np.full((k, columns), self.params.si(name)))
            mine = np.ones(columns, dtype=bool) if file is None else files == file
            grid[:, mine] = v[:, None]
        return {n: g.ravel() for n, g in grids.items()}

    def forces(self, x: np.ndarray, dt: float | None = None) -> np.ndarray:
        """Simulated total force [N] at the measured samples, for each row of x (shape
        (K, P)); shape (K, n_samples), experiments one after another. At the fit's own
        dt a sample takes the nearest step; at any other dt (the sweep's step-doubling
        check) the force is interpolated linearly to the sample's time."""
        x = np.atleast_2d(x)
        dt = self.dt if dt is None else dt
        k, n_exp = x.shape[0], self.activation.shape[1]
        model = make_model(self.kind, self.params, topology=self.topology, overrides=self.overrides(x))
        ref = np.broadcast_to(np.asarray(model.p["reference_length"], dtype=float), (k * n_exp,))
        own_grid = dt == self.dt
        if own_grid:
            time, act, change = self.time, self.activation, self.change
        else:
            time = np.arange(sample_count(self.time[-1], dt, "the fitted trials")) * dt
            act = np.column_stack([e.trial.activation(np.minimum(time, e.trial.duration)) for e in self.experiments]
                                  + [np.zeros_like(time) for _ in self.subtracted])
            change = np.column_stack([np.interp(time, self.time, self.change[:, j]) for j in range(n_exp)])
        length = np.tile(change, (1, k)) + ref[None, :]
        force = simulate_total_force(model, time, np.tile(act, (1, k)), length)
        out = np.empty((k, self.measured.size))
        for row in range(k):
            columns = [force[:, row * n_exp + j] for j in range(len(self.experiments))]
            for column, j in enumerate(self.subtracted, start=len(self.experiments)):
                columns[j] = columns[j] - force[:, row * n_exp + column]
            if own_grid:
                parts = [col[idx] for col, idx in zip(columns, self.sample_index)]
            else:
                parts = [np.interp(idx * self.dt, time, col) for col, idx in zip(columns, self.sample_index)]
            out[row] = np.concatenate(parts)
        return out

    def residuals(self, x: np.ndarray) -> np.ndarray:
        """Simulated minus measured force [N] for each row of x; shape (K, n_samples)."""
        out = self.forces(x) - self.measured
        if not np.isfinite(out).all():
            raise FloatingPointError("non-finite simulated force during the fit (please report this as a bug)")
        return out

    def split(self, samples: np.ndarray) -> list[np.ndarray]:
        """Cut a row of concatenated samples back into one array per experiment."""
        edges = np.cumsum([0] + [idx.size for idx in self.sample_index])
        return [samples[a:b] for a, b in zip(edges[:-1], edges[1:])]


class ImpedanceObjective:
    """The impedance part of a joint objective: for each parameter vector, the relative
    errors of K and B against the targets, scaled (module docstring). Every vector's
    perturbations at every target force are one batched simulation
    (`impedance.perturbed_responses`). With per-session parameters the impedance is
    the set's own, each of them at the sessions' mean (`assemble`): Kirsch's muscle is
    none of the sessions, and the mean is what a node runs."""

    def __init__(self, sim: BatchedSimulator, targets: ImpedanceTargets, weight: float):
        if not weight > 0.0:
            raise ValueError(f"impedance weight: must be positive, got {weight:g}")
        self.sim, self.targets, self.weight = sim, targets, weight
        self.scale = weight * np.sqrt(sim.measured.size / (2 * len(targets.forces_N)))  # [N]

    def set_values(self, x: np.ndarray) -> dict[str, np.ndarray]:
        """Per parameter, its value [SI] in the set of each row of x (K,): a shared one
        as searched, a per-session one as the mean over the sessions."""
        by_name: dict[str, list[np.ndarray]] = {}
        for label, v in self.sim.values(np.atleast_2d(x)).items():
            by_name.setdefault(split_label(label)[0], []).append(v)
        return {n: np.mean(vs, axis=0) if len(vs) > 1 else vs[0] for n, vs in by_name.items()}

    def measure(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """K [N/mm], B [N s/mm] and the relative force shortfall, each (K, m), at the
        target forces, for the rows of x (search coordinates)."""
        sim, t = self.sim, self.targets
        model = make_model(sim.kind, sim.params, topology=sim.topology, overrides=self.set_values(x))
        lengths = optimal_lengths(model)
        grid_a, grid_f = isometric_force_curves(model, lengths)
        wanted = np.array(t.forces_N)
        held = np.clip(wanted[None, :], grid_f[:, :1], grid_f[:, -1:])
        runs = perturbed_responses(model, held, t.amplitude_m, t.bandwidth_hz, lengths_m=lengths,
                                   curves=(grid_a, grid_f))
        k, m = held.shape
        found = [[spring_damper(runs.one(i, j)) for j in range(m)] for i in range(k)]
        stiffness = np.array([[r.stiffness_N_per_mm for r in row] for row in found])
        damping = np.array([[r.damping_Ns_per_mm for r in row] for row in found])
        return stiffness, damping, np.abs(held - wanted) / wanted

    def residuals(self, x: np.ndarray) -> np.ndarray:
        """Shape (K, 3 m) for the rows of x: K errors, B errors, force shortfalls."""
        k, b, shortfall = self.measure(np.atleast_2d(x))
        t = self.targets
        return self.scale * np.hstack([k / np.array(t.stiffness_N_per_mm) - 1.0,
                                       b / np.array(t.damping_Ns_per_mm) - 1.0, shortfall])

    def report(self, x: np.ndarray) -> dict:
        k, b, shortfall = (v[0] for v in self.measure(np.atleast_2d(x)))
        t = self.targets
        return {"weight": self.weight, "source": t.source, "amplitude_mm": t.amplitude_m * 1e3,
                "bandwidth_hz": t.bandwidth_hz, "forces_N": list(t.forces_N),
                "stiffness_N_per_mm": [round(float(v), 6) for v in k],
                "stiffness_target_N_per_mm": [round(v, 6) for v in t.stiffness_N_per_mm],
                "damping_Ns_per_mm": [round(float(v), 6) for v in b],
                "damping_target_Ns_per_mm": [round(v, 6) for v in t.damping_Ns_per_mm],
                "force_shortfall": [round(float(v), 6) for v in shortfall]}


def fit(kind: str, params: ParameterSet, experiments: list[Experiment], *, topology: str | None = None,
        dt: float = REALTIME_DT, max_evaluations: int = DEFAULT_MAX_EVALUATIONS, progress: TextIO | None = sys.stderr,
        impedance_targets: ImpedanceTargets | None = None, impedance_weight: float = 1.0,
        per_session: Sequence[str] = (), start: dict[str, float] | None = None,
        held_sessions: dict[str, dict[str, float]] | None = None) -> FitResult:
    """Least-squares fit of `params`' free parameters for model `kind` to `experiments`,
    from `params`' own values (or `start`'s, SI by search label), to scipy's stopping
    rule or `max_evaluations` residual evaluations (scipy's max_nfev; the Jacobians, each
    one batched simulation, are counted apart), jointly with `impedance_targets` at
    `impedance_weight` when given (module docstring). The parameters of `per_session`
    are fitted once per data file, the others shared by all (`search_labels`);
    `held_sessions` ({file name: {name: SI value}}) holds per-session values not searched.
    `progress`: a stream for a bar with an ETA over the budget, or None."""
    if max_evaluations < 1:
        raise ValueError(f"max_evaluations: need at least 1, got {max_evaluations}")
    model = make_model(kind, params, topology=topology)
    free = params.free_parameters(model.required_parameters)
    if not free:
        raise ValueError(f"{params.source_path}: no parameter of model {kind!r} is marked fit: true")
    names = search_labels(free, per_session, experiments)
    held = held_sessions or {}
    searched_and_held = [n for n in per_session if any(n in own for own in held.values())]
    if searched_and_held:
        raise ValueError(f"per-session parameters both searched and held: {', '.join(searched_and_held)}")
    sim = BatchedSimulator(kind, params, names, experiments, topology, dt, held)
    joint = None if impedance_targets is None else ImpedanceObjective(sim, impedance_targets, impedance_weight)

    def residuals(xs: np.ndarray) -> np.ndarray:
        r = sim.residuals(xs)
        return r if joint is None else np.hstack([r, joint.residuals(xs)])

    start = start or {}
    x0 = np.array([c.to_unit(start[n] if n in start else params.si(split_label(n)[0]))
                   for n, c in zip(names, sim.coords)])
    cache: dict[bytes, np.ndarray] = {}
    counts = {"residuals": 0, "jacobians": 0}
    bar = progress_bar(max_evaluations, f"fit {kind}", "eval", enabled=progress is not None, stream=progress)

    def fun(x):
        key = x.tobytes()
        if key not in cache:
            cache[key] = residuals(x[None, :])[0]
            counts["residuals"] += 1
            bar.update(1)
            force_part = cache[key][:sim.measured.size]
            bar.set_postfix_str(f"rms {float(np.sqrt(np.mean(force_part ** 2))):.4f} N, "
                                f"{counts['jacobians']} Jacobians")
        return cache[key]

    def jac(x):
        steps = np.where(x + JACOBIAN_STEP <= 1.0, JACOBIAN_STEP, -JACOBIAN_STEP)
        xs = np.vstack([x] + [x + np.eye(x.size)[i] * steps[i] for i in range(x.size)])
        r = residuals(xs)
        counts["jacobians"] += 1
        cache[x.tobytes()] = r[0]
        return ((r[1:] - r[0]) / steps[:, None]).T

    try:
        result = least_squares(fun, x0, jac=jac, bounds=(0.0, 1.0), method="trf", max_nfev=max_evaluations,
                               x_scale=1.0, xtol=XTOL, ftol=FTOL, gtol=GTOL)
    finally:
        bar.close()
    values = {n: float(v[0]) for n, v in sim.values(result.x[None, :]).items()}
    fitted, sessions = assemble(params, values)
    r = fun(result.x)
    force_part = r[:sim.measured.size]
    at_bounds = _sides(zip(names, result.x))
    convergence = Convergence(int(result.status) > 0, int(result.status), str(result.message),
                              float(result.optimality), at_bounds)
    return FitResult(fitted, float(0.5 * r @ r), float(np.sqrt(np.mean(force_part**2))), counts["residuals"],
                     str(result.message), counts["jacobians"], None if joint is None else joint.report(result.x),
                     convergence, values=values, sessions=sessions)


# ---- multi-start ---------------------------------------------------------------------------
@dataclass(frozen=True)
class FitProblem:
    """What every start of a multi-start fit shares (sent to each Dask worker once)."""

    kind: str
    params: ParameterSet
    experiments: list[Experiment]
    topology: str | None = None
    dt: float = REALTIME_DT
    max_evaluations: int = DEFAULT_MAX_EVALUATIONS
    impedance_targets: ImpedanceTargets | None = None
    impedance_weight: float = 1.0
    per_session: tuple[str, ...] = ()
    # per data file name, per-session values [SI] held in the fit (`fit(held_sessions=...)`)
    held_sessions: dict[str, dict[str, float]] = field(default_factory=dict)

    def free(self) -> list[str]:
        """The search labels (`search_labels`)."""
        model = make_model(self.kind, self.params, topology=self.topology)
        return search_labels(self.params.free_parameters(model.required_parameters), self.per_session,
                             self.experiments)


def start_points(params: ParameterSet, names: list[str], starts: int, seed: int) -> np.ndarray:
    """Starting points (SI values, one row per start, columns `names`, search labels): the set's own
    values first, then a Latin hypercube of starts - 1 points over the declared bounds in
    the fit's search coordinates (log-scaled where those are), from `seed`."""
    from scipy.stats import qmc

    if starts < 1:
        raise ValueError(f"starts: need at least 1, got {starts}")
    coords = [Coordinate(params[split_label(n)[0]]) for n in names]
    own = np.array([[params.si(split_label(n)[0]) for n in names]])
    if starts == 1:
        return own
    unit = qmc.LatinHypercube(d=len(names), rng=np.random.default_rng(seed)).random(starts - 1)
    # Strictly inside the bounds: a start on a bound has a one-sided Jacobian there.
    unit = np.clip(unit, 1e-3, 1.0 - 1e-3)
    drawn = np.column_stack([c.from_unit(unit[:, i]) for i, c in enumerate(coords)])
    return np.vstack([own, drawn])


def fit_start(problem: FitProblem, index: int, values: dict[str, float]) -> dict:
    """One start of a multi-start fit (a cluster task): the fit from `values` [SI], as a
    plain record; a start whose simulation fails is a record saying why."""
    try:
        shared = {n: v for n, v in values.items() if split_label(n)[1] is None}
        result = fit(problem.kind, problem.params.with_values(**shared), problem.experiments,
                     topology=problem.topology, dt=problem.dt, max_evaluations=problem.max_evaluations,
                     progress=None, impedance_targets=problem.impedance_targets,
                     impedance_weight=problem.impedance_weight, per_session=problem.per_session, start=values,
                     held_sessions=problem.held_sessions)
    except (FloatingPointError, ValueError) as exc:
        return {"index": index, "failed": f"{type(exc).__name__}: {exc}"}
    assert result.convergence is not None and result.values is not None
    return {"index": index, "values": dict(result.values), "cost": result.cost,
            "rms_N": result.rms_N, "evaluations": result.evaluations, "jacobians": result.jacobians,
            "message": result.message, "impedance": result.impedance, "convergence": result.convergence}


def multistart_fit(problem: FitProblem, starts: int = DEFAULT_STARTS, seed: int = 0, client=None,
                   progress: TextIO | None = sys.stderr) -> FitResult:
    """`fit` from `starts` starting points (`start_points`), each a task on the Dask
    cluster of `client` (inline, one after another, when None). The lowest cost wins,
    ties to the earlier start: the same result on any number of workers. Failed starts
    are recorded; all failing is an error."""
    from wfm_core.cluster import Task, run_tasks

    names = problem.free()
    if not names:
        raise ValueError(f"{problem.params.source_path}: no parameter of model {problem.kind!r} is marked fit: true")
    points = start_points(problem.params, names, starts, seed)
    tasks = [Task(f"start-{i}", fit_start, (problem, i, dict(zip(names, map(float, row)))))
             for i, row in enumerate(points)]
    results: dict[int, dict] = {}
    bar = progress_bar(len(tasks), f"fit {problem.kind}", "start", enabled=progress is not None, stream=progress)

    def done(task: Task, record: dict) -> None:
        results[record["index"]] = record
        bar.update(1)
        ok = [r["rms_N"] for r in results.values() if "rms_N" in r]
        if ok:
            bar.set_postfix_str(f"best rms {min(ok):.4f} N")

    key = f"wfm-fit-{problem.kind}-{seed}-{id(problem):x}"
    try:
        run_tasks(tasks, client, done, key_prefix=key, shared_types=(FitProblem,))
    finally:
        bar.close()
    ordered = [results[i] for i in range(len(tasks))]
    finished = [r for r in ordered if "cost" in r]
    if not finished:
        raise ValueError(f"{problem.params.source_path}: every one of {len(tasks)} starts failed; the first: "
                         f"{ordered[0]['failed']}")
    best = min(finished, key=lambda r: (r["cost"], r["index"]))
    near = [r for r in finished if r["cost"] <= best["cost"] * (1.0 + NEAR_BEST)]
    spread = {}
    for n in names:
        values = [float(r["values"][n]) for r in near]
        units = [Coordinate(problem.params[split_label(n)[0]]).to_unit(v) for v in values]
        spread[n] = (min(values), max(values), max(units) - min(units))
    record = Starts("own values, then Latin hypercube" if starts > 1 else "own values", seed,
                    tuple(r.get("cost") for r in ordered),
                    tuple(bool("convergence" in r and r["convergence"].converged) for r in ordered),
                    tuple(r.get("failed", "") for r in ordered), best["index"], spread)
    fitted, sessions = assemble(problem.params, best["values"])
    return FitResult(fitted, best["cost"], best["rms_N"], best["evaluations"], best["message"], best["jacobians"],
                     best["impedance"], best["convergence"], record, values=best["values"], sessions=sessions)


# What a session's own isometric trials decide: the preparation's force capacity, which
# drifts between sessions (Herzog & Leonard 2002: the 9 mm isometric force differs by
# 0.54 N between the two files), and how fast it activates and deactivates (the
# bootstrap of docs/validation.md finds both time constants apart between the sessions).
STRENGTH = "max_isometric_force"
SESSION_PARAMETERS = (STRENGTH, "activation_time_constant", "deactivation_time_constant")


# ---- measured first ------------------------------------------------------------------------
# What the trials without a stretch of the active muscle decide, fitted to them alone
# before the stretches are: the passive element's elasticity and relaxation (the
# passive stretches, where no titin is bound and no cross-bridge acts), where the muscle
# sits on its force-length curve (the isometric force at both lengths beside the
# passive force), and the strength and activation dynamics (the isometric onsets and
# offsets; once per session in a per-session fit). An onset is the CE shortening
# against the series compliance as force rises, so it decides the activation time
# constant only together with that compliance and the CE's damping (the passive
# stretch at 27 mm/s shows the damping too): both belong to this stage. The stretches
# then decide only what these trials cannot: the mechanism of history dependence.
PASSIVE_ELEMENT = ("passive_strain_at_one_norm_force", "passive_shape", "passive_relaxation_fraction",
                   "passive_relaxation_time_constant")
FIRST_STAGE_PARAMETERS = ("reference_length", *PASSIVE_ELEMENT, "series_stiffness", "ce_damping")
FIRST_STAGE_TRIALS = ("isometric", "passive_stretch", "passive_shortening")


def measured_first_split(problem: FitProblem) -> tuple[list[str], list[str]]:
    """(first stage, second stage): the free parameters of `problem` that its isometric and
    passive trials decide (FIRST_STAGE_PARAMETERS, SESSION_PARAMETERS and the fit's
    per-session ones), and the rest."""
    model = make_model(problem.kind, problem.params, topology=problem.topology)
    free = problem.params.free_parameters(model.required_parameters)
    first = [n for n in free if n in FIRST_STAGE_PARAMETERS or n in SESSION_PARAMETERS or n in problem.per_session]
    return first, [n for n in free if n not in first]


def measured_first_fit(problem: FitProblem, starts: int = DEFAULT_STARTS, seed: int = 0, client=None,
                       progress: TextIO | None = sys.stderr) -> FitResult:
    """`multistart_fit` in two stages: first the parameters the isometric and passive
    trials decide, to those trials alone (`measured_first_split`; the per-session ones
    once per session), then, with those held at what the first stage found, the rest to
    every trial (jointly with the impedance targets, if any). The result's set has the
    problem's free parameters free again (a refit starts from it), its sessions are the
    first stage's, and `first_stage` records that stage."""
    first, second = measured_first_split(problem)
    if not first:
        raise ValueError(f"{problem.params.source_path}: a measured-first fit needs one of "
                         f"{', '.join(FIRST_STAGE_PARAMETERS)} free (fit: true)")
    if not second:
        raise ValueError(f"{problem.params.source_path}: every free parameter is decided by the isometric and passive "
                         "trials: fit them without --measured-first")
    records = [e for e in problem.experiments if e.trial.kind in FIRST_STAGE_TRIALS]
    if not any(e.trial.kind == "isometric" for e in records) or not any(e.trial.kind != "isometric"
                                                                       for e in records):
        raise ValueError("a measured-first fit needs an isometric and a passive trial among the fitted trials")
    stage_one = multistart_fit(replace(problem, params=problem.params.with_free(*first), experiments=records,
                                       impedance_targets=None), starts, seed, client, progress)
    stage_two = multistart_fit(replace(problem, params=stage_one.params.with_free(*second), per_session=(),
                                       held_sessions=stage_one.sessions), starts, seed, client, progress)
    flags = problem.params.parameters
    params = {n: replace(p, fit=flags[n].fit) for n, p in stage_two.params.parameters.items()}
    record = {"parameters": [n for n in first if n not in problem.per_session],
              "per_session": [n for n in first if n in problem.per_session],
              "trials": [e.trial.id for e in records], "rms_residual_N": round(stage_one.rms_N, 6),
              "convergence": stage_one.record()}
    return replace(stage_two, params=replace(stage_two.params, parameters=MappingProxyType(params)),
                   sessions=stage_one.sessions, first_stage=record)


def calibrate_session(kind: str, params: ParameterSet, experiments: list[Experiment], *,
                      names: Sequence[str] = SESSION_PARAMETERS, topology: str | None = None,
                      dt: float = REALTIME_DT, progress: TextIO | None = sys.stderr) -> dict[str, FitResult]:
    """Per data file, `params` with only `names` refitted to that file's isometric
    trials, from the set's values. A file is one session of one preparation: its
    isometric references fix what belongs to the session without touching the
    stretches, which test history dependence, so a new session is predicted from its
    isometric trials alone, as a lab records them first. Returns file -> fit, in the
    files' order; a file without an isometric trial is an error naming it."""
    free = params.with_free(*names)
    calibrated = {}
    for file in dict.fromkeys(e.file for e in experiments):
        isometric = [e for e in experiments if e.file == file and e.trial.kind == "isometric"]
        if not isometric:
            raise ValueError(f"{file}: no isometric trial to calibrate {', '.join(names)} to")
        calibrated[file] = fit(kind, free, isometric, topology=topology, dt=dt, progress=progress)
    return calibrated


def calibrate_strength(kind: str, params: ParameterSet, experiments: list[Experiment], *,
                       topology: str | None = None, dt: float = REALTIME_DT,
                       progress: TextIO | None = sys.stderr) -> dict[str, FitResult]:
    """`calibrate_session` of STRENGTH alone."""
    return calibrate_session(kind, params, experiments, names=(STRENGTH,), topology=topology, dt=dt,
                             progress=progress)


def session_sets(params: ParameterSet) -> dict[str, ParameterSet]:
    """Per session of a per-session fit (`fitted.sessions`, by the data file's name,
    checked when the set was loaded: wfm_core.parameters.session_values): the set with
    that session's own values. Empty for any other set."""
    return {file: params.with_values(**own) for file, own in session_values(params).items()}


def simulate_by_session(kind: str, params: ParameterSet, experiments: list[Experiment], *,
                        sets: dict[str, ParameterSet] | None = None, topology: str | None = None,
                        dt: float = REALTIME_DT, protocol=None) -> list:
    """Each data file's trials simulated with that session's set: `sets[file]` where
    given (a calibration), else the session's own values in a per-session fit
    (`session_sets`, by the file's name: the set as fitted), else `params`. Runs in the
    experiments' order."""
    from wfm_core.evaluation import simulate_experiments

    own = session_sets(params)
    runs: list = [None] * len(experiments)
    for file in dict.fromkeys(e.file for e in experiments):
        mine = [i for i, e in enumerate(experiments) if e.file == file]
        pset = (sets or {}).get(file) or own.get(Path(file).name, params)
        model = make_model(kind, pset, topology=topology)
        for i, run in zip(mine, simulate_experiments(model, [experiments[i] for i in mine], dt=dt,
                                                     protocol=protocol)):
            runs[i] = run
    return runs


def record_fit(result: FitResult, kind: str, topology: str | None, data: list[str], scores: dict,
               command: str, trials: list[str] | None = None) -> ParameterSet:
    """The fitted set with its provenance: data files (and the trials fitted, when not
    all of them), scores, the command and how the fit ended (`FitResult.record`), and
    each fitted parameter's source saying it was fitted."""
    fitted = result.params
    params = dict(fitted.parameters)
    per_session = {n for own in result.sessions.values() for n in own}
    first = set() if result.first_stage is None else {*result.first_stage["parameters"],
                                                       *result.first_stage["per_session"]}
    files = ", ".join(Path(d).name for d in data)
    for name, p in params.items():
        if p.fit:
            to = " to the isometric and passive trials of" if name in first else " to"
            params[name] = replace(p, source=f"fitted by wfm fit ({kind}){to} {files}"
                                   + ("; once per session, this value the sessions' mean (fitted.sessions)"
                                      if name in per_session else "")
                                   + ("; held in the fit of the stretches (measured first, fitted.first_stage)"
                                      if name in first else ""))
    options = dict(fitted.options)
    if topology is not None:
        options["wfm_topology"] = topology
    extra = dict(fitted.extra)
    extra["fitted"] = {
        "model": kind, "topology": topology, "data": [str(d) for d in data],
        **({"trials": list(trials)} if trials is not None else {}), "command": command,
        "rms_residual_N": round(result.rms_N, 6), "convergence": result.record(),
        "mean_r2": {k: (None if v is None else round(v, 6)) for k, v in scores["mean"].items()},
    }
    if result.impedance is not None:
        extra["fitted"]["impedance"] = result.impedance
    if result.first_stage is not None:
        extra["fitted"]["first_stage"] = result.first_stage
    if result.sessions:
        from wfm_core.units import from_si

        extra["fitted"]["sessions"] = {
            file: {n: {"value": float(f"{from_si(v, params[n].unit, params[n].quantity):.12g}"),
                       "unit": params[n].unit} for n, v in own.items()}
            for file, own in result.sessions.items()}
    return replace(fitted, name=f"{fitted.name}_fitted_{kind}", parameters=MappingProxyType(params),
                   options=MappingProxyType(options), extra=MappingProxyType(extra))
