"""wfm_ros as an ament_python package: installed the way colcon installs it, found
through the ament index the way `ros2 run wfm_ros muscle_node` finds it, and run."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET
from contextlib import contextmanager
from pathlib import Path

import pytest

import wfm_core
from tests.helpers import ROOT
from tests.helpers.ros import ros_context, spinning, wait_for_subscribers, wait_until

rclpy = pytest.importorskip("rclpy")
from lifecycle_msgs.msg import Transition  # noqa: E402
from lifecycle_msgs.srv import ChangeState  # noqa: E402
from rclpy.node import Node  # noqa: E402
from std_msgs.msg import Float64  # noqa: E402

PACKAGE = "wfm_ros"
EXECUTABLES = ("muscle_node", "managed_muscle_node", "wfm")


@pytest.fixture(scope="module")
def install_prefix(tmp_path_factory):
    """`colcon build` of an ament_python package runs setup.py egg_info/build/install
    into the workspace's install/<pkg> prefix; do the same into a temporary prefix."""
    prefix = tmp_path_factory.mktemp("install")
    build = tmp_path_factory.mktemp("build")
    subprocess.run(
        [sys.executable, "setup.py", "-q", "egg_info", "--egg-base", str(build), "build", "--build-base",
         str(build / "build"), "install", "--prefix", str(prefix), "--single-version-externally-managed",
         "--record", str(build / "record.txt")],
        cwd=ROOT, check=True, capture_output=True, text=True,
    )
    return prefix


def _site_packages(prefix: Path) -> Path:
    return prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"


def _env(prefix: Path) -> dict[str, str]:
    env = dict(os.environ)
    env["AMENT_PREFIX_PATH"] = f"{prefix}{os.pathsep}{env.get('AMENT_PREFIX_PATH', '')}"
    env["PYTHONPATH"] = f"{_site_packages(prefix)}{os.pathsep}{env.get('PYTHONPATH', '')}"
    return env


def resolve_like_ros2_run(package: str, executable: str, env: dict[str, str]) -> Path:
    """ros2run's lookup: the package's prefix from the ament index, then an executable
    file of that name in <prefix>/lib/<package>/."""
    code = (
        "import sys\n"
        "from ament_index_python.packages import get_package_prefix\n"
        f"print(get_package_prefix({package!r}))\n"
    )
    prefix = Path(subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True,
                                 text=True).stdout.strip())
    candidates = [p for p in (prefix / "lib" / package).iterdir()
                  if p.name == executable and p.is_file() and os.access(p, os.X_OK)]
    assert len(candidates) == 1, f"{executable} not found (or ambiguous) in {prefix}/lib/{package}"
    return candidates[0]


def test_package_xml_is_format_3_and_agrees_with_pyproject():
    tree = ET.parse(ROOT / "package.xml").getroot()
    assert tree.tag == "package" and tree.get("format") == "3"
    assert tree.findtext("name") == PACKAGE
    assert tree.find("export/build_type").text == "ament_python"
    pyproject = tomllib.loads((ROOT / "pyproject.toml").read_text())
    # One version: wfm_core.__version__, which pyproject.toml reads and package.xml repeats.
    assert pyproject["project"]["dynamic"] == ["version"]
    assert pyproject["tool"]["setuptools"]["dynamic"]["version"] == {"attr": "wfm_core.__version__"}
    assert tree.findtext("version") == wfm_core.__version__
    assert set(EXECUTABLES) <= set(pyproject["project"]["scripts"])
    assert (ROOT / "resource" / PACKAGE).is_file()


def test_install_layout(install_prefix):
    marker = install_prefix / "share" / "ament_index" / "resource_index" / "packages" / PACKAGE
    assert marker.is_file()
    assert (install_prefix / "share" / PACKAGE / "package.xml").is_file()
    shared = install_prefix / "share" / PACKAGE / "config"
    for path in (ROOT / "config").rglob("*.yaml"):
        assert (shared / path.relative_to(ROOT / "config")).is_file(), path
    for exe in EXECUTABLES:
        assert os.access(install_prefix / "lib" / PACKAGE / exe, os.X_OK)


@contextmanager
def installed_node(install_prefix, executable: str, node_name: str):
    """Run `executable` found as `ros2 run` finds it, under `node_name`; yields a
    context and a test node spinning in it. On leaving, the process gets SIGTERM and
    must exit 0; the output it printed is put in the yielded dict's "out"."""
    env = _env(install_prefix)
    exe = resolve_like_ros2_run(PACKAGE, executable, env)
    assert exe.parent == install_prefix / "lib" / PACKAGE
    proc = subprocess.Popen([str(exe), "--ros-args", "-r", f"__node:={node_name}"], env=env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    result: dict = {}
    try:
        with ros_context() as ctx:
            node = Node(f"ament_test_peer_of_{node_name}", context=ctx)
            result["node"] = node
            yield result
        proc.send_signal(signal.SIGTERM)
        result["out"], _ = proc.communicate(timeout=15)
        assert proc.returncode == 0, result["out"]
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


def test_ros2_run_muscle_node_serves_forces_and_stops_on_sigterm(install_prefix):
    # The installed node reads its default parameter set from share/wfm_ros/config.
    with installed_node(install_prefix, "muscle_node", "muscle_under_test") as run:
        node = run["node"]
        forces: list[float] = []
        node.create_subscription(Float64, "force", lambda m: forces.append(m.data), 100)
        activation = node.create_publisher(Float64, "activation", 10)
        with spinning(node.context, node):
            wait_for_subscribers(activation, timeout=30.0)
            wait_until(lambda: len(forces) > 10, 30.0, "forces from the installed node")
            passive = forces[-1]
            activation.publish(Float64(data=1.0))
            wait_until(lambda: forces[-1] > passive + 10.0, 10.0, "active force")
    assert str(install_prefix / "share" / PACKAGE / "config") in run["out"], run["out"]


def test_ros2_run_managed_muscle_node_steps_once_a_manager_activates_it(install_prefix):
    with installed_node(install_prefix, "managed_muscle_node", "managed_under_test") as run:
        node = run["node"]
        forces: list[float] = []
        node.create_subscription(Float64, "force", lambda m: forces.append(m.data), 100)
        change = node.create_client(ChangeState, "/managed_under_test/change_state")
        with spinning(node.context, node):
            assert change.wait_for_service(timeout_sec=30.0)
            for transition in (Transition.TRANSITION_CONFIGURE, Transition.TRANSITION_ACTIVATE):
                answer = change.call(ChangeState.Request(transition=Transition(id=transition)), timeout_sec=30.0)
                assert answer is not None and answer.success, transition
            wait_until(lambda: len(forces) > 10, 30.0, "forces from the activated node")


@pytest.mark.skipif(Path(sys.prefix).resolve() != (ROOT / ".venv").resolve(),
                    reason="the project's .venv (scripts/setup.sh registers wfm_ros in it)")
def test_the_project_venv_is_an_ament_prefix_that_ros2_run_resolves():
    """scripts/setup.sh registered wfm_ros in .venv: with AMENT_PREFIX_PATH=.venv every
    console script resolves as `ros2 run` resolves it, to the venv's own script, and the
    share directory holds package.xml and config/."""
    from wfm_ros.runtime.ament_index import console_scripts

    venv = Path(sys.prefix)
    env = {**os.environ, "AMENT_PREFIX_PATH": str(venv)}
    for name in console_scripts():
        assert resolve_like_ros2_run(PACKAGE, name, env).resolve() == (venv / "bin" / name).resolve()
    share = venv / "share" / PACKAGE
    assert (share / "package.xml").is_file() and (share / "config" / "nodes" / "muscle_node.yaml").is_file()


def test_registering_twice_changes_nothing_and_refuses_to_clobber(tmp_path):
    from wfm_ros.runtime.ament_index import console_scripts, register

    (tmp_path / "bin").mkdir()
    for name in console_scripts():
        (tmp_path / "bin" / name).write_text("#!/bin/sh\n")
    first = register(tmp_path)
    links = {p: p.resolve() for p in first if p.is_symlink()}
    assert register(tmp_path) == first and {p: p.resolve() for p in links} == links
    (tmp_path / "lib" / PACKAGE / "wfm").unlink()
    (tmp_path / "lib" / PACKAGE / "wfm").mkdir()
    with pytest.raises(FileExistsError, match="not a link"):
        register(tmp_path)


def test_config_is_found_without_ament_prefix_path():
    """A console script run without scripts/env.sh: the checkout's config/, no error."""
    env = {k: v for k, v in os.environ.items() if k != "AMENT_PREFIX_PATH"}
    out = subprocess.run([sys.executable, "-c", "from wfm_ros.runtime.paths import config_dir; print(config_dir())"],
                         env=env, capture_output=True, text=True, check=True)
    assert Path(out.stdout.strip()) == ROOT / "config"


# A Python distribution's rosdep key: the Debian name where rosdep has one, else the
# project's -pip key (config/rosdep/wfm.yaml).
ROSDEP_KEYS = {"numpy": "python3-numpy", "scipy": "python3-scipy", "pyyaml": "python3-yaml",
               "matplotlib": "python3-matplotlib", "tqdm": "python3-tqdm", "numba": "python3-numba-pip",
               "mcap": "python3-mcap-pip", "mcap-ros2-support": "python3-mcap-ros2-support-pip",
               "rosbags": "python3-rosbags-pip", "distributed": "python3-distributed-pip",
               "threadpoolctl": "python3-threadpoolctl-pip", "mujoco": "python3-mujoco-pip",
               "myo-sim": "python3-myo-sim-pip", "defusedxml": "python3-defusedxml-pip",
               "gymnasium": "python3-gymnasium-pip"}


def test_package_xml_lists_every_run_dependency():
    """Each distribution pyproject.toml needs at run time (core, bags, bodies) and each ROS
    package the code imports is an exec_depend; each -pip key is defined for rosdep."""
    import re

    import yaml

    tree = ET.parse(ROOT / "package.xml").getroot()
    exec_depends = {e.text for e in tree.findall("exec_depend")}
    project = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]
    extras = project["optional-dependencies"]
    needed = [*project["dependencies"], *extras["bags"], *extras["bodies"]]
    names = {re.split(r"[<>=!~ ]", spec, maxsplit=1)[0].lower() for spec in needed}
    assert {ROSDEP_KEYS[name] for name in names} <= exec_depends
    imported = set()
    for path in [*(ROOT / "wfm_ros").glob("*.py"), *(ROOT / "wfm_core").rglob("*.py")]:
        imported |= set(re.findall(r"^from (\w+(?:_msgs|_srvs|_interfaces))\b", path.read_text(), re.M))
    assert imported and imported <= exec_depends
    pip_keys = {key for key in exec_depends if key.endswith("-pip")}
    assert pip_keys == set(yaml.safe_load((ROOT / "config" / "rosdep" / "wfm.yaml").read_text()))
