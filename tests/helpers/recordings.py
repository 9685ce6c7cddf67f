"""Recordings made for tests: Herzog & Leonard style CSV files, written from given
records or recorded from a model itself."""

from __future__ import annotations

import numpy as np

from wfm_core.driver import run_protocol
from wfm_core.evaluation import load_experiments, simulate_experiments
from wfm_core.protocols import protocol_from_document


def _q(v, u):
    return {"value": v, "unit": u}


def write_file(path, time, forces, length_changes):
    """A Herzog & Leonard style CSV: time [s], then F<id> [N] and L<id> [mm] per trial."""
    header, cols = ["Time (s)"], [time]
    for trial_id in forces:
        header += [f"F{trial_id} (N)", f"L{trial_id} (mm)"]
        cols += [forces[trial_id], length_changes[trial_id] * 1e3]
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=",".join(header), comments="", fmt="%.9g")
    return path


def synthetic_file(tmp_path, model):
    """A Herzog & Leonard style file (100 Hz) recorded from the model itself, driven by
    exact ramps."""
    stim = {"start": _q(1.0, "s"), "end": _q(6.0, "s"), "activation": 1.0}
    ramp = [{"start": _q(2.5, "s"), "velocity": _q(9.0, "mm/s"), "end_length_change": _q(9.0, "mm")}]
    trials = [
        {"id": "1", "kind": "active_stretch", "duration": _q(9.0, "s"), "start_length_change": _q(0, "mm"),
         "stimulation": stim, "ramps": ramp},
        {"id": "2", "kind": "isometric", "duration": _q(9.0, "s"), "start_length_change": _q(9, "mm"),
         "stimulation": stim, "ramps": []},
        {"id": "3", "kind": "passive_stretch", "duration": _q(9.0, "s"), "start_length_change": _q(0, "mm"),
         "stimulation": None, "ramps": ramp},
    ]
    protocol = protocol_from_document({"name": "synthetic", "sample_rate": _q(100, "Hz"),
                                       "rest_between_trials": _q(1, "s"), "trials": trials}, "<synthetic>")
    runs = run_protocol(model, protocol, dt=1e-3)
    ref = model.p["reference_length"]
    return write_file(tmp_path / "synthetic.csv", runs[0].time[::10],
                       {r.trial.id: r.outputs["total_force"][::10] for r in runs},
                       {r.trial.id: r.length[::10] - ref for r in runs})


def self_recorded_file(tmp_path, model):
    """The synthetic file's length records with the forces the model gives when driven
    the way `evaluate` drives it (the low-passed record): scoring must then be exact."""
    path = synthetic_file(tmp_path, model)
    experiments = load_experiments([str(path)], stim_on=1.0, stim_off=6.0)
    runs = simulate_experiments(model, experiments)
    return write_file(tmp_path / "self_recorded.csv", experiments[0].measured.time,
                       {e.trial.id.split("/")[-1]: r.outputs["total_force"][::10] for e, r in zip(experiments, runs)},
                       {e.trial.id.split("/")[-1]: e.measured.length_change for e in experiments})
