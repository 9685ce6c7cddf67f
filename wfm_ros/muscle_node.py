"""muscle_node: steps a wfm_core model in real time and serves its forces over ROS 2.

Topics (relative names; with a `muscles` list each muscle's are under its name, e.g.
`soleus/activation`; with none, one muscle uses the plain names):
  in   activation    std_msgs/Float64, commanded activation [1], 0..1
  in   length        std_msgs/Float64, musculotendon length [m], > 0
  out  titin_force, ce_force, force     std_msgs/Float64 [N]
  out  state         sensor_msgs/PointCloud2, one-row muscle-state record (wfm_core.bags.records):
                     the inputs the step used and the three forces, stamped with the node clock
Aggregate topics, one message per step for all muscles in `muscles` order (for hundreds
or thousands of muscles, where scalar topics at 1 kHz do not scale):
  in   inputs        std_msgs/Float64MultiArray, 2 x N: row 0 activation [1], row 1 length [m]
  out  states        sensor_msgs/PointCloud2, N-row muscle-state record

Stepping (`step_on`, real time):
  timer  a steady timer at `rate_hz`, one implicit step of 1/rate_hz s per tick (default);
  input  the controller's messages are the clock: each `inputs` message (and, for one
         muscle, each `activation` message) advances the model by 1/rate_hz s and the
         forces go out at once, `force` first. A controller loop gets the force of the
         activation it just sent after one round trip, not up to a timer period later.
With `use_sim_time`, the node steps on every /clock message instead: the model is
stepped from the last clock time to the new one in steps of 1/rate_hz s, so a replay
that drives /clock gives the same numbers every time.

Services: `~/reset` (std_srvs/Trigger) to the equilibrium under the inputs held (at
start: activation 0, length = reference_length), and in sim-time mode the next /clock
starts model time afresh; `~/pause` (std_srvs/SetBool: true pauses, false resumes).
Diagnostics on /diagnostics once per `diagnostics_period_s` (wall time).
"""

from __future__ import annotations

import array
import math
import sys
import time
from collections import deque
from collections.abc import Sequence

import numpy as np
import rclpy
from builtin_interfaces.msg import Time as TimeMsg
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor, SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.event_handler import PublisherEventCallbacks
from rclpy.exceptions import ParameterException
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.qos import QoSCompatibility, qos_check_compatible
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import PointCloud2, PointField
from std_msgs.msg import Float64, Float64MultiArray
from std_srvs.srv import SetBool, Trigger

from wfm_core.bags.records import (
    FLOAT64_DATATYPE,
    FORCE_OUTPUTS,
    INPUT_COLUMNS,
    RESET,
    STATE_COLUMNS,
    TIME_OFFSET,
    RecordError,
    decode_samples,
    pack_rows,
)
from wfm_core.models import MODEL_KINDS, TOPOLOGIES, make_model
from wfm_core.parameters import SCHEMA, ParameterFileError, ParameterSet, load_parameter_set
from wfm_ros.inputs import InputGuard
from wfm_ros.intake import PolledInputs, SequenceGaps
from wfm_ros.lifecycle import run_node
from wfm_ros.paths import resolve_config
from wfm_ros.qos import QOS, REPLAY_QOS
from wfm_ros.stamps import ACCEPT, RESTART, StampGate, stamp_ns

DEFAULT_PARAMETER_SET = "parameter_sets/fitted/wfm-exp_parallel.yaml"
STATS_WINDOW = 2000  # ticks kept for rate, jitter and step-time figures
# The node's publishers carry no QoS event handlers: each handler is one more entity the
# executor walks at every wake-up (about 10 us each here, measured), and the latency of
# an input-stepped node is mostly such wake-ups. Incompatible subscribers are found by
# the diagnostics timer instead (`_check_subscriber_qos`) and warned about there.
NO_EVENT_HANDLERS = PublisherEventCallbacks(use_default_callbacks=False)
QOS_CHECKS_PER_PERIOD = 16  # published topics whose subscribers one diagnostics period checks
STEP_MODES = ("timer", "input")
# Batch records of the node's output: the state columns and each sample's time.
BATCH_COLUMNS = (*STATE_COLUMNS, TIME_OFFSET)
MAX_SAMPLES_PER_MESSAGE = 10_000  # samples one inputs_stamped message may carry (sim time)
# Per-muscle input topics are polled by the tick up to this many; beyond, each topic's
# messages are callbacks (polling thousands of empty topics a tick would cost more).
MAX_POLLED_SCALAR_TOPICS = 16
MAX_CATCH_UP_S = 10.0  # sim time: the most model time one /clock or stamped input may step through [s]


def fill_state_record(msg: PointCloud2, stamp, columns: dict[str, np.ndarray],
                      names: tuple[str, ...] = STATE_COLUMNS) -> PointCloud2:
    """Fill `msg` (from new_state_record with the same names) with columns of shape (N,)
    (one sample of N muscles) or (H, N) (H samples; wfm_core.bags.records)."""
    shape = np.broadcast_shapes(*(np.shape(columns[name]) for name in names))
    height, n = (1, shape[0]) if len(shape) == 1 else shape
    msg.header.stamp = stamp
    msg.height, msg.width = height, n
    msg.point_step = 8 * len(names)
    msg.row_step = msg.point_step * n
    msg.data = array.array("B", pack_rows(columns, names))
    return msg


def new_state_record(frame_id: str, names: tuple[str, ...] = STATE_COLUMNS) -> PointCloud2:
    fields = [PointField(name=name, offset=8 * i, datatype=FLOAT64_DATATYPE, count=1) for i, name in enumerate(names)]
    msg = PointCloud2(fields=fields, is_bigendian=False, is_dense=True)
    msg.header.frame_id = frame_id
    return msg


def string_list_parameter(node: Node, name: str) -> list[str]:
    """A STRING_ARRAY parameter declared without a default: [] when it was not set."""
    try:
        return list(node.get_parameter(name).value)
    except rclpy.exceptions.ParameterUninitializedException:
        return []


class StepStats:
    """Achieved rate, period jitter and step time over the last STATS_WINDOW ticks."""

    def __init__(self, nominal_period_s: float):
        self.nominal = nominal_period_s
        self.ticks: deque[float] = deque(maxlen=STATS_WINDOW)
        self.step_times: deque[float] = deque(maxlen=STATS_WINDOW)
        self.total_steps = 0
        self.overruns = 0  # steps that took longer than the period

    def record(self, tick_s: float, step_s: float, steps: int = 1) -> None:
        self.ticks.append(tick_s)
        self.step_times.append(step_s)
        self.total_steps += steps
        if step_s > self.nominal * steps:
            self.overruns += 1

    def summary(self) -> dict[str, float]:
        out = {"steps": float(self.total_steps), "overruns": float(self.overruns)}
        if len(self.ticks) >= 2:
            periods = np.diff(np.asarray(self.ticks))
            out["rate_hz"] = (len(periods)) / (self.ticks[-1] - self.ticks[0])
            out["period_jitter_p99_ms"] = float(np.percentile(np.abs(periods - self.nominal), 99)) * 1e3
        if self.step_times:
            st = np.asarray(self.step_times)
            out["step_time_mean_us"] = float(st.mean()) * 1e6
            out["step_time_max_us"] = float(st.max()) * 1e6
        return out


def _descriptor(description: str, *, read_only: bool = False, lower: float | None = None,
                upper: float | None = None, type_: int | None = None) -> ParameterDescriptor:
    d = ParameterDescriptor(description=description, read_only=read_only)
    if type_ is not None:
        d.type = type_
    if lower is not None:
        d.floating_point_range = [FloatingPointRange(from_value=float(lower), to_value=float(upper), step=0.0)]
    return d


def guard_time_source(node: Node) -> None:
    """rclpy's own /clock subscription (use_sim_time) converts each message with
    Time.from_msg, which raises on negative seconds: one such /clock would end the
    process from inside rclpy. What is not a time is dropped before it gets there (the
    node's own /clock handler counts it)."""
    sub = getattr(node._time_source, "_clock_sub", None)
    if sub is None:
        return
    deliver = sub.callback

    def callback(msg: ClockMsg) -> None:
        if stamp_ns(msg.clock.sec, msg.clock.nanosec) is not None:
            deliver(msg)

    sub.callback = callback


class MuscleNode(Node):
    def __init__(self, node_name: str = "muscle_node", **kwargs):
        super().__init__(node_name, **kwargs)
        guard_time_source(self)
        self._declare_settings()
        self._pset = self._load_parameter_set()
        # The model's parameter list depends on the set's options (the WFM's CE law), so
        # the model is built first; only values given as node parameters rebuild it.
        self._model = self._build_model(self._pset)
        self._physical = self._declare_physical_parameters(self._pset, self._model.required_parameters)
        given = {k: self.get_parameter(k).value for k in self._physical}
        if any(value != self._pset.si(k) for k, value in given.items()):
            self._pset = self._pset.with_values(**given)
            self._model = self._build_model(self._pset)
        self._n = len(self._muscle_names)
        self._dt = 1.0 / self.get_parameter("rate_hz").value
        self._paused = False
        self._sim_time = bool(self.get_parameter("use_sim_time").value)
        self._model_time: float | None = None  # sim-time mode: clock time the state belongs to [s]
        self._nonfinite_outputs = 0
        self._clock_rebases = 0
        self._bad_messages = 0  # aggregate messages of the wrong size
        self._stepped_by_inputs = False  # sim time: stamped inputs, once seen, step the model
        # Stamped inputs: which stamps may step the model or become the next reference.
        self._stamps = StampGate(MAX_CATCH_UP_S if self._sim_time else self.get_parameter("max_stamp_lead_s").value)
        self._input_messages = 0
        self._qos_cursor = 0  # next published topic whose subscribers' QoS to check
        self._incompatible: dict[str, int] = {}  # topic -> incompatible subscribers, last check
        self._unmatched: dict[str, int] = {}  # topic -> listed but unmatched subscribers, last check
        self._stats = StepStats(self._dt)
        self._guard = InputGuard(self._n, 0.0, self._reference_length(), self._length_limits(),
                                 self.get_parameter("input_timeout_s").value, time.monotonic())
        self._reset_state()
        self._make_interfaces()
        self.add_on_set_parameters_callback(self._on_set_parameters)
        self.get_logger().info(
            f"{self._model.kind} ({self._pset.source_path}) x {self._n} muscle(s) at {1 / self._dt:g} Hz, "
            f"{'following /clock' if self._sim_time else 'real time'}")

    # ---- set-up ------------------------------------------------------------------------
    def _declare_settings(self) -> None:
        ro = {"read_only": True}
        self.declare_parameter("model", "wfm-exp", _descriptor(
            f"model kind: one of {', '.join(MODEL_KINDS)}", **ro))
        self.declare_parameter("topology", "", _descriptor(
            f"WFM topology ({', '.join(TOPOLOGIES)}); empty = the parameter set's options.wfm_topology", **ro))
        self.declare_parameter("parameter_set", DEFAULT_PARAMETER_SET, _descriptor(
            "parameter set YAML: a path, or one relative to the package's config/ directory", **ro))
        self.declare_parameter("muscles", Parameter.Type.STRING_ARRAY, _descriptor(
            "muscle names; each muscle's topics go under its name. Unset: one muscle on the plain topic names",
            **ro))
        self.declare_parameter("rate_hz", 1000.0, _descriptor(
            "step rate [Hz]; each step advances the model by 1/rate_hz s", lower=1.0, upper=100000.0, **ro))
        self.declare_parameter("step_on", "timer", _descriptor(
            "real-time stepping: 'timer' (every 1/rate_hz s) or 'input' (one step per inputs message, "
            "or per activation message for one muscle)", **ro))
        self.declare_parameter("per_muscle_topics", True, _descriptor(
            "publish and subscribe the scalar per-muscle topics", **ro))
        self.declare_parameter("aggregate_topics", True, _descriptor(
            "subscribe `inputs` and publish `states` (all muscles in one message per step)", **ro))
        self.declare_parameter("input_timeout_s", 0.5, _descriptor(
            "an input older than this [s] is reported stale (its last value is kept)", lower=1e-3, upper=3600.0))
        self.declare_parameter("max_stamp_lead_s", 1.0, _descriptor(
            "real time: a stamped input more than this [s] ahead of the node's clock is refused",
            lower=1e-3, upper=3600.0, **ro))
        self.declare_parameter("diagnostics_period_s", 1.0, _descriptor(
            "period of /diagnostics messages [s] (wall time)", lower=0.01, upper=3600.0, **ro))
        step_on = self.get_parameter("step_on").value
        if step_on not in STEP_MODES:
            raise ParameterException(f"step_on: {step_on!r} is not one of {', '.join(STEP_MODES)}", step_on)
        names = string_list_parameter(self, "muscles")
        if len(set(names)) != len(names) or any(not n for n in names):
            raise ParameterException("muscles: names must be distinct and non-empty", names)
        self._muscle_names = names or ["muscle"]
        self._prefixes = [f"{n}/" for n in names] if names else [""]
        self._step_on_input = step_on == "input"
        if self._step_on_input and self.get_parameter("use_sim_time").value:
            raise ParameterException("step_on: 'input' is a real-time mode; with use_sim_time the node "
                                     "follows /clock or the stamped inputs", step_on)
        if self._step_on_input and len(self._muscle_names) > 1 and not self.get_parameter("aggregate_topics").value:
            raise ParameterException("step_on: 'input' with several muscles steps on the aggregate `inputs` "
                                     "topic; set aggregate_topics to true", step_on)

    def _load_parameter_set(self) -> ParameterSet:
        kind = self.get_parameter("model").value
        if kind not in MODEL_KINDS:
            raise ParameterFileError(f"model: {kind!r} is not one of {', '.join(MODEL_KINDS)}")
        return load_parameter_set(resolve_config(self.get_parameter("parameter_set").value))

    def _declare_physical_parameters(self, pset: ParameterSet, names) -> list[str]:
        """Every parameter the model uses (`names`), in SI, with the set's bounds as its range."""
        names = list(names)
        for name in names:
            p = pset[name]
            self.declare_parameter(name, float(p.value), _descriptor(
                f"{SCHEMA[name].description} [{p.si_unit}] (source: {p.source})", lower=p.lower, upper=p.upper))
        return names

    def _build_model(self, pset: ParameterSet):
        topology = self.get_parameter("topology").value or None
        return make_model(self.get_parameter("model").value, pset, topology=topology)

    def _reference_length(self) -> float:
        return float(self._model.p["reference_length"])

    def _length_limits(self) -> tuple[float, float]:
        """The model's own length envelope [m]: the gate clamps where the step would."""
        low, high = self._model.length_envelope()
        return float(low), float(high)

    def _publisher(self, msg_type, topic: str, qos=QOS):
        return self.create_publisher(msg_type, topic, qos, event_callbacks=NO_EVENT_HANDLERS)

    def _subscribe(self, msg_type, topic: str, handler, qos=QOS, polled: bool = True) -> None:
        """An input: taken by each tick, latest value winning, when the node steps on its
        timer (wfm_ros.intake); else a callback for every message (sim time and input
        stepping need each one). Either way every message is counted."""
        if polled and self._intake is not None:
            self._intake.subscribe(msg_type, topic, handler)
            return
        gaps = self._gaps

        def counted(msg, info) -> None:
            gaps.seen(topic, info)
            handler(msg)

        self._subs.append(self.create_subscription(msg_type, topic, counted, qos))

    def _make_interfaces(self) -> None:
        frame = self.get_fully_qualified_name()
        polled = not self._sim_time and not self._step_on_input
        self._intake = PolledInputs(self, f"{self.get_name()}_intake") if polled else None
        self._gaps = self._intake.gaps if self._intake is not None else SequenceGaps()
        self._scalar_pubs: list[dict[str, object]] = []
        self._state_pubs = []
        self._state_msgs = []
        self._subs = []
        if self.get_parameter("per_muscle_topics").value:
            for i, prefix in enumerate(self._prefixes):
                self._scalar_pubs.append({col: self._publisher(Float64, prefix + col)
                                          for col in sorted(FORCE_OUTPUTS, key=lambda c: c != "force")})
                self._state_pubs.append(self._publisher(PointCloud2, prefix + "state"))
                self._state_msgs.append(new_state_record(f"{frame}/{self._muscle_names[i]}"))
                for q in ("activation", "length"):
                    self._subscribe(Float64, prefix + q, self._scalar_callback(q, i),
                                    polled=2 * len(self._prefixes) <= MAX_POLLED_SCALAR_TOPICS)
        self._aggregate_pub = None
        if self.get_parameter("aggregate_topics").value:
            # In sim time `states` is a replay's record: every message for the recorder.
            self._aggregate_pub = self._publisher(PointCloud2, "states", REPLAY_QOS if self._sim_time else QOS)
            self._aggregate_msg = new_state_record(frame)
            self._batch_msg = new_state_record(frame, BATCH_COLUMNS)
            self._subscribe(Float64MultiArray, "inputs", self._on_inputs)
            self._subscribe(PointCloud2, "inputs_stamped", self._on_stamped_inputs,
                            REPLAY_QOS if self._sim_time else QOS)
        self._diag_pub = self._publisher(DiagnosticArray, "/diagnostics", 10)
        self.create_service(Trigger, "~/reset", self._on_reset)
        self.create_service(SetBool, "~/pause", self._on_pause)
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(self.get_parameter("diagnostics_period_s").value, self._publish_diagnostics, clock=steady)
        if self._sim_time:
            self._clock_sub = self.create_subscription(ClockMsg, "/clock", self._on_clock, QOS)
        elif not self._step_on_input:
            self.create_timer(self._dt, self._on_tick, clock=steady)

    # ---- inputs ------------------------------------------------------------------------
    def _scalar_callback(self, quantity: str, index: int):
        steps = self._step_on_input and quantity == "activation" and self._n == 1

        def callback(msg: Float64) -> None:
            self._offer(quantity, msg.data, index)
            if steps:
                self._on_tick()
        return callback

    def _on_inputs(self, msg: Float64MultiArray) -> None:
        data = np.frombuffer(msg.data, dtype=float) if isinstance(msg.data, array.array) else np.asarray(msg.data)
        if data.size != 2 * self._n:
            self._bad_messages += 1
            self.get_logger().warning(
                f"inputs: {data.size} values, expected 2 x {self._n} (activation row, length row); message dropped",
                throttle_duration_sec=1.0)
            return
        self._offer("activation", data[:self._n], slice(None))
        self._offer("length", data[self._n:], slice(None))
        if self._step_on_input:
            self._on_tick()

    def _on_stamped_inputs(self, msg: PointCloud2) -> None:
        """A replay's samples: the inputs from each sample's time on. In sim-time mode
        this message, not /clock, steps the model (to each sample's time in turn), so
        inputs and time cannot race; a row with `reset` = 1 first resets the muscles to
        the equilibrium under its inputs and starts model time at its sample. The
        records of the samples go out in one message (wfm_core.bags.records, batches)."""
        try:
            per_sample, cols = decode_samples(msg, INPUT_COLUMNS, optional=(TIME_OFFSET, RESET))
            offsets, resets = per_sample[TIME_OFFSET], per_sample[RESET]
            samples = offsets.size
            if msg.width != self._n:
                raise RecordError(f"{msg.width} rows for {self._n} muscles")
            if not 1 <= samples <= MAX_SAMPLES_PER_MESSAGE:
                raise RecordError(f"{samples} samples; 1 to {MAX_SAMPLES_PER_MESSAGE} are accepted")
            if samples > 1 and not self._sim_time:
                raise RecordError("several samples in one message are for sim time (use_sim_time)")
            if not (np.isfinite(offsets).all() and offsets[-1] == 0.0 and (np.diff(offsets) > 0.0).all()):
                raise RecordError("time_offset must rise strictly to 0 at the last sample")
        except RecordError as exc:
            self._bad_messages += 1
            self.get_logger().warning(f"inputs_stamped: {exc}; message dropped", throttle_duration_sec=1.0)
            return
        ns = stamp_ns(msg.header.stamp.sec, msg.header.stamp.nanosec)
        # The first sample's time stands for the message: with the last's, a stamp at the
        # far end of a long batch would pass where its first sample would not.
        first_ns = None if ns is None else ns + int(round(offsets[0] * 1e9))
        now_ns = self.get_clock().now().nanoseconds
        verdict = (self._stamps.sim_time if self._sim_time else self._stamps.real_time)(
            first_ns if first_ns is not None and first_ns >= 0 else None, now_ns)
        if verdict not in (ACCEPT, RESTART):
            self.get_logger().warning(f"inputs_stamped: {verdict}; message dropped", throttle_duration_sec=1.0)
            return
        if verdict == RESTART:
            # Sim time running backwards is a new timeline (a replay restarted): model
            # time starts again from this stamp.
            self._model_time = None
        if not self._sim_time:
            self._offer("activation", cols["activation"][0], slice(None))
            self._offer("length", cols["length"][0], slice(None))
            return
        self._stepped_by_inputs = True
        self._stamps.last_ns = ns  # the last sample's time is the reference for the next message
        t0 = time.perf_counter()
        times_ns = ns + np.round(offsets * 1e9).astype(np.int64)
        steps = self._step_through(times_ns, cols["activation"], cols["length"]) if not resets.any() else None
        if steps is None:  # a reset, a value to check one by one, a jump, or a non-finite state
            steps = self._samples_one_by_one(times_ns, cols["activation"], cols["length"], resets)
        self._input_messages += 2 * samples
        self._stats.record(t0, time.perf_counter() - t0, steps)

    def _step_through(self, times_ns: np.ndarray, activation: np.ndarray, length: np.ndarray) -> int | None:
        """The replay's case, in one loop without per-sample bookkeeping: every sample
        one step after the last, every value in range, every state finite. Publishes
        the samples' record and returns the steps taken; or returns None having changed
        nothing, for `_samples_one_by_one` to handle it."""
        if self._paused or self._model_time is None:
            return None
        model_time = self._model_time
        for t_ns in times_ns:  # the same arithmetic as _advance_to, sample by sample
            if int(round((t_ns * 1e-9 - model_time) / self._dt)) != 1:
                return None
            model_time += self._dt
        limits = self._guard.length_limits
        if not (activation.min() >= 0.0 and activation.max() <= 1.0 and (length >= limits[0]).all()
                and (length <= limits[1]).all()):
            return None
        model, state = self._model, self._state
        forces = np.empty((len(times_ns), len(FORCE_OUTPUTS), self._n))
        for k in range(len(times_ns)):
            state = model.step(state, activation[k], length[k], self._dt)
            outputs = model.outputs(state, length[k])
            for j, name in enumerate(FORCE_OUTPUTS.values()):
                forces[k, j] = outputs[name]
            if not np.isfinite(state).all():
                return None
        if not np.isfinite(forces).all():
            return None
        self._guard.accept_samples(activation, length, time.monotonic())
        self._state, self._outputs, self._model_time = state, outputs, model_time
        columns = {"activation": activation, "length": length}
        columns.update({col: forces[:, j] for j, col in enumerate(FORCE_OUTPUTS)})
        self._publish_samples(times_ns, columns)
        return len(times_ns)

    def _samples_one_by_one(self, times_ns: np.ndarray, activation: np.ndarray, length: np.ndarray,
                            resets: np.ndarray) -> int:
        """Each sample through the input gate and `_advance_to` in turn (a reset first
        where the sample asks for one); publishes the record of those that produced a
        state and returns the steps taken."""
        produced_ns, produced, steps = [], [], 0
        for k, t_ns in enumerate(times_ns):
            self._offer("activation", activation[k], slice(None), count=False)
            self._offer("length", length[k], slice(None), count=False)
            if resets[k] == 1.0:
                self._reset_state()
                self._model_time = None
            taken = self._advance_to(int(t_ns) * 1e-9)
            if taken is not None:
                steps += taken
                produced_ns.append(int(t_ns))
                # The guard's arrays change with the next sample: this sample's are copied.
                produced.append({k_: v.copy() for k_, v in self._columns().items()})
        if produced:
            columns = {name: np.stack([c[name] for c in produced]) for name in STATE_COLUMNS}
            self._publish_samples(np.asarray(produced_ns, dtype=np.int64), columns)
        return steps

    def _offer(self, quantity: str, values, index, count: bool = True) -> None:
        self._input_messages += count
        verdict = self._guard.offer(quantity, values, time.monotonic(), index)
        if verdict.reasons:
            self.get_logger().warning("; ".join(verdict.reasons), throttle_duration_sec=1.0)

    # ---- stepping ----------------------------------------------------------------------
    def _reset_state(self) -> None:
        """The equilibrium under the inputs the node holds (activation 0 and the
        reference length before any input arrived): where the muscle would settle."""
        a, length = self._guard.values["activation"], self._guard.values["length"]
        self._state = self._model.initial_state(a, length)
        self._outputs = self._model.outputs(self._state, length)

    def _advance(self, steps: int) -> None:
        a = self._guard.values["activation"]
        length = self._guard.values["length"]
        state = self._state
        for _ in range(steps):
            state = self._model.step(state, a, length, self._dt)
        outputs = self._model.outputs(state, length)
        finite = np.isfinite(state).all(axis=0)
        for name in FORCE_OUTPUTS.values():
            finite &= np.isfinite(outputs[name])
        if not finite.all():
            # Never publish a non-finite value: those muscles keep their last good state and forces.
            self._nonfinite_outputs += int((~finite).sum())
            state = np.where(finite, state, self._state)
            outputs = {k: np.where(finite, v, self._outputs[k]) for k, v in outputs.items()}
        self._state, self._outputs = state, outputs

    def _on_tick(self) -> None:
        if self._paused:
            return
        t0 = time.perf_counter()
        if self._intake is not None:
            self._intake.drain()
        self._advance(1)
        self._publish(self.get_clock().now().to_msg())
        self._stats.record(t0, time.perf_counter() - t0)

    def _on_clock(self, msg: ClockMsg) -> None:
        ns = stamp_ns(msg.clock.sec, msg.clock.nanosec)
        if ns is None:
            self._stamps.counts.invalid_stamps += 1
            self.get_logger().warning("/clock: not a time (negative seconds or nanoseconds >= 1e9); ignored",
                                      throttle_duration_sec=1.0)
            return
        if not self._stepped_by_inputs:
            self._step_to(msg.clock, ns)

    def _step_to(self, stamp, ns: int) -> None:
        """Sim-time mode (/clock): step from the model's time to `stamp` (`ns`,
        validated) and publish there."""
        t0 = time.perf_counter()
        steps = self._advance_to(ns * 1e-9)
        if steps is not None:
            self._publish(stamp)
            self._stats.record(t0, time.perf_counter() - t0, steps)

    def _advance_to(self, t: float) -> int | None:
        """Sim-time mode: step from the model's time to t [s] with the inputs held.
        Returns the steps taken, or None when there is no new state to publish (paused,
        or t is the model's time already). The first time of a timeline (after start,
        a reset or a restart) sets model time without stepping, and publishes."""
        if self._paused:
            self._model_time = None
            return None
        if self._model_time is None:
            self._model_time = t
            return 0
        steps = int(round((t - self._model_time) / self._dt))
        if steps < 0 or steps * self._dt > MAX_CATCH_UP_S:
            self._clock_rebases += 1
            self.get_logger().warning(
                f"model time jumped from {self._model_time:.6f} s to {t:.6f} s; re-based, not stepped",
                throttle_duration_sec=1.0)
            self._model_time = t
            return 0
        if steps == 0:
            return None
        self._advance(steps)
        self._model_time += steps * self._dt
        return steps

    def _columns(self) -> dict[str, np.ndarray]:
        cols = {"activation": self._guard.values["activation"], "length": self._guard.values["length"]}
        cols.update({col: self._outputs[out] for col, out in FORCE_OUTPUTS.items()})
        return cols

    def _publish_samples(self, times_ns: np.ndarray, columns: dict[str, np.ndarray]) -> None:
        """The records of several samples (times [ns], columns (K, N) each) in one
        message: a batch record (wfm_core.bags.records) on `states`; the last sample on the
        scalar topics and `state`."""
        last_ns = int(times_ns[-1])
        stamp = TimeMsg(sec=last_ns // 1_000_000_000, nanosec=last_ns % 1_000_000_000)
        if times_ns.size == 1:
            self._publish(stamp)
            return
        if self._aggregate_pub is not None:
            cols = dict(columns)
            cols[TIME_OFFSET] = ((times_ns - last_ns) * 1e-9)[:, None]
            self._aggregate_pub.publish(fill_state_record(self._batch_msg, stamp, cols, BATCH_COLUMNS))
        self._publish(stamp, include_aggregate=False)

    def _publish(self, stamp, include_aggregate: bool = True) -> None:
        cols = self._columns()
        for i, pubs in enumerate(self._scalar_pubs):
            for col, pub in pubs.items():  # `force` first: what a controller waits for
                pub.publish(Float64(data=float(cols[col][i])))
            row = {k: v[i:i + 1] for k, v in cols.items()}
            self._state_pubs[i].publish(fill_state_record(self._state_msgs[i], stamp, row))
        if include_aggregate and self._aggregate_pub is not None:
            self._aggregate_pub.publish(fill_state_record(self._aggregate_msg, stamp, cols))

    # ---- parameters and services ---------------------------------------------------------
    def _on_set_parameters(self, params: Sequence[Parameter]) -> SetParametersResult:
        for p in params:
            if p.name == "use_sim_time" and p.value != self._sim_time:
                # The stepping source (timer, inputs, /clock) and every stamp follow from
                # it at start; switching mid-run would leave them inconsistent.
                reason = (f"use_sim_time is fixed at start ({str(self._sim_time).lower()}): "
                          "restart the node with the value wanted")
                self.get_logger().warning(f"rejected: {reason}")
                return SetParametersResult(successful=False, reason=reason)
        changes = {p.name: p.value for p in params if p.name in self._physical}
        if not changes:
            for p in params:
                if p.name == "input_timeout_s":
                    self._guard.timeout_s = float(p.value)
            return SetParametersResult(successful=True)
        try:
            values = {k: float(v) for k, v in changes.items()}
            if not all(math.isfinite(v) for v in values.values()):
                raise ParameterFileError("values must be finite")
            pset = self._pset.with_values(**values)
            model = self._build_model(pset)
        except (ParameterFileError, ValueError, TypeError) as exc:
            reason = f"rejected, state untouched: {exc}"
            self.get_logger().warning(reason)
            return SetParametersResult(successful=False, reason=reason)
        # The state carries over: the new parameters act from the next step on.
        self._pset, self._model = pset, model
        self._guard.length_limits = tuple(np.full(self._n, x) for x in self._length_limits())
        for p in params:
            if p.name == "input_timeout_s":
                self._guard.timeout_s = float(p.value)
        return SetParametersResult(successful=True)

    def _on_reset(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        self._reset_state()
        self._stamps.reset()  # whatever stamp comes next starts afresh
        if self._sim_time:
            # A new timeline: the next stamped input or /clock sets model time and
            # carries the reset state's record.
            self._model_time = None
        elif not self._paused:
            self._publish(self.get_clock().now().to_msg())
        response.success = True
        response.message = f"reset {self._n} muscle(s) to the equilibrium under their current inputs"
        return response

    def _on_pause(self, request: SetBool.Request, response: SetBool.Response) -> SetBool.Response:
        self._paused = bool(request.data)
        response.success = True
        response.message = "paused" if self._paused else "stepping"
        return response

    def _outgoing(self):
        for pubs in self._scalar_pubs:
            yield from pubs.values()
        yield from self._state_pubs
        if self._aggregate_pub is not None:
            yield self._aggregate_pub

    def _check_subscriber_qos(self) -> int:
        """Subscribers of our topics whose QoS cannot match ours (they get nothing):
        those the graph lists on a topic but the publisher has not matched, at two checks
        running (discovery matches a new subscriber a moment after listing it). Each is
        warned about with the reason. QOS_CHECKS_PER_PERIOD topics per call, in turn, so
        thousands of per-muscle topics cost the timer a bounded time; returns the count
        over every topic checked so far."""
        publishers = list(self._outgoing())
        if not publishers:
            return 0
        start = self._qos_cursor % len(publishers)
        self._qos_cursor = start + QOS_CHECKS_PER_PERIOD
        for pub in (publishers + publishers)[start:start + min(QOS_CHECKS_PER_PERIOD, len(publishers))]:
            topic = pub.topic_name
            unmatched = max(0, self.count_subscribers(topic) - pub.get_subscription_count())
            confirmed = min(unmatched, self._unmatched.get(topic, 0))
            self._unmatched[topic] = unmatched
            self._incompatible[topic] = confirmed
            if confirmed:
                self._warn_incompatible(pub)
        return sum(self._incompatible.values())

    def _warn_incompatible(self, pub) -> None:
        """The rare path: which subscriber, and why (the graph's endpoint details)."""
        me = (self.get_name(), self.get_namespace())
        # Our own offer as the graph reports it: the graph spells defaults (deadline,
        # lease) as explicit infinities, and a profile must be compared to its like.
        offered = [i.qos_profile for i in self.get_publishers_info_by_topic(pub.topic_name)
                   if (i.node_name, i.node_namespace) == me]
        for info in self.get_subscriptions_info_by_topic(pub.topic_name):
            verdict, reason = qos_check_compatible(offered[0], info.qos_profile) if offered else (None, "")
            if verdict == QoSCompatibility.ERROR:
                self.get_logger().warning(
                    f"{pub.topic_name}: subscriber {info.node_namespace.rstrip('/')}/{info.node_name} requests "
                    f"incompatible QoS and gets nothing: {reason}", throttle_duration_sec=10.0)

    def _publish_diagnostics(self) -> None:
        now = time.monotonic()
        stale = self._guard.check_stale(now)
        ages = self._guard.ages(now)
        figures = self._stats.summary()
        counts = self._guard.counts.as_dict()
        counts.update(self._stamps.counts.as_dict())
        for topic in {*self._gaps.last, *(self._intake.topics if self._intake is not None else [])}:
            self._gaps.publishers(topic, self.count_publishers(topic))
        counts.update({"input_messages_taken": self._gaps.taken,
                       "input_messages_dropped_estimate": self._gaps.dropped,
                       "topics_with_several_publishers": len(self._gaps.several_publishers)})
        counts.update({"nonfinite_outputs": self._nonfinite_outputs, "malformed_messages": self._bad_messages,
                       "clock_rebases": self._clock_rebases,
                       "input_values_offered": self._input_messages,
                       "incompatible_subscribers": self._check_subscriber_qos()})
        status = DiagnosticStatus(name=f"{self.get_fully_qualified_name()}: muscle model",
                                  hardware_id=self._model.kind)
        problems = []
        if stale:
            problems.append(f"{stale} stale input(s)")
        if self._paused:
            problems.append("paused")
        if self._nonfinite_outputs:
            problems.append("non-finite outputs held")
        status.level = DiagnosticStatus.WARN if problems else DiagnosticStatus.OK
        status.message = ", ".join(problems) or "stepping"
        values = {
            "model": self._model.kind, "parameter_set": self._pset.source_path, "muscles": str(self._n),
            "nominal_rate_hz": f"{1 / self._dt:g}", "paused": str(self._paused).lower(),
            "input_age_max_s": f"{max(float(a.max()) for a in ages.values()):.6g}",
            "stale_inputs": str(stale),
        }
        values.update({k: f"{v:.6g}" for k, v in figures.items()})
        values.update({k: str(v) for k, v in counts.items()})
        status.values = [KeyValue(key=k, value=v) for k, v in values.items()]
        msg = DiagnosticArray(status=[status])
        msg.header.stamp = self.get_clock().now().to_msg()
        self._diag_pub.publish(msg)

    def destroy_node(self) -> None:
        intake = getattr(self, "_intake", None)
        if intake is not None:
            intake.destroy()
        super().destroy_node()

    # For tests and tools: what the node would publish now.
    def snapshot(self) -> dict[str, np.ndarray]:
        return {k: v.copy() for k, v in self._columns().items()}


def main(args: list[str] | None = None) -> int:
    """Console script and `ros2 run wfm_ros muscle_node` entry point."""
    return run_node("muscle_node", MuscleNode, args)


__all__ = ["MuscleNode", "main", "string_list_parameter"]

if __name__ == "__main__":
    sys.exit(main())
