"""Reading PDDL: what is supported, and errors that name the file, the line and the construct."""

from __future__ import annotations

import sys

import pytest

from obtea.domain.pddl import parse_pddl, read_pddl
from obtea.errors import DomainError
from obtea.logic import parse_goal

DOMAIN = """\
(define (domain lights)
  (:requirements :strips :typing :negative-preconditions :equality :conditional-effects :action-costs)
  (:types lamp room - object kitchen - room)
  (:constants Main - lamp)
  (:predicates (on ?l - lamp) (in ?l - lamp ?r - (either room kitchen)) (powered ?r - room))
  (:functions (total-cost) - number)
  (:action switch-on
    :parameters (?l - lamp ?r - room)
    :precondition (and (in ?l ?r) (powered ?r) (not (on ?l)))
    :effect (and (on ?l) (increase (total-cost) 4)))
  (:action only
    :parameters (?l - lamp)
    :precondition (and (on Main) (not (= ?l Main)))
    :effect (and (forall (?x - lamp) (when (not (= ?x ?l)) (not (on ?x)))) (on ?l)))
)
"""

PROBLEM = """\
(define (problem p)
  (:domain lights)
  (:requirements :disjunctive-preconditions)
  (:objects Desk - lamp Hall - room Cook - kitchen)
  (:init (in Main Hall) (in Desk Cook) (powered Hall) (powered Cook) (= (total-cost) 0))
  (:goal (or (and (on Desk) (not (on Main))) (on Main)))
  (:metric minimize (total-cost)))
"""


def test_a_typed_domain_with_constants_conditional_effects_and_costs():
    domain = parse_pddl(DOMAIN, PROBLEM, "lights.pddl", "p.pddl")
    assert domain.objects == {"Main": "lamp", "Desk": "lamp", "Hall": "room", "Cook": "kitchen"}
    assert domain.types["kitchen"] == "room"
    assert domain.predicates["in"].parameters[1].type == "kitchen|room"
    assert domain.static_predicates() == ["in", "powered"]
    assert domain.init == ["in(Desk,Cook)", "in(Main,Hall)", "powered(Cook)", "powered(Hall)"]
    assert domain.goal == parse_goal("(on(Desk) & ~on(Main)) | on(Main)")
    switch, only = domain.actions
    assert switch.cost == 4 and only.cost == 0  # IPC: no increase under a total-cost metric costs 0
    assert only.distinct == (("?l", "Main"),)
    (forall,) = only.foralls
    assert forall.distinct == (("?x", "?l"),) and [str(a) for a in forall.delete] == ["on(?x)"]


def test_the_spelling_of_the_declarations_is_kept():
    domain = parse_pddl(DOMAIN.replace("(on Main)", "(ON main)"), PROBLEM, "lights.pddl", "p.pddl")
    assert [str(lit) for lit in domain.actions[1].pre] == ["on(Main)"]


def test_read_pddl_reads_files(tmp_path):
    (tmp_path / "d.pddl").write_text(DOMAIN)
    (tmp_path / "p.pddl").write_text(PROBLEM)
    assert read_pddl(tmp_path / "d.pddl", tmp_path / "p.pddl").name == "lights"
    with pytest.raises(DomainError, match="cannot read the PDDL file"):
        read_pddl(tmp_path / "nope.pddl")


def line(text: str, needle: str) -> int:
    return next(i for i, row in enumerate(text.splitlines(), start=1) if needle in row)


@pytest.mark.parametrize(
    "old, new, message, needle",
    [
        ("(not (on ?l)))\n", "(not (on ?l))\n", "a ')' is missing before this line", "(:action only"),
        ("(powered ?r - room))", "(powered ?r - rom))", "rom", "(powered ?r - rom))"),
        ("(in ?l ?r) (powered ?r)", "(in ?l ?r) (poweredd ?r)", "unknown predicate 'poweredd'", "poweredd"),
        ("(and (on ?l) (increase", "(and (on ?l ?r) (increase", "on takes 1 argument", "(on ?l ?r)"),
        ("(in ?l ?r) (powered ?r)", "(in ?l ?r) (powered ?l)", "is of type lamp but powered expects type room",
         "(powered ?l)"),
        ("(increase (total-cost) 4)", "(increase (total-cost) (cost ?l))", "unknown function 'cost'",
         "(cost ?l)"),
        ("(increase (total-cost) 4)", "(increase (fuel) 4)", "not supported: action switch-on: effect: numeric "
         "effect (increase (fuel) 4)", "(fuel)"),
        ("(in ?l ?r) (powered ?r)", "(in ?l ?r) (> (total-cost) 3)", "not supported: action switch-on: "
         "precondition: numeric condition", "(> (total-cost"),
    ],
)
def test_domain_errors_name_file_line_and_construct(old, new, message, needle):
    text = DOMAIN.replace(old, new)
    assert text != DOMAIN
    with pytest.raises(DomainError) as caught:
        parse_pddl(text, PROBLEM, "lights.pddl", "p.pddl")
    error = str(caught.value)
    assert message in error
    expected_line = line(text, needle)
    assert error.startswith(f"lights.pddl:{expected_line}"), error


def test_adl_conditions_are_read_and_marked_for_the_translator():
    text = DOMAIN.replace("(not (on ?l)))", "(or (on ?l) (powered ?r)))")
    text = text.replace("(when (not (= ?x ?l))", "(when (on ?l)")
    switch, only = parse_pddl(text, PROBLEM, "lights.pddl", "p.pddl").actions
    assert switch.needs_translator == "(or (on ?l) (powered ?r)) (line 9)"
    assert only.needs_translator == "a conditional effect on the fluent on(?l)"


def test_problem_errors_name_the_problem_file():
    with pytest.raises(DomainError, match=r"p.pddl:5: .*unknown object 'Attic'"):
        parse_pddl(DOMAIN, PROBLEM.replace("(powered Cook)", "(powered Attic)"), "lights.pddl", "p.pddl")
    with pytest.raises(DomainError, match=r"p.pddl:6: goal: unknown predicate 'of'"):
        parse_pddl(DOMAIN, PROBLEM.replace("(on Main)))", "(of Main)))"), "lights.pddl", "p.pddl")
    with pytest.raises(DomainError, match="the problem is for domain other, not lights"):
        parse_pddl(DOMAIN, PROBLEM.replace("(:domain lights)", "(:domain other)"), "lights.pddl", "p.pddl")
    # requirements are not enforced (as Fast Downward does): a missing one is no error
    parse_pddl(DOMAIN.replace(":equality ", ""), PROBLEM.replace("(:requirements :disjunctive-preconditions)", ""),
               "d.pddl", "p.pddl")


def test_errors_leave_the_traceback_limit_alone():
    before = getattr(sys, "tracebacklimit", None)
    with pytest.raises(DomainError):
        parse_pddl("(define (domain", None, "bad.pddl")
    assert getattr(sys, "tracebacklimit", None) == before


def test_a_problem_given_as_the_domain_is_named_as_such():
    with pytest.raises(DomainError, match="p.pddl: this is a PDDL problem file, where a domain file was expected"):
        parse_pddl(PROBLEM, None, "p.pddl")
    with pytest.raises(DomainError, match="d.pddl: this is a PDDL domain file, where a problem file was expected"):
        parse_pddl(DOMAIN, DOMAIN, "lights.pddl", "d.pddl")
