"""Titin binding to the thin filament on activation, shared by the models whose titin
binds (the WFM's N2A region; the series-titin model's PEVK segment with pevk_binding).

A bound fraction b follows binding_target(activation) at TITIN_BINDING_TIME_CONSTANT as
it rises and at the model's own release time constant as it falls. Titin binds
unstretched: each step's newly bound share (newly_bound_share) moves the bound titin's
rest coordinate towards the current one, and release leaves it where it is.
"""

from __future__ import annotations

from wfm_core.physics.curves import clip
from wfm_core.physics.jit import jit

# Titin binds actin whenever activation exceeds this fraction; below it the bound
# fraction's target falls smoothly to 0 at zero activation.
TITIN_BINDING_ACTIVATION = 0.1
# Below this bound fraction titin counts as unbound: its rest coordinate follows the
# filament (its force, b F_ts, is below 1e-12 of F_ts anyway).
UNBOUND_FRACTION = 1e-12
# In the continuous form (`rates`), unbound titin's rest coordinate follows the
# filament within this time [s]: the step does it at once.
UNBOUND_FOLLOW_TIME_CONSTANT = 1e-3
# Ca2+-triggered binding is fast against force development (s). It must be: in the
# literal WFM nothing but titin resists the CE, which would shorten freely while titin
# is still unbound.
TITIN_BINDING_TIME_CONSTANT = 0.01


@jit
def binding_target(a):
    """Bound fraction titin tends to: 0 at zero activation, 1 at and above
    TITIN_BINDING_ACTIVATION, C1 in between."""
    t = clip(a / TITIN_BINDING_ACTIVATION, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


@jit
def newly_bound_share(bound_old, bound):
    """The share of the bound titin that bound during the step (it binds unstretched):
    1 when nothing is bound, so that the rest coordinate then follows the filament."""
    if bound > UNBOUND_FRACTION:
        return max(bound - bound_old, 0.0) / bound
    return 1.0
