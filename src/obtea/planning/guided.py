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
state, lazy regression, subset pruning) seeded with the spine's conditions, keeping only
conditions with ``g + h <= C*`` — those that can lie on an optimal plan from the initial state —
and stopping after ``extra`` more expanded conditions (:data:`DEFAULT_EXTRA_CONDITIONS`). Every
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

from ..bt import Condition as ConditionNode
from ..errors import ObteaError
from ..strips import Action, Condition, Task, condition_holds
from .heuristic import HMax
from .limits import Budget
from .mutex import MutexIndex
from .obtea import _Achievers, _false_in, _found, _queue_achievers
from .search import SubgoalSearch
from .search import regressed as _regressed
from .subset_index import SubsetIndex

#: Conditions expanded beyond the spine, by default.
DEFAULT_EXTRA_CONDITIONS = 1000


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
                 extra: int = DEFAULT_EXTRA_CONDITIONS) -> SubgoalSearch:
    """OBTEA's tree for ``goal`` along the optimal ``plan`` (which reaches ``goal``), plus up to
    ``extra`` conditions with ``g + h <= C*``; see the module docstring."""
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
    while frontier and added < extra and frontier[0][0] <= slack:
        _, _, _, _, cost, item = heapq.heappop(frontier)
        if budget is not None:
            budget.check(len(best))
        if type(item) is _Achievers:
            parent = item.condition
            for action in item.take_cheapest():
                regressed = _regressed(action, parent, mutex)
                if regressed is None:
                    continue
                explored += 1
                new_cost = cost + action.cost
                if new_cost >= best.get(regressed, math.inf) or index.has_subset_of(regressed, new_cost):
                    continue
                h = heuristic(regressed)
                if new_cost + h > slack:
                    continue  # on no plan from the initial state as cheap as the optimum
                best[regressed] = new_cost
                via[regressed] = action
                entry = (new_cost + h, _false_in(regressed, init), -new_cost, next(counter), new_cost, regressed)
                heapq.heappush(frontier, entry)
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
