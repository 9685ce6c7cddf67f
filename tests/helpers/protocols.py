"""The one protocol harness: a protocol exercising every behaviour the physics tests
check, built as data and run through the driver on any model."""

from __future__ import annotations

from functools import cache

from wfm_core.protocols import Protocol, protocol_from_document

STIM_END = 2.5  # s
RAMP_START = 1.2  # s
RAMP_DURATION = 0.3  # s
# Lengths scale with the muscle: 6 mm for the cat soleus (l_opt 42.86 mm).
AMPLITUDE_PER_L_OPT = 0.14
RAMP_END = RAMP_START + RAMP_DURATION  # s


def _q(v, u):
    return {"value": v, "unit": u}


def _trial(tid, kind, start, ramp_to=None, stim=True, duration=3.0):
    ramps = []
    if ramp_to is not None:
        speed = (ramp_to - start) / RAMP_DURATION
        ramps = [{"start": _q(RAMP_START, "s"), "velocity": _q(speed, "mm/s"), "end_length_change": _q(ramp_to, "mm")}]
    stimulation = {"start": _q(0.1, "s"), "end": _q(STIM_END, "s"), "activation": 1.0} if stim else None
    return {"id": tid, "kind": kind, "duration": _q(duration, "s"), "start_length_change": _q(start, "mm"),
            "stimulation": stimulation, "ramps": ramps}


def harness_protocol(offset_mm: float = 0.0, long_hold_s: float = 3.0, l_opt_mm: float = 42.86) -> Protocol:
    """Stretch, shortening and their isometric references, a passive stretch and a
    long isometric hold, all `offset_mm` from the reference length; the ramps span
    AMPLITUDE_PER_L_OPT optimal fiber lengths in RAMP_DURATION."""
    o = offset_mm
    amplitude = AMPLITUDE_PER_L_OPT * l_opt_mm
    doc = {
        "name": "physics_harness", "sample_rate": _q(1000, "Hz"), "rest_between_trials": _q(1, "s"),
        "trials": [
            _trial("stretch", "active_stretch", o, o + amplitude),
            _trial("iso_long", "isometric", o + amplitude),
            _trial("shortening", "active_shortening", o + amplitude, o),
            _trial("iso_short", "isometric", o),
            _trial("passive", "passive_stretch", o, o + amplitude, stim=False),
            {**_trial("hold", "isometric", o, duration=long_hold_s + 0.5),
             "stimulation": {"start": _q(0.1, "s"), "end": _q(long_hold_s, "s"), "activation": 1.0}},
        ],
    }
    return protocol_from_document(doc, "<physics harness>")


def amplitude_series(amplitudes_mm: tuple[float, ...], duration_s: float = 5.0) -> Protocol:
    """For each amplitude A [mm]: a stretch by A at full activation centred on the
    reference length, its isometric reference at the final length and its passive
    stretch (trial ids "stretch A", "isometric A", "passive A")."""
    trials = [t for a in amplitudes_mm for t in (
        _trial(f"stretch {a}", "active_stretch", -a / 2, a / 2, duration=duration_s),
        _trial(f"isometric {a}", "isometric", a / 2, duration=duration_s),
        _trial(f"passive {a}", "passive_stretch", -a / 2, a / 2, stim=False, duration=duration_s))]
    return protocol_from_document({"name": "amplitudes", "sample_rate": _q(1000, "Hz"),
                                   "rest_between_trials": _q(1, "s"), "trials": trials}, "<amplitude series>")


@cache
def cached_protocol(offset_mm: float = 0.0, long_hold_s: float = 3.0, l_opt_mm: float = 42.86) -> Protocol:
    return harness_protocol(offset_mm, long_hold_s, l_opt_mm)


def protocol_for(model, long_hold_s: float = 6.0) -> Protocol:
    """The harness scaled to the model's optimal fiber length."""
    return cached_protocol(0.0, long_hold_s, round(float(model.p["optimal_fiber_length"]) * 1e3, 6))
