"""Compaction with mutex groups: the same action from every reachable state, fewer checks."""

from __future__ import annotations

from pathlib import Path

import pytest

from obtea.bt import Metrics, execute, tick
from obtea.check.sampling import every_reachable_state
from obtea.domain import ground, load_domain
from obtea.planning.compaction import compact
from obtea.planning.mutex import MutexIndex
from obtea.planning.obtea import plan_subgoal

EXAMPLES = Path(__file__).parent.parent / "examples" / "pddl"


@pytest.mark.slow
@pytest.mark.parametrize(("domain", "problem"), [("gripper", "p01"), ("blocksworld", "p01"), ("blocksworld", "p02")])
def test_mutex_compaction_fires_the_same_action_from_every_reachable_state(domain, problem):
    task = ground(load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl"))
    assert task.mutex_groups
    mutex = MutexIndex(task.mutex_groups)
    states = every_reachable_state(task, limit=20_000)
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
