"""Which message stamps the muscle node accepts (no ROS here: unit-testable).

A stamp is a builtin_interfaces/Time: int32 seconds and uint32 nanoseconds. Over the
wire any bit pattern arrives, so before a stamp steps a model or becomes a reference
for the next one it must be a time (seconds >= 0, nanoseconds < 1e9), and:

real time  a stamped input is the input from its stamp on; it is refused when its
           stamp lies more than `max_lead_s` ahead of the node's clock (a hostile or
           mis-clocked sender) or before the last accepted stamp (a late message). A
           stamp ahead of the clock but within `max_lead_s` is taken as if stamped now:
           were it the reference, every honest input until the clock caught up would
           look older than it, and one sender would lock out the others.
sim time   the stamp is the model time to step to; it is refused when it lies more
           than `max_lead_s` from the node's clock (the last /clock) either way, once
           there is one: a stamp far from the clock would otherwise become the model's
           time. A stamp before the last accepted one starts a new timeline (a replay
           restarted: its driver sets /clock back first).

`reset()` forgets the last accepted stamp (the node's `~/reset`): whatever comes next
starts afresh. Every refusal is counted by kind, for /diagnostics.
"""

from __future__ import annotations

from dataclasses import dataclass

NS_PER_S = 1_000_000_000


def stamp_ns(sec: int, nanosec: int) -> int | None:
    """Nanoseconds since the epoch of (sec, nanosec), or None when that is not a time."""
    if sec < 0 or not 0 <= nanosec < NS_PER_S:
        return None
    return sec * NS_PER_S + nanosec


@dataclass
class StampCounts:
    invalid_stamps: int = 0  # not a time: negative seconds or nanoseconds >= 1e9
    stamps_far_from_clock: int = 0  # further from the node's clock than max_lead_s (real time: ahead)
    out_of_order_inputs: int = 0  # real time: older than the last accepted stamped input
    timeline_restarts: int = 0  # sim time: earlier than the last accepted stamp (a new timeline)

    def as_dict(self) -> dict[str, int]:
        return dict(self.__dict__)


ACCEPT, RESTART = "accept", "restart"


class StampGate:
    """The last accepted stamp of one input stream, and the rules above."""

    def __init__(self, max_lead_s: float):
        if not max_lead_s > 0.0:
            raise ValueError(f"max_lead_s must be positive, got {max_lead_s!r}")
        self.max_lead_ns = int(max_lead_s * NS_PER_S)
        self.last_ns: int | None = None
        self.counts = StampCounts()

    def reset(self) -> None:
        self.last_ns = None

    def _invalid(self) -> str:
        """A stamp that is not a time (stamp_ns gave None): counted, and why it is refused."""
        self.counts.invalid_stamps += 1
        return "stamp is not a time (negative seconds or nanoseconds >= 1e9)"

    def real_time(self, ns: int | None, now_ns: int) -> str:
        """ACCEPT, or the reason the stamped input is refused."""
        if ns is None:
            return self._invalid()
        if ns > now_ns + self.max_lead_ns:
            self.counts.stamps_far_from_clock += 1
            return (f"stamp {ns / NS_PER_S:.9g} s is more than {self.max_lead_ns / NS_PER_S:g} s ahead of the "
                    f"node's clock ({now_ns / NS_PER_S:.9g} s)")
        if self.last_ns is not None and ns < self.last_ns:
            self.counts.out_of_order_inputs += 1
            return "stamp older than the last one applied"
        self.last_ns = min(ns, now_ns)
        return ACCEPT

    def sim_time(self, ns: int | None, clock_ns: int) -> str:
        """ACCEPT, RESTART (accepted, a new timeline from this stamp), or the reason the
        stamp is refused. `clock_ns`: the node's clock, 0 before the first /clock."""
        if ns is None:
            return self._invalid()
        if clock_ns > 0 and abs(ns - clock_ns) > self.max_lead_ns:
            self.counts.stamps_far_from_clock += 1
            return (f"stamp {ns / NS_PER_S:.9g} s is more than {self.max_lead_ns / NS_PER_S:g} s from the "
                    f"node's clock ({clock_ns / NS_PER_S:.9g} s)")
        restart = self.last_ns is not None and ns < self.last_ns
        if restart:
            self.counts.timeline_restarts += 1
        self.last_ns = ns
        return RESTART if restart else ACCEPT
