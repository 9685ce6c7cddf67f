"""Node processes started by a Python runner (wfm_ros.replay, wfm_ros.body_loop):
launch-free, each node dying with its runner (PR_SET_PDEATHSIG through WFM_PARENT_PID),
its output followed, and stopped by SIGTERM."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import tempfile
import threading
from collections import deque

from wfm_ros.runtime.node_process import PARENT_PID


def params_file_for(params: dict[str, dict]) -> str:
    """A temporary --params-file for several nodes (keys: node names); the caller removes it."""
    fh = tempfile.NamedTemporaryFile("w", suffix=".yaml", prefix="wfm_nodes_", delete=False)
    for node, values in params.items():
        fh.write(f"{node}:\n  ros__parameters:\n")
        for k, v in values.items():
            fh.write(f"    {k}: {json.dumps(v)}\n")
    fh.close()
    return fh.name


class NodeOutput:
    """A node process's output: every line to the caller's log, the last ones kept so
    that the caller can say why the node failed."""

    def __init__(self, name: str, proc: subprocess.Popen, log, on_line=None):
        self.name, self.proc = name, proc
        self.lines: deque[str] = deque(maxlen=50)
        self._thread = threading.Thread(target=self._follow, args=(log, on_line), daemon=True)
        self._thread.start()

    def _follow(self, log, on_line) -> None:
        assert self.proc.stdout is not None  # started with stdout=PIPE (start_node)
        for line in self.proc.stdout:
            self.lines.append(line.rstrip("\n"))
            if log is not None:
                log.write(f"[{self.name}] {line}")
                log.flush()
            if on_line is not None:
                on_line(line)

    def join(self) -> None:
        self._thread.join(timeout=10.0)

    def last_error(self) -> str:
        """The node's last line that reads as an error, else its last line."""
        lines = list(self.lines)
        errors = [line for line in lines if re.search(r"error|refus|Traceback|\[ERROR\]|exited", line, re.I)
                  and not line.startswith("  ")]
        return (errors or lines or ["(no output)"])[-1][:500]


def start_node(module: str, name: str, params_file: str, log, on_line=None) -> NodeOutput:
    # WFM_PARENT_PID: the node dies with this process (wfm_ros.runtime.node_process.die_with_parent).
    env = {**os.environ, PARENT_PID: str(os.getpid())}
    proc = subprocess.Popen([sys.executable, "-m", module, "--ros-args", "--params-file", params_file],
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env)
    return NodeOutput(name, proc, log, on_line)


def stop_process(proc: subprocess.Popen, timeout: float = 20.0) -> int:
    if proc.poll() is None:
        proc.send_signal(signal.SIGTERM)
        try:
            proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
    return proc.returncode
