"""Running many independent benchmark jobs: a process pool, a progress bar, a resumable log.

A *job* is a picklable value with a ``key`` (a tuple of JSON-compatible values naming it
uniquely within a run, e.g. ``("random", 9, 1, 417)``) and a ``run()`` method that returns
the job's result rows (dicts). Everything a job computes depends on the job alone, never on
which process runs it or when, so results are the same whatever the number of workers.

With a results file, every finished job's rows are appended to it at once as JSON lines
(each row carries the job key under ``"job"``); a restarted run reads the file and skips the
jobs already there. A line cut off by an interruption is dropped on restart.

Jobs run in this process (one worker), in a local process pool, or on a ``dask.distributed``
cluster (``executor="dask"`` with the scheduler's address): the results file is written by
this process in every case, so resuming works the same way whichever executor ran the jobs.
"""

from __future__ import annotations

import json
import logging
import multiprocessing
import os
import signal
from collections.abc import Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Protocol

from ..errors import EXIT_TERMINATED, ObteaError
from ..fileio import atomic_write_text, prepare_append, read_text_file
from ..processes import kill_running

log = logging.getLogger(__name__)

Row = dict[str, Any]
EXECUTORS = ("local", "dask")


class Job(Protocol):
    @property
    def key(self) -> tuple: ...

    def run(self) -> list[Row]: ...


def default_jobs() -> int:
    """All cores this process may use (also the most workers :func:`run_jobs` starts)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


class ResultsLog:
    """The JSON-lines results file: rows of finished jobs, appended as they come."""

    def __init__(self, path: str | Path):
        self.path = Path(path)

    def load(self, repair: bool = True) -> dict[tuple, list[Row]]:
        """Rows already in the file, by job key; rewrites the file without a cut-off last line
        (with ``repair=False`` the line is only skipped: the file may be one a run is writing)."""
        if not self.path.exists():
            return {}
        lines = read_text_file(self.path, "the results file").splitlines()
        done: dict[tuple, list[Row]] = {}
        kept: list[str] = []
        for number, line in enumerate(lines, 1):
            if not line.strip():
                continue
            try:
                row = json.loads(line)
                key = tuple(row["job"])
            except (json.JSONDecodeError, KeyError, TypeError):
                if number == len(lines):
                    if repair:
                        log.warning("%s:%d: dropping a cut-off last line", self.path, number)
                        atomic_write_text(self.path, "".join(k + "\n" for k in kept))
                    break
                raise ObteaError(f"{self.path}:{number}: not a results row (JSON object with 'job')") from None
            done.setdefault(key, []).append(row)
            kept.append(line)
        return done

    def append(self, rows: list[Row]) -> None:
        """Append one job's rows as whole lines, flushed to disk before returning."""
        prepare_append(self.path)
        text = "".join(json.dumps(row, separators=(",", ":")) + "\n" for row in rows)
        with open(self.path, "a", encoding="utf-8") as handle:
            handle.write(text)
            handle.flush()
            os.fsync(handle.fileno())


def _run_job(job: Job) -> list[Row]:
    return job.run()


def run_jobs(
    jobs: Iterable[Job],
    *,
    workers: int = 1,
    results: str | Path | None = None,
    progress: bool = True,
    description: str = "bench",
    total: int | None = None,
    executor: str = "local",
    scheduler: str | None = None,
) -> list[Row]:
    """Run the jobs (skipping those the results file already holds); rows in job order.

    Jobs are consumed lazily, so a generator of jobs is never materialised beyond what the
    workers have in hand. Each row gets the job's key under ``"job"``. With
    ``executor="dask"`` the jobs go to the ``dask.distributed`` scheduler at ``scheduler``
    (``workers`` is then unused: the cluster has its own).
    """
    if workers < 1:
        raise ObteaError(f"--jobs must be at least 1 (got {workers})")
    cores = default_jobs()
    if workers > cores and executor == "local":
        log.warning("--jobs %d is more than the %d core(s) this process may use; running %d workers",
                    workers, cores, cores)
        workers = cores
    if executor not in EXECUTORS:
        raise ObteaError(f"unknown executor {executor!r}; expected one of {', '.join(EXECUTORS)}")
    if executor == "dask" and not scheduler:
        raise ObteaError("--executor dask needs --scheduler ADDRESS (e.g. tcp://10.0.0.5:8786)")
    if executor != "dask" and scheduler:
        raise ObteaError("--scheduler is for --executor dask")
    store = ResultsLog(results) if results is not None else None
    done = store.load() if store else {}
    order: list[tuple] = []
    rows_by_key: dict[tuple, list[Row]] = {}

    def pending() -> Iterator[Job]:
        for job in jobs:
            key = tuple(job.key)
            order.append(key)
            if key in done:
                rows_by_key[key] = done[key]
                bar.update(1)
            else:
                yield job

    def finish(job: Job, rows: list[Row]) -> None:
        key = list(job.key)
        for row in rows:
            row["job"] = key
        rows_by_key[tuple(job.key)] = rows
        if store:
            store.append(rows)
        bar.update(1)

    from tqdm import tqdm

    bar = tqdm(total=total, desc=description, unit="job", disable=not progress, dynamic_ncols=True)
    try:
        if executor == "dask":
            _run_dask(pending(), scheduler, finish)
        elif workers == 1:
            for job in pending():
                finish(job, job.run())
        else:
            _run_pool(pending(), workers, finish)
    finally:
        bar.close()
    return [row for key in order for row in rows_by_key.get(key, [])]


def _pool_context():
    """Forked workers where the platform has them: they inherit the parent's string-hash seed,
    so anything ordered by a set of strings comes out in the same order in every worker."""
    if "fork" in multiprocessing.get_all_start_methods():
        return multiprocessing.get_context("fork")
    return None


def _run_pool(jobs: Iterator[Job], workers: int, finish) -> None:
    """Keep ``2 * workers`` jobs in flight; finish them as they complete. When this process is
    stopped (Ctrl-C, SIGTERM, an error), every worker is stopped too."""
    with ProcessPoolExecutor(max_workers=workers, mp_context=_pool_context(), initializer=_worker_started) as pool:
        in_flight: dict[Future, Job] = {}
        try:
            for job in jobs:
                with _sigterm_blocked():  # workers are forked here: see _worker_started
                    in_flight[pool.submit(_run_job, job)] = job
                if len(in_flight) >= 2 * workers:
                    _collect(in_flight, finish, FIRST_COMPLETED)
            while in_flight:
                _collect(in_flight, finish, FIRST_COMPLETED)
        except BaseException:
            for future in in_flight:
                future.cancel()
            _stop_workers(pool)
            pool.shutdown(wait=False, cancel_futures=True)
            raise


@contextmanager
def _sigterm_blocked() -> Iterator[None]:
    """SIGTERM held back while workers are forked: a signal handled in the middle of a fork
    (inside the interpreter's at-fork hooks) is lost, in this process or in the new worker.
    A SIGTERM that arrives meanwhile is delivered when the block ends."""
    signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGTERM})
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGTERM})


def _stop_workers(pool: ProcessPoolExecutor) -> None:
    """SIGTERM to every worker process of the pool, so none outlives the command."""
    processes = getattr(pool, "_processes", None) or {}
    for process in list(processes.values()):
        try:
            process.terminate()
        except (OSError, ValueError):  # already gone
            continue


def _worker_started() -> None:
    """A worker ends at once on SIGTERM, with the limited commands it runs, and when the
    command that started it dies (even by SIGKILL). It is forked with SIGTERM blocked and the
    command's own handler (for the command's output files), so this replaces the handler,
    then lets SIGTERM through."""
    signal.signal(signal.SIGTERM, _worker_terminated)
    _die_with_parent()
    signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGTERM})


def _worker_terminated(signum: int, frame: object) -> None:
    kill_running()
    os._exit(EXIT_TERMINATED)


def _die_with_parent() -> None:
    """Ask Linux to send this process SIGTERM when its parent dies (elsewhere: nothing)."""
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)
    except (OSError, AttributeError):
        return


_PR_SET_PDEATHSIG = 1

def _run_dask(jobs: Iterator[Job], scheduler: str, finish) -> None:
    """Keep twice the cluster's threads busy with jobs; finish them here as they complete."""
    try:
        from distributed import Client, as_completed
    except ImportError:
        raise ObteaError("--executor dask needs dask.distributed (pip install 'obtea[dask]')") from None
    try:
        client = Client(scheduler, timeout="20s")
    except (OSError, TimeoutError, ValueError) as err:
        raise ObteaError(f"cannot reach the dask scheduler at {scheduler}: {err}") from None
    with client:
        threads = sum(client.nthreads().values())
        limit = 2 * max(threads, 1)
        log.info("dask scheduler %s: %d worker threads", scheduler, threads)
        in_flight: dict[Any, Job] = {}
        completed = as_completed()
        try:
            for job in jobs:
                future = client.submit(_run_job, job, pure=False)
                in_flight[future] = job
                completed.add(future)
                if len(in_flight) >= limit:
                    _finish_dask(next(completed), in_flight, finish)
            while in_flight:
                _finish_dask(next(completed), in_flight, finish)
        except BaseException:
            client.cancel(list(in_flight))
            raise


def _finish_dask(future, in_flight: dict, finish) -> None:
    job = in_flight.pop(future)
    finish(job, future.result())


def _collect(in_flight: dict[Future, Job], finish, how) -> None:
    finished, _ = wait(list(in_flight), return_when=how)
    for future in finished:
        job = in_flight.pop(future)
        finish(job, future.result())
