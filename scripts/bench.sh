#!/usr/bin/env bash
# Run one benchmark script with the project's environment (and, for ROS benchmarks, the
# network rule): bash scripts/bench.sh bench/bench_node.py [args]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh >/dev/null
WFM_ROS_DOMAIN_ID=${WFM_ROS_DOMAIN_ID:-64}
source scripts/env.sh
script=$1
shift
module=${script%.py}
wfm_isolated .venv/bin/python -m "${module//\//.}" "$@"
