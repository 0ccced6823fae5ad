"""The states a request names: of the states a verb reads as ("wipe" ends both dust and
grease), the ones its words name, as the state's own word or the noun it is made from.

The domain (a garage with WordNet-style object names) and the sentences are written for these
tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import first_term_literals, pddl_domain
from obtea.intent.state_words import state_forms

DOMAIN = """
(define (domain garage)
  (:requirements :strips :typing :negative-preconditions)
  (:types bench_n_01 bike_n_01 rag_n_01 - object)
  (:predicates (dusty ?o - object) (greasy ?o - object) (holding ?o - object))
  (:action grasp :parameters (?o - object) :precondition (not (holding ?o)) :effect (holding ?o))
  (:action clean_dusty :parameters (?o - object ?r - rag_n_01) :precondition (and (dusty ?o) (holding ?r))
     :effect (not (dusty ?o)))
  (:action clean_greasy :parameters (?o - object ?r - rag_n_01) :precondition (and (greasy ?o) (holding ?r))
     :effect (not (greasy ?o))))
"""

PROBLEM = """
(define (problem garage-1) (:domain garage)
  (:objects bench_n_01_1 - bench_n_01 bike_n_01_1 - bike_n_01 rag_n_01_1 - rag_n_01)
  (:init (dusty bench_n_01_1) (greasy bench_n_01_1) (dusty bike_n_01_1) (greasy bike_n_01_1))
  (:goal (and (not (dusty bench_n_01_1)))))
"""


@pytest.fixture(scope="module")
def garage(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("garage"), DOMAIN, PROBLEM)


def test_a_state_is_named_by_its_word_or_the_noun_it_is_made_from():
    assert {"dusty", "dust"} <= state_forms("dusty")
    assert {"stained", "stain"} <= state_forms("stained")
    assert "greasy" in state_forms("greasy")


def test_nouns_of_states_over_clauses_name_each_state(garage):
    found = first_term_literals("Clean the dust and the grease off the bench.", garage)
    assert found == {"~dusty(bench_n_01_1)", "~greasy(bench_n_01_1)"}


def test_adjectives_of_states_name_each_state_for_every_object(garage):
    found = first_term_literals("Clean the dusty and greasy bike and the bench.", garage)
    assert found == {f"~{state}({thing})" for state in ("dusty", "greasy") for thing in ("bike_n_01_1", "bench_n_01_1")}


def test_one_state_named_is_the_only_one_asked(garage):
    assert first_term_literals("Clean the grease off the bike.", garage) == {"~greasy(bike_n_01_1)"}
