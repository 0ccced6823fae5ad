"""`obtea domain show`, `obtea ground`, and `--domain` in the commands that load a task."""

from __future__ import annotations

import json
from pathlib import Path

from obtea.cli.main import main
from obtea.strips import read_problem

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "pddl"
BLOCKS = [str(EXAMPLES / "blocksworld" / "domain.pddl"), "--problem", str(EXAMPLES / "blocksworld" / "p01.pddl")]


def run_cli(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def test_domain_show_json_has_the_counts_and_the_lifted_domain(capsys):
    code, out, _ = run_cli(capsys, "domain", "show", "cafe", "--json")
    assert code == 0
    data = json.loads(out)
    assert {"objects", "predicates", "actions_schemas", "literals", "actions"} <= set(data)
    assert (data["literals"], data["actions"]) == (1318, 1269)
    assert data["objects"]["makable"] == ["Coffee", "Water", "Dessert"]
    assert data["predicates"]["RobotNear"]["parameters"] == [{"name": "?x", "type": "location|person"}]
    assert data["predicates"]["MadeAt"]["static"] is True
    assert "RobotNear(*)" in data["mutex_groups"] and "Holding(*)" in data["mutex_groups"]
    assert [s["name"] for s in data["actions_schemas"]][:3] == ["Make", "MoveToItem", "MoveToPlace"]


def test_domain_show_text_lists_types_predicates_and_schemas(capsys):
    code, out, _ = run_cli(capsys, "domain", "show", "cafe")
    assert code == 0
    assert "makable < item (3): Coffee, Water, Dessert" in out
    assert "On(?o - item, ?p - place)" in out and "1120 ground literals" in out
    assert "TurnOn(?a - appliance)  → Turn(?a,On)   cost 1, 3 ground" in out
    assert "ground: 1318 literals, 1269 actions" in out


def test_domain_show_reads_pddl_with_its_problem(capsys):
    code, out, _ = run_cli(capsys, "domain", "show", *BLOCKS, "--json")
    assert code == 0 and (json.loads(out)["literals"], json.loads(out)["actions"]) == (19, 24)


def test_ground_writes_the_problem_file_contract(capsys, tmp_path):
    target = tmp_path / "problem.json"
    code, _, err = run_cli(capsys, "ground", "--domain", "cafe", "--goal", "On_Coffee_Table1", "--out", str(target))
    assert code == 0 and "1318 atoms, 1269 actions" in err
    data = json.loads(target.read_text())
    assert data["goal"] == "On(Coffee,Table1)" and len(data["actions"]) == 1269
    task = read_problem(target)
    assert len(task.mutex_groups) == 58 and "RobotNear(Bar)" in task.state_text(task.init)


def test_ground_with_paper_costs_and_as_pddl(capsys, tmp_path):
    code, out, _ = run_cli(capsys, "ground", "--domain", "cafe", "--goal", "Active_AC", "--costs", "paper",
                           "--copies", "5")
    assert code == 0 and len(json.loads(out)["actions"]) == 1426
    code, _, _ = run_cli(capsys, "ground", "--domain", *BLOCKS, "--pddl", str(tmp_path / "fd"))
    assert code == 0
    assert "(:action unstack_c_a" in (tmp_path / "fd" / "domain.pddl").read_text()
    assert "(:goal (and (on a b) (on b c)))" in (tmp_path / "fd" / "problem.pddl").read_text()


def test_plan_with_a_domain(capsys):
    code, out, _ = run_cli(capsys, "plan", "--domain", "cafe", "--goal", "On_Water_Table1", "--json")
    assert code == 0 and json.loads(out)["cost"] == 124
    code, out, _ = run_cli(capsys, "plan", "--domain", *BLOCKS, "--json")
    assert code == 0 and json.loads(out)["cost"] == 9


def test_bad_goals_and_domains_are_one_line_errors(capsys):
    code, _, err = run_cli(capsys, "plan", "--domain", "cafe", "--goal", "On_Cofee_Table1")
    assert code == 1 and err.startswith("error: unknown object 'Cofee'; did you mean Coffee")
    code, _, err = run_cli(capsys, "plan", "--domain", "cafee", "--goal", "Active_AC")
    assert code == 1 and "unknown domain 'cafee'" in err and "did you mean cafe" in err
    code, _, err = run_cli(capsys, "plan", "--domain", "cafe")
    assert code == 1 and "give --goal" in err
    code, _, err = run_cli(capsys, "plan", "--goal", "Active_AC")
    assert code == 1 and "give --problem FILE" in err
    code, _, err = run_cli(capsys, "ground", "--domain", "cafe", "--goal", "On(Coffee)")
    assert code == 1 and "On takes 2 argument(s)" in err
