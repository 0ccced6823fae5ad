"""The 100 café dataset goals plan from the café initial state, and the trees reach them."""

from __future__ import annotations

import pytest

from conftest import cafe_goal_texts
from obtea.domain.cafe import cafe_task, load_cafe_domain
from obtea.logic import Atom, evaluate, parse_goal

planning = pytest.importorskip("obtea.planning", reason="the planner (obtea.planning) is not available")
from obtea.bt import execute  # noqa: E402


@pytest.fixture(scope="module")
def domain():
    return load_cafe_domain()


@pytest.mark.parametrize("text", cafe_goal_texts())
def test_every_dataset_goal_plans_and_the_tree_reaches_it(domain, text):
    formula = parse_goal(text, domain.predicate_names())
    task = cafe_task(goal=formula)
    result = planning.plan(task)
    run = execute(result.tree, task.init)
    reached = {Atom.from_text(task.atoms.name(a)) for a in run.state}
    assert evaluate(formula, reached), f"{text}: the tree ends in a state where the goal is false"
    assert run.metrics.cost == result.cost


def test_a_delivery_costs_the_human_experience_sum(domain):
    result = planning.plan(cafe_task(goal="On_Water_Table1"))
    # Make 2 + MoveTo 10 + PickUp 2 + MoveTo 10 + PutDown 100
    assert result.cost == 124
    assert result.plan == ["Make(Water)", "MoveTo(Water)", "PickUp(Water)", "MoveTo(Table1)", "PutDown(Water,Table1)"]
