"""The loops over muscles (`step`, `outputs`, `step_outputs`, `total_force`, `run`) are
written once per physics module: numba compiles each against the `step_one`,
`outputs_one` and `total_force_one` it finds among its own module's globals. So the
copies are held to one text here: a change to one that is not made to the others
fails, and each module's `_column` hands on every state row in order."""

from __future__ import annotations

import ast
import inspect

import pytest

from wfm_core.physics import hill, series_titin, wfm

MODULES = (wfm, series_titin, hill)
LOOPS = ("step", "outputs", "step_outputs", "total_force", "run")


def _functions(module) -> dict[str, ast.FunctionDef]:
    tree = ast.parse(inspect.getsource(module))
    return {node.name: node for node in tree.body if isinstance(node, ast.FunctionDef)}


@pytest.mark.parametrize("name", LOOPS)
def test_each_loop_is_the_same_text_in_every_physics_module(name):
    texts = {module.__name__: ast.dump(_functions(module)[name]) for module in MODULES}
    first = texts[wfm.__name__]
    drifted = [module for module, text in texts.items() if text != first]
    assert not drifted, f"{name} in {', '.join(drifted)} differs from {wfm.__name__}'s: change every copy"


@pytest.mark.parametrize("module", MODULES, ids=lambda m: m.__name__.rsplit(".", 1)[-1])
def test_column_hands_on_every_state_row_in_order(module):
    """`_column(state, i)` is the tuple state[0, i], ..., state[n - 1, i] of the
    module's n STATES, no row left out, none twice."""
    returned = _functions(module)["_column"].body[-1]
    assert isinstance(returned, ast.Return) and isinstance(returned.value, ast.Tuple)
    rows = []
    for element in returned.value.elts:
        assert isinstance(element, ast.Subscript) and isinstance(element.slice, ast.Tuple)
        row, column = element.slice.elts
        assert isinstance(row, ast.Constant) and isinstance(column, ast.Name) and column.id == "i"
        rows.append(row.value)
    assert rows == list(range(len(module.STATES)))
