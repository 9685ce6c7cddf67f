"""Shared fixtures: paths, the committed parameter sets and protocols, model variants."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.protocols import load_protocol

ROOT = Path(__file__).resolve().parents[1]
CONFIG = ROOT / "config"
# The measured data live beside the project (../shared/data), read-only.
SHARED_DATA = Path(os.environ.get("WFM_SHARED_DATA", ROOT.parent / "shared" / "data"))
HL_FILES = sorted((SHARED_DATA / "herzog_leonard_2002").glob("dataHerzogLeonard2002Figure7*.csv"))

CAT = CONFIG / "parameter_sets" / "herzog_leonard2002_cat_soleus.yaml"
MOUSE = CONFIG / "parameter_sets" / "lemoyne2014_mouse_soleus.yaml"

# Every model variant the product offers: (model kind, WFM topology or None). The
# literal WFM runs on its own paper's (mouse) values: with the cat starting values its
# titin is too compliant to balance the CE's torque near optimal length (README).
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
    if len(HL_FILES) != 2:
        pytest.fail(f"expected the two Herzog & Leonard files under {SHARED_DATA}; set WFM_SHARED_DATA")
    return HL_FILES
