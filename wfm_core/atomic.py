"""Files replaced atomically: a failed write never leaves half a file where a good one was."""

from __future__ import annotations

import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


@contextmanager
def atomic_write(path: str | Path, mode: str = "w") -> Iterator:
    """Write to a temporary file beside `path`, then rename it into place."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise FileNotFoundError(f"{folder}: no such folder (to write {path.name} in)")
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, mode, newline="" if "b" not in mode else None) as fh:
            yield fh
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the file the usual mode
        os.replace(tmp, path)
    except BaseException:
        os.unlink(tmp)
        raise


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


@contextmanager
def outputs_together(*paths: str | Path | None) -> Iterator[list[Path | None]]:
    """Several output files replaced together or not at all: yields a temporary path
    beside each (None stays None) to write to; when the block ends without error every
    one is renamed into place, else every one is removed and no output is touched. Each
    output folder is checked for existence and write access first, before any work."""
    targets = [Path(p) if p is not None else None for p in paths]
    temps: list[Path | None] = []
    for target in targets:
        if target is None:
            temps.append(None)
            continue
        folder = target.parent if str(target.parent) else Path(".")
        if not folder.is_dir():
            raise FileNotFoundError(f"{folder}: no such folder (to write {target.name} in)")
        if not os.access(folder, os.W_OK | os.X_OK):
            raise PermissionError(f"{folder}: not writable (to write {target.name} in); nothing was written")
        fd, temp_name = tempfile.mkstemp(dir=folder, prefix=f".{target.name}.", suffix=target.suffix or ".tmp")
        os.close(fd)
        temps.append(Path(temp_name))
    try:
        yield temps
        for tmp in temps:
            if tmp is not None:
                os.chmod(tmp, 0o666 & ~_umask())
        for tmp, target in zip(temps, targets):
            if tmp is not None and target is not None:
                os.replace(tmp, target)
    finally:
        for tmp in temps:
            if tmp is not None and tmp.exists():
                tmp.unlink()
