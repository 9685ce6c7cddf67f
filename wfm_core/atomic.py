"""Files replaced atomically: a failed write never leaves half a file where a good one was."""

from __future__ import annotations

import os
import signal
import stat
import tempfile
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


def check_output(path: str | Path) -> Path:
    """Refuse, before any work, an output that could not be replaced as a regular file:
    a folder that does not exist or is not writable, or a target that exists and is not a
    regular file (a device such as /dev/null, a FIFO, a socket, a folder, or a symlink,
    which renaming over would replace rather than follow). Returns the path."""
    path = Path(path)
    folder = path.parent if str(path.parent) else Path(".")
    if not folder.is_dir():
        raise FileNotFoundError(f"{folder}: no such folder (to write {path.name} in); nothing was written")
    if not os.access(folder, os.W_OK | os.X_OK):
        raise PermissionError(f"{folder}: not writable (to write {path.name} in); nothing was written")
    try:
        mode = os.lstat(path).st_mode
    except FileNotFoundError:
        return path
    if not stat.S_ISREG(mode):
        kind = ("a symlink" if stat.S_ISLNK(mode) else "a folder" if stat.S_ISDIR(mode) else
                "a FIFO" if stat.S_ISFIFO(mode) else "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else
                "a socket" if stat.S_ISSOCK(mode) else "not a regular file")
        raise ValueError(f"{path}: exists and is {kind}; an output replaces regular files only, so nothing was "
                         "written")
    return path


@contextmanager
def atomic_write(path: str | Path, mode: str = "w") -> Iterator:
    """Write to a temporary file beside `path`, then rename it into place (`check_output`
    first)."""
    path = check_output(path)
    folder = path.parent if str(path.parent) else Path(".")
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
    output is checked (`check_output`) first, before any work."""
    targets = [Path(p) if p is not None else None for p in paths]
    for target in targets:
        if target is not None:
            check_output(target)
    temps: list[Path | None] = []
    for target in targets:
        if target is None:
            temps.append(None)
            continue
        folder = target.parent if str(target.parent) else Path(".")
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


@contextmanager
def finish_before_interrupt() -> Iterator[list[int]]:
    """Hold a Ctrl-C (SIGINT) that comes inside the block until the block has ended:
    outputs of work already done are written whole instead of dropped. Yields the list
    of the signals held, for the caller to act on once the block is done (Python's own
    handler is back by then). Off the main thread, where Python delivers no signal, it
    holds nothing."""
    held: list[int] = []
    if threading.current_thread() is not threading.main_thread():
        yield held
        return
    previous = signal.signal(signal.SIGINT, lambda signum, frame: held.append(signum))
    try:
        yield held
    finally:
        signal.signal(signal.SIGINT, previous)
