"""`wfm fit`, `uncertainty`, `sweep` and `anova`: a model's free parameters fitted to
measured trials (on Dask), their uncertainty, and one parameter's sensitivity."""

from __future__ import annotations

import argparse
import json
import os
import sys
from functools import partial
from pathlib import Path

import numpy as np

from wfm_core.atomic import atomic_write, check_output
from wfm_core.cli.options import (
    DEFAULT_MAX_EVALUATIONS,
    DEFAULT_START,
    DEFAULT_STARTS,
    data_options,
    load_set_for,
    model_options,
    positive_float,
    step_option,
)
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    for add in (_add_fit, _add_uncertainty, _add_sweep, _add_anova):
        add(sub)


def _add_fit(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    ft = sub.add_parser("fit", help="fit a model's free parameters to measured trials")
    model_options(ft, params_default=DEFAULT_START,
                   params_help="starting parameter set YAML; its `fit: true` entries are fitted")
    data_options(ft)
    ft.add_argument("--out", required=True, help="fitted parameter set to write")
    ft.add_argument("--max-evals", type=int, default=DEFAULT_MAX_EVALUATIONS,
                    help="budget of residual evaluations per start, Jacobians not counted; a start stops at scipy's "
                         f"own rule well before it (default {DEFAULT_MAX_EVALUATIONS})")
    ft.add_argument("--starts", type=int, default=DEFAULT_STARTS,
                    help="starting points: the set's own values, then a Latin hypercube over the declared bounds; "
                         f"the lowest cost wins (default {DEFAULT_STARTS}; 1: the set's own values alone, no cluster)")
    ft.add_argument("--seed", type=int, default=0, help="seed of the starts' Latin hypercube (default 0)")
    ft.add_argument("--scheduler", metavar="ADDRESS",
                    help="an existing Dask scheduler (tcp://host:8786) to run the starts on; default: a LocalCluster "
                         "here")
    ft.add_argument("--workers", type=int, help="LocalCluster worker processes (default: the cores; 1: inline)")
    ft.add_argument("--per-session", action="store_true",
                    help="fit the strength and the activation and deactivation time constants once per data file "
                         "(session), the rest shared; the set keeps each session's values (fitted.sessions) and "
                         "their mean")
    ft.add_argument("--measured-first", action="store_true",
                    help="fit what the isometric and passive trials decide (the passive element, the reference "
                         "length, the series stiffness, the CE's damping, strength and activation dynamics) to them "
                         "alone first, then the rest to every trial with those held "
                         "(wfm_core.fitting.measured_first_fit)")
    ft.add_argument("--leave-out-stretch", type=positive_float, nargs="+", default=[], metavar="MM",
                    help="leave the active stretches of this amplitude [mm] out of the fit (leave-one-amplitude-out: "
                         "score them with `evaluate --score-stretch`)")
    ft.add_argument("--impedance-targets", metavar="DIR",
                    help="also fit K and B to Kirsch et al. 1994 Fig. 12 in DIR (data/kirsch_1994): a joint objective "
                         "(wfm_core.fitting)")
    ft.add_argument("--impedance-weight", type=positive_float, default=1.0,
                    help="weight of the impedance errors against the force residuals (default 1: a relative error e "
                         "on every target costs as much as e newtons RMS on every force sample)")
    ft.add_argument("--impedance-forces", type=positive_float, nargs="+", default=[1.0, 3.0, 5.0, 9.0, 11.0],
                    help="mean forces [N] of the impedance targets (default 1 3 5 9 11)")
    step_option(ft)
    ft.set_defaults(func=cmd_fit)


def _add_uncertainty(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    un = sub.add_parser("uncertainty", help="bootstrap intervals or profile likelihoods of the fitted "
                        "parameters, each replicate refitted as `fit` does, on Dask (a LocalCluster by default)")
    model_options(un, params_default=None, params_help="parameter set YAML; its `fit: true` entries are fitted "
                   "first (the point fit) and then refitted in every replicate")
    data_options(un)
    un.add_argument("--method", choices=("bootstrap", "profile"), default="bootstrap",
                    help="bootstrap: percentile intervals from refits to resampled residual blocks (default); "
                         "profile: the cost against each --parameters value, the others refitted")
    un.add_argument("--n", type=int, default=200, help="bootstrap replicates (default 200)")
    un.add_argument("--parameters", nargs="+", metavar="NAME",
                    help="profile: the parameters to profile (default: titin's stiffness and rate)")
    un.add_argument("--points", type=int, default=9, help="profile: values per parameter (default 9)")
    un.add_argument("--seed", type=int, default=0, help="the job's seed; each task's comes from it and its index")
    un.add_argument("--max-evals", type=int, default=DEFAULT_MAX_EVALUATIONS,
                    help=f"each refit's budget, as `fit` (default {DEFAULT_MAX_EVALUATIONS})")
    un.add_argument("--scheduler", metavar="ADDRESS",
                    help="an existing Dask scheduler (tcp://host:8786); default: a LocalCluster here")
    un.add_argument("--workers", type=int, help="LocalCluster worker processes (default: the cores; 1: inline)")
    un.add_argument("--out", required=True, help="results JSON; completed fits are checkpointed there, and a "
                    "rerun of the same job resumes from it")
    un.add_argument("--without-pfe-windows", action="store_true",
                    help="leave each stimulated trial's samples from its passive reading time on (where passive "
                         "force enhancement is read) out of the objective")
    un.add_argument("--plot", metavar="DIR", help="profile: a PNG per parameter")
    step_option(un)
    un.set_defaults(func=cmd_uncertainty)


def _add_sweep(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    sw = sub.add_parser("sweep", help="mean R^2 over trials as one parameter varies (sensitivity study)")
    model_options(sw, params_default=DEFAULT_START,
                   params_help="parameter set YAML; every parameter but --param is held at its value")
    data_options(sw, stimulation_override=False)
    sw.add_argument("--param", required=True, help="parameter to vary (a name the model uses, e.g. titin_exp_rate)")
    sw.add_argument("--from", dest="start", type=float, required=True, help="first value, in the file's unit")
    sw.add_argument("--to", dest="stop", type=float, required=True, help="last value, in the file's unit")
    sw.add_argument("--n", type=int, default=50, help="number of values (default 50)")
    sw.add_argument("--window", choices=("stretch", "hold", "stimulated"), default="stretch",
                    help="the trial window R^2 is computed in (default: stretch, as LeMoyne et al. 2014)")
    sw.add_argument("--json", metavar="FILE", help="write the profile as JSON (input of 'wfm anova')")
    sw.add_argument("--plot", metavar="PNG", help="the profile as a PNG (like LeMoyne 2014 Fig. 3)")
    step_option(sw)
    sw.set_defaults(func=cmd_sweep)


def _add_anova(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    an = sub.add_parser("anova", help="one-way ANOVA of sweep profiles written by 'wfm sweep --json'")
    an.add_argument("sweeps", nargs="+", help="profiles (JSON) written by 'wfm sweep --json'")
    an.add_argument("--plot", metavar="PNG", help="both profiles in one figure (like LeMoyne 2014 Fig. 3)")
    an.set_defaults(func=cmd_anova)


def cmd_fit(args: argparse.Namespace) -> int:
    from wfm_core.cluster import client_for, warm_model
    from wfm_core.evaluation import evaluate, format_table, load_experiments, select_experiments
    from wfm_core.fitting import (
        SESSION_PARAMETERS,
        FitProblem,
        measured_first_fit,
        multistart_fit,
        record_fit,
        simulate_by_session,
    )
    from wfm_core.parameters import save_parameter_set

    check_output(args.out)
    _check_fit_options(args)
    params = load_set_for(args)
    experiments = select_experiments(load_experiments(args.data, args.stim_on, args.stim_off),
                                     exclude_stretch_mm=args.leave_out_stretch)
    targets = None
    if args.impedance_targets:
        from wfm_core.impedance import kirsch_targets

        targets = kirsch_targets(args.impedance_targets, args.impedance_forces)
    per_session = SESSION_PARAMETERS if args.per_session else ()
    problem = FitProblem(args.model, params, experiments, args.topology, args.dt, args.max_evals, targets,
                         args.impedance_weight, per_session)
    workers = 1 if args.starts == 1 else args.workers
    with client_for(args.scheduler, workers, warm=partial(warm_model, args.model, params, args.topology)) as client:
        result = (measured_first_fit if args.measured_first else multistart_fit)(problem, args.starts, args.seed,
                                                                                  client)
    model = make_model(args.model, result.params, topology=args.topology)
    name = f"{args.model} ({model.topology})" if hasattr(model, "topology") else args.model
    sessions = {file: result.params.with_values(**own) for file, own in result.sessions.items()}
    scores = evaluate(name, experiments, simulate_by_session(
        args.model, result.params, experiments, sets={e.file: sessions[Path(e.file).name] for e in experiments
                                                      if Path(e.file).name in sessions},
        topology=args.topology, dt=args.dt))
    topology = f" --topology {args.topology}" if args.topology else ""
    joint = (f" --impedance-targets {os.path.relpath(args.impedance_targets)} --impedance-weight "
             f"{args.impedance_weight:g} --impedance-forces {' '.join(f'{f:g}' for f in args.impedance_forces)}"
             if targets else "")
    left_out = "".join(f" --leave-out-stretch {mm:g}" for mm in args.leave_out_stretch)
    command = (f"wfm fit --model {args.model}{topology} --params {os.path.relpath(args.params)} "
               f"--data {' '.join(args.data)}{left_out} --max-evals {args.max_evals} --starts {args.starts} "
               f"--seed {args.seed}{joint}{' --per-session' if args.per_session else ''}"
               f"{' --measured-first' if args.measured_first else ''}")
    fitted = record_fit(result, args.model, getattr(model, "topology", None), args.data, scores, command,
                        trials=[e.trial.id for e in experiments])
    save_parameter_set(fitted, args.out)
    load_parameter_set(args.out)  # what we write must read back
    print(format_table(scores))
    if result.impedance is not None:
        i = result.impedance
        print(f"impedance ({i['amplitude_mm']:g} mm, {i['bandwidth_hz']:g} Hz; weight {i['weight']:g}):")
        print(f"{'force [N]':>9} {'K [N/mm]':>9} {'target K':>9} {'B [N s/mm]':>11} {'target B':>9}")
        for row in zip(i["forces_N"], i["stiffness_N_per_mm"], i["stiffness_target_N_per_mm"],
                       i["damping_Ns_per_mm"], i["damping_target_Ns_per_mm"]):
            print(f"{row[0]:9.2f} {row[1]:9.3f} {row[2]:9.3f} {row[3]:11.4f} {row[4]:9.4f}")
    if result.first_stage is not None:
        stage = result.first_stage
        print(f"first stage ({', '.join(stage['parameters'] + stage['per_session'])} to "
              f"{', '.join(stage['trials'])}): rms {stage['rms_residual_N']:.3f} N; "
              + format_convergence(stage["convergence"]))
    print(format_convergence(result.record()))
    print(f"wrote {args.out} (rms residual {result.rms_N:.3f} N)")
    return 0


def _check_fit_options(args: argparse.Namespace) -> None:
    for option, value, least in (("--starts", args.starts, 1), ("--max-evals", args.max_evals, 1),
                                 ("--workers", args.workers, 1)):
        if value is not None and value < least:
            raise ValueError(f"{option}: need at least {least}, got {value}")


def format_convergence(record: dict) -> str:
    """One line on how a fit ended (`FitResult.record`)."""
    bounds = ", ".join(f"{n} ({side})" for n, side in record.get("at_bounds", {}).items()) or "none"
    starts = record.get("starts", 1)
    many = (f"; {starts} starts: {record['starts_converged']} converged, {record['starts_at_best']} at the best "
            f"cost, {record['starts_failed']} failed, best was start {record['best_start']}" if starts > 1 else "")
    unidentified = ""
    if "unidentified" in record:
        unidentified = (f"; spread over more than a tenth of its range by the "
                        f"{record['starts_within_1_percent_of_best']} starts within 1 % of the best cost (not "
                        f"identified by these data): {', '.join(record['unidentified']) or 'none'}")
    return (f"{'converged' if record.get('converged') else 'NOT converged'} ({record.get('message', '?')}; "
            f"first-order optimality {record.get('first_order_optimality', float('nan')):.3g}; "
            f"{record['evaluations']} residual evaluations, {record['jacobians']} Jacobians{many}); "
            f"at a bound: {bounds}{unidentified}")


def cmd_uncertainty(args: argparse.Namespace) -> int:
    from wfm_core import uncertainty as u
    from wfm_core.cluster import client_for, warm_model
    from wfm_core.evaluation import load_experiments

    if args.workers is not None and args.workers < 1:
        raise ValueError(f"--workers: need at least 1, got {args.workers}")
    params = load_set_for(args)
    experiments = load_experiments(args.data, args.stim_on, args.stim_off)
    if args.without_pfe_windows:
        experiments = u.without_pfe_windows(experiments)
    problem = u.Problem(args.model, params, experiments, args.topology, args.dt, args.max_evals)
    free = problem.free()
    parameters = args.parameters or u.default_profile_parameters(free)
    u.check_request(free, args.method, args.n, parameters, args.points)
    out = check_output(args.out)
    u.read_checkpoint(out)  # an --out that is no uncertainty file: refused before the point fit
    # What makes a rerun the same job (and so resumable from --out).
    description = {
        "model": args.model, "topology": args.topology, "params": os.path.relpath(args.params),
        "params_digest": u.data_digest([args.params]), "data": [os.path.relpath(d) for d in args.data],
        "data_digest": u.data_digest(args.data), "dt": args.dt, "max_evaluations": args.max_evals,
        "stim_on": args.stim_on, "stim_off": args.stim_off, "without_pfe_windows": args.without_pfe_windows,
        "method": args.method, "seed": args.seed,
        **({"n": args.n} if args.method == "bootstrap" else {"parameters": parameters, "points": args.points}),
    }
    warm = partial(warm_model, args.model, params, args.topology)
    summary = u.study(problem, args.method, args.n, args.seed, parameters, args.points, description, out,
                      partial(client_for, args.scheduler, args.workers, warm=warm))
    print(u.format_summary(summary))
    if args.plot:
        from wfm_core.plotting import plot_profiles

        for path in plot_profiles(summary, Path(args.plot), prefix=out.stem):
            print(f"wrote {path}")
    print(f"wrote {out}")
    return 0


def cmd_sweep(args: argparse.Namespace) -> int:
    from wfm_core.evaluation import load_experiments
    from wfm_core.sweep import sweep

    if args.n < 2:
        raise ValueError("--n: need at least 2 values")
    params = load_set_for(args)
    experiments = load_experiments(args.data)
    values = np.linspace(args.start, args.stop, args.n)
    result = sweep(args.model, params, args.param, values, experiments, topology=args.topology,
                   window=args.window, dt=args.dt, progress=sys.stderr)
    print(f"{args.param} [{result.unit}]   mean R^2 ({args.window})   note")
    for v, r2, why in zip(result.values, result.mean_r2, result.reasons):
        print(f"{v:14.6g}   {r2:10.4f}   {why}")
    rng = result.valid_range
    if result.optimum is None:
        raise ValueError(f"sweep of {args.param}: no value gave a valid simulation")
    best, best_r2 = result.optimum
    print(f"optimum: {args.param} = {best:g} {result.unit}, mean R^2 {best_r2:.4f}")
    print("valid range: none" if rng is None else f"valid range: {rng[0]:g} .. {rng[1]:g} {result.unit}")
    doc = {"model": args.model, "param": args.param, "unit": result.unit, "window": args.window,
           "values": result.values.tolist(), "mean_r2": [None if np.isnan(x) else x for x in result.mean_r2],
           "valid": result.valid.tolist(), "reasons": result.reasons, "optimum": best, "valid_range": rng}
    if args.json:
        with atomic_write(args.json) as fh:
            json.dump(doc, fh)
    if args.plot:
        from wfm_core.plotting import plot_sweeps

        plot_sweeps([doc], args.plot)
    return 0


def cmd_anova(args: argparse.Namespace) -> int:
    from wfm_core.sweep import anova_of_profiles, load_profile

    docs = [load_profile(path) for path in args.sweeps]
    if args.plot:
        check_output(args.plot)
    result = anova_of_profiles(docs)
    for d, g in zip(docs, result.groups):
        print(f"{d['model']} {d['param']}: {g.size} valid values, mean R^2 {g.mean():.4f}, sd {g.std(ddof=1):.4f}")
    print(f"one-way ANOVA: F = {result.statistic:.4g}, p = {result.pvalue:.4g}"
          f" ({'different' if result.pvalue < 0.05 else 'not different'} at p < 0.05)")
    if args.plot:
        from wfm_core.plotting import plot_sweeps

        plot_sweeps(docs, args.plot)
    return 0
