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
                        use_sim_time:=true). Each sample goes out as one stamped
                        `inputs_stamped` record (activation, length per muscle; the
                        muscle node steps to its stamp), then the clock; with
                        `lockstep_topic` (default `states`) it waits for the muscle's
                        record of that instant before the next sample. Faster than real
                        time, and the same numbers every run.
Between trials it calls the muscle node's reset service (`reset_service`) after
publishing the trial's first inputs, so each trial starts from the equilibrium at its
own initial length, as each trial of the experiment started from rest (minutes apart).
The protocol file is validated before anything is published. In lockstep, a muscle node
that stops answering (`response_timeout_s`) is marked as a `gap` on /trial_marker and
waited for (a restart) up to `start_timeout_s`. The node exits 0 when the protocol has
been replayed, 1 if the muscle node did not come back, 2 on a bad protocol.
"""

from __future__ import annotations

import array
import json
import sys
import threading
import time

import numpy as np
import rclpy
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.time import Time
from rosgraph_msgs.msg import Clock as ClockMsg
from sensor_msgs.msg import PointCloud2
from std_msgs.msg import Float64, Float64MultiArray, String
from std_srvs.srv import Trigger

from wfm_core.driver import trial_inputs
from wfm_core.parameters import load_parameter_set
from wfm_core.protocols import Trial, load_protocol
from wfm_core.records import INPUT_COLUMNS
from wfm_ros.lifecycle import run_node
from wfm_ros.muscle_node import DEFAULT_PARAMETER_SET, QOS, fill_state_record, new_state_record, string_list_parameter
from wfm_ros.paths import resolve_config

MARKER_TOPIC = "/trial_marker"
RESPONSE_TIMEOUT_S = 10.0
FINAL_ACK_TIMEOUT = Duration(seconds=5.0)


class ReplayFailed(RuntimeError):
    pass


class RampProtocolNode(Node):
    def __init__(self, **kwargs):
        super().__init__("ramp_protocol_node", **kwargs)
        self.declare_parameter("protocol", "protocols/herzog_leonard_2002_fig7.yaml")
        self.declare_parameter("parameter_set", DEFAULT_PARAMETER_SET)
        self.declare_parameter("trials", rclpy.Parameter.Type.STRING_ARRAY)
        self.declare_parameter("muscles", rclpy.Parameter.Type.STRING_ARRAY)
        self.declare_parameter("aggregate_inputs", False)
        self.declare_parameter("drive_clock", False)
        self.declare_parameter("lockstep_topic", "states")
        self.declare_parameter("reset_between_trials", True)
        self.declare_parameter("reset_service", "/muscle_node/reset")
        # Subscribers each input topic must have before the replay starts: 1 (the muscle
        # node), 2 with a recorder (which then must also hear the markers and records).
        self.declare_parameter("expected_subscribers", 1)
        self.declare_parameter("start_timeout_s", 30.0)
        self.declare_parameter("response_timeout_s", 5.0)  # lockstep: no record this long = a gap
        # Everything is validated before a publisher exists.
        self.protocol = load_protocol(resolve_config(self.get_parameter("protocol").value))
        wanted = string_list_parameter(self, "trials")
        self.trials: list[Trial] = [self.protocol.trial(t) for t in wanted] if wanted else list(self.protocol.trials)
        self.reference_length = load_parameter_set(
            resolve_config(self.get_parameter("parameter_set").value)).si("reference_length")
        self.dt_ns = int(round(1e9 / self.protocol.sample_rate))
        self.drive_clock = bool(self.get_parameter("drive_clock").value)
        names = string_list_parameter(self, "muscles")
        self.n_muscles = max(1, len(names))
        prefixes = [f"{n}/" for n in names] if names else [""]
        self.aggregate = bool(self.get_parameter("aggregate_inputs").value)
        if self.drive_clock:
            # One stamped message per sample: the muscle node steps to its stamp, so the
            # inputs and the time they hold from travel together and cannot race.
            self.input_pubs = [self.create_publisher(PointCloud2, "inputs_stamped", QOS)]
            self._input_msg = new_state_record(self.get_fully_qualified_name(), INPUT_COLUMNS)
        elif self.aggregate:
            self.input_pubs = [self.create_publisher(Float64MultiArray, "inputs", QOS)]
        else:
            self.input_pubs = [self.create_publisher(Float64, p + q, QOS) for p in prefixes
                               for q in ("activation", "length")]
        self.marker_pub = self.create_publisher(String, MARKER_TOPIC, QOS)
        self.clock_pub = self.create_publisher(ClockMsg, "/clock", QOS) if self.drive_clock else None
        self.reset_client = (self.create_client(Trigger, self.get_parameter("reset_service").value)
                             if self.get_parameter("reset_between_trials").value else None)
        lockstep = self.get_parameter("lockstep_topic").value if self.drive_clock else ""
        self._latest_stamp_ns = -1
        self._stamp_cv = threading.Condition()
        self.lockstep_sub = (self.create_subscription(PointCloud2, lockstep, self._on_record, QOS)
                             if lockstep else None)
        self.exit_code = 0
        self._worker = threading.Thread(target=self._run, daemon=True)
        self._worker.start()

    # ---- the replay (worker thread; the executor keeps spinning the node) ------------------
    def _run(self) -> None:
        try:
            self._wait_for_peers()
            t_ns = 0
            self._publish_clock(t_ns)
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

        while not ready():
            if time.monotonic() > deadline:
                raise ReplayFailed("timed out waiting for the muscle node (and recorder) to connect")
            time.sleep(0.01)

    def _replay(self, trial: Trial, t0_ns: int, rest_s: float) -> int:
        """One trial from sim time t0_ns (or now, in real time); returns its end [ns]."""
        t, activation, length, _v = trial_inputs(trial, self.reference_length, self.dt_ns * 1e-9)
        self.get_logger().info(f"trial {trial.id} ({trial.kind}, {trial.stretch_speed * 1e3:g} mm/s, "
                               f"{trial.duration:g} s, {len(t)} samples)")
        # The rest before the trial, at its first inputs: stepped through at once in sim
        # time (the first sample's stamp is rest_s after the last), waited out in real time.
        self._sample(trial, activation[0], length[0], t0_ns)
        if not self.drive_clock:
            time.sleep(rest_s)
        if self.reset_client is not None:
            response = self.reset_client.call(Trigger.Request(), timeout_sec=RESPONSE_TIMEOUT_S)
            if response is None or not response.success:
                raise ReplayFailed(f"trial {trial.id}: reset service did not answer")
        self._marker("start", trial, t0_ns)
        start_wall = time.perf_counter()
        for k in range(1, len(t)):
            stamp = t0_ns + k * self.dt_ns
            self._sample(trial, activation[k], length[k], stamp)
            if not self.drive_clock:
                delay = start_wall + t[k] - time.perf_counter()
                if delay > 0:
                    time.sleep(delay)
        end_ns = t0_ns + (len(t) - 1) * self.dt_ns
        self._marker("end", trial, end_ns)
        return end_ns

    def _sample(self, trial: Trial, activation: float, length: float, stamp_ns: int) -> None:
        """Publish one sample; in lockstep, wait for the muscle's record of it. A muscle
        node that stops answering is a gap: marked on /trial_marker, then the replay
        waits for the node to come back (a restart) and sends the sample again."""
        self._publish_inputs(activation, length, stamp_ns)
        if not self.drive_clock:
            return
        self._publish_clock(stamp_ns)
        if self._wait_for_record(stamp_ns, self.get_parameter("response_timeout_s").value):
            return
        self._marker("gap", trial, stamp_ns)
        self.get_logger().warning(f"trial {trial.id}: no muscle record for t = {stamp_ns * 1e-9:.3f} s; "
                                  "marked a gap, waiting for the muscle node to come back")
        deadline = time.monotonic() + self.get_parameter("start_timeout_s").value
        while time.monotonic() < deadline:
            self._publish_inputs(activation, length, stamp_ns)
            self._publish_clock(stamp_ns)
            if self._wait_for_record(stamp_ns, 0.5):
                self.get_logger().info(f"trial {trial.id}: muscle node back at t = {stamp_ns * 1e-9:.3f} s")
                return
        raise ReplayFailed(f"trial {trial.id}: muscle node did not come back within "
                           f"{self.get_parameter('start_timeout_s').value:g} s")

    def _publish_inputs(self, activation: float, length: float, stamp_ns: int) -> None:
        if self.drive_clock:
            cols = {"activation": np.full(self.n_muscles, activation), "length": np.full(self.n_muscles, length)}
            sec, nanosec = divmod(stamp_ns, 10**9)
            stamp = Time(seconds=sec, nanoseconds=nanosec).to_msg()
            self.input_pubs[0].publish(fill_state_record(self._input_msg, stamp, cols, INPUT_COLUMNS))
        elif self.aggregate:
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
               "duration_s": trial.duration, "protocol": self.protocol.name, "source": self.protocol.source}
        self.marker_pub.publish(String(data=json.dumps(doc)))


def main(args: list[str] | None = None) -> int:
    return run_node("ramp_protocol_node", RampProtocolNode, args)


if __name__ == "__main__":
    sys.exit(main())
