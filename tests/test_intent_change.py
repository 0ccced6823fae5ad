"""A request asks for a change (of two floors, the one the tiles are not on yet), and a clause
opening with a verb that also names a thing ("Vacuum the rugs") names no such thing.

The domain (a hallway with WordNet-style object names) and the sentences are written for these
tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import first_term_literals, pddl_domain
from obtea.intent.analysis import analyse
from obtea.intent.change import prefer_changes
from obtea.logic import Atom, to_text
from obtea.logic.formula import conjunction

DOMAIN = """
(define (domain hallway)
  (:requirements :strips :typing :negative-preconditions)
  (:types brick_n_01 floor_n_01 rug_n_01 vacuum_n_04 - object)
  (:predicates (onfloor ?a - object ?floor1 - object) (dusty ?o - object) (holding ?o - object))
  (:action grasp :parameters (?o - object) :precondition (not (holding ?o)) :effect (holding ?o))
  (:action place_onfloor :parameters (?o - object ?f - floor_n_01)
     :precondition (holding ?o) :effect (and (onfloor ?o ?f) (not (holding ?o))))
  (:action clean :parameters (?o - object ?v - vacuum_n_04) :precondition (and (dusty ?o) (holding ?v))
     :effect (not (dusty ?o))))
"""

PROBLEM = """
(define (problem hallway-1) (:domain hallway)
  (:objects brick_n_01_1 brick_n_01_2 - brick_n_01 floor_n_01_1 floor_n_01_2 - floor_n_01
            rug_n_01_1 rug_n_01_2 - rug_n_01 vacuum_n_04_1 - vacuum_n_04)
  (:init (onfloor brick_n_01_1 floor_n_01_1) (onfloor brick_n_01_2 floor_n_01_1)
         (dusty rug_n_01_1) (dusty rug_n_01_2))
  (:goal (and (not (dusty rug_n_01_1)))))
"""


@pytest.fixture(scope="module")
def hallway(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("hallway"), DOMAIN, PROBLEM)


def test_of_two_places_the_one_that_changes_something_is_meant(hallway):
    reading = analyse("Stack both bricks on the floor.", hallway)
    assert len(reading.candidates) == 1
    assert first_term_literals("Stack both bricks on the floor.", hallway) == {
        "onfloor(brick_n_01_1,floor_n_01_2)", "onfloor(brick_n_01_2,floor_n_01_2)"}


def test_readings_that_change_as_much_keep_their_order():
    first = conjunction([Atom("onfloor", ("a", "f1"))])
    second = conjunction([Atom("onfloor", ("a", "f2"))])
    assert prefer_changes([first, second], []) == [first, second]
    assert [to_text(c) for c in prefer_changes([first, second], ["onfloor(a,f1)"])] == [to_text(second)]


def test_an_opening_verb_names_no_thing(hallway):
    assert first_term_literals("Vacuum the rugs.", hallway) == {"~dusty(rug_n_01_1)", "~dusty(rug_n_01_2)"}


def test_a_thing_named_elsewhere_stays_a_thing(hallway):
    reading = analyse("Put the vacuum on the floor.", hallway)
    assert "vacuum_n_04_1" in reading.mentioned
