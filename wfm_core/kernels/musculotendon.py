"""Scalar forms of wfm_core.models.musculotendon (tendon and pennation), for the Hill and
series-titin kernels.

Both kernels start their PARAMETERS with MUSCULOTENDON_PARAMETERS, so the row indices
below are theirs too, and the tendon helpers and `total_force` serve both.
"""

from __future__ import annotations

import math

from wfm_core.kernels.curves import clip, next_column, tendon_force_strain
from wfm_core.kernels.jit import jit

MUSCULOTENDON_PARAMETERS = (
    "length_min", "length_max", "max_isometric_force",
    "thickness", "min_fibre", "tendon_slack_length", "tendon_strain_at_one_norm_force",
)
L_MIN, L_MAX, F_MAX, THICK, MIN_FIBRE, T_SLACK, T_STRAIN = range(len(MUSCULOTENDON_PARAMETERS))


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


@jit
def tendon_force_of(length, fibre, p, c):
    """tendon_force with parameter row c of p (a Hill or series-titin parameter array)."""
    return tendon_force(length, fibre, p[c, THICK], p[c, MIN_FIBRE], p[c, T_SLACK], p[c, T_STRAIN], p[c, F_MAX])


@jit
def total_force(state, length, p, fl, out):
    """Both kernels' total force alone (their outputs' row 0), into out (N,): the tendon
    force at the fibre length in state row 1."""
    m = p.shape[0]
    c = m - 1
    for i in range(state.shape[1]):
        c = next_column(c, m)
        out[i] = tendon_force_of(clip(length[i], p[c, L_MIN], p[c, L_MAX]), state[1, i], p, c)[0]
