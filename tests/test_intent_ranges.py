"""Ranges of instance numbers: "cups 2 through 4" names cups 2, 3 and 4.

The domain and the sentences are written for these tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import first_term_literals, pddl_domain

DOMAIN = """
(define (domain cupboard)
  (:requirements :strips :typing)
  (:types cup_n_01 tray_n_01 - object)
  (:predicates (ontop ?a - object ?b - object) (holding ?o - object))
  (:action grasp :parameters (?o - object) :precondition (holding ?o) :effect (holding ?o))
  (:action place_ontop :parameters (?o - object ?s - object)
     :precondition (holding ?o) :effect (and (ontop ?o ?s) (not (holding ?o)))))
"""

PROBLEM = """
(define (problem cupboard-1) (:domain cupboard)
  (:objects cup_n_01_1 cup_n_01_2 cup_n_01_3 cup_n_01_4 cup_n_01_5 - cup_n_01 tray_n_01_1 - tray_n_01)
  (:init)
  (:goal (and (ontop cup_n_01_1 tray_n_01_1))))
"""


@pytest.fixture(scope="module")
def cupboard(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("cupboard"), DOMAIN, PROBLEM)


def test_a_range_of_numbers_names_every_instance_in_it(cupboard):
    assert first_term_literals("Stand cups 2 through 4 on the tray.", cupboard) == {
        f"ontop(cup_n_01_{n},tray_n_01_1)" for n in (2, 3, 4)}


def test_a_range_past_the_instances_there_are_names_only_the_first(cupboard):
    assert first_term_literals("Stand cups 4 thru 9 on the tray.", cupboard) == {"ontop(cup_n_01_4,tray_n_01_1)"}
