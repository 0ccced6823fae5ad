"""Distribution and counts: "each", "separate", "a" and numerals ground a relation over the
problem's objects as an assignment, not as every pairing.

The domain (a potting shed with WordNet-style object names) and the sentences are written for
these tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import first_term_literals, pddl_domain
from obtea.intent.analysis import analyse

DOMAIN = """
(define (domain potting_shed)
  (:requirements :strips :typing :negative-preconditions)
  (:types seedling_n_01 flowerpot_n_01 trowel_n_01 crate_n_01 bulb_n_01 - object)
  (:predicates (inside ?a - object ?b - object) (ontop ?a - object ?b - object) (holding ?o - object)
               (soaked ?o - object))
  (:action grasp :parameters (?o - object) :precondition (not (holding ?o)) :effect (holding ?o))
  (:action place_inside :parameters (?o - object ?c - object)
     :precondition (holding ?o) :effect (and (inside ?o ?c) (not (holding ?o))))
  (:action place_ontop :parameters (?o - object ?s - object)
     :precondition (holding ?o) :effect (and (ontop ?o ?s) (not (holding ?o))))
  (:action soak :parameters (?o - object) :precondition (not (soaked ?o)) :effect (soaked ?o)))
"""

PROBLEM = """
(define (problem potting_shed-1) (:domain potting_shed)
  (:objects seedling_n_01_1 seedling_n_01_2 seedling_n_01_3 - seedling_n_01
            flowerpot_n_01_1 flowerpot_n_01_2 flowerpot_n_01_3 - flowerpot_n_01
            bulb_n_01_1 bulb_n_01_2 bulb_n_01_3 bulb_n_01_4 - bulb_n_01
            crate_n_01_1 crate_n_01_2 - crate_n_01 trowel_n_01_1 - trowel_n_01)
  (:init)
  (:goal (and (soaked seedling_n_01_1))))
"""


@pytest.fixture(scope="module")
def shed(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("shed"), DOMAIN, PROBLEM)


literals = first_term_literals


def pairs(found: set[str]) -> dict[str, list[str]]:
    """Each container with what the literals put inside it."""
    inside: dict[str, list[str]] = {}
    for literal in sorted(found):
        assert literal.startswith("inside("), literal
        thing, container = literal[len("inside("):-1].split(",")
        inside.setdefault(container, []).append(thing)
    return inside


SEEDLINGS = {"seedling_n_01_1", "seedling_n_01_2", "seedling_n_01_3"}
POTS = {"flowerpot_n_01_1", "flowerpot_n_01_2", "flowerpot_n_01_3"}


@pytest.mark.parametrize("instruction", [
    "Set one seedling in each flowerpot.",
    "Could you put each seedling into a flowerpot?",
    "Drop the seedlings into separate flowerpots.",
])
def test_a_share_each_gives_every_object_its_own_partner(shed, instruction):
    inside = pairs(literals(instruction, shed))
    assert set(inside) == POTS
    assert all(len(things) == 1 for things in inside.values())
    assert {t for things in inside.values() for t in things} == SEEDLINGS


def test_a_numeral_with_each_gives_each_its_count_of_distinct_objects(shed):
    inside = pairs(literals("Please put two bulbs in each crate.", shed))
    assert set(inside) == {"crate_n_01_1", "crate_n_01_2"}
    assert all(len(things) == 2 for things in inside.values())
    assert len({t for things in inside.values() for t in things}) == 4


def test_a_numeral_alone_is_a_count_not_an_instance_number(shed):
    found = literals("Soak two seedlings.", shed)
    assert len(found) == 2 and all(f.startswith("soaked(seedling_n_01_") for f in found)


def test_every_without_a_share_still_means_all(shed):
    assert literals("Soak every seedling.", shed) == {f"soaked({s})" for s in SEEDLINGS}
    assert literals("Put both crates on the trowel.", shed) == {
        "ontop(crate_n_01_1,trowel_n_01_1)", "ontop(crate_n_01_2,trowel_n_01_1)"}


def test_too_few_objects_for_distinct_shares_is_no_assignment(shed):
    # four bulbs, two crates: no crate each; the reading falls back to one crate for all
    inside = pairs(literals("Put every bulb in a crate.", shed))
    assert len(inside) == 1 and len(next(iter(inside.values()))) == 4


def test_counts_of_several_placing_requests_take_different_objects(shed):
    found = literals("Put one bulb on the trowel and two bulbs into the first crate.", shed)
    placed = [literal.split("(")[1].split(",")[0] for literal in found]
    assert len(found) == 3 and len(set(placed)) == 3


def test_separate_across_a_list_gives_each_item_its_own_container(shed):
    inside = pairs(literals("Put the first seedling and the second bulb into separate flowerpots.", shed))
    assert len(inside) == 2 and all(len(things) == 1 for things in inside.values())
    assert sorted(t for things in inside.values() for t in things) == ["bulb_n_01_2", "seedling_n_01_1"]


def test_a_quantifier_after_a_preposition_is_no_missing_object(shed):
    assert analyse("Please put two bulbs in each crate.", shed).warnings == []
    warnings = analyse("Please put two bulbs in each patio.", shed).warnings
    assert any("'patio'" in w for w in warnings) and not any("'each'" in w for w in warnings)
