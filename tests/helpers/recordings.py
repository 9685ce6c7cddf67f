"""Recordings made for tests: Herzog & Leonard style CSV files, written from given
records or recorded from a model itself."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from wfm_core.driver import run_protocol
from wfm_core.evaluation import load_experiments, simulate_experiments
from wfm_core.protocols import protocol_from_document


def _q(v, u):
    return {"value": v, "unit": u}


def write_file(path, time, forces, length_changes, preamble=""):
    """A Herzog & Leonard style CSV: time [s], then F<id> [N] and L<id> [mm] per trial;
    `preamble`: lines before the header (comments, `# wfm.<key>: <value>`)."""
    header, cols = ["Time (s)"], [time]
    for trial_id in forces:
        header += [f"F{trial_id} (N)", f"L{trial_id} (mm)"]
        cols += [forces[trial_id], length_changes[trial_id] * 1e3]
    np.savetxt(path, np.column_stack(cols), delimiter=",", header=preamble + ",".join(header), comments="",
               fmt="%.9g")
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


def self_recorded_file(tmp_path, model, passive_subtracted=False):
    """The synthetic file's length records with the forces the model gives when driven
    the way `evaluate` drives it (the low-passed record): scoring must then be exact.
    `passive_subtracted`: each force less the model's own passive run on the same
    length record, and the file says so (`# wfm.force: passive_subtracted`)."""
    path = synthetic_file(tmp_path, model)
    experiments = load_experiments([str(path)], stim_on=1.0, stim_off=6.0)
    runs = simulate_experiments(model, experiments)
    forces = {e.trial.id.split("/")[-1]: r.outputs["total_force"][::10] for e, r in zip(experiments, runs)}
    preamble = ""
    if passive_subtracted:
        unstimulated = [replace(e, trial=replace(e.trial, stimulation=None)) for e in experiments]
        for e, r in zip(experiments, simulate_experiments(model, unstimulated)):
            forces[e.trial.id.split("/")[-1]] = forces[e.trial.id.split("/")[-1]] - r.outputs["total_force"][::10]
        preamble = "# recorded from the model itself\n# wfm.force: passive_subtracted\n"
    name = "self_recorded_passive_subtracted.csv" if passive_subtracted else "self_recorded.csv"
    return write_file(tmp_path / name, experiments[0].measured.time, forces,
                      {e.trial.id.split("/")[-1]: e.measured.length_change for e in experiments}, preamble)
