"""Units accepted in data files, and their conversion to SI.

Every value in a parameter set or protocol file carries a unit string. Each physical
quantity accepts a short, explicit list of spellings; anything else is an error, so a
value in N/mm can never be read as N/m by accident. Conversion to SI (m, N, s, kg,
rad) happens once, here, at the edge of the library (REP 103).
"""

from __future__ import annotations

import math

# quantity -> {unit spelling: factor to SI}
UNITS: dict[str, dict[str, float]] = {
    "length": {"m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6},
    "force": {"N": 1.0, "mN": 1e-3, "kN": 1e3},
    "stiffness": {"N/m": 1.0, "N/mm": 1e3},
    "damping": {"N*s/m": 1.0, "N/(m/s)": 1.0, "N*s/mm": 1e3, "N/(mm/s)": 1e3},
    "inverse_length": {"1/m": 1.0, "1/mm": 1e3},
    "time": {"s": 1.0, "ms": 1e-3},
    "frequency": {"Hz": 1.0},
    "velocity": {"m/s": 1.0, "mm/s": 1e-3},
    "mass": {"kg": 1.0, "g": 1e-3, "mg": 1e-6},
    "angle": {"rad": 1.0, "deg": math.pi / 180.0},
    # Normalised quantities state what they are normalised by.
    "dimensionless": {"1": 1.0},
    "optimal_lengths_per_second": {"l_opt/s": 1.0},
}

SI_UNIT: dict[str, str] = {
    "length": "m",
    "force": "N",
    "stiffness": "N/m",
    "damping": "N*s/m",
    "inverse_length": "1/m",
    "time": "s",
    "frequency": "Hz",
    "velocity": "m/s",
    "mass": "kg",
    "angle": "rad",
    "dimensionless": "1",
    "optimal_lengths_per_second": "l_opt/s",
}


class UnitError(ValueError):
    """A unit string that does not belong to the expected quantity."""


def to_si(value: float, unit: str, quantity: str) -> float:
    """Convert `value` given in `unit` to the SI unit of `quantity`.

    Raises UnitError naming the accepted spellings when `unit` does not measure
    `quantity` (for example "N/mm" given for a length).
    """
    try:
        table = UNITS[quantity]
    except KeyError:
        raise UnitError(f"unknown quantity {quantity!r}") from None
    if unit not in table:
        accepted = ", ".join(repr(u) for u in table)
        raise UnitError(f"unit {unit!r} does not measure {quantity}; use one of {accepted}")
    return float(value) * table[unit]


def from_si(value: float, unit: str, quantity: str) -> float:
    """Inverse of `to_si`."""
    return float(value) / to_si(1.0, unit, quantity)
