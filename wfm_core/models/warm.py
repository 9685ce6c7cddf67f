"""Compile every function each model variant runs, so that it is in numba's on-disk cache
before anything needs it: `wfm compile`, which scripts/setup.sh runs last. Without it
the first `muscle_node` start or fit in a fresh clone waits several seconds for the
compiler; with it, a process loads the compiled code.

A variant is a model kind with the options that select a different code path (WFM:
titin law, topology, CE law); one run of each through `initial_state`, `step`,
`outputs`, `step_outputs` and `total_force_series` compiles every signature the library calls (the
loops take C-contiguous float64 arrays only, wfm_core.models.base sees to it).
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np

# (kind, options) of every code path; options are applied with ParameterSet.with_options.
VARIANTS: tuple[tuple[str, dict[str, str]], ...] = (
    *((kind, {"wfm_topology": topology, "wfm_ce_law": law})
      for kind in ("wfm-exp", "wfm-linear")
      for topology in ("parallel", "literal")
      for law in ("force_velocity", "damper")),
    ("series-titin", {}),
    ("hill", {}),
)

DEFAULT_SET = Path(__file__).resolve().parents[2] / "config" / "parameter_sets" / "herzog_leonard2002_cat_soleus.yaml"


def variant_label(kind: str, options: dict[str, str]) -> str:
    return " ".join([kind, *(options[k] for k in sorted(options))])


def variant_models(params_path: str | Path = DEFAULT_SET) -> Iterator[tuple[str, object]]:
    """(label, model) for every variant, built from one parameter set that serves all
    four models (the cat soleus set)."""
    from wfm_core.models import make_model
    from wfm_core.parameters import load_parameter_set

    params = load_parameter_set(params_path)
    for kind, options in VARIANTS:
        yield variant_label(kind, options), make_model(kind, params.with_options(**options))


def exercise(model, n: int = 2, steps: int = 5, dt: float = 1e-3) -> np.ndarray:
    """Run `model` through every compiled entry point; returns the total force series."""
    ref = float(np.asarray(model.p["reference_length"]))
    state = model.initial_state(1.0, ref, n=n)
    activation = np.ones((steps, n))
    length = np.full((steps, n), ref)
    model.outputs(model.step(state, activation[0], length[0], dt), length[0])
    model.step_outputs(state, activation[0], length[0], dt, np.empty_like(state),
                       np.empty((len(model.output_names), n)))
    model.derivatives(state, activation[0], length[0], 0.0)
    return model.total_force_series(state, activation, length, dt)


def compile_all(params_path: str | Path = DEFAULT_SET) -> list[str]:
    """Compile (or load from the cache) every variant's functions; returns the labels."""
    labels = []
    for label, model in variant_models(params_path):
        exercise(model)
        labels.append(label)
    return labels
