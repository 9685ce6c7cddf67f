"""How a model declares what it reads: its parameters (name, quantity, physical limits,
description), the values derived from them, and the record that carries both to the
compiled code.

A model's compiled functions read their parameters from one numpy record per muscle
(`pack`), by name: `q["series_stiffness"]`. The record's fields are the model's
declaration in order (`layout`), so there is no index table to keep in step with it.
A field the variant in use does not read (the linear spring's stiffness in an
exponential-spring WFM) is NaN: were it ever read, the result would be NaN, never a
plausible wrong number.
"""

from __future__ import annotations

import functools
import math
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass

import numpy as np

from wfm_core.physics.jit import jit


@dataclass(frozen=True)
class ParameterSpec:
    """A parameter a parameter set gives: its quantity (which fixes its SI unit and the
    units a file may use, wfm_core.units), its physical limits in SI (a set's own bounds
    lie inside them) and what it is."""

    name: str
    quantity: str
    description: str
    physical_min: float = 0.0
    physical_max: float = math.inf
    allow_equal_min: bool = False


@dataclass(frozen=True)
class Derived:
    """A value the compiled code reads that is computed from the parameters once per set
    (never given in a file); the description names its unit."""

    name: str
    description: str


def names(entries: Iterable[ParameterSpec | Derived]) -> tuple[str, ...]:
    return tuple(e.name for e in entries)


def layout(*groups: Sequence[ParameterSpec | Derived]) -> tuple[str, ...]:
    """The record's field names: every group's entries in order, each name once."""
    fields: list[str] = []
    for group in groups:
        for entry in group:
            if entry.name not in fields:
                fields.append(entry.name)
    return tuple(fields)


@functools.cache
def record_dtype(fields: tuple[str, ...]) -> np.dtype:
    """The float64 record with `fields`, one dtype object per field tuple. Numba finds
    the compiled function for an argument's type from a cache that knows a dtype by its
    identity: a second, equal dtype object sends every call down its slow path of
    typing the arguments afresh at every call, which costs more than a one-muscle step."""
    return np.dtype([(name, np.float64) for name in fields])


def pack(fields: Sequence[str], values: Mapping[str, float | np.ndarray]) -> np.ndarray:
    """One record per muscle with `fields` (float64): M = 1 when every value is a scalar
    (every muscle reads record 0), else the number of muscles (a scalar is repeated).
    A field without a value is NaN."""
    columns = {}
    for name in fields:
        column = np.atleast_1d(np.asarray(values.get(name, math.nan), dtype=float))
        if column.ndim != 1:
            raise ValueError(f"parameter {name}: expected a number or one value per muscle")
        columns[name] = column
    width = max(col.size for col in columns.values())
    for name, col in columns.items():
        if col.size not in (1, width):
            raise ValueError(f"parameter {name}: {col.size} values where 1 or {width} (one per muscle) are expected")
    records = np.empty(width, dtype=record_dtype(tuple(fields)))
    for name, col in columns.items():
        records[name] = col
    return records


def decay_factors(records: np.ndarray, time_constants: Sequence[str], dt: float) -> np.ndarray:
    """exp(-dt / tau) of each of the records' `time_constants` [s], as records with the
    same field names: what an exact first-order step at dt needs, computed once per dt
    rather than once per muscle and step."""
    out = np.empty(records.shape[0], dtype=record_dtype(tuple(time_constants)))
    for name in time_constants:
        # math.exp, one value at a time, as a one-muscle model computes it (numpy's
        # vectorised exp may differ in the last bit); once per distinct time constant, as
        # a batch repeats its muscles (a scan of equilibria: 1401 muscles a set).
        taus, where = np.unique(records[name], return_inverse=True)
        out[name] = np.array([math.exp(-dt / tau) for tau in taus.tolist()])[where.ravel()]
    return out


@jit
def next_record(row, m):
    """The record of the next muscle, from the previous one's: records repeat every m
    muscles (m = 1: all muscles share one; a whole simulation's states, flattened to
    T x N columns, cycle through N). Start from row = m - 1. (Cheaper than i % m, a
    64-bit division, once per muscle and step.)"""
    row += 1
    return 0 if row == m else row
