"""Register wfm_ros in a prefix's ament index as a workspace install registers it, so
that `ros2 run wfm_ros <executable>` finds it there: `get_package_prefix("wfm_ros")`
and then `<prefix>/lib/wfm_ros/<executable>`.

    python -m wfm_ros.runtime.ament_index PREFIX      (scripts/setup.sh runs it for .venv)

In PREFIX it writes share/ament_index/resource_index/packages/wfm_ros (the marker) and
links share/wfm_ros/{package.xml,config,data} to the checkout and lib/wfm_ros/<name>
to PREFIX/bin/<name> for every console script in pyproject.toml: links, not copies, so
the editable install's edits show at once. Running it again changes nothing.
"""

from __future__ import annotations

import sys
import tomllib
from pathlib import Path

from wfm_core.resources import PACKAGE_ROOT

PACKAGE = "wfm_ros"
SHARED = ("package.xml", "config", "data")


def console_scripts(root: Path = PACKAGE_ROOT) -> list[str]:
    return sorted(tomllib.loads((root / "pyproject.toml").read_text())["project"]["scripts"])


def _link(link: Path, target: Path) -> None:
    link.parent.mkdir(parents=True, exist_ok=True)
    if link.is_symlink() and link.resolve() == target.resolve():
        return
    if link.is_symlink() or link.is_file():
        link.unlink()
    elif link.exists():
        raise FileExistsError(f"{link}: exists and is not a link; not replaced")
    link.symlink_to(target)


def register(prefix: Path, root: Path = PACKAGE_ROOT) -> list[Path]:
    """Register the package in `prefix`; returns what it wrote or checked."""
    prefix = Path(prefix).resolve()
    marker = prefix / "share" / "ament_index" / "resource_index" / "packages" / PACKAGE
    marker.parent.mkdir(parents=True, exist_ok=True)
    marker.touch()
    done = [marker]
    for name in SHARED:
        _link(prefix / "share" / PACKAGE / name, root / name)
        done.append(prefix / "share" / PACKAGE / name)
    for name in console_scripts(root):
        script = prefix / "bin" / name
        if not script.is_file():
            raise FileNotFoundError(f"{script}: no such console script (is the package installed in {prefix}?)")
        _link(prefix / "lib" / PACKAGE / name, script)
        done.append(prefix / "lib" / PACKAGE / name)
    return done


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 1:
        print("usage: python -m wfm_ros.runtime.ament_index PREFIX", file=sys.stderr)
        return 2
    try:
        done = register(Path(args[0]))
    except OSError as exc:
        print(f"wfm_ros.runtime.ament_index: {exc}", file=sys.stderr)
        return 2
    print(f"registered {PACKAGE} in {Path(args[0])} ({len(done)} entries)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
