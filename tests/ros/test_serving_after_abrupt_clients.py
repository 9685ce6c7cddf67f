"""A node keeps serving new subscribers after its clients die abruptly: three client
processes, each killed (SIGKILL) once it has received, then a fresh subscriber must be
served within seconds. (body_node once stopped delivering to every new subscriber for
over two minutes after clients died so; not seen again, so this guards it.)"""

from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import threading
import time

import pytest

from tests.helpers import ROOT
from tests.helpers.ros import ros_context, spinning, wait_until

pytest.importorskip("mujoco")

from rclpy.node import Node  # noqa: E402
from sensor_msgs.msg import JointState  # noqa: E402
from std_msgs.msg import Float64  # noqa: E402

from wfm_ros.runtime.qos import QOS  # noqa: E402

CLIENT = textwrap.dedent("""
    import sys, rclpy
    from rclpy.node import Node
    from {module} import {type}
    rclpy.init()
    node = Node("abrupt_client")
    node.create_subscription({type}, "{topic}", lambda m: (print("got", flush=True)), 10)
    rclpy.spin(node)
""")


@pytest.mark.parametrize(("module", "topic", "msg_module", "msg_type"), [
    ("wfm_ros.body_node", "/joint_states", "sensor_msgs.msg", "JointState"),
    ("wfm_ros.muscle_node", "/force", "std_msgs.msg", "Float64"),
])
def test_a_node_serves_a_new_subscriber_after_clients_were_killed(module, topic, msg_module, msg_type, tmp_path):
    # The node's log is kept: a client that gets nothing is reported with which one it
    # was, how long those before it waited, and what the node said.
    log = (tmp_path / "node.log").open("w+")
    node = subprocess.Popen([sys.executable, "-m", module], cwd=ROOT, stdout=log, stderr=subprocess.STDOUT)
    served: list[float] = []  # each client's wait for its first message [s]
    try:
        for k in range(3):
            client = subprocess.Popen([sys.executable, "-c", CLIENT.format(module=msg_module, type=msg_type,
                                                                             topic=topic)],
                                      cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
            watchdog = threading.Timer(30.0, client.kill)  # a client that never hears ends the wait
            watchdog.start()
            try:
                assert client.stdout is not None
                began = time.monotonic()
                line = client.stdout.readline()  # until the first message (or the client's end)
                if not line.startswith("got"):
                    log.seek(0)
                    pytest.fail(f"client {k + 1} got nothing in {time.monotonic() - began:.1f} s (the ones before "
                                f"waited {served} s); the node's log:\n{log.read()[-3000:]}")
                served.append(round(time.monotonic() - began, 2))
            finally:
                watchdog.cancel()
                client.send_signal(signal.SIGKILL)
                client.wait(timeout=10)
        with ros_context() as ctx:
            probe = Node("after_the_kills", context=ctx)
            got: list[object] = []
            probe.create_subscription(JointState if msg_type == "JointState" else Float64, topic, got.append, QOS)
            with spinning(ctx, probe):
                wait_until(lambda: got, timeout=15.0, what=f"{topic} served to a new subscriber")
    finally:
        node.terminate()
        node.wait(timeout=20)
        log.close()
