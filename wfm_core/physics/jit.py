"""The one set of numba options every physics function is compiled with, and where the
compiled code is cached.

cache: compiled code is kept on disk, so a node process starts in well under a second
after the first run. error_model="numpy": a division by zero gives inf/NaN as in numpy
(the solver's safeguards rely on that) instead of raising. No fastmath: every result
must be the same bits whatever the build (NUMBA_DISABLE_JIT=1 included), and
reassociated or contracted arithmetic is not.

numba names a record type in machine code by a counter of the types the process has
met so far (types.Record.mangling_args), and a function's symbol by its name, a second
per-process counter and its argument types. Two processes that met their record types
in different orders can thus give two models' specialisations of one shared function
(muscle.active_force_length for the Hill record, say, and for the series-titin record)
one symbol; loaded from the cache into one process, one model's code then reads its
parameters at the other's offsets (the Hill model's isometric force came out 1e-4 N
instead of 20.8 N after series-titin had run). Here a record type is named by a digest
of its layout (`_record_mangling_args`): the same layout, the same name, in every
process; different layouts, different names.

numba invalidates a cached function when its own source file changes, not when a
function it calls, in another file, does: after an edit to physics/curves.py the
functions in physics/wfm.py would keep running the old curves. So the cache lives in a
directory named by a digest of every source they are compiled from (PhysicsCacheLocator):
any edit starts a fresh cache. Root: $NUMBA_CACHE_DIR if set, else $XDG_CACHE_HOME or
~/.cache, under wfm/numba/; if that is not writable, numba's own locations are used.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path

import numba
from numba import njit, types

# The physics cache leans on two numba internals that are not numba's public API:
# CacheImpl's list of cache locators and Record's mangling_args. Both are checked here,
# once, against the numba this was tested with (requirements.lock); a numba without them
# is refused at import, since without them a cached function can read another model's
# parameters.
TESTED_NUMBA = ("0.68.1",)
try:
    from numba.core.caching import CacheImpl, UserProvidedCacheLocator
except ImportError as exc:  # pragma: no cover - a numba that moved its cache internals
    raise ImportError(f"numba {numba.__version__}: numba.core.caching has no CacheImpl/UserProvidedCacheLocator, "
                      f"which the physics cache needs (tested with numba {', '.join(TESTED_NUMBA)})") from exc
if not (isinstance(getattr(CacheImpl, "_locator_classes", None), list)
        and isinstance(getattr(types.Record, "mangling_args", None), property)):  # pragma: no cover
    raise ImportError(f"numba {numba.__version__}: CacheImpl._locator_classes or Record.mangling_args is not what "
                      f"the physics cache relies on (tested with numba {', '.join(TESTED_NUMBA)})")

PHYSICS_DIR = Path(__file__).resolve().parent
# Everything the compiled code is built from: the physics package, nothing outside it.
PHYSICS_SOURCES = tuple(sorted(PHYSICS_DIR.glob("*.py")))


def source_digest(paths) -> str:
    """A short digest of the files' names and contents."""
    digest = hashlib.sha256()
    for path in paths:
        digest.update(Path(path).name.encode() + b"\0" + Path(path).read_bytes() + b"\0")
    return digest.hexdigest()[:16]


def cache_root() -> Path:
    if os.environ.get("NUMBA_CACHE_DIR"):
        return Path(os.environ["NUMBA_CACHE_DIR"])
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "wfm" / "numba"


SOURCE_DIGEST = source_digest(PHYSICS_SOURCES)


class PhysicsCacheLocator(UserProvidedCacheLocator):
    """numba's cache location for functions defined in wfm_core/physics only:
    cache_root()/SOURCE_DIGEST/... (other numba code in the process is untouched)."""

    def __init__(self, py_func, py_file):
        self._py_file = py_file
        self._lineno = py_func.__code__.co_firstlineno
        self._cache_path = str(cache_root() / SOURCE_DIGEST / self.get_suitable_cache_subpath(py_file))

    @classmethod
    def from_function(cls, py_func, py_file):
        if Path(py_file).resolve().parent != PHYSICS_DIR:
            return None
        # The source-file mixin's from_function: None unless the file exists and the
        # cache directory can be created and written (then numba tries its own).
        return super(UserProvidedCacheLocator, cls).from_function(py_func, py_file)


if PhysicsCacheLocator not in CacheImpl._locator_classes:
    CacheImpl._locator_classes.insert(0, PhysicsCacheLocator)

def _record_mangling_args(record: types.Record) -> tuple[str, tuple[str, ...]]:
    """A record type's name in machine code: its layout's digest (fields, types, offsets,
    size, alignment, all in record.name), not the order the process met it in."""
    return "Record", (hashlib.sha256(record.name.encode()).hexdigest()[:20],)


# numba declares mangling_args as a property of every type; this replaces Record's.
types.Record.mangling_args = property(_record_mangling_args)  # type: ignore[method-assign,assignment]

jit = njit(cache=True, error_model="numpy", nogil=True)
