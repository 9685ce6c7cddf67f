"""`wfm impedance`, `impedance-table`, `impedance-amplitude` and `frequency-response`: a
model's stiffness and damping under Kirsch et al. 1994's random perturbations, against
mean force (their Fig. 12), amplitude and bandwidth, and frequency (their Fig. 3)."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from wfm_core.cli.options import DEFAULT_KIRSCH, load_set_for, model_options, positive_float
from wfm_core.models import make_model

FIG12_AMPLITUDE_MM, FIG3_AMPLITUDE_MM = 0.8, 1.6  # Kirsch's Fig. 12 and Fig. 3 [mm]
# Kirsch 1994 Fig. 3's two series (data/README.md), and the frequencies [Hz] compared.
FIG3_SERIES = (("Curve2", 15.0, (2.0, 5.0, 10.0, 15.0)), ("Curve1", 90.0, (2.0, 10.0, 30.0, 60.0, 90.0)))


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    im = sub.add_parser("impedance", help="stiffness and damping under Kirsch 1994 random perturbations")
    model_options(im)
    im.add_argument("--force", type=positive_float, required=True, help="mean force [N]")
    _perturbation_options(im, FIG12_AMPLITUDE_MM, bandwidth=True)
    im.set_defaults(func=cmd_impedance)

    it = sub.add_parser("impedance-table", help="K and B against mean force, next to Kirsch 1994 Fig. 12")
    model_options(it)
    it.add_argument("--forces", type=positive_float, nargs="+", default=[1.0, 2.0, 3.0, 5.0, 7.0, 9.0, 11.0],
                    help="mean forces [N]")
    it.add_argument("--kirsch", default=str(DEFAULT_KIRSCH), help="folder of the Kirsch 1994 files")
    _perturbation_options(it, FIG12_AMPLITUDE_MM, bandwidth=True)
    it.set_defaults(func=cmd_impedance_table)

    fr = sub.add_parser("frequency-response", help="gain against frequency, next to Kirsch 1994 Fig. 3")
    model_options(fr)
    fr.add_argument("--force", type=positive_float, default=5.0, help="mean force [N] (default 5, as Fig. 3)")
    fr.add_argument("--kirsch", default=str(DEFAULT_KIRSCH), help="folder of the Kirsch 1994 files")
    _perturbation_options(fr, FIG3_AMPLITUDE_MM, bandwidth=False)  # it runs both of Fig. 3's bands, 15 and 90 Hz
    fr.set_defaults(func=cmd_frequency_response)

    ia = sub.add_parser("impedance-amplitude", help="K and B against perturbation amplitude and bandwidth "
                        "(Kirsch 1994: stiffness falls as the amplitude grows)")
    model_options(ia)
    ia.add_argument("--force", type=positive_float, default=5.0, help="mean force [N] (default 5)")
    ia.add_argument("--amplitudes", type=positive_float, nargs="+", default=[0.4, 0.8, 1.2, 1.6],
                    help="peak length changes [mm] (default 0.4 0.8 1.2 1.6, Kirsch's range)")
    ia.add_argument("--bandwidths", type=positive_float, nargs="+", default=[15.0, 35.0, 90.0],
                    help="noise bandwidths [Hz] (default 15 35 90)")
    ia.add_argument("--seed", type=int, default=0, help="noise seed (default 0)")
    ia.set_defaults(func=cmd_impedance_amplitude)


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
