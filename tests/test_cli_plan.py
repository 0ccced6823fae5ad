"""`obtea plan` and `obtea run`: the JSON contract of DESIGN §5, exit codes, one-line errors."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from obtea.cli.main import main

EXAMPLE = str(Path(__file__).parent.parent / "examples" / "coffee.json")


def run_cli(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_plan_json_has_the_contract_fields(capsys) -> None:
    code, out, _ = run_cli(capsys, "plan", "--problem", EXAMPLE, "--json")
    assert code == 0
    data = json.loads(out)
    assert set(data) == {"goal_dnf", "cost", "plan", "bt", "stats"}
    assert data["goal_dnf"] == [["On(Coffee,Table1)"], ["On(Tea,Table1)"]]
    assert data["cost"] == 29
    assert data["plan"] == ["MoveTo(CoffeeStation)", "MakeCoffee", "PickUp(Coffee)", "MoveTo(Table1)",
                            "PutDown(Coffee,Table1)"]
    assert data["bt"]["type"] == "fallback"
    assert set(data["stats"]) >= {"seconds", "expanded", "explored"}
    assert data["stats"]["expanded"] > 0 and data["stats"]["explored"] >= data["stats"]["expanded"] - 2


def test_plan_with_the_baseline_and_without_compaction(capsys) -> None:
    code, out, _ = run_cli(capsys, "plan", "--problem", EXAMPLE, "--algorithm", "bt-expansion",
                           "--compaction-depth", "0", "--json")
    assert code == 0 and json.loads(out)["cost"] >= 29


def test_unreachable_goal_exits_2_with_null_cost_and_a_message(capsys, tmp_path) -> None:
    code, out, err = run_cli(capsys, "plan", "--problem", EXAMPLE, "--goal", "Holding(Coffee) & Holding(Tea)", "--json")
    assert code == 2
    assert json.loads(out)["cost"] is None
    assert err.count("\n") >= 1 and "error: the goal is unreachable" in err
    assert "Traceback" not in err


def test_bad_goal_is_one_line_error_exit_1(capsys) -> None:
    code, out, err = run_cli(capsys, "plan", "--problem", EXAMPLE, "--goal", "On(Coffee,Table1) &")
    assert code == 1 and out == ""
    assert err.startswith("error: ") and "column" in err and "Traceback" not in err


def test_missing_problem_file_is_an_error_not_a_traceback(capsys, tmp_path) -> None:
    code, _, err = run_cli(capsys, "plan", "--problem", str(tmp_path / "nope.json"))
    assert code == 1 and "cannot read the problem file" in err


def test_debug_shows_the_traceback() -> None:
    from obtea.errors import ProblemFileError

    with pytest.raises(ProblemFileError):
        main(["plan", "--problem", "/nonexistent/p.json", "--debug"])


def test_run_prints_the_metrics(capsys) -> None:
    code, out, _ = run_cli(capsys, "run", "--problem", EXAMPLE, "--json")
    assert code == 0
    data = json.loads(out)
    assert data["reached"] and data["cost"] == 29 and data["steps"] == 6
    assert data["condition_ticks"] <= data["literal_checks"] <= data["reference_condition_ticks"]


def test_run_a_saved_tree(capsys, tmp_path) -> None:
    saved = tmp_path / "plan.json"
    main(["plan", "--problem", EXAMPLE, "--goal", "On(Tea,Table1)", "--out", str(saved)])
    capsys.readouterr()
    code, out, _ = run_cli(capsys, "run", "--problem", EXAMPLE, "--tree", str(saved), "--json")
    assert code == 0 and json.loads(out)["cost"] == 44


def test_help_lists_the_subcommands(capsys) -> None:
    with pytest.raises(SystemExit):
        main(["--help"])
    out = capsys.readouterr().out
    for command in ("plan", "run", "interpret", "export", "domain", "ground", "bench"):
        assert command in out


@pytest.mark.slow
def test_a_closed_pipe_ends_quietly() -> None:
    import subprocess
    import sys

    # the baseline's café tree prints ~200 kB, more than a pipe holds
    command = [sys.executable, "-m", "obtea.cli.main", "plan", "--domain", "cafe", "--goal", "On_Water_Table1",
               "--algorithm", "bt-expansion"]
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.readline()
    proc.stdout.close()  # the reader goes away, like `| head -1`
    err = proc.stderr.read().decode()
    assert proc.wait() == 0 and "Traceback" not in err
