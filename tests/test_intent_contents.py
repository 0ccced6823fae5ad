""""Everything in the box" names what the initial state puts in (or on) the box; "take X from
Y" asks for X no longer in Y.

The domain (a porch with WordNet-style object names) and the sentences are written for these
tests; none comes from a benchmark.
"""

from __future__ import annotations

import pytest

from intent_support import first_term_literals, pddl_domain, placing_actions

DOMAIN = """
(define (domain porch)
  (:requirements :strips :typing :negative-preconditions)
  (:types crate_n_01 boot_n_01 glove_n_01 bench_n_01 - object)
  (:predicates (inside ?a - object ?b - object) (ontop ?a - object ?b - object) (holding ?o - object))
""" + placing_actions("ontop") + ")\n"

PROBLEM = """
(define (problem porch-1) (:domain porch)
  (:objects crate_n_01_1 - crate_n_01 boot_n_01_1 boot_n_01_2 - boot_n_01 glove_n_01_1 - glove_n_01
            bench_n_01_1 - bench_n_01)
  (:init (inside boot_n_01_1 crate_n_01_1) (inside glove_n_01_1 crate_n_01_1) (ontop boot_n_01_2 bench_n_01_1))
  (:goal (and (ontop glove_n_01_1 bench_n_01_1))))
"""


@pytest.fixture(scope="module")
def porch(tmp_path_factory):
    return pddl_domain(tmp_path_factory.mktemp("porch"), DOMAIN, PROBLEM)


def test_everything_from_a_box_is_what_the_initial_state_puts_in_it(porch):
    found = first_term_literals("Lift everything out of the crate and set it all on the bench.", porch)
    assert {"ontop(boot_n_01_1,bench_n_01_1)", "ontop(glove_n_01_1,bench_n_01_1)"} <= found
    assert "ontop(boot_n_01_2,bench_n_01_1)" not in found and "ontop(crate_n_01_1,bench_n_01_1)" not in found


def test_take_from_asks_for_the_thing_away_from_it(porch):
    (found,) = first_term_literals("Take the glove from the crate.", porch)
    assert found.startswith("~") and found.endswith("(glove_n_01_1,crate_n_01_1)")
