"""PDDL that obtea does not support is refused by name and line, never read wrongly; the
reader survives generated input (a clean error or a valid domain)."""

from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from obtea.domain import ground
from obtea.domain.pddl import parse_pddl
from obtea.domain.pddl.fd_translator import translator_available
from obtea.errors import ObteaError
from obtea.planning import plan

DOMAIN = """\
(define (domain rooms)
  (:requirements :strips :typing :action-costs)
  (:types room)
  (:predicates (at ?r - room) (link ?a ?b - room) (lit ?r - room))
  (:functions (total-cost) - number)
  (:action walk
    :parameters (?a ?b - room)
    :precondition (and (at ?a) (link ?a ?b))
    :effect (and (at ?b) (not (at ?a)) (increase (total-cost) 2)))
  (:action light
    :parameters (?r - room)
    :precondition (at ?r)
    :effect (lit ?r))
)
"""

PROBLEM = """\
(define (problem two)
  (:domain rooms)
  (:objects hall kitchen - room)
  (:init (at hall) (link hall kitchen) (link kitchen hall))
  (:goal (and (lit kitchen)))
  (:metric minimize (total-cost)))
"""


def refusal(domain: str = DOMAIN, problem: str = PROBLEM) -> str:
    with pytest.raises(ObteaError) as caught:
        parse_pddl(domain, problem, "d.pddl", "p.pddl")
    return str(caught.value)


def line_of(text: str, needle: str) -> int:
    return next(i for i, row in enumerate(text.splitlines(), start=1) if needle in row)


def test_the_example_plans_at_its_ipc_cost():
    domain = parse_pddl(DOMAIN, PROBLEM, "d.pddl", "p.pddl")
    assert plan(ground(domain, grounder="obtea")).cost == 2  # walk 2, light 0 under the metric


def test_a_duplicate_action_is_an_error_at_its_line():
    text = DOMAIN.replace("  (:action light", "  (:action WALK\n    :parameters ()\n    :effect ())\n  (:action light")
    assert refusal(text) == f"d.pddl:{line_of(text, '(:action WALK')}: action WALK is declared twice (first at line 6)"


@pytest.mark.parametrize("old, new, message", [
    (":action-costs)", ":action-costs :durative-actions)", "not supported: requirement :durative-actions"),
    (":action-costs)", ":action-costs :fancy)", "not supported: unknown requirement :fancy"),
    ("(:action light", "(:durative-action light", "not supported: durative actions (:durative-action)"),
    ("(:predicates", "(:predicate", "unknown domain section ':predicate'; did you mean :predicates?"),
    (":precondition (at ?r)", ":precondtion (at ?r)", "unknown keyword :precondtion; did you mean :precondition?"),
])
def test_unsupported_and_misspelled_constructs_are_named_with_their_line(old, new, message):
    text = DOMAIN.replace(old, new)
    error = refusal(text)
    assert message in error and error.startswith(f"d.pddl:{line_of(text, new.split()[0])}:"), error


def test_metric_maximize_is_refused_by_name():
    text = PROBLEM.replace("minimize", "maximize")
    assert refusal(problem=text) == f"p.pddl:{line_of(text, 'maximize')}: not supported: :metric maximize " \
        "(obtea minimises plan cost)"


@pytest.mark.parametrize("old, new, message, needle", [
    ("hall kitchen - room", "hall kitchen - rom", "unknown type 'rom'; did you mean room?", "- rom"),
    ("hall kitchen - room", "hall kitchen - room\n    hall - room", "object hall is already declared at line 3",
     "    hall - room"),
    ("(:goal (and (lit kitchen)))", "(:goal (and\n   (lit kitchen hall)))", "lit takes 1 argument(s) (lit(?r - room)), not 2",
     "(lit kitchen hall)"),
    ("(:goal (and (lit kitchen)))", "(:goal (and\n   (lit attic)))", "unknown object 'attic'", "(lit attic)"),
])
def test_problem_errors_report_the_real_line(old, new, message, needle):
    text = PROBLEM.replace(old, new)
    error = refusal(problem=text)
    assert message in error and error.startswith(f"p.pddl:{line_of(text, needle)}:"), error


DERIVED = DOMAIN.replace("(lit ?r - room))", "(lit ?r - room) (somewhere-lit))").replace(
    "  (:action walk", "  (:derived (somewhere-lit) (exists (?r - room) (lit ?r)))\n  (:action walk")


def test_derived_predicates_are_not_static_and_the_own_grounder_refuses_them_by_name():
    domain = parse_pddl(DERIVED, PROBLEM.replace("(and (lit kitchen))", "(somewhere-lit)"), "d.pddl", "p.pddl")
    assert "somewhere-lit" in domain.fluent_predicates()
    with pytest.raises(ObteaError, match=r"not supported by obtea's own grounder: the derived predicate "
                                         r"somewhere-lit \(:derived, line 6\)"):
        ground(domain, grounder="obtea")


@pytest.mark.skipif(not translator_available(), reason="needs up-fast-downward")
def test_a_derived_goal_is_planned_through_its_rules():
    problem = PROBLEM.replace("(and (lit kitchen))", "(somewhere-lit)")
    domain = parse_pddl(DERIVED, problem, "d.pddl", "p.pddl")
    assert plan(ground(domain)).cost == 0  # light the hall, where the robot is
    lit = parse_pddl(DERIVED, problem.replace("(at hall)", "(at hall) (lit kitchen)"), "d.pddl", "p.pddl")
    assert plan(ground(lit)).cost == 0 and ground(lit).goal is not None  # true initially, not unreachable


# -- generated input -------------------------------------------------------------------------
WORDS = ["(", ")", "(", ")", "define", "domain", "problem", ":requirements", ":strips", ":typing",
         ":types", ":constants", ":predicates", ":functions", ":action", ":parameters", ":precondition",
         ":effect", ":derived", ":objects", ":init", ":goal", ":metric", "minimize", "and", "or", "not",
         "imply", "exists", "forall", "when", "increase", "total-cost", "=", "-", "either", "object", "room",
         "?a", "?b", "at", "link", "hall", "kitchen", "1", "-3", "2.5", "1e999", ";", "\n", "é", "\x00"]


@pytest.mark.slow
@settings(max_examples=1500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.sampled_from(WORDS), max_size=80), st.booleans())
def test_token_soup_gives_a_clean_error_or_a_domain(tokens, as_problem):
    text = " ".join(tokens)
    check(DOMAIN if as_problem else text, text if as_problem else None)


@pytest.mark.slow
@settings(max_examples=1500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.data())
def test_edited_files_give_a_clean_error_or_a_valid_task(data):
    domain, problem = DOMAIN, PROBLEM
    for _ in range(data.draw(st.integers(1, 4))):
        target = data.draw(st.sampled_from(["domain", "problem"]))
        text = domain if target == "domain" else problem
        start = data.draw(st.integers(0, len(text)))
        end = data.draw(st.integers(start, min(len(text), start + 12)))
        text = text[:start] + data.draw(st.sampled_from(WORDS + ["", " ", "x"])) + text[end:]
        domain, problem = (text, problem) if target == "domain" else (domain, text)
    check(domain, problem, ground_it=True)


def check(domain_text: str, problem_text: str | None, ground_it: bool = False) -> None:
    try:
        domain = parse_pddl(domain_text, problem_text, "d.pddl", "p.pddl")
        if ground_it and domain.goal is not None:
            ground(domain, grounder="obtea", mutexes=False)
    except ObteaError as err:
        message = str(err)
        assert "\n" not in message and len(message) < 600, message
        assert message.startswith(("d.pddl", "p.pddl")), message


# -- the command line ------------------------------------------------------------------------
def test_cli_goals_in_pddl_syntax_and_any_case(capsys, tmp_path):
    import json

    from obtea.cli.main import main

    (tmp_path / "d.pddl").write_text(DOMAIN)
    (tmp_path / "p.pddl").write_text(PROBLEM)
    files = ["--domain", str(tmp_path / "d.pddl"), "--problem", str(tmp_path / "p.pddl")]
    answers = {}
    for goal in ["(and (lit kitchen))", "Lit(Kitchen)", "(exists (?r - ROOM) (and (lit ?r) (not (= ?r hall))))"]:
        assert main(["plan", *files, "--goal", goal, "--json"]) == 0
        answers[goal] = json.loads(capsys.readouterr().out)
    assert {a["cost"] for a in answers.values()} == {2}
    assert {tuple(map(tuple, a["goal_dnf"])) for a in answers.values()} == {(("lit(kitchen)",),)}
    assert main(["plan", *files, "--goal", "(and (lit cellar))"]) != 0
    error = capsys.readouterr().err
    assert error.startswith("error: ") and "unknown object 'cellar'" in error and len(error.splitlines()) == 1


SWITCHES = """\
(define (domain switches)
  (:requirements :strips :typing :conditional-effects)
  (:types switch)
  (:predicates (on ?s - switch) (linked ?s - switch) (pressed))
  (:action press
    :parameters ()
    :effect (and (pressed) (forall (?s - switch) (when (linked ?s) (not (on ?s))))))
  (:action link
    :parameters (?s - switch)
    :effect (linked ?s))
  (:action turn-on
    :parameters (?s - switch)
    :effect (on ?s)))
"""


def switches_problem(count: int, goal: str) -> str:
    names = " ".join(f"s{i}" for i in range(count))
    return f"(define (problem p) (:domain switches) (:objects {names} - switch) (:init) (:goal {goal}))"


@pytest.mark.skipif(not translator_available(), reason="needs up-fast-downward")
def test_conditional_effects_on_fluents_compile_into_one_action_per_case():
    domain = parse_pddl(SWITCHES, switches_problem(2, "(and (pressed) (on s0))"), "d.pddl", "p.pddl")
    task = ground(domain, mutexes=False)
    presses = sorted(task.condition_text(a.pre) for a in task.actions if a.name == "press")
    assert presses == [["linked(s0)", "linked(s1)"], ["linked(s0)", "~linked(s1)"], ["~linked(s0)", "linked(s1)"],
                       ["~linked(s0)", "~linked(s1)"]]
    linked_both = next(a for a in task.actions if a.name == "press" and task.condition_text(a.pre) == presses[0])
    assert sorted(task.atoms.name(d) for d in linked_both.delete) == ["on(s0)", "on(s1)"]
    assert plan(task).cost == 2  # press, then turn s0 on (pressing after would turn it off only if linked)


@pytest.mark.skipif(not translator_available(), reason="needs up-fast-downward")
def test_the_size_guard_refuses_by_action_and_count():
    domain = parse_pddl(SWITCHES, switches_problem(13, "(pressed)"), "d.pddl", "p.pddl")
    with pytest.raises(ObteaError, match=r"not supported: action press compiles into 8192 or more STRIPS actions "
                                         r"\(derived predicates or conditional effects; the limit is 4096\)"):
        ground(domain)
