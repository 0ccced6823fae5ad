"""The order of a task's variables that Fast Downward's translator gives them: along the causal graph.

The causal graph has an arc from each variable an operator requires a value of to each other
variable it changes, weighted by the number of operators that give it. Its strongly connected
components come in topological order (the variables others depend on first); inside a
component, the variable with the least weight of arcs from the component's variables not yet
placed comes next, goal variables last (the translator's greedy ``MaxDAG``).

The order is not a matter of taste: Fast Downward's LM-cut breaks ties between preconditions of
equal cost by their variables' order, so the same task numbered otherwise gets other cuts and
other heuristic values (on rovers p05 written in atom order, 16 instead of 18 in the initial
state and twice the states expanded).
"""

from __future__ import annotations

import heapq
import itertools
from collections.abc import Iterable, Sequence

#: The weight that keeps a goal variable behind the others of its component.
_GOAL_WEIGHT = 100_000


def causal_order(count: int, operators: Iterable[tuple[Iterable[int], Iterable[int]]],
                 goal: Iterable[int]) -> list[int]:
    """The variables ``0 … count-1`` in causal-graph order, given each operator as the
    variables it requires a value of and the variables it changes, and the goal's variables."""
    weights: list[dict[int, int]] = [{} for _ in range(count)]
    for required, changed in operators:
        sources = list(required)
        for target in changed:
            for source in sources:
                if source != target:
                    weights[source][target] = weights[source].get(target, 0) + 1
    goal_variables = set(goal)
    order: list[int] = []
    for component in _components(weights):
        order += component if len(component) == 1 else _greedy_dag(component, weights, goal_variables)
    return order


def _components(weights: Sequence[dict[int, int]]) -> list[list[int]]:
    """The strongly connected components, in topological order (Tarjan's algorithm, iterative,
    from the variables in ascending order; each component's variables in the order the
    search met them)."""
    count = len(weights)
    index = [-1] * count
    low = [0] * count
    on_stack = [False] * count
    stack: list[int] = []
    found: list[list[int]] = []
    counter = 0
    for root in range(count):
        if index[root] >= 0:
            continue
        work = [(root, iter(sorted(weights[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack[root] = True
        while work:
            node, successors = work[-1]
            advanced = False
            for successor in successors:
                if index[successor] < 0:
                    index[successor] = low[successor] = counter
                    counter += 1
                    stack.append(successor)
                    on_stack[successor] = True
                    work.append((successor, iter(sorted(weights[successor]))))
                    advanced = True
                    break
                if on_stack[successor]:
                    low[node] = min(low[node], index[successor])
            if advanced:
                continue
            work.pop()
            if work:
                parent = work[-1][0]
                low[parent] = min(low[parent], low[node])
            if low[node] == index[node]:
                component = []
                while True:
                    member = stack.pop()
                    on_stack[member] = False
                    component.append(member)
                    if member == node:
                        break
                component.reverse()  # in the order the search met them
                found.append(component)
    found.reverse()  # Tarjan finds a component after all those it reaches
    return found


def _greedy_dag(component: list[int], weights: Sequence[dict[int, int]], goal: set[int]) -> list[int]:
    """The component's variables, each next one the least depended on by those not yet placed;
    ties go to the variable queued first at that weight (the component's own order first), and
    an arc into a goal variable counts twice, plus :data:`_GOAL_WEIGHT` that stays (the
    translator's weights)."""
    members = set(component)

    def arc_weight(target: int, weight: int) -> int:
        return 2 * weight if target in goal else weight

    incoming = dict.fromkeys(component, 0)
    for source in component:
        for target, weight in weights[source].items():
            if target in members:
                incoming[target] += arc_weight(target, weight) + (_GOAL_WEIGHT if target in goal else 0)
    queued = itertools.count()
    heap = [(incoming[node], next(queued), node) for node in component]
    heapq.heapify(heap)
    placed: set[int] = set()
    order: list[int] = []
    while heap:
        weight, _, node = heapq.heappop(heap)
        if node in placed or weight != incoming[node]:
            continue  # an entry left behind when the node's weight fell
        placed.add(node)
        order.append(node)
        for target, arc in sorted(weights[node].items()):
            if target in members and target not in placed:
                incoming[target] -= arc_weight(target, arc)
                heapq.heappush(heap, (incoming[target], next(queued), target))
    return order
