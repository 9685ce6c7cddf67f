"""body_node: a MuJoCo (MyoSuite) body stepped in real time, moved by the forces a
muscle node computes for its muscle actuators.

    body_node --ros-args -p body:=myoelbow -p "muscles:=[BIClong, BICshort, BRA]"
    muscle_node --ros-args -p body:=myoelbow -p "muscles:=[BIClong, BICshort, BRA]" -p rate_hz:=500

Every MuJoCo timestep (a thread of its own on absolute deadlines, wfm_ros.stepping.ticker):

    take     the newest `muscle_states` (sensor_msgs/JointState from muscle_node: name =
             muscle, effort = total force [N]) and `actuator_controls` (JointState: name =
             actuator, position = its ctrl, for actuators our muscles do not drive: a
             prosthesis' motors, muscles left to MuJoCo)
    apply    each driven actuator's force along its tendon (wfm_core.bodies: the actuator
             made a plain force actuator), mj_step
    publish  `muscle_lengths` (JointState: name = muscle, position = musculotendon length
             [m], velocity [m/s], lengthening positive): what muscle_node takes as its
             lengths by name; and `joint_states` (name = each one-dof joint, position
             [rad or m], velocity, effort = the muscles' and actuators' torque or force on
             it [N m or N]), stamped with the body's time

The muscle node runs on its own timer, so the force a step applies was computed from
lengths one or two steps old: a loop over ROS, not the same-step coupling of `wfm body`
(wfm_core.bodies.mujoco_body). Until the first force arrives the body is held still
(`wait_for_forces`); a force older than `force_timeout_s` is reported stale on
/diagnostics and the last one is kept. `python -m wfm_ros.body_loop` runs the loop with
a controller (docs/bodies.md).

With `lockstep` the body keeps its own time instead, as fast as the muscles answer: it
publishes /clock and its lengths stamped with its time, waits for the `muscle_states`
stamped with that time (muscle_node with use_sim_time steps on the lengths' stamp and
answers at once), then applies those forces and steps. So each step's force is
computed from that step's lengths, as in `wfm body`, and the loop runs at whatever
multiple of real time the round trip allows. An answer not heard within
`response_timeout_s` is asked for again (the lengths re-sent) and counted on
/diagnostics; the body waits, held still, until one comes. With `exchange_every` k > 1
the body exchanges with the muscles every k steps and holds their forces over the k
steps (muscle_node steps k steps on the lengths it was sent): k times fewer round trips,
a force up to k steps old, as in the real-time loop. With `lockstep_commands` it
first publishes `joint_states` alone and waits for the `muscle_activation_commands`
stamped with that time (joint_controller stamps its command with the joint state's
stamp), then sends the lengths: the controller is in the loop at no body time. Without
it a controller's activations apply from the first step after they arrive, which at a
few times real time is several steps late.
"""

from __future__ import annotations

import array
import sys
import threading
import time
from collections.abc import Callable

import numpy as np
from builtin_interfaces.msg import Time as TimeMsg
from diagnostic_msgs.msg import DiagnosticArray
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import JointState

from wfm_ros.runtime.node_process import run_node
from wfm_ros.runtime.paths import resolve_config
from wfm_ros.runtime.qos import QOS, REPLAY_QOS, publisher
from wfm_ros.runtime.services import guard_services
from wfm_ros.runtime.settings import declare_once, descriptor, string_list_parameter, warn_unknown_parameters
from wfm_ros.runtime.throttle import Throttle
from wfm_ros.stepping.diagnostics import status_array
from wfm_ros.stepping.intake import Intake
from wfm_ros.stepping.stamps import stamp_ns
from wfm_ros.stepping.step_stats import StepStats
from wfm_ros.stepping.ticker import Ticker


class ForceInput:
    """The newest forces by muscle name, as an array in the body's muscle order."""

    def __init__(self, names: list[str], what: str, limit: float | None = None):
        self.limit = limit  # the largest magnitude taken (None: any finite value)
        self.index_of = {name: i for i, name in enumerate(names)}
        self.values = np.zeros(len(names))
        self.received_at: float | None = None
        self.stamp_ns: int | None = None  # the header stamp of the values kept (None: not a time)
        self.refused = 0
        self.what = what
        self._names: list[str] | None = None
        self._index: np.ndarray | None = None

    def take(self, names: list[str], values: np.ndarray, now_s: float, stamp_ns: int | None = None) -> str | None:
        """Keep the named values (None), or say why the message is refused."""
        if names != self._names:
            unknown = [n for n in names if n not in self.index_of]
            if not names or unknown or len(set(names)) != len(names) or len(names) != values.size:
                self.refused += 1
                return (f"{self.what}: " + (f"no {self.what.split('_')[0]} named {unknown[0][:40]!r}" if unknown
                                            else f"{len(names)} names and {values.size} values" if names
                                            else "no names") + "; message dropped")
            self._names, self._index = names, np.array([self.index_of[n] for n in names])
        elif values.size != len(names):
            self.refused += 1
            return f"{self.what}: {len(names)} names and {values.size} values; message dropped"
        if not np.all(np.isfinite(values)):
            self.refused += 1
            return f"{self.what}: a value that is not finite; message dropped"
        if self.limit is not None and np.any(np.abs(values) > self.limit):
            self.refused += 1
            return f"{self.what}: a value beyond {self.limit:.0e}, which MuJoCo would discard; message dropped"
        self.values[self._index] = values
        self.received_at = now_s
        self.stamp_ns = stamp_ns
        return None


class BodyNode(Node):
    def __init__(self, node_name: str = "body_node", **kwargs):
        super().__init__(node_name, **kwargs)
        try:
            self._start()
        except BaseException:
            self.destroy_node()  # a refused node leaves no half-made node in the graph (muscle_node too)
            raise

    def _start(self) -> None:
        self._declare_parameters()
        self._load_body()
        self._read_pacing()
        self._make_interfaces()
        self._start_stepping()

    def _declare_parameters(self) -> None:
        ro = {"read_only": True}
        declare_once(self, "body", "myoelbow", descriptor(
            "an MJCF file or MyoSuite model name (myoelbow, osl, ...)", **ro))
        declare_once(self, "muscles", Parameter.Type.STRING_ARRAY, descriptor(
            "the muscle actuators muscle_node drives (its `muscles`); unset: every one a model can take", **ro))
        declare_once(self, "initial_joints", Parameter.Type.STRING_ARRAY, descriptor(
            "one-dof joints to start away from the model's reference posture", **ro))
        declare_once(self, "initial_positions", Parameter.Type.DOUBLE_ARRAY, descriptor(
            "their positions [rad or m], one per name in initial_joints", **ro))
        declare_once(self, "keyframe", "", descriptor("start from this MJCF keyframe (empty: the reference posture)",
                                                      **ro))
        declare_once(self, "wait_for_forces", True, descriptor(
            "hold the body still (not stepping, publishing its lengths) until the first muscle forces arrive, "
            "so that it does not fall while muscle_node starts", **ro))
        declare_once(self, "force_timeout_s", 0.5, descriptor(
            "a muscle force older than this [s] is reported stale (the last one is kept)", lower=1e-3, upper=3600.0))
        declare_once(self, "diagnostics_period_s", 1.0, descriptor(
            "period of /diagnostics messages [s] (wall time)", lower=0.01, upper=3600.0, **ro))
        declare_once(self, "lockstep", False, descriptor(
            "keep the body's own time: publish /clock, and step as soon as muscle_node (use_sim_time) has "
            "answered each step's lengths, as fast as it answers; false: real time", **ro))
        declare_once(self, "lockstep_commands", False, descriptor(
            "lockstep: before sending a step's lengths, wait for muscle_activation_commands stamped with its "
            "time (a controller answering joint_states)", **ro))
        declare_once(self, "exchange_every", 1, descriptor(
            "lockstep: MuJoCo steps per exchange with the muscles, their forces held over them (1: every step "
            "from its own lengths)", lower=1, upper=1000, integer=True, **ro))
        declare_once(self, "response_timeout_s", 1.0, descriptor(
            "lockstep: a muscle answer not heard within this [s] is asked for again (wall time)",
            lower=1e-3, upper=3600.0, **ro))

    def _value(self, name: str):
        return self.get_parameter(name).value

    def _load_body(self) -> None:
        """The body, reset to its start, and the actuators: the muscles' (forces from
        muscle_states) and the others' (controls from actuator_controls)."""
        import mujoco

        from wfm_core.bodies.mujoco_body import MUJOCO_MAX_VALUE, MuJoCoBody

        value = self._value
        names = string_list_parameter(self, "muscles") or None
        body_name = value("body")
        # The muscles' models live in muscle_node: the body only turns their actuators into
        # force actuators.
        self.body = MuJoCoBody(resolve_config(body_name) if body_name.endswith(".xml") else body_name, None, None,
                               muscle_names=names, named="body")
        joints = string_list_parameter(self, "initial_joints")
        positions = list(self.get_parameter("initial_positions").value or []) if joints else []
        if len(positions) != len(joints):
            raise ValueError(f"initial_positions: {len(positions)} values for {len(joints)} initial_joints")
        self.body.reset(dict(zip(joints, (float(p) for p in positions))), keyframe=value("keyframe") or None)
        # Each step is one mj_step: forces are applied from ctrl, not from a muscle model.
        self.muscle_names = list(self.body.muscle_names)
        self.joint_names = list(self.body.joint_names())
        self._qpos = np.array([self.body.joint_address(j)[0] for j in self.joint_names], dtype=int)
        self._dof = np.array([self.body.joint_address(j)[1] for j in self.joint_names], dtype=int)
        m = self.body.mj_model
        self._others = [mujoco.mj_id2name(m, mujoco.mjtObj.mjOBJ_ACTUATOR, i) for i in range(m.nu)
                        if i not in set(self.body.actuators.tolist())]
        self.forces = ForceInput(self.muscle_names, "muscle_states", limit=MUJOCO_MAX_VALUE)
        self.controls = ForceInput(self._others, "actuator_controls") if self._others else None
        self._other_index = np.array([mujoco.mj_name2id(m, mujoco.mjtObj.mjOBJ_ACTUATOR, n) for n in self._others],
                                     dtype=int)

    def _read_pacing(self) -> None:
        """Real time or lockstep, and lockstep's settings."""
        value = self._value
        self._lock = threading.Lock()
        self.lockstep = bool(value("lockstep"))
        self.lockstep_commands = self.lockstep and bool(value("lockstep_commands"))
        self.exchange_every = int(value("exchange_every"))
        if not self.lockstep and (value("lockstep_commands") or self.exchange_every != 1):
            self.get_logger().warning("lockstep_commands and exchange_every apply in lockstep only "
                                      "(lockstep is false): ignored")
        self.command_stamp_ns: int | None = None  # lockstep_commands: the newest command's stamp
        self.response_timeout_s = float(value("response_timeout_s"))
        self._answered = threading.Condition()
        self.asked_again = 0  # lockstep: answers not heard in time, the lengths re-sent
        self.stepping_failure: BaseException | None = None  # lockstep: why stepping stopped

    def _make_interfaces(self) -> None:
        # In real time the tick takes the newest forces; in lockstep every answer counts.
        self.intake = Intake(self, polled=not self.lockstep)
        self.intake.subscribe(JointState, "muscle_states", self._on_forces, QOS)
        if self.controls is not None:
            self.intake.subscribe(JointState, "actuator_controls", self._on_controls, QOS)
        if self.lockstep_commands:  # their stamps pace the body; muscle_node takes the activations
            self.intake.subscribe(JointState, "muscle_activation_commands", self._on_command, QOS)
        self._lengths_pub = publisher(self, JointState, "muscle_lengths")
        self._joints_pub = publisher(self, JointState, "joint_states")
        self._clock_pub = self.create_publisher(ClockMsg, "/clock", REPLAY_QOS) if self.lockstep else None
        self._diag_pub = publisher(self, DiagnosticArray, "/diagnostics", 10)
        self._lengths_msg = JointState(name=self.muscle_names)
        self._joints_msg = JointState(name=self.joint_names)
        self.stats = StepStats(self.body.dt)
        self.refusals_said = 0
        self.instabilities = 0  # steps in which MuJoCo found the body unstable (InstabilityWatch)
        self.last_instability: str | None = None
        self._say_unstable = Throttle(self.get_logger().error)
        self._wait_for_forces = bool(self._value("wait_for_forces"))
        self.create_timer(self._value("diagnostics_period_s"), self._publish_diagnostics,
                          clock=Clock(clock_type=ClockType.STEADY_TIME))
        guard_services(self)
        warn_unknown_parameters(self)
        left = f"; left to MuJoCo: {', '.join(sorted(self.body.left_to_mujoco))}" if self.body.left_to_mujoco else ""
        pace = "in lockstep with muscle_node, driving /clock" if self.lockstep else "in real time"
        self.get_logger().info(f"{self.body.path.name}: {len(self.muscle_names)} muscles from muscle_states, "
                               f"{len(self.joint_names)} joints, {self.body.dt * 1e3:g} ms steps {pace}{left}")

    def _start_stepping(self) -> None:
        self._ticker: Ticker | None = None
        self._stepper: threading.Thread | None = None
        self._stopping = threading.Event()
        if self.lockstep:
            self._stepper = threading.Thread(target=self._run_lockstep, name=f"{self.get_name()}_lockstep",
                                             daemon=True)
            self._stepper.start()
        else:
            self._publish_state()
            self._ticker = Ticker(self.body.dt, self._on_tick, self._on_tick_failure, f"{self.get_name()}_tick")
            self._ticker.start()

    # ---- inputs -----------------------------------------------------------------------
    def _take(self, target: ForceInput, msg: JointState, values, stamp: int | None = None) -> None:
        values = np.frombuffer(values, dtype=float) if isinstance(values, array.array) else np.asarray(values, float)
        why = target.take(list(msg.name), values, time.monotonic(), stamp)
        if why and self.refusals_said < 10:  # a broken publisher is said a few times, then counted
            self.refusals_said += 1
            self.get_logger().warning(why)

    def _on_forces(self, msg: JointState) -> None:
        self._take(self.forces, msg, msg.effort, stamp_ns(msg.header.stamp.sec, msg.header.stamp.nanosec))
        if self.lockstep:
            with self._answered:
                self._answered.notify_all()

    def _on_command(self, msg: JointState) -> None:
        ns = stamp_ns(msg.header.stamp.sec, msg.header.stamp.nanosec)
        if ns is None:
            return  # not a time: it paces nothing
        with self._answered:
            self.command_stamp_ns = ns
            self._answered.notify_all()

    def _on_controls(self, msg: JointState) -> None:
        assert self.controls is not None
        self._take(self.controls, msg, msg.position)

    # ---- stepping ---------------------------------------------------------------------
    def _on_tick(self) -> None:
        start = time.perf_counter()
        self.intake.drain()
        if self.forces.received_at is None and self._wait_for_forces:
            self._publish_state()  # held still, its lengths out, until muscle_node answers
            return
        self._apply_and_step()
        self._publish_state()
        self.stats.record(start, time.perf_counter() - start)

    # ---- lockstep -----------------------------------------------------------------------
    def _run_lockstep(self) -> None:
        """The body's own time: publish it, wait for the muscles' answer to this step's
        lengths, apply it and step; until the node is destroyed."""
        assert self._clock_pub is not None
        try:
            while not self._stopping.is_set():
                stamp = self._body_stamp()
                ns = stamp_ns(stamp.sec, stamp.nanosec)
                self._clock_pub.publish(ClockMsg(clock=stamp))
                if self.lockstep_commands:
                    self._publish_state(stamp, lengths=False)
                    if not self._await(lambda: self.command_stamp_ns, ns, stamp, lengths=False):
                        return
                    self._publish_state(stamp, joints=False)
                else:
                    self._publish_state(stamp)
                if not self._await(lambda: self.forces.stamp_ns, ns, stamp, joints=False):
                    return
                for _ in range(self.exchange_every):  # the answer's forces held over the exchange
                    start = time.perf_counter()
                    self._apply_and_step()
                    self.stats.record(start, time.perf_counter() - start)
        except BaseException as exc:  # said once, kept for /diagnostics: the body stops, the node stays
            self.stepping_failure = exc
            self._on_tick_failure(exc)

    def _body_stamp(self) -> TimeMsg:
        """The body's time as a stamp, to the nanosecond."""
        ns = int(round(self.body.mj_data.time * 1e9))
        return TimeMsg(sec=ns // 1_000_000_000, nanosec=ns % 1_000_000_000)

    def _await(self, heard: Callable[[], int | None], want_ns: int | None, stamp: TimeMsg, *,
               lengths: bool = True, joints: bool = True) -> bool:
        """Wait until `heard()` (the newest answer's stamp) is `want_ns`, sending this
        step's lengths and/or joint states again every response_timeout_s; False when
        the node is stopping. Only an answer stamped with the step's own time counts: a
        late or stray one is waited past."""
        with self._answered:
            while not self._stopping.is_set():
                if want_ns is not None and heard() == want_ns:
                    return True
                if not self._answered.wait(self.response_timeout_s):
                    self.asked_again += 1  # lost, or a node (re)starting: ask again
                    self._publish_state(stamp, lengths=lengths, joints=joints)
        return False

    def _apply_and_step(self) -> None:
        import mujoco

        body, d = self.body, self.body.mj_data
        with self._lock:
            d.ctrl[body.actuators] = -self.forces.values  # MuJoCo pulls with negative force
            if self.controls is not None:
                d.ctrl[self._other_index] = self.controls.values
            mujoco.mj_step(body.mj_model, d)
            news = body.instability.news()
            if news is not None:  # MuJoCo discarded the controls or reset the body, and went on
                self.instabilities += 1
                self.last_instability = news
                self._say_unstable(news)

    def _publish_state(self, stamp: TimeMsg | None = None, *, lengths: bool = True, joints: bool = True) -> None:
        import mujoco

        body, d = self.body, self.body.mj_data
        mujoco.mj_fwdPosition(body.mj_model, d)  # lengths and moment arms at the new positions
        mujoco.mj_fwdVelocity(body.mj_model, d)
        stamp = self.get_clock().now().to_msg() if stamp is None else stamp
        if lengths:
            msg = self._lengths_msg
            msg.header.stamp = stamp
            msg.position = d.actuator_length[body.actuators].tolist()
            msg.velocity = d.actuator_velocity[body.actuators].tolist()
            self._lengths_pub.publish(msg)
        if joints:
            msg = self._joints_msg
            msg.header.stamp = stamp
            msg.position = d.qpos[self._qpos].tolist()
            msg.velocity = d.qvel[self._dof].tolist()
            msg.effort = d.qfrc_actuator[self._dof].tolist()
            self._joints_pub.publish(msg)

    def _on_tick_failure(self, exc: BaseException) -> None:
        if self.context.ok():
            self.get_logger().error(f"stepping stopped: {exc!r}")

    def _publish_diagnostics(self) -> None:
        age = None if self.forces.received_at is None else time.monotonic() - self.forces.received_at
        problems = []
        if age is None:
            problems.append("no muscle forces yet")
        elif age > self.get_parameter("force_timeout_s").value:
            problems.append(f"muscle forces stale ({age:.3g} s old)")
        failure = self._ticker.failure if self._ticker is not None else self.stepping_failure
        if failure is not None:
            problems.append(f"stepping stopped: {failure!r}")
        if self.asked_again:
            problems.append(f"muscle answers not heard within {self.response_timeout_s:g} s: "
                            f"{self.asked_again} (the lengths re-sent)")
        if (shortfall := self.stats.shortfall()) is not None:
            problems.append(shortfall)
        errors = [] if self.last_instability is None else [
            f"{self.instabilities} unstable step(s), the last: {self.last_instability}"]
        values = {"body_time_s": float(self.body.mj_data.time), "muscle_force_age_s": -1.0 if age is None else age,
                  "unstable_steps": self.instabilities,
                  "refused_messages": self.forces.refused + (self.controls.refused if self.controls else 0),
                  "ticks_skipped_after_stalls": 0 if self._ticker is None else self._ticker.skipped,
                  "lockstep": self.lockstep, "answers_asked_again": self.asked_again, **self.stats.summary()}
        self._diag_pub.publish(status_array(self.get_clock().now().to_msg(), f"{self.get_fully_qualified_name()}: body",
                                            self.body.path.name, problems, "stepping", values, errors))

    def destroy_node(self) -> None:
        # (either may be missing when the node refused to start)
        ticker, stepper = getattr(self, "_ticker", None), getattr(self, "_stepper", None)
        if ticker is not None:
            ticker.stop()  # the tick thread is joined before the node goes
        if stepper is not None:
            self._stopping.set()  # and the lockstep thread, woken from its wait
            with self._answered:
                self._answered.notify_all()
            stepper.join(timeout=5.0)
        if getattr(self, "intake", None) is not None:
            self.intake.destroy()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    """Console script and `ros2 run wfm_ros body_node` entry point."""
    return run_node("body_node", BodyNode, args, usage=__doc__)


__all__ = ["BodyNode", "main"]

if __name__ == "__main__":
    sys.exit(main())
