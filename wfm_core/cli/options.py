"""What the `wfm` commands share: their argument types, the model, data and step options,
the check that a parameter set suits its model, and an evaluation's report."""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np

from wfm_core.driver import REALTIME_DT
from wfm_core.models import MODEL_KINDS, TOPOLOGIES
from wfm_core.parameters import ParameterSet, load_parameter_set
from wfm_core.resources import CAT_SOLEUS_SET, HERZOG_LEONARD_FILES, KIRSCH_DIR
from wfm_core.units import to_si

DEFAULT_START = CAT_SOLEUS_SET
# wfm_core.fitting's defaults, spelt here so that `wfm --help` need not import scipy.
DEFAULT_MAX_EVALUATIONS, DEFAULT_STARTS = 500, 16
DEFAULT_KIRSCH = KIRSCH_DIR


def hold_mechanism_type(text: str) -> str:
    from wfm_core.models.wfm import hold_mechanisms

    try:
        if not hold_mechanisms(text, "--hold-mechanism"):
            raise ValueError("--hold-mechanism: name a mechanism (none is the plain model)")
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc).removeprefix("--hold-mechanism: ")) from None
    return text


def index_type(text: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a whole number, got {text[:40]!r}") from None
    if value < 0:
        raise argparse.ArgumentTypeError(f"expected 0 or more, got {value}")
    return value


def positive_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected a number, got {text!r}") from None
    if not (np.isfinite(value) and value > 0):
        raise argparse.ArgumentTypeError(f"expected a positive number, got {text!r}")
    return value


def assignment_type(text: str) -> tuple[str, float]:
    """NAME=VALUE: a parameter's name and a finite number."""
    name, sep, value = text.partition("=")
    if not sep or not name.strip():
        raise argparse.ArgumentTypeError(f"expected NAME=VALUE, got {text[:40]!r}")
    try:
        number = float(value)
    except ValueError:
        raise argparse.ArgumentTypeError(f"{name.strip()[:40]}: expected a number, got {value[:40]!r}") from None
    if not np.isfinite(number):
        raise argparse.ArgumentTypeError(f"{name.strip()[:40]}: expected a finite number, got {value[:40]!r}")
    return name.strip(), number


def set_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--set", dest="set_values", action="append", default=[], type=assignment_type,
                   metavar="NAME=VALUE",
                   help="the parameter NAME at VALUE instead of the set's, in the set's unit for it and within its "
                        "bounds (repeatable): what the figures become with that value changed")


def with_assignments(params: ParameterSet, assignments) -> ParameterSet:
    """`params` with each (name, value) of --set in place, the value in the set's own unit
    for it; an unknown name or a value outside its bounds is an error naming it."""
    values = {}
    for name, value in assignments:
        if name not in params.parameters:
            raise ValueError(f"--set {name}: {params.source_path} has no parameter {name!r}")
        parameter = params[name]
        values[name] = to_si(value, parameter.unit, parameter.quantity)
    return params.with_values(**values) if values else params


def assignments_note(args: argparse.Namespace) -> str:
    """', with NAME = VALUE UNIT, ...' for the --set values given ('' for none)."""
    assignments = getattr(args, "set_values", None) or []
    if not assignments:
        return ""
    params = load_parameter_set(args.params)
    units = {name: "" if params[name].unit == "1" else f" {params[name].unit}" for name, _ in assignments}
    return ", with " + ", ".join(f"{name} = {value:g}{units[name]}" for name, value in assignments)


def load_set_for(args: argparse.Namespace):
    """The parameter set of --params, refused when it is a fitted set of another model
    than --model (its `fitted.model`): its fitted values mean nothing to that model; with
    the command's --set values in place, where it has that option."""
    params = load_parameter_set(args.params)
    fitted_for = (params.extra.get("fitted") or {}).get("model")
    if isinstance(fitted_for, str) and fitted_for != args.model:
        raise ValueError(f"{args.params}: fitted.model: the set was fitted for {fitted_for}, not {args.model}; give "
                         f"--model {fitted_for}, or a starting set (config/parameter_sets/) to use another model")
    return with_assignments(params, getattr(args, "set_values", None) or [])


def fitted_model(path: str | Path, kind: str | None = None, topology: str | None = None):
    """The model of a parameter set at `path`: `kind` and `topology` when given, else the
    ones its `fitted` block names; a set that names none needs `kind` (--model)."""
    from wfm_core.models import make_model

    pset = load_parameter_set(path)
    fitted = pset.extra.get("fitted") or {}
    kind = kind or fitted.get("model")
    if kind not in MODEL_KINDS:
        raise ValueError(f"{path}: not a fitted set naming its model; give --model")
    return kind, make_model(kind, pset, topology=topology or fitted.get("topology"))


def report_evaluation(args: argparse.Namespace, result: dict, experiments, runs, title: str) -> int:
    """Print an evaluation (table or JSON) and draw its plots: `evaluate` and `bag-eval`."""
    from wfm_core.evaluation import format_table

    print(json.dumps(result) if args.json else format_table(result))
    if args.plot:
        from wfm_core.plotting import plot_evaluation

        for path in plot_evaluation(experiments, runs, args.plot, title):
            print(f"wrote {path}", file=sys.stderr if args.json else sys.stdout)
    return 0


def model_options(p: argparse.ArgumentParser, *, params_default: Path | None = None,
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


def data_options(p: argparse.ArgumentParser, *, stimulation_override: bool = True) -> None:
    p.add_argument("--data", nargs="+", default=[os.path.relpath(f) for f in HERZOG_LEONARD_FILES],
                   help="files in the Herzog & Leonard CSV format (default: the two the repository carries, "
                        "data/herzog_leonard_2002/)")
    if stimulation_override:
        p.add_argument("--stim-on", type=float, help="override the derived stimulation start [s]")
        p.add_argument("--stim-off", type=float, help="override the derived stimulation end [s]")


def step_option(p: argparse.ArgumentParser) -> None:
    p.add_argument("--dt", type=positive_float, default=REALTIME_DT, help="step [s] (default 0.001)")
