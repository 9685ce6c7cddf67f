"""One diagnostic_msgs/DiagnosticArray with one status: level ERROR with the errors, WARN
with the problems when there are any, else OK; every figure and count as a key-value."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue


def status_array(stamp, name: str, hardware_id: str, problems: list[str], ok_message: str,
                 values: Mapping[str, str | float | int], errors: Sequence[str] = ()) -> DiagnosticArray:
    """Level ERROR with `errors`, WARN with `problems` alone, else OK; the message says
    the errors first. Floats are written with 6 significant digits, everything else as
    str()."""
    status = DiagnosticStatus(name=name, hardware_id=hardware_id)
    status.level = DiagnosticStatus.ERROR if errors else DiagnosticStatus.WARN if problems else DiagnosticStatus.OK
    status.message = ", ".join([*errors, *problems]) or ok_message
    status.values = [KeyValue(key=k, value=f"{v:.6g}" if isinstance(v, float) else str(v))
                     for k, v in values.items()]
    msg = DiagnosticArray(status=[status])
    msg.header.stamp = stamp
    return msg
