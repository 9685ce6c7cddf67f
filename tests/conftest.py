"""Shared fixtures: the committed parameter sets and protocols, model variants (what
they are built from is tests.helpers)."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest

import wfm_core.bodies  # noqa: F401  (picks MuJoCo's offscreen GL backend before any test imports mujoco)
from tests.helpers import CAT, CONFIG, HL_FILES, MOUSE, VARIANT_IDS, VARIANTS, params_for
from wfm_core.models import make_model
from wfm_core.parameters import load_parameter_set
from wfm_core.protocols import load_protocol

# Under pytest-xdist each worker is a DDS world of its own: the run's domain plus ten
# times (its number + 1), in this process and every process it starts (scripts/env.sh
# takes it from WFM_ROS_DOMAIN_ID), so that a test that finds a node by name in the ROS
# graph never finds another worker's.
_WORKER = os.environ.get("PYTEST_XDIST_WORKER", "")
if _WORKER.startswith("gw") and _WORKER[2:].isdigit() and os.environ.get("ROS_DOMAIN_ID", "").isdigit():
    _domain = str(int(os.environ["ROS_DOMAIN_ID"]) + 10 * (int(_WORKER[2:]) + 1))
    os.environ["ROS_DOMAIN_ID"] = os.environ["WFM_ROS_DOMAIN_ID"] = _domain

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
