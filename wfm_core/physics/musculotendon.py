"""Tendon and pennation, shared by the Hill and series-titin models.

Pennation keeps the fiber's thickness h = l_opt sin(alpha_opt) constant (Zajac 1989),
so a fiber of length x spans sqrt(x^2 - h^2) along the tendon and cos(alpha) =
sqrt(x^2 - h^2) / x. The tendon is the normalised `tendon_force_strain` curve scaled by
f_o, with strain (L - fiber projection - tendon slack length) / tendon slack length.
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np

from wfm_core.physics.curves import tendon_force_strain
from wfm_core.physics.declare import Derived, ParameterSpec
from wfm_core.physics.jit import jit

TENDON = (
    ParameterSpec("tendon_slack_length", "length", "tendon length at which tendon force starts"),
    ParameterSpec("tendon_strain_at_one_norm_force", "dimensionless", "tendon strain at which tendon force equals f_o"),
    ParameterSpec("pennation_angle_at_optimal", "angle", "pennation angle at optimal fiber length", 0.0, 1.2, True),
)
DERIVED = (
    Derived("fiber_thickness", "the fiber's constant thickness l_opt sin(alpha_opt) [m]"),
    Derived("min_fiber_length", "the shortest fiber length the pennation geometry allows [m]"),
)
# A fiber may not become shorter than this multiple of its thickness: at x = h the
# fiber would stand perpendicular to the tendon (alpha = 90 deg).
MIN_FIBRE_OVER_THICKNESS = 1.02
# Nor shorter than this fraction of its optimal length: with no pennation the thickness
# is 0 and only this keeps cos(alpha) = along / x defined (found by the property tests).
MIN_FIBRE_OVER_OPTIMAL = 0.01


def derived(p: Mapping[str, float | np.ndarray]) -> dict[str, float | np.ndarray]:
    thickness = p["optimal_fiber_length"] * np.sin(p["pennation_angle_at_optimal"])
    return {"fiber_thickness": thickness,
            "min_fiber_length": np.maximum(MIN_FIBRE_OVER_THICKNESS * thickness,
                                           MIN_FIBRE_OVER_OPTIMAL * p["optimal_fiber_length"])}


@jit
def cos_pennation(fiber, q):
    x = max(fiber, q["min_fiber_length"])
    return math.sqrt(x * x - q["fiber_thickness"] ** 2) / x


@jit
def tendon_force(length, fiber, q):
    """Tendon force [N] at musculotendon length `length` and fiber length `fiber` [m], and
    its derivative with fiber length [N/m] (negative). Below the shortest fiber the
    projection is held constant: zero slope there."""
    x = max(fiber, q["min_fiber_length"])
    along = math.sqrt(x * x - q["fiber_thickness"] ** 2)
    d_along = x / along if fiber >= x else 0.0
    slack = q["tendon_slack_length"]
    f, df = tendon_force_strain((length - along - slack) / slack, q["tendon_strain_at_one_norm_force"])
    f_max = q["max_isometric_force"]
    return f_max * f, -f_max * df * d_along / slack


@jit
def fiber_length_at_slack_tendon(length, q):
    """Fiber length whose projection fills L minus the tendon slack length."""
    along = max(length - q["tendon_slack_length"], 1e-3 * q["optimal_fiber_length"])
    return math.sqrt(along * along + q["fiber_thickness"] ** 2)
