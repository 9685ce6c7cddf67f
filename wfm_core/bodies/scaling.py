"""A parameter set scaled to one muscle of a body.

A fitted set describes one muscle (the cat soleus of the recordings). Another muscle of
the same kind is the same muscle drawn to another scale: forces scale with its peak
isometric force (factor sF), fibre lengths with its optimal fibre length (sL), and time
is not scaled, so every time constant, and every velocity in optimal lengths per
second, is kept. Each parameter's factor follows from its quantity (its unit):

    force N: sF    length m: sL    stiffness N/m, damping N s/m, mass kg: sF / sL
    inverse length 1/m: 1 / sL    velocity m/s: sL    time, angle, normalised: 1

A mass scales as a stiffness, so that every natural frequency sqrt(k / m) is kept. The
tendon is the exception, since a body's tendon is not drawn to the fibre's scale: its
slack length is the muscle's own (tendon_slack_length, series_slack_length), and the
series spring's stiffness scales with sF / sT (sT the slack length's factor), so that
the tendon's strain at peak force is kept, as the Hill model's normalised tendon curve
keeps it (a stiffening series element's slack stiffness too, and its stiffness's growth
with force by 1 / sT). The reference length becomes the muscle's slack length plus the
set's fibre part (reference_length - tendon slack length) scaled by sL; pennation is the
muscle's.
Where sT = sL (a muscle that is the set drawn larger), every force of the scaled
muscle is sF times the set's at sL times its lengths, at the same times
(tests/core/bodies/test_scaling.py).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace
from types import MappingProxyType

import numpy as np

from wfm_core.bodies.architecture import MuscleArchitecture
from wfm_core.parameters import Parameter, ParameterSet

# quantity -> (exponent of sF, exponent of sL)
QUANTITY_EXPONENTS: Mapping[str, tuple[int, int]] = {
    "force": (1, 0),
    "length": (0, 1),
    "stiffness": (1, -1),
    "damping": (1, -1),
    "mass": (1, -1),
    "inverse_length": (0, -1),
    "velocity": (0, 1),
    "time": (0, 0),
    "frequency": (0, 0),
    "angle": (0, 0),
    "dimensionless": (0, 0),
    "optimal_lengths_per_second": (0, 0),
}
TENDON_SLACK = ("tendon_slack_length", "series_slack_length")
SERIES_STIFFNESSES = ("series_stiffness", "series_slack_stiffness")


def scale_factors(pset: ParameterSet, muscle: MuscleArchitecture) -> tuple[float, float, float]:
    """(sF, sL, sT): the muscle's peak force, optimal fibre length and tendon slack length
    over the set's."""
    s_force = muscle.max_isometric_force / pset.si("max_isometric_force")
    s_length = muscle.optimal_fiber_length / pset.si("optimal_fiber_length")
    slack = pset.si("tendon_slack_length") if "tendon_slack_length" in pset.parameters else \
        pset.si("series_slack_length")
    s_tendon = muscle.tendon_slack_length / slack if slack > 0.0 else s_length
    return s_force, s_length, s_tendon


def scaled_values(pset: ParameterSet, muscle: MuscleArchitecture) -> dict[str, float]:
    """Every parameter of `pset` in SI, scaled to `muscle` (module docstring)."""
    s_force, s_length, s_tendon = scale_factors(pset, muscle)
    values: dict[str, float] = {}
    for name, param in pset.parameters.items():
        f_exp, l_exp = QUANTITY_EXPONENTS[param.quantity]
        values[name] = param.value * s_force ** f_exp * s_length ** l_exp
    values["max_isometric_force"] = muscle.max_isometric_force
    values["optimal_fiber_length"] = muscle.optimal_fiber_length
    for name in TENDON_SLACK:
        if name in values:
            values[name] = muscle.tendon_slack_length
    # The series element spans the tendon: its stiffnesses scale with force over tendon
    # length, its stiffness's growth with force (1/m) with one over tendon length.
    for name in SERIES_STIFFNESSES:
        if name in values:
            values[name] = pset.si(name) * s_force / s_tendon
    if "series_stiffness_per_force" in values:
        values["series_stiffness_per_force"] = pset.si("series_stiffness_per_force") / s_tendon
    if "reference_length" in values:
        fibre_part = pset.si("reference_length") - _set_slack(pset)
        values["reference_length"] = muscle.tendon_slack_length + fibre_part * s_length
    if "pennation_angle_at_optimal" in values:
        values["pennation_angle_at_optimal"] = muscle.pennation_angle_at_optimal
    return values


def _set_slack(pset: ParameterSet) -> float:
    for name in TENDON_SLACK:
        if name in pset.parameters:
            return pset.si(name)
    return 0.0


def scale_parameter_set(pset: ParameterSet, muscle: MuscleArchitecture) -> ParameterSet:
    """`pset` scaled to `muscle`: a set of its own, named for the muscle, whose bounds
    are scaled with their values and whose sources say where each value came from."""
    values = scaled_values(pset, muscle)
    params: dict[str, Parameter] = {}
    for name, param in pset.parameters.items():
        new = values[name]
        if param.value > 0.0:
            factor = new / param.value
            lower, upper = param.lower * factor, param.upper * factor
        else:
            lower, upper = param.lower, param.upper
        lower, upper = min(lower, new), max(upper, new)
        note = param.source if new == param.value else f"{param.source}; scaled to {muscle.source}"
        params[name] = replace(param, value=new, lower=lower, upper=upper, source=note)
    return replace(pset, name=f"{pset.name}@{muscle.name}", source_path=f"{pset.source_path} scaled to {muscle.name}",
                   parameters=MappingProxyType(params))


def per_muscle_overrides(pset: ParameterSet, muscles: Sequence[MuscleArchitecture],
                         names: Sequence[str]) -> dict[str, np.ndarray]:
    """For one model of len(muscles) muscles (`make_model(..., overrides=...)`): each of
    `names` (the model's parameters) as an array of its value scaled to each muscle."""
    rows = [scaled_values(pset, m) for m in muscles]
    return {name: np.array([row[name] for row in rows]) for name in names}
