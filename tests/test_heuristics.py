"""The A* heuristics: h_max and h^2 from the initial state, checked against true costs."""

from __future__ import annotations

import itertools
import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from obtea.errors import LimitExceededError
from obtea.logic import And, Atom, Not
from obtea.planning import heuristic, plan
from obtea.planning.heuristic import H2, HMax
from obtea.planning.limits import SearchLimits
from obtea.strips import Action, AtomTable, Task
from random_tasks import brute_force_cost, random_task

SEEDS = st.integers(min_value=0, max_value=2**32 - 1)


def _conditions(task):
    """Every condition of one or two signed literals of the task, plus some of three."""
    literals = [atom << 1 | sign for atom in range(len(task.atoms)) for sign in (0, 1)]
    singles = [frozenset([lit]) for lit in literals]
    pairs = [frozenset(pair) for pair in itertools.combinations(literals, 2)]
    triples = [frozenset(t) for t in itertools.islice(itertools.combinations(literals, 3), 0, None, 7)]
    return singles + pairs + triples


def _formula(task, condition):
    parts = [Not(Atom(task.atoms.name(lit >> 1))) if lit & 1 else Atom(task.atoms.name(lit >> 1)) for lit in condition]
    return And(tuple(parts)) if len(parts) > 1 else parts[0]


@pytest.mark.slow
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(SEEDS)
def test_h2_lies_between_h_max_and_the_true_cost_from_the_initial_state(seed: int) -> None:
    task = random_task(seed, atoms=5, actions=8)
    hmax, h2 = HMax(task), H2(task)
    for condition in _conditions(task):
        true_cost = brute_force_cost(task, _formula(task, condition))
        assert hmax(condition) <= h2(condition)
        if true_cost is None:
            continue  # unreachable: any value is admissible
        assert h2(condition) <= true_cost + 1e-9


def _relaxed_costs(task) -> dict[int, float]:
    """h_max by its definition: repeat ``h(l) = min(h(l), cost(a) + max h(pre(a)))`` over
    every action until nothing changes, one literal at a time."""
    cost = {atom << 1 if atom in task.init else (atom << 1) | 1: 0.0 for atom in range(len(task.atoms))}
    changed = True
    while changed:
        changed = False
        for action in task.actions:
            if all(lit in cost for lit in action.pre):
                reached = action.cost + max((cost[lit] for lit in action.pre), default=0.0)
                for lit in action.achieves:
                    if reached < cost.get(lit, math.inf):
                        cost[lit] = reached
                        changed = True
    return cost


@settings(max_examples=200, deadline=None)
@given(SEEDS, st.integers(min_value=3, max_value=8), st.integers(min_value=0, max_value=25))
def test_h_max_is_the_fixpoint_of_its_definition(seed: int, atoms: int, actions: int) -> None:
    task = random_task(seed, atoms=atoms, actions=actions)
    expected = _relaxed_costs(task)
    hmax = HMax(task)
    for lit in range(2 * atoms):
        assert hmax.literal(lit) == expected.get(lit, math.inf)


def test_h_max_follows_a_new_initial_state_of_the_same_actions() -> None:
    table = AtomTable(["a", "b"])
    task = Task(table, [Action("make_b", [0], [1], [], 3)], frozenset(), Atom("b"))
    assert heuristic.hmax_of(task).literal(1 << 1) == math.inf  # a is false: b is never made
    task.init = frozenset([0])
    assert heuristic.hmax_of(task).literal(1 << 1) == 3


def test_h2_finds_a_mutex_h_max_misses() -> None:
    """One hand: after the first pick the hand is full, so holding both blocks is unreachable,
    although each alone is reachable (h_max says 1 for the pair)."""
    table = AtomTable(["free", "a", "b"])
    free, a, b = 0, 1, 2
    actions = [Action("pick_a", [free << 1], [a], [free], 1), Action("pick_b", [free << 1], [b], [free], 1)]
    task = Task(table, actions, frozenset([free]), Atom("a"))
    both = frozenset([a << 1, b << 1])
    assert HMax(task)(both) == 1
    assert H2(task)(both) == math.inf


def test_h2_refuses_a_task_too_large_for_its_table(monkeypatch) -> None:
    monkeypatch.setattr(heuristic, "H2_MAX_LITERALS", 4)
    task = random_task(1, atoms=5, actions=8)
    with pytest.raises(LimitExceededError, match=r"h\^2 needs a table of 10 x 10 .*--search astar"):
        plan(task, search="astar-h2")


def test_h2_stops_at_the_time_limit() -> None:
    task = random_task(2, atoms=6, actions=10)
    budget = SearchLimits(seconds=1e-9).start()
    with pytest.raises(LimitExceededError, match=r"time limit .* while computing h\^2"):
        H2(task, budget)
