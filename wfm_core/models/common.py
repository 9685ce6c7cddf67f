"""Curves and parameter lists shared by several models, built from a model's values."""

from __future__ import annotations

from wfm_core.curves import ActiveForceLength, ExponentialForceLength, ForceVelocity

# Every model needs these: size, activation dynamics, active and passive force-length.
MUSCLE_PARAMETERS = (
    "max_isometric_force", "optimal_fiber_length", "reference_length",
    "activation_time_constant", "deactivation_time_constant",
    "active_fl_zero_short", "active_fl_shallow_start", "active_fl_plateau_start",
    "active_fl_plateau_end", "active_fl_zero_long", "active_fl_shallow_slope",
    "passive_strain_at_one_norm_force", "passive_shape",
)

# The Hill and series-titin models add force-velocity, tendon and pennation.
MUSCULOTENDON_PARAMETERS = MUSCLE_PARAMETERS + (
    "max_contraction_velocity", "fv_curvature", "fv_eccentric_slope",
    "tendon_slack_length", "tendon_strain_at_one_norm_force", "pennation_angle_at_optimal",
)


def active_force_length_from(p) -> ActiveForceLength:
    return ActiveForceLength(
        float(p["active_fl_zero_short"]), float(p["active_fl_shallow_start"]),
        float(p["active_fl_plateau_start"]), float(p["active_fl_plateau_end"]),
        float(p["active_fl_zero_long"]), float(p["active_fl_shallow_slope"]),
    )


def passive_force_length_from(p) -> ExponentialForceLength:
    return ExponentialForceLength(p["passive_strain_at_one_norm_force"], p["passive_shape"])


def force_velocity_from(p) -> ForceVelocity:
    return ForceVelocity(p["fv_curvature"], p["fv_eccentric_slope"])
