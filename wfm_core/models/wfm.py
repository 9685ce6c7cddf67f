"""The winding filament model behind the model interface: its variants (titin spring
law, topology, CE law, hold mechanism) chosen from the parameter set's options. The physics, with its
derivation, is wfm_core.physics.wfm."""

from __future__ import annotations

from types import ModuleType
from typing import ClassVar

from wfm_core.models.base import MuscleModel
from wfm_core.physics import wfm as physics

TOPOLOGY_FLAGS = {"literal": physics.LITERAL, "parallel": physics.PARALLEL}
CE_LAW_FLAGS = {"damper": physics.DAMPER, "force_velocity": physics.FORCE_VELOCITY}
# Candidate mechanisms for the hold after a stretch (docs/models.md, "Hold mechanisms"),
# each with the parameters it adds.
HOLD_MECHANISMS = {
    "none": (physics.NO_HOLD_MECHANISM, ()),
    "titin_slip": (physics.SLIP, physics.TITIN_SLIP),
    "titin_activation": (physics.ACTIVATION_STIFFENING, physics.TITIN_ACTIVATION),
    "ce_memory": (physics.MEMORY, physics.CE_MEMORY),
    "nonuniformity": (physics.NONUNIFORM, physics.NONUNIFORMITY),
}
TOPOLOGIES, CE_LAWS = tuple(TOPOLOGY_FLAGS), tuple(CE_LAW_FLAGS)
DEFAULT_CE_LAW = "damper"  # a set without options.wfm_ce_law (LeMoyne's CE)


class WindingFilamentModel(MuscleModel):
    """WFM: the titin spring law is the subclass's, topology and CE law the set's options
    (`topology` overrides options.wfm_topology)."""

    physics: ClassVar[ModuleType] = physics
    spring_law: int
    spring_parameters: tuple

    def __init__(self, params, overrides=None, topology: str | None = None):
        self.topology = topology if topology is not None else params.option("wfm_topology")
        if self.topology not in TOPOLOGIES:
            raise ValueError(f"{params.source_path}: options.wfm_topology: {self.topology!r} is not one of "
                             f"{TOPOLOGIES}")
        self.ce_law = params.options.get("wfm_ce_law", DEFAULT_CE_LAW)
        if self.ce_law not in CE_LAWS:
            raise ValueError(f"{params.source_path}: options.wfm_ce_law: {self.ce_law!r} is not one of "
                             f"{CE_LAWS}")
        self.hold_mechanism = params.options.get("wfm_hold_mechanism", "none")
        if self.hold_mechanism not in HOLD_MECHANISMS:
            raise ValueError(f"{params.source_path}: options.wfm_hold_mechanism: {self.hold_mechanism!r} is not one "
                             f"of {tuple(HOLD_MECHANISMS)}")
        if self.hold_mechanism != "none" and self.topology != "parallel":
            raise ValueError(f"{params.source_path}: options.wfm_hold_mechanism: {self.hold_mechanism!r} needs the "
                             f"parallel topology, not {self.topology!r}")
        super().__init__(params, overrides, (self.spring_law, TOPOLOGY_FLAGS[self.topology],
                                             CE_LAW_FLAGS[self.ce_law], HOLD_MECHANISMS[self.hold_mechanism][0]))

    def _required_parameters(self) -> tuple[str, ...]:
        groups: tuple[tuple, ...] = (physics.muscle.MUSCLE, physics.STRUCTURE, self.spring_parameters)
        if self.ce_law == "force_velocity":
            groups += (physics.FORCE_VELOCITY_CE,)
        groups += (HOLD_MECHANISMS[self.hold_mechanism][1],)
        return tuple(spec.name for group in groups for spec in group)


class ExponentialWFM(WindingFilamentModel):
    """WFM with titin F = c (exp(k x) - 1) (LeMoyne et al. 2014, eq. 1)."""

    kind = "wfm-exp"
    spring_law = physics.EXPONENTIAL
    spring_parameters = physics.EXPONENTIAL_SPRING


class LinearWFM(WindingFilamentModel):
    """WFM with titin F = K_ts x (Petak et al. 2013)."""

    kind = "wfm-linear"
    spring_law = physics.LINEAR
    spring_parameters = physics.LINEAR_SPRING
