"""How far a word's reach goes in a list of requests: "all" over every noun of its list and
over the state words before a noun, a plural pronoun over a list member the problem lacks,
an "or" inside one request of a comma series, a second place for the same things ("next to
the sink and on the counter"), two prepositions before one place, a plural place ("into
the buckets": each thing into one of them) and a verb of filling ("load the cabinet with ...").

The domain (a scullery with WordNet-style object names) and the sentences are written for
these tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import pddl_domain, placing_actions
from obtea.intent.analysis import analyse
from obtea.logic import dnf

DOMAIN = """
(define (domain scullery)
  (:requirements :strips :typing :negative-preconditions)
  (:types cup_n_01 spoon_n_01 plate_n_04 bowl_n_01 sink_n_01 countertop_n_01 cabinet_n_01 bucket_n_01 - object)
  (:predicates (inside ?a - object ?b - object) (ontop ?a - object ?b - object) (under ?a - object ?b - object)
               (nextto ?a - object ?b - object) (stained ?o - object) (holding ?o - object))
""" + placing_actions("inside", "ontop", "nextto", "under") + """
  (:action clean_stained :parameters (?o - object) :precondition (stained ?o) :effect (not (stained ?o))))
"""

PROBLEM = """
(define (problem scullery-1) (:domain scullery)
  (:objects cup_n_01_1 cup_n_01_2 - cup_n_01 spoon_n_01_1 spoon_n_01_2 spoon_n_01_3 - spoon_n_01
            plate_n_04_1 - plate_n_04 bowl_n_01_1 - bowl_n_01 sink_n_01_1 - sink_n_01
            countertop_n_01_1 - countertop_n_01 cabinet_n_01_1 - cabinet_n_01
            bucket_n_01_1 bucket_n_01_2 - bucket_n_01)
  (:init (stained cup_n_01_1) (stained cup_n_01_2) (stained plate_n_04_1))
  (:goal (and (inside cup_n_01_1 sink_n_01_1))))
"""

CUPS = ("cup_n_01_1", "cup_n_01_2")
SPOONS = ("spoon_n_01_1", "spoon_n_01_2", "spoon_n_01_3")


@pytest.fixture(scope="module")
def scullery(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("scullery"), DOMAIN, PROBLEM)


def terms(instruction: str, domain) -> list[set[str]]:
    """The DNF terms of the analysis's first reading, each as a set of literal texts."""
    reading = analyse(instruction, domain)
    assert reading.candidates, f"no reading for {instruction!r}"
    return [{str(literal) for literal in term} for term in dnf(reading.candidates[0])]


def test_all_reaches_every_noun_of_its_list(scullery):
    [term] = terms("Drop all the cups and spoon into the sink.", scullery)
    assert term == {f"inside({o},sink_n_01_1)" for o in (*CUPS, *SPOONS)}


def test_all_reaches_over_a_state_word(scullery):
    [term] = terms("Leave all stained cup in the sink.", scullery)
    assert term == {f"inside({o},sink_n_01_1)" for o in CUPS}


def test_a_plural_pronoun_covers_a_list_whose_middle_names_nothing(scullery):
    [term] = terms("Clean the cups, goblets, and plate and put them in the cabinet.", scullery)
    assert {f"inside({o},cabinet_n_01_1)" for o in (*CUPS, "plate_n_04_1")} <= term


def test_a_second_place_after_and_is_for_the_same_things(scullery):
    [term] = terms("Put the cups next to the sink and on the countertop.", scullery)
    assert term == {f"{relation}({o},{place})" for o in CUPS
                    for relation, place in (("nextto", "sink_n_01_1"), ("ontop", "countertop_n_01_1"))}


def test_an_either_group_after_a_comma_joins_the_request_before(scullery):
    found = terms("Put the bowl in the sink, and along with it, either the plate or a cup.", scullery)
    assert found and all("inside(bowl_n_01_1,sink_n_01_1)" in term for term in found)


@pytest.mark.parametrize(("instruction", "first"), [
    ("Set the bowl beside or on the countertop.", "nextto"),
    ("Please set the bowl either under or on the countertop.", "under"),
])
def test_two_prepositions_share_one_place_as_alternatives(scullery, instruction, first):
    found = terms(instruction, scullery)
    assert sorted(map(sorted, found)) == sorted([[f"{first}(bowl_n_01_1,countertop_n_01_1)"],
                                                 ["ontop(bowl_n_01_1,countertop_n_01_1)"]])


@pytest.mark.parametrize(("instruction", "kept", "alternative"), [
    ("Put the bowl in the sink, set the plate on the countertop or in the cabinet, and put the cups next to the sink.",
     {"inside(bowl_n_01_1,sink_n_01_1)", *(f"nextto({o},sink_n_01_1)" for o in CUPS)},
     "ontop(plate_n_04_1,countertop_n_01_1)"),
    ("Put the cups in the sink, set the bowl either beside or on the countertop, and put the plate in the cabinet.",
     {"inside(plate_n_04_1,cabinet_n_01_1)", *(f"inside({o},sink_n_01_1)" for o in CUPS)},
     "ontop(bowl_n_01_1,countertop_n_01_1)"),
])
def test_an_or_inside_one_request_of_a_list_stays_in_that_request(scullery, instruction, kept, alternative):
    found = terms(instruction, scullery)
    assert len(found) == 2
    assert all(kept <= term for term in found)
    assert {alternative in term for term in found} == {True, False}


def test_no_thing_is_placed_relative_to_itself(scullery):
    reading = analyse("Scrub the sink and the bowl, and put the plate under the sink.", scullery)
    literals = {str(literal) for term in dnf(reading.candidates[0]) for literal in term}
    assert "under(sink_n_01_1,sink_n_01_1)" not in literals and "nextto(sink_n_01_1,sink_n_01_1)" not in literals


def test_things_put_into_a_plural_place_go_one_into_each_in_turn(scullery):
    [term] = terms("Drop the spoons into the buckets.", scullery)
    assert term == {"inside(spoon_n_01_1,bucket_n_01_1)", "inside(spoon_n_01_2,bucket_n_01_2)",
                    "inside(spoon_n_01_3,bucket_n_01_1)"}


def test_taking_things_out_of_a_plural_place_takes_them_out_of_every_one(scullery):
    [term] = terms("Take the spoons out of the buckets.", scullery)
    assert term == {f"~inside({spoon},{bucket})" for spoon in SPOONS for bucket in ("bucket_n_01_1", "bucket_n_01_2")}


@pytest.mark.parametrize("instruction", [
    "Load the cabinet with the bowl, a goblet, and the plate.",
    "Please pack the cabinet with the bowl and the plate.",
])
def test_a_verb_of_filling_puts_the_things_after_with_into_its_object(scullery, instruction):
    [term] = terms(instruction, scullery)
    assert term == {"inside(bowl_n_01_1,cabinet_n_01_1)", "inside(plate_n_04_1,cabinet_n_01_1)"}
