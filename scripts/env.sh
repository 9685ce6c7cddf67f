# Sourced by every script that may start ROS: DDS discovery stays on this machine, in a
# domain of our own, DDS receives on loopback and shared memory only (the Fast DDS
# profile config/dds/loopback_only.xml), and ament finds the packages installed in .venv.
# Scripts may set WFM_ROS_DOMAIN_ID beforehand to pick another domain, and
# WFM_DDS_PROFILE to another Fast DDS profile (docs/ros.md, "Network").
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export ROS_DOMAIN_ID=${WFM_ROS_DOMAIN_ID:-61}
WFM_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export FASTRTPS_DEFAULT_PROFILES_FILE=${WFM_DDS_PROFILE:-$WFM_ROOT/config/dds/loopback_only.xml}
export AMENT_PREFIX_PATH="$WFM_ROOT/.venv${AMENT_PREFIX_PATH:+:$AMENT_PREFIX_PATH}"
export MPLBACKEND=Agg

# wfm_isolated CMD...: run CMD in a network namespace of its own with only loopback up,
# when this shell may (root, unshare, ip); otherwise run it as is (discovery is still
# LOCALHOST-only by the settings above). WFM_NETNS tells the tests which one they got.
wfm_isolated() {
  if [[ $(id -u) -eq 0 ]] && command -v unshare >/dev/null && command -v ip >/dev/null \
      && unshare -n true 2>/dev/null; then
    WFM_NETNS=loopback-only unshare -n bash -c 'ip link set lo up && exec "$@"' wfm_isolated "$@"
  else
    WFM_NETNS=host "$@"
  fi
}
