"""Goal validation against a domain: every problem, with its kind and suggestions."""

from __future__ import annotations

import pytest

from conftest import cafe_goal_texts
from obtea.domain import check_goal, validate_goal
from obtea.domain.cafe import load_cafe_domain
from obtea.errors import DomainError, UnknownNameError
from obtea.logic import parse_goal


@pytest.fixture(scope="module")
def cafe():
    return load_cafe_domain()


def goal(domain, text):
    return parse_goal(text, domain.predicate_names())


def test_the_100_dataset_goals_are_valid(cafe):
    goals = cafe_goal_texts()
    assert len(goals) == 100
    for text in goals:
        assert validate_goal(cafe, goal(cafe, text)) == [], text


def test_all_problems_are_returned_with_kind_name_and_suggestions(cafe):
    problems = validate_goal(cafe, goal(cafe, "On_Cofee_Tabel1 | Activ_AC & On(Bar,Coffee) & Closed(Curtain,AC)"))
    assert [(p.kind, p.name) for p in problems] == [
        ("object", "Cofee"), ("object", "Tabel1"), ("predicate", "Activ"),
        ("type", "Bar"), ("type", "Coffee"), ("arity", "Closed"),
    ]
    assert problems[0].suggestions[0] == "Coffee" and problems[0].position == 1
    assert problems[1].suggestions[0] == "Table1"
    assert problems[2].suggestions == ("Active",)
    assert "must be of type item; Bar is of type place" in problems[3].message
    assert problems[5].message.startswith("Closed takes 1 argument(s)")


def test_synonyms_come_first_among_suggestions(cafe):
    (problem,) = validate_goal(cafe, goal(cafe, "On(Crisps,Table1)"))
    assert problem.kind == "object" and problem.suggestions[0] == "Chips"
    (problem,) = validate_goal(cafe, goal(cafe, "Active(AirConditioner)"))
    assert problem.suggestions[0] == "AC"


def test_check_goal_raises_the_first_problem(cafe):
    with pytest.raises(UnknownNameError) as caught:
        check_goal(cafe, goal(cafe, "On_Cofee_Table1"))
    assert caught.value.kind == "object" and caught.value.name == "Cofee"
    assert "did you mean Coffee" in str(caught.value) and "On(Cofee,Table1)" in str(caught.value)
    with pytest.raises(UnknownNameError, match="unknown predicate 'Onn'; did you mean On"):
        check_goal(cafe, goal(cafe, "Onn_Coffee_Table1"))
    with pytest.raises(DomainError, match="argument 2 of On must be of type place"):
        check_goal(cafe, goal(cafe, "On(Coffee,Coffee)"))
