"""MuJoCo's own muscle beside ours: its curves, read through MuJoCo's functions, and the
values of our Hill model's curve parameters that match them best, for a comparison run
on the same body (tests/core/bodies/test_coupling.py, docs/bodies.md).

MuJoCo's muscle (mju_muscleGain, mju_muscleBias) is F = -F0 (FL(L) FV(V) act + FP(L)),
with a rigid tendon, no pennation and no damper; activation follows its own first-order
dynamics whose time constants depend on activation. Our Hill model has a compliant
tendon, a small fibre damper, a linear lengthening side and constant time constants,
and its curves are other shapes (corners joined by parabolas, an exponential passive
curve, Hill's hyperbola). So the match is by least squares on the curves, and the
rest is set as close as our model goes: the stiffest tendon and smallest damper the
physics accepts, and MuJoCo's time constants at activation 0.5.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import Any

import numpy as np

from wfm_core.models import make_model
from wfm_core.parameters import ParameterSet
from wfm_core.physics import hill as hill_physics
from wfm_core.physics.curves import exponential_force_length, force_velocity
from wfm_core.physics.declare import pack
from wfm_core.physics.muscle import active_force_length

ACTIVE_CURVE = ("active_fl_zero_short", "active_fl_shallow_start", "active_fl_plateau_start", "active_fl_plateau_end",
                "active_fl_zero_long", "active_fl_shallow_slope")
PASSIVE_CURVE = ("passive_strain_at_one_norm_force", "passive_shape")
VELOCITY_CURVE = ("fv_curvature", "fv_eccentric_slope")
# Where the fit may take each (wider than the cat set's bounds, which are about cat soleus).
CURVE_RANGES: Mapping[str, tuple[float, float]] = {
    "active_fl_zero_short": (0.05, 0.8), "active_fl_shallow_start": (0.2, 0.95),
    "active_fl_plateau_start": (0.5, 0.999),
    "active_fl_plateau_end": (1.001, 1.5), "active_fl_zero_long": (1.1, 4.0), "active_fl_shallow_slope": (0.0, 5.0),
    "passive_strain_at_one_norm_force": (0.05, 5.0), "passive_shape": (0.1, 10.0),
    "fv_curvature": (0.05, 5.0), "fv_eccentric_slope": (0.05, 20.0),
}
# As close to MuJoCo's rigid tendon and missing damper as the Hill physics goes.
STIFF_TENDON_STRAIN = 0.005
SMALL_FIBRE_DAMPING = 0.001
MATCH_ACTIVATION = 0.5  # MuJoCo's time constants tau_act (0.5 + 1.5 a), tau_deact / (0.5 + 1.5 a), at this a


def mujoco_curves(model: Any, actuator: int, length_norm: np.ndarray, velocity_norm: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """MuJoCo's FL and FP at normalised lengths, and its FV at normalised velocities
    (V = v / (L0 vmax), lengthening positive), from its own gain and bias functions."""
    import mujoco

    prm = np.ascontiguousarray(model.actuator_gainprm[actuator][:9], dtype=float)
    bias = np.ascontiguousarray(model.actuator_biasprm[actuator][:9], dtype=float)
    length_range = np.ascontiguousarray(model.actuator_lengthrange[actuator], dtype=float)
    acc0 = float(model.actuator_acc0[actuator])
    r0, r1, force = prm[0], prm[1], prm[2]
    if force < 0:
        force = prm[3] / max(acc0, 1e-15)
    l0 = (length_range[1] - length_range[0]) / (r1 - r0)
    vmax = prm[6]
    lengths = length_range[0] + (np.asarray(length_norm) - r0) * l0
    optimal = length_range[0] + (1.0 - r0) * l0
    fl = np.array([-mujoco.mju_muscleGain(x, 0.0, length_range, acc0, prm) / force for x in lengths])
    fp = np.array([-mujoco.mju_muscleBias(x, length_range, acc0, bias) / force for x in lengths])
    fv = np.array([-mujoco.mju_muscleGain(optimal, v * l0 * vmax, length_range, acc0, prm) / force
                   for v in np.asarray(velocity_norm)])
    return fl, fp, fv


def _fit_curves(model: Any, actuator: int, start: ParameterSet, names: tuple[str, ...]) -> dict[str, float]:
    """Least squares of our curves (`names`, a subset of the active, passive and
    velocity curves' parameters) against MuJoCo's, over its operating range."""
    from scipy.optimize import least_squares

    prm = model.actuator_gainprm[actuator]
    lmin, lmax, fvmax = float(prm[4]), float(prm[5]), float(prm[8])
    lengths = np.linspace(lmin, lmax, 40)
    shortening = np.linspace(-1.0, 0.0, 21)
    lengthening = np.linspace(0.0, 0.5 * (fvmax - 1.0), 11)  # where MuJoCo's lengthening side is near linear
    velocities = np.concatenate([shortening, lengthening])
    fl_mj, fp_mj, fv_mj = mujoco_curves(model, actuator, lengths, velocities)
    hill = make_model("hill", start)
    base = {k: float(np.asarray(v)) for k, v in hill.p.items()}
    lo = np.array([CURVE_RANGES[n][0] for n in names])
    hi = np.array([CURVE_RANGES[n][1] for n in names])
    active, passive, velocity = (any(n in group for n in names) for group in (ACTIVE_CURVE, PASSIVE_CURVE,
                                                                             VELOCITY_CURVE))

    def residual(x: np.ndarray) -> np.ndarray:
        values = {**base, **dict(zip(names, x))}
        parts = []
        if active:
            try:
                q = pack(hill_physics.LAYOUT, {**values, **hill_physics.derived(values)})[0]
            except ValueError:  # corners out of order: no curve
                return np.full(lengths.size * (active + passive) + velocities.size * velocity, 10.0)
            parts.append(np.array([active_force_length(v, q)[0] for v in lengths]) - fl_mj)
        if passive:  # the curve passive_force_length reads from a record, from its two parameters
            strain_at_one, shape = values["passive_strain_at_one_norm_force"], values["passive_shape"]
            parts.append(np.array([exponential_force_length(v - 1.0, strain_at_one, shape, math.expm1(shape))[0]
                                   for v in lengths]) - fp_mj)
        if velocity:
            parts.append(np.array([force_velocity(v, values["fv_curvature"], values["fv_eccentric_slope"])[0]
                                   for v in velocities]) - fv_mj)
        return np.concatenate(parts)

    x0 = np.clip([base[n] for n in names], lo + 1e-6, hi - 1e-6)
    for name, guess in (("active_fl_zero_short", lmin), ("active_fl_zero_long", lmax)):
        if name in names:
            k = names.index(name)
            x0[k] = np.clip(guess, lo[k] + 1e-6, hi[k] - 1e-6)
    # Curves matched to 1e-6 of their cost: far finer than the shapes can agree.
    fit = least_squares(residual, x0, bounds=(lo, hi), x_scale="jac", ftol=1e-6, xtol=1e-6)
    return dict(zip(names, (float(v) for v in fit.x)))


def matching_passive_values(model: Any, actuator: int, start: ParameterSet) -> dict[str, float]:
    """Our passive curve's two parameters fitted to MuJoCo's passive curve of one actuator
    (a body's own passive properties, `MuJoCoBody(..., passive="body")`)."""
    return _fit_curves(model, actuator, start, PASSIVE_CURVE)


def matching_hill_values(model: Any, actuator: int, start: ParameterSet) -> dict[str, float]:
    """Our Hill model's curve parameters fitted (least squares) to MuJoCo's curves of one
    actuator, with v_max MuJoCo's, the stiff tendon and small damper above, and MuJoCo's
    time constants at MATCH_ACTIVATION. Values are SI and normalised as the set's."""
    values = _fit_curves(model, actuator, start, (*ACTIVE_CURVE, *PASSIVE_CURVE, *VELOCITY_CURVE))
    vmax = float(model.actuator_gainprm[actuator][6])
    tau_act, tau_deact = (float(x) for x in model.actuator_dynprm[actuator][:2])
    scale = 0.5 + 1.5 * MATCH_ACTIVATION
    values.update(max_contraction_velocity=vmax, tendon_strain_at_one_norm_force=STIFF_TENDON_STRAIN,
                  fiber_damping=SMALL_FIBRE_DAMPING, activation_time_constant=tau_act * scale,
                  deactivation_time_constant=tau_deact / scale)
    return values
