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
from collections.abc import Iterable

from ..strips import Task


def hmax_of(task: Task) -> "HMax":
    """The task's h_max table, computed on first use and kept with the task (recomputed if
    its initial state or actions were replaced)."""
    key = (task.init, id(task.actions), len(task.actions))
    cached = task.derived.get("hmax")
    if cached is None or cached[0] != key:
        cached = task.derived["hmax"] = (key, HMax(task))
    return cached[1]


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
