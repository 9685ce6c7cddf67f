"""The root finder of every implicit step: a safeguarded Newton iteration for a strictly
increasing scalar residual.

Every model's implicit step is arranged so that, per muscle, it reduces to scalar
equations g(x) = 0 with g strictly increasing in x and unbounded (a damping or inertia
term adds c x with c > 0). Such an equation has exactly one root, a bracket around it
can always be found by expansion, and Newton's method safeguarded by bisection inside
the bracket converges from any start. That is what keeps the fixed-step stepper from
blowing up: no step returns NaN or inf for finite inputs.

Each solve is a module-level function of its own, written out in the physics module of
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
compiled function in wfm_core.physics is made by a factory (tests/core/physics/test_compiled_cache.py).
"""

from __future__ import annotations

import math

from wfm_core.physics.jit import jit

__all__ = ["MAX_ITERATIONS", "STEP_XTOL", "SolverError", "newton_iteration", "unbracketed"]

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
