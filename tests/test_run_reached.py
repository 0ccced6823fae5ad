"""``obtea run``: "reached" means the goal holds where the run ends (not only that the root
said SUCCESS), and ``--from-state`` is held to the task's invariants like ``--init``."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from obtea.cli.main import main
from obtea.strips import read_problem

ROOT = Path(__file__).resolve().parent.parent
COFFEE = str(ROOT / "examples" / "coffee.json")


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


@pytest.mark.parametrize("tree", [
    {"type": "condition", "literals": ["HandEmpty"]},  # true at the start, the goal is not
    {"type": "sequence", "children": []},  # an empty sequence succeeds at once
])
def test_a_tree_that_succeeds_without_the_goal_has_not_reached_it(capsys, caplog, tmp_path, tree) -> None:
    path = tmp_path / "tree.json"
    path.write_text(json.dumps(tree))
    code, out, _ = run(capsys, "run", "--problem", COFFEE, "--tree", str(path), "--json")
    report = json.loads(out)
    assert code == 3 and report["status"] == "success" and report["reached"] is False
    assert "the goal does not hold" in caplog.text


def test_the_planned_tree_still_reaches_the_goal(capsys) -> None:
    code, out, _ = run(capsys, "run", "--problem", COFFEE, "--json")
    assert code == 0 and json.loads(out)["reached"] is True


def test_robustness_runs_count_a_success_without_the_goal_as_a_failure(capsys, tmp_path) -> None:
    path = tmp_path / "tree.json"
    path.write_text(json.dumps({"type": "condition", "literals": ["HandEmpty"]}))
    code, out, _ = run(capsys, "run", "--problem", COFFEE, "--tree", str(path), "--runs", "3", "--json")
    assert code == 3 and json.loads(out)["reached"] == 0


@pytest.mark.parametrize("state", ["RobotNear(Bar) RobotNear(Table1) HandEmpty", "HandEmpty Holding(Coffee)"])
def test_from_state_refuses_a_state_that_breaks_an_invariant(capsys, state) -> None:
    code, _, err = run(capsys, "run", "--problem", COFFEE, "--from-state", state)
    assert code == 1 and "breaks an invariant of the task" in err and len(err.splitlines()) == 1
    code_init, _, err_init = run(capsys, "run", "--problem", COFFEE, "--init", state)
    assert code_init == 1 and "breaks an invariant" in err_init  # the same verdict as --init


def test_from_state_takes_a_state_of_the_world(capsys) -> None:
    code, out, _ = run(capsys, "run", "--problem", COFFEE, "--from-state", "RobotNear(Bar) HandEmpty", "--json")
    assert code == 0 and json.loads(out)["reached"] is True


def test_a_task_from_another_state_keeps_no_derived_data_of_the_original() -> None:
    task = read_problem(COFFEE)
    task.derived["probe"] = "computed for the original initial state"
    moved = task.with_init(frozenset())
    assert moved.init == frozenset() and moved.derived == {} and "probe" in task.derived
    moved.derived["other"] = 1
    assert "other" not in task.derived
    assert moved.actions is task.actions and moved.atoms is task.atoms
