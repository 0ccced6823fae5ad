"""The paper's random-cost protocol, applicable to any ground task.

The reference experiments overwrite every action's cost: per action family (the action names
before their parenthesis, in alphabetical order) draw how many copies of each of its ground
actions to make, name each copy with its index appended (``MoveTo(Bar)0``), sort all copies by
name and give each a cost ``randint(1, 100)`` — all from one ``random.seed(seed)``, list after
list.
"""

from __future__ import annotations

import random

from ..errors import DomainError
from ..strips import Action, Task


def paper_cost_action_lists(task: Task, seed: int, lists: int, multiple_num: int) -> list[list[Action]]:
    """``lists`` action lists of the protocol: 1 to ``multiple_num + 1`` copies per family."""
    if lists < 1 or multiple_num < 0:
        raise DomainError(f"paper costs need lists ≥ 1 and copies ≥ 0 (got {lists}, {multiple_num})")
    families: dict[str, list[Action]] = {}
    for action in task.actions:
        families.setdefault(action.name.partition("(")[0], []).append(action)
    rng = random.Random(seed)
    result = []
    for _ in range(lists):
        copies: list[tuple[str, Action]] = []
        for family in sorted(families):
            count = rng.randint(1, multiple_num + 1)
            for index in range(count):
                copies.extend((f"{a.name}{index}", a) for a in families[family])
        copies.sort(key=lambda pair: pair[0])
        result.append([Action(name, a.pre, a.add, a.delete, rng.randint(1, 100)) for name, a in copies])
    return result
