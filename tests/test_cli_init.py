"""``--init STATE`` on plan, run, export and solve; ``obtea --version``."""

from __future__ import annotations

import io
import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from obtea import __version__
from obtea.cli.main import main
from obtea.domain.state import parse_state
from obtea.errors import StateError

ROOT = Path(__file__).parent.parent
EXAMPLE = str(ROOT / "examples" / "coffee.json")
GRIPPER = ROOT / "examples" / "pddl" / "gripper"
TRANSCRIPT = str(Path(__file__).parent / "data" / "intent" / "embedded-coffee.jsonl")


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_version(capsys) -> None:
    with pytest.raises(SystemExit) as exit_info:
        main(["--version"])
    assert exit_info.value.code == 0
    assert capsys.readouterr().out == f"obtea {__version__}\n"


def test_python_dash_m_runs_the_command() -> None:
    result = subprocess.run([sys.executable, "-m", "obtea", "--version"],
                            capture_output=True, text=True, timeout=60)
    assert result.returncode == 0
    assert result.stdout == f"obtea {__version__}\n"


def test_state_text_forms() -> None:
    atoms = parse_state("RobotNear(Bar) Holding(Nothing),On(Coffee, Table1)\n(at ball1 rooma) HandEmpty ; note")
    assert [a.text for a in atoms] == ["RobotNear(Bar)", "Holding(Nothing)", "On(Coffee,Table1)",
                                       "at(ball1,rooma)", "HandEmpty"]
    assert atoms[0].where == "--init:1" and atoms[3].where == "--init:2"


@pytest.mark.parametrize("text, message", [
    ("~Holding(Coffee)", "leave an atom out to make it false"),
    ("On(Coffee,Table1", "unclosed '('"),
    ("On(Coffee) )", "unmatched ')'"),
])
def test_state_syntax_errors(text: str, message: str) -> None:
    with pytest.raises(StateError, match=re.escape(message)):
        parse_state(text)


def test_plan_from_a_given_state_of_a_problem_file(capsys) -> None:
    code, out, _ = run(capsys, "plan", "--problem", EXAMPLE, "--init", "RobotNear(Table1) Holding(Coffee)", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["plan"] == ["PutDown(Coffee,Table1)"] and data["cost"] < 29


def test_state_is_closed_world(capsys) -> None:
    # the coffee is already on the table when the state says so; nothing else holds
    code, out, _ = run(capsys, "plan", "--problem", EXAMPLE, "--init", "On(Coffee,Table1)", "--json")
    assert code == 0 and json.loads(out)["plan"] == []
    # the robot holds nothing and is nowhere: moving first is needed
    code, out, _ = run(capsys, "plan", "--problem", EXAMPLE, "--init", "HandEmpty", "--json")
    assert code == 0 and json.loads(out)["plan"][0].startswith("MoveTo(")


def test_unknown_atom_is_a_one_line_error_with_suggestions(capsys) -> None:
    code, out, err = run(capsys, "plan", "--problem", EXAMPLE, "--init", "RobotNear(Tabel1)")
    assert code == 1 and out == ""
    assert err.startswith("error: --init: unknown atom 'RobotNear(Tabel1)'; did you mean RobotNear(Table1)")
    assert err.count("\n") == 1


def test_broken_mutex_invariant_is_an_error(capsys) -> None:
    code, _, err = run(capsys, "plan", "--problem", EXAMPLE, "--init", "RobotNear(Bar) RobotNear(Table1)")
    assert code == 1 and err.count("\n") == 1
    assert "breaks an invariant" in err and "RobotNear(Bar) and RobotNear(Table1)" in err


@pytest.mark.slow
def test_domain_state_checks_names_types_and_static_facts(capsys) -> None:
    base = ["plan", "--domain", "cafe", "--goal", "On(Coffee,Table1)", "--init"]
    code, _, err = run(capsys, *base, "RobotNear(Bar) Holding(Nothing) RobtNear(Bar)")
    assert code == 1 and err == ("error: --init: state atom RobtNear(Bar): unknown predicate 'RobtNear'; "
                                 "did you mean RobotNear?\n")
    code, _, err = run(capsys, *base, "Holding(Nothing) Holding(Nothing) Holding(Coffee)")
    assert code == 1 and "breaks an invariant" in err and "Holding(Coffee) and Holding(Nothing)" in err
    code, _, err = run(capsys, *base, "RobotNear(Bar) MadeAt(Coffee,Bar)")
    assert code == 1 and "MadeAt(Coffee,Bar) is a static fact" in err


@pytest.mark.slow
def test_domain_state_names_are_case_insensitive(capsys) -> None:
    code, out, _ = run(capsys, "plan", "--domain", "cafe", "--goal", "On(Coffee,Table1)",
                       "--init", "robotnear(coffeestation) HOLDING(coffee)", "--json")
    assert code == 0
    assert json.loads(out)["plan"] == ["MoveTo(Table1)", "PutDown(Coffee,Table1)"]


def test_init_from_a_file_reports_the_line(capsys, tmp_path) -> None:
    state = tmp_path / "state.txt"
    state.write_text("; the robot's state\n(at-robby a) (free left) (free right)\n(at ball1 a)\n"
                     "(at ball2 z)\n")
    base = ["plan", "--domain", str(GRIPPER / "domain.pddl"), "--problem", str(GRIPPER / "p01.pddl")]
    code, _, err = run(capsys, *base, "--init", f"@{state}")
    assert code == 1 and err.startswith(f"error: {state}:4: state atom at(ball2,z): unknown object 'z'")
    state.write_text("(at-robby b) (free left) (carry ball1 right)\n")
    code, out, _ = run(capsys, *base, "--init", f"@{state}", "--goal", "at(ball1,c)", "--json")
    assert code == 0 and json.loads(out)["plan"] == ["move(b,c)", "drop(ball1,c,right)"]


def test_missing_state_file(capsys) -> None:
    code, _, err = run(capsys, "plan", "--problem", EXAMPLE, "--init", "@no-such-state.txt")
    assert code == 1 and err.startswith("error: no-such-state.txt: cannot read the state")


def test_run_and_export_take_the_state_from_stdin(capsys, monkeypatch, tmp_path) -> None:
    monkeypatch.setattr("sys.stdin", io.StringIO("RobotNear(Table1)\nHolding(Coffee)\n"))
    code, out, _ = run(capsys, "run", "--problem", EXAMPLE, "--init", "-", "--json")
    assert code == 0
    report = json.loads(out)
    assert report["reached"] and report["actions"] == ["PutDown(Coffee,Table1)"]
    monkeypatch.setattr("sys.stdin", io.StringIO("RobotNear(Table1) Holding(Coffee)"))
    code, out, _ = run(capsys, "export", "--problem", EXAMPLE, "--init", "-", "--format", "json", "--out", "-")
    assert code == 0 and "PutDown(Coffee,Table1)" in out and "MakeCoffee" not in out


def test_solve_plans_from_the_given_state(capsys) -> None:
    code, out, _ = run(capsys, "solve", "Could you please bring me a coffee at table one?", "--backend", "replay",
                       "--transcript", TRANSCRIPT, "--init", "RobotNear(CoffeeStation) Holding(Coffee)", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["plan"] == ["MoveTo(Table1)", "PutDown(Coffee,Table1)"] and data["cost"] == 110
