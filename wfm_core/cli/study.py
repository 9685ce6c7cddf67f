"""`wfm control-start`, `validation-tables` and `hold-prediction`: the validation study's
starting sets, its tables, and FE over a long hold per model (scripts/validate.sh)."""

from __future__ import annotations

import argparse
from pathlib import Path

from wfm_core.cli.options import fitted_model, hold_mechanism_type, positive_float, step_option
from wfm_core.models import MODEL_KINDS, TOPOLOGIES
from wfm_core.models.series_titin import VARIANTS as SERIES_TITIN_VARIANTS
from wfm_core.models.wfm import CE_LAWS, HOLD_MECHANISMS, STIFFENING_ELEMENTS
from wfm_core.parameters import load_parameter_set
from wfm_core.protocols import load_protocol
from wfm_core.resources import HERZOG_LEONARD_DIR, PACKAGE_ROOT


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    cs = sub.add_parser("control-start", help="a starting set for the validation controls (scripts/validate.sh)")
    cs.add_argument("source", help="starting parameter set YAML")
    cs.add_argument("out", help="the variant to write")
    cs.add_argument("--ce-law", choices=CE_LAWS, help="the WFM's CE law (options.wfm_ce_law), nothing else changed")
    cs.add_argument("--titin-off", action="store_true",
                    help="titin's spring constants held at their lower bounds and, with its release time, not fitted")
    cs.add_argument("--hold-mechanism", type=hold_mechanism_type, metavar="NAME[+NAME...]",
                    help="a candidate hold mechanism (options.wfm_hold_mechanism, docs/models.md: "
                         f"{', '.join(m for m in HOLD_MECHANISMS if m != 'none')}), or several joined by '+', their "
                         "parameters fitted as the source marks them")
    cs.add_argument("--series-element", choices=("tendon", *STIFFENING_ELEMENTS),
                    help="the WFM's series element as a tendon, slack in compression, one that also stiffens with "
                         "its force, its linear stiffness then held at the tendon's own, that one in series with a "
                         "Kelvin-Voigt element, or that with a damper across the stiffening tendon "
                         "(options.wfm_series_element)")
    cs.add_argument("--series-titin-variant", choices=[v for v in SERIES_TITIN_VARIANTS if v != "as_written"],
                    help="the series-titin model's variant (options.series_titin_variant, docs/models.md)")
    cs.add_argument("--free", nargs="+", default=[], metavar="NAME",
                    help="parameters the source holds, fitted here too, each with its reason written into its "
                         "source (those of wfm_core.validation.FREEABLE)")
    cs.set_defaults(func=cmd_control_start)

    vt = sub.add_parser("validation-tables", help="the tables of docs/validation.md from scripts/validate.sh's results")
    vt.add_argument("--results", default=str(PACKAGE_ROOT / "docs" / "validation"),
                    help="folder scripts/validate.sh wrote (default docs/validation)")
    vt.add_argument("--fitted", default=str(PACKAGE_ROOT / "config" / "parameter_sets" / "fitted"),
                    help="folder of the in-sample fitted sets (default config/parameter_sets/fitted)")
    vt.add_argument("--data-dir", default=str(HERZOG_LEONARD_DIR),
                    help="the Herzog & Leonard recordings, for the reproducibility tables")
    vt.add_argument("--out", metavar="MD",
                    help="write them as a Markdown file (docs/validation/tables.md) instead of printing them")
    vt.set_defaults(func=cmd_validation_tables)

    hp = sub.add_parser("hold-prediction", help="FE over a long stimulated hold after a stretch, per model")
    hp.add_argument("--params", nargs="+", required=True, help="parameter sets (fitted ones name their model)")
    hp.add_argument("--model", choices=MODEL_KINDS, help="model kind (default: the one each fitted set names)")
    hp.add_argument("--topology", choices=TOPOLOGIES, help="WFM topology (default: the set's)")
    hp.add_argument("--protocol", default=str(PACKAGE_ROOT / "config" / "protocols" / "herzog_leonard_2002_fig7.yaml"),
                    help="protocol holding the trials 7A/50 and 7A/44")
    hp.add_argument("--hold", type=positive_float, default=30.0, help="stimulated hold after the ramp [s]")
    hp.add_argument("--times", type=positive_float, nargs="+", default=[5.0, 10.0, 20.0, 30.0],
                    help="when FE is read, after the ramp [s]")
    step_option(hp)
    hp.set_defaults(func=cmd_hold_prediction)


def cmd_control_start(args: argparse.Namespace) -> int:
    from wfm_core.parameters import save_parameter_set
    from wfm_core.validation import control_start

    if not (args.ce_law or args.titin_off or args.hold_mechanism or args.series_titin_variant
            or args.series_element or args.free):
        raise ValueError("nothing to change: give --ce-law, --titin-off, --hold-mechanism, --series-element, "
                         "--series-titin-variant and/or --free")
    save_parameter_set(control_start(load_parameter_set(args.source), args.ce_law, args.titin_off,
                                     args.hold_mechanism, args.series_titin_variant, args.series_element,
                                     tuple(args.free)), args.out)
    load_parameter_set(args.out)  # what we write must read back
    print(f"wrote {args.out}")
    return 0


def cmd_validation_tables(args: argparse.Namespace) -> int:
    from wfm_core.atomic import outputs_together
    from wfm_core.validation import TABLES_PREAMBLE, print_tables

    if args.out is None:
        print_tables(Path(args.results), Path(args.data_dir), Path(args.fitted))
        return 0
    with outputs_together(args.out) as (tmp,):
        assert tmp is not None
        with open(tmp, "w", encoding="utf-8") as fh:
            fh.write(TABLES_PREAMBLE)
            print_tables(Path(args.results), Path(args.data_dir), Path(args.fitted), fh)
    print(f"wrote {args.out}")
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
        kind, model = fitted_model(path, args.model, args.topology)
        p = hold_predictions(model, protocol, args.hold, times, dt=args.dt)
        print(f"| {kind} | {Path(path).stem} | " + " | ".join(f"{x:.2f}" for x in p["fe_N"]) +
              f" | {p['pfe_N'][0]:.2f} |")
    return 0
