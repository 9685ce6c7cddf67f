"""Shared fixtures: the committed parameter sets and protocols, model variants (what
they are built from is tests.helpers)."""

from __future__ import annotations

import signal
from pathlib import Path

import pytest

import wfm_core.bodies  # noqa: F401  (picks MuJoCo's offscreen GL backend before any test imports mujoco)
from tests.helpers import CAT, CONFIG, HL_FILES, MOUSE, VARIANT_IDS, VARIANTS, params_for
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.protocols import load_protocol

# A suite started in the background by a script (`cmd &`) inherits SIGINT ignored, and
# so would every process a test starts: the tests that press Ctrl-C on a command would
# see it ignored. A handler of this process's own is reset to the default at exec.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)


@pytest.fixture(scope="session")
def cat_params():
    return load_parameter_set(CAT)


@pytest.fixture(scope="session")
def mouse_params():
    return load_parameter_set(MOUSE)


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


ROS_TESTS = Path(__file__).parent / "ros"


def pytest_collection_modifyitems(items):
    """Every test under tests/ros/ is marked `ros`: `-m "not ros"` runs the library alone."""
    for item in items:
        if ROS_TESTS in Path(item.fspath).parents:
            item.add_marker(pytest.mark.ros)
