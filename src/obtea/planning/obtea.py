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
  clobbers none, *lazily*, cheapest action first: the achievers not yet used wait in the
  queue at the least cost a regression through them can have, so those dearer than the
  optimum are never regressed through (with thousands of relevant actions, most of them);
  a regressed condition is dropped when an expanded condition is a subset of it (that one
  is never dearer), checked again when it is popped.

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

from ..bt import ActionNode, Fallback, Node, Sequence
from ..bt import Condition as ConditionNode
from ..errors import LimitExceededError
from ..strips import Action, Condition, Task, condition_holds
from .heuristic import HMax
from .limits import Budget
from .mutex import MutexIndex
from .search import SubgoalSearch
from .search import regressed as _regressed
from .subset_index import SubsetIndex


def plan_subgoal(
    task: Task,
    goal: Condition,
    mutex: MutexIndex | None = None,
    budget: Budget | None = None,
    heuristic: HMax | None = None,
) -> SubgoalSearch:
    """Run OBTEA for one sub-goal from ``task.init``; all search state is local to the call.

    ``budget`` (see :mod:`.limits`) is checked once per popped entry. With ``heuristic``
    (h_max from the initial state) the search is A*: conditions it rates unreachable are
    dropped and the frontier is ordered by ``g + h`` instead of ``g``; fewer conditions are
    expanded, and the pairs are sorted by ``g`` afterwards, so the fallback still lists them
    in ascending cost. A condition is dropped as dominated only by an expanded subset whose
    cost is no higher (under Dijkstra every expanded condition qualifies).
    """
    init = task.init
    if condition_holds(goal, init):
        return SubgoalSearch(goal, 0.0, ConditionNode(goal))
    by_cost = task.achievers_by_cost()
    best: dict[Condition, float] = {goal: 0.0}
    via: dict[Condition, Action] = {}
    counter = itertools.count()
    # Entries (priority, rank, the dearer g first under A*, insertion order, g, item). An item is
    # a condition (rank: its literals false in init, so that among equally cheap conditions the
    # one closest to the initial state goes first) or the achievers an expanded condition has
    # not yet been regressed through (rank -1: at equal priority they are regressed first, so
    # every condition of that priority is queued before one is chosen).
    frontier: list[tuple[float, int, float, int, float, Condition | _Achievers]] = []
    goal_h = heuristic(goal) if heuristic is not None else 0.0
    _queue_achievers(frontier, counter, _Achievers(goal, 0.0, goal_h, by_cost))
    expanded: set[Condition] = {goal}
    index = SubsetIndex()
    index.add(goal, 0.0)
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
        _, _, _, _, cost, item = heapq.heappop(frontier)
        if budget is not None:
            budget.check(len(best))
        if type(item) is _Achievers:
            regressions, holding = regress_cheapest(item, cost, frontier, counter, best, via, index, init, mutex,
                                                    heuristic)
            explored += regressions
            if holding is not None and (incumbent is None or best[holding] < best[incumbent]):
                incumbent = holding
            _queue_achievers(frontier, counter, item)
            continue
        condition = item
        if condition in expanded or cost > best[condition]:
            continue  # a stale heap entry
        if index.has_subset_of(condition, cost):
            continue  # dominated by a condition expanded after this one was queued
        expanded.add(condition)
        index.add(condition, cost)
        pairs.append((cost, condition, via[condition]))
        if condition_holds(condition, init):
            return _found(goal, cost, pairs, len(expanded), explored)
        h = heuristic(condition) if heuristic is not None else 0.0
        _queue_achievers(frontier, counter, _Achievers(condition, cost, h, by_cost))
    return SubgoalSearch(goal, None, None, len(expanded), explored)


def regress_cheapest(
    achievers: _Achievers,
    cost: float,
    frontier: list,
    counter: itertools.count,
    best: dict[Condition, float],
    via: dict[Condition, Action],
    index: SubsetIndex,
    init,
    mutex: MutexIndex | None,
    heuristic: HMax | None,
    bound: float = math.inf,
) -> tuple[int, Condition | None]:
    """Regress the expanded condition of ``achievers`` (of cost ``cost``) through its cheapest
    pending achievers, and queue every regressed condition cheaper than its known cost and
    not dominated by an expanded subset: the step OBTEA's search and the guided one share.

    With a ``heuristic`` the entries are ordered by ``g + h``, and a condition it rates
    unreachable, or whose ``g + h`` exceeds ``bound`` (the guided search's optimum), is
    dropped. A cost that overflows is past a finite ``bound``, and an error without one.
    Returns the number of regressions made and the first queued condition that holds in
    ``init`` (``None``: none does); all the conditions one call queues cost the same.
    """
    parent = achievers.condition
    regressions = 0
    holding: Condition | None = None
    for action in achievers.take_cheapest():
        regressed = _regressed(action, parent, mutex)
        if regressed is None:
            continue
        regressions += 1
        new_cost = cost + action.cost
        if new_cost == math.inf:
            if bound < math.inf:
                continue  # past the bound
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
            if h == math.inf or new_cost + h > bound:
                continue  # needs a literal no relaxed path from the initial state reaches, or dearer
            entry = (new_cost + h, unmet, -new_cost, next(counter), new_cost, regressed)
        best[regressed] = new_cost
        via[regressed] = action
        heapq.heappush(frontier, entry)
        if not unmet and holding is None:
            holding = regressed
    return regressions, holding


class _Achievers:
    """The achievers of an expanded condition that it has not been regressed through yet,
    cheapest first: the search regresses a condition lazily, one action cost at a time, and
    never through the achievers whose cost already exceeds the optimum.

    A regression through an action of cost ``c`` costs at least ``g + c`` and, the heuristic
    being consistent, at least ``g + h`` (the condition's own priority), so the pending
    achievers are queued at ``g + max(h, c)``: no condition they give is cheaper. They are
    kept as a heap of the task's action ranks (:meth:`~obtea.strips.Task.achievers_by_cost`),
    so gathering them and taking the cheapest are C-level set and heap operations.
    """

    __slots__ = ("condition", "g", "h", "_ranks", "_ranked")

    def __init__(self, condition: Condition, g: float, h: float,
                 by_cost: tuple[dict[int, list[int]], list[Action]]):
        by_literal, self._ranked = by_cost
        self.condition, self.g, self.h = condition, g, h
        self._ranks = list(set().union(*[by_literal.get(lit, ()) for lit in condition]))
        heapq.heapify(self._ranks)

    def priority(self) -> float | None:
        """Where the pending achievers queue (``None`` when there are none left)."""
        if not self._ranks:
            return None
        return self.g + max(self.h, self._ranked[self._ranks[0]].cost)

    def take_cheapest(self) -> list[Action]:
        """The pending achievers of the lowest cost, removed from the pending."""
        ranks, ranked = self._ranks, self._ranked
        taken = [ranked[heapq.heappop(ranks)]]
        cost = taken[0].cost
        while ranks and ranked[ranks[0]].cost == cost:
            taken.append(ranked[heapq.heappop(ranks)])
        return taken


def _queue_achievers(frontier: list, counter: itertools.count, achievers: _Achievers) -> None:
    """Queue the pending achievers of an expanded condition, if any are left."""
    priority = achievers.priority()
    if priority is not None:
        heapq.heappush(frontier, (priority, -1, 0.0, next(counter), achievers.g, achievers))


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
