"""Independent tasks (multi-start fits, bootstrap refits, profile points) on Dask
distributed: a LocalCluster of this machine's cores by default, or an existing
scheduler (`--scheduler tcp://host:8786`) for a real cluster. One engine for every job
that outgrows one process: never a home-made pool, which would lack the retries,
scheduling and dashboards distributed has.

Each task is a pure function of its arguments, so the same job gives the same numbers
on one worker or fifty, inline or on a cluster, and a task retried after its worker
died gives the same result. Workers run single-threaded BLAS (distributed's nanny sets
OMP/OPENBLAS/MKL_NUM_THREADS=1 before a worker starts); `run_tasks` inline does the same
for its own process while it runs (`single_threaded_blas`), so a job's last digit does
not depend on where it ran.
"""

from __future__ import annotations

import contextlib
import logging
import os
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass
from typing import Any

TASK_RETRIES = 3  # a task whose worker died is run again this many times at most


class ClusterError(ValueError):
    """A cluster that cannot be reached or built as asked (the message names the option)."""


@dataclass(frozen=True)
class Task:
    id: str
    function: Callable[..., Any]
    args: tuple


def connect(scheduler: str | None, workers: int | None, warm: Callable[[], None] | None = None):
    """A Dask client: to `scheduler` (tcp://host:port) unchanged, else to a LocalCluster
    of `workers` single-threaded processes (default: this machine's cores) on loopback.
    `warm` runs once on each worker as it starts (compiling the physics there once).
    Interrupted (Ctrl-C), the cluster is closed without the warnings of its workers."""
    from distributed import Client, LocalCluster

    # The scheduler of a LocalCluster runs in this process: its INFO lines (every worker
    # added and removed) would bury the progress bar. Warnings and errors still show.
    logging.getLogger("distributed").setLevel(logging.WARNING)
    if scheduler:
        try:
            client = Client(scheduler, timeout="10s")
        except (OSError, TimeoutError) as exc:
            raise ClusterError(f"--scheduler {scheduler}: cannot reach it ({exc})") from None
    else:
        n = (os.cpu_count() or 1) if workers is None else workers
        if n < 1:
            raise ClusterError(f"--workers: need at least 1, got {n}")
        # Ctrl-C is the parent's to handle: its workers ignore SIGINT (quiet_worker) and are
        # stopped by the cluster's close; the helper processes multiprocessing starts for
        # them would otherwise warn about the semaphores of workers stopped that way.
        os.environ.setdefault("PYTHONWARNINGS", "ignore::UserWarning:multiprocessing.resource_tracker")
        # Everything on loopback, the dashboard on a free port (a second cluster on the
        # machine would otherwise contend for 8787).
        cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address="127.0.0.1:0", silence_logs=logging.WARNING)
        client = Client(cluster)
    client.register_plugin(warm_worker_plugin(warm))
    return client


@contextlib.contextmanager
def client_for(scheduler: str | None, workers: int | None, warm: Callable[[], None] | None = None
               ) -> Iterator[Any]:
    """`connect`, closed (and its LocalCluster with it) on the way out; None when a single
    local worker is asked for (no cluster: the tasks run inline)."""
    if scheduler is None and workers == 1:
        yield None
        return
    import signal
    import threading

    starting = [True]  # a cluster half-built cannot be closed: an interrupt waits until it is up
    pending: list[int] = []

    def interrupted(signum, frame) -> None:
        # Before the interrupt unwinds the client: the scheduler's and workers' reports
        # of the tasks it cancels are not errors to show (the job says it was interrupted).
        for name in ("distributed", "asyncio", "tornado"):  # the comms it cuts, and their futures
            logging.getLogger(name).setLevel(logging.CRITICAL + 1)
        if starting[0]:
            pending.append(signum)
            return
        raise KeyboardInterrupt

    main = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGINT, interrupted) if main else None
    try:
        client = connect(scheduler, workers, warm)
        starting[0] = False
        try:
            if pending:
                raise KeyboardInterrupt
            yield client
        finally:
            cluster = getattr(client, "cluster", None)
            client.close()
            if cluster is not None:
                cluster.close()
    finally:
        if main:
            signal.signal(signal.SIGINT, previous)


def warm_model(kind: str, params, topology: str | None) -> None:
    """Compile (or load from the cache) what a fit of `kind` runs, once per worker."""
    from wfm_core.models import make_model
    from wfm_core.models.warm import exercise

    exercise(make_model(kind, params, topology=topology))


def warm_worker_plugin(warm: Callable[[], None] | None):
    """A Dask worker plugin for every worker, those running and those that start later
    (a worker restarted after a crash): it ignores SIGINT (a Ctrl-C at the terminal
    reaches the whole process group; the client ends the job) and runs `warm`, if any."""
    from distributed.diagnostics.plugin import WorkerPlugin

    class WarmWorker(WorkerPlugin):
        name = "wfm-warm-models"

        def setup(self, worker) -> None:
            import signal
            import threading

            if threading.current_thread() is threading.main_thread():
                signal.signal(signal.SIGINT, signal.SIG_IGN)
            # What goes wrong in a task comes back to the client as its exception, which the
            # job reports; the worker's own lines about it (and about a job interrupted:
            # tasks cancelled, a scheduler gone before its heartbeat) would only repeat it.
            logging.getLogger("distributed").setLevel(logging.CRITICAL)
            if warm is not None:
                warm()

    return WarmWorker()


BLAS_THREAD_VARIABLES = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")


@contextlib.contextmanager
def single_threaded_blas() -> Iterator[None]:
    """This process's BLAS on one thread while the block runs, as on a Dask worker: a
    multi-threaded BLAS may sum in another order and move a fit's last digits."""
    from threadpoolctl import threadpool_limits

    with threadpool_limits(limits=1, user_api="blas"):
        yield


def run_tasks(tasks: Sequence[Task], client, on_result: Callable[[Task, Any], None], *, key_prefix: str,
              shared_types: tuple[type, ...] = ()) -> None:
    """Run `tasks`: inline, in order, when `client` is None; else on the Dask cluster,
    each result handed to `on_result` as it completes. Arguments of `shared_types` (the
    measured experiments, a point fit) are sent to the workers once, not with every
    task. A task whose worker dies is retried elsewhere (TASK_RETRIES)."""
    if client is None:
        with single_threaded_blas():
            for task in tasks:
                on_result(task, task.function(*task.args))
        return
    from distributed import as_completed

    shared: dict[int, Any] = {}
    futures = {}
    for task in tasks:
        args = []
        for arg in task.args:
            if shared_types and isinstance(arg, shared_types):
                if id(arg) not in shared:
                    shared[id(arg)] = client.scatter(arg, broadcast=True, hash=False)
                arg = shared[id(arg)]
            args.append(arg)
        future = client.submit(task.function, *args, key=f"{key_prefix}-{task.id}", pure=False,
                               retries=TASK_RETRIES)
        futures[future] = task
    for future in as_completed(futures):
        on_result(futures[future], future.result())
