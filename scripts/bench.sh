#!/usr/bin/env bash
# Run one benchmark script with the project's environment (and, for ROS benchmarks, the
# network rule): bash scripts/bench.sh bench/bench_node.py [args]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
# The engines bench_step.py compares against, into the same venv, once per lock file.
bench_stamp=".venv/.bench-installed-$(sha256sum bench/requirements.lock | cut -c1-16)"
if [ ! -f "$bench_stamp" ]; then
  echo "[bench] installing the comparison engines pinned in bench/requirements.lock"
  .venv/bin/python -m pip install --quiet --disable-pip-version-check -r bench/requirements.lock
  rm -f .venv/.bench-installed-*
  touch "$bench_stamp"
fi
WFM_ROS_DOMAIN_ID=${WFM_ROS_DOMAIN_ID:-64}
source scripts/env.sh
script=$1
shift
module=${script%.py}
wfm_isolated .venv/bin/python -m "${module//\//.}" "$@"
