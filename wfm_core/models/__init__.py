"""The four muscle models behind one interface (`MuscleModel`), and a registry. Their
physics is wfm_core.physics."""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from wfm_core.models.base import OUTPUT_DESCRIPTIONS, MuscleModel
from wfm_core.models.hill import HillModel
from wfm_core.models.series_titin import SeriesTitinModel
from wfm_core.models.wfm import TOPOLOGIES, ExponentialWFM, LinearWFM, WindingFilamentModel
from wfm_core.parameters import ParameterSet

MODEL_CLASSES: Mapping[str, type[MuscleModel]] = {
    cls.kind: cls for cls in (ExponentialWFM, LinearWFM, SeriesTitinModel, HillModel)
}
MODEL_KINDS = tuple(MODEL_CLASSES)


def make_model(kind: str, params: ParameterSet, *, topology: str | None = None,
               overrides: Mapping[str, np.ndarray | float] | None = None) -> MuscleModel:
    """Build a model by name. `topology` (WFM only) overrides options.wfm_topology."""
    try:
        cls = MODEL_CLASSES[kind]
    except KeyError:
        raise ValueError(f"unknown model {kind!r}; choose one of {', '.join(MODEL_KINDS)}") from None
    if issubclass(cls, WindingFilamentModel):
        return cls(params, overrides, topology=topology)
    if topology is not None:
        raise ValueError(f"--topology applies to the WFM models only, not {kind!r}")
    return cls(params, overrides)


__all__ = ["MODEL_CLASSES", "MODEL_KINDS", "OUTPUT_DESCRIPTIONS", "TOPOLOGIES", "MuscleModel", "make_model"]
