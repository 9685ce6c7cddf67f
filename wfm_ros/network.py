"""The network rule every node process checks before it starts DDS.

By default a node starts only when DDS stays on this machine: discovery limited to
localhost (ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST), a domain id of the user's choosing
(ROS_DOMAIN_ID), and a Fast DDS profile (FASTRTPS_DEFAULT_PROFILES_FILE) that receives
on loopback and shared memory only, config/dds/loopback_only.xml. `source
scripts/env.sh` sets all three. To serve a robot's network on purpose, set
WFM_OPEN_NETWORK=1 with the settings that network needs (docs/ros.md, "Network").
"""

from __future__ import annotations

import os
from collections.abc import Mapping
from pathlib import Path

OPEN_NETWORK = "WFM_OPEN_NETWORK"


def network_problems(env: Mapping[str, str] = os.environ) -> list[str]:
    """What keeps this environment from the network rule; empty when it holds (or the
    user opened the network on purpose)."""
    if env.get(OPEN_NETWORK) == "1":
        return []
    problems = []
    if env.get("ROS_AUTOMATIC_DISCOVERY_RANGE") != "LOCALHOST":
        problems.append("ROS_AUTOMATIC_DISCOVERY_RANGE is not LOCALHOST")
    if not env.get("ROS_DOMAIN_ID", "").isdigit():
        problems.append("ROS_DOMAIN_ID is not set")
    profile = env.get("FASTRTPS_DEFAULT_PROFILES_FILE")
    if not profile:
        problems.append("FASTRTPS_DEFAULT_PROFILES_FILE names no DDS profile")
    elif not Path(profile).is_file():
        problems.append(f"FASTRTPS_DEFAULT_PROFILES_FILE: {profile}: no such file")
    return problems


def refusal(name: str, problems: list[str]) -> str:
    return (f"{name}: refusing to start DDS: {'; '.join(problems)}. Run `source scripts/env.sh` first "
            f"(or set {OPEN_NETWORK}=1 to open the node to a network on purpose: docs/ros.md)")
