"""A node whose parent died ends itself within its grace time even when its graceful
stop stalls and its stdout is a pipe no one reads any more (the dead parent held it):
the watch's last words must not be what keeps it alive."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import pytest

pytest.importorskip("rclpy")

from tests.helpers import ROOT  # noqa: E402

CHILD = textwrap.dedent("""
    import signal, sys, time
    signal.signal(signal.SIGTERM, signal.SIG_IGN)  # a graceful stop that never ends
    import wfm_ros.runtime.node_process as node_process
    node_process.ORPHAN_GRACE_S = 1.0
    node_process.die_with_parent()
    print("ready", flush=True)
    while True:
        time.sleep(0.1)
""")
PARENT = textwrap.dedent("""
    import os, subprocess, sys, time
    child = subprocess.Popen([sys.executable, "-c", sys.argv[1]], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                             env={**os.environ, "WFM_PARENT_PID": str(os.getpid())})
    print(child.pid, flush=True)
    print(child.stdout.readline().strip().decode(), flush=True)
    time.sleep(120)
""")


def _alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/stat") as fh:
            return fh.read().split(") ")[1][0] != "Z"  # a zombie has ended
    except FileNotFoundError:
        return False


def test_an_orphan_whose_stop_stalls_exits_though_its_output_pipe_is_broken():
    parent = subprocess.Popen([sys.executable, "-c", PARENT, CHILD], cwd=ROOT, stdout=subprocess.PIPE, text=True,
                              env={**os.environ, "PYTHONPATH": str(ROOT)})
    try:
        child = int(parent.stdout.readline())
        assert parent.stdout.readline().strip() == "ready"
        parent.send_signal(signal.SIGKILL)  # no handler runs; the child's stdout pipe loses its reader
        parent.wait(timeout=10)
        deadline = time.monotonic() + 10.0
        while _alive(child) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not _alive(child), "the orphan outlived its grace time"
    finally:
        if parent.poll() is None:
            parent.kill()
        try:
            os.kill(child, signal.SIGKILL)
        except (ProcessLookupError, UnboundLocalError):
            pass
