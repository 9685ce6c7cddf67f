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
that drives /clock gives the same numbers every time. Once a stamped input arrives it,
not /clock, steps the model to its stamp: a replay's `inputs_stamped`, or a body's
`muscle_lengths` (a body_node in lockstep), each answered at once with that stamp, so
inputs and time cannot race.

Timer stepping runs in a thread of its own on absolute deadlines (wfm_ros.stepping.ticker) and
publishes from there; the executor keeps the inputs, services and parameters.

Services: `~/reset` (std_srvs/Trigger) to the equilibrium under the inputs held (at
start: activation 0, length = reference_length), and in sim-time mode the next /clock
starts model time afresh; `~/pause` (std_srvs/SetBool: true pauses, false resumes).
Diagnostics on /diagnostics once per `diagnostics_period_s` (wall time).

The same node as a managed (lifecycle) node: wfm_ros.managed_muscle_node.
"""

from __future__ import annotations

import array
import sys
import threading
import time
from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING, Any

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from rcl_interfaces.msg import SetParametersResult
from rclpy.clock import Clock, ClockType
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import JointState, PointCloud2
from std_msgs.msg import Float64, Float64MultiArray
from std_srvs.srv import SetBool, Trigger

from wfm_core.bags.records import RecordError
from wfm_core.models import make_model
from wfm_core.models.base import MuscleModel
from wfm_core.parameters import ParameterFileError, ParameterSet, load_parameter_set
from wfm_ros.muscle.bank import MAX_CATCH_UP_S, MuscleBank
from wfm_ros.muscle.outputs import StatePublishers
from wfm_ros.runtime.messages import decode_stamped_inputs
from wfm_ros.runtime.node_process import orphaned, run_node
from wfm_ros.runtime.paths import resolve_config
from wfm_ros.runtime.qos import QOS, REPLAY_QOS, SubscriberQosCheck, publisher
from wfm_ros.runtime.services import guard_services
from wfm_ros.runtime.settings import (
    changed_parameter_set,
    declare_physical_parameters,
    declare_settings,
    warn_unknown_parameters,
)
from wfm_ros.runtime.throttle import Throttle
from wfm_ros.stepping.diagnostics import status_array
from wfm_ros.stepping.intake import Intake
from wfm_ros.stepping.stamps import ACCEPT, RESTART, StampGate, stamp_ns
from wfm_ros.stepping.step_stats import StepStats
from wfm_ros.stepping.ticker import Ticker
from wfm_ros.stepping.time_source import guard_time_source

# At a stop in sim time, the longest wait for subscribers to acknowledge the records [s]
# (a replay gives each process 20 s to stop).
RECORDS_DELIVERY_TIMEOUT_S = 5.0

# Per-muscle input topics are polled by the tick up to this many; beyond, each topic's
# messages are callbacks (polling thousands of empty topics a tick would cost more).
MAX_POLLED_SCALAR_TOPICS = 16


if TYPE_CHECKING:  # the node class it is mixed into, for the type checker alone
    from wfm_core.bodies.mujoco_body import BodyMuscle

    _NodeBase = Node
else:
    _NodeBase = object


class MuscleNodeCore(_NodeBase):
    """What the muscle node does, for a node class that mixes it in with rclpy's Node
    (MuscleNode) or LifecycleNode (wfm_ros.managed_muscle_node): `_configure` loads and
    checks the settings and the parameter set and makes the interfaces, `_activate`
    starts stepping, `_deactivate` stops it, `_clean_up` removes what `_configure` made."""

    _active = False
    _ticker: Ticker | None = None

    def _configure(self) -> None:
        guard_time_source(self)
        self._made_before = {id(entity) for _, entity in _entities(self)}
        self.settings = s = declare_settings(self)
        self._pset = load_parameter_set(resolve_config(s.parameter_set))
        self._body_muscles: tuple[Any, tuple[BodyMuscle, ...]] | None = None
        if s.body:
            self.settings = s = self._load_body(s)
        # The model's parameter list depends on the set's options (the WFM's CE law), so
        # the model is built first; only values given as node parameters rebuild it.
        model = self._build_model(self._pset)
        self._physical = declare_physical_parameters(self, self._pset, model.required_parameters)
        given = {k: self.get_parameter(k).value for k in self._physical}
        if any(value != self._pset.si(k) for k, value in given.items()):
            self._pset = self._pset.with_values(**given)
            model = self._build_model(self._pset)
        warn = Throttle(self.get_logger().warning)
        self.muscles = MuscleBank(model, len(s.muscle_names), 1.0 / s.rate_hz, s.input_timeout_s,
                                  time.monotonic(), warn)
        self.stats = StepStats(self.muscles.dt)
        # Stamped inputs: which stamps may step the model or become the next reference.
        self.stamps = StampGate(MAX_CATCH_UP_S if s.sim_time else s.max_stamp_lead_s)
        self.malformed_messages = 0  # aggregate messages of the wrong size or shape
        self._stepped_by_inputs = False  # sim time: stamped inputs, once seen, step the model
        self._qos_check = SubscriberQosCheck(self)
        # Each kind of refused message is said once a second at most (wfm_ros.runtime.throttle).
        self._say_malformed, self._say_refused, self._say_inactive = (Throttle(self.get_logger().warning)
                                                                      for _ in range(3))
        self._checked: tuple[ParameterSet, MuscleModel] | None = None  # a change checked, not yet applied
        # The tick thread, the services and the diagnostics timer share the muscles.
        self._lock = threading.Lock()
        self._make_interfaces()
        # Checked in on-set, applied in post-set (as ros2/demos does): a change is applied
        # only once every check of the request has passed.
        self.add_on_set_parameters_callback(self._check_parameters)
        self.add_post_set_parameters_callback(self._apply_parameters)
        guard_services(self)
        warn_unknown_parameters(self)
        self._configured_line = (f"{model.kind} ({self._pset.source_path}) x {self.muscles.n} muscle(s) at "
                                 f"{s.rate_hz:g} Hz, {'following /clock' if s.sim_time else 'real time'}")

    def _say_configured(self) -> None:
        self.get_logger().info(self._configured_line)

    def _activate(self) -> None:
        """Start stepping (timer stepping: the tick thread)."""
        self._active = True
        if self._ticker is not None:
            self._ticker.start()

    def _deactivate(self) -> None:
        """Stop stepping: the tick thread is stopped and joined; inputs are still taken."""
        self._active = False
        if self._ticker is not None:
            self._ticker.stop()

    def _clean_up(self) -> None:
        """Remove every interface `_configure` made, all of them or the ones it made
        before it failed (parameters stay declared)."""
        self._deactivate()
        before = self.__dict__.pop("_made_before", None)
        if before is None:
            return
        for callback, remove in ((self._check_parameters, self.remove_on_set_parameters_callback),
                                 (self._apply_parameters, self.remove_post_set_parameters_callback)):
            try:
                remove(callback)
            except ValueError:  # not added: configuration failed before
                pass
        for destroy, entity in _entities(self):
            if id(entity) not in before:
                destroy(entity)
        intake = self.__dict__.pop("intake", None)
        if intake is not None:
            intake.destroy()
        self._ticker = None

    def _build_model(self, pset: ParameterSet):
        s = self.settings
        if self._body_muscles is None:
            return make_model(s.model, pset, topology=s.topology)
        from wfm_core.bodies.mujoco_body import body_muscle_values

        reference, muscles = self._body_muscles
        model = make_model(s.model, pset, topology=s.topology, overrides=body_muscle_values(
            reference, muscles, s.model, pset, s.topology, s.body_passive))
        if model.can_push:
            self.get_logger().warning(
                f"{pset.name}: its series element is the WFM papers' spring, which pushes once the body shortens "
                "a muscle faster than its CE follows; a set with options.wfm_series_element: tendon (the "
                "product's default) never pushes")
        return model

    def _load_body(self, s):
        """The body's muscle actuators (`muscles`, or all it has that a model can drive),
        each muscle's parameters scaled to its own (wfm_core.bodies)."""
        import dataclasses

        from wfm_core.bodies.mujoco_body import body_muscles, load_body_model

        path, reference = load_body_model(resolve_config(s.body) if s.body.endswith(".xml") else s.body, "body")
        named = s.muscle_names if s.prefixes != [""] else None
        muscles, left = body_muscles(reference, path, named)
        self._body_muscles = (reference, muscles)
        if left:
            self.get_logger().info(f"left to MuJoCo (no architecture a model can take): {', '.join(sorted(left))}")
        names = [m.name for m in muscles]
        return dataclasses.replace(s, muscle_names=names, prefixes=[f"{n}/" for n in names])

    # ---- interfaces --------------------------------------------------------------------
    def _make_interfaces(self) -> None:
        s = self.settings
        # Timer stepping takes the newest input at each tick, and so does /clock in sim
        # time: a controller's inputs acknowledged before its clock message are in the
        # readers when the clock comes, though their callbacks might come after it (a
        # lockstep step then saw the last step's length). Input stepping, and in sim
        # time the stamped inputs that step the model, need every message
        # (wfm_ros.stepping.intake).
        self.intake = Intake(self, polled=not s.step_on_input)
        latest_wins = not s.sim_time
        self.outputs = StatePublishers(self, s)
        # QoS overrides (qos_overrides.<topic>.subscription.*) for every callback input but
        # thousands of per-muscle topics, which would each add three parameters.
        few = 2 * len(s.prefixes) <= MAX_POLLED_SCALAR_TOPICS
        if s.per_muscle_topics:
            for i, prefix in enumerate(s.prefixes):
                for q in ("activation", "length"):
                    self.intake.subscribe(Float64, prefix + q, self._scalar_callback(q, i), QOS, polled=few,
                                          overridable=few)
        if s.aggregate_topics:
            self.intake.subscribe(Float64MultiArray, "inputs", self._on_inputs, QOS, overridable=True)
            # By muscle name, as a body (wfm_ros.body_node) and a controller speak.
            self.intake.subscribe(JointState, "muscle_lengths", self._joint_state_input("length"), QOS,
                                  polled=latest_wins, overridable=True)
            self.intake.subscribe(JointState, "muscle_activation_commands", self._joint_state_input("activation"),
                                  QOS, polled=latest_wins, overridable=True)
            self.intake.subscribe(PointCloud2, "inputs_stamped", self._on_stamped_inputs,
                                  REPLAY_QOS if s.sim_time else QOS, polled=latest_wins, overridable=True)
        self._diag_pub = publisher(self, DiagnosticArray, "/diagnostics", 10)
        self.create_service(Trigger, "~/reset", self._on_reset)
        self.create_service(SetBool, "~/pause", self._on_pause)
        steady = Clock(clock_type=ClockType.STEADY_TIME)
        self.create_timer(s.diagnostics_period_s, self._publish_diagnostics, clock=steady)
        if s.sim_time:
            self.create_subscription(ClockMsg, "/clock", self._on_clock, QOS)
        elif not s.step_on_input:
            self._ticker = Ticker(self.muscles.dt, self._on_tick, self._on_tick_failure,
                                  f"{self.get_name()}_tick", priority=s.tick_priority)

    # ---- inputs ------------------------------------------------------------------------
    def _scalar_callback(self, quantity: str, index: int):
        steps = self.settings.step_on_input and quantity == "activation" and self.muscles.n == 1

        def callback(msg: Float64) -> None:
            self.muscles.offer(quantity, msg.data, index, time.monotonic())
            if steps:
                self._on_tick()
        return callback

    def _joint_state_input(self, quantity: str):
        """Inputs by muscle name: a JointState whose `position` holds each named muscle's
        length [m] or commanded activation [1]. Muscles it leaves out keep their inputs;
        a name the node has no muscle of is refused (the message is dropped, and said)."""
        index_of = {name: i for i, name in enumerate(self.settings.muscle_names)}
        topic = "muscle_lengths" if quantity == "length" else "muscle_activation_commands"
        cache: dict[str, object] = {"names": None, "index": None}
        steps = self.settings.step_on_input and quantity == "activation"
        stamped = self.settings.sim_time and quantity == "length"

        def callback(msg: JointState) -> None:
            names = list(msg.name)
            values = np.frombuffer(msg.position, dtype=float) if isinstance(msg.position, array.array) \
                else np.asarray(msg.position, dtype=float)
            if names != cache["names"]:
                unknown = [n for n in names if n not in index_of]
                if len(names) != values.size or unknown or len(set(names)) != len(names) or not names:
                    self.malformed_messages += 1
                    why = (f"no muscle named {unknown[0][:40]!r}" if unknown else
                           f"{len(names)} names and {values.size} positions" if len(names) != values.size else
                           "a muscle named twice" if names else "no names")
                    self._say_malformed(f"{topic}: {why}; message dropped")
                    return
                cache["names"], cache["index"] = names, np.array([index_of[n] for n in names])
            elif values.size != len(names):
                self.malformed_messages += 1
                self._say_malformed(f"{topic}: {len(names)} names and {values.size} positions; message dropped")
                return
            self.muscles.offer(quantity, values, cache["index"], time.monotonic())
            if steps:
                self._on_tick()
            elif stamped:
                self._step_to_stamp(msg.header.stamp, topic)
        return callback

    def _step_to_stamp(self, stamp, topic: str) -> None:
        """Sim time: a stamped input (a body's lengths) steps the model to its stamp and
        the state goes out at once with that stamp, what a body in lockstep waits for.
        A stamp already reached is answered again with the state there (the body asks
        again when an answer was lost); one the stamp gate refuses is dropped, and said."""
        ns = stamp_ns(stamp.sec, stamp.nanosec)
        verdict = self.stamps.sim_time(ns, self.get_clock().now().nanoseconds)
        if verdict not in (ACCEPT, RESTART) or ns is None:  # (a stamp that is not a time is refused)
            self._say_refused(f"{topic}: {verdict}; message dropped")
            return
        if not self._active:
            self._say_inactive(f"{topic}: the node is not active; message dropped")
            return
        self._stepped_by_inputs = True
        with self._lock:
            if verdict == RESTART:
                self.muscles.model_time = None  # a new timeline (the body was reset)
            t0 = time.perf_counter()
            steps = self.muscles.advance_to(ns * 1e-9)
            if self.muscles.paused:
                return
            self._publish(stamp)
            self.stats.record(t0, time.perf_counter() - t0, steps or 0)

    def _on_inputs(self, msg: Float64MultiArray) -> None:
        data = np.frombuffer(msg.data, dtype=float) if isinstance(msg.data, array.array) else np.asarray(msg.data)
        n = self.muscles.n
        if data.size != 2 * n:
            self.malformed_messages += 1
            self._say_malformed(f"inputs: {data.size} values, expected 2 x {n} (activation row, length row); "
                                "message dropped")
            return
        now = time.monotonic()
        self.muscles.offer("activation", data[:n], slice(None), now)
        self.muscles.offer("length", data[n:], slice(None), now)
        if self.settings.step_on_input:
            self._on_tick()

    def _on_stamped_inputs(self, msg: PointCloud2) -> None:
        """A replay's samples: the inputs from each sample's time on. In sim-time mode
        this message, not /clock, steps the model (to each sample's time in turn), so
        inputs and time cannot race; a row with `reset` = 1 first resets the muscles to
        the equilibrium under its inputs and starts model time at its sample. The
        records of the samples go out in one message (wfm_core.bags.records, batches)."""
        sim_time, muscles = self.settings.sim_time, self.muscles
        try:
            inputs = decode_stamped_inputs(msg, muscles.n, several_samples=sim_time)
        except RecordError as exc:
            self.malformed_messages += 1
            self._say_malformed(f"inputs_stamped: {exc}; message dropped")
            return
        ns = stamp_ns(msg.header.stamp.sec, msg.header.stamp.nanosec)
        # The first sample's time stands for the message: with the last's, a stamp at the
        # far end of a long batch would pass where its first sample would not.
        first_ns = None if ns is None else ns + int(round(inputs.offsets[0] * 1e9))
        now_ns = self.get_clock().now().nanoseconds
        verdict = (self.stamps.sim_time if sim_time else self.stamps.real_time)(
            first_ns if first_ns is not None and first_ns >= 0 else None, now_ns)
        if verdict not in (ACCEPT, RESTART):
            self._say_refused(f"inputs_stamped: {verdict}; message dropped")
            return
        if verdict == RESTART:
            # Sim time running backwards is a new timeline (a replay restarted): model
            # time starts again from this stamp.
            muscles.model_time = None
        now = time.monotonic()
        if not sim_time:
            muscles.offer("activation", inputs.activation[0], slice(None), now)
            muscles.offer("length", inputs.length[0], slice(None), now)
            return
        if not self._active:
            self._say_inactive("inputs_stamped: the node is not active; message dropped")
            return
        if ns is None:  # refused above: not a time
            return
        self._stepped_by_inputs = True
        self.stamps.last_ns = ns  # the last sample's time is the reference for the next message
        with self._lock:
            t0 = time.perf_counter()
            times_ns = ns + np.round(inputs.offsets * 1e9).astype(np.int64)
            steps, times_ns, columns = muscles.step_samples(times_ns, inputs.activation, inputs.length,
                                                            inputs.resets, now)
            if times_ns.size:
                self.outputs.publish_samples(times_ns, columns)
            self.stats.record(t0, time.perf_counter() - t0, steps)

    # ---- stepping ----------------------------------------------------------------------
    def _on_tick(self) -> None:
        with self._lock:
            if self.muscles.paused or not self._active:
                return
            # Stamped when the inputs are taken: the time the sample stands for, and
            # free of the variation in how long the step and the messages take.
            stamp = self.get_clock().now().to_msg()
            t0 = time.perf_counter()
            self.intake.drain()
            self.muscles.advance(1)
            self._publish(stamp)
            self.stats.record(t0, time.perf_counter() - t0)

    def _on_tick_failure(self, exc: BaseException) -> None:
        if self.context.ok():  # not a shutdown under way: say why stepping stopped
            self.get_logger().error(f"stepping stopped: {exc!r}")

    def _on_clock(self, msg: ClockMsg) -> None:
        ns = stamp_ns(msg.clock.sec, msg.clock.nanosec)
        if ns is None:
            self.stamps.counts.invalid_stamps += 1
            self._say_refused("/clock: not a time (negative seconds or nanoseconds >= 1e9); ignored")
            return
        if self._stepped_by_inputs or not self._active:
            return
        with self._lock:
            t0 = time.perf_counter()
            self.intake.drain()
            steps = self.muscles.advance_to(ns * 1e-9)
            if steps is not None:
                self._publish(msg.clock)
                self.stats.record(t0, time.perf_counter() - t0, steps)

    # ---- outputs -----------------------------------------------------------------------
    def _publish(self, stamp) -> None:
        self.outputs.publish(stamp, self.muscles.columns())

    def _publish_diagnostics(self) -> None:
        now, gaps = time.monotonic(), self.intake.gaps
        self.intake.count_publishers()
        with self._lock:
            problems, figures = self.muscles.health(now)
        if not self._active:
            problems.append("inactive")
        if self._ticker is not None and self._ticker.failure is not None:
            problems.append(f"stepping stopped: {self._ticker.failure!r}")
        if self._ticker is not None and (shortfall := self.stats.shortfall()) is not None:
            problems.append(shortfall)  # real time: model time falls behind the wall clock
        if self._ticker is not None and self._ticker.priority_refused is not None:
            problems.append(f"tick_priority {self._ticker.priority} refused ({self._ticker.priority_refused})")
        values: dict[str, str | float | int] = {
            "parameter_set": self._pset.source_path, "nominal_rate_hz": f"{self.settings.rate_hz:g}", **figures,
            **self.stats.summary(), **self.stamps.counts.as_dict(),
            "ticks_skipped_after_stalls": self._ticker.skipped if self._ticker is not None else 0,
            "input_messages_taken": gaps.taken, "input_messages_dropped_estimate": gaps.dropped,
            "topics_with_several_publishers": len(gaps.several_publishers),
            "malformed_messages": self.malformed_messages,
            "incompatible_subscribers": self._qos_check.check(self.outputs.all()),
        }
        self._diag_pub.publish(status_array(
            self.get_clock().now().to_msg(), f"{self.get_fully_qualified_name()}: muscle model",
            self.muscles.model.kind, problems, "stepping", values))

    # ---- parameters and services ---------------------------------------------------------
    def _check_parameters(self, params: Sequence[Parameter]) -> SetParametersResult:
        """Refuse, with the reason, a change that cannot apply: out of bounds, not finite,
        a model that does not build, use_sim_time switched. Changes nothing."""
        self._checked = None
        try:
            pset = changed_parameter_set(self._pset, params, self._physical, self.settings.sim_time)
            if pset is not None:
                self._checked = (pset, self._build_model(pset))
        except (ParameterFileError, ValueError, TypeError) as exc:
            reason = f"rejected, state untouched: {exc}"
            self.get_logger().warning(reason)
            return SetParametersResult(successful=False, reason=reason)
        return SetParametersResult(successful=True)

    def _apply_parameters(self, params: Sequence[Parameter]) -> None:
        """The accepted change (the set and model `_check_parameters` built): new physical
        values act from the next step on (the state carries over); a new input timeout
        from the next check."""
        if self._checked is not None:
            self._pset, model = self._checked
            self._checked = None
            with self._lock:
                self.muscles.replace_model(model)
        for p in params:
            if p.name == "input_timeout_s":
                self.muscles.guard.timeout_s = float(p.value)

    def _on_reset(self, request: Trigger.Request, response: Trigger.Response) -> Trigger.Response:
        with self._lock:
            self.muscles.reset()
            self.stamps.reset()  # whatever stamp comes next starts afresh
            if self.settings.sim_time:
                # A new timeline: the next stamped input or /clock sets model time and
                # carries the reset state's record.
                self.muscles.model_time = None
            elif self._active and not self.muscles.paused:
                self._publish(self.get_clock().now().to_msg())
        response.success = True
        response.message = f"reset {self.muscles.n} muscle(s) to the equilibrium under their current inputs"
        return response

    def set_paused(self, paused: bool) -> None:
        """Pause or resume stepping; once this returns no step is under way or follows."""
        with self._lock:
            self.muscles.paused = paused

    def _on_pause(self, request: SetBool.Request, response: SetBool.Response) -> SetBool.Response:
        self.set_paused(bool(request.data))
        response.success = True
        response.message = "paused" if self.muscles.paused else "stepping"
        return response

    def destroy_node(self) -> None:
        self._clean_up()  # the tick thread is joined before the node goes
        super().destroy_node()

    def deliver_records(self, timeout_s: float = RECORDS_DELIVERY_TIMEOUT_S) -> bool:
        """At a stop, in sim time: wait until every subscriber (a recorder behind the
        replay) has acknowledged every record published, for timeout_s [s] at most, so
        that no record dies with the process. Returns whether all were; says so if not."""
        if not (self.settings.sim_time and getattr(self, "outputs", None) is not None) or orphaned():
            return True  # orphaned: the replay died, its recorder is stopping too; no one waits for these
        deadline = time.monotonic() + timeout_s
        for pub in self.outputs.all():
            left = max(0.0, deadline - time.monotonic())
            if not pub.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9))):
                self.get_logger().warning(f"{pub.topic_name}: records not acknowledged by every subscriber within "
                                          f"{timeout_s:g} s of the stop; a recorder may miss the last of them")
                return False
        return True

    def snapshot(self) -> dict[str, np.ndarray]:
        """For tests and tools: a copy of what the node would publish now."""
        with self._lock:
            return {k: v.copy() for k, v in self.muscles.columns().items()}


class MuscleNode(MuscleNodeCore, Node):
    """The muscle node, configured and stepping from construction on."""

    def __init__(self, node_name: str = "muscle_node", **kwargs):
        Node.__init__(self, node_name, **kwargs)
        try:
            self._configure()
            self._activate()
        except BaseException:
            # A node that refused to start leaves nothing behind: a half-made node would
            # stay in the graph of a process that goes on (or retries), under the name
            # the next one takes.
            self.destroy_node()
            raise
        # Said once stepping has started: a process's first rclpy log call costs tens of
        # milliseconds (rclpy finds its caller through inspect, which first maps every
        # loaded module; docs/performance.md, "Start-up"), time the first force need not
        # wait for.
        self._say_configured()


def _entities(node: Node) -> list[tuple[Callable[[Any], Any], Any]]:
    """(destroy function, entity) of each publisher, subscription, service and timer of
    `node`, for removing what one configuration made."""
    return [(destroy, entity) for entities, destroy in (
        (node.publishers, node.destroy_publisher), (node.subscriptions, node.destroy_subscription),
        (node.services, node.destroy_service), (node.timers, node.destroy_timer)) for entity in entities]


def main(args: list[str] | None = None) -> int:
    """Console script and `ros2 run wfm_ros muscle_node` entry point."""
    return run_node("muscle_node", MuscleNode, args, on_stop=lambda node: node.deliver_records(), usage=__doc__)


__all__ = ["MuscleNode", "MuscleNodeCore", "main"]

if __name__ == "__main__":
    sys.exit(main())
