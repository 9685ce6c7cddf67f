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
# each with the parameters it adds; options.wfm_hold_mechanism names one, or several
# joined by "+" (ce_memory+nonuniformity), which act together.
HOLD_MECHANISMS = {
    "none": (physics.NO_HOLD_MECHANISM, ()),
    "titin_slip": (physics.SLIP, physics.TITIN_SLIP),
    "titin_activation": (physics.ACTIVATION_STIFFENING, physics.TITIN_ACTIVATION),
    "ce_memory": (physics.MEMORY, physics.CE_MEMORY),
    "nonuniformity": (physics.NONUNIFORM, physics.NONUNIFORMITY),
    "titin_slow_pool": (physics.SLOW_POOL, physics.TITIN_SLOW_POOL),
    # A change to ce_memory, with no parameter of its own: titin's force shares the
    # memory's capacity, so FE saturates with amplitude as PFE grows.
    "shared_capacity": (physics.SHARED_CAPACITY, ()),
    # No parameter either: bound titin takes up its slack as the CE shortens (the thin
    # filament's rotation winds it), so it bears force from the first lengthening on.
    "titin_winding": (physics.WINDING, ()),
}
TOPOLOGIES, CE_LAWS = tuple(TOPOLOGY_FLAGS), tuple(CE_LAW_FLAGS)
# The series element (options.wfm_series_element): the papers' linear spring, which keeps
# its stiffness in compression and so pushes, a linear tendon, slack in compression, a
# tendon that is slack in compression and stiffens with its force (STIFFENING_SERIES),
# or that tendon in series with a Kelvin-Voigt element (KELVIN_VOIGT_SERIES), and the
# same with a damper across the stiffening tendon (SERIES_DAMPER).
SERIES_ELEMENTS = {"spring": 0, "tendon": physics.SLACK_TENDON,
                   "stiffening_tendon": physics.SLACK_TENDON | physics.STIFFENING,
                   "viscoelastic_tendon": physics.SLACK_TENDON | physics.STIFFENING | physics.KELVIN_VOIGT,
                   "damped_viscoelastic_tendon": physics.SLACK_TENDON | physics.STIFFENING | physics.KELVIN_VOIGT
                   | physics.DAMPED}
STIFFENING_ELEMENTS = ("stiffening_tendon", "viscoelastic_tendon", "damped_viscoelastic_tendon")
DEFAULT_SERIES_ELEMENT = "spring"  # a set without options.wfm_series_element (the fits before it)


def hold_mechanisms(option: str, where: str) -> tuple[str, ...]:
    """The mechanisms an options.wfm_hold_mechanism value names, in HOLD_MECHANISMS'
    order ("none": none); an unknown or repeated name is an error naming `where`."""
    names = option.split("+") if isinstance(option, str) else [option]
    known = [m for m in HOLD_MECHANISMS if m != "none"]
    if names == ["none"]:
        return ()
    bad = [n for n in names if n not in known]
    if bad or len(set(names)) != len(names):
        raise ValueError(f"{where}: {option!r} is not 'none' or one or more of {', '.join(known)} joined by '+' "
                         "(each once)")
    return tuple(m for m in known if m in names)
DEFAULT_CE_LAW = "damper"  # a set without options.wfm_ce_law (LeMoyne's CE)


class WindingFilamentModel(MuscleModel):
    """WFM: the titin spring law is the subclass's, topology and CE law the set's options
    (`topology` overrides options.wfm_topology)."""

    physics: ClassVar[ModuleType] = physics
    spring_law: int
    spring_parameters: tuple

    def _build_options(self) -> dict:
        return {"topology": self.topology}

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
        self.hold_mechanisms = hold_mechanisms(self.hold_mechanism, f"{params.source_path}: options.wfm_hold_mechanism")
        if "shared_capacity" in self.hold_mechanisms and "ce_memory" not in self.hold_mechanisms:
            raise ValueError(f"{params.source_path}: options.wfm_hold_mechanism: {self.hold_mechanism!r}: "
                             "shared_capacity changes ce_memory and needs it too (ce_memory+shared_capacity)")
        if self.hold_mechanisms and self.topology != "parallel":
            raise ValueError(f"{params.source_path}: options.wfm_hold_mechanism: {self.hold_mechanism!r} needs the "
                             f"parallel topology, not {self.topology!r}")
        flags = 0
        for name in self.hold_mechanisms:
            flags |= HOLD_MECHANISMS[name][0]
        self.series_element = params.options.get("wfm_series_element", DEFAULT_SERIES_ELEMENT)
        if not isinstance(self.series_element, str) or self.series_element not in SERIES_ELEMENTS:
            raise ValueError(f"{params.source_path}: options.wfm_series_element: {self.series_element!r} is not one "
                             f"of {tuple(SERIES_ELEMENTS)}")
        if self.series_element != "spring" and self.topology != "parallel":
            raise ValueError(f"{params.source_path}: options.wfm_series_element: {self.series_element!r} needs the "
                             f"parallel topology, not {self.topology!r}")
        flags |= SERIES_ELEMENTS[self.series_element]
        self.can_push = self.topology == "parallel" and self.series_element == "spring"
        super().__init__(params, overrides, (self.spring_law, TOPOLOGY_FLAGS[self.topology],
                                             CE_LAW_FLAGS[self.ce_law], flags))

    def _required_parameters(self) -> tuple[str, ...]:
        groups: tuple[tuple, ...] = (physics.muscle.MUSCLE, physics.STRUCTURE, self.spring_parameters)
        if self.series_element in STIFFENING_ELEMENTS:
            groups += (physics.STIFFENING_SERIES,)
        if self.series_element in ("viscoelastic_tendon", "damped_viscoelastic_tendon"):
            groups += (physics.KELVIN_VOIGT_SERIES,)
        if self.series_element == "damped_viscoelastic_tendon":
            groups += (physics.SERIES_DAMPER,)
        if self.ce_law == "force_velocity":
            groups += (physics.FORCE_VELOCITY_CE,)
        groups += tuple(HOLD_MECHANISMS[name][1] for name in self.hold_mechanisms)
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
