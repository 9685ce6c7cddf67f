#!/usr/bin/env bash
# Set up (if needed) and run the whole test suite. README's test command.
# ROS tests run inside a network namespace with only loopback when the machine allows it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
WFM_ROS_DOMAIN_ID=${WFM_ROS_DOMAIN_ID:-62}
source scripts/env.sh
wfm_isolated .venv/bin/python -m pytest "$@"
