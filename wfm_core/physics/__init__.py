"""Every model's physics, written once: compiled (numba) scalar functions of one muscle,
used by every path (step, outputs, series runs, fits, the ROS node, the reference
integration).

A model's module (`wfm`, `series_titin`, `hill`) declares what it reads
(PARAMETER_GROUPS, DERIVED, LAYOUT: wfm_core.physics.declare), its STATES, OUTPUTS
and ALGEBRAIC rows, and defines, per muscle:

  step_one        the implicit step (backward Euler, every solve monotone)
  outputs_one     the forces of a state
  rest_one        a state near equilibrium, where `initial_state` starts
  rates_one       the continuous model's d(state)/dt at a length and its rate, with
                  consistent_one for its algebraic rows: the equations the step
                  discretises, for the scipy reference (wfm_core.reference), built from
                  the same element forces

and, for the real-time and series paths, thin compiled loops over muscles (`step`,
`outputs`, `total_force`, `run`) that wfm_core.models.base calls; it calls the others
muscle by muscle. Shared elements: `muscle` (activation, force-length, the length envelope),
`musculotendon` (tendon, pennation), `curves` (normalised curves), `solver` (the
safeguarded Newton iteration). Compiled once per machine into an on-disk cache
(`jit`, `warm`).

Debugging: NUMBA_DISABLE_JIT=1 runs the same source as plain Python.
"""

from __future__ import annotations

from collections.abc import Mapping
from types import MappingProxyType

from wfm_core.physics import hill, series_titin, wfm
from wfm_core.physics.declare import ParameterSpec

MODEL_PHYSICS = (wfm, series_titin, hill)


def _declared() -> Mapping[str, ParameterSpec]:
    specs: dict[str, ParameterSpec] = {}
    for spec in (s for module in MODEL_PHYSICS for group in module.PARAMETER_GROUPS for s in group):
        if specs.setdefault(spec.name, spec) is not spec:
            raise AssertionError(f"parameter {spec.name} is declared twice")
    return MappingProxyType(specs)


# Every parameter any model reads, by name: what a parameter set file may give.
PARAMETER_SPECS = _declared()
