"""Start states for checking a tree: states reachable from the initial state, drawn by random
walks, or all of them for a small task."""

from __future__ import annotations

import random
from collections.abc import Iterator

from ..errors import LimitExceededError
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
        state = random_walk(task, rng, rng.randint(1, max_walk))
        if state not in seen:
            seen.add(state)
            states.append(state)
    return states


def random_walk(task: Task, rng: random.Random, steps: int) -> State:
    """The state after up to ``steps`` actions from ``task.init``, each chosen uniformly among
    the applicable ones (the walk ends early where none applies)."""
    state = task.init
    for state in walk_states(task, rng, steps):  # noqa: B007 (the last one is the answer)
        pass
    return state


def walk_states(task: Task, rng: random.Random, steps: int) -> Iterator[State]:
    """``task.init`` and every state of a random walk of up to ``steps`` actions from it."""
    state = task.init
    yield state
    for _ in range(steps):
        applicable = [action for action in task.actions if action.applicable(state)]
        if not applicable:
            return
        state = rng.choice(applicable).apply(state)
        yield state


def every_reachable_state(task: Task, limit: int = 100_000) -> list[State]:
    """Every state reachable from ``task.init`` (breadth first, in discovery order); more than
    ``limit`` of them is an error, since they are all kept."""
    seen = {task.init}
    order = [task.init]
    for state in order:  # the list grows while it is walked: a breadth-first queue
        for action in task.actions:
            if action.applicable(state):
                successor = action.apply(state)
                if successor not in seen:
                    if len(seen) >= limit:
                        raise LimitExceededError(f"more than {limit:,} states are reachable from the initial state")
                    seen.add(successor)
                    order.append(successor)
    return order
