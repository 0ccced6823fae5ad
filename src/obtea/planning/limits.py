"""Limits on one planning call: wall-clock time and the number of conditions a search stores.

A search that would run for hours or fill the memory stops with a
:class:`~obtea.errors.LimitExceededError` that says which limit was reached and how far the
search got. The searches call :meth:`Budget.check` once per popped condition: the condition
count is compared every time (it bounds memory), the clock is read every
:data:`CLOCK_EVERY` pops (cheap enough to be invisible in the timings).

:func:`~obtea.planning.plan` takes ``limits=``; without it the process-wide default applies,
which ``obtea bench`` sets from ``--time-limit`` and ``--max-conditions`` for the duration of
a run (forked workers inherit it, so every problem gets the same limits). The library default
is no limit.
"""

from __future__ import annotations

import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

from ..errors import LimitExceededError

#: Pops between two readings of the clock.
CLOCK_EVERY = 256


@dataclass(frozen=True)
class SearchLimits:
    """``seconds``: wall-clock time for planning one goal (all its sub-goals); ``max_conditions``:
    conditions one sub-goal's search may store. ``None`` means no limit."""

    seconds: float | None = None
    max_conditions: int | None = None

    def start(self) -> Budget:
        """The budget of a planning call starting now."""
        deadline = None if self.seconds is None else time.monotonic() + self.seconds
        return Budget(self, deadline)


_default = SearchLimits()


def default_limits() -> SearchLimits:
    """The limits :func:`~obtea.planning.plan` applies when given none."""
    return _default


@contextmanager
def limits_as_default(limits: SearchLimits) -> Iterator[None]:
    """Make ``limits`` the process-wide default inside the block (the benchmarks do, from
    their options; forked workers inherit it)."""
    global _default
    previous, _default = _default, limits
    try:
        yield
    finally:
        _default = previous


class Budget:
    """The running limits of one planning call; ``where`` names the sub-goal in messages."""

    __slots__ = ("limits", "deadline", "pops", "where")

    def __init__(self, limits: SearchLimits, deadline: float | None):
        self.limits = limits
        self.deadline = deadline
        self.pops = 0
        self.where = ""

    def check(self, stored: int) -> None:
        """Called once per popped condition with the number of conditions the search stores."""
        self.pops += 1
        cap = self.limits.max_conditions
        if cap is not None and stored > cap:
            raise LimitExceededError(
                f"planning stopped: the search{self.where} stored {stored:,} conditions, more than "
                f"the limit of {cap:,} (raise it with --max-conditions, or plan a smaller goal)"
            )
        if self.deadline is not None and self.pops % CLOCK_EVERY == 0 and time.monotonic() > self.deadline:
            raise LimitExceededError(
                f"planning stopped: the time limit of {self.limits.seconds:g} s was reached with "
                f"{stored:,} conditions stored{self.where} (raise it with --time-limit)"
            )

    def check_time(self, what: str) -> None:
        """The time limit alone, for work before the search (``what`` says which)."""
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise LimitExceededError(
                f"planning stopped: the time limit of {self.limits.seconds:g} s was reached {what} "
                "(raise it with --time-limit)"
            )
