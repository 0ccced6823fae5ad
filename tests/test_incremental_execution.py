"""``execute_to_end``: the outcome of ``execute`` (status, state, cost, actions, ticks) in time
linear in the plan, and the planner's check built on it (issue 22, item 10)."""

from __future__ import annotations

import random

import pytest

from obtea.bt import ActionNode, Condition, Fallback, Inverter, Node, Sequence, execute
from obtea.bt.incremental import CLOCK_EVERY, execute_to_end
from obtea.errors import LimitExceededError, UnreachableGoalError
from obtea.logic import Atom
from obtea.planning import plan
from obtea.strips import Action, AtomTable, Task
from random_tasks import all_states, random_task


def chain_task(length: int) -> Task:
    """``s0 -> s1 -> ... -> s<length>``: one action per step, each needing the previous atom."""
    table = AtomTable([f"s{i}" for i in range(length + 1)])
    actions = [Action(f"a{k}", [(k - 1) << 1], [k], [k - 1], 1) for k in range(1, length + 1)]
    return Task(table, actions, frozenset({0}), Atom(f"s{length}"))


def same_outcome(tree: Node, task: Task, state, step_limit: int) -> None:
    expected = execute(tree, state, step_limit)
    got = execute_to_end(tree, state, step_limit)
    assert (got.status, got.state, got.metrics.cost, got.metrics.actions, got.metrics.steps) == (
        expected.status, expected.state, expected.metrics.cost, expected.metrics.actions, expected.metrics.steps)


@pytest.mark.parametrize("seed", range(40))
def test_planned_trees_give_the_outcome_of_execute_from_every_state(seed):
    task = random_task(seed)
    try:
        result = plan(task)
    except UnreachableGoalError:
        return
    for state in all_states(task):
        same_outcome(result.tree, task, state, 30)


def random_tree(rng: random.Random, actions: list[Action], depth: int) -> Node:
    """Any shape, with inverters, empty composites and actions that loop or undo each other."""
    if depth == 0 or rng.random() < 0.25:
        if rng.random() < 0.5:
            return ActionNode(rng.choice(actions))
        return Condition([(rng.randrange(4) << 1) | rng.randrange(2) for _ in range(rng.randint(0, 2))])
    if rng.random() < 0.15:
        return Inverter(random_tree(rng, actions, depth - 1))
    children = [random_tree(rng, actions, depth - 1) for _ in range(rng.randint(0, 3))]
    return Fallback(children) if rng.random() < 0.5 else Sequence(children)


@pytest.mark.parametrize("seed", range(60))
def test_hand_shaped_trees_give_the_outcome_of_execute_at_any_step_limit(seed):
    rng = random.Random(seed)
    table = AtomTable(["p", "q", "r", "s"])
    actions = [Action(f"x{k}", [(rng.randrange(4) << 1) | rng.randrange(2)], {rng.randrange(4)},
                      {rng.randrange(4)}, rng.randint(0, 3)) for k in range(5)]
    task = Task(table, actions, frozenset())
    tree = random_tree(rng, actions, 4)
    for bits in range(16):
        state = frozenset(atom for atom in range(4) if bits >> atom & 1)
        for limit in (1, 2, 7):
            same_outcome(tree, task, state, limit)


def test_a_long_chain_is_checked_in_linear_work():
    """The planner's check of a 2,000-action chain walks a few nodes per tick, not the whole tree
    (ticking from the root every time walks ~n/2 levels per tick: 2,000,000 node visits)."""
    task = chain_task(2000)
    result = plan(task)
    assert result.cost == 2000 and result.plan[0] == "a1" and result.plan[-1] == "a2000"
    run = execute_to_end(result.tree, task.init, 5000)
    assert run.reached and run.metrics.steps == 2001
    assert run.visits <= 5 * 2001


def test_the_check_of_a_long_plan_stops_at_the_time_limit():
    task = chain_task(3 * CLOCK_EVERY)
    tree = plan(task).tree
    calls = []

    def clock() -> None:
        calls.append(True)
        if len(calls) == 2:
            raise LimitExceededError("planning stopped: the time limit was reached while checking the planned tree")

    with pytest.raises(LimitExceededError, match="while checking the planned tree"):
        execute_to_end(tree, task.init, 10_000, clock)
    assert len(calls) == 2
