"""The problem file of DESIGN §4: reading, validation messages, writing back."""

from __future__ import annotations

import json
import logging

import pytest

from obtea.errors import ProblemFileError
from obtea.logic import And, Atom, Not, Or
from obtea.strips import read_problem, task_to_json, write_problem

VALID = {
    "actions": [
        {"name": "PickUp(Coffee)", "pre": ["RobotNear(Coffee)", "~Holding(Coffee)"],
         "add": ["Holding(Coffee)"], "del": ["HandEmpty"], "cost": 2},
    ],
    "init": ["RobotNear(Coffee)", "HandEmpty"],
    "goal": "Holding(Coffee) | On(Tea,Table1)",
}


def write(tmp_path, data) -> str:
    path = tmp_path / "problem.json"
    path.write_text(json.dumps(data) if not isinstance(data, str) else data)
    return str(path)


def test_reads_actions_init_and_goal(tmp_path) -> None:
    task = read_problem(write(tmp_path, VALID))
    (action,) = task.actions
    assert action.name == "PickUp(Coffee)" and action.cost == 2
    assert sorted(task.atoms.literal_text(lit) for lit in action.pre) == ["RobotNear(Coffee)", "~Holding(Coffee)"]
    assert task.state_text(task.init) == ["HandEmpty", "RobotNear(Coffee)"]
    assert task.goal == Or((Atom("Holding", ("Coffee",)), Atom("On", ("Tea", "Table1"))))


def test_cost_defaults_to_one_and_goal_can_be_given_separately(tmp_path) -> None:
    data = {"actions": [{"name": "a", "add": ["p"]}], "init": []}
    task = read_problem(write(tmp_path, data), goal="p")
    assert task.actions[0].cost == 1 and task.goal == Atom("p")


def test_dataset_style_goal_is_split_by_the_atoms_predicates(tmp_path) -> None:
    task = read_problem(write(tmp_path, VALID), goal="Holding_Coffee & ~RobotNear_Coffee")
    assert task.goal == And((Atom("Holding", ("Coffee",)), Not(Atom("RobotNear", ("Coffee",)))))


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (lambda d: d.update(extra=1), "unknown field 'extra'"),
        (lambda d: d["actions"][0].update(effects=[]), "action 'PickUp(Coffee)': unknown field 'effects'"),
        (lambda d: d["actions"][0].update(cost=-1), "action 'PickUp(Coffee)': field 'cost' is negative"),
        (lambda d: d["actions"][0].update(cost="two"), "field 'cost' must be a number"),
        (lambda d: d["actions"][0].update(add=["~Holding(Coffee)"]), "field 'add': '~Holding(Coffee)' is negated"),
        (lambda d: d["actions"][0].update(pre=["Robot Near"]), "field 'pre': 'Robot Near' is not an atom name"),
        (lambda d: d["actions"].append(dict(d["actions"][0])), "the name is used twice"),
        (lambda d: d.update(init="HandEmpty"), "field 'init' must be a list of strings"),
        (lambda d: d.update(goal="Holding(Coffee) &"), "goal: goal syntax error at column"),
        (lambda d: d.update(actions={}), "'actions' must be a list"),
    ],
)
def test_malformed_problems_name_the_action_and_field(tmp_path, change, message) -> None:
    data = json.loads(json.dumps(VALID))
    change(data)
    with pytest.raises(ProblemFileError, match=message.replace("(", r"\(").replace(")", r"\)")) as caught:
        read_problem(write(tmp_path, data))
    assert "problem.json" in str(caught.value)


def test_invalid_json_reports_line_and_column(tmp_path) -> None:
    with pytest.raises(ProblemFileError, match=r"problem.json:2:\d+: invalid JSON"):
        read_problem(write(tmp_path, '{"actions": [],\n "init": [,]}'))


def test_missing_file_is_a_clear_error(tmp_path) -> None:
    with pytest.raises(ProblemFileError, match="cannot read the problem file"):
        read_problem(tmp_path / "absent.json")


def test_goal_atom_nobody_mentions_is_a_warning_not_an_error(tmp_path, caplog) -> None:
    with caplog.at_level(logging.WARNING):
        task = read_problem(write(tmp_path, VALID))
    assert task.goal is not None
    assert "On(Tea,Table1) is mentioned by no action" in caplog.text


def test_writing_and_reading_back_gives_the_same_task(tmp_path) -> None:
    task = read_problem(write(tmp_path, VALID))
    out = tmp_path / "copy.json"
    write_problem(task, out)
    again = read_problem(out)
    assert task_to_json(again) == task_to_json(task)
    assert [a.name for a in again.actions] == ["PickUp(Coffee)"]
