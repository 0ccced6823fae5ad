"""Mutex groups: inferred on the café and the PDDL examples, sound along random walks,
declared groups checked against the initial state."""

from __future__ import annotations

import logging
import random
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from obtea.check.sampling import walk_states
from obtea.domain import describe_group, ground, load_domain, parse_native, verify_mutex_group
from obtea.domain.cafe import cafe_task
from obtea.domain.mutex import violated_groups
from obtea.errors import DomainError

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "pddl"


def example(domain: str, problem: str):
    return ground(load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl"))


@pytest.fixture(scope="module")
def cafe():
    return cafe_task()


def group_texts(task):
    return [describe_group(task, g) for g in task.mutex_groups]


def test_the_cafe_robot_near_and_holding_groups_are_found(cafe):
    texts = group_texts(cafe)
    assert "RobotNear(*)" in texts and "Holding(*)" in texts
    near = next(g for g in cafe.mutex_groups if describe_group(cafe, g) == "RobotNear(*)")
    held = next(g for g in cafe.mutex_groups if describe_group(cafe, g) == "Holding(*)")
    assert len(near) == 77 and len(held) == 57
    # each item is on one place or held, never two of these (58 groups in all)
    assert "On(Coffee,*) | Holding(Coffee)" in texts and len(texts) == 58


def test_groups_that_do_not_hold_are_not_inferred(cafe):
    active = frozenset(cafe.atoms.id(f"Active({a})") for a in ("AC", "TubeLight", "HallLight"))
    assert not verify_mutex_group(cafe, active)  # two lights can be on at once
    on_bar = frozenset(cafe.atoms.id(f"On({o},Bar)") for o in ("Apple", "Banana"))
    assert not verify_mutex_group(cafe, on_bar)  # both are on the bar initially


def test_the_pddl_examples_get_their_invariants():
    def parts(texts):  # the order of a group's parts follows the atom ids, which the grounder picks
        return {frozenset(text.split(" | ")) for text in texts}

    blocks = parts(group_texts(example("blocksworld", "p01")))
    assert parts(["ontable(a) | holding(a) | on(a,*)", "on(*,a) | clear(a) | holding(a)"]) <= blocks
    gripper = parts(group_texts(example("gripper", "p01")))
    assert parts(["at-robby(*)", "at(ball1,*) | carry(ball1,*)", "free(left) | carry(*,left)"]) <= gripper


@pytest.mark.slow
@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10**6))
def test_no_state_on_a_random_walk_violates_a_cafe_group(cafe, seed):
    for state in walk_states(cafe, random.Random(seed), 40):
        assert violated_groups(cafe, state) == []


@pytest.mark.parametrize("domain, problem", [("blocksworld", "p02"), ("gripper", "p01"), ("gripper", "p02")])
def test_no_state_on_random_walks_violates_an_example_group(domain, problem):
    task = example(domain, problem)
    assert task.mutex_groups
    for seed in range(20):
        for state in walk_states(task, random.Random(seed), 60):
            assert violated_groups(task, state) == []


DECLARED = """\
name = "lamps"
init = ["On(L1)"]
mutex = [%s]

[types]
lamp = "object"

[objects]
lamp = ["L1", "L2", "L3"]

[predicates]
On = ["?l - lamp"]

[[actions]]
name = "Switch"
parameters = ["?a - lamp", "?b - lamp"]
pre = ["On(?a)", "?a != ?b"]
add = ["On(?b)"]
del = ["On(?a)"]

[[actions]]
name = "Flash"
parameters = ["?a - lamp"]
pre = ["~On(?a)", "On(L3)"]
add = ["On(?a)"]
"""


def test_declared_groups_are_used_and_unprovable_ones_are_trusted_with_a_warning(caplog):
    task = ground(parse_native(DECLARED % "", source="lamps.toml"))
    assert task.mutex_groups == ()  # Flash can light a second lamp, so On(*) is not an invariant
    with caplog.at_level(logging.WARNING):
        task = ground(parse_native(DECLARED % '["On(*)"]', source="lamps.toml"))
    assert group_texts(task) == ["On(*)"]
    assert "could not be proven" in caplog.text


def test_a_declared_group_the_initial_state_violates_is_an_error():
    text = (DECLARED % '["On(*)"]').replace('init = ["On(L1)"]', 'init = ["On(L1)", "On(L2)"]')
    with pytest.raises(DomainError, match=r"declared mutex group On\(\*\) is violated by the initial state"):
        ground(parse_native(text, source="lamps.toml"))


def test_the_pddl_reader_reads_declared_groups_from_comments():
    domain = load_domain(EXAMPLES / "gripper" / "domain.pddl", EXAMPLES / "gripper" / "p01.pddl")
    assert [str(m) for m in domain.mutexes] == ["at-robby(*)"]
