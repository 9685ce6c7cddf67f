"""The gate every input passes before it reaches a model (no ROS here: unit-testable).

Per muscle it keeps the last good activation [1] and length [m], when each arrived, and
counts what it refused or changed:
  rejected_nonfinite   NaN or inf (the last good value is kept)
  rejected_length      zero or negative length (the last good value is kept)
  clamped_activation   activation outside [0, 1], clamped to it
  clamped_length       length outside the model's envelope, clamped to it
  stale_events         an input that went older than the timeout (counted once per
                       lapse; the last value is kept and the lapse reported)
and which muscles have heard a length at all (`heard_length`): until then a muscle's
length is the reference length, not its body's.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

QUANTITIES = ("activation", "length")


@dataclass
class InputCounts:
    rejected_nonfinite: int = 0
    rejected_length: int = 0
    clamped_activation: int = 0
    clamped_length: int = 0
    stale_events: int = 0

    def as_dict(self) -> dict[str, int]:
        return dict(self.__dict__)


@dataclass
class Verdict:
    """What happened to one offered batch of values."""

    accepted: int = 0
    rejected: int = 0
    clamped: int = 0
    reasons: list[str] = field(default_factory=list)


class InputGuard:
    """Last good inputs of N muscles. Times are seconds on any monotonic clock."""

    def __init__(self, n: int, activation: float, length: float | np.ndarray,
                 length_limits: tuple[np.ndarray, np.ndarray],
                 timeout_s: float, now_s: float):
        if n < 1:
            raise ValueError("InputGuard needs at least one muscle")
        self.n = n
        self.values = {"activation": np.full(n, float(activation)),
                       "length": np.broadcast_to(np.asarray(length, dtype=float), (n,)).copy()}
        # Before the first message the inputs count from the start: a silent controller goes stale too.
        self.received_at = {q: np.full(n, float(now_s)) for q in QUANTITIES}
        self.length_limits = (np.broadcast_to(length_limits[0], (n,)).astype(float),
                              np.broadcast_to(length_limits[1], (n,)).astype(float))
        self.timeout_s = float(timeout_s)
        self.counts = InputCounts()
        self._stale = {q: np.zeros(n, dtype=bool) for q in QUANTITIES}
        self.heard_length = np.zeros(n, dtype=bool)
        self.all_lengths_heard = False  # heard_length.all(), kept: once true, offers skip the bookkeeping

    def reset(self, activation: float, length: float | np.ndarray, now_s: float) -> None:
        self.values["activation"][:] = activation
        self.values["length"][:] = length
        for q in QUANTITIES:
            self.received_at[q][:] = now_s
            self._stale[q][:] = False

    def offer(self, quantity: str, values: np.ndarray | float, now_s: float,
              index: slice | np.ndarray | int = slice(None)) -> Verdict:
        """Offer values for the muscles at `index`; good ones replace the last values."""
        if quantity not in QUANTITIES:
            raise ValueError(f"unknown input {quantity!r}")
        if self._all_good(quantity, values, index):
            # The common case, every value in range (checked in a few whole-array
            # operations, NaN failing every comparison): no per-value bookkeeping.
            self.values[quantity][index] = values
            self.received_at[quantity][index] = now_s
            self._stale[quantity][index] = False
            if quantity == "length" and not self.all_lengths_heard:
                self._heard(index)
            return Verdict(accepted=self.n if isinstance(index, slice) else 1)
        idx = np.atleast_1d(np.arange(self.n)[index])
        x = np.array(values, dtype=float, ndmin=1)
        if x.shape != idx.shape:
            raise ValueError(f"{quantity}: {x.size} values for {idx.size} muscles")
        verdict = Verdict()
        good = np.isfinite(x)
        if not good.all():
            bad = int((~good).sum())
            self.counts.rejected_nonfinite += bad
            verdict.reasons.append(f"{quantity}: {bad} non-finite value(s) rejected, last good value kept")
        if quantity == "activation":
            clipped = np.clip(np.where(good, x, 0.0), 0.0, 1.0)
            changed = good & (clipped != x)
            if changed.any():
                self.counts.clamped_activation += int(changed.sum())
                verdict.reasons.append("activation outside [0, 1] clamped")
        else:
            nonpositive = good & (x <= 0.0)
            if nonpositive.any():
                self.counts.rejected_length += int(nonpositive.sum())
                verdict.reasons.append("length <= 0 m rejected, last good value kept")
                good &= ~nonpositive
            lo, hi = self.length_limits[0][idx], self.length_limits[1][idx]
            clipped = np.clip(np.where(good, x, lo), lo, hi)
            changed = good & (clipped != x)
            if changed.any():
                self.counts.clamped_length += int(changed.sum())
                verdict.reasons.append("length outside the model's envelope clamped")
        verdict.accepted = int(good.sum())
        verdict.rejected = x.size - verdict.accepted
        verdict.clamped = int(changed.sum())
        target = idx[good]
        self.values[quantity][target] = clipped[good]
        self.received_at[quantity][target] = now_s
        self._stale[quantity][target] = False
        if quantity == "length" and not self.all_lengths_heard:
            self._heard(target)
        return verdict

    def accept_samples(self, activation: np.ndarray, length: np.ndarray, now_s: float) -> bool:
        """Several samples of every muscle at once, (K, N) each (a replay's batch): if
        every value is in range, the last sample's become the inputs and True is
        returned; otherwise nothing changes and False (offer them one by one, so that
        each value is checked and counted)."""
        limits = self.length_limits
        if not (activation.ndim == 2 and activation.shape[1] == self.n and length.shape == activation.shape
                and activation.min() >= 0.0 and activation.max() <= 1.0
                and (length >= limits[0]).all() and (length <= limits[1]).all()):
            return False
        for quantity, values in (("activation", activation), ("length", length)):
            self.values[quantity][:] = values[-1]
            self.received_at[quantity][:] = now_s
            self._stale[quantity][:] = False
        self._heard(slice(None))
        return True

    def _heard(self, index: slice | np.ndarray | int) -> None:
        self.heard_length[index] = True
        self.all_lengths_heard = bool(self.heard_length.all())

    def _all_good(self, quantity: str, values, index) -> bool:
        """True for a whole float64 array (index = all) or one float (an int index) whose
        values need neither rejecting nor clamping."""
        if type(index) is int and type(values) is float and 0 <= index < self.n:
            if quantity == "activation":
                return 0.0 <= values <= 1.0
            return self.length_limits[0][index] <= values <= self.length_limits[1][index]
        if not (isinstance(index, slice) and index == slice(None) and isinstance(values, np.ndarray)
                and values.shape == (self.n,)):
            return False
        if quantity == "activation":
            return bool(values.min() >= 0.0 and values.max() <= 1.0)
        return bool((values >= self.length_limits[0]).all() and (values <= self.length_limits[1]).all())

    def ages(self, now_s: float) -> dict[str, np.ndarray]:
        return {q: now_s - self.received_at[q] for q in QUANTITIES}

    def check_stale(self, now_s: float) -> int:
        """Number of (muscle, input) pairs older than the timeout; counts new lapses."""
        total = 0
        for q in QUANTITIES:
            stale = (now_s - self.received_at[q]) > self.timeout_s
            self.counts.stale_events += int((stale & ~self._stale[q]).sum())
            self._stale[q] = stale
            total += int(stale.sum())
        return total
