"""Pronouns: "it" is the thing acted on before, not the place it went to; "them" and "they"
stand for the last group of several things, quantified kinds ("every mug") included.

The domain (a small workshop with WordNet-style object names) and the sentences are written
for these tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import first_term_literals, pddl_domain, placing_actions
from obtea.intent.anaphora import group_ending
from obtea.intent.clause_reader import ClauseReader

DOMAIN = """
(define (domain workshop)
  (:requirements :strips :typing :negative-preconditions)
  (:types radio_n_01 desk_n_01 mug_n_01 shelf_n_01 rag_n_01 sponge_n_01 bucket_n_01 - object)
  (:predicates (inside ?a - object ?b - object) (ontop ?a - object ?b - object)
               (under ?a - object ?b - object) (toggled_on ?o - object) (dusty ?o - object)
               (holding ?o - object))
""" + placing_actions("inside", "ontop", "under") + """
  (:action toggle_on :parameters (?o - object) :precondition (not (toggled_on ?o)) :effect (toggled_on ?o))
  (:action clean :parameters (?o - object) :precondition (dusty ?o) :effect (not (dusty ?o))))
"""

PROBLEM = """
(define (problem workshop-1) (:domain workshop)
  (:objects radio_n_01_1 - radio_n_01 desk_n_01_1 - desk_n_01 mug_n_01_1 mug_n_01_2 mug_n_01_3 - mug_n_01
            shelf_n_01_1 - shelf_n_01 rag_n_01_1 - rag_n_01 sponge_n_01_1 - sponge_n_01
            bucket_n_01_1 - bucket_n_01)
  (:init (dusty mug_n_01_1) (dusty mug_n_01_2) (dusty mug_n_01_3) (dusty desk_n_01_1))
  (:goal (and (toggled_on radio_n_01_1))))
"""

MUGS = ("mug_n_01_1", "mug_n_01_2", "mug_n_01_3")


@pytest.fixture(scope="module")
def workshop(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("workshop"), DOMAIN, PROBLEM)


def test_it_is_the_thing_placed_not_the_place(workshop):
    found = first_term_literals("Set the radio under the desk, then check that it is turned on.", workshop)
    assert found == {"under(radio_n_01_1,desk_n_01_1)", "toggled_on(radio_n_01_1)"}


def test_them_after_a_quantified_kind_is_every_object_of_it(workshop):
    found = first_term_literals("Wipe every mug and then stand them on the shelf.", workshop)
    assert {f"ontop({mug},shelf_n_01_1)" for mug in MUGS} <= found
    assert not any(literal.startswith(("ontop(shelf", "inside(")) for literal in found)


def test_they_agree_in_number_with_the_group_named_before(workshop):
    found = first_term_literals("Stand all the mugs on the desk; they should not be dusty.", workshop)
    assert {f"ontop({mug},desk_n_01_1)" for mug in MUGS} | {f"~dusty({mug})" for mug in MUGS} == found


def test_none_of_them_asks_that_none_is_so(workshop):
    found = first_term_literals("Look at every mug: none of them should be dusty.", workshop)
    assert found == {f"~dusty({mug})" for mug in MUGS}


def test_them_skips_a_single_thing_for_the_group_of_several_before_it(workshop):
    found = first_term_literals("Take the rag and the sponge to clean the desk, and leave them inside the bucket.",
                                workshop)
    assert {"inside(rag_n_01_1,bucket_n_01_1)", "inside(sponge_n_01_1,bucket_n_01_1)"} <= found
    assert "inside(desk_n_01_1,bucket_n_01_1)" not in found


def test_a_count_inside_a_list_keeps_the_group_whole(workshop):
    reader = ClauseReader("Wipe the rag, two mugs and the sponge", workshop)  # "two" counts the mugs
    tokens, mentions = reader.tokens, reader.mentions
    group = group_ending(tokens, mentions, mentions[-1])
    assert group == mentions and len(group) == 3
    assert group[0].objects == ("rag_n_01_1",) and group[-1].objects == ("sponge_n_01_1",)
