"""h_max from the initial state: an admissible, consistent estimate for the backward search.

``h(l)`` is the cost of the cheapest relaxed path from the initial state to a state where
the signed literal ``l`` holds, a relaxed path needing only the most expensive precondition
of each action (Bonet & Geffner's h_max; HSPr uses it the same way for regression). For a
condition, ``h(c) = max(h(l) for l in c)``: no real plan from the initial state reaches a state
satisfying ``c`` more cheaply, and ``h(c) <= cost(a) + h(regression of c through a)``, so A*
ordered by ``g + h`` pops every condition with its cheapest ``g``. ``h = inf`` marks a literal
no relaxed path reaches: a condition holding one can never be reached from the initial state.
"""

from __future__ import annotations

import heapq
import math
from collections import defaultdict
from collections.abc import Callable, Iterable
from typing import TypeVar

from ..errors import LimitExceededError
from ..strips import Task
from .limits import Budget

T = TypeVar("T")


def _kept_with(task: Task, name: str, build: Callable[[], T]) -> T:
    """``build()``'s table, computed on first use and kept with the task under ``name``
    (recomputed if its initial state or actions were replaced)."""
    key = (task.init, id(task.actions), len(task.actions))
    cached = task.derived.get(name)
    if cached is None or cached[0] != key:
        cached = task.derived[name] = (key, build())
    return cached[1]


def hmax_of(task: Task) -> "HMax":
    """The task's h_max table, kept with the task."""
    return _kept_with(task, "hmax", lambda: HMax(task))


class HMax:
    """The h_max value of every signed literal of a task, computed once, forward from init."""

    __slots__ = ("_cost",)

    def __init__(self, task: Task):
        cost: dict[int, float] = {}
        frontier: list[tuple[float, int]] = []
        for atom in range(len(task.atoms)):
            lit = atom << 1 if atom in task.init else (atom << 1) | 1
            cost[lit] = 0.0
            frontier.append((0.0, lit))
        waiting: defaultdict[int, list[int]] = defaultdict(list)  # literal -> actions needing it
        missing = []
        for index, action in enumerate(task.actions):
            missing.append(len(action.pre))
            for lit in action.pre:
                waiting[lit].append(index)
            if not action.pre:
                frontier.extend((action.cost, lit) for lit in action.achieves)
        heapq.heapify(frontier)
        done: set[int] = set()
        actions = task.actions
        while frontier:
            value, lit = heapq.heappop(frontier)
            if lit in done:
                continue
            done.add(lit)
            cost[lit] = value
            for index in waiting.get(lit, ()):
                missing[index] -= 1
                if missing[index] == 0:  # every precondition reached; this one was the dearest
                    action = actions[index]
                    reached = value + action.cost
                    for achieved in action.achieves - done:  # most already hold initially
                        if reached < cost.get(achieved, math.inf):
                            cost[achieved] = reached
                            heapq.heappush(frontier, (reached, achieved))
        self._cost = {lit: cost[lit] for lit in done}

    def literal(self, lit: int) -> float:
        return self._cost.get(lit, math.inf)

    def __call__(self, condition: Iterable[int]) -> float:
        """h_max of a condition (0 for the empty one, ``inf`` when unreachable)."""
        cost = self._cost
        value = 0.0
        for lit in condition:
            found = cost.get(lit)
            if found is None:
                return math.inf
            if found > value:
                value = found
        return value


#: h^2 keeps a value for every pair of signed literals; above this many literals (twice the
#: atoms) the table would not fit comfortably in memory, and ``astar-h2`` is refused.
H2_MAX_LITERALS = 4000


def h2_of(task: Task, budget: "Budget | None" = None) -> "H2":
    """The task's h^2 table, kept with the task; ``budget``'s time limit is checked after
    every sweep over the actions."""
    return _kept_with(task, "h2", lambda: H2(task, budget))


class H2:
    """h^2 from the initial state (Haslum & Geffner 2000): the cost of the dearest *pair* of a
    condition's literals, each pair's cost being that of the cheapest relaxed path that makes
    both true together. It dominates h_max and is still admissible and consistent for
    regression (HSPr*); a pair it rates unreachable is a mutex no invariant needed to name,
    so every condition holding it is dropped.

    The table is over signed literals (a negative literal is a proposition of its own, made
    true by the deleting actions), computed by Bellman-Ford sweeps over the actions until no
    value falls, with one numpy row operation per action and literal it achieves.
    """

    __slots__ = ("_pairs", "_np")

    def __init__(self, task: Task, budget: "Budget | None" = None):
        import numpy as np

        size = 2 * len(task.atoms)
        if size > H2_MAX_LITERALS:
            raise LimitExceededError(
                f"h^2 needs a table of {size:,} x {size:,} literal pairs, more than the limit of "
                f"{H2_MAX_LITERALS:,} literals; use --search astar (h_max) or dijkstra")
        inf = np.inf
        pairs = np.full((size, size), inf)
        true = np.array([atom << 1 if atom in task.init else (atom << 1) | 1 for atom in range(len(task.atoms))],
                        dtype=np.intp)
        pairs[np.ix_(true, true)] = 0.0
        compiled = []
        for action in task.actions:
            pre = np.array(sorted(action.pre), dtype=np.intp)
            achieved = np.array(sorted(action.achieves), dtype=np.intp)
            if not len(achieved):
                continue
            kept = np.ones(size, dtype=bool)
            kept[achieved] = False
            kept[np.array(sorted(action.clobbers), dtype=np.intp)] = False
            compiled.append((pre, achieved, kept, float(action.cost)))
        changed = True
        while changed:
            changed = False
            if budget is not None:
                budget.check_time(f"while computing h^2 ({size:,} literals, {len(compiled):,} actions)")
            for pre, achieved, kept, cost in compiled:
                if len(pre):
                    before = pairs[np.ix_(pre, pre)].max()
                    if before == inf:
                        continue
                    # a literal q that the action leaves alone must hold beside the precondition
                    beside = np.maximum(pairs[pre].max(axis=0), before)
                else:
                    before = 0.0
                    beside = pairs.diagonal().copy()
                value = before + cost
                block = pairs[np.ix_(achieved, achieved)]
                if (block > value).any():
                    pairs[np.ix_(achieved, achieved)] = np.minimum(block, value)
                    changed = True
                beside = np.where(kept, beside + cost, inf)
                rows = pairs[achieved]
                lower = rows > beside
                if lower.any():
                    rows = np.minimum(rows, beside)
                    pairs[achieved] = rows
                    pairs[:, achieved] = rows.T
                    changed = True
        self._pairs = pairs
        self._np = np  # imported on first use only: numpy costs start-up time elsewhere

    def __call__(self, condition: Iterable[int]) -> float:
        """h^2 of a condition: its dearest literal or pair (0 when empty, ``inf`` if unreachable)."""
        np = self._np
        literals = np.fromiter(condition, dtype=np.intp)
        if not len(literals):
            return 0.0
        return float(self._pairs[np.ix_(literals, literals)].max())
