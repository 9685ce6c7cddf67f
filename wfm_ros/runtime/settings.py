"""The muscle node's ROS parameters: declared with descriptions, units and ranges, read
once and checked at start (`declare_settings`), and the model's physical parameters
declared from the parameter set (`declare_physical_parameters`): every name, unit and
range there comes from the model's own declaration (wfm_core.physics)."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import rclpy
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from rclpy.parameter import Parameter

# The product's default muscle, re-exported for the nodes.
from wfm_core.resources import DEFAULT_MODEL, DEFAULT_PARAMETER_SET

if TYPE_CHECKING:
    from wfm_core.parameters import ParameterSet
# The model registry and parameter schema are imported where they are used: a node that
# reads only its list parameters (the recorder) never loads the physics and its compiler.

MUSCLE_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]{0,63}$")
STEP_MODES = ("timer", "input")


def descriptor(description: str, *, read_only: bool = False, lower: float | None = None,
               upper: float | None = None, integer: bool = False) -> ParameterDescriptor:
    """A parameter's description and, with `lower`, its range [lower, upper] (an integer
    range with `integer`): rclpy refuses a value outside it, with the range."""
    d = ParameterDescriptor(description=description, read_only=read_only)
    if lower is not None and upper is None:
        raise ValueError(f"descriptor: a lower bound ({lower!r}) needs an upper one")
    if lower is not None and upper is not None and integer:
        d.integer_range = [IntegerRange(from_value=int(lower), to_value=int(upper), step=1)]
    elif lower is not None and upper is not None:
        d.floating_point_range = [FloatingPointRange(from_value=float(lower), to_value=float(upper), step=0.0)]
    return d


def declare_once(node: Node, name: str, value, descriptor: ParameterDescriptor | None = None) -> None:
    """Declare `name` unless it is declared already (a managed node configured again
    keeps the values its parameters were given). A float parameter given a whole number
    (`rate_hz: 500`, as ROS users write it) takes it as that float: rclpy would refuse it
    as an INTEGER where a DOUBLE is declared."""
    if node.has_parameter(name):
        return
    given = node._parameter_overrides.get(name)  # rclpy keeps the overrides it was given here
    if isinstance(value, float) and given is not None and given.type_ == Parameter.Type.INTEGER:
        node._parameter_overrides[name] = Parameter(name, Parameter.Type.DOUBLE, float(given.value))
    node.declare_parameter(name, value, descriptor or ParameterDescriptor())


def warn_unknown_parameters(node: Node) -> list[str]:
    """Warn about every parameter the node was given (a params file, -p) that it does
    not declare, with the nearest name it does: rclpy ignores such a value silently (a
    misspelt `rte_hz` would leave the rate at its default). Call once every parameter is
    declared. Returns the names."""
    import difflib

    declared = set(node._parameters)
    unknown = sorted(set(node._parameter_overrides) - declared)
    for name in unknown:
        near = difflib.get_close_matches(name, declared, n=1, cutoff=0.6)
        node.get_logger().warning(f"parameter {name[:80]!r} given but not one of this node's: ignored"
                                  + (f" (did you mean {near[0]!r}?)" if near else ""))
    return unknown


def warn_misnamed_node_keys(node: Node, argv: Sequence[str]) -> list[str]:
    """Warn about each top-level key of a `--params-file` that names no node of this
    process but is close to this node's name (`muscle_nod:`): rcl applies a section to
    the nodes it names, and ignores a misspelt one silently. Returns the keys."""
    import difflib

    from wfm_core.safe_io import InputFileError, load_yaml

    mine = {node.get_name(), node.get_fully_qualified_name(), node.get_fully_qualified_name().lstrip("/")}
    misnamed = []
    for flag, path in zip(argv, argv[1:]):
        if flag != "--params-file":
            continue
        try:
            doc = load_yaml(path)
        except InputFileError:
            continue  # rcl read it; its own errors are what counts
        for key in doc if isinstance(doc, dict) else ():
            if not isinstance(key, str) or key in mine or "*" in key:
                continue
            if difflib.get_close_matches(key.lstrip("/"), mine, n=1, cutoff=0.8):
                misnamed.append(key)
                node.get_logger().warning(f"{path}: {key[:80]!r} is close to this node's name "
                                          f"{node.get_fully_qualified_name()!r} but not it: its parameters are "
                                          "not applied")
    return misnamed


def string_list_parameter(node: Node, name: str) -> list[str]:
    """A STRING_ARRAY parameter declared without a default: [] when it was not set."""
    try:
        return list(node.get_parameter(name).value)
    except rclpy.exceptions.ParameterUninitializedException:
        return []


@dataclass(frozen=True)
class MuscleNodeSettings:
    """What the node reads once at start (all read-only but input_timeout_s)."""

    model: str
    topology: str | None  # None: the parameter set's options.wfm_topology
    parameter_set: str
    muscle_names: list[str]
    prefixes: list[str]  # topic prefix of each muscle ("" for one unnamed muscle)
    rate_hz: float
    sim_time: bool
    step_on_input: bool
    per_muscle_topics: bool
    aggregate_topics: bool
    joint_state_topics: bool
    tick_priority: int
    input_timeout_s: float
    max_stamp_lead_s: float
    diagnostics_period_s: float
    body: str = ""  # an MJCF file or MyoSuite model whose muscle actuators the muscles are scaled to
    body_passive: str = "set"


def declare_settings(node: Node) -> MuscleNodeSettings:
    """Declare the node's settings and read them; ParameterException (or
    ParameterFileError for the model kind) says which one is wrong and why."""
    _declare(node)
    return _read_settings(node)


def _declare(node: Node) -> None:
    """Every setting with its default, description and range (read-only but the timeout)."""
    from wfm_core.models import MODEL_KINDS, TOPOLOGIES

    ro = {"read_only": True}

    def declare(name: str, value, d: ParameterDescriptor) -> None:
        declare_once(node, name, value, d)

    declare("model", DEFAULT_MODEL, descriptor(f"model kind: one of {', '.join(MODEL_KINDS)}", **ro))
    declare("topology", "", descriptor(
        f"WFM topology ({', '.join(TOPOLOGIES)}); empty = the parameter set's options.wfm_topology", **ro))
    declare("parameter_set", DEFAULT_PARAMETER_SET, descriptor(
        "parameter set YAML: a path, or one relative to the package's config/ directory", **ro))
    declare("muscles", Parameter.Type.STRING_ARRAY, descriptor(
        "muscle names; each muscle's topics go under its name. Unset: one muscle on the plain topic names", **ro))
    declare("rate_hz", 1000.0, descriptor(
        "step rate [Hz]; each step advances the model by 1/rate_hz s", lower=1.0, upper=100000.0, **ro))
    declare("step_on", "timer", descriptor(
        "real-time stepping: 'timer' (every 1/rate_hz s) or 'input' (one step per inputs message, "
        "or per activation message for one muscle)", **ro))
    declare("per_muscle_topics", True, descriptor("publish and subscribe the scalar per-muscle topics", **ro))
    declare("aggregate_topics", True, descriptor(
        "subscribe `inputs` and publish `states` (all muscles in one message per step)", **ro))
    declare("tick_priority", 0, descriptor(
        "timer stepping: 0 = normal scheduling; 1-99 = SCHED_FIFO priority of the tick thread (needs root "
        "or an rtprio limit; refused, it is reported on /diagnostics)", lower=0, upper=99, integer=True, **ro))
    declare("joint_state_topics", True, descriptor(
        "publish `muscle_states`, `muscle_forces` and `muscle_activation` (sensor_msgs/JointState, one "
        "message per sample: what Foxglove and PlotJuggler plot as they are)", **ro))
    declare("input_timeout_s", 0.5, descriptor(
        "an input older than this [s] is reported stale (its last value is kept)", lower=1e-3, upper=3600.0))
    declare("max_stamp_lead_s", 1.0, descriptor(
        "real time: a stamped input more than this [s] ahead of the node's clock is refused",
        lower=1e-3, upper=3600.0, **ro))
    declare("diagnostics_period_s", 1.0, descriptor(
        "period of /diagnostics messages [s] (wall time)", lower=0.01, upper=3600.0, **ro))
    declare("body", "", descriptor(
        "an MJCF file or MyoSuite model name (myoelbow, osl, ...): the muscles are its muscle actuators, each "
        "with the parameter set scaled to its peak force and lengths (docs/bodies.md); `muscles` unset: all "
        "of them. Empty: every muscle is the parameter set's own", **ro))
    declare("body_passive", "set", descriptor(
        "with `body`: 'set' (the set's passive curve, scaled) or 'body' (each muscle's passive curve fitted "
        "to its MuJoCo actuator's)", **ro))


def _read_settings(node: Node) -> MuscleNodeSettings:
    """The declared settings, each checked and against the others."""
    from wfm_core.models import MODEL_KINDS
    from wfm_core.parameters import ParameterFileError

    value = lambda name: node.get_parameter(name).value  # noqa: E731
    kind = value("model")
    if kind not in MODEL_KINDS:
        raise ParameterFileError(f"model: {kind!r} is not one of {', '.join(MODEL_KINDS)}")
    step_on = value("step_on")
    if step_on not in STEP_MODES:
        raise ParameterException(f"step_on: {step_on!r} is not one of {', '.join(STEP_MODES)}", step_on)
    names = _muscle_names(node)
    sim_time = bool(value("use_sim_time"))
    step_on_input = step_on == "input"
    if step_on_input and sim_time:
        raise ParameterException("step_on: 'input' is a real-time mode; with use_sim_time the node "
                                 "follows /clock or the stamped inputs", step_on)
    if step_on_input and len(names) > 1 and not value("aggregate_topics"):
        raise ParameterException("step_on: 'input' with several muscles steps on the aggregate `inputs` "
                                 "topic; set aggregate_topics to true", step_on)
    if value("body_passive") not in ("set", "body"):
        raise ParameterException("body_passive: must be 'set' or 'body'", value("body_passive"))
    return MuscleNodeSettings(
        model=kind, topology=value("topology") or None, parameter_set=value("parameter_set"),
        muscle_names=names or ["muscle"], prefixes=[f"{n}/" for n in names] if names else [""],
        rate_hz=value("rate_hz"), sim_time=sim_time, step_on_input=step_on_input,
        per_muscle_topics=value("per_muscle_topics"), aggregate_topics=value("aggregate_topics"),
        joint_state_topics=value("joint_state_topics"), tick_priority=value("tick_priority"),
        input_timeout_s=value("input_timeout_s"), max_stamp_lead_s=value("max_stamp_lead_s"),
        diagnostics_period_s=value("diagnostics_period_s"), body=value("body"),
        body_passive=value("body_passive"))


def _muscle_names(node: Node) -> list[str]:
    """The `muscles` setting: distinct ROS name tokens (each muscle's topics go under its name)."""
    names = string_list_parameter(node, "muscles")
    if len(set(names)) != len(names) or any(not n for n in names):
        raise ParameterException("muscles: names must be distinct and non-empty", names)
    bad = [n for n in names if not MUSCLE_NAME.match(n) or "__" in n]
    if bad:
        shown = repr(bad[0][:40]) if MUSCLE_NAME.match(bad[0][:40]) else f"number {names.index(bad[0]) + 1}"
        raise ParameterException(f"muscles: name {shown} is not a ROS name token (a letter, then letters, digits "
                                 "and single underscores, at most 64): each muscle's topics go under its name", names)
    return names


def declare_physical_parameters(node: Node, pset: ParameterSet, names) -> list[str]:
    """Every parameter the model uses (`names`), in SI, with the set's bounds as its range."""
    from wfm_core.parameters import SCHEMA

    names = list(names)
    for name in names:
        p = pset[name]
        declare_once(node, name, float(p.value), descriptor(
            f"{SCHEMA[name].description} [{p.si_unit}] (source: {p.source})", lower=p.lower, upper=p.upper))
    return names


def changed_parameter_set(pset: ParameterSet, params: Sequence[Parameter], physical: Sequence[str],
                          sim_time: bool) -> ParameterSet | None:
    """The set with the new values of the physical parameters among `params` (None when
    there are none). ParameterFileError says why a change is refused: a value out of its
    bounds or not finite, or a change of use_sim_time, which is fixed at start (the
    stepping source and every stamp follow from it; switching mid-run would leave them
    inconsistent)."""
    from wfm_core.parameters import ParameterFileError

    for p in params:
        if p.name == "use_sim_time" and p.value != sim_time:
            raise ParameterFileError(f"use_sim_time is fixed at start ({str(sim_time).lower()}): "
                                     "restart the node with the value wanted")
    values = {p.name: float(p.value) for p in params if p.name in physical}
    if not values:
        return None
    if not all(math.isfinite(v) for v in values.values()):
        raise ParameterFileError("values must be finite")
    return pset.with_values(**values)
