#!/usr/bin/env bash
# Create .venv and install everything pinned in requirements.lock, then this project
# (editable); then compile the models' kernels into numba's on-disk cache. Idempotent: a
# second run with an unchanged lock file installs nothing and only loads the kernels.
set -euo pipefail
cd "$(dirname "$0")/.."
PYTHON=${PYTHON:-python3}
VENV=.venv
stamp="$VENV/.installed-$(sha256sum requirements.lock pyproject.toml | sha256sum | cut -c1-16)"
if [ ! -f "$stamp" ]; then
  echo "[setup] creating $VENV and installing pinned dependencies (first run takes a minute or two)"
  "$PYTHON" -m venv "$VENV"
  log="$VENV/setup.log"
  # pip's and the build backend's chatter go to the log; it is shown if a step fails.
  if ! { "$VENV/bin/python" -m pip install --disable-pip-version-check --upgrade "pip==26.3" &&
         "$VENV/bin/python" -m pip install --disable-pip-version-check -r requirements.lock &&
         "$VENV/bin/python" -m pip install --disable-pip-version-check --no-deps --no-build-isolation -e .
       } > "$log" 2>&1; then
    tail -n 40 "$log" >&2
    echo "[setup] failed; the whole log is $log" >&2
    exit 1
  fi
  rm -f "$VENV"/.installed-*
  touch "$stamp"
  echo "[setup] done: $("$VENV/bin/python" --version), log in $log"
fi
# wfm_ros in .venv's ament index, as a workspace install would register it: with
# AMENT_PREFIX_PATH=.venv (scripts/env.sh) `ros2 run wfm_ros muscle_node` finds it.
"$VENV/bin/python" -m wfm_ros.runtime.ament_index "$VENV" | sed 's/^/[setup] /'
# Compiled once here (several seconds when the kernel sources are new, well under a
# second once cached), so that no node start or fit waits for the compiler.
"$VENV/bin/wfm" compile | sed 's/^/[setup] /'
