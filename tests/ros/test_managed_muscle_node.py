"""managed_muscle_node: the lifecycle transitions, in-process and through the standard
lifecycle services as a manager drives them (launch-free)."""

from __future__ import annotations

import threading

import pytest

from tests.helpers.ros import ros_context, spinning, wait_until  # noqa: I001

rclpy = pytest.importorskip("rclpy")
from lifecycle_msgs.msg import State, Transition  # noqa: E402
from lifecycle_msgs.srv import ChangeState, GetState  # noqa: E402
from rclpy.lifecycle import TransitionCallbackReturn  # noqa: E402
from rclpy.node import Node  # noqa: E402
from rclpy.parameter import Parameter  # noqa: E402
from std_msgs.msg import Float64  # noqa: E402

from wfm_ros.managed_muscle_node import ManagedMuscleNode  # noqa: E402
from wfm_ros.runtime.qos import QOS  # noqa: E402

pytestmark = pytest.mark.ros
SUCCESS = TransitionCallbackReturn.SUCCESS


def own_topics(node: Node) -> set[str]:
    """The node's own publishers', subscriptions' and services' names (the timer-stepped
    node's inputs are on its intake node)."""
    return ({pub.topic_name for pub in node.publishers} | {sub.topic_name for sub in node.subscriptions}
            | {srv.srv_name for srv in node.services})


def test_configure_builds_activate_steps_deactivate_stops_cleanup_removes():
    with ros_context() as ctx:
        node = ManagedMuscleNode(context=ctx)
        with spinning(ctx, node):
            bare = own_topics(node)
            assert "/force" not in bare and not hasattr(node, "muscles")
            assert node.trigger_configure() == SUCCESS
            assert {"/force", "/titin_force", "/states", "~/reset"} <= own_topics(node)
            assert node.stats.total_steps == 0 and not node._ticker.running  # configured: not stepping
            assert node.trigger_activate() == SUCCESS
            wait_until(lambda: node.stats.total_steps > 50, what="stepping after activate")
            assert node.trigger_deactivate() == SUCCESS
            stopped_at = node.stats.total_steps  # the tick thread is joined by now
            assert not node._ticker.running
            threading.Event().wait(0.05)  # 50 periods at 1 kHz
            assert node.stats.total_steps == stopped_at
            assert node.trigger_cleanup() == SUCCESS
            assert own_topics(node) == bare
            # Configured again: parameters are declared already and keep their values.
            assert node.trigger_configure() == SUCCESS
            assert node.trigger_activate() == SUCCESS
            wait_until(lambda: node.stats.total_steps > 50, what="stepping after a second configure")
            assert node.trigger_shutdown() == SUCCESS
            assert own_topics(node) == bare


def test_a_parameter_set_that_does_not_load_fails_configure_and_leaves_nothing(tmp_path):
    broken = tmp_path / "broken.yaml"
    broken.write_text("parameters: [not, a, mapping\n")
    with ros_context() as ctx:
        node = ManagedMuscleNode(context=ctx, parameter_overrides=[Parameter("parameter_set", value=str(broken))])
        bare = own_topics(node)
        assert node.trigger_configure() == TransitionCallbackReturn.FAILURE
        assert node._state_machine.current_state[1] == "unconfigured"
        assert own_topics(node) == bare
        node.destroy_node()


def test_a_manager_drives_it_through_the_lifecycle_services():
    """What a lifecycle manager (or `ros2 lifecycle set`) does: change_state requests to
    configure and activate; get_state answers; forces flow only once active."""
    with ros_context() as ctx:
        node = ManagedMuscleNode(context=ctx)
        manager = Node("test_lifecycle_manager", context=ctx)
        change = manager.create_client(ChangeState, "/muscle_node/change_state")
        get = manager.create_client(GetState, "/muscle_node/get_state")
        forces: list[float] = []
        manager.create_subscription(Float64, "force", lambda m: forces.append(m.data), QOS)
        with spinning(ctx, node, manager):
            assert change.wait_for_service(timeout_sec=10.0) and get.wait_for_service(timeout_sec=10.0)

            def transition(tid: int) -> bool:
                response = change.call(ChangeState.Request(transition=Transition(id=tid)), timeout_sec=10.0)
                assert response is not None, "no answer from change_state"
                return response.success

            def state() -> int:
                response = get.call(GetState.Request(), timeout_sec=10.0)
                assert response is not None, "no answer from get_state"
                return response.current_state.id

            assert state() == State.PRIMARY_STATE_UNCONFIGURED
            # Not a transition from here: refused with success false (rclpy's own service
            # would raise inside the executor and stop it).
            assert transition(Transition.TRANSITION_ACTIVATE) is False
            assert state() == State.PRIMARY_STATE_UNCONFIGURED
            assert transition(Transition.TRANSITION_CONFIGURE)
            assert state() == State.PRIMARY_STATE_INACTIVE
            assert transition(Transition.TRANSITION_ACTIVATE)
            assert state() == State.PRIMARY_STATE_ACTIVE
            wait_until(lambda: len(forces) > 20, what="forces from the active node")
            assert transition(Transition.TRANSITION_DEACTIVATE)
            assert state() == State.PRIMARY_STATE_INACTIVE


def test_a_lifecycle_shutdown_ends_the_process():
    """shutdown from any primary state: the transition is answered, then the process
    exits 0 (before, it stayed running in `finalized`, where it can do nothing)."""
    import subprocess
    import sys

    from tests.helpers import ROOT

    proc = subprocess.Popen([sys.executable, "-m", "wfm_ros.managed_muscle_node", "--ros-args", "-r",
                             "__ns:=/lifecycle_exit"], cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    try:
        with ros_context() as ctx:
            manager = Node("shutdown_manager", context=ctx)
            change = manager.create_client(ChangeState, "/lifecycle_exit/muscle_node/change_state")
            with spinning(ctx, manager):
                assert change.wait_for_service(timeout_sec=30.0)
                configure = change.call(ChangeState.Request(transition=Transition(
                    id=Transition.TRANSITION_CONFIGURE)), timeout_sec=20.0)
                assert configure is not None and configure.success
                shutdown = change.call(ChangeState.Request(transition=Transition(
                    id=Transition.TRANSITION_INACTIVE_SHUTDOWN)), timeout_sec=20.0)
                assert shutdown is not None and shutdown.success
        assert proc.wait(timeout=20) == 0
    finally:
        if proc.poll() is None:
            proc.kill()
        out = proc.communicate()[0]
    assert "Traceback" not in out, out
