"""Every service of a node answers whatever it is sent: any process on the domain can
call a node's services, so a request is input like any message.

rclpy's parameter services turn each requested ParameterValue into a Parameter before
anything checks it, and a type number that is no parameter type (255) raises there,
inside the executor: the process died ("255 is not a valid Parameter.Type"). Here the
set-parameter services convert each parameter on their own, and refuse the ones that
do not convert, with the reason, as any other bad value is refused; and every service
callback is guarded: a request no check foresaw is answered with a refusal (its
`success` false and a message where the response has them), logged (throttled), and
the node goes on.

The client side, `call`: a service's answer can be lost on the way back. wait_for_service
says the client has matched the service; the service may not yet have matched the
client's response reader, and then rmw_fastrtps drops the answer after waiting 100 ms
for it ("client will not receive response"; ros2/rmw_fastrtps#390, #467). A fresh-clone
CI run at load 3 lost a first answer so and waited out its 20 s. `call` sends a request
again when no answer came within an attempt's time; only for requests whose effect is
the same however often they arrive (a refusal, setting a value, a reset to the
equilibrium under the same inputs).
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any

from rcl_interfaces.msg import SetParametersResult
from rcl_interfaces.srv import SetParameters, SetParametersAtomically
from rclpy.exceptions import ParameterNotDeclaredException
from rclpy.node import Node
from rclpy.parameter import Parameter

from wfm_ros.runtime.throttle import Throttle

GUARDED = "_wfm_guarded"


def _converted(msg) -> tuple[Parameter | None, str]:
    """The Parameter a request's message stands for, or None and why it is none."""
    name = msg.name if isinstance(msg.name, str) else "?"
    try:
        return Parameter.from_parameter_msg(msg), ""
    except (ValueError, TypeError, OverflowError) as exc:
        return None, f"parameter {name[:80]!r}: {exc}"


def _setting(node: Node, params: list[Parameter]) -> SetParametersResult:
    try:
        return node.set_parameters_atomically(params)
    except ParameterNotDeclaredException as exc:
        return SetParametersResult(successful=False, reason=str(exc))
    except Exception as exc:  # a request must never end the node
        return SetParametersResult(successful=False, reason=f"refused: {type(exc).__name__}: {exc}")


def _set_parameters(node: Node) -> Callable:
    def callback(request, response):
        for msg in request.parameters:
            param, why = _converted(msg)
            response.results.append(SetParametersResult(successful=False, reason=why) if param is None
                                    else _setting(node, [param]))
        return response
    return callback


def _set_parameters_atomically(node: Node) -> Callable:
    def callback(request, response):
        params = []
        for msg in request.parameters:
            param, why = _converted(msg)
            if param is None:
                response.result = SetParametersResult(successful=False, reason=why)
                return response
            params.append(param)
        response.result = _setting(node, params)
        return response
    return callback


def _refusal(srv, exc: BaseException) -> Any:
    """An empty response of the service's type, marked as refused where it can be."""
    response = srv.srv_type.Response()
    reason = f"request refused: {type(exc).__name__}: {str(exc)[:200]}"
    if hasattr(response, "success"):
        response.success = False
    if hasattr(response, "message"):
        response.message = reason
    if hasattr(response, "result") and isinstance(response.result, SetParametersResult):
        response.result = SetParametersResult(successful=False, reason=reason)
    return response


def _guarded(node: Node, srv, callback: Callable) -> Callable:
    say = Throttle(node.get_logger().warning)

    def guarded(request, response):
        try:
            return callback(request, response)
        except Exception as exc:  # a request must never end the node
            say(f"{srv.srv_name}: {type(exc).__name__}: {str(exc)[:200]}; refused")
            return _refusal(srv, exc)
    return guarded


def guard_services(node: Node) -> None:
    """Make every service `node` has now answer any request (module docstring); calling
    it again guards only the services created since."""
    for srv in node.services:
        if getattr(srv, GUARDED, False):
            continue
        if srv.srv_type is SetParameters:
            srv.callback = _set_parameters(node)
        elif srv.srv_type is SetParametersAtomically:
            srv.callback = _set_parameters_atomically(node)
        srv.callback = _guarded(node, srv, srv.callback)
        setattr(srv, GUARDED, True)


def call(client, request, timeout_s: float, attempt_s: float = 2.0):
    """The answer to `request` on `client` (a node spun by another thread), or None
    when none came within `timeout_s` [s]; resent every `attempt_s` [s] without an
    answer (module docstring: only for requests that may arrive twice)."""
    if not timeout_s > 0 or not attempt_s > 0:
        raise ValueError(f"timeout_s and attempt_s must be > 0 [s], got {timeout_s!r}, {attempt_s!r}")
    deadline = time.monotonic() + timeout_s
    while (left := deadline - time.monotonic()) > 0:
        response = client.call(request, timeout_sec=min(attempt_s, left))
        if response is not None:
            return response
    return None
