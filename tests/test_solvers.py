"""The safeguarded Newton solver (numpy and compiled forms): it finds the one root of an
increasing residual from any start, and returns the iterate with its last Newton
correction applied, so a converged root is far closer than the tolerance."""

from __future__ import annotations

import numpy as np
import pytest
from numba import njit

from wfm_core.kernels.solver import MAX_ITERATIONS, newton_iteration, unbracketed
from wfm_core.solvers import solve_increasing

ROOT = 1.0
XTOL = 1e-6
GUESSES = (1.3, 0.9, -40.0, 250.0)  # near, either side, and far enough to need the bracket search


def cubic(x):
    """g = x^3 + x - 2: increasing, unbounded, one root at 1."""
    return x**3 + x - 2.0, 3.0 * x**2 + 1.0


@njit
def cubic_residual(x, args):
    return x**3 + x - args[0], 3.0 * x**2 + 1.0


@njit
def solve_cubic(args, guess, step, xtol):
    """The solve loop every kernel writes out for its residual (kernels.solver)."""
    x, lo, hi, width = guess, -np.inf, np.inf, abs(step)
    for _ in range(MAX_ITERATIONS):
        g, dg = cubic_residual(x, args)
        x, lo, hi, width, done = newton_iteration(x, g, dg, lo, hi, width, xtol)
        if done:
            return x
    return unbracketed(x, lo, hi)


def test_numpy_solver_returns_the_corrected_iterate_from_any_start():
    x = solve_increasing(cubic, np.array(GUESSES), 0.1, xtol=XTOL)
    # Quadratic convergence: the last correction was below XTOL, so the root it leads to
    # is within about XTOL^2 of the true one (round-off aside).
    np.testing.assert_allclose(x, ROOT, rtol=0, atol=1e-13)


def test_compiled_solver_returns_the_corrected_iterate_from_any_start():
    for guess in GUESSES:
        assert solve_cubic((2.0,), guess, 0.1, XTOL) == pytest.approx(ROOT, abs=1e-13), guess


def test_the_two_solvers_agree():
    numpy_roots = solve_increasing(cubic, np.array(GUESSES), 0.1, xtol=XTOL)
    compiled = np.array([solve_cubic((2.0,), g, 0.1, XTOL) for g in GUESSES])
    np.testing.assert_array_equal(compiled, numpy_roots)


def test_a_kink_at_the_root_still_converges_within_the_tolerance():
    """Where the slope jumps at the root (as f_V's does at zero velocity), Newton can
    overshoot and the bracket takes over: the answer is then within the tolerance."""
    def kinked(x):
        return np.where(x > 0.0, 30.0 * x, x), np.where(x > 0.0, 30.0, 1.0)

    x = solve_increasing(kinked, np.array([0.5, -0.5, 1e-3]), 0.1, xtol=XTOL)
    np.testing.assert_allclose(x, 0.0, atol=XTOL)
