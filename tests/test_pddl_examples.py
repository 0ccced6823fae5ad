"""The PDDL examples ground, and (with the planner) plan at their known optimal costs."""

from __future__ import annotations

from pathlib import Path

import pytest

from obtea.domain import ground_with_report, load_domain
from obtea.logic import Atom, evaluate, parse_goal

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "pddl"
# optimal costs, checked by hand and against Fast Downward (tests/test_fast_downward.py)
OPTIMAL = {("blocksworld", "p01"): 9, ("blocksworld", "p02"): 14, ("blocksworld", "p03"): 6,
           ("gripper", "p01"): 26, ("gripper", "p02"): 19, ("kitchen", "p01"): 13, ("library", "p01"): 3,
           ("greenhouse", "p01"): 3}


def example(domain: str, problem: str):
    return load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl")


def test_blocksworld_and_gripper_ground_as_expected():
    task, report = ground_with_report(example("blocksworld", "p01"))
    assert (report.literals, report.actions) == (19, 24)  # 3 blocks: 9 on + 3×3 unary + handempty; 3+3+9+9
    assert task.goal == parse_goal("on(a,b) & on(b,c)")
    task, report = ground_with_report(example("gripper", "p01"))
    # move only along the 4 connections (static), pick/drop 4 balls × 3 rooms × 2 grippers
    assert report.actions_by_schema == {"move": 4, "pick": 24, "drop": 24}
    assert report.static_predicates == ["broken", "connected"]
    _, report = ground_with_report(example("gripper", "p02"))
    assert report.actions_by_schema["pick"] == 2 * 3  # the broken right gripper never picks


@pytest.mark.parametrize("domain, problem", sorted(OPTIMAL))
def test_the_planner_reaches_the_examples_at_optimal_cost(domain, problem):
    planning = pytest.importorskip("obtea.planning", reason="the planner (obtea.planning) is not available")
    from obtea.bt import execute

    task = ground_with_report(example(domain, problem))[0]
    result = planning.plan(task)
    assert result.cost == OPTIMAL[domain, problem]
    run = execute(result.tree, task.init)
    assert evaluate(task.goal, {Atom.from_text(task.atoms.name(a)) for a in run.state})
    assert run.metrics.cost == result.cost
