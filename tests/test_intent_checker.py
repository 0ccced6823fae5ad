"""The syntax and semantic checkers on bad goals: every error kind, with suggestions."""

from __future__ import annotations

import pytest

from obtea.domain.cafe import load_cafe_domain
from obtea.domain.model import Domain, Parameter, Predicate
from obtea.intent.checker import check_goal, extract_formula
from obtea.intent.dataset import cafe_instructions
from obtea.logic import Atom, parse_goal

CAFE = load_cafe_domain()


def problems(answer: str, domain: Domain = CAFE) -> list[tuple[str, str, tuple[str, ...]]]:
    return [(p.kind, p.name, p.suggestions) for p in check_goal(answer, domain).problems]


def test_every_ground_truth_goal_is_valid():
    for item in cafe_instructions():
        result = check_goal(item.goal, CAFE)
        assert result.valid, (item.id, result.problems)


def test_valid_goals_in_both_syntaxes_parse_to_the_same_formula():
    dataset = check_goal("On_Coffee_Table1 & ~Active_AC", CAFE)
    paper = check_goal("On(Coffee,Table1) & ~Active(AC)", CAFE)
    assert dataset.valid and paper.valid and dataset.goal == paper.goal


def test_syntax_error_reports_the_column():
    result = check_goal("On_Coffee_Table1 & & Active_AC", CAFE)
    assert result.goal is None and not result.valid
    (problem,) = result.problems
    assert problem.kind == "syntax" and problem.column == 20 and problem.name == "&"
    assert "column 20" in problem.message


def test_syntax_error_at_the_end():
    (problem,) = check_goal("(On_Coffee_Table1 | Active_AC", CAFE).problems
    assert problem.kind == "syntax" and problem.column == 30 and "')'" in problem.message


def test_empty_answer_is_a_syntax_error():
    (problem,) = check_goal("", CAFE).problems
    assert problem.kind == "syntax" and "empty" in problem.message


def test_unknown_object_suggests_the_closest_names():
    assert problems("On_Cofee_Table1") == [("object", "Cofee", ("Coffee", "CoffeeMachine", "PackagedCoffee"))]
    (kind, name, suggestions), = problems("On_Coffee_Tabel1")
    assert (kind, name) == ("object", "Tabel1") and suggestions[0] == "Table1"


def test_unknown_predicate_in_dataset_spelling_is_its_first_part():
    found = problems("Near_Bar")
    assert found == [("predicate", "Near", ("RobotNear",))]


def test_unknown_predicate_also_reports_its_unknown_objects():
    found = problems("Near_Cofee_Bar")
    assert found[0][:2] == ("predicate", "Near")
    assert found[1][:2] == ("object", "Cofee") and found[1][2][0] == "Coffee"


def test_object_of_the_wrong_type_offers_valid_objects():
    ((kind, name, suggestions),) = problems("Active_Table1")
    assert (kind, name) == ("type", "Active_Table1")
    assert suggestions == ("AC", "TubeLight", "HallLight")
    message = check_goal("Active_Table1", CAFE).problems[0].message
    assert "appliance" in message and "Table1" in message


def test_wrong_arity_shows_how_the_predicate_is_written():
    assert problems("On_Coffee") == [("arity", "On_Coffee", ("On_<item>_<place>",))]
    assert problems("Active_AC_TubeLight") == [("arity", "Active_AC_TubeLight", ("Active_<appliance>",))]


def test_a_bare_object_is_not_a_condition():
    ((kind, name, suggestions),) = problems("Coffee")
    assert (kind, name) == ("literal", "Coffee") and "On" in suggestions
    assert "RobotNear_Coffee" in check_goal("Coffee", CAFE).problems[0].message


def test_a_goal_that_can_never_hold():
    result = check_goal("Exists_Coffee & ~Exists_Coffee", CAFE)
    assert [p.kind for p in result.problems] == ["unsatisfiable"]
    assert not result.valid


def test_all_problems_of_an_answer_are_reported_at_once():
    kinds = [kind for kind, _, _ in problems("On_Cofee_Table1 & Near_Bar & Active_Floor")]
    assert kinds == ["object", "predicate", "type"]


def test_case_matters():
    kinds = [kind for kind, _, _ in problems("on_coffee_table1")]
    assert kinds == ["predicate", "object", "object"]


@pytest.mark.parametrize("raw", [
    "On_Coffee_Table1", "  On_Coffee_Table1  ", "Goal: On_Coffee_Table1", "`On_Coffee_Table1`",
    "```\nOn_Coffee_Table1\n```", "On_Coffee_Table1\nThis means the coffee is on table 1.",
])
def test_the_formula_is_read_out_of_the_usual_wrappings(raw):
    assert extract_formula(raw) == "On_Coffee_Table1"
    assert check_goal(raw, CAFE).valid


def test_split_object_names_are_joined_back():
    domain = Domain(
        "kitchen",
        types={"object": None, "item": "object", "place": "object"},
        objects={"paper_cup": "item", "cup": "item", "table_1": "place"},
        predicates={"On": Predicate("On", (Parameter("?o", "item"), Parameter("?p", "place")))},
    )
    result = check_goal("On_paper_cup_table_1", domain)
    assert result.valid and result.goal == Atom("On", ("paper_cup", "table_1"))
    assert parse_goal("On_paper_cup_table_1", ["On"]) == Atom("On", ("paper", "cup", "table", "1"))
    assert [p.kind for p in check_goal("On_paper_plate_table_1", domain).problems] == ["arity"]
