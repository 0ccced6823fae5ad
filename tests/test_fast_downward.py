"""Optimal costs cross-checked against Fast Downward (up-fast-downward, A* with LM-cut)."""

from __future__ import annotations

from pathlib import Path

import pytest

from obtea.domain import ground, load_domain
from obtea.domain.cafe import cafe_task
from obtea.domain.pddl.fast_downward import fast_downward_available, solve_with_fast_downward
from random_tasks import brute_force_cost, random_task

pytestmark = pytest.mark.skipif(not fast_downward_available(),
                                reason="up-fast-downward is not installed (pip install up-fast-downward)")

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "pddl"
OPTIMAL = {("blocksworld", "p01"): 9, ("blocksworld", "p02"): 14, ("blocksworld", "p03"): 6,
           ("gripper", "p01"): 26, ("gripper", "p02"): 19}
CAFE_GOALS = ["On_Water_Table1", "Active_AC", "IsClean_Chairs", "Holding_VacuumCup", "On_Coffee_WindowTable6",
              "Low_ACTemperature"]


def planner():
    return pytest.importorskip("obtea.planning", reason="the planner (obtea.planning) is not available")


@pytest.mark.slow
@pytest.mark.parametrize("domain, problem", sorted(OPTIMAL))
def test_fast_downward_agrees_on_the_examples(domain, problem):
    task = ground(load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl"))
    result = solve_with_fast_downward(task)
    assert result.cost == OPTIMAL[domain, problem]
    for search in ("dijkstra", "astar", "astar-h2"):
        assert planner().plan(task, search=search).cost == result.cost


@pytest.mark.slow
@pytest.mark.parametrize("domain, problem", [("blocksworld", "p01"), ("gripper", "p02")])
def test_unified_planning_oneshot_planner_gives_the_same_costs(domain, problem):
    pytest.importorskip("unified_planning", reason="unified-planning is not installed")
    task = ground(load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl"))
    assert solve_with_fast_downward(task, via="unified-planning").cost == OPTIMAL[domain, problem]


@pytest.mark.slow
@pytest.mark.parametrize("goal", CAFE_GOALS)
def test_fast_downward_agrees_on_single_term_cafe_goals(goal):
    task = cafe_task(goal=goal)
    expected = solve_with_fast_downward(task)
    result = planner().plan(task)
    for search in ("astar", "astar-h2"):
        assert planner().plan(task, search=search).cost == result.cost
    assert result.cost == expected.cost, f"{goal}: obtea {result.cost}, Fast Downward {expected.cost} {expected.plan}"


@pytest.mark.slow
@pytest.mark.parametrize("goal", ["On_Water_Table1", "Active_AC & On_Yogurt_Bar"])
def test_fast_downward_agrees_with_paper_costs_and_copies(goal):
    task = cafe_task("paper", goal=goal, multiple_num=5)
    assert planner().plan(task).cost == solve_with_fast_downward(task).cost


@pytest.mark.slow
@pytest.mark.parametrize("seed", range(4))
def test_fast_downward_agrees_with_brute_force_on_random_tasks(seed):
    task = random_task(seed)
    expected = brute_force_cost(task, task.goal)
    assert solve_with_fast_downward(task).cost == expected


def test_the_search_binary_and_the_driver_plan_the_same_sas_task(monkeypatch, tmp_path):
    from obtea.domain.pddl import fast_downward
    from obtea.logic import dnf
    from obtea.planning.forward import _single_goal_task
    from obtea.planning.sas import task_to_sas

    task = ground(load_domain(EXAMPLES / "gripper" / "domain.pddl", EXAMPLES / "gripper" / "p01.pddl"))
    written, goal = _single_goal_task(task, task.conditions(dnf(task.goal)))
    sas = tmp_path / "task.sas"
    sas.write_text(task_to_sas(written, goal))
    assert fast_downward._search_binary() is not None
    direct = fast_downward.solve_sas_file(sas, time_limit=60, memory_mb=2048)
    monkeypatch.setattr(fast_downward, "_search_binary", lambda: None)
    driven = fast_downward.solve_sas_file(sas, time_limit=60, memory_mb=2048)
    assert direct.status == driven.status == "SOLVED_OPTIMALLY"
    assert direct.cost == driven.cost == OPTIMAL[("gripper", "p01")]

