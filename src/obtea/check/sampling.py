"""Start states for checking a tree: states reachable from the initial state by random walks."""

from __future__ import annotations

import random

from ..strips import State, Task


def reachable_states(task: Task, count: int, seed: int = 0, max_walk: int = 12) -> list[State]:
    """Up to ``count`` distinct states other than ``task.init``, each the end of a random walk.

    A walk applies 1 to ``max_walk`` applicable actions chosen uniformly; states already drawn
    (or the initial state) are skipped, and the search gives up after ``20 * count`` walks.
    The same ``seed`` draws the same states.
    """
    rng = random.Random(seed)
    seen = {task.init}
    states: list[State] = []
    for _ in range(20 * count):
        if len(states) >= count:
            break
        state = task.init
        for _step in range(rng.randint(1, max_walk)):
            applicable = [a for a in task.actions if a.applicable(state)]
            if not applicable:
                break
            state = rng.choice(applicable).apply(state)
        if state not in seen:
            seen.add(state)
            states.append(state)
    return states
