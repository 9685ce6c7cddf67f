"""Tendon and pennation shared by the Hill and series-titin models.

Pennation keeps the fibre's thickness h = l_opt sin(alpha_opt) constant (Zajac 1989),
so a fibre of length x spans sqrt(x^2 - h^2) along the tendon and cos(alpha) =
sqrt(x^2 - h^2) / x. The tendon is the normalised `TendonForceStrain` curve scaled by
f_o, with strain (L - fibre projection - tendon slack length) / tendon slack length.
"""

from __future__ import annotations

import numpy as np

from wfm_core.curves import TendonForceStrain

# A fibre may not become shorter than this multiple of its thickness: at x = h the
# fibre would stand perpendicular to the tendon (alpha = 90 deg).
MIN_FIBRE_OVER_THICKNESS = 1.02
# Nor shorter than this fraction of its optimal length: with no pennation the thickness
# is 0 and only this keeps cos(alpha) = along / x defined (found by tests/test_properties.py).
MIN_FIBRE_OVER_OPTIMAL = 0.01


class Musculotendon:
    def __init__(self, p):
        self.f_max = p["max_isometric_force"]
        self.l_opt = p["optimal_fiber_length"]
        self.thickness = self.l_opt * np.sin(p["pennation_angle_at_optimal"])
        self.tendon_slack = p["tendon_slack_length"]
        self.tendon = TendonForceStrain(p["tendon_strain_at_one_norm_force"])
        self.min_fibre = np.maximum(MIN_FIBRE_OVER_THICKNESS * self.thickness, MIN_FIBRE_OVER_OPTIMAL * self.l_opt)

    def kernel_values(self) -> dict[str, np.ndarray | float]:
        """The derived values the compiled kernels read (wfm_core.kernels.musculotendon)."""
        return {"thickness": self.thickness, "min_fibre": self.min_fibre}

    def projection(self, fibre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Fibre length along the tendon [m] and its derivative with fibre length."""
        x = np.maximum(fibre, self.min_fibre)
        along = np.sqrt(x * x - self.thickness**2)
        # Below the minimum the projection is held constant: zero slope there.
        return along, np.where(fibre >= x, x / along, 0.0)

    def cos_pennation(self, fibre: np.ndarray) -> np.ndarray:
        x = np.maximum(fibre, self.min_fibre)
        return np.sqrt(x * x - self.thickness**2) / x

    def tendon_force(self, length: np.ndarray, fibre: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Tendon force [N] and its derivative with fibre length [N/m] (negative)."""
        along, d_along = self.projection(fibre)
        strain = (length - along - self.tendon_slack) / self.tendon_slack
        f, df = self.tendon.value_and_derivative(strain)
        return self.f_max * f, -self.f_max * df * d_along / self.tendon_slack

    def fibre_length_at_slack_tendon(self, length: np.ndarray) -> np.ndarray:
        """Fibre length whose projection fills L minus the tendon slack length."""
        along = np.maximum(length - self.tendon_slack, 1e-3 * self.l_opt)
        return np.sqrt(along * along + self.thickness**2)
