"""`wfm compile`: every model's physics compiled into the on-disk cache (setup runs it)."""

from __future__ import annotations

import argparse


def register(sub: argparse._SubParsersAction[argparse.ArgumentParser]) -> None:
    co = sub.add_parser("compile", help="compile every model's physics into the on-disk cache (setup runs it)")
    co.set_defaults(func=cmd_compile)


def cmd_compile(args: argparse.Namespace) -> int:
    import time

    from wfm_core.models.warm import compile_all
    from wfm_core.physics.jit import SOURCE_DIGEST, cache_root

    start = time.perf_counter()
    labels = compile_all()
    print(f"compiled or loaded {len(labels)} model variants in {time.perf_counter() - start:.1f} s "
          f"(cache {cache_root() / SOURCE_DIGEST})")
    return 0
