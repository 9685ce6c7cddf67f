"""Every file an MJCF model makes MuJoCo open, checked before MuJoCo sees any of them.

MuJoCo opens a model's includes, meshes, textures, heightfields and skins itself, with
blocking reads and no size limit: a FIFO among them hangs the process, and a few bytes
of XML can ask it for gigabytes (a 100000 x 100000 heightfield; nested `<replicate>`).
`check_mjcf_files` walks the model's XML as MuJoCo will read it (includes expanded,
the compiler's asset folders applied) and refuses, in one line naming the file and the
element:

- a referenced file that is not a regular file, or larger than MAX_ASSET_BYTES;
- an include that includes itself, or nesting deeper than MAX_INCLUDE_DEPTH;
- XML with a DTD (entities are not MJCF, and expand without bound);
- a heightfield of more than MAX_HFIELD_SAMPLES samples, and replication or composite
  counts whose product passes MAX_REPLICATED elements.

A referenced file that does not exist at any place MuJoCo may look for it is left to
MuJoCo, whose own message then says so.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

from wfm_core.bodies.architecture import BodyModelError
from wfm_core.safe_io import InputFileError, check_regular, read_bytes, shown

MAX_XML_BYTES = 64 * 1024 * 1024  # an MJCF file with its includes is a few MB at most
MAX_ASSET_BYTES = 512 * 1024 * 1024  # MyoSuite's largest mesh is a few MB
MAX_INCLUDE_DEPTH = 16
# 16 M heightfield samples (a 4096 x 4096 terrain, 64 MB as MuJoCo's floats).
MAX_HFIELD_SAMPLES = 16 * 1024 * 1024
# Elements that replication and composites may make, as the product of nested counts;
# MyoSuite's largest body has about 200 bodies.
MAX_REPLICATED = 100_000
# Attributes that name files, per element (textures have six for a cube's faces).
FILE_ATTRIBUTES = ("file", "fileback", "filefront", "fileup", "filedown", "fileleft", "fileright")
# The compiler's folder for each kind of asset ("assetdir" sets them all).
ASSET_FOLDERS = {"mesh": "meshdir", "skin": "meshdir", "hfield": "assetdir", "texture": "texturedir"}
COUNTED = {"replicate": "count", "composite": "count", "flexcomp": "count"}


def _parse(path: Path, what: str) -> ET.Element | None:
    try:
        data = read_bytes(path, MAX_XML_BYTES)
    except InputFileError as exc:
        raise BodyModelError(f"{what}: {exc}") from None
    if b"<!DOCTYPE" in data or b"<!ENTITY" in data:
        raise BodyModelError(f"{what}: declares a DTD or entities, which MJCF does not use")
    try:
        return ET.fromstring(data)
    except ET.ParseError:
        return None  # MuJoCo refuses it too, before it opens anything it names: its message says why


def _folders(roots: list[ET.Element]) -> dict[str, str]:
    """The compiler's asset folders (meshdir, texturedir, assetdir), last one wins."""
    found: dict[str, str] = {}
    for root in roots:
        for compiler in root.iter("compiler"):
            for key in ("meshdir", "texturedir", "assetdir"):
                if compiler.get(key) is not None:
                    found[key] = compiler.get(key, "")
    return found


def _candidates(name: str, element: str, including: Path, main: Path, folders: dict[str, str]) -> list[Path]:
    """Where MuJoCo may look for file `name` of `element`: as given if absolute, else
    under the asset folder for its kind, relative to the main file's folder or the
    including file's."""
    given = Path(name)
    if given.is_absolute():
        return [given]
    subdirs = [""]
    folder = ASSET_FOLDERS.get(element)
    if folder is not None:
        subdirs = [d for d in (folders.get(folder), folders.get("assetdir"), "") if d is not None]
    out: list[Path] = []
    for base in dict.fromkeys((main.parent, including.parent)):
        for sub in subdirs:
            out.append(base / sub / given)
    return list(dict.fromkeys(out))


def _check_referenced(path: Path, what: str) -> None:
    """A regular file of at most MAX_ASSET_BYTES, judged by its metadata (not opened)."""
    try:
        check_regular(path, str(path))
    except InputFileError as exc:
        raise BodyModelError(f"{what}: {exc}") from None
    if path.stat().st_size > MAX_ASSET_BYTES:
        raise BodyModelError(f"{what}: {path}: larger than {MAX_ASSET_BYTES // 2**20} MiB")


def _check_counts(root: ET.Element, what: str) -> None:
    """Heightfield sizes and the product of nested replicate/composite counts."""
    for hfield in root.iter("hfield"):
        try:
            rows, cols = int(hfield.get("nrow", "0")), int(hfield.get("ncol", "0"))
        except ValueError:
            continue  # MuJoCo's own message names it
        if rows * cols > MAX_HFIELD_SAMPLES:
            raise BodyModelError(f"{what}: <hfield {shown(hfield.get('name', ''))}> asks for {rows} x {cols} "
                                 f"samples; at most {MAX_HFIELD_SAMPLES:,}")

    def walk(element: ET.Element, product: int) -> None:
        attribute = COUNTED.get(element.tag)
        if attribute is not None and element.get(attribute) is not None:
            try:
                counts = [int(float(c)) for c in element.get(attribute, "").split()]
            except ValueError:
                counts = []
            product *= max(1, math.prod(max(c, 1) for c in counts)) if counts else 1
            if product > MAX_REPLICATED:
                raise BodyModelError(f"{what}: <{element.tag}> counts multiply to {product:,} elements; at most "
                                     f"{MAX_REPLICATED:,}")
        for child in element:
            walk(child, product)

    walk(root, 1)


def check_mjcf_files(main: Path) -> None:
    """Refuse the model at `main` if any file it names, or what it asks MuJoCo to
    build, is one the module docstring lists; BodyModelError names file and element."""
    roots: list[tuple[Path, ET.Element]] = []
    pending = [(main, main, 0, f"{main}")]
    seen: set[Path] = set()
    while pending:
        path, including, depth, what = pending.pop()
        resolved = path.resolve()
        if resolved in seen:
            raise BodyModelError(f"{what}: included twice (an include that includes itself?)")
        seen.add(resolved)
        if depth > MAX_INCLUDE_DEPTH:
            raise BodyModelError(f"{what}: includes nested deeper than {MAX_INCLUDE_DEPTH}")
        root = _parse(path, what)
        if root is None:
            continue
        roots.append((path, root))
        for include in root.iter("include"):
            name = include.get("file")
            if not name:
                continue
            for candidate in _candidates(name, "include", path, main, {}):
                if candidate.exists() or candidate.is_symlink():
                    pending.append((candidate, path, depth + 1, f"{path}: <include file={shown(name)}>"))
                    break
    folders = _folders([root for _, root in roots])
    for path, root in roots:
        for element in root.iter():
            if element.tag == "include":
                continue
            for attribute in FILE_ATTRIBUTES:
                name = element.get(attribute)
                if not name:
                    continue
                for candidate in _candidates(name, element.tag, path, main, folders):
                    if candidate.exists() or candidate.is_symlink():
                        _check_referenced(candidate, f"{path}: <{element.tag} {attribute}={shown(name)}>")
                        break
    # Counts are judged over the whole model: includes may nest inside a replicate.
    for path, root in roots:
        _check_counts(root, str(path))
