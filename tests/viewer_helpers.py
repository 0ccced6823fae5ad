"""A large behavior tree for the viewer's browser test and its benchmark
(``benchmarks/viewer_speed.py``)."""

from __future__ import annotations

from obtea.bt import ActionNode, Condition, Fallback
from obtea.strips import Action, AtomTable, Task


def large_tree(groups: int = 100, per_group: int = 25) -> tuple[Task, Fallback]:
    """A tree of ``1 + groups × (1 + 4 × per_group)`` nodes (10 101 by default) whose one tick
    visits every node and fails: no condition holds and no action applies."""
    table = AtomTable([f"P{i}" for i in range(groups * per_group)] + ["Never"])
    never = table.id("Never")
    actions = [Action(f"Act{i}", [never << 1], [i], [], 1) for i in range(groups * per_group)]
    task = Task(table, actions, frozenset(), name="large")
    tree = Fallback([
        Fallback([Fallback([Condition([i << 1]), ActionNode(actions[i]), Condition([(i << 1) | 1, never << 1])])
                  for i in range(g * per_group, (g + 1) * per_group)])
        for g in range(groups)
    ])
    return task, tree
