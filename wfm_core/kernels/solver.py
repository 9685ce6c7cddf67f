"""Scalar form of wfm_core.solvers.solve_increasing, compiled for one residual.

`monotone_solver(residual)` returns a compiled `solve(args, guess, step, xtol)` for the
compiled `residual(x, args) -> (g, dg/dx)`. The residual is bound when the solver is
built (a closure), not passed at call time: numba cannot cache a kernel that receives a
function as an argument. The same iteration as the numpy solver, element by element.
"""

from __future__ import annotations

import math

from wfm_core.kernels.jit import jit
from wfm_core.solvers import MAX_ITERATIONS, SolverError


def monotone_solver(residual):
    @jit
    def solve(args, guess, step, xtol):
        x = guess
        g, dg = residual(x, args)
        lo, hi = -math.inf, math.inf
        width = abs(step)
        for _ in range(MAX_ITERATIONS):
            if g <= 0.0:
                lo = x
            if g >= 0.0:
                hi = x
            newton = x - g / dg
            safe = math.isfinite(newton) and lo < newton < hi and dg > 0.0
            if abs(newton - x) <= xtol:
                return newton if safe else x
            if hi - lo <= xtol or g == 0.0:
                return x
            if safe:
                x = newton
            elif math.isfinite(lo) and math.isfinite(hi):
                x = 0.5 * (lo + hi)
            else:
                x = lo + width if math.isfinite(lo) else hi - width
                width *= 4.0
            g, dg = residual(x, args)
        if not (math.isfinite(lo) and math.isfinite(hi)):
            raise SolverError("no bracket found: residual is not increasing and unbounded")
        return x

    return solve
