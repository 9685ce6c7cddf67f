"""wfm uncertainty: bootstrap intervals cover planted parameters, a parameter the data
cannot see has a flat profile, the result does not depend on how many workers ran it or
on a worker killed mid-run, a rerun resumes, and bad input is refused in one line."""

from __future__ import annotations

import json
import os
import signal
import threading
import time
from dataclasses import replace

import numpy as np
import pytest
import yaml

from tests.helpers import CAT
from tests.helpers.recordings import self_recorded_file
from wfm_core import uncertainty as u
from wfm_core.cli import main
from wfm_core.cluster import connect
from wfm_core.evaluation import load_experiments
from wfm_core.models import make_model
from wfm_core.parameters import parameter_set_from_document

FREE = ("titin_exp_rate", "ce_damping")
TRUTH = {"titin_exp_rate": 260.0, "ce_damping": 90.0}
NOISE_N = 0.05  # white measurement noise added to the model's own force [N]


def start_set(free=FREE):
    doc = yaml.safe_load(CAT.read_text())
    for name, entry in doc["parameters"].items():
        entry["fit"] = name in free
    return parameter_set_from_document(doc, str(CAT))


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    """Experiments recorded from the model with TRUTH planted (noise-free), and the file."""
    folder = tmp_path_factory.mktemp("uncertainty")
    path = self_recorded_file(folder, make_model("wfm-exp", start_set().with_values(**TRUTH), topology="parallel"))
    return load_experiments([str(path)], stim_on=1.0, stim_off=6.0), path


def noisy_problem(experiments, seed: int, max_evaluations: int = 12, free=FREE) -> u.Problem:
    rng = np.random.default_rng(seed)
    noisy = [replace(e, measured=replace(e.measured, force=e.measured.force + rng.normal(0.0, NOISE_N,
                                                                                         e.measured.force.size)))
             for e in experiments]
    return u.Problem("wfm-exp", start_set(free), noisy, "parallel", 1e-3, max_evaluations)


def bootstrap(problem: u.Problem, n: int, out, client=None, seed: int = 0) -> dict:
    point = u.point_fit(problem)
    job = u.plan(problem, point, "bootstrap", n, seed, [], 0, {"test": "bootstrap", "n": n, "seed": seed})
    u.run_job(job, client, out, stream=None)
    return u.summarise(problem, point, job, "bootstrap")


def test_bootstrap_intervals_cover_planted_parameters_about_95_percent_of_the_time(recorded, tmp_path):
    experiments, _ = recorded
    cases, covered, widths = 12, [], []
    for case in range(cases):
        summary = bootstrap(noisy_problem(experiments, seed=100 + case), 39, tmp_path / f"case{case}.json")
        for name, value in TRUTH.items():
            p = summary["parameters"][name]
            covered.append(p["low"] <= value <= p["high"])
            widths.append((p["high"] - p["low"]) / value)
    coverage = float(np.mean(covered))
    # 24 intervals at a nominal 95 %: fewer than 19 covered has a probability under 1 %.
    assert coverage >= 19 / 24, coverage
    # ... and not by being wide: the noise is small, so are the intervals.
    assert np.median(widths) < 0.1, np.median(widths)


def test_a_parameter_the_data_cannot_see_has_a_flat_profile(recorded, tmp_path):
    """The isometric trial holds one length from the start, where the passive element
    starts relaxed: the time course of its relaxation never shows, so its time constant
    has a flat profile ('not identified'); the strength does not."""
    experiments, _ = recorded
    isometric = [e for e in experiments if e.trial.kind == "isometric"]
    free = ("passive_relaxation_time_constant", "max_isometric_force")
    problem = u.Problem("wfm-exp", start_set(free), isometric, "parallel", 1e-3, 12)
    point = u.point_fit(problem)
    job = u.plan(problem, point, "profile", 0, 0, list(free), 5, {"test": "flat"})
    u.run_job(job, None, tmp_path / "profile.json", stream=None)
    profiles = u.summarise(problem, point, job, "profile")["profiles"]
    flat = profiles["passive_relaxation_time_constant"]
    assert not flat["identified"] and flat["verdict"].startswith("not identified")
    assert max(flat["cost_N2"]) <= flat["threshold_N2"]
    strength = profiles["max_isometric_force"]
    assert strength["identified"] and max(strength["cost_N2"]) > 10 * strength["threshold_N2"]
    low, high = strength["interval"]
    assert low < point.params.si("max_isometric_force") < high
    assert min(strength["values"]) < low and high < max(strength["values"])


def test_the_same_job_gives_the_same_result_on_one_or_two_workers_and_with_a_worker_killed(recorded, tmp_path):
    """Inline, on a LocalCluster of 1 and of 2 workers, on an existing cluster reached by
    its address, and with a worker SIGKILLed mid-run: the same summary."""
    experiments, _ = recorded
    problem = noisy_problem(experiments, seed=7, max_evaluations=6)
    point = u.point_fit(problem)

    def job():
        return u.plan(problem, point, "bootstrap", 8, 3, [], 0, {"test": "workers"})

    results = {}
    for workers in (1, 2):
        client = connect(None, workers)
        try:
            j = job()
            u.run_job(j, client, tmp_path / f"w{workers}.json", stream=None)
            results[workers] = u.summarise(problem, point, j, "bootstrap")
        finally:
            client.close()
    assert results[1] == results[2]
    inline = job()
    u.run_job(inline, None, tmp_path / "inline.json", stream=None)
    assert u.summarise(problem, point, inline, "bootstrap") == results[1]

    # An existing cluster, reached by its address (--scheduler): the same job, unchanged.
    from distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1",
                      dashboard_address="127.0.0.1:0") as cluster:
        client = connect(cluster.scheduler_address, None)
        try:
            remote = job()
            u.run_job(remote, client, tmp_path / "remote.json", stream=None)
        finally:
            client.close()
    assert u.summarise(problem, point, remote, "bootstrap") == results[1]

    # A worker killed (SIGKILL) once the first results are in: its tasks run again.
    client = connect(None, 2)
    try:
        killed = job()
        out = tmp_path / "killed.json"
        done = threading.Event()
        runner = threading.Thread(target=lambda: (u.run_job(killed, client, out, stream=None), done.set()))
        runner.start()
        deadline = time.monotonic() + 120
        while not killed.results and time.monotonic() < deadline:
            time.sleep(0.01)
        pids = client.run(os.getpid)
        os.kill(next(iter(pids.values())), signal.SIGKILL)
        at_kill = len(killed.results)
        runner.join(300)
        assert done.is_set(), "the run did not finish after a worker was killed"
        assert at_kill < 8  # the kill landed mid-run
        assert u.summarise(problem, point, killed, "bootstrap") == results[1]
    finally:
        client.close()


def test_a_rerun_resumes_from_the_checkpoint_and_another_job_is_refused(recorded, tmp_path):
    experiments, _ = recorded
    problem = noisy_problem(experiments, seed=11, max_evaluations=4)
    point = u.point_fit(problem)
    out = tmp_path / "u.json"
    first = u.plan(problem, point, "bootstrap", 3, 0, [], 0, {"test": "resume", "n": 3})
    u.run_job(first, None, out, stream=None)
    doc = json.loads(out.read_text())
    assert sorted(doc["tasks"]) == ["boot-0", "boot-1", "boot-2"]
    # The same job with one more replicate: the three are taken from the file, not refitted.
    again = u.plan(problem, point, "bootstrap", 4, 0, [], 0, {"test": "resume", "n": 3})
    u.load_checkpoint(out, again)
    assert set(again.results) == {"boot-0", "boot-1", "boot-2"}
    calls = []
    again.tasks = [replace(t, function=lambda *a, f=t.function: (calls.append(1), f(*a))[1]) for t in again.tasks]
    u.run_job(again, None, out, stream=None)
    assert len(calls) == 1 and again.results["boot-1"] == first.results["boot-1"]
    other = u.plan(problem, point, "bootstrap", 3, 1, [], 0, {"test": "resume", "n": 3, "seed": 1})
    with pytest.raises(u.UncertaintyError, match="another job"):
        u.load_checkpoint(out, other)


def test_a_finished_job_rerun_opens_no_cluster_and_an_unfinished_one_does(recorded, tmp_path):
    """The cluster (workers started, the model compiled on each) is opened only when fits
    remain: a finished job's rerun gives its summary at once."""
    import contextlib

    experiments, _ = recorded
    problem = noisy_problem(experiments, seed=11, max_evaluations=4)
    out = tmp_path / "u.json"
    opened = []

    @contextlib.contextmanager
    def cluster():
        opened.append(1)
        yield None  # the fits inline

    description = {"test": "lazy cluster", "n": 2}
    first = u.study(problem, "bootstrap", 2, 0, [], 0, description, out, cluster, stream=None)
    assert opened == [1]
    again = u.study(problem, "bootstrap", 2, 0, [], 0, description, out, cluster, stream=None)
    assert opened == [1] and again == first


def test_the_command_writes_intervals_and_refuses_bad_input_in_one_line(recorded, tmp_path, capsys):
    _, path = recorded
    params = tmp_path / "start.yaml"
    doc = yaml.safe_load(CAT.read_text())
    for name, entry in doc["parameters"].items():
        entry["fit"] = name in FREE
    params.write_text(yaml.safe_dump(doc))
    common = ["uncertainty", "--model", "wfm-exp", "--topology", "parallel", "--params", str(params), "--data",
              str(path), "--stim-on", "1.0", "--stim-off", "6.0", "--max-evals", "4"]
    out = tmp_path / "u.json"
    assert main([*common, "--n", "3", "--workers", "1", "--out", str(out)]) == 0
    summary = json.loads(out.read_text())["summary"]
    assert set(summary["parameters"]) == set(FREE) and summary["replicates"] == 3
    capsys.readouterr()
    for extra, needle in ((["--method", "profile", "--parameters", "no_such_parameter"], "--parameters"),
                          (["--n", "0"], "--n"),
                          (["--scheduler", "tcp://127.0.0.1:9"], "--scheduler")):
        assert main([*common, *extra, "--out", str(tmp_path / "bad.json")]) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and needle in err[0], err


def test_without_pfe_windows_leaves_out_what_follows_the_passive_reading_time(recorded):
    from wfm_core.metrics import passive_reading_time

    experiments, _ = recorded
    trimmed = u.without_pfe_windows(experiments)
    for before, after in zip(experiments, trimmed):
        t = before.measured.time - before.measured.time[0]
        if before.trial.stimulation is None:
            assert after is before
            continue
        cut = passive_reading_time(t, before.trial)
        kept = after.measured.time - before.measured.time[0]
        assert kept.size == int((t < cut).sum()) and kept.size < t.size and kept.max() < cut
        np.testing.assert_array_equal(after.measured.force, before.measured.force[: kept.size])
