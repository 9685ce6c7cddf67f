"""Write a variant of a starting parameter set for the validation study's controls
(scripts/validate.sh):

  --ce-law LAW   the WFM's CE law (options.wfm_ce_law) set to LAW, nothing else changed;
  --titin-off    every titin spring constant held at its lower bound and not fitted,
                 titin's release time not fitted (it then acts on nothing): the WFM with
                 titin switched off (at its bounds the spring carries at most about
                 0.01 N over a 9 mm stretch), to show what titin adds to the scores.

Run: .venv/bin/python scripts/variant_start.py IN.yaml OUT.yaml [--ce-law LAW] [--titin-off]
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path
from types import MappingProxyType

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
from wfm_core.parameters import load_parameter_set, save_parameter_set  # noqa: E402

TITIN_SPRING = ("titin_exp_force_scale", "titin_exp_rate", "titin_linear_stiffness")
TITIN_UNUSED_WITHOUT_SPRING = ("titin_release_time_constant",)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("source")
    parser.add_argument("out")
    parser.add_argument("--ce-law")
    parser.add_argument("--titin-off", action="store_true")
    args = parser.parse_args(argv)
    pset = load_parameter_set(args.source)
    changes = []
    if args.ce_law:
        pset = pset.with_options(wfm_ce_law=args.ce_law)
        changes.append(f"options.wfm_ce_law = {args.ce_law}")
    if args.titin_off:
        params = dict(pset.parameters)
        for name in TITIN_SPRING:
            params[name] = replace(params[name], value=params[name].lower, fit=False,
                                   source="validation control: titin switched off (its lower bound)")
        for name in TITIN_UNUSED_WITHOUT_SPRING:
            params[name] = replace(params[name], fit=False,
                                   source="validation control: not fitted (titin switched off)")
        pset = replace(pset, parameters=MappingProxyType(params))
        changes.append("titin switched off")
    if not changes:
        parser.error("nothing to change: give --ce-law and/or --titin-off")
    pset = replace(pset, name=f"{pset.name}_variant",
                   description=f"{pset.description.strip()} Variant for the validation controls: "
                               f"{'; '.join(changes)} (scripts/variant_start.py).")
    save_parameter_set(pset, args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
