"""The `wfm` command line. Every subcommand fails with one line naming the file and the
field at fault, and exit code 2; it never overwrites an output with a partial one."""

from __future__ import annotations

import argparse
import json
import os
import sys
from functools import partial
from pathlib import Path

import numpy as np

from wfm_core import __version__
from wfm_core.atomic import atomic_write, check_output, outputs_together
from wfm_core.driver import REALTIME_DT, run_protocol
from wfm_core.experiments import ExperimentFileError, protocol_document_from_data
from wfm_core.io import write_runs_csv
from wfm_core.models import MODEL_KINDS, TOPOLOGIES, make_model
from wfm_core.models.series_titin import VARIANTS as SERIES_TITIN_VARIANTS
from wfm_core.models.wfm import CE_LAWS, HOLD_MECHANISMS
from wfm_core.parameters import ParameterFileError, load_parameter_set
from wfm_core.protocols import ProtocolFileError, load_protocol, protocol_from_document
from wfm_core.resources import CAT_SOLEUS_SET, HERZOG_LEONARD_DIR, HERZOG_LEONARD_FILES, KIRSCH_DIR, PACKAGE_ROOT
from wfm_core.safe_io import dump_yaml

DEFAULT_START = CAT_SOLEUS_SET
# wfm_core.fitting's defaults, spelt here so that `wfm --help` need not import scipy.
DEFAULT_MAX_EVALUATIONS, DEFAULT_STARTS = 500, 16
DEFAULT_KIRSCH = KIRSCH_DIR
USER_ERRORS = (ParameterFileError, ProtocolFileError, ExperimentFileError, ValueError, KeyError, OSError)
# BagError and InputFileError are ValueErrors: one line, exit 2, like every other bad input.


def _hold_mechanism(text: str) -> str:
    from wfm_core.models.wfm import hold_mechanisms

    try:
        if not hold_mechanisms(text, "--hold-mechanism"):
            raise ValueError("--hold-mechanism: name a mechanism (none is the plain model)")
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc).removeprefix("--hold-mechanism: ")) from None
    return text


def _index(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text[:40]!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected 0 or more, got {value}")
    return value


def _positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (np.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return value


def load_set_for(args: argparse.Namespace):
    """The parameter set of --params, refused when it is a fitted set of another model
    than --model (its `fitted.model`): its fitted values mean nothing to that model."""
    params = load_parameter_set(args.params)
    fitted_for = (params.extra.get("fitted") or {}).get("model")
    if isinstance(fitted_for, str) and fitted_for != args.model:
        raise ValueError(f"{args.params}: fitted.model: the set was fitted for {fitted_for}, not {args.model}; give "
                         f"--model {fitted_for}, or a starting set (config/parameter_sets/) to use another model")
    return params


def cmd_simulate(args: argparse.Namespace) -> int:
    params = load_set_for(args)
    protocol = load_protocol(args.protocol)
    model = make_model(args.model, params, topology=args.topology)
    with outputs_together(args.out, args.plot) as (csv_tmp, plot_tmp):  # both replaced, or neither
        runs = run_protocol(model, protocol, dt=args.dt, trial_ids=args.trial)
        for run in runs:
            for name, series in run.outputs.items():
                if not np.isfinite(series).all():
                    raise ValueError(f"trial {run.trial.id}: {name} is not finite (please report this as a bug)")
        assert csv_tmp is not None  # --out is required
        write_runs_csv(runs, csv_tmp)
        if args.plot:
            assert plot_tmp is not None
            from wfm_core.plotting import plot_runs

            topo = f" ({model.topology})" if hasattr(model, "topology") else ""
            plot_runs(runs, plot_tmp, f"{args.model}{topo} | {params.name} | {protocol.name}", fmt="png")
    summary = ", ".join(f"{r.trial.id}: peak {r.outputs['total_force'].max():.3g} N" for r in runs)
    print(f"wrote {args.out} ({len(runs)} trials, dt {args.dt * 1e3:g} ms; {summary})")
    if args.plot:
        print(f"wrote {args.plot}")
    return 0


def cmd_evaluate(args: argparse.Namespace) -> int:
    from wfm_core.evaluation import evaluate, load_experiments, stretch_indices
    from wfm_core.fitting import simulate_by_session

    params = load_set_for(args)
    model = make_model(args.model, params, topology=args.topology)
    experiments = load_experiments(args.data, args.stim_on, args.stim_off)
    scored = stretch_indices(experiments, args.score_stretch) if args.score_stretch else None
    protocol = load_protocol(args.protocol) if args.protocol else None
    calibration = None
    if args.calibrate_strength or args.calibrate_session:
        runs, calibration = _session_calibrated_runs(args, params, experiments, protocol)
    else:
        runs = simulate_by_session(args.model, params, experiments, topology=args.topology, dt=args.dt,
                                   protocol=protocol)
    name = f"{args.model} ({model.topology})" if hasattr(model, "topology") else args.model
    result = evaluate(name, experiments, runs, scored)
    result["params"] = str(args.params)
    fitted = params.extra.get("fitted") or {}
    if "convergence" in fitted:  # how the set's fit ended, and on what
        result["fit"] = {**fitted["convergence"], **({"trials": fitted["trials"]} if "trials" in fitted else {})}
    if calibration is not None:
        result["calibration"] = calibration
        if not args.json:
            for c in calibration:
                print(f"calibrated {c['parameter']} to {c['value_N']:.3f} N ({c['scale']:.4f} x the set's) "
                      + "".join(f", {n} to {v * 1e3:.1f} ms" for n, v in c.get("time_constants_s", {}).items())
                      + f" on {', '.join(c['trials'])} of {c['file']} (rms {c['rms_residual_N']:.3f} N)")
    return _report_evaluation(args, result, experiments, runs, f"{name} | {params.name}")


def _session_calibrated_runs(args: argparse.Namespace, params, experiments, protocol):
    """`evaluate --calibrate-strength` (or `--calibrate-session`): each file's trials
    simulated with the set whose strength (and activation dynamics) were refitted to
    that file's isometric trials; and what was calibrated."""
    from wfm_core.fitting import SESSION_PARAMETERS, STRENGTH, calibrate_session, simulate_by_session

    names = SESSION_PARAMETERS if args.calibrate_session else (STRENGTH,)
    fits = calibrate_session(args.model, params, experiments, names=names, topology=args.topology, dt=args.dt,
                             progress=None)
    runs = simulate_by_session(args.model, params, experiments, sets={f: r.params for f, r in fits.items()},
                               topology=args.topology, dt=args.dt, protocol=protocol)
    calibration = []
    for file, result in fits.items():
        entry = {"file": file, "parameter": STRENGTH, "value_N": result.params.si(STRENGTH),
                 "scale": result.params.si(STRENGTH) / params.si(STRENGTH),
                 "trials": [e.trial.id for e in experiments if e.file == file and e.trial.kind == "isometric"],
                 "rms_residual_N": result.rms_N}
        if args.calibrate_session:
            entry["time_constants_s"] = {n: result.params.si(n) for n in names if n != STRENGTH}
        calibration.append(entry)
    return runs, calibration


def _report_evaluation(args: argparse.Namespace, result: dict, experiments, runs, title: str) -> int:
    """Print an evaluation (table or JSON) and draw its plots: `evaluate` and `bag-eval`."""
    from wfm_core.evaluation import format_table

    print(json.dumps(result) if args.json else format_table(result))
    if args.plot:
        from wfm_core.plotting import plot_evaluation

        for path in plot_evaluation(experiments, runs, args.plot, title):
            print(f"wrote {path}", file=sys.stderr if args.json else sys.stdout)
    return 0


def cmd_baseline(args: argparse.Namespace) -> int:
    from wfm_core.evaluation import (
        amplitude_interpolation,
        evaluate_forces,
        file_label,
        format_table,
        load_experiments,
        recordings_baseline,
        stretch_indices,
    )

    scored = load_experiments(args.data)
    if args.interpolate_stretch:
        if args.sessions or args.calibrate_strength or args.across_speeds:
            raise ValueError("--interpolate-stretch predicts from the same session: --from, --calibrate-strength "
                             "and --across-speeds do not apply")
        indices = stretch_indices(scored, args.interpolate_stretch)
        name = "recordings alone (same session, stretch amplitudes interpolated)"
        result = evaluate_forces(name, scored, amplitude_interpolation(scored, indices), indices)
    else:
        if not args.sessions:
            raise ValueError("--from: give the other sessions' recordings (or --interpolate-stretch MM)")
        pool = load_experiments(args.sessions)
        scaled = ", strength calibrated" if args.calibrate_strength else ""
        across = ", across speeds" if args.across_speeds else ""
        name = f"recordings alone ({', '.join(file_label(p) for p in args.sessions)}{scaled}{across})"
        predicted = recordings_baseline(scored, pool, strength_scaled=args.calibrate_strength,
                                        across_speeds=args.across_speeds)
        result = evaluate_forces(name, scored, predicted)
    print(json.dumps(result) if args.json else format_table(result))
    return 0


def cmd_fit(args: argparse.Namespace) -> int:
    from wfm_core.cluster import client_for, warm_model
    from wfm_core.evaluation import evaluate, format_table, load_experiments, select_experiments
    from wfm_core.fitting import SESSION_PARAMETERS, FitProblem, multistart_fit, record_fit, simulate_by_session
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
        result = multistart_fit(problem, args.starts, args.seed, client)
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
               f"--seed {args.seed}{joint}{' --per-session' if args.per_session else ''}")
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
    with client_for(args.scheduler, args.workers, warm=warm) as client:
        summary = u.study(problem, args.method, args.n, args.seed, parameters, args.points, description, out, client)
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


def cmd_impedance(args: argparse.Namespace) -> int:
    from wfm_core.impedance import impedance

    model = make_model(args.model, load_set_for(args), topology=args.topology)
    r = impedance(model, args.force, args.amplitude * 1e-3, args.bandwidth, seed=args.seed)
    print(f"{args.model}: mean force {r.mean_force_N:.3f} N (activation {r.activation:.4f}, length "
          f"{r.length_m * 1e3:.2f} mm), {args.amplitude:g} mm, {args.bandwidth:g} Hz: "
          f"K = {r.stiffness_N_per_mm:.4g} N/mm, B = {r.damping_Ns_per_mm:.4g} N*s/mm, VAF = {r.vaf:.3f}")
    return 0


def cmd_impedance_table(args: argparse.Namespace) -> int:
    from wfm_core.impedance import KIRSCH_WINDOW_N, impedance, mean_near_force, read_kirsch_curves

    model = make_model(args.model, load_set_for(args), topology=args.topology)
    k_data = read_kirsch_curves(Path(args.kirsch) / "fig_KirschBoskovRymer1994_Fig12_K.csv")["Curve1"]
    b_data = read_kirsch_curves(Path(args.kirsch) / "fig_KirschBoskovRymer1994_Fig12_D.csv")["Curve1"]

    def near(data, force):
        value = mean_near_force(data, force)
        return f"{'-':>8}" if value is None else f"{value:8.3f}"

    print(f"{args.model}, {args.amplitude:g} mm, {args.bandwidth:g} Hz; Kirsch 1994 Fig. 12 soleus "
          f"(mean of digitised points within {KIRSCH_WINDOW_N:g} N)")
    print(f"{'force [N]':>9} {'K [N/mm]':>9} {'Kirsch K':>9} {'B [N s/mm]':>11} {'Kirsch B':>9} {'VAF':>6}")
    for force in args.forces:
        try:
            r = impedance(model, force, args.amplitude * 1e-3, args.bandwidth, seed=args.seed)
        except ValueError as exc:  # below the passive force at optimal length, or above the peak
            print(f"{force:9.2f} {'-':>9} {near(k_data, force):>9} {'-':>11} {near(b_data, force):>9} {'-':>6}  "
                  f"({str(exc).removeprefix('--force: ')})")
            continue
        print(f"{r.mean_force_N:9.2f} {r.stiffness_N_per_mm:9.3f} {near(k_data, force):>9} "
              f"{r.damping_Ns_per_mm:11.4f} {near(b_data, force):>9} {r.vaf:6.3f}")
    return 0


def cmd_impedance_amplitude(args: argparse.Namespace) -> int:
    from wfm_core.impedance import impedance, optimal_length

    model = make_model(args.model, load_set_for(args), topology=args.topology)
    length = optimal_length(model)
    print(f"{args.model} ({Path(args.params).stem}) at {args.force:g} N, optimal length: K and B of the best-fit "
          "spring-damper against the perturbation's amplitude and bandwidth (Kirsch et al. 1994: K falls as the "
          "amplitude grows, 0.4-1.6 mm)")
    print(f"{'band [Hz]':>9} {'amplitude [mm]':>14} {'K [N/mm]':>9} {'K / K first':>11} {'B [N s/mm]':>11} "
          f"{'VAF':>6}")
    for band in args.bandwidths:
        first = None
        for amplitude in args.amplitudes:
            r = impedance(model, args.force, amplitude * 1e-3, band, seed=args.seed, length_m=length)
            first = first or r.stiffness_N_per_mm
            print(f"{band:9g} {amplitude:14g} {r.stiffness_N_per_mm:9.3f} {r.stiffness_N_per_mm / first:11.3f} "
                  f"{r.damping_Ns_per_mm:11.4f} {r.vaf:6.3f}")
    return 0


# Kirsch 1994 Fig. 3's two series (data/README.md), and the frequencies [Hz] compared.
FIG3_SERIES = (("Curve2", 15.0, (2.0, 5.0, 10.0, 15.0)), ("Curve1", 90.0, (2.0, 10.0, 30.0, 60.0, 90.0)))


def cmd_frequency_response(args: argparse.Namespace) -> int:
    from wfm_core.impedance import frequency_response, perturbed_response, read_kirsch_curves, spring_damper

    model = make_model(args.model, load_set_for(args), topology=args.topology)
    gain = read_kirsch_curves(Path(args.kirsch) / "fig_KirschBoskovRymer1994_Fig3_gain.csv")
    print(f"{args.model} ({Path(args.params).stem}), {args.amplitude:g} mm at {args.force:g} N; Kirsch 1994 Fig. 3 "
          f"soleus gain (digitised, interpolated)")
    print(f"{'band [Hz]':>9} {'f [Hz]':>7} {'gain [N/mm]':>12} {'Kirsch':>8} {'ratio':>6}")
    for curve, band, freqs in FIG3_SERIES:
        response = perturbed_response(model, args.force, args.amplitude * 1e-3, band, seed=args.seed)
        f_model, g_model = frequency_response(response, band)
        kirsch = gain[curve][np.argsort(gain[curve][:, 0])]
        for f in freqs:
            g, k = float(np.interp(f, f_model, g_model)), float(np.interp(f, kirsch[:, 0], kirsch[:, 1]))
            print(f"{band:9g} {f:7g} {g:12.3f} {k:8.3f} {g / k:6.2f}")
        r = spring_damper(response)
        print(f"{band:9g} {'K':>7} {r.stiffness_N_per_mm:12.3f} {'':>8} {'':>6}  (spring-damper fit, "
              f"B {r.damping_Ns_per_mm:.4f} N s/mm)")
    return 0


def cmd_protocol_from_data(args: argparse.Namespace) -> int:
    doc = protocol_document_from_data(args.data, args.name, args.sample_rate, args.rest)
    protocol_from_document(doc, f"{args.out} (as derived)")  # validated before anything is written
    with atomic_write(args.out) as fh:
        fh.write(f"# Generated by: wfm protocol-from-data --data {' '.join(args.data)} --name {args.name}\n")
        dump_yaml(doc, fh)
    print(f"wrote {args.out} ({len(doc['trials'])} trials)")
    return 0


def cmd_bag_info(args: argparse.Namespace) -> int:
    from wfm_core.bags import bag_summary

    s = bag_summary(args.bag)
    print(f"bag: {s.path}\nduration: {s.duration_s:.3f} s\nmessages: {sum(c for _, c in s.topics.values())}")
    print(f"{'topic':<28} {'type':<36} {'count':>8}")
    for topic, (type_name, count) in sorted(s.topics.items()):
        print(f"{topic:<28} {type_name:<36} {count:>8}")
    if s.trials:
        print(f"trials: {len(s.trials)}")
        print(f"{'trial':<8} {'kind':<16} {'speed [mm/s]':>12} {'start [s]':>10} {'end [s]':>10}  notes")
        for t in s.trials:
            gaps = ", ".join(f"gap at {g:.3f} s" for g in t.get("gaps_s", []))
            print(f"{t['trial']:<8} {t.get('kind', '?'):<16} {t.get('speed_mm_s', float('nan')):>12.2f} "
                  f"{t['start_s']:>10.3f} {t['end_s']:>10.3f}  {gaps}")
    for damage in s.damage:
        print(f"damaged: {damage}")
    if s.summary_problem:
        print(f"note: {s.summary_problem}")
    if args.forces:
        from wfm_core.bags.score import forces_table

        print(f"recorded forces on {args.topic} (muscle 0; samples before a gap, finite ones):")
        print(f"{'trial':<8} {'speed [mm/s]':>12} {'start [N]':>10} {'peak [N]':>9} {'end [N]':>9} "
              f"{'peak titin [N]':>14}  problems")

        def num(x, width):
            return f"{'-':>{width}}" if x is None else f"{x:>{width}.3f}"

        for row in forces_table(args.bag, args.topic):
            print(f"{row['trial']:<8} {row['speed_mm_s']:>12.2f} {num(row['start_N'], 10)} {num(row['peak_N'], 9)} "
                  f"{num(row['end_N'], 9)} {num(row['peak_titin_N'], 14)}  {'; '.join(row['problems'])}")
    return 0


def cmd_bag_eval(args: argparse.Namespace) -> int:
    from wfm_core.bags.score import score_bag

    result, experiments, runs = score_bag(args.bag, args.data, args.topic, args.muscle, args.stim_on, args.stim_off)
    for skipped in result["not_scored"]:
        print(f"wfm bag-eval: trial {skipped['trial']} not scored: {'; '.join(skipped['reasons'])}",
              file=sys.stderr)
    return _report_evaluation(args, result, experiments, runs, f"{result['model']} | {args.bag}")


def cmd_bag_recover(args: argparse.Namespace) -> int:
    from wfm_core.bags import recover_bag

    r = recover_bag(args.bag)
    if r.already_whole:
        print(f"{args.bag}: whole already (it has its metadata); nothing changed")
        return 0
    partial = f", {r.from_partial_chunk} of them from a chunk cut short" if r.from_partial_chunk else ""
    print(f"recovered {r.messages} messages{partial} into {args.bag} (original kept as {r.original})")
    for skipped in r.skipped:
        print(f"wfm bag-recover: could not recover {skipped}", file=sys.stderr)
    return 0


def cmd_control_start(args: argparse.Namespace) -> int:
    from wfm_core.parameters import save_parameter_set
    from wfm_core.validation import control_start

    if not (args.ce_law or args.titin_off or args.hold_mechanism or args.series_titin_variant
            or args.series_element):
        raise ValueError("nothing to change: give --ce-law, --titin-off, --hold-mechanism, --series-element "
                         "and/or --series-titin-variant")
    save_parameter_set(control_start(load_parameter_set(args.source), args.ce_law, args.titin_off,
                                     args.hold_mechanism, args.series_titin_variant, args.series_element), args.out)
    load_parameter_set(args.out)  # what we write must read back
    print(f"wrote {args.out}")
    return 0


def cmd_validation_tables(args: argparse.Namespace) -> int:
    from wfm_core.validation import print_tables

    print_tables(Path(args.results), Path(args.data_dir), Path(args.fitted))
    return 0


def cmd_hold_prediction(args: argparse.Namespace) -> int:
    from wfm_core.validation import HOLD_TRIALS, hold_predictions

    protocol = load_protocol(args.protocol)
    times = tuple(args.times)
    print(f"FE [N] of {HOLD_TRIALS[0]} above {HOLD_TRIALS[1]} ({protocol.name}), stimulation held "
          f"{args.hold:g} s after the ramp; PFE above {HOLD_TRIALS[2]} 2 s after deactivation")
    print("| model | parameter set | " + " | ".join(f"FE at {x:g} s" for x in times) + " | PFE |")
    print("|---|---|" + "---|" * (len(times) + 1))
    for path in args.params:
        pset = load_parameter_set(path)
        fitted = pset.extra.get("fitted") or {}
        kind = args.model or fitted.get("model")
        if kind not in MODEL_KINDS:
            raise ValueError(f"{path}: not a fitted set naming its model; give --model")
        model = make_model(kind, pset, topology=args.topology or fitted.get("topology"))
        p = hold_predictions(model, protocol, args.hold, times, dt=args.dt)
        print(f"| {kind} | {Path(path).stem} | " + " | ".join(f"{x:.2f}" for x in p["fe_N"]) +
              f" | {p['pfe_N'][0]:.2f} |")
    return 0


def cmd_body(args: argparse.Namespace) -> int:
    from dataclasses import replace

    from wfm_core.bodies.mujoco_body import MuJoCoBody
    from wfm_core.bodies.protocol import load_body_protocol
    from wfm_core.bodies.run import BodyRun, empty_run, run_body, summary, write_body_csv
    from wfm_core.progress import progress
    from wfm_core.validation import control_start

    params = load_set_for(args)
    protocol = load_body_protocol(args.activation)
    if args.duration is not None:
        protocol = replace(protocol, duration=args.duration)
    mjcf = args.mjcf or protocol.model
    if mjcf is None:
        raise ValueError("no body: give --mjcf (an MJCF file or a MyoSuite model name), or name one in the "
                         "protocol's model:")
    muscles = args.muscles or protocol.driven_muscles
    variants = [("", params, False)]
    if args.beside == "titin-off":
        variants.append(("titin off", control_start(params, titin_off=True), False))
    elif args.beside == "native":
        variants.append(("MuJoCo muscle", params, True))
    out = Path(args.out)
    # The run beside is kept too, in its own CSV beside --out (…_titin-off.csv, …_native.csv).
    beside_out = out.with_name(f"{out.stem}_{args.beside}{out.suffix or '.csv'}") if args.beside else None
    if args.frames:
        check_output(args.frames)  # before the run, as the other outputs are
    with outputs_together(args.out, beside_out, args.plot) as (csv_tmp, beside_tmp, plot_tmp):
        runs: list[BodyRun] = []
        for label, pset, native in variants:
            body = MuJoCoBody(mjcf, args.model, pset, topology=args.topology, muscle_names=muscles, native=native,
                              passive=args.passive)
            if not runs:
                body_of_first = body
                for name, why in body.left_to_mujoco.items():
                    print(f"wfm body: {name} left to MuJoCo's own muscle ({why}); name it in --muscles to refuse "
                          f"the run instead", file=sys.stderr)
            steps = int(round(protocol.duration / body.dt)) + 1
            print(f"{label or args.model}: {steps} steps of {body.dt * 1e3:g} ms, {len(body.muscles)} muscles driven "
                  f"({'MuJoCo muscle' if native else params.name})", flush=True)
            with progress(steps, f"body {label or args.model}", "step") as bar:
                run = run_body(body, protocol, on_step=lambda done, total: bar.update(1))
            runs.append(run)
            print(f"{label or args.model}: {summary(run)}")
            if run.interrupted_at is not None or run.unstable is not None:
                break
        header = {"mjcf": str(body.path), "model": args.model, "parameter_set": str(args.params),
                  "protocol": str(args.activation), "dt_s": f"{body.dt:g}",
                  "driven_muscles": " ".join(runs[0].muscle_names),
                  "columns": "joint positions in rad (hinge) or m (slide); lengths m; velocities m/s "
                             "(lengthening positive); activation 1 (commanded); forces N (tension positive)"}
        assert csv_tmp is not None  # --out is required
        write_body_csv(runs[0], csv_tmp, header)
        if beside_tmp is not None:
            # Written even when the beside run was never reached (an interrupt): empty, with its header.
            beside_run = runs[1] if len(runs) > 1 else empty_run(runs[0])
            write_body_csv(beside_run, beside_tmp, {**header, "beside": variants[1][0]})
        if plot_tmp is not None:
            from wfm_core.plotting import plot_body_runs

            labels = [label or args.model for label, _, _ in variants][:len(runs)]
            plot_body_runs(runs, labels, plot_tmp, f"{protocol.name} | {Path(str(body.path)).name} | "
                                                  f"{args.model} | {params.name}")
    print(f"wrote {', '.join(str(p) for p in (args.out, beside_out, args.plot) if p)}")
    if args.frames and runs[0].time.size:
        # Rendered after the run's files are in place: a machine without an offscreen
        # OpenGL context loses the pictures, not the run.
        from wfm_core.bodies.render import RenderError, render_strip

        try:
            with outputs_together(args.frames) as (frames_tmp,):
                assert frames_tmp is not None
                render_strip(body_of_first, runs[0], frames_tmp)
        except RenderError as exc:
            print(f"wfm body: error: {exc}; the run's CSV was written, no frames", file=sys.stderr)
            return 2
        print(f"wrote {args.frames}")
    if runs[-1].interrupted_at is not None:
        print(f"wfm body: interrupted at {runs[-1].interrupted_at:.3f} s; what ran until then was written",
              file=sys.stderr)
        return 130
    if runs[-1].unstable is not None:
        print(f"wfm body: error: {body.path}: {runs[-1].unstable}; every step before it was written", file=sys.stderr)
        return 3
    return 0


def cmd_compile(args: argparse.Namespace) -> int:
    import time

    from wfm_core.models.warm import compile_all
    from wfm_core.physics.jit import SOURCE_DIGEST, cache_root

    start = time.perf_counter()
    labels = compile_all()
    print(f"compiled or loaded {len(labels)} model variants in {time.perf_counter() - start:.1f} s "
          f"(cache {cache_root() / SOURCE_DIGEST})")
    return 0


def _model_options(p: argparse.ArgumentParser, *, params_default: Path | None = None,
                   params_help: str = "parameter set YAML (config/parameter_sets/)") -> None:
    p.add_argument("--model", required=True, choices=MODEL_KINDS,
                   help="muscle model: the winding filament model with exponential or linear titin, the "
                        "series-titin model, or the Hill-type baseline")
    if params_default is None:
        p.add_argument("--params", required=True, help=params_help)
    else:
        p.add_argument("--params", default=str(params_default),
                       help=f"{params_help} (default: the cat soleus set, {os.path.relpath(params_default)})")
    p.add_argument("--topology", choices=TOPOLOGIES, help="WFM only: override options.wfm_topology")


def _data_options(p: argparse.ArgumentParser, *, stimulation_override: bool = True) -> None:
    p.add_argument("--data", nargs="+", default=[os.path.relpath(f) for f in HERZOG_LEONARD_FILES],
                   help="files in the Herzog & Leonard CSV format (default: the two the repository carries, "
                        "data/herzog_leonard_2002/)")
    if stimulation_override:
        p.add_argument("--stim-on", type=float, help="override the derived stimulation start [s]")
        p.add_argument("--stim-off", type=float, help="override the derived stimulation end [s]")


def _step_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--dt", type=_positive_float, default=REALTIME_DT, help="step [s] (default 0.001)")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="wfm", description="Titin-based muscle models: simulate, fit, evaluate.")
    parser.add_argument("--version", action="version", version=f"wfm {__version__}")
    sub = parser.add_subparsers(dest="command", required=True)

    sim = sub.add_parser("simulate", help="run a protocol on a model and write a CSV (and a plot)")
    _model_options(sim)
    sim.add_argument("--protocol", required=True, help="protocol YAML")
    sim.add_argument("--out", required=True, help="CSV to write (units in the header)")
    sim.add_argument("--plot", help="PNG of length, activation and forces")
    sim.add_argument("--trial", action="append", help="run only this trial id (repeatable)")
    _step_option(sim)
    sim.set_defaults(func=cmd_simulate)

    ev = sub.add_parser("evaluate", help="score a model against measured trials: R^2 and force enhancement")
    _model_options(ev)
    _data_options(ev)
    ev.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    ev.add_argument("--plot", metavar="DIR", help="write measured vs simulated plots to DIR")
    ev.add_argument("--protocol", help="drive the model with this protocol's trials (same ids as the data's) "
                    "instead of the measured length records: what a ROS replay of the protocol does")
    ev.add_argument("--score-stretch", type=_positive_float, nargs="+", metavar="MM",
                    help="score only the active stretches of this amplitude [mm] (the other trials are simulated as "
                         "their references): the held-out trials of `fit --leave-out-stretch`")
    calibration = ev.add_mutually_exclusive_group()
    calibration.add_argument("--calibrate-strength", action="store_true",
                             help="first refit max_isometric_force alone, per file, to that file's isometric trials "
                             "(the session's strength), then score every trial with its file's value")
    calibration.add_argument("--calibrate-session", action="store_true",
                             help="as --calibrate-strength, refitting the strength and the activation and "
                             "deactivation time constants (what a session's isometric trials decide)")
    _step_option(ev)
    ev.set_defaults(func=cmd_evaluate)

    un = sub.add_parser("uncertainty", help="bootstrap intervals or profile likelihoods of the fitted "
                        "parameters, each replicate refitted as `fit` does, on Dask (a LocalCluster by default)")
    _model_options(un, params_default=None, params_help="parameter set YAML; its `fit: true` entries are fitted "
                   "first (the point fit) and then refitted in every replicate")
    _data_options(un)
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
    _step_option(un)
    un.set_defaults(func=cmd_uncertainty)

    bl = sub.add_parser("baseline", help="score the recordings-alone predictor: the other sessions' traces of "
                        "each trial, as 'evaluate' scores a model (the ceiling for one muscle)")
    _data_options(bl, stimulation_override=False)
    bl.add_argument("--from", dest="sessions", nargs="+", metavar="CSV",
                    help="the other sessions' recordings whose traces of the same trials predict --data")
    bl.add_argument("--calibrate-strength", action="store_true",
                    help="scale each other session's traces by the two sessions' isometric force ratio at the lengths "
                         "both have (one number per pair, as `evaluate --calibrate-strength` calibrates a model)")
    bl.add_argument("--across-speeds", action="store_true",
                    help=f"allow traces at stretch speeds more than {1.5:g} times apart (extrapolation in speed, "
                         "not a ceiling: refused otherwise)")
    bl.add_argument("--interpolate-stretch", type=_positive_float, nargs="+", metavar="MM",
                    help="instead: predict each active stretch of this amplitude [mm] from the same session's "
                         "stretches of the amplitudes either side (the ceiling of `fit --leave-out-stretch`)")
    bl.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    bl.set_defaults(func=cmd_baseline)

    ft = sub.add_parser("fit", help="fit a model's free parameters to measured trials")
    _model_options(ft, params_default=DEFAULT_START,
                   params_help="starting parameter set YAML; its `fit: true` entries are fitted")
    _data_options(ft)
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
    ft.add_argument("--leave-out-stretch", type=_positive_float, nargs="+", default=[], metavar="MM",
                    help="leave the active stretches of this amplitude [mm] out of the fit (leave-one-amplitude-out: "
                         "score them with `evaluate --score-stretch`)")
    ft.add_argument("--impedance-targets", metavar="DIR",
                    help="also fit K and B to Kirsch et al. 1994 Fig. 12 in DIR (data/kirsch_1994): a joint objective "
                         "(wfm_core.fitting)")
    ft.add_argument("--impedance-weight", type=_positive_float, default=1.0,
                    help="weight of the impedance errors against the force residuals (default 1: a relative error e "
                         "on every target costs as much as e newtons RMS on every force sample)")
    ft.add_argument("--impedance-forces", type=_positive_float, nargs="+", default=[1.0, 3.0, 5.0, 9.0, 11.0],
                    help="mean forces [N] of the impedance targets (default 1 3 5 9 11)")
    _step_option(ft)
    ft.set_defaults(func=cmd_fit)

    sw = sub.add_parser("sweep", help="mean R^2 over trials as one parameter varies (sensitivity study)")
    _model_options(sw, params_default=DEFAULT_START,
                   params_help="parameter set YAML; every parameter but --param is held at its value")
    _data_options(sw, stimulation_override=False)
    sw.add_argument("--param", required=True, help="parameter to vary (a name the model uses, e.g. titin_exp_rate)")
    sw.add_argument("--from", dest="start", type=float, required=True, help="first value, in the file's unit")
    sw.add_argument("--to", dest="stop", type=float, required=True, help="last value, in the file's unit")
    sw.add_argument("--n", type=int, default=50, help="number of values (default 50)")
    sw.add_argument("--window", choices=("stretch", "hold", "stimulated"), default="stretch",
                    help="the trial window R^2 is computed in (default: stretch, as LeMoyne et al. 2014)")
    sw.add_argument("--json", metavar="FILE", help="write the profile as JSON (input of 'wfm anova')")
    sw.add_argument("--plot", metavar="PNG", help="the profile as a PNG (like LeMoyne 2014 Fig. 3)")
    _step_option(sw)
    sw.set_defaults(func=cmd_sweep)

    an = sub.add_parser("anova", help="one-way ANOVA of sweep profiles written by 'wfm sweep --json'")
    an.add_argument("sweeps", nargs="+", help="profiles (JSON) written by 'wfm sweep --json'")
    an.add_argument("--plot", metavar="PNG", help="both profiles in one figure (like LeMoyne 2014 Fig. 3)")
    an.set_defaults(func=cmd_anova)

    impedance_commands = (
        ("impedance", cmd_impedance, "stiffness and damping under Kirsch 1994 random perturbations"),
        ("impedance-table", cmd_impedance_table, "K and B against mean force, next to Kirsch 1994 Fig. 12"),
        ("frequency-response", cmd_frequency_response, "gain against frequency, next to Kirsch 1994 Fig. 3"),
    )
    for name, func, text in impedance_commands:
        im = sub.add_parser(name, help=text)
        _model_options(im)
        if name == "impedance":
            im.add_argument("--force", type=_positive_float, required=True, help="mean force [N]")
        elif name == "frequency-response":
            im.add_argument("--force", type=_positive_float, default=5.0, help="mean force [N] (default 5, as Fig. 3)")
            im.add_argument("--kirsch", default=str(DEFAULT_KIRSCH), help="folder of the Kirsch 1994 files")
        else:
            im.add_argument("--forces", type=_positive_float, nargs="+", default=[1.0, 2.0, 3.0, 5.0, 7.0, 9.0, 11.0],
                            help="mean forces [N]")
            im.add_argument("--kirsch", default=str(DEFAULT_KIRSCH), help="folder of the Kirsch 1994 files")
        amplitude = 1.6 if name == "frequency-response" else 0.8  # Kirsch's Fig. 3 and Fig. 12
        im.add_argument("--amplitude", type=_positive_float, default=amplitude,
                        help=f"peak length change [mm] (default {amplitude:g})")
        if name != "frequency-response":  # which runs both of Fig. 3's bands, 15 and 90 Hz
            im.add_argument("--bandwidth", type=_positive_float, default=35.0, help="noise bandwidth [Hz] (default 35)")
        im.add_argument("--seed", type=int, default=0, help="noise seed (default 0)")
        im.set_defaults(func=func)

    ia = sub.add_parser("impedance-amplitude", help="K and B against perturbation amplitude and bandwidth "
                        "(Kirsch 1994: stiffness falls as the amplitude grows)")
    _model_options(ia)
    ia.add_argument("--force", type=_positive_float, default=5.0, help="mean force [N] (default 5)")
    ia.add_argument("--amplitudes", type=_positive_float, nargs="+", default=[0.4, 0.8, 1.2, 1.6],
                    help="peak length changes [mm] (default 0.4 0.8 1.2 1.6, Kirsch's range)")
    ia.add_argument("--bandwidths", type=_positive_float, nargs="+", default=[15.0, 35.0, 90.0],
                    help="noise bandwidths [Hz] (default 15 35 90)")
    ia.add_argument("--seed", type=int, default=0, help="noise seed (default 0)")
    ia.set_defaults(func=cmd_impedance_amplitude)

    pfd = sub.add_parser("protocol-from-data", help="derive a protocol file from measured files")
    _data_options(pfd, stimulation_override=False)
    pfd.add_argument("--out", required=True, help="protocol YAML to write")
    pfd.add_argument("--name", required=True, help="the protocol's name (its `name:` field)")
    pfd.add_argument("--sample-rate", type=_positive_float, default=1000.0, help="replay rate [Hz]")
    pfd.add_argument("--rest", type=_positive_float, default=2.0, help="rest between trials [s]")
    pfd.set_defaults(func=cmd_protocol_from_data)

    bi = sub.add_parser("bag-info", help="topics, counts, duration and trials of a recorded bag")
    bi.add_argument("bag", help="bag folder (metadata.yaml + .mcap)")
    bi.add_argument("--forces", action="store_true", help="also print each trial's recorded forces")
    bi.add_argument("--topic", default="/states", help="state-record topic for --forces (default /states)")
    bi.set_defaults(func=cmd_bag_info)
    be = sub.add_parser("bag-eval", help="score a recorded replay against measured trials (as 'evaluate')")
    be.add_argument("bag", help="bag folder of a replay (trial markers and state records)")
    _data_options(be)
    be.add_argument("--topic", default="/states", help="state-record topic (default /states)")
    be.add_argument("--muscle", type=_index, default=0, help="muscle index within the records (default 0)")
    be.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    be.add_argument("--plot", metavar="DIR", help="write measured vs recorded plots to DIR")
    be.set_defaults(func=cmd_bag_eval)
    br = sub.add_parser("bag-recover", help="make a bag whole after its recorder was killed")
    br.add_argument("bag", help="bag folder without metadata.yaml")
    br.set_defaults(func=cmd_bag_recover)
    cs = sub.add_parser("control-start", help="a starting set for the validation controls (scripts/validate.sh)")
    cs.add_argument("source", help="starting parameter set YAML")
    cs.add_argument("out", help="the variant to write")
    cs.add_argument("--ce-law", choices=CE_LAWS, help="the WFM's CE law (options.wfm_ce_law), nothing else changed")
    cs.add_argument("--titin-off", action="store_true",
                    help="titin's spring constants held at their lower bounds and, with its release time, not fitted")
    cs.add_argument("--hold-mechanism", type=_hold_mechanism, metavar="NAME[+NAME...]",
                    help="a candidate hold mechanism (options.wfm_hold_mechanism, docs/models.md: "
                         f"{', '.join(m for m in HOLD_MECHANISMS if m != 'none')}), or several joined by '+', their "
                         "parameters fitted as the source marks them")
    cs.add_argument("--series-element", choices=("tendon",),
                    help="the WFM's series element as a tendon, slack in compression (options.wfm_series_element)")
    cs.add_argument("--series-titin-variant", choices=[v for v in SERIES_TITIN_VARIANTS if v != "as_written"],
                    help="the series-titin model's variant (options.series_titin_variant, docs/models.md)")
    cs.set_defaults(func=cmd_control_start)
    vt = sub.add_parser("validation-tables", help="the tables of docs/validation.md from scripts/validate.sh's results")
    vt.add_argument("--results", default=str(PACKAGE_ROOT / "docs" / "validation"),
                    help="folder scripts/validate.sh wrote (default docs/validation)")
    vt.add_argument("--fitted", default=str(PACKAGE_ROOT / "config" / "parameter_sets" / "fitted"),
                    help="folder of the in-sample fitted sets (default config/parameter_sets/fitted)")
    vt.add_argument("--data-dir", default=str(HERZOG_LEONARD_DIR),
                    help="the Herzog & Leonard recordings, for the reproducibility tables")
    vt.set_defaults(func=cmd_validation_tables)
    hp = sub.add_parser("hold-prediction", help="FE over a long stimulated hold after a stretch, per model")
    hp.add_argument("--params", nargs="+", required=True, help="parameter sets (fitted ones name their model)")
    hp.add_argument("--model", choices=MODEL_KINDS, help="model kind (default: the one each fitted set names)")
    hp.add_argument("--topology", choices=TOPOLOGIES, help="WFM topology (default: the set's)")
    hp.add_argument("--protocol", default=str(PACKAGE_ROOT / "config" / "protocols" / "herzog_leonard_2002_fig7.yaml"),
                    help="protocol holding the trials 7A/50 and 7A/44")
    hp.add_argument("--hold", type=_positive_float, default=30.0, help="stimulated hold after the ramp [s]")
    hp.add_argument("--times", type=_positive_float, nargs="+", default=[5.0, 10.0, 20.0, 30.0],
                    help="when FE is read, after the ramp [s]")
    _step_option(hp)
    hp.set_defaults(func=cmd_hold_prediction)
    bo = sub.add_parser("body", help="drive a MuJoCo/MyoSuite body's muscles with a model (docs/bodies.md)")
    _model_options(bo)
    bo.add_argument("--activation", required=True,
                    help="a body protocol (YAML: activations, loads, posture; config/bodies/) or a CSV of "
                         "activations (time_s, then one column per muscle)")
    bo.add_argument("--mjcf", help="MJCF file or MyoSuite model name (myoelbow, osl, ...); default: the "
                                   "protocol's model")
    bo.add_argument("--muscles", nargs="+", help="the actuators our model drives (default: the protocol's "
                                                 "driven_muscles, else every muscle actuator)")
    bo.add_argument("--duration", type=_positive_float, help="override the protocol's duration [s]")
    bo.add_argument("--beside", choices=("titin-off", "native"),
                    help="also run the same set with titin off, or MuJoCo's own muscles, and plot both")
    bo.add_argument("--passive", choices=("set", "body"), default="set",
                    help="each driven muscle's passive force-length curve: the parameter set's, scaled (default), "
                         "or fitted to the body's own muscle (for bodies whose muscles reach lengths the set's "
                         "curve was never fitted at, such as the osl leg)")
    bo.add_argument("--out", required=True, help="CSV to write: every step's joint positions and each muscle's "
                                                 "length, velocity, activation and forces; with --beside, that "
                                                 "run also goes to OUT_titin-off.csv or OUT_native.csv")
    bo.add_argument("--plot", help="PNG of joint positions and muscle forces")
    bo.add_argument("--frames", help="PNG strip of the body rendered at six times of the run (MuJoCo's offscreen "
                                     "renderer; EGL unless MUJOCO_GL names another)")
    bo.set_defaults(func=cmd_body)
    co = sub.add_parser("compile", help="compile every model's physics into the on-disk cache (setup runs it)")
    co.set_defaults(func=cmd_compile)
    return parser


def _warning_line(message, category, filename, lineno, file=None, line=None) -> None:
    """Warnings as one line each on stderr, `wfm <command>: warning: ...`."""
    print(f"wfm: warning: {message}", file=sys.stderr)


def main(argv: list[str] | None = None) -> int:
    import warnings

    args = build_parser().parse_args(argv)
    warnings.showwarning = _warning_line
    try:
        return args.func(args)
    except USER_ERRORS as exc:
        msg = exc.args[0] if isinstance(exc, KeyError) and exc.args else exc
        print(f"wfm {args.command}: error: {msg}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        # Ctrl-C: one line, no traceback; outputs are replaced whole or not at all, and an
        # uncertainty job keeps what it checkpointed (a rerun resumes).
        print(f"wfm {args.command}: interrupted; no output was left half-written", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
