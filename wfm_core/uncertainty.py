"""How sure each fitted value is: bootstrap intervals and profile likelihoods, each
replicate refitted with `wfm fit`'s objective and budget (wfm_core.fitting.fit), the
refits run as independent tasks on Dask distributed.

Bootstrap. The point fit's residuals (measured minus fitted force) are resampled in
blocks within each trial (circular block bootstrap) and added back to the fitted
force; each replicate is refitted from the point fit. Why residual blocks and not whole
trials: each session has one trial per condition (one 9 mm stretch, one 9 mm
isometric reference), so a resample of whole trials would often lack the only trial
that constrains a parameter, and its refit would extrapolate; blocks keep every
condition in every replicate, and blocks rather than single samples keep the residuals'
autocorrelation (model error, not sensor noise, dominates them). The block length is
where the residuals' autocorrelation first falls below 1/e, per trial. Reported: the
percentile interval (2.5 %, 97.5 %) of each parameter, the correlation matrix of the
replicates' values, and the spread of every score of `wfm evaluate --json`'s `mean`
computed on the measured data with each replicate's set.

Profile likelihood. For a parameter, step it over its range around the fit, refit the
others at each value, and compare the cost (half the sum of squared residuals [N^2])
with the minimum. Gaussian errors with the variance estimated from the point fit give
the 95 % threshold cost_min (1 + chi2_1(0.95) / n_eff), n_eff the number of
independent residual blocks (the samples are not independent). A profile that stays
under the threshold on one side up to the range's end is not bounded there: the data do
not identify the parameter on that side; under it on both sides, not at all.

Every replicate is a task with its own seed (derived from the job's seed and the task's
index), so the same command gives the same intervals on one worker or fifty, and a task
retried on another worker gives the same result. Completed tasks are checkpointed into
the output file as they come back; a rerun with the same job resumes from it.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
from collections.abc import Callable, Iterable
from contextlib import AbstractContextManager
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, TextIO

import numpy as np

from wfm_core.atomic import atomic_write
from wfm_core.cluster import Task, run_tasks
from wfm_core.evaluation import Experiment, evaluate_forces
from wfm_core.fitting import BatchedSimulator, fit
from wfm_core.metrics import passive_reading_time
from wfm_core.models import make_model
from wfm_core.parameters import ParameterSet
from wfm_core.progress import progress as progress_bar

CHI2_1_95 = 3.841458820694124  # the 0.95 quantile of chi-square with one degree of freedom
PERCENTILES = (2.5, 97.5)  # the bootstrap's 95 % percentile interval
FORMAT = "wfm-uncertainty/1"


class UncertaintyError(ValueError):
    """A job that cannot run as asked (the message names the option or file)."""


@dataclass(frozen=True)
class Problem:
    """What every task needs: the model, the point fit's set (its free parameters are
    the ones refitted), the measured experiments and the fit's settings."""

    kind: str
    params: ParameterSet
    experiments: list[Experiment]
    topology: str | None
    dt: float
    max_evaluations: int

    def free(self) -> list[str]:
        model = make_model(self.kind, self.params, topology=self.topology)
        return self.params.free_parameters(model.required_parameters)

    def simulator(self, params: ParameterSet | None = None, names: list[str] | None = None) -> BatchedSimulator:
        params = self.params if params is None else params
        return BatchedSimulator(self.kind, params, self.free() if names is None else names, self.experiments,
                                self.topology, self.dt)


@dataclass(frozen=True)
class PointFit:
    """The fit every replicate starts from, and its residuals per experiment [N]."""

    params: ParameterSet
    forces: list[np.ndarray]
    residuals: list[np.ndarray]
    cost: float
    rms_N: float
    converged: bool = True


def point_fit(problem: Problem) -> PointFit:
    result = fit(problem.kind, problem.params, problem.experiments, topology=problem.topology, dt=problem.dt,
                 max_evaluations=problem.max_evaluations, progress=None)
    forces = simulated_forces(replace(problem, params=result.params), result.params)
    residuals = [e.measured.force - f for e, f in zip(problem.experiments, forces)]
    return PointFit(result.params, forces, residuals, result.cost, result.rms_N, result.converged)


def simulated_forces(problem: Problem, params: ParameterSet) -> list[np.ndarray]:
    """The total force [N] `params` gives at each experiment's measured samples."""
    names = problem.free() or [next(iter(params.parameters))]
    sim = problem.simulator(params, names)
    x = np.array([c.to_unit(params.si(n)) for n, c in zip(names, sim.coords)])
    return sim.split(sim.forces(x[None, :])[0])


def block_length(residuals: np.ndarray) -> int:
    """Samples until the residuals' autocorrelation first falls below 1/e (at least 1)."""
    r = residuals - residuals.mean()
    denominator = float(r @ r)
    if denominator == 0.0:
        return 1
    for lag in range(1, r.size // 2):
        if float(r[:-lag] @ r[lag:]) / denominator < math.exp(-1.0):
            return lag
    return max(1, r.size // 2)


def circular_blocks(residuals: np.ndarray, length: int, rng: np.random.Generator) -> np.ndarray:
    """A circular block bootstrap resample of `residuals` (same size)."""
    n = residuals.size
    starts = rng.integers(0, n, size=-(-n // length))
    index = (starts[:, None] + np.arange(length)[None, :]).ravel()[:n] % n
    return residuals[index]


def task_rng(seed: int, index: int) -> np.random.Generator:
    """The generator of task `index`: a function of the job's seed and the index alone."""
    return np.random.default_rng(np.random.SeedSequence([seed, index]))


def bootstrap_replicate(problem: Problem, point: PointFit, blocks: list[int], seed: int, index: int
                        ) -> dict[str, Any]:
    """One replicate: resampled residuals on the fitted force, refitted from the point
    fit; its values (SI), its rms, and the scores of its set on the measured data."""
    rng = task_rng(seed, index)
    resampled = []
    for exp, force, residual, length in zip(problem.experiments, point.forces, point.residuals, blocks):
        measured = replace(exp.measured, force=force + circular_blocks(residual, length, rng))
        resampled.append(replace(exp, measured=measured))
    result = fit(problem.kind, point.params, resampled, topology=problem.topology, dt=problem.dt,
                 max_evaluations=problem.max_evaluations, progress=None)
    scores = evaluate_forces(problem.kind, problem.experiments, simulated_forces(problem, result.params))
    return {"index": index, "values": {n: result.params.si(n) for n in problem.free()}, "rms_N": result.rms_N,
            "scores": scores["mean"], "converged": result.converged}


def profile_point(problem: Problem, point: PointFit, name: str, value: float) -> dict[str, Any]:
    """The cost with `name` held at `value` [SI] and the other free parameters refitted."""
    others = [n for n in problem.free() if n != name]
    held = point.params.with_values(**{name: value}).with_free(*others)
    if others:
        result = fit(problem.kind, held, problem.experiments, topology=problem.topology, dt=problem.dt,
                     max_evaluations=problem.max_evaluations, progress=None)
        cost, params, converged = result.cost, result.params, result.converged
    else:
        forces = simulated_forces(replace(problem, params=held), held)
        r = np.concatenate([f - e.measured.force for f, e in zip(forces, problem.experiments)])
        cost, params, converged = float(0.5 * r @ r), held, True
    return {"parameter": name, "value": value, "cost": cost, "values": {n: params.si(n) for n in problem.free()},
            "converged": converged}


def without_pfe_windows(experiments: list[Experiment]) -> list[Experiment]:
    """The experiments with each stimulated trial's samples from its passive reading
    time on (where passive force enhancement is read, wfm_core.metrics) left out: an
    objective that does not see what titin does after deactivation."""
    out = []
    for e in experiments:
        if e.trial.stimulation is None:
            out.append(e)
            continue
        t = e.measured.time - e.measured.time[0]
        keep = t < passive_reading_time(t, e.trial)
        measured = replace(e.measured, time=e.measured.time[keep], force=e.measured.force[keep],
                           length_change=e.measured.length_change[keep])
        out.append(replace(e, measured=measured))
    return out


# ---- the job: tasks, engine, checkpoint ----------------------------------------------------

@dataclass
class Job:
    """One `wfm uncertainty` run: its description (what makes it the same job), its
    tasks, and the results so far."""

    description: dict[str, Any]
    tasks: list[Task]
    results: dict[str, dict[str, Any]] = field(default_factory=dict)

    @property
    def key(self) -> str:
        return hashlib.sha256(json.dumps(self.description, sort_keys=True).encode()).hexdigest()[:16]


def data_digest(paths: Iterable[str | Path]) -> str:
    from wfm_core.safe_io import MAX_RECORDING_BYTES, read_bytes

    digest = hashlib.sha256()
    for path in paths:
        digest.update(read_bytes(path, MAX_RECORDING_BYTES))
    return digest.hexdigest()[:16]


# A checkpoint of a few thousand refits is a few MB; nothing larger is one.
MAX_CHECKPOINT_BYTES = 256 * 1024 * 1024


def read_checkpoint(path: Path) -> dict[str, Any] | None:
    """The uncertainty file at `path` (None when there is none); refused, before any work,
    when it is anything else."""
    from wfm_core.safe_io import read_text

    if not path.exists():
        return None
    try:
        doc = json.loads(read_text(path, MAX_CHECKPOINT_BYTES))
    except (OSError, ValueError) as exc:
        raise UncertaintyError(f"{path}: exists and is not a readable uncertainty file ({exc}); "
                               "move it away or choose another --out") from None
    if not isinstance(doc, dict) or doc.get("format") != FORMAT or not isinstance(doc.get("tasks", {}), dict):
        raise UncertaintyError(f"{path}: exists and is not an uncertainty file (a JSON object with its tasks); "
                               "move it away or choose another --out")
    return doc


def load_checkpoint(path: Path, job: Job) -> None:
    """Take the results a previous run of the same job wrote to `path`; refuse a file
    of another job rather than overwrite it."""
    doc = read_checkpoint(path)
    if doc is None:
        return
    if doc.get("format") != FORMAT or doc.get("job_key") != job.key:
        raise UncertaintyError(f"{path}: holds another job's results (job {doc.get('job_key')}, this is "
                               f"{job.key}); move it away or choose another --out")
    wanted = {t.id for t in job.tasks}
    job.results.update({k: v for k, v in doc.get("tasks", {}).items() if k in wanted})


def write_checkpoint(path: Path, job: Job, summary: dict[str, Any] | None = None) -> None:
    doc = {"format": FORMAT, "job_key": job.key, "job": job.description,
           "tasks": dict(sorted(job.results.items(), key=lambda kv: _task_order(kv[0])))}
    if summary is not None:
        doc["summary"] = summary
    with atomic_write(path) as fh:
        json.dump(doc, fh, indent=1, allow_nan=False)
        fh.write("\n")


def _task_order(task_id: str) -> tuple:
    head, _, tail = task_id.rpartition("-")
    return (head, int(tail)) if tail.isdigit() else (task_id, 0)


def run_job(job: Job, client, out: Path, stream: TextIO | None = sys.stderr) -> None:
    """Run the tasks not yet done (wfm_core.cluster.run_tasks: inline when `client` is
    None, else on the Dask cluster), each result checkpointed into `out` as it comes."""
    pending = [t for t in job.tasks if t.id not in job.results]
    bar = progress_bar(len(job.tasks), "uncertainty", "fit", enabled=stream is not None, stream=stream)
    bar.update(len(job.tasks) - len(pending))

    def done(task: Task, result: dict[str, Any]) -> None:
        job.results[task.id] = result
        write_checkpoint(out, job)
        bar.update(1)

    try:
        run_tasks(pending, client, done, key_prefix=f"wfm-{job.key}", shared_types=(Problem, PointFit))
    finally:
        bar.close()


# ---- summaries -----------------------------------------------------------------------------

def bootstrap_summary(problem: Problem, point: PointFit, results: list[dict[str, Any]]) -> dict[str, Any]:
    names = problem.free()
    values = np.array([[r["values"][n] for n in names] for r in sorted(results, key=lambda r: r["index"])])
    low, high = np.percentile(values, PERCENTILES, axis=0)
    corr = np.corrcoef(values, rowvar=False) if len(names) > 1 else np.ones((1, 1))
    keys = sorted({k for r in results for k, v in r["scores"].items() if v is not None})
    scores = {}
    for key in keys:
        x = np.array([r["scores"][key] for r in results if r["scores"].get(key) is not None])
        scores[key] = {"median": float(np.median(x)), "low": float(np.percentile(x, PERCENTILES[0])),
                       "high": float(np.percentile(x, PERCENTILES[1]))}
    return {
        "method": "bootstrap", "replicates": len(results), "confidence": 0.95,
        # A replicate whose refit stopped on its budget measures the optimiser, not the data.
        "not_converged": sorted(r["index"] for r in results if not r.get("converged", False)),
        "parameters": {n: {"point": point.params.si(n), "unit": point.params[n].si_unit, "low": float(lo),
                           "high": float(hi), "median": float(np.median(values[:, i]))}
                       for i, (n, lo, hi) in enumerate(zip(names, low, high))},
        "correlation": {"parameters": names, "matrix": np.nan_to_num(corr).round(6).tolist()},
        "scores": scores,
    }


def effective_samples(point: PointFit) -> float:
    """Independent residual blocks: the samples over each trial's block length."""
    return float(sum(r.size / block_length(r) for r in point.residuals))


def profile_summary(problem: Problem, point: PointFit, results: list[dict[str, Any]]) -> dict[str, Any]:
    n_eff = effective_samples(point)
    profiles = {}
    for name in dict.fromkeys(r["parameter"] for r in results):
        rows = sorted((r for r in results if r["parameter"] == name), key=lambda r: r["value"])
        values = np.array([r["value"] for r in rows])
        cost = np.array([r["cost"] for r in rows])
        best = min(float(cost.min()), point.cost)
        threshold = best * (1.0 + CHI2_1_95 / n_eff)
        inside = cost <= threshold
        lower_open, upper_open = bool(inside[0]), bool(inside[-1])
        interval = None
        if inside.any():
            # The interval's ends: where the profile, linear between neighbouring values
            # in the fit's coordinate, crosses the threshold (a grid end where it does not).
            from wfm_core.fitting import Coordinate

            coord = Coordinate(point.params[name])
            x = np.array([coord.to_unit(v) for v in values])
            first, last = int(np.flatnonzero(inside)[0]), int(np.flatnonzero(inside)[-1])
            low = x[0] if first == 0 else crossing(x[first - 1], cost[first - 1], x[first], cost[first], threshold)
            high = x[-1] if last == x.size - 1 else crossing(x[last], cost[last], x[last + 1], cost[last + 1],
                                                               threshold)
            interval = [float(coord.from_unit(np.array([low]))[0]), float(coord.from_unit(np.array([high]))[0])]
        if lower_open and upper_open:
            verdict = "not identified: the profile stays under the 95 % threshold over the whole range scanned"
        elif lower_open or upper_open:
            side = "below" if lower_open else "above"
            verdict = f"bounded on one side only: the data do not exclude values {side} the interval"
        else:
            verdict = "identified: the profile rises above the 95 % threshold on both sides"
        profiles[name] = {"values": values.tolist(), "cost_N2": cost.tolist(), "threshold_N2": threshold,
                          "minimum_N2": best, "interval": interval, "unit": point.params[name].si_unit,
                          "identified": not (lower_open or upper_open), "verdict": verdict}
    return {"method": "profile", "effective_samples": n_eff, "confidence": 0.95, "profiles": profiles,
            "not_converged": [[r["parameter"], r["value"]] for r in results if not r.get("converged", False)]}


LOCAL_SPAN = 0.05  # the profile's fine grid: this share of the fit's coordinate range either side


def profile_values(params: ParameterSet, name: str, points: int) -> np.ndarray:
    """Values of `name` [SI] for its profile: `points` spanning its declared bounds (is
    the profile bounded at all?) and `points` within LOCAL_SPAN of the point fit's value
    in the fit's coordinate (where does it cross the threshold?), log-spaced where that
    coordinate is logarithmic; the point fit's own value among them."""
    from wfm_core.fitting import Coordinate

    coord = Coordinate(params[name])
    centre = coord.to_unit(params.si(name))
    local = np.clip(centre + np.linspace(-LOCAL_SPAN, LOCAL_SPAN, points), 0.0, 1.0)
    grid = coord.from_unit(np.concatenate([np.linspace(0.0, 1.0, points), local]))
    return np.unique(np.append(grid, params.si(name)))


def crossing(x0: float, c0: float, x1: float, c1: float, level: float) -> float:
    """Where the line through (x0, c0) and (x1, c1) reaches `level`."""
    return x0 + (level - c0) * (x1 - x0) / (c1 - c0)


# ---- the command ------------------------------------------------------------------------

def check_request(free: list[str], method: str, n: int, parameters: list[str], points: int) -> None:
    """Refuse, naming the option, what no job can do (before any cluster starts)."""
    if not free:
        raise UncertaintyError("the parameter set marks no parameter of the model fit: true")
    if method == "bootstrap":
        if n < 1:
            raise UncertaintyError(f"--n: need at least 1 replicate, got {n}")
        return
    if method != "profile":
        raise UncertaintyError(f"--method: {method!r} is not bootstrap or profile")
    unknown = [p for p in parameters if p not in free]
    if unknown:
        raise UncertaintyError(f"--parameters: {', '.join(unknown)} not among the set's free parameters "
                               f"({', '.join(free)})")
    if points < 3:
        raise UncertaintyError(f"--points: need at least 3, got {points}")


def plan(problem: Problem, point: PointFit, method: str, n: int, seed: int, parameters: list[str],
         points: int, description: dict[str, Any]) -> Job:
    """The job's tasks: `n` bootstrap replicates, or `points` profile values of each of
    `parameters`."""
    check_request(problem.free(), method, n, parameters, points)
    if method == "bootstrap":
        blocks = [block_length(r) for r in point.residuals]
        tasks = [Task(f"boot-{i}", bootstrap_replicate, (problem, point, blocks, seed, i)) for i in range(n)]
        return Job({**description, "blocks": blocks}, tasks)
    tasks = [Task(f"profile-{name}-{k}", profile_point, (problem, point, name, float(v)))
             for name in parameters for k, v in enumerate(profile_values(point.params, name, points))]
    return Job(description, tasks)


def default_profile_parameters(free: list[str]) -> list[str]:
    """Titin's stiffness and rate first (what separates the titin models); else all."""
    titin = [n for n in free if n.startswith("titin_") and ("stiffness" in n or "rate" in n)]
    return titin or list(free)


def study(problem: Problem, method: str, n: int, seed: int, parameters: list[str], points: int,
          description: dict[str, Any], out: Path, cluster: Callable[[], AbstractContextManager[Any]],
          stream: TextIO | None = sys.stderr) -> dict[str, Any]:
    """The whole job: the point fit, the tasks (resumed from `out` when it holds this
    job's results), each result checkpointed into `out`, and the summary written there
    too. Returns the summary. `cluster()` gives the Dask client the tasks run on (None:
    inline); it is opened only when tasks remain, so a finished job's rerun starts no
    workers."""
    if stream is not None:
        print(f"uncertainty: point fit of {', '.join(problem.free())} ({problem.max_evaluations} residual "
              "evaluations)", file=stream)
    point = point_fit(problem)
    job = plan(problem, point, method, n, seed, parameters, points, description)
    load_checkpoint(out, job)
    if job.results and stream is not None:
        print(f"uncertainty: resuming {out}: {len(job.results)} of {len(job.tasks)} fits done", file=stream)
    if any(t.id not in job.results for t in job.tasks):
        with cluster() as client:
            run_job(job, client, out, stream)
    summary = summarise(problem, point, job, method)
    write_checkpoint(out, job, summary)
    return summary


def summarise(problem: Problem, point: PointFit, job: Job, method: str) -> dict[str, Any]:
    results = list(job.results.values())
    summary = (bootstrap_summary(problem, point, results) if method == "bootstrap"
               else profile_summary(problem, point, results))
    summary["point_fit"] = {"rms_N": point.rms_N, "cost_N2": point.cost, "converged": point.converged,
                            "values": {n: point.params.si(n) for n in problem.free()}}
    return summary


def format_summary(summary: dict[str, Any]) -> str:
    lines = []
    if not summary.get("point_fit", {}).get("converged", True):
        lines.append("warning: the point fit did not converge (its budget ran out): the intervals are the optimiser's")
    if summary.get("not_converged"):
        lines.append(f"warning: {len(summary['not_converged'])} refits did not converge (their budget ran out): "
                     f"{summary['not_converged'][:10]}")
    if summary["method"] == "bootstrap":
        lines.append(f"{summary['replicates']} bootstrap replicates (residual blocks), 95 % percentile intervals:")
        lines.append(f"{'parameter':<34} {'point':>12} {'low':>12} {'high':>12}  unit")
        for name, p in summary["parameters"].items():
            lines.append(f"{name:<34} {p['point']:>12.5g} {p['low']:>12.5g} {p['high']:>12.5g}  {p['unit']}")
        names, matrix = summary["correlation"]["parameters"], summary["correlation"]["matrix"]
        pairs = [(abs(matrix[i][j]), names[i], names[j], matrix[i][j])
                 for i in range(len(names)) for j in range(i + 1, len(names))]
        for _, a, b, r in sorted(pairs, reverse=True)[:3]:
            lines.append(f"correlation {a} / {b}: {r:+.3f}")
        for key in ("r2_stimulated", "r2_hold", "fe_error_N"):
            if key in summary["scores"]:
                s = summary["scores"][key]
                lines.append(f"mean {key}: {s['median']:.4f} ({s['low']:.4f} to {s['high']:.4f})")
    else:
        lines.append(f"profile likelihood, 95 % threshold ({summary['effective_samples']:.0f} independent "
                     "residual blocks):")
        for name, p in summary["profiles"].items():
            interval = "none" if p["interval"] is None else f"{p['interval'][0]:.5g} to {p['interval'][1]:.5g}"
            lines.append(f"{name}: {interval} {p['unit']}; {p['verdict']}")
    return "\n".join(lines)
