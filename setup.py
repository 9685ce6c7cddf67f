"""ament_python shim: metadata, packages and console scripts come from pyproject.toml;
this adds what an ament install needs (the package marker for the ament index,
package.xml, config/ and data/ under share/wfm_ros)."""

from pathlib import Path

from setuptools import setup

PACKAGE = "wfm_ros"
HERE = Path(__file__).parent


def shared_files(*folders: str):
    """(install dir, [files]) for every file under `folders`, keeping the folder layout."""
    groups = {}
    for path in sorted(p for folder in folders for p in (HERE / folder).rglob("*")):
        if path.is_file():
            rel = path.relative_to(HERE)
            groups.setdefault(f"share/{PACKAGE}/{rel.parent}", []).append(str(rel))
    return sorted(groups.items())


setup(
    data_files=[
        ("share/ament_index/resource_index/packages", [f"resource/{PACKAGE}"]),
        (f"share/{PACKAGE}", ["package.xml"]),
        *shared_files("config", "data"),
    ],
)
