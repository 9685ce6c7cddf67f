# Sourced by every script that may start ROS (bash, dash and other POSIX shells): DDS
# discovery stays on this machine, in a domain of the scripts' own (61 unless
# WFM_ROS_DOMAIN_ID says otherwise: the tests and benches run beside any ROS a user has
# on domain 0), DDS receives on loopback and shared memory only (the Fast DDS profile
# config/dds/loopback_only.xml, or WFM_DDS_PROFILE), and ament finds the packages
# installed in .venv. A node started without this applies the same profile and
# localhost discovery itself, on the user's ROS_DOMAIN_ID (wfm_ros.runtime.network).
if [ -n "${BASH_SOURCE:-}" ]; then
  WFM_ROOT=$(cd "$(dirname "$BASH_SOURCE")/.." && pwd)
elif [ -n "${ZSH_VERSION:-}" ]; then
  # shellcheck disable=SC2296  # zsh's own expansion of the sourced file's path
  WFM_ROOT=$(cd "$(dirname "${(%):-%x}")/.." && pwd)
elif [ -f scripts/env.sh ]; then
  WFM_ROOT=$(pwd)  # a POSIX shell does not tell a sourced file its path: source it from the checkout
else
  echo "scripts/env.sh: source it from the repository's root folder (. scripts/env.sh)" >&2
  return 1 2>/dev/null || exit 1
fi
export WFM_ROOT
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID="${WFM_ROS_DOMAIN_ID:-61}"
export FASTRTPS_DEFAULT_PROFILES_FILE="${WFM_DDS_PROFILE:-$WFM_ROOT/config/dds/loopback_only.xml}"
export AMENT_PREFIX_PATH="$WFM_ROOT/.venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
export MPLBACKEND=Agg

# wfm_isolated CMD...: run CMD in a network namespace of its own with only loopback up,
# when this shell may (root, unshare, ip); otherwise run it as is (discovery is still
# LOCALHOST-only by the settings above). WFM_NETNS tells the tests which one they got.
wfm_isolated() {
  if [ "$(id -u)" -eq 0 ] && command -v unshare >/dev/null 2>&1 && command -v ip >/dev/null 2>&1 \
      && unshare -n true 2>/dev/null; then
    WFM_NETNS=loopback-only unshare -n sh -c 'ip link set lo up && exec "$@"' wfm_isolated "$@"
  else
    WFM_NETNS=host "$@"
  fi
}
