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


def regressions(task: Task, condition: Condition, mutex: MutexIndex | None):
    """Yield ``(action, regressed condition)`` for every action that can lead into ``condition``,
    in the task's action order.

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
    for index in sorted(candidates):
        action = actions[index]
        result = regressed(action, condition, mutex)
        if result is not None:
            yield action, result


def regressed(action: Action, condition: Condition, mutex: MutexIndex | None) -> Condition | None:
    """:meth:`Action.regress <obtea.strips.Action.regress>` of ``condition``, also ``None``
    when the result needs two atoms of one mutex group."""
    result = action.regress(condition)
    if result is None or (mutex and mutex.violated(result)):
        return None
    return result
