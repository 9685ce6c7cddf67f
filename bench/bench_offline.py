"""The offline work, against a naive baseline, measured side by side in one run:

1. the 50-point sensitivity sweep (`wfm sweep`: titin k of the fitted wfm-exp parallel
   set, 0.01..2 1/mm, mean R^2 during the stretch, with its validity checks) over all
   twelve Herzog & Leonard trials in data/herzog_leonard_2002;
2. a full fit (`wfm fit`, wfm-exp parallel, every free parameter, from the cat soleus
   starting values as scripts/validate.sh fits) over the same trials.

The naive baseline integrates each trial with one scipy `solve_ivp` call at default
settings (RK45, rtol 1e-3, atol 1e-6) on the model's right-hand side (`derivatives`),
the same inputs, forces read at the measured samples. Its cost is measured per trial
on `--baseline-values` of the sweep's values and scaled to 50 values (and, for the
fit, to the parameter vectors our fit simulated); the scaling is stated in the output.

Accuracy: RMS and max force error at the measured samples against a tight reference
(BDF, rtol 1e-8, split at the stimulation edges) on `--accuracy-trials` trials, for our
fixed step and for the baseline at default settings and at tighter rtol, so that the
ratio can be read at equal accuracy: the baseline's time at the first rtol whose error
is no larger than ours.

Run: bash scripts/bench.sh bench/bench_offline.py
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import time
from pathlib import Path

import numpy as np
from scipy.integrate import solve_ivp

from wfm_core.driver import REALTIME_DT, simulate
from wfm_core.evaluation import Experiment, load_experiments, measured_length_change
from wfm_core.experiments import smoothed_length_change
from wfm_core.fitting import BatchedSimulator, fit
from wfm_core.metrics import windowed_r_squared
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.sweep import sweep
from wfm_core.units import to_si

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data" / "herzog_leonard_2002"
PARAMS = ROOT / "config" / "parameter_sets" / "fitted" / "wfm-exp_parallel.yaml"
# The fit starts where scripts/validate.sh's fits start: the cat soleus starting values.
FIT_START = ROOT / "config" / "parameter_sets" / "herzog_leonard2002_cat_soleus.yaml"
KIND, PARAM, UNIT_RANGE, N_VALUES, WINDOW = "wfm-exp", "titin_exp_rate", (0.01, 2.0), 50, "stretch"
BASELINE_RTOLS = (1e-3, 1e-4, 1e-5, 1e-6)


class NaiveTrial:
    """One trial as the naive baseline sees it: the right-hand side on the measured inputs."""

    def __init__(self, model, exp: Experiment):
        self.model, self.exp = model, exp
        self.ref = float(np.mean(model.p["reference_length"]))
        self.t_samples = exp.measured.time - exp.measured.time[0]
        self.diff = np.array([name not in model.algebraic_states for name in model.state_names])
        self.rate_samples = np.gradient(smoothed_length_change(exp.measured), exp.measured.time)
        self.state0 = model.initial_state(self.activation(0.0), self.length(0.0))[:, 0]

    def activation(self, t):
        return self.exp.trial.activation(np.atleast_1d(np.asarray(t, dtype=float)))

    def length(self, t):
        return self.ref + measured_length_change(self.exp, np.atleast_1d(np.asarray(t, dtype=float)))

    def length_rate(self, t):
        """dL/dt [m/s] of the driving record (the gradient of its low-passed samples, made
        once), interpolated: what only a damper in series reads, at one np.interp a call."""
        return np.interp(np.atleast_1d(np.asarray(t, dtype=float)) + self.exp.measured.time[0],
                         self.exp.measured.time, self.rate_samples)

    def rhs(self, t, y):
        full = self.state0.copy()
        full[self.diff] = y
        return self.model.derivatives(full[:, None], self.activation(t), self.length(t),
                                      self.length_rate(t))[self.diff, 0]

    def forces(self, y: np.ndarray) -> np.ndarray:
        """Total force [N] at the samples from the integrated rows y (n_diff, n_samples)."""
        states = np.zeros((self.model.n_states, self.t_samples.size))
        states[self.diff] = y
        ts = self.t_samples
        states = self.model.consistent(states, self.activation(ts), self.length(ts), self.length_rate(ts))
        return self.model.outputs(states, self.length(ts))["total_force"]

    def naive(self, rtol: float = 1e-3, atol: float = 1e-6) -> np.ndarray:
        sol = solve_ivp(self.rhs, (0.0, self.t_samples[-1]), self.state0[self.diff], t_eval=self.t_samples,
                        rtol=rtol, atol=atol)
        if not sol.success:
            raise RuntimeError(f"naive baseline failed on {self.exp.trial.id}: {sol.message}")
        return self.forces(sol.y)

    def reference(self) -> np.ndarray:
        """BDF at rtol 1e-8, restarted at the stimulation edges (where activation jumps)."""
        edges = [0.0, self.t_samples[-1]]
        if self.exp.trial.stimulation is not None:
            edges += [self.exp.trial.stimulation.on, self.exp.trial.stimulation.off]
        edges = sorted(e for e in set(edges) if 0.0 <= e <= self.t_samples[-1])
        y = self.state0[self.diff]
        out = np.empty((y.size, self.t_samples.size))
        for t0, t1 in zip(edges[:-1], edges[1:]):
            inside = (self.t_samples >= t0) & (self.t_samples <= t1)
            sol = solve_ivp(self.rhs, (t0, t1), y, method="BDF", rtol=1e-8, atol=1e-12, dense_output=True)
            out[:, inside] = sol.sol(self.t_samples[inside])
            y = sol.y[:, -1]
        return self.forces(out)


def ours_on_trial(model, exp: Experiment, dt: float) -> np.ndarray:
    """Our fixed-step run of one trial, force at the samples (nearest step, as the fit)."""
    t = np.arange(int(round(exp.trial.duration / dt)) + 1) * dt
    ref = float(np.mean(model.p["reference_length"]))
    sim = simulate(model, t, exp.trial.activation(t), ref + measured_length_change(exp, t))
    idx = np.clip(np.round((exp.measured.time - exp.measured.time[0]) / dt).astype(int), 0, t.size - 1)
    return sim.outputs["total_force"][idx, 0]


def errors(force: np.ndarray, reference: np.ndarray) -> tuple[float, float]:
    return float(np.sqrt(np.mean((force - reference) ** 2))), float(np.max(np.abs(force - reference)))


def truncated(exp: Experiment, seconds: float) -> Experiment:
    """The experiment's first `seconds` (a smoke run's size): its samples, stimulation
    and ramps up to then."""
    from dataclasses import replace

    m, trial = exp.measured, exp.trial
    keep = m.time - m.time[0] <= seconds
    stim = trial.stimulation
    if stim is not None:
        stim = None if stim.on >= seconds else replace(stim, off=min(stim.off, seconds))
    measured = replace(m, time=m.time[keep], force=m.force[keep], length_change=m.length_change[keep])
    return replace(exp, measured=measured,
                   trial=replace(trial, duration=float(m.time[keep][-1] - m.time[0]), stimulation=stim,
                                 ramps=tuple(r for r in trial.ramps if r.start < seconds)))


def timed(fn, *args, **kwargs):
    t0 = time.perf_counter()
    out = fn(*args, **kwargs)
    return time.perf_counter() - t0, out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeats", type=int, default=3, help="timed runs of our sweep (after one warm-up)")
    parser.add_argument("--baseline-values", type=int, default=3, help="sweep values the naive baseline runs")
    parser.add_argument("--accuracy-trials", type=int, default=3, help="trials checked against the reference")
    parser.add_argument("--skip-fit", action="store_true")
    parser.add_argument("--values", type=int, default=N_VALUES, help=f"sweep values (default {N_VALUES})")
    parser.add_argument("--trials", type=int, help="the first this many trials only (default: all twelve)")
    parser.add_argument("--seconds", type=float, help="each trial's first this many seconds only (default: whole)")
    parser.add_argument("--rtols", type=float, nargs="+", default=list(BASELINE_RTOLS),
                        help="the baseline's relative tolerances in the accuracy check")
    args = parser.parse_args()

    files = sorted(DATA.glob("dataHerzogLeonard2002Figure7*.csv"))
    if len(files) != 2:
        sys.exit(f"bench_offline: expected the two Herzog & Leonard files in {DATA}")
    experiments = load_experiments([str(f) for f in files])[: args.trials]
    if args.seconds is not None:
        experiments = [truncated(e, args.seconds) for e in experiments]
    params = load_parameter_set(PARAMS)
    n_values = args.values
    unit_values = np.linspace(*UNIT_RANGE, n_values)
    results: list[dict] = []

    # 1. the sweep: cold (first call in this process: compiled code loaded), then warm.
    cold, first = timed(sweep, KIND, params, PARAM, unit_values, experiments, window=WINDOW)
    warm = [timed(sweep, KIND, params, PARAM, unit_values, experiments, window=WINDOW)[0]
            for _ in range(args.repeats)]
    ours_sweep = float(np.median(warm))

    # the baseline on a few of the values, every trial, default settings
    picks = np.unique(np.linspace(0, n_values - 1, args.baseline_values).round().astype(int))
    param = params[PARAM]
    per_value, naive_r2 = [], []
    for i in picks:
        model = make_model(KIND, params, overrides={PARAM: to_si(unit_values[i], param.unit, param.quantity)})
        t0 = time.perf_counter()
        scores = []
        for exp in experiments:
            force = NaiveTrial(model, exp).naive()
            value = windowed_r_squared(exp.measured.time - exp.measured.time[0], exp.measured.force, force,
                                       exp.trial)[f"r2_{WINDOW}"]
            if not np.isnan(value):
                scores.append(value)
        per_value.append(time.perf_counter() - t0)
        naive_r2.append(float(np.mean(scores)))
    naive_sweep = float(np.mean(per_value)) * n_values

    # accuracy at the fitted value: ours at dt = 1 ms, the baseline at several rtol
    model = make_model(KIND, params)
    checked = experiments[:: max(1, len(experiments) // args.accuracy_trials)][: args.accuracy_trials]
    rtols = sorted(args.rtols, reverse=True)
    ours_err, naive_err = [], {rtol: [] for rtol in rtols}
    naive_time = {rtol: 0.0 for rtol in rtols}
    for exp in checked:
        trial = NaiveTrial(model, exp)
        reference = trial.reference()
        ours_err.append(errors(ours_on_trial(model, exp, REALTIME_DT), reference))
        for rtol in rtols:
            seconds, force = timed(trial.naive, rtol=rtol, atol=rtol * 1e-3)
            naive_time[rtol] += seconds
            naive_err[rtol].append(errors(force, reference))
    ours_rms = float(np.mean([e[0] for e in ours_err]))
    matching = [r for r in rtols if np.mean([e[0] for e in naive_err[r]]) <= ours_rms]
    equal_rtol = matching[0] if matching else None
    equal_factor = naive_time[equal_rtol] / naive_time[rtols[0]] if equal_rtol else None

    results.append({"figure": f"sweep_{n_values}_points", "trials": len(experiments), "ours_warm_s": ours_sweep,
                    "ours_warm_runs_s": warm, "ours_cold_s": cold,
                    "naive_s_extrapolated": naive_sweep, "naive_values_run": [float(unit_values[i]) for i in picks],
                    "naive_s_per_value": per_value, "ratio": naive_sweep / ours_sweep,
                    "ours_mean_r2_at_those_values": [float(first.mean_r2[i]) for i in picks],
                    "naive_mean_r2_at_those_values": naive_r2})
    results.append({"figure": "accuracy", "trials": [e.trial.id for e in checked],
                    "ours_dt_s": REALTIME_DT, "ours_rms_N": ours_rms,
                    "ours_max_N": float(np.max([e[1] for e in ours_err])),
                    **{f"naive_rtol_{r:g}_rms_N": float(np.mean([e[0] for e in naive_err[r]])) for r in rtols},
                    **{f"naive_rtol_{r:g}_s": naive_time[r] for r in rtols},
                    "naive_rtol_at_equal_accuracy": equal_rtol,
                    "sweep_ratio_at_equal_accuracy":
                        (naive_sweep * equal_factor / ours_sweep) if equal_factor else None})

    # 2. the fit
    if not args.skip_fit:
        vectors = [0]
        original = BatchedSimulator.forces

        def counting(self, x, dt=None):
            vectors[0] += np.atleast_2d(x).shape[0]
            return original(self, x, dt)

        BatchedSimulator.forces = counting
        try:
            fit_s, result = timed(fit, KIND, load_parameter_set(FIT_START), experiments, topology="parallel",
                                  progress=None)
        finally:
            BatchedSimulator.forces = original
        naive_per_vector = float(np.mean(per_value))  # one parameter vector = every trial once
        results.append({"figure": "fit", "trials": len(experiments), "free_parameters": len(
            params.free_parameters(model.required_parameters)), "ours_s": fit_s, "evaluations": result.evaluations,
            "parameter_vectors_simulated": vectors[0], "rms_residual_N": result.rms_N,
            "naive_s_projected": naive_per_vector * vectors[0], "ratio": naive_per_vector * vectors[0] / fit_s})

    import numba
    import scipy

    print(f"# bench_offline {time.strftime('%Y-%m-%d')}, {platform.machine()}, {os.cpu_count()} CPUs, "
          f"Python {platform.python_version()}, numpy {np.__version__}, scipy {scipy.__version__}, "
          f"numba {numba.__version__}")
    sweep_r, acc = results[0], results[1]
    print("| job | ours | naive baseline | ratio |\n|---|---|---|---|")
    print(f"| {n_values}-point sweep, {sweep_r['trials']} trials (warm) | {sweep_r['ours_warm_s']:.2f} s "
          f"(cold {sweep_r['ours_cold_s']:.2f} s) | {sweep_r['naive_s_extrapolated']:.0f} s "
          f"(from {len(picks)} values) | {sweep_r['ratio']:.0f}x |")
    if acc["sweep_ratio_at_equal_accuracy"]:
        print(f"| same, baseline at equal accuracy (rtol {acc['naive_rtol_at_equal_accuracy']:g}) | | | "
              f"{acc['sweep_ratio_at_equal_accuracy']:.0f}x |")
    for r in results:
        if r["figure"] == "fit":
            print(f"| fit, {r['free_parameters']} parameters, {r['trials']} trials | {r['ours_s']:.1f} s "
                  f"({r['parameter_vectors_simulated']} parameter vectors) | {r['naive_s_projected']:.0f} s "
                  f"(projected) | {r['ratio']:.0f}x |")
    print(f"\nforce error vs reference (RMS, N), {len(checked)} trials: ours dt = 1 ms {acc['ours_rms_N']:.4f}; "
          + "; ".join(f"naive rtol {r:g} {acc[f'naive_rtol_{r:g}_rms_N']:.4f}" for r in rtols))
    for r in results:
        print(json.dumps(r))


if __name__ == "__main__":
    main()
