"""managed_muscle_node: muscle_node as a managed (lifecycle) node, with the same
parameters, topics and services (wfm_ros.muscle_node).

It starts unconfigured; a lifecycle manager (or `ros2 lifecycle set`) drives it through
the standard transitions (`~/change_state`, lifecycle_msgs/ChangeState):
  configure  read the settings, load and check the parameter set, build the model and
             make the topics and services; a set that does not load, or a setting out
             of range, fails the transition with the reason logged, and the node stays
             unconfigured
  activate   start stepping (timer, input or sim-time stepping, as configured)
  deactivate stop stepping; inputs are still taken, so the newest are held
  cleanup    remove the topics and services (parameters keep their values)
  shutdown   stop and remove everything, and end the process
"""

from __future__ import annotations

import sys

import rclpy
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn

from wfm_core.parameters import ParameterFileError
from wfm_ros.muscle_node import MuscleNodeCore
from wfm_ros.runtime.node_process import CONFIG_ERRORS, run_node
from wfm_ros.runtime.rclpy_private import RCLError


class ManagedMuscleNode(MuscleNodeCore, LifecycleNode):
    def __init__(self, node_name: str = "muscle_node", **kwargs):
        LifecycleNode.__init__(self, node_name, **kwargs)
        self._refuse_invalid_transitions()

    def _refuse_invalid_transitions(self) -> None:
        """rclpy's change_state service raises inside the executor on a transition the
        current state does not have (activate while unconfigured), which ends the spin:
        such a request is answered with success false and a warning instead."""
        service = self._service_change_state
        handle = service.callback

        def callback(request, response):
            try:
                return handle(request, response)
            except RCLError as exc:
                self.get_logger().warning(f"change_state: transition {request.transition.id} "
                                          f"{request.transition.label!r} refused: {str(exc).split(',')[0]}")
                response.success = False
                return response

        service.callback = callback

    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        try:
            self._configure()
            self._say_configured()
        except CONFIG_ERRORS + (ParameterFileError,) as exc:
            self.get_logger().error(f"configure failed: {exc}")
            self._clean_up()
            return TransitionCallbackReturn.FAILURE
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._activate()
        return super().on_activate(state)

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._deactivate()
        return super().on_deactivate(state)

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._clean_up()
        return super().on_cleanup(state)

    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        """Everything removed, then the process ends (a node left in `finalized` can do
        nothing more): the context is shut down just after the transition is answered."""
        self._clean_up()

        def end() -> None:
            self.destroy_timer(timer)
            rclpy.try_shutdown(context=self.context)

        timer = self.create_timer(0.1, end)
        return super().on_shutdown(state)

    def on_error(self, state: LifecycleState) -> TransitionCallbackReturn:
        self._clean_up()
        return super().on_error(state)


def main(args: list[str] | None = None) -> int:
    """Console script and `ros2 run wfm_ros managed_muscle_node` entry point."""
    return run_node("managed_muscle_node", ManagedMuscleNode, args, usage=__doc__)


if __name__ == "__main__":
    sys.exit(main())
