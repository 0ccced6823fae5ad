"""Compaction with mutex groups: the same action from every reachable state, fewer checks."""

from __future__ import annotations

from collections import deque
from pathlib import Path

import pytest

from obtea.bt import Metrics, execute, tick
from obtea.domain import ground, load_domain
from obtea.planning.compaction import compact
from obtea.planning.mutex import MutexIndex
from obtea.planning.obtea import plan_subgoal

EXAMPLES = Path(__file__).parent.parent / "examples" / "pddl"


def reachable_states(task, limit=20000):
    """Every state reachable from the initial state (forward breadth-first search)."""
    seen = {task.init}
    queue = deque([task.init])
    while queue:
        state = queue.popleft()
        for action in task.actions:
            if action.applicable(state):
                successor = action.apply(state)
                if successor not in seen:
                    seen.add(successor)
                    queue.append(successor)
        assert len(seen) <= limit
    return seen


@pytest.mark.parametrize(("domain", "problem"), [("gripper", "p01"), ("blocksworld", "p01"), ("blocksworld", "p02")])
def test_mutex_compaction_fires_the_same_action_from_every_reachable_state(domain, problem):
    task = ground(load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl"))
    assert task.mutex_groups
    mutex = MutexIndex(task.mutex_groups)
    states = reachable_states(task)
    for condition in task.goal_terms():
        search = plan_subgoal(task, condition, mutex)
        assert search.pairs
        for depth in (1, 3, 500):
            compacted = compact(condition, search.pairs, depth, mutex)
            for state in states:
                want, want_action = tick(search.tree, state, Metrics())
                got, got_action = tick(compacted, state, Metrics())
                assert got == want and got_action is want_action
        plain = execute(search.tree, task.init).metrics
        checked = execute(compact(condition, search.pairs, 500, mutex), task.init).metrics
        assert checked.actions == plain.actions
        assert checked.reference_condition_ticks < plain.reference_condition_ticks
