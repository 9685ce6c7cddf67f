"""What the tests share: paths, the committed parameter sets, every model variant.
Test files import from here (and tests.helpers.*), never from each other or conftest."""

from __future__ import annotations

from pathlib import Path

from wfm_core.parameters import load_parameter_set
from wfm_core.resources import HERZOG_LEONARD_FILES

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / "config"
# The recordings the project carries (data/README.md).
HL_FILES = list(HERZOG_LEONARD_FILES)

CAT = CONFIG / "parameter_sets" / "herzog_leonard2002_cat_soleus.yaml"
MOUSE = CONFIG / "parameter_sets" / "lemoyne2014_mouse_soleus.yaml"

# Every model variant the product offers: (model kind, WFM topology or None). The
# literal WFM runs on its own paper's (mouse) values: with the cat starting values its
# titin is too compliant to balance the CE's torque near optimal length (docs/validation.md).
VARIANTS = [
    ("wfm-exp", "literal"), ("wfm-exp", "parallel"),
    ("wfm-linear", "literal"), ("wfm-linear", "parallel"),
    ("series-titin", None), ("hill", None),
]
VARIANT_IDS = [f"{k}-{t}" if t else k for k, t in VARIANTS]


def params_for(kind: str, topology: str | None):
    """The starting set a variant runs on in the tests (VARIANTS)."""
    return load_parameter_set(MOUSE if topology == "literal" else CAT)


def modules_loaded_by(imports: str, watched: tuple[str, ...]) -> list[str]:
    """The modules of `watched` (names, or top-level packages) that `import {imports}`
    loads in a fresh interpreter: what a process pays for at start-up."""
    import subprocess
    import sys

    code = (f"import sys, {imports}\n"
            f"watched = {watched!r}\n"
            "print(' '.join(m for m in sys.modules if m in watched or m.split('.')[0] in watched))")
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=False)
    if result.returncode != 0:
        raise AssertionError(f"import {imports} failed: {result.stderr[-2000:]}")
    return result.stdout.split()
