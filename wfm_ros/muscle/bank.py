"""The muscles a node steps (no ROS here: unit-testable).

A MuscleBank is N muscles of one model stepped together at a fixed dt [s]: their state,
the forces last computed, the input gate (wfm_ros.muscle.inputs) and, in sim time, the model's
own clock. The node decides when to step and publishes what the bank holds.

A muscle starts at its equilibrium under the reference length; the first length it hears
settles it afresh, at the next step, to the equilibrium there (with the activation held):
a body's muscle joins at its body's length instead of being jerked to it, which would
compress a linear series spring and make the muscle push (docs/ros.md).

Two rules hold on every path:
- a non-finite value is never handed out: a muscle whose step gives one keeps its last
  good state and forces, and the event is counted;
- model time moves only in whole steps of dt. A target time that lies behind the
  model's, or more than MAX_CATCH_UP_S ahead, re-bases model time there without
  stepping (counted): a jump in a clock must not make the node integrate minutes.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from wfm_core.bags.records import FORCE_OUTPUTS, STATE_COLUMNS
from wfm_core.models.base import MuscleModel
from wfm_core.physics.solver import SolverError
from wfm_ros.muscle.inputs import InputGuard

MAX_CATCH_UP_S = 10.0  # sim time: the most model time one target time may step through [s]
# A length this many optimal fiber lengths from the reference length puts the fibers off
# the active force-length curve (its corners lie about half an optimal fiber length either
# side of optimum): a controller in the wrong unit, or a protocol for another muscle.
PHYSIOLOGICAL_HALF_RANGE = 0.5  # optimal fiber lengths


class MuscleBank:
    """N muscles of `model` stepped at dt [s]. `warn` receives what a caller should log."""

    def __init__(self, model: MuscleModel, n: int, dt: float, input_timeout_s: float, now_s: float,
                 warn: Callable[[str], None]):
        if not dt > 0.0:
            raise ValueError(f"dt must be positive [s], got {dt!r}")
        self.model, self.n, self.dt = model, n, dt
        # Per-muscle parameters (a body's muscles, each scaled to its own) give one
        # reference length and one length envelope per muscle.
        self.guard = InputGuard(n, 0.0, np.broadcast_to(model.p["reference_length"], (n,)), self._length_limits(),
                                input_timeout_s, now_s)
        self.paused = False
        self.model_time: float | None = None  # sim time: the time [s] the state belongs to
        self.nonfinite_outputs = 0  # muscle-steps whose non-finite result was held back
        self.clock_rebases = 0
        self.values_offered = 0
        self.physiological_range_warnings = 0  # health checks that found a muscle far outside
        self._warn = warn
        self._unsettled = np.zeros(n, dtype=bool)  # heard a first length, not yet settled to it
        self._settle_pending = False  # any of _unsettled
        self.reset()

    def _length_limits(self) -> tuple[np.ndarray, np.ndarray]:
        """The model's own length envelope [m], per muscle: the gate clamps where the step would."""
        low, high = self.model.length_envelope()
        return (np.broadcast_to(np.asarray(low, dtype=float), (self.n,)).copy(),
                np.broadcast_to(np.asarray(high, dtype=float), (self.n,)).copy())

    def replace_model(self, model: MuscleModel) -> None:
        """New parameters from the next step on; the state carries over."""
        self.model = model
        self.guard.length_limits = self._length_limits()

    # ---- inputs ------------------------------------------------------------------------
    def offer(self, quantity: str, values, index, now_s: float, count: bool = True) -> None:
        """Values of one input quantity for the muscles `index`, through the gate."""
        self.values_offered += count
        first_lengths = quantity == "length" and not self.guard.all_lengths_heard
        heard_before = self.guard.heard_length.copy() if first_lengths else None
        verdict = self.guard.offer(quantity, values, now_s, index)
        if heard_before is not None:
            first = self.guard.heard_length & ~heard_before
            if first.any():
                self._unsettled |= first
                self._settle_pending = True
        if verdict.reasons:
            self._warn("; ".join(verdict.reasons))

    def _settled(self, unsettled: np.ndarray, activation: np.ndarray,
                 length: np.ndarray) -> tuple[np.ndarray, dict[str, np.ndarray], int]:
        """The state and forces with the `unsettled` muscles at their equilibrium under
        `activation` and `length` (N,), the others as they are, and how many muscles'
        equilibrium could not be found (not finite, or the solve failed: they keep their
        state). All N are solved, then picked: a body's muscles each have parameters of
        their own, by position."""
        try:
            settled = self.model.initial_state(activation, length)
            outputs = self.model.outputs(settled, length)
        except SolverError:
            return self.state, self.outputs, int(unsettled.sum())
        use = unsettled & np.isfinite(settled).all(axis=0)
        for name in FORCE_OUTPUTS.values():
            use &= np.isfinite(outputs[name])
        return (np.where(use, settled, self.state), {k: np.where(use, v, self.outputs[k]) for k, v in outputs.items()},
                int((unsettled & ~use).sum()))

    # ---- stepping ----------------------------------------------------------------------
    def reset(self) -> None:
        """The equilibrium under the inputs held (activation 0 and the reference length
        before any input arrived): where the muscles would settle."""
        a, length = self.guard.values["activation"], self.guard.values["length"]
        self.state = self.model.initial_state(a, length)
        self.outputs = self.model.outputs(self.state, length)
        self._unsettled[:], self._settle_pending = False, False

    def advance(self, steps: int) -> None:
        """`steps` steps of dt under the inputs held."""
        a, length = self.guard.values["activation"], self.guard.values["length"]
        if self._settle_pending:
            self.state, self.outputs, failed = self._settled(self._unsettled, a, length)
            self._unsettled[:], self._settle_pending = False, False
            if failed:
                self.nonfinite_outputs += failed
                self._warn(f"{failed} muscle(s) found no equilibrium at their first length; their state is kept")
        state = self.state
        for _ in range(steps):
            state = self.model.step(state, a, length, self.dt)
        outputs = self.model.outputs(state, length)
        finite = np.isfinite(state).all(axis=0)
        for name in FORCE_OUTPUTS.values():
            finite &= np.isfinite(outputs[name])
        if not finite.all():
            self.nonfinite_outputs += int((~finite).sum())
            state = np.where(finite, state, self.state)
            outputs = {k: np.where(finite, v, self.outputs[k]) for k, v in outputs.items()}
        self.state, self.outputs = state, outputs

    def advance_to(self, t: float) -> int | None:
        """Sim time: step from the model's time to t [s] under the inputs held. Returns
        the steps taken, or None when there is no new state to hand out (paused, or t is
        the model's time already). The first time of a timeline (after start, a reset or
        a restart) sets model time without stepping."""
        if self.paused:
            self.model_time = None
            return None
        if self.model_time is None:
            self.model_time = t
            return 0
        steps = int(round((t - self.model_time) / self.dt))
        if steps < 0 or steps * self.dt > MAX_CATCH_UP_S:
            self.clock_rebases += 1
            self._warn(f"model time jumped from {self.model_time:.6f} s to {t:.6f} s; re-based, not stepped")
            self.model_time = t
            return 0
        if steps == 0:
            return None
        self.advance(steps)
        self.model_time += steps * self.dt
        return steps

    def step_through(self, times_ns: np.ndarray, activation: np.ndarray, length: np.ndarray,
                     now_s: float) -> dict[str, np.ndarray] | None:
        """A replay's samples (times [ns], inputs (K, N)) in one loop without per-sample
        bookkeeping, when every sample lies one step after the last, every value is in
        range and every state is finite: returns their columns (K, N). Otherwise returns
        None having changed nothing, for `samples_one_by_one`."""
        if self.paused or self.model_time is None:
            return None
        # The same arithmetic as advance_to sample by sample: cumsum adds in order, so
        # model_times[k] is model time after k steps of `+= dt`, to the bit.
        model_times = np.cumsum(np.concatenate(([self.model_time], np.full(len(times_ns), self.dt))))
        if not (np.round((times_ns * 1e-9 - model_times[:-1]) / self.dt) == 1.0).all():
            return None
        model_time = float(model_times[-1])
        low, high = self.guard.length_limits
        if not (activation.min() >= 0.0 and activation.max() <= 1.0 and (length >= low).all()
                and (length <= high).all()):
            return None
        start = self.state
        if self._settle_pending or not self.guard.all_lengths_heard:
            # settled at the first sample, as samples_one_by_one settles
            start, _, failed = self._settled(self._unsettled | ~self.guard.heard_length, activation[0], length[0])
            if failed:
                return None  # samples_one_by_one keeps and counts them
        state, forces = self.model.step_outputs_series(start, activation, length, self.dt)
        # A non-finite value anywhere in the batch (NaN carries on from step to step, to
        # the last state) sends it through `samples_one_by_one`, which holds it back.
        if not (np.isfinite(state).all() and np.isfinite(forces).all()):
            return None
        self.guard.accept_samples(activation, length, now_s)
        self._unsettled[:], self._settle_pending = False, False
        names = self.model.output_names
        self.state, self.outputs, self.model_time = state, dict(zip(names, forces[-1])), model_time
        columns = {"activation": activation, "length": length}
        columns.update({col: forces[:, names.index(out)] for col, out in FORCE_OUTPUTS.items()})
        return columns

    def samples_one_by_one(self, times_ns: np.ndarray, activation: np.ndarray, length: np.ndarray,
                           resets: np.ndarray, now_s: float) -> tuple[int, np.ndarray, dict[str, np.ndarray]]:
        """Each sample through the gate and `advance_to` in turn (a reset first where the
        sample asks for one). Returns the steps taken and the times [ns] and columns
        (K', N) of the samples that produced a state."""
        produced_ns, produced, steps = [], [], 0
        for k, t_ns in enumerate(times_ns):
            self.offer("activation", activation[k], slice(None), now_s, count=False)
            self.offer("length", length[k], slice(None), now_s, count=False)
            if resets[k] == 1.0:
                self.reset()
                self.model_time = None
            taken = self.advance_to(int(t_ns) * 1e-9)
            if taken is not None:
                steps += taken
                produced_ns.append(int(t_ns))
                # The gate's arrays change with the next sample: this sample's are copied.
                produced.append({k_: v.copy() for k_, v in self.columns().items()})
        columns = {name: np.stack([c[name] for c in produced]) for name in STATE_COLUMNS} if produced else {}
        return steps, np.asarray(produced_ns, dtype=np.int64), columns

    def step_samples(self, times_ns: np.ndarray, activation: np.ndarray, length: np.ndarray,
                     resets: np.ndarray, now_s: float) -> tuple[int, np.ndarray, dict[str, np.ndarray]]:
        """A replay's samples, each stepped to in turn: `step_through` when it can,
        else `samples_one_by_one` (a reset, a value to check, a jump, a non-finite
        state). Returns the steps taken, and the times [ns] and columns (K', N) of the
        samples that produced a state."""
        self.values_offered += 2 * len(times_ns)
        columns = None if resets.any() else self.step_through(times_ns, activation, length, now_s)
        if columns is not None:
            return len(times_ns), times_ns, columns
        return self.samples_one_by_one(times_ns, activation, length, resets, now_s)

    def physiological_range(self) -> tuple[np.ndarray, np.ndarray]:
        """Lengths [m] the muscles work within: reference length -/+ PHYSIOLOGICAL_HALF_RANGE
        optimal fiber lengths, per muscle."""
        ref = np.broadcast_to(self.model.p["reference_length"], (self.n,))
        half = PHYSIOLOGICAL_HALF_RANGE * np.broadcast_to(self.model.p["optimal_fiber_length"], (self.n,))
        return ref - half, ref + half

    def outside_physiological_range(self) -> np.ndarray:
        """Which muscles' held length lies outside `physiological_range`."""
        low, high = self.physiological_range()
        length = self.guard.values["length"]
        return (length < low) | (length > high)

    def health(self, now_s: float) -> tuple[list[str], dict[str, str | float | int]]:
        """The problems to report (stale inputs, paused, non-finite results held back,
        lengths far outside the muscle's range) and the figures behind them, for
        /diagnostics; a length far outside is also warned about, with the range."""
        stale = self.guard.check_stale(now_s)
        outside = self.outside_physiological_range()
        far = int(outside.sum())
        if far:
            self.physiological_range_warnings += 1
            low, high = (x[outside][0] for x in self.physiological_range())
            self._warn(f"{far} muscle(s) held at a length far outside their range (e.g. "
                       f"{self.guard.values['length'][outside][0]:.6g} m where {low:.6g}-{high:.6g} m is the "
                       "reference length -/+ half an optimal fiber length): check the controller's unit and "
                       "the parameter set")
        problems = [text for text, present in ((f"{stale} stale input(s)", stale), ("paused", self.paused),
                                               ("non-finite outputs held", self.nonfinite_outputs),
                                               (f"{far} length(s) far outside the muscle's range", far))
                    if present]
        ages = self.guard.ages(now_s)
        figures: dict[str, str | float | int] = {
            "model": self.model.kind, "muscles": self.n, "paused": str(self.paused).lower(),
            "input_age_max_s": max(float(a.max()) for a in ages.values()), "stale_inputs": stale,
            **self.guard.counts.as_dict(), "nonfinite_outputs": self.nonfinite_outputs,
            "clock_rebases": self.clock_rebases, "input_values_offered": self.values_offered,
            "lengths_outside_physiological_range": far,
            "physiological_range_warnings": self.physiological_range_warnings}
        return problems, figures

    def columns(self) -> dict[str, np.ndarray]:
        """What a record of the muscles holds now: inputs used and forces [N], shape (N,)."""
        cols = {"activation": self.guard.values["activation"], "length": self.guard.values["length"]}
        cols.update({col: self.outputs[out] for col, out in FORCE_OUTPUTS.items()})
        return cols
