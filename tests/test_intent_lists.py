"""A list under one verb with the place at its end: every item goes there, by the relation the
preposition at the end names (not the first one the verb alone reads as).

The domain (a study with WordNet-style object names) and the sentences are written for these
tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import first_term_literals, pddl_domain, placing_actions

DOMAIN = """
(define (domain study)
  (:requirements :strips :typing :negative-preconditions)
  (:types pen_n_01 ruler_n_01 stapler_n_01 drawer_n_01 desk_n_01 floor_n_01 lamp_n_01 - object)
  (:predicates (inside ?a - object ?b - object) (ontop ?a - object ?b - object)
               (nextto ?a - object ?b - object) (onfloor ?a - object ?floor1 - object) (holding ?o - object))
""" + placing_actions("inside", "ontop", "nextto", "onfloor") + ")\n"

PROBLEM = """
(define (problem study-1) (:domain study)
  (:objects pen_n_01_1 - pen_n_01 ruler_n_01_1 - ruler_n_01 stapler_n_01_1 - stapler_n_01
            drawer_n_01_1 - drawer_n_01 desk_n_01_1 - desk_n_01 floor_n_01_1 - floor_n_01 lamp_n_01_1 - lamp_n_01)
  (:init)
  (:goal (and (inside pen_n_01_1 drawer_n_01_1))))
"""

ITEMS = ("pen_n_01_1", "ruler_n_01_1", "stapler_n_01_1")


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("study"), DOMAIN, PROBLEM)


@pytest.mark.parametrize(("instruction", "relation", "place"), [
    ("Put the pen, the ruler, and the stapler into the drawer.", "inside", "drawer_n_01_1"),
    ("Set the pen, ruler and stapler next to the lamp.", "nextto", "lamp_n_01_1"),
    ("Leave the pen, the ruler, and the stapler on the floor.", "onfloor", "floor_n_01_1"),
])
def test_every_item_of_the_list_goes_where_its_end_says(study, instruction, relation, place):
    assert first_term_literals(instruction, study) == {f"{relation}({item},{place})" for item in ITEMS}


def test_the_first_place_after_the_items_is_theirs(study):
    found = first_term_literals("Put the pen, the ruler, and the stapler inside the drawer by the desk.", study)
    assert {f"inside({item},drawer_n_01_1)" for item in ITEMS} <= found
    assert not any(literal.startswith("nextto(pen") or literal.startswith("nextto(ruler") for literal in found)


def test_a_last_item_the_domain_lacks_leaves_the_others(study):
    found = first_term_literals("Put the pen, the ruler, and the eraser into the drawer.", study)
    assert found == {"inside(pen_n_01_1,drawer_n_01_1)", "inside(ruler_n_01_1,drawer_n_01_1)"}
