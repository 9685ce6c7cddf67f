# Sourced by every script that may start ROS: DDS discovery stays on this machine, in a
# domain of our own, and ament finds the packages installed in .venv.
# Scripts may set WFM_ROS_DOMAIN_ID beforehand to pick another domain.
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID=${WFM_ROS_DOMAIN_ID:-61}
WFM_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export AMENT_PREFIX_PATH="$WFM_ROOT/.venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
export MPLBACKEND=Agg
