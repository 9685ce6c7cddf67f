"""The compiled loops over muscles (step, outputs, step_outputs, total_force, run) are
written in each physics module, so that numba compiles each against its own model's
`step_one` and `outputs_one`; they must stay the same code. Compared as syntax trees,
docstrings and decorators aside: a change to one that is not made to the others fails
here, naming the function and the modules."""

from __future__ import annotations

import ast
import inspect

import pytest

from wfm_core.physics import hill, series_titin, wfm

MODULES = (wfm, series_titin, hill)
LOOPS = ("step", "outputs", "step_outputs", "total_force", "run")


def _code(function) -> str:
    tree = ast.parse(inspect.getsource(getattr(function, "py_func", function))).body[0]
    assert isinstance(tree, ast.FunctionDef)
    body = tree.body
    if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant):
        body = body[1:]  # the docstring
    return ast.dump(ast.Module(body=body, type_ignores=[]))


@pytest.mark.parametrize("name", LOOPS)
def test_each_loop_is_the_same_code_in_every_physics_module(name):
    codes = {module.__name__: _code(getattr(module, name)) for module in MODULES}
    first = codes[wfm.__name__]
    assert [m for m, code in codes.items() if code != first] == [], f"{name} differs from {wfm.__name__}'s"

