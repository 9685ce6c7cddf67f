"""ramp_protocol_node: replays a protocol file (config/protocols/) to one or more muscles.

Trial after trial it publishes `activation` [1] and `length` [m] (per muscle, under each
muscle's name when `muscles` is set, or as one aggregate `inputs` message) at the
protocol's sample rate, and marks each trial's start and end on `/trial_marker`
(std_msgs/String, JSON: event, trial, kind, speed_mm_s, time_s, duration_s, protocol,
source) so a recording can be cut into trials without guessing. Lengths are the
protocol's length changes added to `reference_length` of the parameter set.

Modes:
  real time (default)   samples on the wall clock, the muscle node's timer steps.
  drive_clock:=true     the node publishes /clock itself (muscle node with
                        use_sim_time:=true). The samples go out `samples_per_message`
                        at a time (default 100, 0.1 s at 1 kHz) as one stamped
                        `inputs_stamped` batch record (wfm_core.bags.records: activation,
                        length per muscle and sample, each sample's time; the muscle
                        node steps through them in turn), then the clock at the batch's
                        last sample. With `lockstep_topic` (default `states`) at most
                        `messages_in_flight` batches (default 4) go out before the
                        muscle's record of the oldest has come back. Many times faster
                        than real time, and the same numbers every run.
Each trial starts from the equilibrium at its own initial length, as each trial of the
experiment started from rest (minutes apart): in sim time the trial's first sample
carries `reset` = 1 (the muscle node resets under its inputs, atomically with them); in
real time the node calls the muscle node's reset service (`reset_service`) after
publishing the trial's first inputs. The protocol file is validated before anything is
published. In lockstep, a muscle node that stops answering (`response_timeout_s`) is
marked as a `gap` on /trial_marker and waited for (a restart) up to `start_timeout_s`.
The node exits 0 when the protocol has been replayed, 1 if the muscle node did not come
back, 2 on a bad protocol.
"""

from __future__ import annotations

import array
import json
import sys
import threading
import time
from collections import deque

import numpy as np
import rclpy
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.time import Time
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Float64, Float64MultiArray, String
from std_srvs.srv import Trigger

from wfm_core.bags.records import INPUT_COLUMNS, RESET, TIME_OFFSET
from wfm_core.driver import sample_count, trial_inputs
from wfm_core.parameters import load_parameter_set
from wfm_core.protocols import Trial, load_protocol
from wfm_ros.runtime.messages import MAX_SAMPLES_PER_MESSAGE, fill_state_record, new_state_record
from wfm_ros.runtime.node_process import run_node
from wfm_ros.runtime.paths import resolve_config
from wfm_ros.runtime.qos import QOS, REPLAY_QOS
from wfm_ros.runtime.services import call, guard_services
from wfm_ros.runtime.settings import (
    DEFAULT_PARAMETER_SET,
    declare_once,
    descriptor,
    string_list_parameter,
    warn_unknown_parameters,
)

MARKER_TOPIC = "/trial_marker"
PEERS_SETTLE_S = 0.2  # how long the peers must stay connected before a replay starts [s]
BATCH_INPUT_COLUMNS = (*INPUT_COLUMNS, TIME_OFFSET, RESET)
RESPONSE_TIMEOUT_S = 10.0
FINAL_ACK_TIMEOUT = Duration(seconds=5.0)


class ReplayFailed(RuntimeError):
    pass


class RampProtocolNode(Node):
    def __init__(self, **kwargs):
        super().__init__("ramp_protocol_node", **kwargs)
        guard_services(self)  # the parameter services answer any request (wfm_ros.runtime.services)
        self._declare_parameters()
        warn_unknown_parameters(self)
        # Everything is validated before a publisher exists.
        self._read_protocol()
        self._make_interfaces()
        self.exit_code = 0
        self._worker = threading.Thread(target=self._run, daemon=True)
        self._worker.start()

    def _declare_parameters(self) -> None:
        ro = {"read_only": True}

        def declare(name: str, value, d) -> None:
            declare_once(self, name, value, d)

        declare("protocol", "protocols/herzog_leonard_2002_fig7.yaml", descriptor(
            "protocol YAML: a path, or one relative to the package's config/ directory", **ro))
        declare("parameter_set", DEFAULT_PARAMETER_SET, descriptor(
            "parameter set YAML whose reference_length [m] anchors the protocol's length changes "
            "(the muscle node's own)", **ro))
        declare("trials", rclpy.Parameter.Type.STRING_ARRAY, descriptor(
            "trial ids to replay, in order; unset: every trial of the protocol", **ro))
        declare("muscles", rclpy.Parameter.Type.STRING_ARRAY, descriptor(
            "muscle names (topics under each name, as the muscle node's); unset: the plain topic names", **ro))
        declare("aggregate_inputs", False, descriptor(
            "real time: one Float64MultiArray on `inputs` instead of per-muscle topics", **ro))
        declare("drive_clock", False, descriptor(
            "publish /clock and stamped input batches (muscle node with use_sim_time): a deterministic "
            "replay faster than real time", **ro))
        declare("lockstep_topic", "states", descriptor(
            "sim time: the muscle node's record topic whose answers pace the replay; empty: no lockstep", **ro))
        declare("reset_between_trials", True, descriptor(
            "each trial starts from the equilibrium at its initial length", **ro))
        declare("reset_service", "/muscle_node/reset", descriptor(
            "real time: the muscle node's reset service (std_srvs/Trigger)", **ro))
        declare("expected_subscribers", 1, descriptor(
            "subscribers each input topic must have before the replay starts: 1 (the muscle node), 2 with a "
            "recorder (which then must also hear the markers and records)", lower=1, upper=1000, integer=True, **ro))
        declare("start_timeout_s", 30.0, descriptor(
            "how long to wait for those subscribers [s] (and for a restarted muscle node)",
            lower=0.1, upper=86400.0, **ro))
        declare("response_timeout_s", 5.0, descriptor(
            "lockstep: no record for this long [s] is a gap, marked on /trial_marker", lower=0.01, upper=3600.0, **ro))
        declare("samples_per_message", 100, descriptor(
            "sim time: samples in one inputs_stamped batch", lower=1, upper=MAX_SAMPLES_PER_MESSAGE, integer=True,
            **ro))
        declare("messages_in_flight", 4, descriptor(
            "lockstep: batches sent before the oldest is answered", lower=1, upper=1000, integer=True, **ro))

    def _read_protocol(self) -> None:
        """The protocol, its trials to replay, the reference length and the batching."""
        self.protocol = load_protocol(resolve_config(self.get_parameter("protocol").value))
        wanted = string_list_parameter(self, "trials")
        self.trials: list[Trial] = [self.protocol.trial(t) for t in wanted] if wanted else list(self.protocol.trials)
        self.reference_length = load_parameter_set(
            resolve_config(self.get_parameter("parameter_set").value)).si("reference_length")
        self.dt_ns = int(round(1e9 / self.protocol.sample_rate))
        self.drive_clock = bool(self.get_parameter("drive_clock").value)
        self.aggregate = bool(self.get_parameter("aggregate_inputs").value)
        self.batch = int(self.get_parameter("samples_per_message").value)
        self.window = int(self.get_parameter("messages_in_flight").value)
        if self.batch < 1 or self.window < 1:
            raise ValueError("samples_per_message and messages_in_flight must be at least 1")

    def _make_interfaces(self) -> None:
        names = string_list_parameter(self, "muscles")
        self.n_muscles = max(1, len(names))
        prefixes = [f"{n}/" for n in names] if names else [""]
        if self.drive_clock:
            # One stamped message per sample: the muscle node steps to its stamp, so the
            # inputs and the time they hold from travel together and cannot race.
            self.input_pubs = [self.create_publisher(PointCloud2, "inputs_stamped", REPLAY_QOS)]
            self._input_msg = new_state_record(self.get_fully_qualified_name(), BATCH_INPUT_COLUMNS)
        elif self.aggregate:
            self.input_pubs = [self.create_publisher(Float64MultiArray, "inputs", QOS)]
        else:
            self.input_pubs = [self.create_publisher(Float64, p + q, QOS) for p in prefixes
                               for q in ("activation", "length")]
        self._in_flight: deque[tuple[int, tuple]] = deque()  # (last stamp [ns], batch) not yet answered
        self._resent = 0  # batches in flight that were resent after a gap
        self.marker_pub = self.create_publisher(String, MARKER_TOPIC, REPLAY_QOS)
        self.clock_pub = self.create_publisher(ClockMsg, "/clock", REPLAY_QOS) if self.drive_clock else None
        self.reset_client = (self.create_client(Trigger, self.get_parameter("reset_service").value)
                             if self.get_parameter("reset_between_trials").value else None)
        lockstep = self.get_parameter("lockstep_topic").value if self.drive_clock else ""
        self._latest_stamp_ns = -1
        self._stamp_cv = threading.Condition()
        self.lockstep_sub = (self.create_subscription(PointCloud2, lockstep, self._on_record, REPLAY_QOS)
                             if lockstep else None)

    # ---- the replay (worker thread; the executor keeps spinning the node) ------------------
    def _run(self) -> None:
        try:
            self._wait_for_peers()
            t_ns = 0
            for i, trial in enumerate(self.trials):
                rest_s = self.protocol.rest_between_trials if i else 0.0
                t_ns = self._replay(trial, t_ns + int(round(rest_s * 1e9)), rest_s)
            # Reliable delivery of the last messages (the final `end` marker above all)
            # before the process goes: a writer destroyed early takes them with it.
            for pub in (self.marker_pub, *self.input_pubs, *([self.clock_pub] if self.clock_pub else [])):
                pub.wait_for_all_acked(FINAL_ACK_TIMEOUT)
            self.get_logger().info(f"protocol {self.protocol.name}: {len(self.trials)} trial(s) replayed")
        except ReplayFailed as exc:
            self.get_logger().error(str(exc))
            self.exit_code = 1
        except Exception as exc:  # noqa: BLE001 - report, then stop the process
            self.get_logger().error(f"replay failed: {exc.__class__.__name__}: {exc}")
            self.exit_code = 1
        finally:
            rclpy.try_shutdown(context=self.context)

    def _wait_for_peers(self) -> None:
        need = int(self.get_parameter("expected_subscribers").value)
        deadline = time.monotonic() + self.get_parameter("start_timeout_s").value
        # Inputs and clock: the muscle node (+ a recorder). Markers: the recorder only.
        pubs = [*self.input_pubs] + ([self.clock_pub] if self.clock_pub else [])

        def ready() -> bool:
            if any(p.get_subscription_count() < need for p in pubs):
                return False
            if self.marker_pub.get_subscription_count() < need - 1:
                return False
            if self.lockstep_sub is not None and self.count_publishers(self.lockstep_sub.topic_name) < 1:
                return False
            if self.lockstep_sub is not None and self.count_subscribers(self.lockstep_sub.topic_name) < need:
                return False  # the recorder listens to the records too
            return self.reset_client is None or self.reset_client.service_is_ready()

        # The graph lists a recorder's subscription a moment before the muscle node's
        # writer has matched it, and what is published in between never reaches the
        # recorder (a fresh-clone run lost a first trial's first 500 samples so): the
        # peers must stay ready for PEERS_SETTLE_S before the first sample goes out.
        ready_since = None
        while ready_since is None or time.monotonic() - ready_since < PEERS_SETTLE_S:
            if time.monotonic() > deadline:
                raise ReplayFailed("timed out waiting for the muscle node (and recorder) to connect")
            if not ready():
                ready_since = None
            elif ready_since is None:
                ready_since = time.monotonic()
            time.sleep(0.01)

    def _replay(self, trial: Trial, t0_ns: int, rest_s: float) -> int:
        """One trial from sim time t0_ns (or now, in real time); returns its end [ns]."""
        t, activation, length, _v = trial_inputs(trial, self.reference_length, self.dt_ns * 1e-9)
        self.get_logger().info(f"trial {trial.id} ({trial.kind}, {trial.stretch_speed * 1e3:g} mm/s, "
                               f"{trial.duration:g} s, {len(t)} samples)")
        end_ns = t0_ns + (len(t) - 1) * self.dt_ns
        if self.drive_clock:
            self._marker("start", trial, t0_ns)
            reset = bool(self.get_parameter("reset_between_trials").value)
            for first in range(0, len(t), self.batch):
                rows = slice(first, min(first + self.batch, len(t)))
                stamps = t0_ns + np.arange(rows.start, rows.stop, dtype=np.int64) * self.dt_ns
                self._send_batch(trial, (activation[rows], length[rows], stamps, reset and first == 0))
            while self._in_flight:
                self._await_oldest(trial)
            self._marker("end", trial, end_ns)
            return end_ns
        # Real time: the rest waited out at the trial's first inputs, then a reset to
        # the equilibrium under them, then the samples on the wall clock.
        self._publish_sample(activation[0], length[0])
        time.sleep(rest_s)
        if self.reset_client is not None:
            response = call(self.reset_client, Trigger.Request(), RESPONSE_TIMEOUT_S)
            if response is None or not response.success:
                raise ReplayFailed(f"trial {trial.id}: reset service did not answer")
        self._marker("start", trial, t0_ns)
        start_wall = time.perf_counter()
        for k in range(1, len(t)):
            self._publish_sample(activation[k], length[k])
            delay = start_wall + t[k] - time.perf_counter()
            if delay > 0:
                time.sleep(delay)
        self._marker("end", trial, end_ns)
        return end_ns

    def _send_batch(self, trial: Trial, batch: tuple) -> None:
        """Publish one batch of samples (activation, length, stamps [ns], reset first)
        and the clock at its last sample, once fewer than `messages_in_flight` batches
        await the muscle's answer."""
        while len(self._in_flight) >= self.window:
            self._await_oldest(trial)
        self._publish_batch(*batch)
        self._in_flight.append((int(batch[2][-1]), batch))

    def _await_oldest(self, trial: Trial) -> None:
        """Wait for the muscle's record of the oldest batch in flight. A muscle node that
        stops answering is a gap: marked on /trial_marker, then the replay waits for the
        node to come back (a restart) and sends every unanswered batch again."""
        end_ns, _batch = self._in_flight[0]
        # Batches resent together after a gap get the restarted node's start-up time,
        # not the usual response time: one outage is one gap.
        timeout = self.get_parameter("start_timeout_s" if self._resent else "response_timeout_s").value
        if self._wait_for_record(end_ns, timeout):
            self._in_flight.popleft()
            self._resent = max(0, self._resent - 1)
            return
        self._marker("gap", trial, end_ns)
        self.get_logger().warning(f"trial {trial.id}: no muscle record for t = {end_ns * 1e-9:.3f} s; "
                                  "marked a gap, waiting for the muscle node to come back")
        deadline = time.monotonic() + self.get_parameter("start_timeout_s").value
        while time.monotonic() < deadline:
            for _, batch in self._in_flight:
                self._publish_batch(*batch)
            if self._wait_for_record(end_ns, 0.5):
                self.get_logger().info(f"trial {trial.id}: muscle node back at t = {end_ns * 1e-9:.3f} s")
                self._in_flight.popleft()
                self._resent = len(self._in_flight)
                return
        raise ReplayFailed(f"trial {trial.id}: muscle node did not come back within "
                           f"{self.get_parameter('start_timeout_s').value:g} s")

    def _publish_batch(self, activation: np.ndarray, length: np.ndarray, stamps_ns: np.ndarray,
                       reset_first: bool) -> None:
        n = self.n_muscles
        reset = np.zeros((stamps_ns.size, 1))
        reset[0] = 1.0 if reset_first else 0.0
        cols = {"activation": np.repeat(activation[:, None], n, axis=1),
                "length": np.repeat(length[:, None], n, axis=1),
                TIME_OFFSET: (stamps_ns - stamps_ns[-1])[:, None] * 1e-9, RESET: reset}
        last = int(stamps_ns[-1])
        stamp = Time(seconds=last // 10**9, nanoseconds=last % 10**9).to_msg()
        self.input_pubs[0].publish(fill_state_record(self._input_msg, stamp, cols, BATCH_INPUT_COLUMNS))
        self._publish_clock(last)

    def _publish_sample(self, activation: float, length: float) -> None:
        """Real time: one sample on the aggregate or the per-muscle topics."""
        if self.aggregate:
            data = array.array("d", np.concatenate([np.full(self.n_muscles, activation),
                                                    np.full(self.n_muscles, length)]).tobytes())
            self.input_pubs[0].publish(Float64MultiArray(data=data))
        else:
            for i, pub in enumerate(self.input_pubs):
                pub.publish(Float64(data=float(activation if i % 2 == 0 else length)))

    def _publish_clock(self, t_ns: int) -> None:
        if self.clock_pub is None:
            return
        msg = ClockMsg()
        msg.clock.sec, msg.clock.nanosec = divmod(t_ns, 10**9)
        self.clock_pub.publish(msg)

    def _on_record(self, msg: PointCloud2) -> None:
        with self._stamp_cv:
            self._latest_stamp_ns = msg.header.stamp.sec * 10**9 + msg.header.stamp.nanosec
            self._stamp_cv.notify_all()

    def _wait_for_record(self, stamp_ns: int, timeout_s: float) -> bool:
        """True once the muscle's record for `stamp_ns` arrived (always without lockstep)."""
        if self.lockstep_sub is None:
            return True
        with self._stamp_cv:
            return self._stamp_cv.wait_for(lambda: self._latest_stamp_ns >= stamp_ns, timeout_s)

    def _marker(self, event: str, trial: Trial, t_ns: int) -> None:
        now_ns = t_ns if self.drive_clock else self.get_clock().now().nanoseconds
        doc = {"event": event, "trial": trial.id, "kind": trial.kind,
               "speed_mm_s": round(trial.stretch_speed * 1e3, 6), "time_s": now_ns * 1e-9,
               "duration_s": trial.duration, "protocol": self.protocol.name, "source": self.protocol.source,
               # What a whole recording of the trial holds (wfm_core.bags.score).
               "samples": sample_count(trial.duration, self.dt_ns * 1e-9, trial.id)}
        self.marker_pub.publish(String(data=json.dumps(doc)))


def main(args: list[str] | None = None) -> int:
    return run_node("ramp_protocol_node", RampProtocolNode, args, usage=__doc__)


if __name__ == "__main__":
    sys.exit(main())
