"""The on-disk cache of compiled physics never serves one model's code for another's.

numba names a compiled function in machine code by its qualified name, its argument
types and a per-process counter. Two functions made by one factory (closures) share
the qualified name; compiled in different processes, cached, and then loaded into one
process, their counters could coincide and every call went to whichever was loaded
first: on cc84b2e, series-titin ran Hill's time loop (18.231 N where 20.614 N is right)
and Hill's raised SolverError. So no compiled function may be a closure, and every
model variant must give the same forces whatever ran before it in the process, cold
cache or warm, by `step` or by `total_force_series`.
"""

from __future__ import annotations

import importlib
import json
import os
import pkgutil
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from numba.core.caching import NullCache
from numba.core.registry import CPUDispatcher

import wfm_core.physics
from tests.helpers import CAT, ROOT
from wfm_core.models.warm import VARIANTS, variant_label

WORKER = ROOT / "tests" / "helpers" / "cache_worker.py"
LABELS = [variant_label(kind, options) for kind, options in VARIANTS]
AGREEMENT_N = 1e-9


def compiled_functions():
    """(where found, dispatcher) of every compiled function the physics modules hold."""
    seen = set()
    for info in pkgutil.iter_modules(wfm_core.physics.__path__, "wfm_core.physics."):
        module = importlib.import_module(info.name)
        for attribute, value in vars(module).items():
            if isinstance(value, CPUDispatcher) and id(value) not in seen:
                seen.add(id(value))
                yield f"{module.__name__}.{attribute}", value


def test_no_compiled_function_is_made_by_a_factory():
    found = list(compiled_functions())
    assert len(found) > 60  # every physics module was searched
    for where, dispatcher in found:
        func = dispatcher.py_func
        assert func.__closure__ is None, f"{where} is a closure"
        assert "<locals>" not in func.__qualname__, f"{where} was defined inside {func.__qualname__}"
        # Defined at the top of its own module, under its own name: one machine-code name each.
        assert getattr(importlib.import_module(func.__module__), func.__qualname__, None) is dispatcher, where
        assert not isinstance(dispatcher._cache, NullCache), f"{where} is not cached on disk"


def run_worker(cache: Path, labels: list[str], out: Path) -> dict[str, dict[str, np.ndarray]]:
    env = {**os.environ, "NUMBA_CACHE_DIR": str(cache)}
    subprocess.run([sys.executable, str(WORKER), str(out), *labels], env=env, check=True, timeout=600)
    with open(out, encoding="utf-8") as fh:
        return {label: {k: np.asarray(v) for k, v in runs.items()} for label, runs in json.load(fh).items()}


def assert_all_agree(reference: dict, *others: dict) -> None:
    for label, ref in reference.items():
        assert np.isfinite(ref["series"]).all(), label
        np.testing.assert_allclose(ref["step"], ref["series"], rtol=0, atol=AGREEMENT_N, err_msg=label)
        for other in others:
            for path in ("series", "step"):
                np.testing.assert_allclose(other[label][path], ref["series"], rtol=0, atol=AGREEMENT_N,
                                           err_msg=f"{label} ({path})")


def compiled_symbols(cache: Path) -> set[str]:
    """The project's function names in the cached machine code (Itanium-mangled)."""
    names = set()
    for path in cache.rglob("*.nbc"):
        data = path.read_bytes()
        start = data.find(b"_ZN8wfm_core")
        while start >= 0:
            end = start
            while end < len(data) and 32 < data[end] < 127:
                end += 1
            names.add(data[start:end].decode())
            start = data.find(b"_ZN8wfm_core", end)
    return names


def test_every_variant_agrees_in_any_order_cold_and_warm(tmp_path):
    cache = tmp_path / "cache"
    cold = run_worker(cache, LABELS, tmp_path / "cold.json")  # compiles everything
    warm_reversed = run_worker(cache, LABELS[::-1], tmp_path / "reversed.json")
    interleaved = LABELS[1::2] + LABELS[::2]
    warm_interleaved = run_worker(cache, interleaved, tmp_path / "interleaved.json")
    alone = {}
    for i, label in enumerate(LABELS):  # each in a fresh process of its own, warm cache
        alone.update(run_worker(cache, [label], tmp_path / f"alone{i}.json"))
    assert_all_agree(cold, warm_reversed, warm_interleaved, alone)
    assert not [s for s in compiled_symbols(cache) if "_3clocals_3e" in s]  # no "<locals>" in the cache


def test_caches_filled_by_separate_processes_and_merged(tmp_path):
    """The cache state that reproduced the fault on cc84b2e: one cache filled by a
    wfm-exp process and then a series-titin process, Hill's functions compiled in a
    process of its own elsewhere and copied in. Then both orders in one process."""
    merged, apart = tmp_path / "merged", tmp_path / "apart"
    wfm, series, hill = "wfm-exp force_velocity parallel", "series-titin", "hill"
    run_worker(merged, [wfm], tmp_path / "a.json")
    run_worker(merged, [series], tmp_path / "b.json")
    alone = run_worker(apart, [hill], tmp_path / "c.json")
    for source in apart.rglob("*"):
        target = merged / source.relative_to(apart)
        if source.is_dir():
            target.mkdir(exist_ok=True)
        elif not target.exists():
            shutil.copy2(source, target)
    forward = run_worker(merged, [hill, series, wfm], tmp_path / "forward.json")
    backward = run_worker(merged, [series, hill, wfm], tmp_path / "backward.json")
    reference = {**run_worker(tmp_path / "fresh", [series], tmp_path / "d.json"),
                 **run_worker(tmp_path / "fresh", [wfm], tmp_path / "e.json"), **alone}
    assert_all_agree(reference, forward, backward)


MANGLED_RECORD = """
import json, sys
import numpy as np
from numba import typeof
from numba.core.itanium_mangler import mangle_type_or_value
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
cat = load_parameter_set(sys.argv[1])
names = {}
for kind in sys.argv[2:]:
    names[kind] = mangle_type_or_value(typeof(make_model(kind, cat).records).dtype)
print(json.dumps(names))
"""


def test_a_record_type_is_named_by_its_layout_in_every_process(tmp_path):
    """numba's own name for a record type in machine code is a counter of the types a
    process has met: two models' specialisations of one shared function could share a
    symbol across processes, and cached code loaded together then read one model's
    parameters at the other's offsets (seen: Hill's isometric force 1e-4 N instead of
    20.8 N after series-titin ran, warm cache only). The name is the layout's digest:
    the same whatever the process met first, different between layouts."""
    def names(*kinds):
        out = subprocess.run([sys.executable, "-c", MANGLED_RECORD, str(CAT), *kinds], capture_output=True,
                             text=True, check=True, env={**os.environ, "NUMBA_CACHE_DIR": str(tmp_path)})
        return json.loads(out.stdout)

    alone, after_others = names("hill"), names("series-titin", "wfm-exp", "hill")
    assert alone["hill"] == after_others["hill"]
    assert len({after_others[k] for k in after_others}) == 3
    assert not any("RecordILi" in name for name in after_others.values())  # no counter in the name


def test_no_cached_symbol_names_a_record_by_a_counter(tmp_path):
    run_worker(tmp_path, ["hill", "series-titin"], tmp_path / "out.json")
    symbols = compiled_symbols(tmp_path)
    assert any("6RecordI" in s for s in symbols)
    assert not [s for s in symbols if "6RecordILi" in s]


@pytest.mark.parametrize("label", [LABELS[0], "hill"])
def test_this_process_agrees_with_a_fresh_one(label, tmp_path):
    """Whatever the test session ran before, this process's forces are a fresh one's."""
    sys.path.insert(0, str(WORKER.parent))
    try:
        from cache_worker import forces
    finally:
        sys.path.pop(0)
    from wfm_core.models.warm import variant_models

    here = forces(dict(variant_models())[label])
    fresh = run_worker(tmp_path / "cache", [label], tmp_path / "fresh.json")
    assert_all_agree(fresh, {label: {k: np.asarray(v) for k, v in here.items()}})
