"""Plan-guided expansion: OBTEA's tree grown along an optimal forward plan, within its cost.

An optimal plan ``a1 … an`` from the initial state (:mod:`.forward`) gives the optimum ``C*``
and the *spine*: the goal regressed through ``an``, then through ``a(n-1)``, … Each spine
condition ``c_k`` holds in the state the plan's prefix reaches, and costs the plan's suffix
``g(c_k)``; the first one holding in the initial state costs ``C*``. These pairs are the tree's
core: from the initial state (and from every state along the plan) the tree fires the plan's
next action, at cost exactly ``C*``, since no condition of lower cost can hold there (the plan
would not be optimal). A plan step that achieves nothing the rest of the plan needs costs 0
(else the plan would not be optimal) and is left out.

Around the spine, the search goes on as OBTEA's A* (``g + h`` with h_max from the initial
state, lazy regression through :func:`.obtea.regress_cheapest`, subset pruning) seeded with
the spine's conditions, keeping only conditions with ``g + h <= C*`` — those that can lie on an
optimal plan from the initial state —
and stopping once the :class:`ExtraBudget` is spent: by default
:data:`DEFAULT_EXTRA_PER_STEP` more expanded conditions per spine condition, and no longer than
:data:`DEFAULT_EXTRA_TIME_SHARE` times the forward plan's time (docs/PDDL_BENCHMARKS.md, "The
budget of extra conditions", has the measurements behind both); under a time limit, never
longer than :data:`LIMIT_SHARE` of the time it leaves, so that a plan found close to the limit
still becomes a tree. Every
pair is still a regression of a pair expanded before it, at its cost, so from every state a
condition covers the tree reaches the goal, paying that condition's cost; unlike the full
search's tree it is not always the cheapest route from there (the cheaper one may run through
conditions the bound or the budget left out). From the initial state, and from every state
along the plan, it is optimal. The budget bounds how many other states are covered.
"""

from __future__ import annotations

import heapq
import itertools
import math
import re
import time
from dataclasses import dataclass

from ..bt import Condition as ConditionNode
from ..errors import ObteaError
from ..strips import Action, Condition, Task, condition_holds
from .forward import time_left
from .heuristic import HMax
from .limits import Budget
from .mutex import MutexIndex
from .obtea import _Achievers, _found, _queue_achievers, regress_cheapest
from .search import SubgoalSearch
from .subset_index import SubsetIndex

#: Conditions expanded beyond the spine, by default, per condition of the spine.
DEFAULT_EXTRA_PER_STEP = 5
#: The extra conditions stop, by default, once they have taken this share of the forward plan's time.
DEFAULT_EXTRA_TIME_SHARE = 1.0
#: The share of the time the limits leave after the spine (``--time-limit``, the process's CPU
#: time) that the extra conditions may take, whatever the budget: the rest builds the tree.
LIMIT_SHARE = 0.5


@dataclass(frozen=True)
class ExtraBudget:
    """How far the guided search goes beyond the spine: at most ``conditions`` expanded
    conditions, or ``per_step`` per spine condition (one of the two, ``None`` both: no count
    bound), and for no longer than ``time_share`` times the forward plan's time (``None``: no
    time bound). The count bound is deterministic; the time bound is not (it follows the
    machine's speed), and keeps the extras from outgrowing the search that found the plan."""

    conditions: int | None = None
    per_step: float | None = None
    time_share: float | None = None

    def __post_init__(self) -> None:
        for name in ("conditions", "per_step", "time_share"):
            value = getattr(self, name)
            if value is not None and not value >= 0:
                raise ObteaError(f"the guided search's extra-condition budget needs {name} of 0 or more, not {value}")
        if self.conditions is not None and self.per_step is not None:
            raise ObteaError("the guided search's extra-condition budget is a count or a count per step, not both")

    @classmethod
    def parse(cls, conditions: str, time_share: str = f"{DEFAULT_EXTRA_TIME_SHARE:g}") -> ExtraBudget:
        """The budget ``--extra-conditions`` (``N``: at most N conditions; ``K/step``: K per spine
        condition) and ``--extra-time`` (a share of the forward plan's time, or ``none``) give."""
        match = re.fullmatch(r"\s*(\d+(?:\.\d*)?)\s*(/\s*step)?\s*", conditions)
        if match is None or (match.group(2) is None and not match.group(1).isdigit()):
            raise ObteaError(f"--extra-conditions takes N (a count) or K/step (a count per plan step), "
                             f"not {conditions!r}")
        share: float | None = None
        if time_share.strip().lower() != "none":
            try:
                share = float(time_share)
            except ValueError:
                share = -1.0
            if not 0 <= share < math.inf:
                raise ObteaError(f"--extra-time takes a share of 0 or more, or 'none', not {time_share!r}")
        if match.group(2):
            return cls(per_step=float(match.group(1)), time_share=share)
        return cls(conditions=int(match.group(1)), time_share=share)

    def limit(self, spine_length: int) -> float:
        """The most extra conditions for a spine of ``spine_length`` conditions."""
        if self.conditions is not None:
            return self.conditions
        if self.per_step is not None:
            return math.ceil(self.per_step * spine_length)
        return math.inf

    def describe(self) -> str:
        """The budget as ``--extra-conditions`` and ``--extra-time`` spell it."""
        count = (f"{self.conditions}" if self.conditions is not None
                 else f"{self.per_step:g}/step" if self.per_step is not None else "unbounded")
        return count + ("" if self.time_share is None else f", {self.time_share:g}x the forward plan's time")


#: The default budget: :data:`DEFAULT_EXTRA_PER_STEP` per spine condition, within
#: :data:`DEFAULT_EXTRA_TIME_SHARE` times the forward plan's time.
DEFAULT_EXTRA_BUDGET = ExtraBudget(per_step=DEFAULT_EXTRA_PER_STEP, time_share=DEFAULT_EXTRA_TIME_SHARE)


def spine(goal: Condition, plan: list[Action], init) -> list[tuple[float, Condition, Action]]:
    """The spine's pairs ``(g, condition, action)`` from the goal backward: the goal regressed
    through the plan's relevant steps, up to the first condition holding in ``init``."""
    pairs: list[tuple[float, Condition, Action]] = []
    condition, g = goal, 0.0
    for action in reversed(plan):
        if condition_holds(condition, init) and pairs:
            break
        regressed = action.regress(condition)
        if regressed is None:
            if action.achieves.isdisjoint(condition) and action.clobbers.isdisjoint(condition):
                continue  # a step the rest of the plan does not need
            raise ObteaError(f"the forward plan's step {action.name} does not lead into the condition the rest "
                             "of the plan needs: the plan is not valid for this task")
        g += action.cost
        condition = regressed
        pairs.append((g, condition, action))
    if not condition_holds(condition, init):
        raise ObteaError("the forward plan does not start from the initial state: its first condition does not hold")
    return pairs


def plan_subgoal(task: Task, goal: Condition, plan: list[Action], heuristic: HMax,
                 mutex: MutexIndex | None = None, budget: Budget | None = None,
                 extra: ExtraBudget = DEFAULT_EXTRA_BUDGET, plan_seconds: float = 0.0) -> SubgoalSearch:
    """OBTEA's tree for ``goal`` along the optimal ``plan`` (which reaches ``goal`` and took
    ``plan_seconds`` to find), plus the conditions with ``g + h <= C*`` that the ``extra``
    budget allows; see the module docstring."""
    init = task.init
    if condition_holds(goal, init):
        return SubgoalSearch(goal, 0.0, ConditionNode(goal))
    core = spine(goal, plan, init)
    bound = core[-1][0]
    slack = bound + 1e-9 * max(1.0, abs(bound))
    by_cost = task.achievers_by_cost()
    best: dict[Condition, float] = {goal: 0.0}
    expanded: set[Condition] = {goal}
    index = SubsetIndex()
    index.add(goal, 0.0)
    pairs: list[tuple[float, Condition, Action]] = []
    via: dict[Condition, Action] = {}
    counter = itertools.count()
    frontier: list = []
    _queue_achievers(frontier, counter, _Achievers(goal, 0.0, heuristic(goal), by_cost))
    for g, condition, action in core:
        if condition in expanded:
            continue  # the plan came back to a condition (through free steps)
        best[condition] = g
        expanded.add(condition)
        index.add(condition, g)
        pairs.append((g, condition, action))
        _queue_achievers(frontier, counter, _Achievers(condition, g, heuristic(condition), by_cost))
    explored = len(core)
    added = 0
    most = extra.limit(len(core))
    stop_at = math.inf if extra.time_share is None else time.perf_counter() + extra.time_share * plan_seconds
    left = time_left(budget)
    if left is not None:  # the tree and what follows it get the other half of what the limits leave
        stop_at = min(stop_at, time.perf_counter() + left * LIMIT_SHARE)
    while frontier and added < most and frontier[0][0] <= slack and time.perf_counter() < stop_at:
        _, _, _, _, cost, item = heapq.heappop(frontier)
        if budget is not None:
            budget.check(len(best))
        if type(item) is _Achievers:
            explored += regress_cheapest(item, cost, frontier, counter, best, via, index, init, mutex, heuristic,
                                         slack)[0]
            _queue_achievers(frontier, counter, item)
            continue
        condition = item
        if condition in expanded or cost > best[condition] or index.has_subset_of(condition, cost):
            continue
        expanded.add(condition)
        index.add(condition, cost)
        pairs.append((cost, condition, via[condition]))
        added += 1
        _queue_achievers(frontier, counter, _Achievers(condition, cost, heuristic(condition), by_cost))
    return _found(goal, bound, pairs, len(expanded), explored)
