"""What the two planners return for one sub-goal, and the regression step they share."""

from __future__ import annotations

from dataclasses import dataclass, field

from ..bt import Node
from ..strips import Action, Condition, Task
from .mutex import MutexIndex


@dataclass
class SubgoalSearch:
    """The result of planning one DNF term.

    ``cost`` is ``None`` when the term is unreachable. ``tree`` is the uncompacted sub-tree
    (``None`` when unreachable); ``pairs`` are OBTEA's (condition, action) pairs in expansion
    order, which compaction works on.
    """

    term: Condition
    cost: float | None
    tree: Node | None
    expanded: int = 0
    explored: int = 0
    pairs: list[tuple[Condition, Action]] = field(default_factory=list)


def regressions(task: Task, condition: Condition, mutex: MutexIndex | None, in_list_order: bool = False):
    """Yield ``(action, regressed condition)`` for every action that can lead into ``condition``.

    Only the achievers of the condition's literals are visited (the task's index), and
    results that need a literal and its negation, or two atoms of one mutex group, are
    dropped.
    """
    achievers = task.achievers()
    actions = task.actions
    candidates: set[int] = set()
    for lit in condition:
        found = achievers.get(lit)
        if found:
            candidates.update(found)
    for index in sorted(candidates) if in_list_order else candidates:
        action = actions[index]
        if not action.clobbers.isdisjoint(condition):
            continue
        result = action.pre | (condition - action.achieves)
        if any((lit | 1) in result for lit in result if not lit & 1):
            continue
        if mutex and mutex.violated(result):
            continue
        yield action, result
