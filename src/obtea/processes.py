"""Running a command under a time and a memory limit, and killing it (with its children) when
it runs over.

The time limit is on CPU time (``RLIMIT_CPU``, inherited by every process the command starts),
so a busy machine does not count against the command; a wall-clock deadline of
``wall_factor`` times the limit plus ``grace`` seconds catches a command that sleeps or waits.
The memory limit is on the address space (``RLIMIT_AS``). The command runs in its own process
group, which is killed as a whole at the deadline, and when this process is stopped (an
exception, or :func:`kill_running` from a signal handler). Linux and other POSIX systems only.

The CPU limit of the kernel counts whole seconds; a run that used more CPU time than a
sub-second ``time_limit`` counts as out of time all the same.
"""

from __future__ import annotations

import logging
import os
import resource
import signal
import subprocess
import tempfile
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass

log = logging.getLogger(__name__)

_POLL_SECONDS = 0.02
#: Process groups of the limited commands running now (killed by :func:`kill_running`).
_RUNNING: set[int] = set()
#: The signals that stop obtea (and so the commands it runs).
_STOPPING = {signal.SIGINT, signal.SIGTERM}


@dataclass
class LimitedRun:
    """How a limited command ended: ``returncode`` (negative: killed by that signal),
    its output, the CPU seconds it (and its waited-for children) used, the wall seconds, and
    whether it ran out of time (CPU limit or wall deadline)."""

    returncode: int
    stdout: str
    stderr: str
    cpu_seconds: float
    wall_seconds: float
    timed_out: bool


def run_limited(command: Sequence[str], *, time_limit: float | None, memory_mb: int | None = None,
                wall_factor: float = 3.0, grace: float = 5.0, cwd: str | None = None,
                env: dict[str, str] | None = None, stdin: str | os.PathLike | None = None) -> LimitedRun:
    """Run ``command`` to its end or its limit, reading the file ``stdin`` as its standard
    input (default none); never raises for the command's own failure."""

    def limit_resources() -> None:  # runs in the child before exec
        signal.pthread_sigmask(signal.SIG_UNBLOCK, _STOPPING)  # the command takes them as usual
        if time_limit is not None:
            seconds = max(1, int(time_limit + 0.999))
            resource.setrlimit(resource.RLIMIT_CPU, _within_hard(resource.RLIMIT_CPU, seconds, seconds + 5))
        if memory_mb is not None:
            size = int(memory_mb) * 1024 * 1024
            resource.setrlimit(resource.RLIMIT_AS, _within_hard(resource.RLIMIT_AS, size, size))

    deadline = None if time_limit is None else time.monotonic() + wall_factor * time_limit + grace
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err, \
            (open(stdin, "rb") if stdin is not None else open(os.devnull, "rb")) as source:
        started = time.monotonic()
        # Ctrl-C and SIGTERM wait until the command is on record (kill_running, _wait's
        # clean-up): one that came between its start and the record would leave it running.
        mask = signal.pthread_sigmask(signal.SIG_BLOCK, _STOPPING)
        try:
            process = subprocess.Popen(list(command), stdout=out, stderr=err, stdin=source,
                                       cwd=cwd, env=env, preexec_fn=limit_resources, start_new_session=True)
        except BaseException:
            signal.pthread_sigmask(signal.SIG_SETMASK, mask)
            raise
        _RUNNING.add(process.pid)
        status, usage, killed = _wait(process, deadline, mask)
        wall = time.monotonic() - started
        out.seek(0)
        err.seek(0)
        stdout = out.read().decode("utf-8", errors="replace")
        stderr = err.read().decode("utf-8", errors="replace")
    code = -os.WTERMSIG(status) if os.WIFSIGNALED(status) else os.WEXITSTATUS(status)
    cpu = usage.ru_utime + usage.ru_stime
    # SIGXCPU comes only from the CPU limit (rusage may read a little under it); SIGKILL from
    # the hard CPU limit, the deadline, or the kernel's out-of-memory killer.
    timed_out = killed or code == -signal.SIGXCPU or (time_limit is not None and cpu > time_limit) or (
        code == -signal.SIGKILL and time_limit is not None and cpu >= time_limit - 1)
    return LimitedRun(code, stdout, stderr, cpu, wall, timed_out)


def _within_hard(kind: int, soft: int, hard: int) -> tuple[int, int]:
    """The limits asked for, lowered to the hard limit already in force: a process that runs
    under limits itself (a benchmark's worker starting Fast Downward) may not raise them."""
    _, current = resource.getrlimit(kind)
    if current == resource.RLIM_INFINITY:
        return soft, hard
    return min(soft, current), min(hard, current)


def _wait(process: subprocess.Popen, deadline: float | None, mask: set[int]):
    """Wait for the process, killing its group at the deadline; (status, rusage, killed).
    The signal ``mask`` of before the start is put back first (a signal held back meanwhile
    is handled then, inside the clean-up)."""
    killed = False
    try:
        signal.pthread_sigmask(signal.SIG_SETMASK, mask)
        while True:
            pid, status, usage = os.wait4(process.pid, os.WNOHANG)
            if pid:
                process.returncode = 0  # reaped here; keep Popen from waiting again
                _kill_group(process.pid)  # children it left behind
                return status, usage, killed
            if deadline is not None and time.monotonic() > deadline and not killed:
                log.info("process %d passed its wall-clock deadline; killing its group", process.pid)
                _kill_group(process.pid)
                killed = True
            time.sleep(_POLL_SECONDS)
    except BaseException:
        _kill_group(process.pid)
        raise
    finally:
        _RUNNING.discard(process.pid)


@contextmanager
def deadline_alarm(seconds: float | None, error: Callable[[], BaseException]) -> Iterator[None]:
    """Raise ``error()`` in the main thread once ``seconds`` of wall time have passed, whatever
    it is doing then (a parser in a loop, a socket read); nothing when ``seconds`` is ``None``
    or outside the main thread. An alarm already set is put back, less the time spent.

    The alarm interrupts with a ``BaseException`` of its own, turned into ``error()`` here, so
    that code which catches every ``Exception`` on the way (a third-party parser) lets it pass.
    It rings again every :data:`_RING_AGAIN` seconds until the block is left: an exception
    raised while the interpreter runs a finaliser or the garbage collector is only printed
    ("Exception ignored in ..."), and the next ring then stops the work."""
    if seconds is None or threading.current_thread() is not threading.main_thread() \
            or not hasattr(signal, "setitimer"):
        yield
        return
    armed = [True]

    def expired(signum: int, frame: object) -> None:
        if armed[0]:
            raise _AlarmRang()

    started = time.monotonic()
    outer, _ = signal.getitimer(signal.ITIMER_REAL)
    previous = signal.signal(signal.SIGALRM, expired)
    try:
        signal.setitimer(signal.ITIMER_REAL, max(0.001, seconds if not outer else min(seconds, outer)), _RING_AGAIN)
        yield
    except _AlarmRang:
        armed[0] = False
        raise error() from None
    finally:
        armed[0] = False
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
        if outer:
            signal.setitimer(signal.ITIMER_REAL, max(0.001, outer - (time.monotonic() - started)))


#: Seconds between the rings of :func:`deadline_alarm` once its time is up.
_RING_AGAIN = 0.05


class _AlarmRang(BaseException):
    """The interval timer of :func:`deadline_alarm` went off."""


def kill_running() -> None:
    """Kill every limited command running now with its children (safe in a signal handler)."""
    for pid in list(_RUNNING):
        _kill_group(pid)


def _kill_group(pid: int) -> None:
    try:
        os.killpg(pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass
