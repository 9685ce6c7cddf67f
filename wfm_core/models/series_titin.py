"""The series-titin model behind the model interface (physics:
wfm_core.physics.series_titin), its variant chosen by options.series_titin_variant."""

from __future__ import annotations

from types import ModuleType
from typing import ClassVar

from wfm_core.models.base import MuscleModel
from wfm_core.physics import series_titin

# as_written: the paper's equations; pevk_binding: titin's PEVK segment binds actin when
# activated (Millard, Franklin & Herzog 2023), with the parameters it adds.
VARIANTS = {"as_written": (series_titin.AS_WRITTEN, ()),
            "pevk_binding": (series_titin.PEVK_BOUND, series_titin.PEVK_BINDING)}


class SeriesTitinModel(MuscleModel):
    kind = "series-titin"
    physics: ClassVar[ModuleType] = series_titin

    def __init__(self, params, overrides=None):
        self.series_variant = params.options.get("series_titin_variant", "as_written")
        if self.series_variant not in VARIANTS:
            raise ValueError(f"{params.source_path}: options.series_titin_variant: {self.series_variant!r} is not "
                             f"one of {tuple(VARIANTS)}")
        super().__init__(params, overrides, (VARIANTS[self.series_variant][0],))

    def _required_parameters(self) -> tuple[str, ...]:
        groups = (*self.physics.AS_WRITTEN_GROUPS, VARIANTS[self.series_variant][1])
        return tuple(spec.name for group in groups for spec in group)
