"""Shared fixtures: paths, the committed parameter sets and protocols, model variants."""

from __future__ import annotations

from pathlib import Path

import pytest

from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.protocols import load_protocol
from wfm_core.resources import HERZOG_LEONARD_FILES

ROOT = Path(__file__).resolve().parents[1]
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


@pytest.fixture(scope="session")
def cat_params():
    return load_parameter_set(CAT)


@pytest.fixture(scope="session")
def mouse_params():
    return load_parameter_set(MOUSE)


def params_for(kind: str, topology: str | None):
    return load_parameter_set(MOUSE if topology == "literal" else CAT)


@pytest.fixture(scope="session", params=VARIANTS, ids=VARIANT_IDS)
def variant(request):
    kind, topology = request.param
    return make_model(kind, params_for(kind, topology), topology=topology)


@pytest.fixture(scope="session")
def hl_protocol():
    return load_protocol(CONFIG / "protocols" / "herzog_leonard_2002_fig7.yaml")


@pytest.fixture(scope="session")
def hl_files():
    missing = [p for p in HL_FILES if not p.is_file()]
    if missing:
        pytest.fail(f"the repository's recordings are missing: {missing}")
    return HL_FILES
