"""Taking a thing *to* a place: "move the crate to the floor" names no relation, so the place
says which one (its type: only ``onfloor`` takes a floor; else the relation the initial state
already holds things by: things lie *on* the bench, they are *in* the bin). A step that names
two things after a verb of walking ("move the crate to the floor") carries the first to the
second: the requests stand, not a procedure that walks. A step whose "them" stands for nothing
named ("gather the tins and put them in the bin", no tin here) is no step at all, and words
that no action reads ("sort the crates") ask for no walk unless someone tells of one.

The domain (a storeroom with WordNet-style object names and a walking action with universal
effects, as embodied benchmarks write them) and the sentences are written for these tests.
"""

from __future__ import annotations

import pytest

from intent_support import pddl_domain
from obtea.intent.analysis import analyse
from obtea.intent.interpreter import interpret
from obtea.logic import dnf, to_text

DOMAIN = """
(define (domain storeroom)
  (:requirements :strips :typing :negative-preconditions :conditional-effects)
  (:types crate_n_01 bin_n_01 bench_n_01 floor_n_01 - object agent)
  (:predicates (inside ?a - object ?b - object) (ontop ?a - object ?b - object)
               (onfloor ?a - object ?f - floor_n_01) (holding ?o - object) (near ?o - object))
  (:action walk_to :parameters (?o - object ?g - agent) :precondition (not (near ?o))
     :effect (and (near ?o) (forall (?x - object) (when (near ?x) (not (near ?x))))))
  (:action grasp :parameters (?o - object ?g - agent) :precondition (and (near ?o) (not (holding ?o)))
     :effect (holding ?o))
  (:action place_inside :parameters (?o - object ?p - object ?g - agent) :precondition (holding ?o)
     :effect (and (inside ?o ?p) (not (holding ?o))))
  (:action place_ontop :parameters (?o - object ?p - object ?g - agent) :precondition (holding ?o)
     :effect (and (ontop ?o ?p) (not (holding ?o))))
  (:action place_onfloor :parameters (?o - object ?f - floor_n_01 ?g - agent) :precondition (holding ?o)
     :effect (and (onfloor ?o ?f) (not (holding ?o)))))
"""

PROBLEM = """
(define (problem storeroom-1) (:domain storeroom)
  (:objects crate_n_01_1 crate_n_01_2 - crate_n_01 bin_n_01_1 - bin_n_01 bench_n_01_1 - bench_n_01
            floor_n_01_1 - floor_n_01 agent_n_01_1 - agent)
  (:init (ontop crate_n_01_2 bench_n_01_1) (onfloor crate_n_01_1 floor_n_01_1) (onfloor bin_n_01_1 floor_n_01_1))
  (:goal (and (onfloor crate_n_01_2 floor_n_01_1))))
"""


@pytest.fixture(scope="module")
def storeroom(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("storeroom"), DOMAIN, PROBLEM)


@pytest.mark.parametrize(("instruction", "literal"), [
    ("Move crate 2 to the floor.", "onfloor(crate_n_01_2,floor_n_01_1)"),  # the place's type
    ("Please take crate 1 to the bench.", "ontop(crate_n_01_1,bench_n_01_1)"),  # things lie on the bench
])
def test_to_a_place_takes_the_relation_the_place_suggests(storeroom, instruction, literal):
    reading = analyse(instruction, storeroom)
    assert [to_text(c) for c in reading.candidates[:1]] == [literal]


@pytest.mark.parametrize("instruction", [
    "Move crate 2 to the floor and place crate 1 on top of crate 2.",
    "Move crate 2 to the floor and place crate 1 on top of it.",  # "it": crate 2, not crate 1 itself
])
def test_carrying_one_thing_to_another_keeps_every_request(storeroom, instruction):
    result = interpret(instruction, storeroom, None, pipeline="structure")
    [term] = dnf(result.goal)
    assert {str(literal) for literal in term} == {"onfloor(crate_n_01_2,floor_n_01_1)",
                                                      "ontop(crate_n_01_1,crate_n_01_2)"}


def test_a_step_whose_pronoun_stands_for_nothing_moves_nothing(storeroom):
    result = interpret("Gather all the tins and put them into the bin.", storeroom, None, pipeline="structure")
    assert result.goal is None  # no tin here: nothing goes into the bin, the bin goes nowhere
    assert result.coverage == "empty"


def test_words_no_action_reads_ask_for_no_walk(storeroom):
    result = interpret("Sort the crates.", storeroom, None, pipeline="structure")
    assert result.goal is None  # sorting is no action here, and going to the crates was not asked


def test_a_told_visit_still_ends_where_it_went(storeroom):
    result = interpret("I pet the bin.", storeroom, None, pipeline="structure")
    assert str(result.goal) == "near(bin_n_01_1)"


GARAGE = """
(define (domain garage)
  (:requirements :strips :typing)
  (:types car bay)
  (:predicates (parked ?c - car ?b - bay) (washed-in ?c - car ?b - bay) (driving ?c - car))
  (:action park :parameters (?c - car ?b - bay) :precondition (driving ?c)
     :effect (and (parked ?c ?b) (not (driving ?c))))
  (:action wash :parameters (?c - car ?b - bay) :precondition (parked ?c ?b) :effect (washed-in ?c ?b)))
"""

GARAGE_PROBLEM = """
(define (problem garage-1) (:domain garage)
  (:objects van - car bay1 bay2 - bay)
  (:init (driving van))
  (:goal (parked van bay1)))
"""


def test_a_way_of_putting_reads_put_too(tmp_path):
    # WordNet makes "park" a way of putting a thing somewhere: "put the van in bay 2" parks it
    garage = pddl_domain(tmp_path, GARAGE, GARAGE_PROBLEM)
    reading = analyse("Put the van in bay 2.", garage)
    assert [to_text(c) for c in reading.candidates[:1]] == ["parked(van,bay2)"]
