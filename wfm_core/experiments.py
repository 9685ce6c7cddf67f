"""Measured experiments in the Herzog & Leonard (2002) CSV format, and the rules that
recover each trial's protocol (kind, ramp, speed, stimulation window) from the data.

Format: one header row; column 1 `Time (s)`; then pairs `F<n> (N)` and `L<n> (mm)`
(force, and length change from the reference length) for each trial n; uniform time.
Lines before the header that start with `#` are comments, except `# wfm.<key>: <value>`,
which declare what the file holds (FILE_KEYS); an unknown `wfm.` key is an error:

    # wfm.force: passive_subtracted   every force column reads 0 N at rest: the passive
                                      force was subtracted (Herzog & Leonard 2002 Fig. 5)
    # wfm.force: total                the force the muscle bore (the default)
Nothing about particular trials is hard-coded: every trial found in a file is read and
described by the same documented rules (`describe_trial`).
"""

from __future__ import annotations

import csv
import io
import math
import re
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from wfm_core.protocols import Ramp, Stimulation, Trial
from wfm_core.safe_io import MAX_RECORDING_BYTES, InputFileError, read_text

_FORCE = re.compile(r"^F(\w+) \(N\)$")
_LENGTH = re.compile(r"^L(\w+) \(mm\)$")
_HEADER_LIKE = re.compile(r"^[A-Za-z]\w{0,15} \([\w/]{1,8}\)$")

# Rules, in one place so the docs and the code cannot disagree.
SMOOTHING_WINDOW_S = 0.05  # moving average before differentiating
RAMP_MIN_AMPLITUDE_M = 0.5e-3  # a length change smaller than this is no ramp
RAMP_EDGE_FRACTION = 0.05  # ramp edges: where 5 % and 95 % of the amplitude are crossed
STIM_SLOPE_FRACTION = 0.10  # stimulation edges: where |dF/dt| falls to 10 % of its extreme
STIM_MIN_RISE_FRACTION = 0.25  # stimulated iff force rises by 25 % of its range before any ramp
POST_RAMP_SETTLE_S = 1.0  # the force transient after a ramp is over within this time
MIN_TRIAL_SECONDS = 1.0  # a trial shorter than this cannot hold the windows the metrics score
MIN_SAMPLES = 20  # nor one with fewer samples
BASELINE_WINDOW_S = 0.5  # the start of a trial, at rest, where a force is read as its baseline
MAX_ABS_VALUE = 1e9  # no time [s], force [N] or length change [mm] of a recording is larger
MAX_LENGTH_CHANGE_MM = 1000.0  # a muscle's length change from its reference length, at most
TIME_STEP_TOLERANCE = 0.01  # the time step may vary by this share of its median (rounded times)


# What a file may declare about itself (`# wfm.<key>: <value>` before the header): each
# key and its values.
FILE_KEYS = {"force": ("total", "passive_subtracted")}


class ExperimentFileError(ValueError):
    """A measurement file that cannot be read; the message names the file and the column."""


@dataclass(frozen=True)
class MeasuredTrial:
    file: str
    trial: str  # the <n> of the F<n>/L<n> columns
    time: np.ndarray  # s
    force: np.ndarray  # N
    length_change: np.ndarray  # m, relative to the reference length
    # The file declares the passive force subtracted (`# wfm.force: passive_subtracted`):
    # compare with a model's total force minus its passive run on the same length record.
    passive_subtracted: bool = False

    @property
    def zeroed_baseline(self) -> bool:
        """Whether its force at rest reads exactly 0 N: a recording whose passive force was
        subtracted (as in Herzog & Leonard's Fig. 5), not a measured force. Enhancement
        against such a reference would include the passive force."""
        rest = self.force[self.time < self.time[0] + BASELINE_WINDOW_S]
        return bool(rest.size >= 2 and np.all(rest == 0.0))


# The length record's sensor noise (std about 0.035 mm in the HL files, nearly all above
# 10 Hz) would reach the simulated force through the stiff series spring (0.3 N at a
# fitted K_ss of 8.6 N/mm); the model is driven with the record low-passed at this
# cutoff, zero-phase (Butterworth, order 2, forward and backward). On an ideal 27 mm/s,
# 9 mm ramp sampled at 100 Hz it moves only the two corner samples by more than 1 % of
# the amplitude (0.15 mm at most).
LENGTH_CUTOFF_HZ = 10.0


def smoothed_length_change(trial: MeasuredTrial) -> np.ndarray:
    """The trial's length change [m] low-passed at LENGTH_CUTOFF_HZ, zero-phase."""
    from scipy.signal import butter, filtfilt

    fs = 1.0 / float(np.mean(np.diff(trial.time)))
    if fs <= 2 * LENGTH_CUTOFF_HZ or trial.time.size <= 9:
        return trial.length_change.copy()  # too coarse or too short to filter
    b, a = butter(2, LENGTH_CUTOFF_HZ, fs=fs)
    return filtfilt(b, a, trial.length_change)


def load_herzog_leonard(path: str | Path) -> list[MeasuredTrial]:
    """Read every trial of a file in the Herzog & Leonard format (SI units out)."""
    path = Path(path)
    where = str(path)
    try:
        text = read_text(path, MAX_RECORDING_BYTES)
    except InputFileError as exc:
        raise ExperimentFileError(str(exc)) from None
    declared, text, skipped = _declarations(text, where)
    try:
        rows = list(csv.reader(io.StringIO(text, newline="")))
    except csv.Error as exc:
        raise ExperimentFileError(f"{where}: not CSV ({exc})") from None
    if not rows or not rows[0]:
        raise ExperimentFileError(f"{where}: expected a header row and at least two data rows")
    header = _checked_header(rows[0], where)
    numbered = [(line, r) for line, r in enumerate(rows[1:], start=2 + skipped) if any(c.strip() for c in r)]
    data = _numbers(numbered, len(header), where)
    time = data[:, 0]
    _check_time(time, [line for line, _ in numbered], where)
    force_cols = {m.group(1): i for i, h in enumerate(header) if (m := _FORCE.match(h))}
    length_cols = {m.group(1): i for i, h in enumerate(header) if (m := _LENGTH.match(h))}
    if not force_cols:
        raise ExperimentFileError(f"{where}: no 'F<n> (N)' columns")
    trials = []
    for n, fi in force_cols.items():
        if n not in length_cols:
            raise ExperimentFileError(f"{where}: column 'L{n} (mm)': missing (F{n} has no length)")
        trials.append(_trial(where, n, time, data[:, fi], data[:, length_cols[n]],
                             declared.get("force") == "passive_subtracted"))
    for n in length_cols:
        if n not in force_cols:
            raise ExperimentFileError(f"{where}: column 'F{n} (N)': missing (L{n} has no force)")
    return trials


def _checked_header(row: list[str], where: str) -> list[str]:
    """The header: 'Time (s)' first, then 'F<n> (N)' and 'L<n> (mm)' columns, each once."""
    header = [h.strip() for h in row]
    if header[0] != "Time (s)":
        raise ExperimentFileError(f"{where}: column 1: expected 'Time (s)' (not a Herzog & Leonard format file)")
    for i, name in enumerate(header):
        if header.index(name) != i:
            quoted = f" {name!r}" if _HEADER_LIKE.match(name) else ""
            raise ExperimentFileError(f"{where}: column {i + 1}{quoted}: the same header as column "
                                      f"{header.index(name) + 1}")
    unknown = [i for i, h in enumerate(header[1:], 2) if not (_FORCE.match(h) or _LENGTH.match(h))]
    if unknown:
        name = header[unknown[0] - 1]
        quoted = f" {name!r}" if _HEADER_LIKE.match(name) else ""  # ours with a typo, not foreign content
        raise ExperimentFileError(f"{where}: column {unknown[0]}{quoted}: expected a header 'F<n> (N)' or "
                                  "'L<n> (mm)'")
    return header


def _numbers(numbered: list[tuple[int, list[str]]], width: int, where: str) -> np.ndarray:
    """The data rows (each with its line in the file) as numbers. An empty cell is a
    sample a shorter trial does not have (NaN, left out of that trial); a value that is
    written out must be a finite number."""
    if len(numbered) < 2:
        raise ExperimentFileError(f"{where}: expected a header row and at least two data rows")
    for line, r in numbered:
        if len(r) != width:
            raise ExperimentFileError(f"{where}: row {line}: rows do not all have {width} columns")
    data = np.full((len(numbered), width), np.nan)
    for k, (line, r) in enumerate(numbered):
        for j, cell in enumerate(r):
            text = cell.strip()
            if not text:
                continue
            try:
                value = float(text)
            except ValueError:
                raise ExperimentFileError(f"{where}: row {line}: a value that is not a number") from None
            if not (math.isfinite(value) and abs(value) <= MAX_ABS_VALUE):
                raise ExperimentFileError(f"{where}: row {line}, column {j + 1}: a value that is not finite or "
                                          f"beyond {MAX_ABS_VALUE:g}")
            data[k, j] = value
    return data


def _check_time(time: np.ndarray, lines: list[int], where: str) -> None:
    """The time column: finite, increasing, uniformly sampled (`lines`: each row's line)."""
    if not (np.isfinite(time).all() and (np.diff(time) > 0).all()):
        raise ExperimentFileError(f"{where}: column 'Time (s)': must be finite and increasing")
    steps = np.diff(time)
    if np.abs(steps - np.median(steps)).max() > TIME_STEP_TOLERANCE * np.median(steps):
        bad = int(np.argmax(np.abs(steps - np.median(steps)))) + 1
        raise ExperimentFileError(f"{where}: row {lines[bad]}: column 'Time (s)': the time step changes "
                                  f"(uniform sampling expected, {np.median(steps):g} s)")


def _trial(where: str, n: str, time: np.ndarray, force: np.ndarray, length_mm: np.ndarray,
           passive_subtracted: bool) -> MeasuredTrial:
    """Trial n from its columns: the samples where both are given, long enough, with
    length changes a muscle's (in mm)."""
    ok = np.isfinite(force) & np.isfinite(length_mm)
    span = float(time[ok][-1] - time[ok][0]) if ok.any() else 0.0
    if ok.sum() < MIN_SAMPLES or span < MIN_TRIAL_SECONDS:
        raise ExperimentFileError(f"{where}: columns F{n}/L{n}: {int(ok.sum())} samples over {span:.3g} s; "
                                  f"a trial needs at least {MIN_SAMPLES} over {MIN_TRIAL_SECONDS:g} s")
    if np.abs(length_mm[ok]).max() > MAX_LENGTH_CHANGE_MM:
        raise ExperimentFileError(f"{where}: column 'L{n} (mm)': a length change beyond "
                                  f"{MAX_LENGTH_CHANGE_MM:g} mm (not a muscle's, or not in mm)")
    return MeasuredTrial(where, n, time[ok], force[ok], length_mm[ok] * 1e-3, passive_subtracted)


def _declarations(text: str, where: str) -> tuple[dict[str, str], str, int]:
    """The `# wfm.<key>: <value>` declarations of the comment lines before the header,
    checked against FILE_KEYS; the text from the header on; and how many lines came
    before it (so that rows are still named by their line in the file)."""
    import difflib

    declared: dict[str, str] = {}
    lines = text.split("\n")
    for number, line in enumerate(lines, start=1):
        if not line.startswith("#"):
            break
        lines[number - 1] = ""
        body = line[1:].strip()
        if not body.startswith("wfm."):
            continue  # a comment
        key, sep, value = body[len("wfm."):].partition(":")
        key, value = key.strip(), value.strip()
        if key not in FILE_KEYS:
            near = difflib.get_close_matches(key, FILE_KEYS, n=1)
            hint = f" (did you mean wfm.{near[0]}?)" if near else ""
            raise ExperimentFileError(f"{where}: line {number}: unknown declaration (wfm.{', wfm.'.join(FILE_KEYS)} "
                                      f"are known){hint}")
        if not sep or value not in FILE_KEYS[key]:
            raise ExperimentFileError(f"{where}: line {number}: wfm.{key}: expected one of "
                                      f"{', '.join(FILE_KEYS[key])}")
        if key in declared:
            raise ExperimentFileError(f"{where}: line {number}: wfm.{key}: declared twice")
        declared[key] = value
    first = next((i for i, line in enumerate(lines) if line), len(lines))
    return declared, "\n".join(lines[first:]), first


def _smooth(x: np.ndarray, dt: float) -> np.ndarray:
    w = max(1, int(round(SMOOTHING_WINDOW_S / dt)))
    if w == 1:
        return x.copy()
    pad = np.pad(x, (w // 2, w - 1 - w // 2), mode="edge")
    return np.convolve(pad, np.ones(w) / w, mode="valid")


def _ramp_of(t: np.ndarray, length: np.ndarray) -> tuple[float, float, Ramp | None]:
    """Start level, end level [m] and the isovelocity ramp between them (or None).

    Rule: levels are the medians of the first and last 10 % of the trace; the ramp's
    speed is 90 % of the amplitude over the time between the 5 % and 95 % crossings,
    and its start is the 5 % crossing moved back by 5 % of the amplitude at that speed.
    """
    n = len(t)
    k = max(3, n // 10)
    start, end = float(np.median(length[:k])), float(np.median(length[-k:]))
    amp = end - start
    if abs(amp) < RAMP_MIN_AMPLITUDE_M:
        return start, start, None
    progress = (length - start) / amp
    i05 = int(np.argmax(progress >= RAMP_EDGE_FRACTION))
    i95 = int(np.argmax(progress >= 1.0 - RAMP_EDGE_FRACTION))
    speed = (1.0 - 2 * RAMP_EDGE_FRACTION) * abs(amp) / max(t[i95] - t[i05], t[1] - t[0])
    velocity = float(np.sign(amp) * speed)
    t_start = float(t[i05] - RAMP_EDGE_FRACTION * abs(amp) / speed)
    return start, end, Ramp(max(t_start, 0.0), velocity, end)


def _stimulation_of(t: np.ndarray, force: np.ndarray, ramp: Ramp | None, ramp_end: float) -> Stimulation | None:
    """The stimulation window, or None for a passive trial.

    Rule: stimulated iff the smoothed force rises, before any ramp starts (less two
    smoothing windows), by more than 25 % of the trial's force range. The window
    starts where, going back from the steepest rise, dF/dt first falls below 10 % of
    that slope; it ends where, going back from the steepest fall, |dF/dt| first falls
    below 10 % of it. The fall is searched after the force peak, and at least 1 s after
    a ramp's end so that the force transient after a stretch is not taken for it.
    """
    dt = float(t[1] - t[0])
    f = _smooth(force, dt)
    pre = t < (ramp.start - 2 * SMOOTHING_WINDOW_S if ramp is not None else t[-1] + dt)
    if pre.sum() < 3:
        return None
    rng = float(f.max() - f.min())
    if rng <= 0 or (f[pre].max() - f[pre][0]) < STIM_MIN_RISE_FRACTION * rng:
        return None
    slope = np.gradient(f, t)
    i_rise = int(np.argmax(np.where(pre, slope, -np.inf)))
    i_on = i_rise
    while i_on > 0 and slope[i_on] > STIM_SLOPE_FRACTION * slope[i_rise]:
        i_on -= 1
    i_peak = int(np.argmax(f))
    if ramp is not None:
        i_peak = max(i_peak, int(np.searchsorted(t, ramp_end + POST_RAMP_SETTLE_S)))
    i_fall = i_peak + int(np.argmin(slope[i_peak:]))
    i_off = i_fall
    while i_off > i_peak and slope[i_off] < STIM_SLOPE_FRACTION * slope[i_fall]:
        i_off -= 1
    return Stimulation(float(t[i_on]), float(t[i_off]), 1.0)


def describe_trial(m: MeasuredTrial, label: str) -> Trial:
    """The protocol `Trial` of a measured trial, by the rules above."""
    start, _end, ramp = _ramp_of(m.time, m.length_change)
    ramp_end = ramp.start + ramp.duration_from(start) if ramp else 0.0
    stim = _stimulation_of(m.time, m.force, ramp, ramp_end)
    if ramp is None:
        kind = "isometric"
    elif stim is None:
        kind = "passive_stretch" if ramp.velocity > 0 else "passive_shortening"
    else:
        kind = "active_stretch" if ramp.velocity > 0 else "active_shortening"
    duration = float(m.time[-1] - m.time[0])
    return Trial(f"{label}/{m.trial}", kind, duration, start, stim, (ramp,) if ramp else ())


def protocol_document_from_data(paths, name: str, sample_rate_hz: float, rest_s: float) -> dict:
    """A protocol document (wfm_core.protocols) of every trial in the Herzog & Leonard
    files `paths`, each described by `describe_trial`; trial ids are the file's figure
    label and the trial's number (7A/50)."""
    from wfm_core.protocols import trial_document

    trials = []
    for path in paths:
        label = Path(path).stem.replace("dataHerzogLeonard2002Figure", "")
        trials += [describe_trial(m, label) for m in load_herzog_leonard(path)]
    return {
        "name": name,
        "description": "Derived from the measured files by `wfm protocol-from-data` (rules in wfm_core.experiments).",
        "source": "; ".join(str(p) for p in paths),
        "sample_rate": {"value": sample_rate_hz, "unit": "Hz"},
        "rest_between_trials": {"value": rest_s, "unit": "s"},
        "trials": [trial_document(t) for t in trials],
    }
