"""Which actions move the agent: a universal effect that depends on where things are
(``forall ... when``, walking away from what is not near the goal) is a movement; a grasp
that lets go of every relation of the object it takes is not. Requests that take things
("pick up the cups and drop them in the bin") are not read as a walk.

The domain and the sentences are written for these tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import pddl_domain
from obtea.intent.analysis import analyse
from obtea.intent.interpreter import interpret
from obtea.intent.procedure_simulation import Simulation, pddl_world
from obtea.intent.procedures import adopt_procedure, read_procedure

DOMAIN = """
(define (domain pantry)
  (:requirements :strips :typing :negative-preconditions :conditional-effects :universal-preconditions)
  (:types cup_n_01 bin_n_01 agent - object)
  (:predicates (inside ?a - object ?b - object) (holding ?o - object) (near ?o - object)
               (same ?a - object ?b - object))
  (:action go_to :parameters (?o - object) :precondition (not (near ?o))
     :effect (and (near ?o) (forall (?x - object) (when (and (near ?x) (not (same ?x ?o))) (not (near ?x))))))
  (:action grasp :parameters (?o - object) :precondition (and (near ?o) (not (holding ?o)))
     :effect (and (holding ?o) (forall (?x - object) (not (inside ?o ?x)))))
  (:action drop_inside :parameters (?o - object ?c - object) :precondition (and (holding ?o) (near ?c))
     :effect (and (inside ?o ?c) (not (holding ?o)))))
"""

PROBLEM = """
(define (problem pantry-1) (:domain pantry)
  (:objects cup_n_01_1 cup_n_01_2 cup_n_01_3 - cup_n_01 bin_n_01_1 - bin_n_01 agent_1 - agent)
  (:init (same cup_n_01_1 cup_n_01_1) (same cup_n_01_2 cup_n_01_2) (same cup_n_01_3 cup_n_01_3)
         (same bin_n_01_1 bin_n_01_1))
  (:goal (and (inside cup_n_01_1 bin_n_01_1))))
"""


@pytest.fixture(scope="module")
def pantry(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("pantry"), DOMAIN, PROBLEM)


def test_only_a_conditional_universal_effect_is_a_movement(pantry):
    simulation = Simulation(pddl_world(pantry), pantry)
    assert simulation.movements == {"go_to"}


def test_taking_things_and_putting_them_away_is_read_as_requests(pantry):
    result = interpret("Pick up all the cups and drop them inside the bin.", pantry, None, pipeline="structure")
    assert result.goal is not None
    found = {str(literal) for literal in next(iter(result.dnf()))}
    assert found == {f"inside(cup_n_01_{i},bin_n_01_1)" for i in (1, 2, 3)}



def test_requests_read_in_part_are_kept_when_their_steps_end_in_less(pantry):
    instruction = "Pick up the cups and drop them inside the bin."
    reading = analyse(instruction, pantry)
    reading.complete = False  # as when a place the domain lacks leaves one request open
    asked = list(reading.candidates)
    assert read_procedure(instruction, pantry).goal is not None
    assert not adopt_procedure(reading, pantry)
    assert reading.candidates == asked
