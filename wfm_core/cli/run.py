"""`wfm simulate`, `evaluate`, `baseline` and `protocol-from-data`: a protocol run on a
model, a model or the recordings alone scored against measured trials, and a protocol
derived from measured files."""

from __future__ import annotations

import argparse
import json

import numpy as np

from wfm_core.atomic import atomic_write, outputs_together
from wfm_core.cli.options import (
    data_options,
    load_set_for,
    model_options,
    positive_float,
    report_evaluation,
    step_option,
)
from wfm_core.driver import run_protocol
from wfm_core.experiments import protocol_document_from_data
from wfm_core.io import write_runs_csv
from wfm_core.models import make_model
from wfm_core.protocols import load_protocol, protocol_from_document
from wfm_core.safe_io import dump_yaml


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    sim = sub.add_parser("simulate", help="run a protocol on a model and write a CSV (and a plot)")
    model_options(sim)
    sim.add_argument("--protocol", required=True, help="protocol YAML")
    sim.add_argument("--out", required=True, help="CSV to write (units in the header)")
    sim.add_argument("--plot", help="PNG of length, activation and forces")
    sim.add_argument("--trial", action="append", help="run only this trial id (repeatable)")
    step_option(sim)
    sim.set_defaults(func=cmd_simulate)

    ev = sub.add_parser("evaluate", help="score a model against measured trials: R^2 and force enhancement")
    model_options(ev)
    data_options(ev)
    ev.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    ev.add_argument("--plot", metavar="DIR", help="write measured vs simulated plots to DIR")
    ev.add_argument("--protocol", help="drive the model with this protocol's trials (same ids as the data's) "
                    "instead of the measured length records: what a ROS replay of the protocol does")
    ev.add_argument("--score-stretch", type=positive_float, nargs="+", metavar="MM",
                    help="score only the active stretches of this amplitude [mm] (the other trials are simulated as "
                         "their references): the held-out trials of `fit --leave-out-stretch`")
    calibration = ev.add_mutually_exclusive_group()
    calibration.add_argument("--calibrate-strength", action="store_true",
                             help="first refit max_isometric_force alone, per file, to that file's isometric trials "
                             "(the session's strength), then score every trial with its file's value")
    calibration.add_argument("--calibrate-session", action="store_true",
                             help="as --calibrate-strength, refitting the strength and the activation and "
                             "deactivation time constants (what a session's isometric trials decide)")
    step_option(ev)
    ev.set_defaults(func=cmd_evaluate)

    bl = sub.add_parser("baseline", help="score the recordings-alone predictor: the other sessions' traces of "
                        "each trial, as 'evaluate' scores a model (the ceiling for one muscle)")
    data_options(bl, stimulation_override=False)
    bl.add_argument("--from", dest="sessions", nargs="+", metavar="CSV",
                    help="the other sessions' recordings whose traces of the same trials predict --data")
    bl.add_argument("--calibrate-strength", action="store_true",
                    help="scale each other session's traces by the two sessions' isometric force ratio at the lengths "
                         "both have (one number per pair, as `evaluate --calibrate-strength` calibrates a model)")
    bl.add_argument("--across-speeds", action="store_true",
                    help=f"allow traces at stretch speeds more than {1.5:g} times apart (extrapolation in speed, "
                         "not a ceiling: refused otherwise)")
    bl.add_argument("--interpolate-stretch", type=positive_float, nargs="+", metavar="MM",
                    help="instead: predict each active stretch of this amplitude [mm] from the same session's "
                         "stretches of the amplitudes either side (the ceiling of `fit --leave-out-stretch`)")
    bl.add_argument("--json", action="store_true", help="print one JSON object instead of a table")
    bl.set_defaults(func=cmd_baseline)

    pfd = sub.add_parser("protocol-from-data", help="derive a protocol file from measured files")
    data_options(pfd, stimulation_override=False)
    pfd.add_argument("--out", required=True, help="protocol YAML to write")
    pfd.add_argument("--name", required=True, help="the protocol's name (its `name:` field)")
    pfd.add_argument("--sample-rate", type=positive_float, default=1000.0, help="replay rate [Hz]")
    pfd.add_argument("--rest", type=positive_float, default=2.0, help="rest between trials [s]")
    pfd.set_defaults(func=cmd_protocol_from_data)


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
    return report_evaluation(args, result, experiments, runs, f"{name} | {params.name}")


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


def cmd_protocol_from_data(args: argparse.Namespace) -> int:
    doc = protocol_document_from_data(args.data, args.name, args.sample_rate, args.rest)
    protocol_from_document(doc, f"{args.out} (as derived)")  # validated before anything is written
    with atomic_write(args.out) as fh:
        fh.write(f"# Generated by: wfm protocol-from-data --data {' '.join(args.data)} --name {args.name}\n")
        dump_yaml(doc, fh)
    print(f"wrote {args.out} ({len(doc['trials'])} trials)")
    return 0
