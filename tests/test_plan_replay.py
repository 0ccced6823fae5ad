"""IPC plan files (``plan --plan-out``) and the VAL-style replay that checks them on PDDL files."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from obtea.cli.main import main
from obtea.domain.pddl import format_ipc_plan, ipc_step, parse_ipc_plan, replay_files
from obtea.domain.pddl.fast_downward import fast_downward_available, solve_pddl_files
from obtea.errors import ObteaError
from obtea.strips import read_problem

ROOT = Path(__file__).parent.parent
TRAVEL = Path(__file__).parent / "data" / "pddl" / "travel"
GRIPPER = ROOT / "examples" / "pddl" / "gripper"
IPC_GRIPPER = Path(__file__).parent / "data" / "pddl" / "ipc" / "gripper"


def replay(text: str, problem: str = "p01.pddl"):
    return replay_files(TRAVEL / "domain.pddl", TRAVEL / problem, parse_ipc_plan(text))


def test_ipc_steps_and_cost_line() -> None:
    assert ipc_step("pick(ball1,rooma,left)") == "(pick ball1 rooma left)"
    assert ipc_step("HandEmpty") == "(HandEmpty)"
    task = read_problem(ROOT / "examples" / "coffee.json")
    text = format_ipc_plan(task, ["MoveTo(Table1)", "PutDown(Coffee,Table1)"], 110)
    assert text == "(MoveTo Table1)\n(PutDown Coffee Table1)\n; cost = 110 (general cost)\n"


def test_plan_file_syntax_errors_name_the_line() -> None:
    with pytest.raises(ObteaError, match=r"^plan.txt:2: not a plan step"):
        parse_ipc_plan("(walk w x)\nwalk x y\n", "plan.txt")


def test_actions_without_an_increase_are_free_under_a_total_cost_metric() -> None:
    result = replay("(walk w x)\n(walk x y)\n(walk y z)\n")
    assert result.valid and result.cost == 0 and result.steps == 3
    assert replay("(fly w z)").cost == 2


def test_function_costs_and_unit_costs_without_a_metric() -> None:
    assert replay("(drive w x)\n(drive x y)\n(walk y z)").cost == 9
    assert replay("(drive w x)\n(drive x y)\n(walk y z)", "p02.pddl").cost == 3  # no metric: 1 each


def test_conditional_effects_and_quantified_preconditions() -> None:
    assert not replay("(report)").valid  # x and y are not visited
    result = replay("(walk w x)\n(tour x)\n(report)\n(fly w z)")
    assert result.valid is False and "precondition (at w) is false" in result.error
    result = replay("(walk w x)\n(tour x)\n(report)\n(walk x y)\n(walk y z)")
    assert result.valid and result.cost == 1


@pytest.mark.parametrize("plan, message", [
    ("(walk w y)", "step 1 (walk w y): precondition (road w y) is false"),
    ("(swim w x)", "step 1 (swim w x): the domain has no action swim"),
    ("(walk w)", "step 1 (walk w): walk takes 2 argument(s)"),
    ("(walk w q)", "step 1 (walk w q): q is not an object of type city"),
    ("(walk w x)", "after the plan the goal (at z) is false"),
])
def test_invalid_plans_are_rejected_with_the_reason(plan: str, message: str) -> None:
    result = replay(plan)
    assert not result.valid and result.error == message


def test_plan_out_writes_a_plan_the_replay_accepts(capsys, tmp_path) -> None:
    plan_file = tmp_path / "gripper.plan"
    code = main(["plan", "--domain", str(GRIPPER / "domain.pddl"), "--problem", str(GRIPPER / "p01.pddl"),
                 "--plan-out", str(plan_file), "--json"])
    assert code == 0
    data = json.loads(capsys.readouterr().out)
    text = plan_file.read_text()
    assert text.splitlines()[-1] == f"; cost = {data['cost']} (general cost)"
    assert text.splitlines()[0] == ipc_step(data["plan"][0]) and text.count("\n") == len(data["plan"]) + 1
    result = replay_files(GRIPPER / "domain.pddl", GRIPPER / "p01.pddl", parse_ipc_plan(text))
    assert result.valid and result.cost == data["cost"]


def test_plan_out_says_unit_cost_when_every_action_costs_one(capsys, tmp_path) -> None:
    plan_file = tmp_path / "gripper.plan"
    assert main(["plan", "--domain", str(IPC_GRIPPER / "domain.pddl"), "--problem", str(IPC_GRIPPER / "prob01.pddl"),
                 "--plan-out", str(plan_file)]) == 0
    capsys.readouterr()
    text = plan_file.read_text()
    assert text.endswith("; cost = 11 (unit cost)\n")
    result = replay_files(IPC_GRIPPER / "domain.pddl", IPC_GRIPPER / "prob01.pddl", parse_ipc_plan(text))
    assert result.valid and result.cost == 11


@pytest.mark.skipif(not fast_downward_available(), reason="up-fast-downward is not installed")
def test_replayed_cost_of_fast_downwards_plan_is_its_cost() -> None:
    found = solve_pddl_files(TRAVEL / "domain.pddl", TRAVEL / "p01.pddl", time_limit=60)
    assert found.status == "SOLVED_OPTIMALLY" and found.cost == 0
    result = replay("\n".join(found.plan))
    assert result.valid and result.cost == found.cost
