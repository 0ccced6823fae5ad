"""Which reading of a step the simulation takes, and which of its effects are ends: readings
that contradict the step's words, actions on the agent itself, modes an object does not have
(on a workshop domain written for these tests)."""

from __future__ import annotations

from pathlib import Path

import pytest

from intent_support import pddl_domain, procedure_goal
from obtea.intent.procedures import read_procedure
from obtea.logic import to_text

DOMAIN = """(define (domain workshop)
  (:requirements :typing :negative-preconditions :conditional-effects)
  (:types worker thing)
  (:predicates (near ?w - worker ?t - thing) (holding ?w - worker ?t - thing) (worn ?t - thing ?w - worker)
               (facing ?w - worker ?t - thing) (resting_on ?t - thing ?s - thing)
               (beside ?t - thing ?s - thing) (within ?t - thing ?s - thing)
               (open ?t - thing) (shut ?t - thing) (running ?t - thing) (stopped ?t - thing)
               (has_switch ?t - thing) (openable ?t - thing) (portable ?t - thing) (readable ?t - thing)
               (drinkable ?t - thing) (cup ?t - thing) (raised ?t - thing) (perched_on ?w - worker ?t - thing)
               (high ?w - worker))
  (:action walk_to :parameters (?w - worker ?t - thing)
    :effect (and (near ?w ?t) (forall (?o - thing) (when (not (= ?o ?t)) (not (near ?w ?o))))))
  (:action grab :parameters (?w - worker ?t - thing) :precondition (and (near ?w ?t) (portable ?t))
    :effect (holding ?w ?t))
  (:action put_on :parameters (?w - worker ?t - thing ?s - thing) :precondition (and (holding ?w ?t) (near ?w ?s))
    :effect (and (resting_on ?t ?s) (beside ?t ?s) (not (holding ?w ?t))))
  (:action put_inside :parameters (?w - worker ?t - thing ?s - thing) :precondition (and (holding ?w ?t) (near ?w ?s))
    :effect (and (within ?t ?s) (not (holding ?w ?t))))
  (:action put_on_worker :parameters (?w - worker ?t - thing) :precondition (holding ?w ?t)
    :effect (and (worn ?t ?w) (not (holding ?w ?t))))
  (:action turn_to :parameters (?w - worker ?t - thing) :effect (facing ?w ?t))
  (:action switch_on :parameters (?w - worker ?t - thing) :precondition (and (near ?w ?t) (has_switch ?t) (stopped ?t))
    :effect (and (running ?t) (not (stopped ?t))))
  (:action switch_off :parameters (?w - worker ?t - thing) :precondition (and (near ?w ?t) (has_switch ?t) (running ?t))
    :effect (and (stopped ?t) (not (running ?t))))
  (:action open :parameters (?w - worker ?t - thing) :precondition (and (near ?w ?t) (openable ?t) (shut ?t))
    :effect (and (open ?t) (not (shut ?t))))
  (:action shut :parameters (?w - worker ?t - thing) :precondition (and (near ?w ?t) (openable ?t) (open ?t))
    :effect (and (shut ?t) (not (open ?t))))
  (:action pour :parameters (?w - worker ?t - thing ?c - thing) :precondition (and (near ?w ?t) (holding ?w ?c))
    :effect (within ?t ?c))
  (:action sip :parameters (?w - worker ?t - thing)
    :precondition (or (and (drinkable ?t) (holding ?w ?t)) (and (cup ?t) (holding ?w ?t))) :effect ())
  (:action wave :parameters (?w - worker ?t - thing) :precondition (or (raised ?t) (holding ?w ?t)) :effect ())
  (:action perch :parameters (?w - worker ?t - thing) :precondition (near ?w ?t) :effect (perched_on ?w ?t))
  (:action climb :parameters (?w - worker ?t - thing) :precondition (near ?w ?t)
    :effect (and (perched_on ?w ?t) (high ?w)))
  (:action read :parameters (?w - worker ?t - thing) :precondition (and (holding ?w ?t) (readable ?t)) :effect ()))
"""
PROBLEM = """(define (problem shift) (:domain workshop)
  (:objects mechanic - worker manual lathe bench radio toolbox goggles kettle crate tea mug flag
              tool_hammer tool_wrench oil_can - thing)
  (:init (within goggles crate) (portable tool_hammer) (portable tool_wrench) (portable oil_can) (drinkable tea) (cup mug) (portable mug) (portable manual) (readable manual) (openable manual) (portable goggles)
         (has_switch lathe) (stopped lathe) (has_switch kettle) (openable toolbox) (shut toolbox))
  (:goal (running lathe)))
"""


@pytest.fixture
def domain(tmp_path: Path):
    return pddl_domain(tmp_path, DOMAIN, PROBLEM)


def test_a_step_whose_words_name_an_impossible_action_is_not_read_as_another(domain):
    # the radio has no switch: "turn on" is not "turn to" it; what is left is where the worker went
    procedure = read_procedure("Walk over to the radio and turn it on.", domain)
    assert [a.how for a in procedure.steps] == ["applied", "skipped"]
    assert to_text(procedure.goal) == "near(mechanic,radio)"
    assert procedure_goal("Walk over to the lathe and turn it on.", domain) == "running(lathe)"


def test_an_action_on_the_agent_itself_needs_words_for_the_agent(domain):
    assert procedure_goal("Pick up the goggles, walk to the bench and put the goggles on it.", domain) == (
        "resting_on(goggles,bench)")
    procedure = read_procedure("Pick up the goggles and put them on.", domain)
    assert all(a.call[0] != "put_on_worker" for a in procedure.steps)
    assert procedure_goal("Pick up the goggles and put them on myself.", domain) == "worn(goggles,mechanic)"


def test_a_mode_an_object_lacks_set_for_a_later_activity_is_a_means(domain):
    # the manual is neither open nor shut in this problem: opening it serves the reading
    procedure = read_procedure("Pick up the manual, open it and read it.", domain)
    assert procedure.steps[1].how == "relaxed" and procedure.steps[1].stateless
    assert to_text(procedure.goal) == "holding(mechanic,manual)"
    # the toolbox is shut: opening it is a change the words ask for
    assert procedure_goal("Walk to the toolbox and open it.", domain) == "open(toolbox)"


def test_a_mode_set_and_undone_on_an_object_that_had_none_is_no_end(domain):
    # the kettle is neither running nor stopped here: on and then off again changes nothing asked for
    procedure = read_procedure("Walk to the kettle, switch it on and then switch it off again.", domain)
    assert [a.how for a in procedure.steps] == ["applied", "relaxed", "applied"]
    assert procedure.goal is None  # walking there served the switching
    assert procedure_goal("Walk to the lathe, switch it on and then switch it off again.", domain) is None
    assert procedure_goal("Walk to the kettle and switch it on.", domain) == "running(kettle)"


def test_a_placing_that_changes_nothing_is_read_as_the_one_that_does(domain):
    # the goggles are in the crate already: putting them "in" it again can only mean on it
    assert procedure_goal("Pick up the goggles and put them in the crate.", domain) == "resting_on(goggles,crate)"
    assert procedure_goal("Pick up the manual and put it in the crate.", domain) == "within(manual,crate)"


def test_of_the_facts_one_action_makes_on_the_same_objects_its_name_says_which_is_the_point(domain):
    # put_on makes the manual rest on the bench and stand beside it: "on" is what it is for
    assert procedure_goal("Pick up the manual, walk to the bench and put the manual on it.", domain) == (
        "resting_on(manual,bench)")


def test_an_activity_on_a_thing_is_done_on_what_a_step_put_it_in(domain):
    # the tea cannot be sipped on its own: from the mug it was poured into, which is in hand
    procedure = read_procedure("Pick up the mug, pour the tea into it and sip the tea.", domain)
    assert procedure.steps[2].call == ("sip", ("mechanic", "mug"))
    assert to_text(procedure.goal) == "holding(mechanic,mug) & within(tea,mug)"


def test_a_relaxed_activity_is_assumed_done_as_the_domain_would_bring_it_about(domain):
    # the flag cannot be picked up; waving it needs it raised (nothing raises things) or held
    procedure = read_procedure("Walk to the flag and wave it.", domain)
    assert procedure.steps[1].how == "relaxed"
    assert to_text(procedure.goal) == "holding(mechanic,flag)"


def test_a_relation_the_agent_is_already_in_is_not_made_again(domain):
    # "relax on the bench" names perching on it, which climbing onto it already did
    procedure = read_procedure("Walk to the bench and climb onto it. Relax on the bench.", domain)
    assert [a.how for a in procedure.steps] == ["applied", "applied", "repeated"]
    assert to_text(procedure.goal) == "high(mechanic) & perched_on(mechanic,bench)"


def test_a_plural_naming_several_objects_by_their_first_name_word_is_a_step_for_each(domain):
    procedure = read_procedure("Walk to the bench. Put all the tools in the crate.", domain)
    assert [a.call for a in procedure.steps[1:]] == [
        ("put_inside", ("mechanic", "tool_hammer", "crate")), ("put_inside", ("mechanic", "tool_wrench", "crate"))]
    assert to_text(procedure.goal) == "within(tool_hammer,crate) & within(tool_wrench,crate)"


def test_a_plural_modifier_names_no_single_object_it_qualifies(domain):
    # "the oil" may be the oil can; "the oils" are things of a kind, not the can
    assert procedure_goal("Walk to the bench and pick up the oil.", domain) == "holding(mechanic,oil_can)"
    assert all(a.call[1] != ("mechanic", "oil_can") for a in read_procedure(
        "Walk to the bench and pick up the oils.", domain).steps)


def test_a_verb_that_says_its_particle_itself_names_the_switching(domain):
    assert procedure_goal("Walk over to the lathe and start it.", domain) == "running(lathe)"
    assert procedure_goal("Walk to the kettle, start it and later stop it.", domain) is None  # on, then off again
