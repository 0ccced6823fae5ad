"""Writing ground tasks as PDDL: valid names, and a round trip through the PDDL reader."""

from __future__ import annotations

from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from obtea.domain import ground, load_domain
from obtea.domain.pddl import parse_pddl, task_to_pddl, write_pddl
from obtea.errors import DomainError
from obtea.logic import parse_goal
from obtea.strips import Action, AtomTable, Task
from random_tasks import random_task

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "pddl"


def signature(task: Task, action: Action) -> tuple:
    return (
        frozenset(task.atoms.literal_text(lit) for lit in action.pre),
        frozenset(task.atoms.name(a) for a in action.add),
        frozenset(task.atoms.name(a) for a in action.delete),
        action.cost,
    )


def round_trip(task: Task):
    domain_text, problem_text, names = task_to_pddl(task)
    # obtea's own grounder: the translator would also prune what the first grounding kept
    again = ground(parse_pddl(domain_text, problem_text, "d.pddl", "p.pddl"), mutexes=False, grounder="obtea")
    return again, names


@pytest.mark.parametrize("domain, problem", [("blocksworld", "p03"), ("gripper", "p02")])
def test_a_ground_example_survives_the_round_trip(domain, problem):
    task = ground(load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl"))
    again, names = round_trip(task)
    expected = {a.name: signature(task, a) for a in task.actions}
    got = {names.task_action(a.name): signature(again, a) for a in again.actions}
    assert got == expected
    assert again.goal == task.goal
    assert {again.atoms.name(a) for a in again.init} == {task.atoms.name(a) for a in task.init}


def test_awkward_names_become_distinct_valid_identifiers():
    table = AtomTable(["3_17", "On(Drink,Bar)", "On(drink,Bar)", "a(b_c)", "a(b,c)", "and"])
    actions = [
        Action("MoveTo(Bar)0", [0 << 1], [1], [2], 5),
        Action("MoveTo(Bar)1", [(1 << 1) | 1], [3, 5], [], 0),
        Action("moveto(bar)1", [], [4], [0], 2),
    ]
    task = Task(table, actions, frozenset([0]), parse_goal("a(b,c) & ~On(drink,Bar)"))
    domain_text, problem_text, names = task_to_pddl(task)
    assert len(set(names.actions)) == 3
    assert sorted(names.actions.values()) == ["MoveTo(Bar)0", "MoveTo(Bar)1", "moveto(bar)1"]
    again, names = round_trip(task)
    assert len(again.atoms) == 6 and len(again.actions) == 3
    assert sorted(signature(again, a)[3] for a in again.actions) == [0, 2, 5]
    assert ":negative-preconditions :action-costs" in domain_text and "(:metric minimize (total-cost))" in problem_text


def test_costs_must_be_integers_after_scaling(tmp_path):
    table = AtomTable(["p"])
    task = Task(table, [Action("a", [], [0], [], 1.5)], frozenset(), parse_goal("p"))
    with pytest.raises(DomainError, match="PDDL planners need integer costs"):
        task_to_pddl(task)
    write_pddl(task, tmp_path / "d.pddl", tmp_path / "p.pddl", cost_scale=2)
    assert "(increase (total-cost) 3)" in (tmp_path / "d.pddl").read_text()


def test_a_disjunctive_goal_declares_its_requirement():
    table = AtomTable(["p", "q"])
    task = Task(table, [Action("a", [], [0], [], 1)], frozenset(), parse_goal("p | q"))
    domain_text, problem_text, _ = task_to_pddl(task)
    assert ":disjunctive-preconditions" in domain_text and "(:goal (or (p) (q)))" in problem_text


def statically_simplified(task: Task) -> tuple[dict, set]:
    """What grounding the written PDDL must give: the task's actions with preconditions on
    atoms no action changes evaluated against init (0-ary atoms are their own predicates)."""
    changed = {a for action in task.actions for a in action.add | action.delete}
    expected = {}
    for action in task.actions:
        static = [lit for lit in action.pre if lit >> 1 not in changed]
        if all(((lit >> 1) in task.init) != bool(lit & 1) for lit in static):
            pre, add, delete, cost = signature(task, action)
            kept = frozenset(task.atoms.literal_text(lit) for lit in action.pre if lit >> 1 in changed)
            expected[action.name] = (kept, add, delete, cost)
    return expected, {task.atoms.name(a) for a in task.init if a in changed}


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_random_ground_tasks_survive_the_round_trip(seed):
    task = random_task(seed)
    again, names = round_trip(task)
    expected, init = statically_simplified(task)
    got = {names.task_action(a.name): signature(again, a) for a in again.actions}
    assert got == expected
    assert {again.atoms.name(a) for a in again.init} >= init
