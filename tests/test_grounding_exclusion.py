"""BEHAVIOR-style preconditions and effects compiled without their 2^k split: a negated
existential over boxes, with an object inside one box at most (:mod:`obtea.domain.pddl.exclusive`),
and a conditional delete of every other object's reach. The compiled task must move between the
same reachable states, by the same actions, as the split one."""

from __future__ import annotations

from collections import Counter
from pathlib import Path

import pytest

from obtea.domain import ground, load_domain
from obtea.domain.pddl import fd_grounding
from obtea.domain.pddl.fd_translator import translator_available
from obtea.planning import plan

pytestmark = pytest.mark.skipif(not translator_available(), reason="up-fast-downward is not installed")

CONTAINERS = Path(__file__).parent / "data" / "pddl" / "containers"


def _task(problem: str = "p01"):
    return ground(load_domain(CONTAINERS / "domain.pddl", CONTAINERS / f"{problem}.pddl"))


def _split_task(monkeypatch, problem: str = "p01"):
    """The same problem compiled case by case: no at-most-one group, conditions kept whole."""
    with monkeypatch.context() as patch:
        patch.setattr(fd_grounding, "ExclusionProver", lambda *args: None)
        patch.setattr(fd_grounding, "_without_own_literal", lambda condition, atom, add: condition)
        return _task(problem)


def _moves(task):
    """Every reachable state (as atom names) with the (action name, successor) pairs leaving it."""
    names = task.atoms.names()

    def named(state):
        return frozenset(names[atom] for atom in state)

    seen, frontier, moves = {task.init}, [task.init], {}
    while frontier:
        state = frontier.pop()
        leaving = set()
        for action in task.actions:
            if action.applicable(state):
                successor = action.apply(state)
                leaving.add((action.name, named(successor)))
                if successor not in seen:
                    seen.add(successor)
                    frontier.append(successor)
        moves[named(state)] = leaving
    return moves


def test_grasp_compiles_into_one_action_per_box_and_one_for_none_and_navigate_into_one(monkeypatch) -> None:
    counts = Counter(action.name for action in _task().actions)
    assert counts["grasp(cup,robot)"] == 4  # not in a box, or in one of the 3 and it is open
    assert counts["navigate_to(bin,robot)"] == 1
    split = Counter(action.name for action in _split_task(monkeypatch).actions)
    assert split["grasp(cup,robot)"] == 8 and split["navigate_to(bin,robot)"] > 1
    two_boxes = Counter(action.name for action in _task("p02").actions)
    assert two_boxes["grasp(spoon,robot)"] == 8  # in two boxes at first: no group, the split stays


@pytest.mark.parametrize("problem", ["p01", "p02"])  # p02: the spoon starts in two boxes
def test_the_compiled_task_moves_as_the_split_one_from_every_reachable_state(monkeypatch, problem) -> None:
    compact, split = _moves(_task(problem)), _moves(_split_task(monkeypatch, problem))
    assert len(compact) > 100
    assert compact == split


def test_the_compiled_task_plans_the_optimum_of_the_split_one(monkeypatch) -> None:
    compact, split = plan(_task()), plan(_split_task(monkeypatch))
    assert compact.cost == split.cost == 9
