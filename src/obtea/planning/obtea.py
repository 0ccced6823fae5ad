"""OBTEA: optimal behavior-tree expansion for one conjunctive sub-goal (the paper's Algorithm 1).

A Dijkstra search backward from the sub-goal over *conditions* (sets of signed literals):

* the cost map ``D`` holds the cheapest known cost of reaching the sub-goal from any state
  satisfying a condition; it is relaxed with ``D(c) + cost(a) < D(c_a)``;
* popping the cheapest condition *expands* it: the pair ``Sequence(c, a)`` joins the
  sub-goal's fallback (``a`` being the action whose regression gave ``c`` its cost), and the
  search stops as soon as the expanded condition holds in the initial state;
* a regressed condition that already holds in the initial state is an *incumbent*: its cost
  bounds the optimum from above, so the search stops as soon as no queued condition is
  cheaper, without expanding the conditions that cost the same. This is the paper's stopping
  rule brought forward to generation: every condition cheaper than the incumbent has been
  expanded by then, so the tree is just as optimal from every state it covers, and a search
  where a cheap path into the initial state appears early (many actions, zero costs) stops
  after a few expansions instead of exhausting every condition up to the optimum's cost;
* exploring ``c`` regresses it through every action that achieves a literal of ``c`` and
  clobbers none; a regressed condition is dropped when an expanded condition is a subset of
  it (that one is never dearer), checked again when it is popped.

The fallback ``[goal, Seq(c1,a1), Seq(c2,a2), ...]`` lists conditions in ascending ``D``: from
any state satisfying an expanded condition, the first condition that holds fires an action
that leads to a state satisfying a condition of lower cost, so execution is optimal.

A* (given a ``heuristic``) orders the frontier by ``D + h`` with ``h`` = h_max from the initial state
(:mod:`.heuristic`, consistent for regression), so it expands only conditions that can lie
on a plan from the initial state no dearer than the optimum. Its tree covers fewer states;
from the initial state it is just as optimal.
"""

from __future__ import annotations

import heapq
import itertools
import math

from ..bt import ActionNode, Condition as ConditionNode, Fallback, Node, Sequence
from ..errors import LimitExceededError
from ..strips import Action, Condition, Task, condition_holds
from .limits import Budget
from .heuristic import HMax
from .mutex import MutexIndex
from .search import SubgoalSearch, regressions
from .subset_index import SubsetIndex


def plan_subgoal(
    task: Task,
    goal: Condition,
    mutex: MutexIndex | None = None,
    budget: Budget | None = None,
    heuristic: HMax | None = None,
) -> SubgoalSearch:
    """Run OBTEA for one sub-goal from ``task.init``; all search state is local to the call.

    ``budget`` (see :mod:`.limits`) is checked once per popped condition. With ``heuristic``
    (h_max from the initial state) the search is A*: conditions it rates unreachable are
    dropped and the frontier is ordered by ``g + h`` instead of ``g``; fewer conditions are
    expanded, and the pairs are sorted by ``g`` afterwards, so the fallback still lists them
    in ascending cost. A condition is dropped as dominated only by an expanded subset whose
    cost is no higher (under Dijkstra every expanded condition qualifies).
    """
    init = task.init
    if condition_holds(goal, init):
        return SubgoalSearch(goal, 0.0, ConditionNode(goal))
    best: dict[Condition, float] = {goal: 0.0}
    via: dict[Condition, Action] = {}
    counter = itertools.count()
    start_h = heuristic(goal) if heuristic is not None else 0.0
    # (priority, literals false in init, the dearer g first under A*, insertion order, g, condition):
    # among equally cheap conditions, the one closest to the initial state goes first
    frontier: list[tuple[float, int, float, int, float, Condition]] = [
        (start_h, 0, 0.0, next(counter), 0.0, goal)]
    expanded: set[Condition] = set()
    index = SubsetIndex()
    pairs: list[tuple[float, Condition, Action]] = []
    explored = 0
    incumbent: Condition | None = None  # the cheapest regressed condition holding in init
    while frontier:
        if incumbent is not None and frontier[0][0] >= best[incumbent]:
            # nothing queued is cheaper (its h is 0: it holds in init): expand it and stop
            condition, cost = incumbent, best[incumbent]
            expanded.add(condition)
            pairs.append((cost, condition, via[condition]))
            return _found(goal, cost, pairs, len(expanded), explored)
        _, _, _, _, cost, condition = heapq.heappop(frontier)
        if budget is not None:
            budget.check(len(best))
        if condition in expanded or cost > best[condition]:
            continue  # a stale heap entry
        if condition is not goal and index.has_subset_of(condition, cost):
            continue  # dominated by a condition expanded after this one was queued
        expanded.add(condition)
        index.add(condition, cost)
        if condition is not goal:
            pairs.append((cost, condition, via[condition]))
        if condition_holds(condition, init):
            return _found(goal, cost, pairs, len(expanded), explored)
        for action, regressed in regressions(task, condition, mutex):
            explored += 1
            new_cost = cost + action.cost
            if new_cost == math.inf:
                raise LimitExceededError(
                    f"the cost of a plan overflows ({cost:g} + {action.cost:g} for {action.name}): "
                    "the action costs are too large to add up; scale them down"
                )
            if new_cost >= best.get(regressed, math.inf) or index.has_subset_of(regressed, new_cost):
                continue
            unmet = _false_in(regressed, init)
            if heuristic is None:
                entry = (new_cost, unmet, 0.0, next(counter), new_cost, regressed)
            else:
                h = heuristic(regressed)
                if h == math.inf:
                    continue  # needs a literal no relaxed path from the initial state reaches
                entry = (new_cost + h, unmet, -new_cost, next(counter), new_cost, regressed)
            best[regressed] = new_cost
            via[regressed] = action
            heapq.heappush(frontier, entry)
            if not unmet and (incumbent is None or new_cost < best[incumbent]):
                incumbent = regressed
    return SubgoalSearch(goal, None, None, len(expanded), explored)


def _false_in(condition: Condition, state) -> int:
    """How many literals of ``condition`` do not hold in ``state``."""
    return sum(((lit >> 1) in state) == bool(lit & 1) for lit in condition)


def _found(goal: Condition, cost: float, pairs: list[tuple[float, Condition, Action]], expanded: int,
           explored: int) -> SubgoalSearch:
    """The result once the condition of cost ``cost`` holding in init is expanded."""
    pairs.sort(key=lambda pair: pair[0])  # stable: Dijkstra's order is kept
    ordered = [(c, a) for _, c, a in pairs]
    return SubgoalSearch(goal, cost, _subgoal_tree(goal, ordered), expanded, explored, ordered)


def _subgoal_tree(goal: Condition, pairs: list[tuple[Condition, Action]]) -> Node:
    """``Fallback(goal, Seq(c1, a1), ...)``; an empty condition leaves the bare action."""
    return Fallback([ConditionNode(goal), *(pair_node(c, a) for c, a in pairs)])


def pair_node(condition: Condition, action: Action) -> Node:
    """``Sequence(condition, action)``, or the action alone when the condition is empty."""
    if not condition:
        return ActionNode(action)
    return Sequence([ConditionNode(condition), ActionNode(action)])
