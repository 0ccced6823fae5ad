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

import itertools
import math
from collections.abc import Callable, Iterable
from typing import TypeVar

from ..errors import LimitExceededError
from ..strips import Task
from .limits import Budget

T = TypeVar("T")


def _kept_with(task: Task, name: str, build: Callable[[], T], of_init: bool = True) -> T:
    """``build()``'s table, computed on first use and kept with the task under ``name``
    (recomputed if its actions or atoms were replaced or added to, or, for a table ``of_init``,
    its initial state)."""
    key = (task.init if of_init else None, id(task.actions), len(task.actions), len(task.atoms))
    cached = task.derived.get(name)
    if cached is None or cached[0] != key:
        cached = task.derived[name] = (key, build())
    return cached[1]


def hmax_of(task: Task) -> HMax:
    """The task's h_max table, kept with the task."""
    return _kept_with(task, "hmax", lambda: HMax(task))


class Relaxation:
    """The task's actions as flat arrays for the relaxed fixpoint: every action's preconditions
    (led by an always-true literal, so that none is empty) and the achievers of every literal,
    grouped by literal. They depend on the actions only, not on the initial state, so they are
    built once per task, from its ranked achiever index (:func:`relaxation_of`), and serve
    every initial state the task is planned from."""

    __slots__ = ("literals", "pre", "pre_starts", "cost", "achiever", "targets", "target_starts")

    def __init__(self, task: Task):
        import numpy as np

        # the actions in the order of the ranked achiever index OBTEA builds anyway, whose
        # literal lists then give the achievers by position (h_max needs no particular order)
        by_literal, actions = task.achievers_by_cost()
        self.literals = 2 * len(task.atoms)
        true = self.literals
        sizes = np.fromiter((len(a.pre) + 1 for a in actions), dtype=np.intp, count=len(actions))
        self.pre = np.fromiter(itertools.chain.from_iterable(itertools.chain((true,), a.pre) for a in actions),
                               dtype=np.intp, count=int(sizes.sum()))
        self.pre_starts = np.zeros(len(actions), dtype=np.intp)
        np.cumsum(sizes[:-1], out=self.pre_starts[1:])
        self.cost = np.fromiter((a.cost for a in actions), dtype=float, count=len(actions))
        achievers = sorted(by_literal.items())
        counts = np.fromiter((len(found) for _, found in achievers), dtype=np.intp, count=len(achievers))
        self.achiever = np.fromiter(itertools.chain.from_iterable(found for _, found in achievers),
                                    dtype=np.intp, count=int(counts.sum()))
        self.targets = np.fromiter((lit for lit, _ in achievers), dtype=np.intp, count=len(achievers))
        self.target_starts = np.zeros(len(achievers), dtype=np.intp)
        np.cumsum(counts[:-1], out=self.target_starts[1:])


def relaxation_of(task: Task) -> Relaxation:
    """The task's :class:`Relaxation`, kept with the task whatever its initial state."""
    return _kept_with(task, "relaxation", lambda: Relaxation(task), of_init=False)


def _init_literals(task: Task) -> list[int]:
    """The signed literal of every atom that holds in the initial state (closed world)."""
    return [atom << 1 if atom in task.init else (atom << 1) | 1 for atom in range(len(task.atoms))]


def hmax_values(arrays: Relaxation, true: list[int]) -> list[float]:
    """h_max of every signed literal from the state whose literals are ``true``: the fixpoint
    of :class:`HMax`, as a list indexed by literal (``inf``: no relaxed path reaches it)."""
    import numpy as np

    value = np.full(arrays.literals + 1, np.inf)
    value[arrays.literals] = 0.0  # the always-true literal
    value[true] = 0.0
    targets = arrays.targets
    while len(targets):
        reached = np.maximum.reduceat(value[arrays.pre], arrays.pre_starts) + arrays.cost
        lowest = np.minimum.reduceat(reached[arrays.achiever], arrays.target_starts)
        improved = lowest < value[targets]
        if not improved.any():
            break
        value[targets[improved]] = lowest[improved]
    return value[:arrays.literals].tolist()


class HMax:
    """The h_max value of every signed literal of a task, computed once, forward from init.

    The table is the fixpoint of ``h(l) = min(h0(l), min over achievers a of l of
    cost(a) + max(h(p) for p in pre(a)))`` (``h0`` = 0 for the literals of the initial state,
    ``inf`` otherwise), reached by Bellman-Ford rounds that are whole-array numpy operations
    on the task's :class:`Relaxation`: a gather and segment maximum over all preconditions, a
    gather and segment minimum over all achievers. A round costs a few array passes instead
    of a Python step per precondition, and the rounds needed are the depth of the cheapest
    relaxed plans, not their length.
    """

    __slots__ = ("_cost",)

    def __init__(self, task: Task):
        arrays = relaxation_of(task)
        value = hmax_values(arrays, _init_literals(task))
        self._cost = dict(zip(range(arrays.literals), value))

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


def h2_of(task: Task, budget: Budget | None = None) -> H2:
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

    def __init__(self, task: Task, budget: Budget | None = None):
        import numpy as np

        size = 2 * len(task.atoms)
        if size > H2_MAX_LITERALS:
            raise LimitExceededError(
                f"h^2 needs a table of {size:,} x {size:,} literal pairs, more than the limit of "
                f"{H2_MAX_LITERALS:,} literals; use --search astar (h_max) or dijkstra")
        inf = np.inf
        pairs = np.full((size, size), inf)
        true = np.array(_init_literals(task), dtype=np.intp)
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
