"""The Hill-type baseline behind the model interface (physics: wfm_core.physics.hill)."""

from __future__ import annotations

from types import ModuleType
from typing import ClassVar

from wfm_core.models.base import MuscleModel
from wfm_core.physics import hill


class HillModel(MuscleModel):
    kind = "hill"
    physics: ClassVar[ModuleType] = hill
