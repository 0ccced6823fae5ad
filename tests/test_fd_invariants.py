"""Mutex groups from Fast Downward's invariant synthesis, merged with obtea's own analysis."""

from __future__ import annotations

from pathlib import Path

import pytest

from obtea.bt import ActionNode, Condition, Sequence
from obtea.domain import describe_group, ground, load_domain
from obtea.domain.pddl.fd_invariants import fd_invariants_available, fd_mutex_groups
from obtea.planning import plan

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "pddl"
needs_fd = pytest.mark.skipif(not fd_invariants_available(), reason="up-fast-downward is not installed")


def _pddl(domain, problem):
    return ground(load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl"))


@needs_fd
@pytest.mark.parametrize(("domain", "problem", "expected"), [
    ("blocksworld", "p02", "handempty | holding(*)"),
    ("gripper", "p01", "free(left) | carry(*,left)"),
])
def test_the_translator_proves_the_hand_groups(domain, problem, expected):
    task = _pddl(domain, problem)
    assert _parts(expected) in [_parts(describe_group(task, g)) for g in fd_mutex_groups(task)]
    assert _parts(expected) in [_parts(describe_group(task, g)) for g in task.mutex_groups]  # merged by ground()


def _parts(description: str) -> frozenset[str]:
    """A group's description without its order (which follows the atom numbering)."""
    return frozenset(description.split(" | "))


def test_the_cafe_knows_what_the_robot_holds_and_where_it_is():
    task = ground(load_domain("cafe"))
    described = [describe_group(task, g) for g in task.mutex_groups]
    assert "RobotNear(*)" in described and "Holding(*)" in described


def _branches(node, above=frozenset()):
    """(literals checked on the way to an action, the action) for every action of the tree."""
    if isinstance(node, ActionNode):
        yield above, node.action
        return
    if isinstance(node, Sequence):
        checked = set(above)
        for child in node.children:
            if isinstance(child, Condition):
                checked |= set(child.literals)
            else:
                yield from _branches(child, frozenset(checked))
        return
    for child in getattr(node, "children", ()):
        yield from _branches(child, above)


@pytest.mark.parametrize(("source", "goal"), [
    (("blocksworld", "p02"), None), (("gripper", "p02"), None),
    ("cafe", "On_Coffee_Table1 & Holding_Nothing | Holding_VacuumCup & RobotNear_Table2"),
])
@pytest.mark.slow
def test_no_tree_branch_needs_two_atoms_of_a_group(source, goal):
    task = _pddl(*source) if isinstance(source, tuple) else ground(load_domain(source), goal=goal)
    for search in ("dijkstra", "astar", "astar-h2"):
        tree = plan(task, search=search).tree
        branches = list(_branches(tree))
        assert branches
        for literals, action in branches:
            true = {lit >> 1 for lit in literals if not lit & 1}
            assert all(len(group & true) <= 1 for group in task.mutex_groups), action.name


def _reachable(task, limit=20000):
    """Every state reachable from the initial one (breadth-first; the examples are small)."""
    seen, frontier = {task.init}, [task.init]
    while frontier:
        state = frontier.pop()
        for action in task.actions:
            if action.applicable(state):
                successor = action.apply(state)
                if successor not in seen:
                    seen.add(successor)
                    frontier.append(successor)
        assert len(seen) <= limit
    return seen


@needs_fd
@pytest.mark.parametrize(("domain", "problem"), [("blocksworld", "p02"), ("gripper", "p01"),
                                                 pytest.param("hospital", "p01", marks=pytest.mark.slow)])
def test_the_lifted_tasks_groups_hold_in_every_reachable_state_and_keep_the_written_tasks(domain, problem):
    from obtea.domain.pddl.fd_grounding import translator_ground

    loaded = load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl")
    task, _, lifted = translator_ground(loaded, invariants=True)
    assert lifted
    for state in _reachable(task):
        assert all(len(group & state) <= 1 for group in lifted)
    for group in fd_mutex_groups(task):  # what the synthesis on the written ground task proves
        assert any(group <= other for other in lifted)
    assert set(lifted) <= set(ground(loaded).mutex_groups)
