"""The one set of numba options every kernel is compiled with.

cache: compiled code is kept next to the source (__pycache__), so a node process starts
in well under a second after the first run. error_model="numpy": a division by zero
gives inf/NaN as in numpy (the solver's safeguards rely on that) instead of raising.
No fastmath: kernels must round like their numpy references.
"""

from __future__ import annotations

from numba import njit

jit = njit(cache=True, error_model="numpy", nogil=True)
