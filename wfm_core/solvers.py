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


# Newton iterations plus bracket expansions per solve: a fourfold expansion from a 1e-3
# relative step spans any physical range in well under 40, and bisection then halves a
# bracket to 1e-12 of its width in another 40.
MAX_ITERATIONS = 120


# The per-step solves' tolerance, relative to the model's length scale (l_opt). The solver
# returns the iterate with its last Newton correction applied, so where Newton converges
# (quadratically) the returned root is far closer than this; at f_V's kink at zero
# velocity, where Newton may fall back on bisection, the error is at most this: 1e-9
# l_opt is 4e-11 m on the cat soleus, 4e-7 N through its series spring. A tighter
# tolerance costs an evaluation per step and buys nothing measurable.
STEP_XTOL = 1e-9


class SolverError(RuntimeError):
    """The bracket could not be found (the residual was not increasing and unbounded)."""


def solve_increasing(
    residual: Residual,
    guess: np.ndarray,
    step: np.ndarray | float,
    *,
    xtol: float,
    max_iter: int = MAX_ITERATIONS,
) -> np.ndarray:
    """Solve residual(x) = 0 elementwise for a strictly increasing residual.

    residual: maps x (shape (N,)) to (g, dg/dx), both shape (N,).
    guess:    starting point, shape (N,) (the previous step's solution is a good one).
    step:     initial width of the bracket search (same unit as x).
    xtol:     absolute tolerance on x; iteration stops when the bracket is this narrow
              or the Newton update is smaller than it (and that last update, if it
              stays inside the bracket, is applied).

    Newton's method from the guess, with every evaluated point narrowing a bracket
    [lo, hi] (g(lo) <= 0 <= g(hi)). A Newton step that is not finite or leaves the
    bracket is replaced by bisection once both ends are known, and until then by a step
    of `step`, growing fourfold, away from the known end (the residual is unbounded,
    so that finds the other end). No evaluation is spent on the bracket when Newton's
    steps behave, which they do in nearly every real-time step.
    """
    with np.errstate(over="ignore", invalid="ignore", divide="ignore"):
        x = np.asarray(guess, dtype=float).copy()
        g, dg = residual(x)
        lo = np.full(x.shape, -np.inf)
        hi = np.full(x.shape, np.inf)
        width = np.broadcast_to(np.abs(np.asarray(step, dtype=float)), x.shape).copy()
        done = np.zeros(x.shape, dtype=bool)
        for _ in range(max_iter):
            lo = np.where(g <= 0.0, x, lo)
            hi = np.where(g >= 0.0, x, hi)
            newton = x - g / dg
            bad = ~np.isfinite(newton) | (newton <= lo) | (newton >= hi) | (dg <= 0.0)
            # Converged: the Newton correction is below tolerance (then it is applied, where
            # it is safe), or the bracket is.
            small = ~done & (np.abs(newton - x) <= xtol)
            x = np.where(small & ~bad, newton, x)
            done |= small | (hi - lo <= xtol) | (g == 0.0)
            if done.all():
                return x
            bracketed = np.isfinite(lo) & np.isfinite(hi)
            fallback = np.where(bracketed, 0.5 * (lo + hi), np.where(np.isfinite(lo), lo + width, hi - width))
            width = np.where(bad & ~bracketed, 4.0 * width, width)
            x = np.where(done, x, np.where(bad, fallback, newton))
            g, dg = residual(x)
        if not (np.isfinite(lo) & np.isfinite(hi) | done).all():
            raise SolverError("no bracket found: residual is not increasing and unbounded")
        return x
