"""Two verbs joined by "and" over the objects named after the second: both states are asked.

The domain (a kitchen counter with WordNet-style object names) and the sentences are written
for these tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import first_term_literals, pddl_domain

DOMAIN = """
(define (domain counter)
  (:requirements :strips :typing :negative-preconditions)
  (:types pear_n_01 knife_n_01 - object)
  (:predicates (sliced ?o - object) (cooked ?o - object) (holding ?o - object))
  (:action grasp :parameters (?o - object) :precondition (not (holding ?o)) :effect (holding ?o))
  (:action slice :parameters (?o - object ?k - knife_n_01) :precondition (holding ?k) :effect (sliced ?o))
  (:action cook :parameters (?o - object) :precondition (not (cooked ?o)) :effect (cooked ?o)))
"""

PROBLEM = """
(define (problem counter-1) (:domain counter)
  (:objects pear_n_01_1 pear_n_01_2 - pear_n_01 knife_n_01_1 - knife_n_01)
  (:init)
  (:goal (and (sliced pear_n_01_1))))
"""

PEARS = ("pear_n_01_1", "pear_n_01_2")


@pytest.fixture(scope="module")
def counter(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("counter"), DOMAIN, PROBLEM)


def test_a_lone_verb_takes_the_things_of_the_request_after_it(counter):
    found = first_term_literals("Please slice and cook both pears.", counter)
    assert found == {f"{state}({pear})" for state in ("sliced", "cooked") for pear in PEARS}


def test_a_verb_with_its_own_object_keeps_it(counter):
    found = first_term_literals("Slice the first pear and cook the second pear.", counter)
    assert found == {"sliced(pear_n_01_1)", "cooked(pear_n_01_2)"}
