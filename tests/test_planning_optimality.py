"""OBTEA is optimal, reactive and consistent with the baseline on hundreds of random tasks."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from obtea.bt import Fallback, Metrics, execute, tick
from obtea.errors import UnreachableGoalError
from obtea.logic import Atom, dnf, dnf_formula
from obtea.planning import plan
from obtea.planning.compaction import compact
from obtea.planning.heuristic import h2_of, hmax_of
from obtea.planning.obtea import plan_subgoal
from obtea.strips import Action, AtomTable, Task, read_problem
from random_tasks import all_states, brute_force_cost, random_task

SEEDS = st.integers(min_value=0, max_value=2**32 - 1)
MANY = settings(max_examples=350, deadline=None, suppress_health_check=[HealthCheck.too_slow])
SOME = settings(max_examples=120, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@MANY
@given(SEEDS)
def test_executed_cost_equals_brute_force_optimum(seed: int) -> None:
    task = random_task(seed)
    optimum = brute_force_cost(task, task.goal)
    if optimum is None:
        with pytest.raises(UnreachableGoalError):
            plan(task)
        return
    result = plan(task)
    assert result.cost == pytest.approx(optimum)
    run = execute(result.tree, task.init)
    assert run.reached and run.metrics.cost == pytest.approx(optimum)
    assert run.metrics.actions == result.plan


@pytest.mark.slow
@pytest.mark.parametrize("search", ["astar", "astar-h2"])
@MANY
@given(seed=SEEDS)
def test_astar_executes_the_brute_force_optimum(search: str, seed: int) -> None:
    task = random_task(seed)
    optimum = brute_force_cost(task, task.goal)
    if optimum is None:
        with pytest.raises(UnreachableGoalError):
            plan(task, search=search)
        return
    result = plan(task, search=search)
    assert result.cost == pytest.approx(optimum)
    run = execute(result.tree, task.init)
    assert run.reached and run.metrics.cost == pytest.approx(optimum)


@SOME
@given(SEEDS)
def test_every_subtree_is_optimal_from_every_state_it_covers(seed: int) -> None:
    task = random_task(seed)
    for term, condition in zip(dnf(task.goal), task.goal_terms()):
        search = plan_subgoal(task, condition)
        if search.cost is None:
            continue
        term_goal = dnf_formula((term,))
        covered = [condition, *(c for c, _ in search.pairs)]
        for state in all_states(task):
            if not any(all(((lit >> 1) in state) != bool(lit & 1) for lit in c) for c in covered):
                continue
            run = execute(search.tree, state)
            assert run.reached
            assert run.metrics.cost == pytest.approx(brute_force_cost(task, term_goal, state))


@SOME
@given(SEEDS, st.sampled_from([1, 2, 3, 500]))
def test_compaction_ticks_like_the_uncompacted_tree_from_every_state(seed: int, depth: int) -> None:
    task = random_task(seed)
    for condition in task.goal_terms():
        search = plan_subgoal(task, condition)
        if not search.pairs:
            continue
        compacted = compact(condition, search.pairs, depth)
        assert isinstance(search.tree, Fallback)
        for state in all_states(task):
            want, want_action = tick(search.tree, state, Metrics())
            got, got_action = tick(compacted, state, Metrics())
            assert got == want and got_action is want_action


@pytest.mark.slow
@MANY
@given(SEEDS)
def test_bt_expansion_reaches_the_goal_and_is_never_cheaper(seed: int) -> None:
    task = random_task(seed)
    try:
        optimal = plan(task)
    except UnreachableGoalError:
        with pytest.raises(UnreachableGoalError):
            plan(task, algorithm="bt-expansion")
        return
    baseline = plan(task, algorithm="bt-expansion")
    assert baseline.cost >= optimal.cost - 1e-9


def test_cheapest_sub_goal_runs_whatever_its_position_in_the_goal() -> None:
    example = Path(__file__).parent.parent / "examples" / "coffee.json"
    task = read_problem(example, goal="On(Tea,Table1) | On(Coffee,Table1)")
    result = plan(task)
    assert result.plan[-1] == "PutDown(Coffee,Table1)"
    assert result.cost == 29


def _bound_search(cheap_detour: bool, search: str):
    """OBTEA's search for goal g: ``direct`` reaches it from init at cost 5, ``other`` needs q
    (false in init) at the same cost; with ``cheap_detour``, ``make_q`` + ``via_q`` reach it at
    cost 2."""
    table = AtomTable(["g", "q"])
    g, q = 0, 1
    actions = [Action("other", [q << 1], [g], [], 5), Action("direct", [], [g], [], 5)]
    if cheap_detour:
        actions += [Action("make_q", [], [q], [], 1), Action("via_q", [q << 1], [g], [], 1)]
    task = Task(table, actions, frozenset(), Atom("g"))
    heuristic = {"dijkstra": None, "astar": hmax_of(task), "astar-h2": h2_of(task)}[search]
    return task, plan_subgoal(task, task.goal_terms()[0], heuristic=heuristic)


@pytest.mark.parametrize("search", ["dijkstra", "astar", "astar-h2"])
def test_a_regressed_condition_holding_in_init_ends_the_search_once_nothing_queued_is_cheaper(search: str) -> None:
    _, result = _bound_search(False, search)
    # the empty condition (``direct``) holds in init at cost 5; ``q`` costs 5 too and is never expanded
    assert result.cost == 5
    assert [action.name for _, action in result.pairs] == ["direct"]
    assert result.expanded == 2


@pytest.mark.parametrize("search", ["dijkstra", "astar", "astar-h2"])
def test_a_cheaper_path_found_after_the_first_incumbent_wins(search: str) -> None:
    task, result = _bound_search(True, search)
    assert result.cost == 2
    assert execute(result.tree, task.init).metrics.cost == 2


@pytest.mark.parametrize("search", ["dijkstra", "astar", "astar-h2"])
def test_the_search_never_regresses_through_achievers_dearer_than_the_optimum(search: str) -> None:
    """Fifty dear achievers of the goal beside one cheap one: the cheap one settles the search
    and the dear ones are never regressed through (the search takes achievers cheapest first)."""
    table = AtomTable(["g"])
    actions = [Action(f"dear{k}", [], [0], [], 100 + k) for k in range(50)] + [Action("cheap", [], [0], [], 1)]
    task = Task(table, actions, frozenset(), Atom("g"))
    heuristic = {"dijkstra": None, "astar": hmax_of(task), "astar-h2": h2_of(task)}[search]
    result = plan_subgoal(task, task.goal_terms()[0], heuristic=heuristic)
    assert result.cost == 1
    assert result.explored == 1
    assert [action.name for _, action in result.pairs] == ["cheap"]
