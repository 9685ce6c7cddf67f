"""One way to run a node as a process: check the network rule, init, spin, and stop
cleanly on SIGINT or SIGTERM.

rclpy's signal handler shuts the context down from under the executor; depending on
where the executor is at that moment, spin ends with ExternalShutdownException,
KeyboardInterrupt, or an RCLError about an invalid context. All three mean "asked to
stop", so the process exits 0. Errors in the node's configuration exit 2 with one line.
"""

from __future__ import annotations

import contextlib
import gc
import importlib.abc
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from types import FrameType
from typing import TypeVar

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.signals import SignalHandlerOptions

from wfm_ros.runtime.network import NetworkRuleError, check_receiving, confine, refusal
from wfm_ros.runtime.rclpy_private import RCLError, UnknownROSArgsError, version_note
from wfm_ros.runtime.services import guard_services
from wfm_ros.runtime.settings import warn_misnamed_node_keys

CONFIG_ERRORS: tuple[type[BaseException], ...] = (
    ValueError, rclpy.exceptions.ParameterException, rclpy.exceptions.InvalidParameterValueException,
    OSError,
)
# The node class a process runs (run_node): its own type reaches `on_stop`.
NodeT = TypeVar("NodeT", bound=Node)


MAX_PARAMS_FILE_BYTES = 4 * 1024 * 1024  # a node's params file is a few kB
# Set by a process that starts nodes (wfm_ros.replay) to its pid: the node then dies with it.
PARENT_PID = "WFM_PARENT_PID"
PR_SET_PDEATHSIG = 1


def orphaned() -> bool:
    """Whether the process that started this one with PARENT_PID has died."""
    parent = os.environ.get(PARENT_PID, "")
    return parent.isdigit() and os.getppid() != int(parent)


def die_with_parent() -> None:
    """With PARENT_PID set: ask the kernel for SIGTERM when the parent dies (however it
    dies: a SIGKILL of a replay leaves no orphan node), and exit now if it has already
    (it died before the request was made)."""
    parent = os.environ.get(PARENT_PID, "")
    if not parent.isdigit():
        return
    import ctypes

    try:
        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
    except (OSError, AttributeError):
        return  # not Linux: the parent's own signal handling still stops its nodes
    if orphaned():
        sys.exit(0)
    threading.Thread(target=_exit_when_orphaned_too_long, name="orphan_watch", daemon=True).start()


# How long an orphan may take to stop on its SIGTERM before it is ended outright [s]: a
# node whose graceful stop stalls (a replay's SIGKILL once left one alive after 20 s)
# must not outlive its parent.
ORPHAN_GRACE_S = 8.0


def _exit_when_orphaned_too_long() -> None:
    since = None
    while True:
        time.sleep(0.5)
        if not orphaned():
            continue
        since = time.monotonic() if since is None else since
        if time.monotonic() - since > ORPHAN_GRACE_S:
            try:
                print(f"its parent gone for {ORPHAN_GRACE_S:g} s and the graceful stop not done: exiting",
                      file=sys.stderr, flush=True)
            except Exception:  # noqa: BLE001 - stderr is often a pipe the dead parent read (BrokenPipeError)
                pass
            os._exit(1)


def params_file_problems(argv: list[str]) -> list[str]:
    """Each `--params-file` that names no readable regular file of a sane size (rcl would
    raise with a traceback, block on a FIFO, or parse a device without end)."""
    from wfm_core.safe_io import InputFileError, check_regular

    problems = []
    for flag, value in zip(argv, argv[1:]):
        if flag == "--params-file":
            try:
                path = check_regular(value, f"--params-file {value}")
            except InputFileError as exc:
                problems.append(str(exc))
                continue
            if not os.access(path, os.R_OK):
                problems.append(f"--params-file {value}: not readable")
            elif path.stat().st_size > MAX_PARAMS_FILE_BYTES:
                problems.append(f"--params-file {value}: larger than {MAX_PARAMS_FILE_BYTES // 2**20} MiB; not a "
                                "parameters file")
            else:
                problem = _yaml_syntax_problem(path)
                if problem:  # rcl's parser would log its own two lines (C file and line) first
                    problems.append(f"--params-file {value}: not YAML: {problem}")
    return problems


def _yaml_syntax_problem(path: Path) -> str | None:
    """Why the file is not YAML (None when it parses); aliases are let through, as rcl
    takes them."""
    import yaml

    from wfm_core.safe_io import yaml_problem

    try:
        for _ in yaml.parse(path.read_text(encoding="utf-8", errors="replace")):
            pass
    except yaml.YAMLError as exc:
        return yaml_problem(exc)
    return None


def unknown_arguments(argv: list[str]) -> list[str]:
    """Arguments before `--ros-args` other than -h/--help: a node takes none (a ROS
    parameter given without `--ros-args -p` would be dropped silently)."""
    own = argv[:argv.index("--ros-args")] if "--ros-args" in argv else argv
    return [a for a in own if a not in ("-h", "--help")]


def process_age_s() -> float:
    """Seconds since this process was started (exec), from /proc (NaN elsewhere)."""
    try:
        start_ticks = int(Path("/proc/self/stat").read_text().rsplit(")", 1)[1].split()[19])
        uptime = float(Path("/proc/uptime").read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return float("nan")
    return uptime - start_ticks / os.sysconf("SC_CLK_TCK")


def wants_help(argv: list[str]) -> bool:
    """`-h` or `--help` before any `--ros-args` (after it, they are rcl's)."""
    own = argv[:argv.index("--ros-args")] if "--ros-args" in argv else argv
    return any(a in ("-h", "--help") for a in own)


class _NoBlasProbe(importlib.abc.MetaPathFinder):
    """Refuses scipy.linalg to numba's BLAS probe alone. On the first load of compiled
    code numba imports numba.np.arraymath, which asks scipy.linalg.cython_blas whether
    np.dot and the like may call BLAS: importing scipy.linalg is a large part of a
    node's start-up, for BLAS the physics never calls (it has no linear algebra). Any
    other import of scipy.linalg goes through."""

    def find_spec(self, name, path=None, target=None):
        if name == "scipy.linalg" or name.startswith("scipy.linalg."):
            frame: FrameType | None = sys._getframe(1)
            while frame is not None:
                code = frame.f_code
                if code.co_name == "ensure_blas" and code.co_filename.endswith(os.path.join("numba", "np",
                                                                                            "linalg.py")):
                    raise ImportError("scipy.linalg is not probed for BLAS while a node starts")
                frame = frame.f_back
        return None


@contextlib.contextmanager
def _without_blas_probe() -> Iterator[None]:
    finder = _NoBlasProbe()
    sys.meta_path.insert(0, finder)
    try:
        yield
    finally:
        sys.meta_path.remove(finder)


def _check_network_effect() -> None:
    """Bring DDS up (rmw makes the context's participant with its first node: a hidden
    one, '_'-prefixed, destroyed at once) and check which sockets it receives on
    (wfm_ros.runtime.network.check_receiving), before the node is built or says anything."""
    probe = rclpy.create_node("_wfm_network_check")
    try:
        check_receiving()
    finally:
        probe.destroy_node()


def _refusal_before_dds(name: str, argv: list[str]) -> tuple[str | None, str | None]:
    """(Why the node must not start, in one line, or None; what confine() said it set.)
    The network rule first (wfm_ros.runtime.network.confine), then a parameter file that
    cannot be read, then an argument that is not rcl's."""
    problems, confined = confine()
    if problems:
        return refusal(name, problems), confined
    missing = params_file_problems(argv)
    if missing:
        return f"{name}: {'; '.join(missing)}", confined
    unknown = unknown_arguments(argv)
    if unknown:
        return (f"{name}: unknown argument {unknown[0][:40]!r}: parameters go after --ros-args (`--ros-args -p "
                "NAME:=VALUE`; see --help)"), confined
    return None, confined


def _init_rclpy(name: str, args: list[str] | None, stop: threading.Event | None) -> str | None:
    """rclpy.init with rclpy's signal handlers, or, given `stop`, with ours, which set
    it; a --ros-args rcl cannot parse gives one line (returned), not a traceback."""
    try:
        if stop is None:
            rclpy.init(args=args)
        else:
            rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
            for signum in (signal.SIGINT, signal.SIGTERM):
                signal.signal(signum, lambda signum, frame: stop.set())
    except RCLError as exc:
        return f"{name}: {str(exc).splitlines()[0]}"
    except UnknownROSArgsError as exc:
        return f"{name}: unknown ROS arguments {exc} (see --help)"
    return None


def _say_started(node, imported: float, initialised: float, confined: str | None) -> None:
    """The start-up's line (how long imports, DDS and the node took), then what the
    network rule set and a note on an untested ROS version, each after the node is up,
    as every line of start-up (MuscleNode)."""
    made = process_age_s()
    node.get_logger().info(f"started {made:.2f} s after exec: imports {imported:.2f} s, DDS "
                           f"{initialised - imported:.2f} s, the node {made - initialised:.2f} s")
    if confined:
        node.get_logger().info(confined)
    if (untested := version_note()) is not None:
        node.get_logger().warning(untested)


def run_node(name: str, make_node: Callable[[], NodeT], args: list[str] | None = None,
             on_stop: Callable[[NodeT], object] | None = None, usage: str | None = None) -> int:
    """Run the node `make_node()` builds until shutdown; `on_stop` runs after the
    executor has stopped and before the node is destroyed (e.g. to close files).
    With `on_stop`, SIGINT and SIGTERM are the process's own (not rclpy's, which would
    shut the context down at once): they end the spin, and `on_stop` can still take
    what DDS holds for the node's subscriptions.
    Applies the network rule before DDS starts (wfm_ros.runtime.network.confine: the shipped
    loopback-only profile when none is set) and exits 2 without starting DDS when a
    profile given would not confine it. `-h`/`--help` prints `usage` and starts nothing."""
    argv = sys.argv[1:] if args is None else list(args)
    imported = process_age_s()  # the interpreter's start and the node module's imports
    die_with_parent()
    if wants_help(argv):
        print(f"usage: {name} [--ros-args [-p NAME:=VALUE]... [--params-file FILE] [-r FROM:=TO]...]\n")
        print((usage or "").strip())
        print("\nParameters, with their units and ranges: docs/ros.md (or `ros2 param describe` on a running node).")
        return 0
    refused, confined = _refusal_before_dds(name, argv)
    if refused is not None:
        print(refused, file=sys.stderr)
        return 2
    stop = threading.Event()  # set by our own signal handlers (with on_stop)
    refused = _init_rclpy(name, args, stop if on_stop is not None else None)
    if refused is not None:
        print(refused, file=sys.stderr)
        return 2
    initialised = process_age_s()
    executor = SingleThreadedExecutor()
    node = None
    code = 0
    try:
        _check_network_effect()
        with _without_blas_probe():
            node = make_node()
        _say_started(node, imported, initialised, confined)
        guard_services(node)  # every service answers any request (wfm_ros.runtime.services)
        warn_misnamed_node_keys(node, argv)
        executor.add_node(node)
        # Everything built so far (rclpy, numpy, numba, the model) lives as long as the
        # process: move it out of the collector's sight. A full collection over it takes
        # longer than a tick, a missed deadline whenever one falls during stepping; after
        # freezing, collections only walk what the loop itself allocates.
        gc.collect()
        gc.freeze()
        if on_stop is None:
            executor.spin()
        else:
            while not stop.is_set():  # a signal lands between two waits, never inside a callback
                executor.spin_once(timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except CONFIG_ERRORS + (NetworkRuleError,) as exc:
        print(f"{name}: {exc}", file=sys.stderr)
        code = 2
    except Exception:
        if rclpy.ok():
            raise
        # The context was shut down by a signal while the executor was between waits.
    finally:
        executor.shutdown()
        if node is not None:
            if on_stop is not None:
                on_stop(node)
            if code == 0:
                code = int(getattr(node, "exit_code", 0))  # a node may report its own failure
            node.destroy_node()
        rclpy.try_shutdown()
    return code
