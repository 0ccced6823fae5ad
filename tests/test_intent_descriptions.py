"""Words that describe rather than ask, and verbs the domain lacks: a place that says which thing
is meant ("the box sitting on the bench", "in the box on the bench") or where a movable place
is to be ("in box 2 next to the shelf"), a request whose verb the domain lacks (its things are
not lent to the next request's verb), a thing of a kind the problem has none of ("the ladder":
it keeps its slot), a plural word that only modifies a name ("the paints" are no paint can), a
place after its preposition (never the thing put), a number no object carries ("box 3" of two
boxes: reported, and its request asks for nothing, as one about a place the problem lacks
does), a bare "on top" (of the thing put down before), a state word before a listed item ("a
sanded plank": that state, and the list's place), a verb the domain lacks read as its WordNet
hypernym ("scrub" as "clean"), and a word of its own that is no misspelling of a kind word
("stool" is no "tool").

The domain (a workshop with WordNet-style object names) and the sentences are written for
these tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import pddl_domain, placing_actions
from obtea.intent.analysis import analyse
from obtea.intent.interpreter import interpret
from obtea.logic import dnf, to_text

DOMAIN = """
(define (domain workshop)
  (:requirements :strips :typing :negative-preconditions)
  (:types hammer_n_02 box_n_01 bench_n_01 shelf_n_01 ladder_n_01 paint_can_n_01 plank_n_01 - object)
  (:predicates (inside ?a - object ?b - object) (ontop ?a - object ?b - object)
               (nextto ?a - object ?b - object) (dusty ?o - object) (sanded ?o - object) (holding ?o - object))
""" + placing_actions("inside", "ontop", "nextto") + """
  (:action clean_dusty :parameters (?o - object) :precondition (dusty ?o) :effect (not (dusty ?o)))
  (:action sand :parameters (?o - object) :precondition (not (sanded ?o)) :effect (sanded ?o)))
"""

PROBLEM = """
(define (problem workshop-1) (:domain workshop)
  (:objects hammer_n_02_1 - hammer_n_02 box_n_01_1 box_n_01_2 - box_n_01 bench_n_01_1 - bench_n_01
            shelf_n_01_1 - shelf_n_01 paint_can_n_01_1 - paint_can_n_01
            plank_n_01_1 - plank_n_01)
  (:init (ontop box_n_01_2 bench_n_01_1) (dusty box_n_01_1) (dusty box_n_01_2) (dusty shelf_n_01_1))
  (:goal (and (inside hammer_n_02_1 box_n_01_1))))
"""


@pytest.fixture(scope="module")
def workshop(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("workshop"), DOMAIN, PROBLEM)


def terms(instruction: str, domain) -> list[set[str]]:
    """The DNF terms of the analysis's first reading, each as a set of literal texts."""
    reading = analyse(instruction, domain)
    return [{str(literal) for literal in term} for term in dnf(reading.candidates[0])] if reading.candidates else []


@pytest.mark.parametrize("instruction", [
    "Dust the box sitting on the bench.",
    "Please dust the box that is on the bench.",
])
def test_a_described_place_picks_the_thing_and_is_no_argument(workshop, instruction):
    assert terms(instruction, workshop) == [{"~dusty(box_n_01_2)"}]


def test_a_described_place_of_an_unknown_thing_is_not_the_request_object(workshop):
    assert terms("Dust the lamp located on the bench.", workshop) == []


def test_is_before_the_participle_keeps_the_place_a_request(workshop):
    assert terms("Make sure the hammer is located on the shelf.", workshop) == [{"ontop(hammer_n_02_1,shelf_n_01_1)"}]


def test_things_of_a_verb_the_domain_lacks_do_not_borrow_the_next_verb(workshop):
    found = terms("Oil the hammer and the shelf, and set the box on the bench.", workshop)
    assert found and all(term & {"ontop(hammer_n_02_1,bench_n_01_1)", "ontop(shelf_n_01_1,bench_n_01_1)"} == set()
                         for term in found)
    assert all(any(literal.startswith("ontop(box_n_01") for literal in term) for term in found)


def test_things_listed_without_a_verb_still_share_the_verb_after_them(workshop):
    found = terms("The hammer and the bench onto the shelf, please.", workshop)
    assert found == [{"ontop(hammer_n_02_1,shelf_n_01_1)", "ontop(bench_n_01_1,shelf_n_01_1)"}]


def test_a_kind_the_problem_lacks_is_reported_and_the_reading_is_partial(workshop):
    result = interpret("Dust the shelf and the ladder.", workshop, None, pipeline="structure")
    assert to_text(result.goal) == "~dusty(shelf_n_01_1)"
    assert result.coverage == "partial"
    assert result.ungrounded == [{"word": "ladder", "closest": [], "type": "ladder_n_01"}]
    assert any("ladder_n_01" in warning for warning in result.warnings)


@pytest.mark.parametrize("instruction", ["Scrub the shelf.", "Please rinse the shelf."])
def test_a_verb_the_domain_lacks_reads_as_its_hypernym_the_domain_has(workshop, instruction):
    assert terms(instruction, workshop) == [{"~dusty(shelf_n_01_1)"}]


def test_a_verb_whose_hypernyms_the_domain_lacks_asks_for_nothing(workshop):
    reading = analyse("Oil the hammer.", workshop)
    assert reading.candidates == []
    assert any("hammer" in warning for warning in reading.warnings)


def test_a_verb_that_moves_things_somewhere_is_not_read_as_a_state(workshop):
    # "wash" climbs to "clean", but with a place it moves the hammer: no state of it is asked
    assert all("~dusty(hammer_n_02_1)" not in term for term in terms("Wash the hammer into the box.", workshop))


def test_a_place_after_the_place_picks_which_one(workshop):
    assert terms("Put the hammer in the box on the bench.", workshop) == [{"inside(hammer_n_02_1,box_n_01_2)"}]


def test_a_movable_place_is_asked_to_be_where_the_words_say(workshop):
    assert terms("Put the hammer in box 2 next to the shelf.", workshop) == [
        {"inside(hammer_n_02_1,box_n_01_2)", "nextto(box_n_01_2,shelf_n_01_1)"}]


def test_a_fixed_place_is_only_told_where(workshop):
    reading = analyse("Put the hammer on the bench near the shelf.", workshop)
    assert [{str(literal) for literal in term} for term in dnf(reading.candidates[0])] == [
        {"ontop(hammer_n_02_1,bench_n_01_1)"}]
    assert not any("shelf" in warning for warning in reading.warnings)


@pytest.mark.parametrize("instruction", [
    "Put the hammer on the bench and the box on top.",
    "Put the hammer on the bench, then set the box on top.",
])
def test_a_bare_on_top_is_on_the_thing_put_down_before(workshop, instruction):
    found = terms(instruction, workshop)
    assert found and all({"ontop(hammer_n_02_1,bench_n_01_1)"} <= term for term in found)
    assert all(any(literal.endswith(",hammer_n_02_1)") and literal.startswith("ontop(box_n_01_") for literal in term)
               for term in found)


def test_a_thing_the_problem_lacks_leaves_its_slot_to_no_place(workshop):
    found = terms("Put the hammer in box 1, and the ladder in box 2.", workshop)
    assert found and all("inside(box_n_01_2,box_n_01_1)" not in term for term in found)


def test_a_plural_word_that_only_modifies_a_name_names_nothing(workshop):
    found = terms("Put the hammer and the paints in box 1.", workshop)
    assert found == [{"inside(hammer_n_02_1,box_n_01_1)"}]  # "the paints" are no paint can


def test_the_thing_of_a_relation_is_never_the_place_after_its_preposition(workshop):
    found = terms("Put the hammer on the shelf, and the paints in box 1.", workshop)
    assert found and all("(box_n_01_1," not in literal for term in found for literal in term)


def test_a_number_no_object_carries_names_nothing_and_is_reported(workshop):
    reading = analyse("Put the hammer on the bench, and set box 3 next to the shelf.", workshop)
    assert [{str(literal) for literal in term} for term in dnf(reading.candidates[0])] == [
        {"ontop(hammer_n_02_1,bench_n_01_1)"}]  # neither box 1 nor box 2, nor the hammer, goes to the shelf
    assert reading.ungrounded == [{"word": "box 3", "closest": ["box_n_01_1", "box_n_01_2"]}]


def test_a_place_the_problem_lacks_borrows_no_other_place(workshop):
    found = terms("Put the hammer on the ladder, and set box 1 on the shelf.", workshop)
    assert found == [{"ontop(box_n_01_1,shelf_n_01_1)"}]  # the hammer goes on no shelf instead


def test_a_state_word_before_a_listed_item_asks_for_the_state_and_the_place(workshop):
    found = terms("Set the hammer, a sanded plank, and a whole box 1 on the shelf.", workshop)
    assert found == [{"ontop(hammer_n_02_1,shelf_n_01_1)", "ontop(plank_n_01_1,shelf_n_01_1)",
                      "ontop(box_n_01_1,shelf_n_01_1)", "sanded(plank_n_01_1)"}]


def test_the_last_item_of_a_list_may_name_nothing_and_still_name_the_place(workshop):
    found = terms("Set the hammer, and nails on the shelf.", workshop)
    assert found == [{"ontop(hammer_n_02_1,shelf_n_01_1)"}]


def test_a_word_of_its_own_is_no_misspelling_of_a_kind_word(workshop):
    # "stool" is one letter from "tool" (the hammer's kind), but a word of its own
    assert terms("Dust the stool.", workshop) == []


def test_a_name_word_that_ends_its_phrase_names_the_object(workshop):
    # "the paint" of paint_can_n_01_1, as a list item: the can (before a noun it only qualifies it)
    found = terms("Dust the shelf and the paint, then put the hammer in box 1.", workshop)
    assert found and all("~dusty(paint_can_n_01_1)" in term for term in found)


def test_a_word_right_after_a_subject_is_a_verb_not_a_name(workshop):
    reading = analyse("I can't reach the shelf; please dust box 1.", workshop)
    assert "paint_can_n_01_1" not in reading.mentioned  # "can" is no paint can
