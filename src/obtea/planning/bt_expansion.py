"""The baseline: BT Expansion (Cai et al. 2021), cost-blind and breadth-first.

Starting from a tree holding only the sub-goal's condition, it repeatedly takes the oldest
condition leaf not yet expanded (first in, first out) and replaces it by
``Fallback(c, Seq(c_a1, a1), Seq(c_a2, a2), ...)`` over every action that can lead into
``c`` (in the task's action order), until some condition of the tree holds in the initial
state. Costs play no part, so when several actions (or copies of one action) lead into a
condition the first in action order fires, whatever it costs. Leaves whose condition was
already expanded elsewhere, or that a previously expanded condition subsumes, stay leaves.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field

from ..bt import ActionNode, Fallback, Node, Sequence, execute
from ..bt import Condition as ConditionNode
from ..strips import Action, Condition, Task, condition_holds
from .limits import Budget
from .mutex import MutexIndex
from .search import SubgoalSearch, regressions
from .subset_index import SubsetIndex


@dataclass(eq=False)
class _Leaf:
    """One condition leaf of the growing tree; ``branches`` are set when it is expanded."""

    condition: Condition
    branches: list[tuple[_Leaf, Action]] = field(default_factory=list)


def plan_subgoal(
    task: Task, goal: Condition, mutex: MutexIndex | None = None, budget: Budget | None = None
) -> SubgoalSearch:
    """Run BT Expansion for one sub-goal from ``task.init``; ``budget`` is checked per leaf."""
    init = task.init
    root = _Leaf(goal)
    if condition_holds(goal, init):
        return SubgoalSearch(goal, 0.0, ConditionNode(goal))
    queue = deque([root])
    traversed: set[Condition] = set()
    index = SubsetIndex()
    expanded = explored = 0
    while queue:
        leaf = queue.popleft()
        if budget is not None:
            budget.check(len(traversed) + len(queue))
        condition = leaf.condition
        if condition in traversed:
            continue
        traversed.add(condition)
        index.add(condition)
        expanded += 1
        reached = False
        for action, regressed in regressions(task, condition, mutex):
            explored += 1
            if index.has_subset_of(regressed):
                continue
            child = _Leaf(regressed)
            leaf.branches.append((child, action))
            queue.append(child)
            reached = reached or condition_holds(regressed, init)
        if reached:
            tree = _build(root)
            return SubgoalSearch(goal, _executed_cost(tree, task), tree, expanded, explored)
    return SubgoalSearch(goal, None, None, expanded, explored)


def _build(root: _Leaf) -> Node:
    """Turn the leaf structure into behavior-tree nodes (iteratively: chains can be long)."""
    built: dict[int, Node] = {}
    stack: list[tuple[_Leaf, bool]] = [(root, False)]
    while stack:
        leaf, children_done = stack.pop()
        if not leaf.branches:
            built[id(leaf)] = ConditionNode(leaf.condition)
        elif children_done:
            branches = [
                Sequence([built.pop(id(child)), ActionNode(action)]) for child, action in leaf.branches
            ]
            built[id(leaf)] = Fallback([ConditionNode(leaf.condition), *branches])
        else:
            stack.append((leaf, True))
            stack.extend((child, False) for child, _ in leaf.branches)
    return built[id(root)]


def _executed_cost(tree: Node, task: Task) -> float | None:
    """The cost the baseline's tree actually pays from the initial state (it is not optimal)."""
    run = execute(tree, task.init)
    return run.metrics.cost if run.reached else None
