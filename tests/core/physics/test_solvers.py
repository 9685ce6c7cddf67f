"""The safeguarded Newton iteration every implicit step solves with (physics.solver): it
finds the one root of an increasing residual from any start, returns the iterate with
its last Newton correction applied (so a converged root is far closer than the
tolerance), holds a kinked root within the tolerance, and refuses a residual that has
no root."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from wfm_core.physics.solver import MAX_ITERATIONS, SolverError, newton_iteration, unbracketed

ROOT = 1.0
XTOL = 1e-6
GUESSES = (1.3, 0.9, -40.0, 250.0)  # near, either side, and far enough to need the bracket search


@njit
def cubic_residual(x, args):
    """g = x^3 + x - 2: increasing, unbounded, one root at 1."""
    return x**3 + x - args[0], 3.0 * x**2 + 1.0


@njit
def kinked_residual(x, args):
    """Slope 30 above the root at 0, 1 below: as f_V's slope jumps at zero velocity."""
    return (30.0 * x, 30.0) if x > 0.0 else (x, 1.0)


@njit
def bounded_residual(x, args):
    """arctan(x) + 2: increasing but positive everywhere: no root, so no bracket."""
    return np.arctan(x) + 2.0, 1.0 / (1.0 + x * x)


@njit
def solve(kind, args, guess, step, xtol):
    """The solve loop every physics module writes out for its residual (physics.solver)."""
    x, lo, hi, width = guess, -np.inf, np.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        if kind == 0:
            g, dg = cubic_residual(x, args)
        elif kind == 1:
            g, dg = kinked_residual(x, args)
        else:
            g, dg = bounded_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


def test_the_corrected_iterate_is_returned_from_any_start():
    # Quadratic convergence: the last correction was below XTOL, so the root it leads to
    # is within about XTOL^2 of the true one (round-off aside).
    for guess in GUESSES:
        assert solve(0, (2.0,), guess, 0.1, XTOL) == pytest.approx(ROOT, abs=1e-13), guess


def test_a_kink_at_the_root_still_converges_within_the_tolerance():
    """Where the slope jumps at the root, Newton can overshoot and the bracket takes
    over: the answer is then within the tolerance."""
    for guess in (0.5, -0.5, 1e-3):
        assert abs(solve(1, (0.0,), guess, 0.1, XTOL)) <= XTOL, guess


def test_a_residual_without_a_root_is_refused():
    with pytest.raises(SolverError, match="no bracket found"):
        solve(2, (0.0,), 0.0, 0.1, XTOL)
