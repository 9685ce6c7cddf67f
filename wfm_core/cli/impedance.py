"""`wfm impedance`, `impedance-table`, `impedance-amplitude` and `frequency-response`: a
model's stiffness and damping under Kirsch et al. 1994's random perturbations, against
mean force (their Fig. 12), amplitude and bandwidth, and frequency (their Fig. 3);
`impedance-summary`: all three for every set given, as JSON for the study's tables."""

from __future__ import annotations

import argparse
from pathlib import Path

from wfm_core.cli.options import (
    DEFAULT_KIRSCH,
    assignments_note,
    fitted_model,
    load_set_for,
    model_options,
    positive_float,
    set_option,
)
from wfm_core.models import MODEL_KINDS, TOPOLOGIES, make_model

FIG12_AMPLITUDE_MM, FIG3_AMPLITUDE_MM = 0.8, 1.6  # Kirsch's Fig. 12 and Fig. 3 [mm]


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    im = sub.add_parser("impedance", help="stiffness and damping under Kirsch 1994 random perturbations")
    model_options(im)
    set_option(im)
    im.add_argument("--force", type=positive_float, required=True, help="mean force [N]")
    _perturbation_options(im, FIG12_AMPLITUDE_MM, bandwidth=True)
    im.set_defaults(func=cmd_impedance)

    it = sub.add_parser("impedance-table", help="K and B against mean force, next to Kirsch 1994 Fig. 12")
    model_options(it)
    set_option(it)
    it.add_argument("--forces", type=positive_float, nargs="+", default=[1.0, 2.0, 3.0, 5.0, 7.0, 9.0, 11.0],
                    help="mean forces [N]")
    it.add_argument("--kirsch", default=str(DEFAULT_KIRSCH), help="folder of the Kirsch 1994 files")
    _perturbation_options(it, FIG12_AMPLITUDE_MM, bandwidth=True)
    it.set_defaults(func=cmd_impedance_table)

    fr = sub.add_parser("frequency-response", help="gain against frequency, next to Kirsch 1994 Fig. 3")
    model_options(fr)
    set_option(fr)
    fr.add_argument("--force", type=positive_float, default=5.0, help="mean force [N] (default 5, as Fig. 3)")
    fr.add_argument("--kirsch", default=str(DEFAULT_KIRSCH), help="folder of the Kirsch 1994 files")
    _perturbation_options(fr, FIG3_AMPLITUDE_MM, bandwidth=False)  # it runs both of Fig. 3's bands, 15 and 90 Hz
    fr.set_defaults(func=cmd_frequency_response)

    ia = sub.add_parser("impedance-amplitude", help="K and B against perturbation amplitude and bandwidth "
                        "(Kirsch 1994: stiffness falls as the amplitude grows)")
    model_options(ia)
    set_option(ia)
    ia.add_argument("--force", type=positive_float, default=5.0, help="mean force [N] (default 5)")
    ia.add_argument("--amplitudes", type=positive_float, nargs="+", default=[0.4, 0.8, 1.2, 1.6],
                    help="peak length changes [mm] (default 0.4 0.8 1.2 1.6, Kirsch's range)")
    ia.add_argument("--bandwidths", type=positive_float, nargs="+", default=[15.0, 35.0, 90.0],
                    help="noise bandwidths [Hz] (default 15 35 90)")
    ia.add_argument("--seed", type=int, default=0, help="noise seed (default 0)")
    ia.set_defaults(func=cmd_impedance_amplitude)

    su = sub.add_parser("impedance-summary", help="Fig. 12, the amplitude trend and Fig. 3 for each set, as JSON "
                        "(scripts/validate.sh; `wfm validation-tables` reads them)")
    su.add_argument("--params", nargs="+", required=True, help="parameter sets (fitted ones name their model)")
    su.add_argument("--model", choices=MODEL_KINDS, help="model kind (default: the one each fitted set names)")
    su.add_argument("--topology", choices=TOPOLOGIES, help="WFM topology (default: the set's)")
    su.add_argument("--kirsch", default=str(DEFAULT_KIRSCH), help="folder of the Kirsch 1994 files")
    su.add_argument("--out", required=True, metavar="DIR", help="folder to write SET.json in, one per set")
    su.add_argument("--seed", type=int, default=0, help="noise seed (default 0)")
    su.set_defaults(func=cmd_impedance_summary)


def _perturbation_options(p: argparse.ArgumentParser, amplitude_mm: float, *, bandwidth: bool) -> None:
    p.add_argument("--amplitude", type=positive_float, default=amplitude_mm,
                   help=f"peak length change [mm] (default {amplitude_mm:g})")
    if bandwidth:
        p.add_argument("--bandwidth", type=positive_float, default=35.0, help="noise bandwidth [Hz] (default 35)")
    p.add_argument("--seed", type=int, default=0, help="noise seed (default 0)")


def cmd_impedance(args: argparse.Namespace) -> int:
    from wfm_core.impedance import impedance

    model = make_model(args.model, load_set_for(args), topology=args.topology)
    r = impedance(model, args.force, args.amplitude * 1e-3, args.bandwidth, seed=args.seed)
    print(f"{args.model}{assignments_note(args)}: mean force {r.mean_force_N:.3f} N (activation {r.activation:.4f}, "
          f"length {r.length_m * 1e3:.2f} mm), {args.amplitude:g} mm, {args.bandwidth:g} Hz: "
          f"K = {r.stiffness_N_per_mm:.4g} N/mm, B = {r.damping_Ns_per_mm:.4g} N*s/mm, VAF = {r.vaf:.3f}")
    return 0


def cmd_impedance_table(args: argparse.Namespace) -> int:
    from wfm_core.impedance import KIRSCH_WINDOW_N, fig12_rows

    model = make_model(args.model, load_set_for(args), topology=args.topology)

    def cell(value: float | None) -> str:
        return f"{'-':>8}" if value is None else f"{value:8.3f}"

    print(f"{args.model}{assignments_note(args)}, {args.amplitude:g} mm, {args.bandwidth:g} Hz; Kirsch 1994 Fig. 12 "
          f"soleus (mean of digitised points within {KIRSCH_WINDOW_N:g} N)")
    print(f"{'force [N]':>9} {'K [N/mm]':>9} {'Kirsch K':>9} {'B [N s/mm]':>11} {'Kirsch B':>9} {'VAF':>6}")
    for row in fig12_rows(model, args.kirsch, args.forces, args.amplitude * 1e-3, args.bandwidth, args.seed):
        kirsch_k, kirsch_b = cell(row["kirsch_K_N_per_mm"]), cell(row["kirsch_B_Ns_per_mm"])
        if "unreached" in row:
            print(f"{row['force_N']:9.2f} {'-':>9} {kirsch_k:>9} {'-':>11} {kirsch_b:>9} {'-':>6}  "
                  f"({row['unreached']})")
            continue
        print(f"{row['mean_force_N']:9.2f} {row['K_N_per_mm']:9.3f} {kirsch_k:>9} "
              f"{row['B_Ns_per_mm']:11.4f} {kirsch_b:>9} {row['vaf']:6.3f}")
    return 0


def cmd_impedance_amplitude(args: argparse.Namespace) -> int:
    from wfm_core.impedance import amplitude_rows

    model = make_model(args.model, load_set_for(args), topology=args.topology)
    print(f"{args.model} ({Path(args.params).stem}{assignments_note(args)}) at {args.force:g} N, optimal length: K and "
          "B of the best-fit spring-damper against the perturbation's amplitude and bandwidth (Kirsch et al. 1994: K "
          "falls as the amplitude grows, 0.4-1.6 mm)")
    print(f"{'band [Hz]':>9} {'amplitude [mm]':>14} {'K [N/mm]':>9} {'K / K first':>11} {'B [N s/mm]':>11} "
          f"{'VAF':>6}")
    for row in amplitude_rows(model, args.force, [a * 1e-3 for a in args.amplitudes], args.bandwidths, args.seed):
        print(f"{row['bandwidth_hz']:9g} {row['amplitude_m'] * 1e3:14g} {row['K_N_per_mm']:9.3f} "
              f"{row['K_over_first']:11.3f} {row['B_Ns_per_mm']:11.4f} {row['vaf']:6.3f}")
    return 0


def cmd_frequency_response(args: argparse.Namespace) -> int:
    from wfm_core.impedance import fig3_rows

    model = make_model(args.model, load_set_for(args), topology=args.topology)
    print(f"{args.model} ({Path(args.params).stem}{assignments_note(args)}), {args.amplitude:g} mm at "
          f"{args.force:g} N; Kirsch 1994 Fig. 3 soleus gain (digitised, interpolated)")
    print(f"{'band [Hz]':>9} {'f [Hz]':>7} {'gain [N/mm]':>12} {'Kirsch':>8} {'ratio':>6}")
    for row in fig3_rows(model, args.kirsch, args.force, args.amplitude * 1e-3, args.seed):
        band = row["bandwidth_hz"]
        for f, g, k in zip(row["frequencies_hz"], row["gain_N_per_mm"], row["kirsch_gain_N_per_mm"]):
            print(f"{band:9g} {f:7g} {g:12.3f} {k:8.3f} {g / k:6.2f}")
        print(f"{band:9g} {'K':>7} {row['K_N_per_mm']:12.3f} {'':>8} {'':>6}  (spring-damper fit, "
              f"B {row['B_Ns_per_mm']:.4f} N s/mm)")
    return 0


def cmd_impedance_summary(args: argparse.Namespace) -> int:
    import json

    from wfm_core.atomic import atomic_write
    from wfm_core.impedance import impedance_summary

    out = Path(args.out)
    if not out.is_dir():
        raise FileNotFoundError(f"--out {out}: no such folder; nothing was written")
    models = [(Path(path).stem, *fitted_model(path, args.model, args.topology)) for path in args.params]
    for name, kind, model in models:  # every set read before the first is simulated
        summary = {"parameter_set": name, "model": kind, **impedance_summary(model, args.kirsch, args.seed)}
        with atomic_write(out / f"{name}.json") as fh:
            json.dump(summary, fh, indent=1)
            fh.write("\n")
        print(f"wrote {out / f'{name}.json'}")
    return 0
