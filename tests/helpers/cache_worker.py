"""Run as a script by tests/core/physics/test_compiled_cache.py, in a process of its own:

    python tests/helpers/cache_worker.py OUT.json LABEL [LABEL ...]

runs each model variant (wfm_core.models.warm.VARIANTS, by label) in the order given,
in this one process, through a 3 s trial (activation 0 -> 1 at 0.2 s, a 9 mm ramp at
9 mm/s from 1.5 s, dt 1 ms), once with `total_force_series` and once step by step with
`step` and `outputs`, and writes {label: {"series": [...], "step": [...]}} (N)."""

from __future__ import annotations

import json
import sys

import numpy as np

from wfm_core.models.warm import variant_models

DT = 1e-3
SAMPLES = 3000


def trial_inputs(reference_length: float) -> tuple[np.ndarray, np.ndarray]:
    t = np.arange(SAMPLES) * DT
    activation = (t >= 0.2).astype(float)
    length = reference_length + np.clip((t - 1.5) * 9e-3, 0.0, 9e-3)
    return activation, length


def forces(model) -> dict[str, list[float]]:
    activation, length = trial_inputs(float(model.p["reference_length"]))
    state = model.initial_state(0.0, length[0], n=1)
    series = model.total_force_series(state, activation[:, None], length[:, None], DT)[:, 0]
    stepped = [float(model.outputs(state, length[:1])["total_force"][0])]
    for k in range(1, SAMPLES):
        state = model.step(state, activation[k:k + 1], length[k:k + 1], DT)
        stepped.append(float(model.outputs(state, length[k:k + 1])["total_force"][0]))
    return {"series": series.tolist(), "step": stepped}


def main(out: str, labels: list[str]) -> None:
    models = dict(variant_models())
    unknown = [label for label in labels if label not in models]
    if unknown:
        raise SystemExit(f"unknown variant(s) {unknown}; known: {sorted(models)}")
    with open(out, "w", encoding="utf-8") as fh:
        json.dump({label: forces(models[label]) for label in labels}, fh)


if __name__ == "__main__":
    main(sys.argv[1], sys.argv[2:])
