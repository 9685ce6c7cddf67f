"""Reading input files that may be hostile or broken: every file the product reads
(parameter sets, protocols, recordings, bag metadata) comes through here.

- A size cap per kind of file, checked while reading (so /dev/zero or a 200 MB file is
  refused in milliseconds, not after it was read), and only regular files.
- Text must be UTF-8; an error names the file and the byte offset.
- YAML without aliases (anchors that expand into billions of nodes), without nesting
  deeper than MAX_DEPTH, and without duplicate keys (where YAML itself lets the last
  one win silently).
- Errors name the file, the place and what was expected, never the file's content:
  a file that is not ours (say /etc/shadow) is never echoed.
"""

from __future__ import annotations

import os
import re
import stat
from pathlib import Path
from typing import Any

import yaml

KIB, MIB = 1024, 1024 * 1024
# Parameter sets and protocols are a few kB; a generous cap still refuses anything that
# is not one long before it costs time or memory.
MAX_CONFIG_BYTES = 4 * MIB
MAX_RECORDING_BYTES = 256 * MIB  # a measured-force CSV (the bundled ones are 0.1 MB)
MAX_DEPTH = 20  # nesting of YAML collections (ours need 4)


class InputFileError(ValueError):
    """An input file that cannot be read; the message names the file and the reason."""


def read_bytes(path: str | Path, limit: int) -> bytes:
    """The file's bytes, refusing anything that is not a regular file or exceeds `limit`.
    Opened without blocking and checked before a byte is read: opening a FIFO for
    reading would wait for a writer forever, and a device (/dev/zero) never ends."""
    path = Path(path)
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read: {exc.strerror}") from None
    try:
        with open(fd, "rb", closefd=True) as fh:
            mode = os.fstat(fh.fileno()).st_mode
            if not stat.S_ISREG(mode):
                raise InputFileError(f"{path}: not a regular file ({file_kind(mode)})")
            data = fh.read(limit + 1)
    except OSError as exc:
        raise InputFileError(f"{path}: cannot read: {exc.strerror}") from None
    if len(data) > limit:
        raise InputFileError(f"{path}: larger than {limit // MIB} MiB; not a file this program reads")
    return data


def file_kind(mode: int) -> str:
    """What a file that is not a regular one is, from its st_mode."""
    for test, kind in ((stat.S_ISDIR, "a folder"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISCHR, "a device"),
                       (stat.S_ISBLK, "a device"), (stat.S_ISSOCK, "a socket"), (stat.S_ISLNK, "a symlink")):
        if test(mode):
            return kind
    return "not a regular file"


def check_regular(path: str | Path, what: str = "") -> Path:
    """Refuse, without opening it, a path that is not an existing regular file (a FIFO
    would block whoever opens it): for files handed to a library that opens them itself."""
    path = Path(path)
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise InputFileError(f"{what or path}: no such file") from None
    except OSError as exc:
        raise InputFileError(f"{what or path}: cannot read: {exc.strerror}") from None
    if not stat.S_ISREG(mode):
        raise InputFileError(f"{what or path}: not a regular file ({file_kind(mode)})")
    return path


def read_text(path: str | Path, limit: int = MAX_CONFIG_BYTES) -> str:
    data = read_bytes(path, limit)
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputFileError(f"{path}: not UTF-8 text (byte {exc.start})") from None


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader that refuses aliases, deep nesting and duplicate keys."""

    def compose_node(self, parent, index):
        if self.check_event(yaml.events.AliasEvent):
            event = self.peek_event()
            raise yaml.constructor.ConstructorError(None, None, "aliases (*name) are not accepted",
                                                    event.start_mark)
        self._depth = getattr(self, "_depth", 0) + 1
        try:
            if self._depth > MAX_DEPTH:
                raise yaml.constructor.ConstructorError(None, None, f"nested deeper than {MAX_DEPTH} levels",
                                                        self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node, deep=False):
        _refuse_duplicate_keys(self, node)
        return super().construct_mapping(node, deep)


def _refuse_duplicate_keys(constructor, node) -> None:
    if isinstance(node, yaml.MappingNode):
        seen = set()
        for key_node, _ in node.value:
            key = constructor.construct_object(key_node, deep=True)
            try:
                duplicate = key in seen
                seen.add(key)
            except TypeError:  # an unhashable key: SafeLoader's own error follows
                duplicate = False
            if duplicate:
                raise yaml.constructor.ConstructorError(None, None, "duplicate key", key_node.start_mark)


def yaml_problem(exc: yaml.YAMLError) -> str:
    """What is wrong and where (line), without quoting the file."""
    mark = getattr(exc, "problem_mark", None) or getattr(exc, "context_mark", None)
    problem = getattr(exc, "problem", None) or "not valid YAML"
    return f"{problem} (line {mark.line + 1})" if mark is not None else str(problem)


class _StrictConstructor(yaml.constructor.SafeConstructor):
    """SafeConstructor that refuses duplicate keys (as _StrictLoader does)."""

    def construct_mapping(self, node, deep=False):
        _refuse_duplicate_keys(self, node)
        return super().construct_mapping(node, deep)


def _strict_load_with_libyaml(text: str) -> Any:
    """What _StrictLoader gives, about ten times faster (a parameter set is parsed in a
    few ms, not a tenth of a second of a node's start-up): libyaml's events are checked
    first (no alias, no nesting deeper than MAX_DEPTH), then libyaml composes, and the
    document is built by the strict constructor (no duplicate key)."""
    def refused(problem: str, mark) -> yaml.constructor.ConstructorError:
        at = None if mark is None else yaml.error.Mark("", 0, mark.line, mark.column, None, 0)
        return yaml.constructor.ConstructorError(None, None, problem, at)

    depth = 0
    try:
        events = list(yaml.parse(text, Loader=yaml.CSafeLoader))
    except yaml.YAMLError as exc:  # libyaml's own nesting limit (1000) is met before ours can be
        if "nesting depth" in str(getattr(exc, "problem", "")):
            raise refused(f"nested deeper than {MAX_DEPTH} levels", getattr(exc, "problem_mark", None)) from None
        raise
    for event in events:
        if isinstance(event, yaml.AliasEvent):
            raise refused("aliases (*name) are not accepted", event.start_mark)
        if isinstance(event, (yaml.MappingStartEvent, yaml.SequenceStartEvent)):
            depth += 1
            if depth > MAX_DEPTH:
                raise refused(f"nested deeper than {MAX_DEPTH} levels", event.start_mark)
        elif isinstance(event, (yaml.MappingEndEvent, yaml.SequenceEndEvent)):
            depth -= 1
    node = yaml.compose(text, Loader=yaml.CSafeLoader)
    return None if node is None else _StrictConstructor().construct_document(node)


def load_yaml_text(text: str, where: str) -> Any:
    try:
        if getattr(yaml, "__with_libyaml__", False):
            return _strict_load_with_libyaml(text)
        return yaml.load(text, Loader=_StrictLoader)  # noqa: S506 - _StrictLoader is a SafeLoader
    except yaml.YAMLError as exc:
        raise InputFileError(f"{where}: not valid YAML: {yaml_problem(exc)}") from None
    except RecursionError:
        raise InputFileError(f"{where}: nested too deeply") from None


def load_yaml(path: str | Path, limit: int = MAX_CONFIG_BYTES) -> Any:
    """A YAML file through every check above."""
    return load_yaml_text(read_text(path, limit), str(path))


def describe(value: Any) -> str:
    """A value's kind, for error messages that must not echo a file's content."""
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, dict):
        return "a mapping"
    return "null" if value is None else type(value).__name__


class _PlainDumper(yaml.SafeDumper):
    """SafeDumper without anchors and aliases: what this program writes, it can read."""

    def ignore_aliases(self, data) -> bool:
        return True


def dump_yaml(doc: Any, stream=None) -> str | None:
    """YAML text of `doc` (to `stream` if given), keys in their order, no aliases."""
    return yaml.dump(doc, stream, Dumper=_PlainDumper, sort_keys=False)


_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_./-]{0,63}$")


def shown(value: Any, quote: bool = True) -> str:
    """A value from a file, for an error message: a short name-like string as it is (a
    typo in our own files is worth showing), anything else only by its kind."""
    if isinstance(value, str) and _NAME.match(value):
        return repr(value) if quote else value
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) < 10**6:
        return str(value)
    return f"({describe(value)})"
