"""Constitutive curves: small objects with a value, a derivative and checked constraints.

All curves are vectorised over numpy arrays, finite for every finite input, and return
`(value, derivative)` from one call because every implicit step needs both.
Normalised curves take normalised arguments and return normalised force.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

# Exponentials are continued linearly (C1) beyond this argument so that no finite
# input can overflow; e^30 f_o is already far outside anything physical.
EXP_ARGUMENT_CAP = 30.0


def capped_exp(z: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """exp(z) for z <= EXP_ARGUMENT_CAP, its tangent line beyond; value and derivative."""
    zc = np.minimum(z, EXP_ARGUMENT_CAP)
    e = np.exp(zc)
    return e * (1.0 + (z - zc)), e


def smooth_ramp(z: np.ndarray, half_width: float) -> tuple[np.ndarray, np.ndarray]:
    """max(z, 0) with its corner rounded by a parabola over |z| < half_width (C1)."""
    h = half_width
    inside = (z + h) ** 2 / (4.0 * h)
    value = np.where(z <= -h, 0.0, np.where(z >= h, z, inside))
    slope = np.where(z <= -h, 0.0, np.where(z >= h, 1.0, (z + h) / (2.0 * h)))
    return value, slope


@dataclass(frozen=True)
class ActiveForceLength:
    """Active force-length curve through the five 'corner' lengths of Gordon, Huxley and
    Julian (1966) as used for cat soleus by Millard et al. (2023): zero below
    `zero_short`, a steep then a shallow ascending limb, a plateau of 1 between
    `plateau_start` and `plateau_end`, a linear descending limb to zero at `zero_long`.
    Corners are rounded by parabolas (C1); the plateau stays exactly 1 at its centre.
    Argument: fibre length / optimal fibre length. Value: normalised active force.
    """

    zero_short: float
    shallow_start: float
    plateau_start: float
    plateau_end: float
    zero_long: float
    shallow_slope: float

    def __post_init__(self) -> None:
        xs = self.corners
        if not all(a < b for a, b in zip(xs, xs[1:])):
            raise ValueError(f"active force-length corners must increase strictly: {xs}")
        if not self.plateau_start < 1.0 < self.plateau_end:
            raise ValueError("the plateau must contain the optimal length 1.0")
        if not 0.0 <= self.shallow_slope * (self.plateau_start - self.shallow_start) < 1.0:
            raise ValueError("the shallow ascending limb must stay between 0 and 1")

    @property
    def corners(self) -> tuple[float, ...]:
        return (self.zero_short, self.shallow_start, self.plateau_start, self.plateau_end, self.zero_long)

    @property
    def slope_changes(self) -> tuple[float, ...]:
        shallow_value = 1.0 - self.shallow_slope * (self.plateau_start - self.shallow_start)
        steep = shallow_value / (self.shallow_start - self.zero_short)
        descending = -1.0 / (self.zero_long - self.plateau_end)
        slopes = (0.0, steep, self.shallow_slope, 0.0, descending, 0.0)
        return tuple(b - a for a, b in zip(slopes, slopes[1:]))

    @property
    def half_width(self) -> float:
        xs = self.corners
        return 0.3 * min(b - a for a, b in zip(xs, xs[1:]))

    def value_and_derivative(self, l_norm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        value = np.zeros_like(l_norm, dtype=float)
        slope = np.zeros_like(l_norm, dtype=float)
        h = self.half_width
        for x_i, ds in zip(self.corners, self.slope_changes):
            r, dr = smooth_ramp(l_norm - x_i, h)
            value += ds * r
            slope += ds * dr
        return np.maximum(value, 0.0), np.where(value > 0.0, slope, 0.0)


def rising_part_implicit(value_old: np.ndarray, slope_old: np.ndarray, delta: np.ndarray
                         ) -> tuple[np.ndarray, np.ndarray]:
    """Force-length value for an implicit step: f(x_old) + max(f'(x_old), 0) * delta,
    floored at 0; and its derivative with delta.

    Taking the rising (stabilising) part of the slope implicitly and the falling part
    explicitly keeps every step's residual monotone (so it has one root) while making
    the step a Newton step on the ascending limb: a large dt then converges to the
    equilibrium instead of oscillating about it.
    """
    rising = np.maximum(slope_old, 0.0)
    value = value_old + rising * delta
    return np.maximum(value, 0.0), np.where(value > 0.0, rising, 0.0)


@dataclass(frozen=True)
class ExponentialForceLength:
    """Normalised exponential force-length curve of Thelen (2003, J Biomech Eng 125:70):
    f = (exp(shape * strain / strain_at_one) - 1) / (exp(shape) - 1) for strain > 0, else 0.
    Used for passive fibre force and for titin's f^K. Argument: strain (dimensionless).
    """

    strain_at_one: float
    shape: float

    def __post_init__(self) -> None:
        if not (np.all(np.asarray(self.strain_at_one) > 0.0) and np.all(np.asarray(self.shape) > 0.0)):
            raise ValueError("strain at one normalised force and shape must be positive")

    def value_and_derivative(self, strain: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        s = np.maximum(strain, 0.0)
        e, de = capped_exp(self.shape * s / self.strain_at_one)
        denom = np.expm1(self.shape)
        value = (e - 1.0) / denom
        slope = np.where(strain > 0.0, de * self.shape / self.strain_at_one / denom, 0.0)
        return value, slope


@dataclass(frozen=True)
class TendonForceStrain:
    """Normalised tendon force-strain curve: a quadratic toe up to half the strain at one
    normalised force, then linear (C1), zero in compression. f(strain_at_one) = 1."""

    strain_at_one: float

    def __post_init__(self) -> None:
        if not np.all(np.asarray(self.strain_at_one) > 0.0):
            raise ValueError("tendon strain at one normalised force must be positive")

    def value_and_derivative(self, strain: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        toe = 0.5 * self.strain_at_one
        k = 1.0 / (self.strain_at_one - 0.5 * toe)
        s = np.maximum(strain, 0.0)
        value = np.where(s < toe, k * s * s / (2.0 * toe), k * (s - 0.5 * toe))
        slope = np.where(s < toe, k * s / toe, k)
        return value, np.where(strain > 0.0, slope, 0.0)


@dataclass(frozen=True)
class ForceVelocity:
    """Force-velocity curve: Hill's (1938) hyperbola when shortening, linear when
    lengthening (as the series-titin paper prescribes).
    Argument: fibre velocity / (v_max * l_opt), lengthening positive. Value: normalised
    force multiplier, 0 at and beyond v_max shortening, 1 isometric.
    """

    curvature: float
    eccentric_slope: float

    def __post_init__(self) -> None:
        if not (np.all(np.asarray(self.curvature) > 0.0) and np.all(np.asarray(self.eccentric_slope) > 0.0)):
            raise ValueError("force-velocity curvature and eccentric slope must be positive")

    @property
    def isometric_slope(self) -> float:
        return 1.0 + 1.0 / self.curvature

    def value_and_derivative(self, v_norm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        k = self.curvature
        vc = np.clip(v_norm, -1.0, 0.0)
        denom = 1.0 - vc / k
        concentric = (1.0 + vc) / denom
        d_concentric = (1.0 + 1.0 / k) / denom**2
        value = np.where(v_norm > 0.0, 1.0 + self.eccentric_slope * v_norm, concentric)
        slope = np.where(v_norm > 0.0, self.eccentric_slope,
                         np.where(v_norm > -1.0, d_concentric, 0.0))
        return value, slope


@dataclass(frozen=True)
class SaturatingForceVelocity:
    """Force-velocity curve whose lengthening side saturates: Hill's (1938) hyperbola
    when shortening (as `ForceVelocity`), and when lengthening the hyperbola
    1 + (f_ecc - 1) v / (v + v_half), v_half = (f_ecc - 1) / slope, which starts with
    `eccentric_slope` at zero velocity and tends to `eccentric_max` (f_ecc): the
    lengthening force of muscle rises steeply at low speed and levels off (Katz 1939).
    Argument and value as in `ForceVelocity`.
    """

    curvature: float
    eccentric_slope: float
    eccentric_max: float
    _shortening: ForceVelocity = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        # The shortening side, built once (it also checks curvature and slope).
        object.__setattr__(self, "_shortening", ForceVelocity(self.curvature, self.eccentric_slope))
        if not np.all(np.asarray(self.eccentric_max) > 1.0):
            raise ValueError("the eccentric force maximum must exceed the isometric force (1)")

    def value_and_derivative(self, v_norm: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        value, slope = self._shortening.value_and_derivative(v_norm)
        rise = self.eccentric_max - 1.0
        v_half = rise / self.eccentric_slope
        v = np.maximum(v_norm, 0.0)
        lengthening = v_norm > 0.0
        return (np.where(lengthening, 1.0 + rise * v / (v + v_half), value),
                np.where(lengthening, rise * v_half / (v + v_half) ** 2, slope))


@dataclass(frozen=True)
class ExponentialTitinSpring:
    """Titin spring of LeMoyne et al. (2014), eq. 1: F = c (exp(k x) - 1) for x >= 0.
    Titin is a filament: it cannot push, so F = 0 for x < 0. x in m, F in N."""

    force_scale: float  # c [N]
    rate: float  # k [1/m]

    def value_and_derivative(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        xs = np.maximum(x, 0.0)
        e, de = capped_exp(self.rate * xs)
        value = self.force_scale * (e - 1.0)
        slope = np.where(x > 0.0, self.force_scale * self.rate * de, 0.0)
        return value, slope


@dataclass(frozen=True)
class LinearTitinSpring:
    """Titin spring of the earlier WFM (Petak et al. 2013): F = K_ts x for x >= 0, in N."""

    stiffness: float  # K_ts [N/m]

    def value_and_derivative(self, x: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return self.stiffness * np.maximum(x, 0.0), np.where(x > 0.0, self.stiffness, 0.0)


def smooth_step(x: np.ndarray, centre: float, width: float) -> tuple[np.ndarray, np.ndarray]:
    """C1 step 3t^2 - 2t^3 rising from 0 to 1 over [centre - width/2, centre + width/2]."""
    t = np.clip((x - centre) / width + 0.5, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t), 6.0 * t * (1.0 - t) / width
