"""Scalar form of wfm_core.solvers.solve_increasing, compiled: one safeguarded Newton
iteration (`newton_iteration`) that every residual's solve loop calls.

Each solve is a module-level function of its own, written out in the kernel module of
its residual:

    @jit
    def _solve_x(args, guess, step, xtol):
        x, lo, hi, width = guess, -math.inf, math.inf, abs(step)
        for _ in range(MAX_ITERATIONS):
            g, dg = _x_residual(x, args)
            x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
            if done:
                return x
        return unbracketed(x, lo, hi)

Why not a factory that binds the residual in a closure: numba names a compiled function
in machine code by its qualified name, its argument types and a per-process counter.
Closures made by one factory share the qualified name, and when two of them with the
same argument types were compiled in different processes and cached, the counter can
coincide: loaded together, the process links both calls to whichever was loaded first,
and one model runs another's code (a wrong force or a SolverError, never a crash).
Passing the residual as an argument would instead defeat the on-disk cache. So no
compiled function in wfm_core.kernels is made by a factory (tests/test_kernel_cache.py).
"""

from __future__ import annotations

import math

from wfm_core.kernels.jit import jit
from wfm_core.solvers import MAX_ITERATIONS, SolverError

__all__ = ["MAX_ITERATIONS", "newton_iteration", "unbracketed"]


@jit
def newton_iteration(x, g, dg, lo, hi, width, xtol):
    """One iteration for a strictly increasing residual g(x) with slope dg at x.

    Narrows the bracket [lo, hi] with x, then takes Newton's step if it is finite and
    inside the bracket, else bisects a known bracket, else steps `width` (growing
    fourfold) away from the known end. Returns (x, lo, hi, width, done); when done, x
    is the root: Newton's last correction was below xtol (applied where safe), or the
    bracket is below xtol, or g(x) = 0.
    """
    if g <= 0.0:
        lo = x
    if g >= 0.0:
        hi = x
    newton = x - g / dg
    safe = math.isfinite(newton) and lo < newton < hi and dg > 0.0
    if abs(newton - x) <= xtol:
        return (newton if safe else x), lo, hi, width, True
    if hi - lo <= xtol or g == 0.0:
        return x, lo, hi, width, True
    if safe:
        return newton, lo, hi, width, False
    if math.isfinite(lo) and math.isfinite(hi):
        return 0.5 * (lo + hi), lo, hi, width, False
    if math.isfinite(lo):
        return lo + width, lo, hi, 4.0 * width, False
    return hi - width, lo, hi, 4.0 * width, False


@jit
def unbracketed(x, lo, hi):
    """After MAX_ITERATIONS: x if a bracket was found (the root to within it), else
    SolverError (the residual was not increasing and unbounded)."""
    if not (math.isfinite(lo) and math.isfinite(hi)):
        raise SolverError("no bracket found: residual is not increasing and unbounded")
    return x
