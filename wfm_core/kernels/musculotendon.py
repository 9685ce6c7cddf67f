"""Scalar forms of wfm_core.models.musculotendon (tendon and pennation), for the Hill and
series-titin kernels."""

from __future__ import annotations

import math

from wfm_core.kernels.curves import tendon_force_strain
from wfm_core.kernels.jit import jit


@jit
def cos_pennation(fibre, thickness, min_fibre):
    x = max(fibre, min_fibre)
    return math.sqrt(x * x - thickness**2) / x


@jit
def tendon_force(length, fibre, thickness, min_fibre, tendon_slack, tendon_strain, f_max):
    """Tendon force [N] and its derivative with fibre length [N/m]."""
    x = max(fibre, min_fibre)
    along = math.sqrt(x * x - thickness**2)
    d_along = x / along if fibre >= x else 0.0
    f, df = tendon_force_strain((length - along - tendon_slack) / tendon_slack, tendon_strain)
    return f_max * f, -f_max * df * d_along / tendon_slack
