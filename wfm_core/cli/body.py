"""`wfm body`: a body protocol run on a MuJoCo/MyoSuite body whose muscles a model drives
(wfm_core.bodies.run), optionally beside the same set with titin off or MuJoCo's own
muscles; the CSVs, a plot and a frame strip written (docs/bodies.md)."""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

from wfm_core.atomic import check_output, finish_before_interrupt, outputs_together
from wfm_core.cli.options import load_set_for, model_options, positive_float


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    bo = sub.add_parser("body", help="drive a MuJoCo/MyoSuite body's muscles with a model (docs/bodies.md)")
    model_options(bo)
    bo.add_argument("--activation", required=True,
                    help="a body protocol (YAML: activations, loads, posture; config/bodies/) or a CSV of "
                         "activations (time_s, then one column per muscle)")
    bo.add_argument("--mjcf", help="MJCF file or MyoSuite model name (myoelbow, osl, ...); default: the "
                                   "protocol's model")
    bo.add_argument("--muscles", nargs="+", help="the actuators our model drives (default: the protocol's "
                                                 "driven_muscles, else every muscle actuator)")
    bo.add_argument("--duration", type=positive_float, help="override the protocol's duration [s]")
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


def cmd_body(args: argparse.Namespace) -> int:
    from wfm_core.bodies.protocol import load_body_protocol
    from wfm_core.bodies.run import BodyRun, Variant, run_variants, summary

    params = load_set_for(args)
    protocol = load_body_protocol(args.activation)
    if args.duration is not None:
        protocol = replace(protocol, duration=args.duration)
    mjcf = args.mjcf or protocol.model
    if mjcf is None:
        raise ValueError("no body: give --mjcf (an MJCF file or a MyoSuite model name), or name one in the "
                         "protocol's model:")
    variants = _variants(args, params)
    out = Path(args.out)
    # The run beside is kept too, in its own CSV beside --out (…_titin-off.csv, …_native.csv).
    beside_out = out.with_name(f"{out.stem}_{args.beside}{out.suffix or '.csv'}") if args.beside else None
    for path in (args.frames, args.out, beside_out, args.plot):
        if path is not None:
            check_output(path)  # before the run, as outputs_together would

    def on_start(variant: Variant, body, steps: int) -> None:
        if variant is variants[0]:
            for name, why in body.left_to_mujoco.items():
                print(f"wfm body: {name} left to MuJoCo's own muscle ({why}); name it in --muscles to refuse "
                      f"the run instead", file=sys.stderr)
        print(f"{variant.label}: {steps} steps of {body.dt * 1e3:g} ms, {len(body.muscles)} muscles driven "
              f"({'MuJoCo muscle' if variant.native else params.name})", flush=True)

    def on_end(variant: Variant, run: BodyRun) -> None:
        print(f"{variant.label}: {summary(run)}")

    runs, bodies = run_variants(mjcf, args.model, variants, protocol, topology=args.topology,
                                muscle_names=args.muscles or protocol.driven_muscles, passive=args.passive,
                                on_start=on_start, on_end=on_end)
    held = _write_run_files(args, protocol, params.name, variants, runs, bodies[-1], beside_out)
    print(f"wrote {', '.join(str(p) for p in (args.out, beside_out, args.plot) if p)}")
    if held:
        print("wfm body: interrupted while the run's files were written; they were written whole, no frames",
              file=sys.stderr)
        return 130
    if args.frames and runs[0].time.size and not _render_frames(args.frames, bodies[0], runs[0]):
        return 2
    if runs[-1].interrupted_at is not None:
        print(f"wfm body: interrupted at {runs[-1].interrupted_at:.3f} s; what ran until then was written",
              file=sys.stderr)
        return 130
    if runs[-1].unstable is not None:
        print(f"wfm body: error: {bodies[-1].path}: {runs[-1].unstable}; every step before it was written",
              file=sys.stderr)
        return 3
    return 0


def _variants(args: argparse.Namespace, params) -> list:
    """The run, and with --beside the one beside it (titin off, or MuJoCo's own muscles)."""
    from wfm_core.bodies.run import Variant
    from wfm_core.validation import control_start

    variants = [Variant(args.model, params)]
    if args.beside == "titin-off":
        variants.append(Variant("titin off", control_start(params, titin_off=True)))
    elif args.beside == "native":
        variants.append(Variant("MuJoCo muscle", params, native=True))
    return variants


def _write_run_files(args: argparse.Namespace, protocol, set_name: str, variants: list, runs: list, body,
                     beside_out: Path | None) -> bool:
    """The CSV of the run (and of the one beside it) and the plot, replaced together.
    The run is done (or was stopped, which run_body keeps): a Ctrl-C while they are
    written waits until they are in place, so that no finished run is lost to it.
    True when such a Ctrl-C came."""
    from wfm_core.bodies.run import empty_run, write_body_csv

    with finish_before_interrupt() as held, outputs_together(args.out, beside_out, args.plot) as (csv_tmp, beside_tmp,
                                                                                                   plot_tmp):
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
            write_body_csv(beside_run, beside_tmp, {**header, "beside": variants[1].label})
        if plot_tmp is not None:
            from wfm_core.plotting import plot_body_runs

            labels = [v.label for v in variants][:len(runs)]
            plot_body_runs(runs, labels, plot_tmp, f"{protocol.name} | {Path(str(body.path)).name} | "
                                                  f"{args.model} | {set_name}")
    return bool(held)


def _render_frames(path: str, body, run) -> bool:
    """The frame strip, rendered after the run's files are in place: a machine without
    an offscreen OpenGL context loses the pictures, not the run. False (and why, on
    stderr) when it could not be rendered."""
    from wfm_core.bodies.render import RenderError, render_strip

    try:
        with outputs_together(path) as (frames_tmp,):
            assert frames_tmp is not None
            render_strip(body, run, frames_tmp)
    except RenderError as exc:
        print(f"wfm body: error: {exc}; the run's CSV was written, no frames", file=sys.stderr)
        return False
    print(f"wrote {path}")
    return True
