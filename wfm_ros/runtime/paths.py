"""Where the configuration lives: `share/wfm_ros/config` of the package the ament index
finds, else the one beside the packages (wfm_core.resources: a checkout or an editable
install)."""

from __future__ import annotations

from pathlib import Path

from wfm_core.resources import CONFIG_DIR

PACKAGE = "wfm_ros"
REPO_CONFIG = CONFIG_DIR


def config_dir() -> Path:
    try:
        from ament_index_python.packages import PackageNotFoundError, get_package_share_directory
    except ImportError:  # pragma: no cover - ament_index_python ships with rclpy
        return REPO_CONFIG
    try:
        shared = Path(get_package_share_directory(PACKAGE)) / "config"
    except (PackageNotFoundError, KeyError, ValueError, OSError):
        # OSError: ament's "AMENT_PREFIX_PATH is not set" (a console script run without
        # scripts/env.sh); the checkout's config/ serves then.
        return REPO_CONFIG
    return shared if shared.is_dir() else REPO_CONFIG


def resolve_config(path: str) -> Path:
    """`path` as given if it exists, else relative to the config directory."""
    p = Path(path).expanduser()
    if p.is_absolute() or p.exists():
        return p
    return config_dir() / path
