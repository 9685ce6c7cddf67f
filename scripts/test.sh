#!/usr/bin/env bash
# Set up (if needed) and run the whole test suite. README's test command.
# ROS tests run inside a network namespace with only loopback when the machine allows it.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
WFM_ROS_DOMAIN_ID=${WFM_ROS_DOMAIN_ID:-62}
source scripts/env.sh
if [ $# -gt 0 ]; then
  wfm_isolated .venv/bin/python -m pytest "$@"
  exit
fi
# The whole suite: the library's and the repository's tests on two workers
# (pytest-xdist), then the ROS tests, apart from them: their timing checks want the
# cores to themselves. Fails if either part fails.
status=0
wfm_isolated .venv/bin/python -m pytest -m "not ros" -n 2 || status=$?
# The ROS tests wait on discovery and on nodes far more than they compute: two workers,
# each in a DDS domain of its own (tests/conftest.py), each file on one of them (a
# module's fixtures, such as test_fuzz's recorder, and test_network_hygiene's LAN
# domain are shared by its tests). What depends on the CPU it gets (`realtime`: a
# wall-clock control loop, whose elbow wobbled 0.62 deg beside the others; a node's share
# of a 10 kHz burst) runs last, alone; so does the main job (`alone`), whose set-up
# points the shared .venv's ament index at its clone.
wfm_isolated .venv/bin/python -m pytest -m "ros and not realtime and not alone" -n 2 --dist loadfile || status=$?
wfm_isolated .venv/bin/python -m pytest -m "ros and (realtime or alone)" || status=$?
exit $status
