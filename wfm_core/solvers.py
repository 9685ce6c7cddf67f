"""Vectorised root finding for the implicit steps.

Every model's implicit step is arranged so that it reduces, per muscle, to one scalar
equation g(x) = 0 with g strictly increasing in x and unbounded (a damping or inertia
term adds c * x with c > 0). Such an equation has exactly one root, a bracket around it
can always be found by expansion, and Newton's method safeguarded by bisection inside
the bracket converges for any starting point. That is what makes the fixed-step
stepper unable to blow up: no step can return NaN or inf for finite inputs.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

Residual = Callable[[np.ndarray], tuple[np.ndarray, np.ndarray]]


class SolverError(RuntimeError):
    """The bracket could not be found (the residual was not increasing and unbounded)."""


def solve_increasing(
    residual: Residual,
    guess: np.ndarray,
    step: np.ndarray | float,
    *,
    xtol: float,
    max_iter: int = 80,
    max_expand: int = 40,
) -> np.ndarray:
    """Solve residual(x) = 0 elementwise for a strictly increasing residual.

    residual: maps x (shape (N,)) to (g, dg/dx), both shape (N,).
    guess:    starting point, shape (N,) (the previous step's solution is a good one).
    step:     initial half-width of the bracket search (same unit as x).
    xtol:     absolute tolerance on x; iteration stops when the bracket is this narrow
              or the Newton update is smaller than it.
    """
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        x0 = np.asarray(guess, dtype=float).copy()
        g0, dg0 = residual(x0)
        lo = np.where(g0 <= 0.0, x0, -np.inf)
        hi = np.where(g0 >= 0.0, x0, np.inf)
        width = np.broadcast_to(np.abs(np.asarray(step, dtype=float)), x0.shape).copy()
        for _ in range(max_expand):
            need_hi = ~np.isfinite(hi)
            need_lo = ~np.isfinite(lo)
            if not (need_hi.any() or need_lo.any()):
                break
            trial = np.where(need_hi, x0 + width, np.where(need_lo, x0 - width, x0))
            g, _ = residual(trial)
            hi = np.where(need_hi & (g >= 0.0), trial, hi)
            lo = np.where(need_hi & (g <= 0.0), trial, lo)
            lo = np.where(need_lo & (g <= 0.0), trial, lo)
            hi = np.where(need_lo & (g >= 0.0), trial, hi)
            width *= 4.0
        else:
            if not (np.isfinite(lo).all() and np.isfinite(hi).all()):
                raise SolverError("no bracket found: residual is not increasing and unbounded")

        x = x0
        g, dg = g0, dg0
        done = np.zeros(x.shape, dtype=bool)
        for _ in range(max_iter):
            lo = np.where(g <= 0.0, x, lo)
            hi = np.where(g >= 0.0, x, hi)
            newton = x - g / dg
            # Converged: the Newton correction is below tolerance, or the bracket is.
            done |= (np.abs(newton - x) <= xtol) | (hi - lo <= xtol) | (g == 0.0)
            bad = ~np.isfinite(newton) | (newton <= lo) | (newton >= hi) | (dg <= 0.0)
            x = np.where(done, x, np.where(bad, 0.5 * (lo + hi), newton))
            if done.all():
                break
            g, dg = residual(x)
        return x
