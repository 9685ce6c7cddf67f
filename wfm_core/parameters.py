"""Parameter sets: data files with a unit and physical bounds on every value.

A parameter set file (YAML, `config/parameter_sets/*.yaml`) looks like::

    name: lemoyne2014_mouse_soleus
    description: ...
    options: {wfm_topology: parallel}
    parameters:
      series_stiffness: {value: 0.13, unit: N/mm, bounds: [0.005, 50.0], fit: false,
                         source: "LeMoyne et al. 2014, Sec. III"}

`bounds` are in the same unit as `value`. Each key must be one of `SCHEMA` (a typo is
an error, never a silently ignored value); its unit must measure the quantity the
schema declares; the value must lie inside its bounds, and the bounds inside the
schema's physical limits. Values are held in SI in a frozen `ParameterSet`.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, replace
from pathlib import Path
from types import MappingProxyType
from typing import Any

from wfm_core.physics import PARAMETER_SPECS
from wfm_core.physics.declare import ParameterSpec
from wfm_core.safe_io import InputFileError, describe, load_yaml, shown
from wfm_core.units import SI_UNIT, UnitError, from_si, to_si

# Every parameter a file may give, declared once by the physics that reads it
# (wfm_core.physics.declare.ParameterSpec: quantity, physical limits, description).
SCHEMA: Mapping[str, ParameterSpec] = PARAMETER_SPECS


class ParameterFileError(ValueError):
    """A parameter set file or value that cannot be used; the message names file and key."""


@dataclass(frozen=True)
class Parameter:
    """One validated parameter. `value`, `lower`, `upper` are SI; `unit` is the file's."""

    name: str
    value: float
    unit: str
    lower: float
    upper: float
    fit: bool
    source: str

    @property
    def quantity(self) -> str:
        return SCHEMA[self.name].quantity

    @property
    def si_unit(self) -> str:
        return SI_UNIT[self.quantity]

    @property
    def source_kind(self) -> str:
        """Where the value comes from, read from its source: "fitted: isometric and
        passive" (a measured-first fit's first stage, wfm_core.fitting), "fitted"
        (`wfm fit` wrote the source), "derived" (from other values), "assumed" (no
        source gives it) or "literature" (a cited value)."""
        text = self.source.lower()
        if text.startswith("fitted by"):
            return "fitted: isometric and passive" if "isometric and passive trials" in text else "fitted"
        if text.startswith("derived"):
            return "derived"
        if "assumed" in text or text.startswith("unused"):
            return "assumed"
        return "literature"


@dataclass(frozen=True)
class ParameterSet:
    """An immutable, validated set of parameters (SI values) loaded from one file."""

    name: str
    source_path: str
    description: str
    options: Mapping[str, str]
    parameters: Mapping[str, Parameter]
    extra: Mapping[str, Any] = field(default_factory=lambda: MappingProxyType({}))

    def __getitem__(self, key: str) -> Parameter:
        return self.parameters[key]

    def si(self, key: str) -> float:
        """The SI value of `key`; a missing key is an error naming the file."""
        try:
            return self.parameters[key].value
        except KeyError:
            raise ParameterFileError(f"{self.source_path}: parameters.{key}: missing") from None

    def require(self, keys: Iterable[str], *, context: str) -> None:
        """Refuse the set unless every key is present (all missing keys are listed)."""
        missing = [k for k in keys if k not in self.parameters]
        if missing:
            raise ParameterFileError(
                f"{self.source_path}: {context} needs parameters.{', parameters.'.join(missing)}: missing"
            )

    def option(self, key: str) -> str:
        try:
            return self.options[key]
        except KeyError:
            raise ParameterFileError(f"{self.source_path}: options.{key}: missing") from None

    def free_parameters(self, keys: Iterable[str]) -> list[str]:
        return [k for k in keys if k in self.parameters and self.parameters[k].fit]

    def with_values(self, **si_values: float) -> ParameterSet:
        """A copy with new SI values, each checked against its declared bounds."""
        params = dict(self.parameters)
        for key, value in si_values.items():
            if key not in params:
                raise ParameterFileError(f"{self.source_path}: parameters.{key}: missing")
            check_in_bounds(params[key], float(value), self.source_path)
            params[key] = replace(params[key], value=float(value))
        return replace(self, parameters=MappingProxyType(params))

    def with_free(self, *names: str) -> ParameterSet:
        """A copy in which exactly `names` are free (`fit: true`) and every other parameter
        is held."""
        missing = [n for n in names if n not in self.parameters]
        if missing:
            raise ParameterFileError(f"{self.source_path}: parameters.{', parameters.'.join(missing)}: missing")
        params = {k: replace(p, fit=k in names) for k, p in self.parameters.items()}
        return replace(self, parameters=MappingProxyType(params))

    def with_options(self, **options: str) -> ParameterSet:
        """A copy with these options set (the others kept); a model checks their values."""
        return replace(self, options=MappingProxyType({**self.options, **options}))

    def to_document(self) -> dict[str, Any]:
        """The YAML document (file units) that `load_parameter_set` reads back."""
        doc: dict[str, Any] = {"name": self.name, "description": self.description}
        if self.options:
            doc["options"] = dict(self.options)
        doc.update({k: v for k, v in self.extra.items()})
        doc["parameters"] = {
            p.name: {
                "value": _round(from_si(p.value, p.unit, p.quantity)),
                "unit": p.unit,
                "bounds": [_round(from_si(p.lower, p.unit, p.quantity)),
                           _round(from_si(p.upper, p.unit, p.quantity))],
                "fit": p.fit,
                "source": p.source,
            }
            for p in self.parameters.values()
        }
        return doc


def _round(x: float) -> float:
    return float(f"{x:.12g}")


def check_in_bounds(param: Parameter, value: float, path: str) -> None:
    if not math.isfinite(value) or not (param.lower <= value <= param.upper):
        lo = from_si(param.lower, param.unit, param.quantity)
        hi = from_si(param.upper, param.unit, param.quantity)
        shown = from_si(value, param.unit, param.quantity) if math.isfinite(value) else value
        raise ParameterFileError(
            f"{path}: parameters.{param.name}: value {shown:g} {param.unit} is outside its "
            f"bounds [{lo:g}, {hi:g}] {param.unit}"
        )


_TOP_LEVEL = {"name", "description", "options", "parameters", "references", "fitted"}
_ENTRY_KEYS = {"value", "unit", "bounds", "fit", "source"}


def load_parameter_set(path: str | Path) -> ParameterSet:
    """Load and validate a parameter set file; every problem names the file and key."""
    try:
        doc = load_yaml(path)
    except InputFileError as exc:
        raise ParameterFileError(str(exc)) from None
    return parameter_set_from_document(doc, str(path))


def parameter_set_from_document(doc: Any, where: str) -> ParameterSet:
    if not isinstance(doc, dict) or not {"name", "parameters"} & set(doc):
        # Not one of ours (say, /etc/shadow): say so without quoting any of it.
        raise ParameterFileError(f"{where}: not a parameter set (expected a mapping with 'name' and 'parameters')")
    unknown = sorted(str(k) for k in set(doc) - _TOP_LEVEL)
    if unknown:
        raise ParameterFileError(f"{where}: {shown(unknown[0], quote=False)}: unknown top-level key "
                                 f"(known: {', '.join(sorted(_TOP_LEVEL))})")
    for key in ("name", "parameters"):
        if key not in doc:
            raise ParameterFileError(f"{where}: {key}: missing")
    entries = doc["parameters"]
    if not isinstance(entries, dict) or not entries:
        raise ParameterFileError(f"{where}: parameters: expected a non-empty mapping")
    options = doc.get("options") or {}
    if not isinstance(options, dict) or not all(isinstance(v, str) for v in options.values()):
        raise ParameterFileError(f"{where}: options: expected a mapping of names to strings")

    params: dict[str, Parameter] = {}
    for key, entry in entries.items():
        if not isinstance(key, str):
            raise ParameterFileError(f"{where}: parameters: a key that is not a name ({describe(key)})")
        params[key] = _parse_entry(key, entry, where)
    extra = {k: doc[k] for k in ("references", "fitted") if k in doc}
    pset = ParameterSet(
        name=str(doc["name"]),
        source_path=where,
        description=str(doc.get("description", "")),
        options=MappingProxyType(dict(options)),
        parameters=MappingProxyType(params),
        extra=MappingProxyType(extra),
    )
    session_values(pset)  # a per-session fit's sessions are input too: refused at load, not at use
    return pset


def session_values(pset: ParameterSet) -> dict[str, dict[str, float]]:
    """A per-session fit's sessions (`fitted.sessions`: data file name -> parameter ->
    {value, unit}, wfm_core.fitting.record_fit) as file name -> parameter -> SI value;
    empty for any other set. A name the set lacks, a value that is not a number, a unit
    of the wrong quantity or a value outside the parameter's bounds is an error naming
    the file and key."""
    fitted = pset.extra.get("fitted")
    sessions = fitted.get("sessions") if isinstance(fitted, dict) else None
    if sessions is None:
        return {}
    where = f"{pset.source_path}: fitted.sessions"
    if not isinstance(sessions, dict) or not sessions:
        raise ParameterFileError(f"{where}: expected a mapping of data file name to that session's values")
    out: dict[str, dict[str, float]] = {}
    for file, own in sessions.items():
        if not isinstance(file, str) or not isinstance(own, dict) or not own:
            raise ParameterFileError(f"{where}: expected file name -> {{parameter: {{value, unit}}}}, got "
                                     f"{describe(file)}")
        values = out[file] = {}
        for name, entry in own.items():
            at = f"{where}.{shown(file, quote=False)}.{shown(name, quote=False)}"
            if name not in pset.parameters or not isinstance(entry, dict) or set(entry) != {"value", "unit"}:
                raise ParameterFileError(f"{at}: expected a parameter of the set as {{value, unit}}")
            value, unit = entry["value"], entry["unit"]
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not isinstance(unit, str):
                raise ParameterFileError(f"{at}: value must be a number and unit a string")
            try:
                si = to_si(float(value), unit, pset[name].quantity)
            except UnitError as exc:
                raise ParameterFileError(f"{at}: {exc}") from None
            check_in_bounds(pset[name], si, at)
            values[name] = si
    return out


def _parse_entry(key: str, entry: Any, where: str) -> Parameter:
    loc = f"{where}: parameters.{key}"
    if key not in SCHEMA:
        raise ParameterFileError(f"{where}: parameters.{shown(key, quote=False)}: unknown parameter "
                                 "(known: see wfm_core.parameters.SCHEMA)")
    spec = SCHEMA[key]
    if not isinstance(entry, dict):
        raise ParameterFileError(f"{loc}: expected a mapping with value, unit, bounds, fit, source")
    unknown = set(entry) - _ENTRY_KEYS
    if unknown:
        raise ParameterFileError(f"{loc}.{shown(sorted(map(str, unknown))[0], quote=False)}: unknown field")
    for field_name in ("value", "unit", "bounds", "fit", "source"):
        if field_name not in entry:
            raise ParameterFileError(f"{loc}.{field_name}: missing")
    unit = entry["unit"]
    if not isinstance(unit, str):
        raise ParameterFileError(f"{loc}.unit: expected a string such as {SI_UNIT[spec.quantity]!r}")
    value = _number(entry["value"], f"{loc}.value")
    bounds = entry["bounds"]
    if not (isinstance(bounds, list) and len(bounds) == 2):
        raise ParameterFileError(f"{loc}.bounds: expected [lower, upper]")
    lower = _number(bounds[0], f"{loc}.bounds")
    upper = _number(bounds[1], f"{loc}.bounds")
    if not isinstance(entry["source"], str):
        raise ParameterFileError(f"{loc}.source: expected a string, got {describe(entry['source'])}")
    if not isinstance(entry["fit"], bool):
        raise ParameterFileError(f"{loc}.fit: expected true or false")
    try:
        value_si, lower_si, upper_si = (to_si(x, unit, spec.quantity) for x in (value, lower, upper))
    except UnitError as exc:
        raise ParameterFileError(f"{loc}.unit: {exc}") from None
    if not lower_si <= upper_si:
        raise ParameterFileError(f"{loc}.bounds: lower {lower:g} exceeds upper {upper:g}")
    below = lower_si < spec.physical_min or (lower_si == spec.physical_min and not spec.allow_equal_min)
    if below or upper_si > spec.physical_max:
        hi = "inf" if math.isinf(spec.physical_max) else f"{spec.physical_max:g}"
        raise ParameterFileError(
            f"{loc}.bounds: [{lower:g}, {upper:g}] {unit} leaves the physical range "
            f"({spec.physical_min:g}, {hi}] {SI_UNIT[spec.quantity]}"
        )
    param = Parameter(key, value_si, unit, lower_si, upper_si, entry["fit"], str(entry["source"]))
    check_in_bounds(param, value_si, where)
    return param


def _number(x: Any, loc: str) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise ParameterFileError(f"{loc}: expected a number, got {describe(x)}")
    try:
        value = float(x)  # an integer of 400 digits has no float
    except OverflowError:
        value = math.inf
    if not math.isfinite(value):
        raise ParameterFileError(f"{loc}: expected a finite number")
    return value


def save_parameter_set(pset: ParameterSet, path: str | Path) -> None:
    """Write `pset` as YAML (file units), replacing `path` atomically."""
    from wfm_core.atomic import atomic_write
    from wfm_core.safe_io import dump_yaml

    with atomic_write(path) as fh:
        dump_yaml(pset.to_document(), fh)
