"""The series-titin model behind the model interface (physics:
wfm_core.physics.series_titin)."""

from __future__ import annotations

from types import ModuleType
from typing import ClassVar

from wfm_core.models.base import MuscleModel
from wfm_core.physics import series_titin


class SeriesTitinModel(MuscleModel):
    kind = "series-titin"
    physics: ClassVar[ModuleType] = series_titin
