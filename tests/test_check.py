"""``obtea check``: trees written by hand (a correct one, one that misses the goal, one with
ungrounded leaves) and every tree obtea exports, scored in BehaviorTree.CPP."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from obtea.bt.btcpp_binding import load_tree
from obtea.bt.btcpp_xml import read_btcpp, read_btcpp_file
from obtea.bt.export import export_tree
from obtea.check import check_tree
from obtea.cli.main import main
from obtea.domain.cafe import cafe_task, load_cafe_domain
from obtea.errors import ObteaError
from obtea.planning import plan
from obtea.strips import read_problem

pytest.importorskip("behaviortreepy")

ROOT = Path(__file__).resolve().parent.parent
COFFEE = str(ROOT / "examples" / "coffee.json")
TREES = ROOT / "examples" / "trees"
GOAL = "On(Coffee,Table1)"


def check_cli(capsys, *argv: str) -> tuple[int, dict]:
    code = main(["check", *argv, "--json"])
    return code, json.loads(capsys.readouterr().out)


def test_a_correct_hand_written_tree(capsys):
    code, report = check_cli(capsys, str(TREES / "coffee_sequence.xml"), "--problem", COFFEE, "--goal", GOAL)
    assert code == 0
    assert report["valid"] and report["grounded"] and report["reaches_goal"]
    assert report["matched"] == {"ports": 2, "position": 4}  # On and MakeCoffee exactly, the rest by position
    initial = report["initial"]
    assert initial["actions"] == ["MoveTo(CoffeeStation)", "MakeCoffee", "PickUp(Coffee)", "MoveTo(Table1)",
                                  "PutDown(Coffee,Table1)"]
    assert initial["cost"] == initial["optimum"] == 29 and initial["optimal"]
    # a fixed sequence of actions cannot start from most other states (MakeCoffee needs a free hand)
    samples = report["samples"]
    assert samples["states"] == 20 and 0 < samples["reached"] < samples["obtea_covers"]


def test_a_tree_that_misses_the_goal(capsys):
    code, report = check_cli(capsys, str(TREES / "coffee_forgets_putdown.xml"), "--problem", COFFEE, "--goal", GOAL)
    assert code == 3
    assert report["valid"] and report["grounded"] and not report["reaches_goal"]
    assert report["initial"]["status"] == "success"  # it claims success, but the coffee is still in hand
    assert report["initial"]["actions"][-1] == "MoveTo(Table1)"
    assert report["samples"]["reached"] == 0


def test_a_tree_with_ungrounded_leaves(capsys):
    code, report = check_cli(capsys, str(TREES / "coffee_grab.xml"), "--problem", COFFEE, "--goal", GOAL)
    assert code == 6 and report["verdict"] == "invalid"
    assert report["valid"] and not report["grounded"] and not report["reaches_goal"]
    assert [(u["line"], u["leaf"]) for u in report["ungrounded"]] == [(7, "On(arg0=Coffee,arg1=Table7)"),
                                                                      (11, "Grab(object=Coffee)")]
    assert "no predicate or action schema" in report["ungrounded"][1]["reason"]
    assert report["initial"]["status"] == "failure"


def test_the_text_report(capsys):
    assert main(["check", str(TREES / "coffee_grab.xml"), "--problem", COFFEE, "--goal", GOAL, "--samples", "3"]) == 6
    out = capsys.readouterr().out.splitlines()
    assert out[:3] == [f"tree: {TREES / 'coffee_grab.xml'}", "valid: yes", "grounded: no (2 of 6 leaves ground to nothing)"]
    assert out[3].endswith("coffee_grab.xml:7: On(arg0=Coffee,arg1=Table7): no atom or action of the task has these ports")
    assert ("reaches the goal: no (root FAILURE after 1 tick, actions of 1 tick; tried 1 tick, 2 ticks, 3 ticks, "
            "1-3 ticks by action)") in out
    assert out[-1] == "verdict: invalid"


@pytest.mark.parametrize("options", [
    {"format": "btcpp"}, {"format": "btcpp-flat"}, {"format": "btcpp", "subtrees": False},
])
@pytest.mark.slow
def test_round_trip_every_exported_form(options):
    """Exported, then checked: optimal from the initial state, and from every sampled state obtea's
    tree covers the export reaches the goal at obtea's cost."""
    for task, domain in ((read_problem(COFFEE), None), (cafe_task(goal="On(Coffee,Table1) | IsClean(Floor)"), load_cafe_domain())):
        result = plan(task)
        xml_text = export_tree(result.tree, task, options["format"], domain, subtrees=options.get("subtrees", True))
        report = check_tree(read_btcpp(xml_text), task, domain, samples=8)
        assert report.valid and report.grounded and report.reaches_goal
        assert report.initial.optimal and report.initial.cost == result.cost
        assert report.initial.actions == result.plan
        coverage = report.coverage()
        assert coverage["states"] == 8 and coverage["obtea_covers"] >= 1
        assert coverage["reached_where_obtea_covers"] == coverage["same_cost_as_obtea_tree"] == coverage["obtea_covers"]


def test_the_plain_form_is_not_for_ordinary_loops():
    """The plain form, ticked without halting, stops after the first action: what the contract fixes."""
    task = read_problem(COFFEE)
    result = plan(task)
    report = check_tree(read_btcpp(export_tree(result.tree, task, "btcpp", plain=True)), task, samples=0)
    assert report.valid and report.grounded
    assert not report.reaches_goal and report.initial.status == "success" and report.initial.actions == result.plan[:1]


def test_structure_problems_make_a_tree_invalid(tmp_path):
    path = tmp_path / "bad.xml"
    path.write_text('<root BTCPP_format="4" main_tree_to_execute="Main">\n<BehaviorTree ID="Main">\n'
                    '<Sequence><SubTree ID="Missing"/><Inverter/></Sequence>\n</BehaviorTree>\n</root>\n')
    report = check_tree(read_btcpp_file(path), read_problem(COFFEE, goal=GOAL), samples=0)
    assert not report.valid and report.initial is None
    assert report.problems == [f"{path}:3: SubTree 'Missing' names no BehaviorTree", f"{path}:3: Inverter must have exactly one child"]


def test_bad_files_are_one_line_errors(tmp_path, capsys):
    broken = tmp_path / "broken.xml"
    broken.write_text('<root BTCPP_format="4">\n<BehaviorTree ID="A">\n<Sequence>\n</BehaviorTree></root>\n')
    assert main(["check", str(broken), "--problem", COFFEE]) == 1
    assert capsys.readouterr().err == f"error: {broken}:4:3: invalid XML: mismatched tag\n"
    assert main(["check", str(tmp_path / "none.xml"), "--problem", COFFEE]) == 1
    assert "none.xml: cannot read the tree (No such file or directory)" in capsys.readouterr().err
    other = tmp_path / "other.xml"
    other.write_text("<svg/>")
    assert main(["check", str(other), "--problem", COFFEE]) == 1
    assert "not a BehaviorTree.CPP file: the root element is <svg>" in capsys.readouterr().err
    no_goal = tmp_path / "nogoal.json"
    no_goal.write_text(json.dumps({k: v for k, v in json.loads(Path(COFFEE).read_text()).items() if k != "goal"}))
    assert main(["check", str(TREES / "coffee_sequence.xml"), "--problem", str(no_goal)]) == 1
    assert capsys.readouterr().err == f"error: {no_goal}: the problem has no 'goal'; give --goal FORMULA\n"
    assert main(["check", str(TREES / "coffee_sequence.xml"), "--problem", COFFEE, "--tick-limit", "0"]) == 1
    assert capsys.readouterr().err == "error: --tick-limit must be at least 1 and --samples at least 0\n"


def test_a_py_trees_xml_tree_is_built_by_py_trees(capsys, tmp_path):
    code, report = check_cli(capsys, str(TREES / "coffee_pytrees.xml"), "--problem", COFFEE, "--goal", GOAL)
    assert code == 0 and report["dialect"] == "pytrees"
    assert report["valid"] and report["grounded"] and report["reaches_goal"] and report["initial"]["optimal"]
    assert report["initial"]["actions"][-1] == "PutDown(Coffee,Table1)"
    # the same file read as BehaviorTree.CPP XML: Selector is no BT.CPP node, so it is an unknown leaf
    code, report = check_cli(capsys, str(TREES / "coffee_pytrees.xml"), "--problem", COFFEE, "--goal", GOAL,
                             "--dialect", "btcpp", "--samples", "0")
    assert code == 6 and not report["grounded"]
    assert any(u["leaf"] == "Selector(memory=false)" for u in report["ungrounded"])
    # py_trees' decorators take one child
    bad = tmp_path / "bad.xml"
    bad.write_text('<root main_tree_to_execute="M"><BehaviorTree ID="M">\n<SuccessIsRunning>'
                   '<MakeCoffee/><MakeCoffee/></SuccessIsRunning></BehaviorTree></root>')
    report = check_tree(read_btcpp_file(bad, "auto"), read_problem(COFFEE, goal=GOAL), samples=0)
    assert report.dialect == "pytrees" and not report.valid
    assert report.problems == [f"{bad}:2: SuccessIsRunning must have exactly one child"]


def test_a_model_before_the_trees_and_builtin_nodes(tmp_path):
    """Groot2 may write the TreeNodesModel first; BehaviorTree.CPP's own leaves pass through."""
    path = tmp_path / "tree.xml"
    path.write_text(
        '<root BTCPP_format="4" main_tree_to_execute="Main">\n'
        '<TreeNodesModel><Action ID="MoveTo"><input_port name="to"/></Action></TreeNodesModel>\n'
        '<BehaviorTree ID="Main"><Sequence>\n'
        '<Script code="x := 1"/><MoveTo to="CoffeeStation"/><AlwaysSuccess/><MakeCoffee/>\n'
        '</Sequence></BehaviorTree>\n</root>\n')
    report = check_tree(read_btcpp_file(path), read_problem(COFFEE, goal="Exists(Coffee)"), samples=0)
    assert report.valid and report.grounded and report.reaches_goal
    assert report.initial.actions == ["MoveTo(CoffeeStation)", "MakeCoffee"]


@pytest.mark.parametrize("body, problem", [
    # BehaviorTree.CPP raises while ticking: the factory must outlive the tree, or the process crashes
    ('<Repeat><MakeCoffee/></Repeat>', "BehaviorTree.CPP fails at tick 1: Missing parameter [num_cycles] in RepeatNode"),
    ('<Fallback><On arg0="Coffee" arg1="Table1"/><Script code="x := y"/></Fallback>',
     "BehaviorTree.CPP fails at tick 1: Error in script [x := y] Variable not found: y"),
    # its multi-line parse errors are one finding on one line
    ('<Script code="x := ("/>', "BehaviorTree.CPP refuses the tree: error: while parsing Grammar::Expression | 1 | "
                                "x := ( | ^ expected operand"),
])
def test_behaviortree_cpp_errors_make_a_tree_invalid(tmp_path, capsys, body, problem):
    path = tmp_path / "tree.xml"
    path.write_text(f'<root BTCPP_format="4"><BehaviorTree ID="M">{body}</BehaviorTree></root>')
    code, report = check_cli(capsys, str(path), "--problem", COFFEE, "--goal", GOAL)
    assert code == 6 and not report["valid"] and report["problems"] == [problem]


def test_a_sub_tree_that_includes_itself_is_a_problem_not_a_crash(tmp_path, capsys):
    path = tmp_path / "loop.xml"
    path.write_text('<root BTCPP_format="4" main_tree_to_execute="M">\n'
                    '<BehaviorTree ID="M"><Sequence><SubTree ID="A"/><SubTree ID="B"/></Sequence></BehaviorTree>\n'
                    '<BehaviorTree ID="A"><MakeCoffee/></BehaviorTree>\n'
                    '<BehaviorTree ID="B"><Sequence><SubTree ID="A"/><SubTree ID="C"/></Sequence></BehaviorTree>\n'
                    '<BehaviorTree ID="C"><SubTree ID="B"/></BehaviorTree>\n</root>\n')
    code, report = check_cli(capsys, str(path), "--problem", COFFEE, "--goal", GOAL)
    assert code == 6 and report["problems"] == [f"{path}:5: SubTree 'B' includes itself (B -> C -> B)"]
    with pytest.raises(ObteaError, match="the sub-trees B -> C -> B include themselves"):
        load_tree(read_btcpp_file(path), lambda leaf: (lambda: True), lambda leaf: None)


def test_a_py_trees_node_failing_while_ticking_makes_the_tree_invalid(tmp_path, capsys):
    path = tmp_path / "tree.xml"
    path.write_text('<root><BehaviorTree ID="M"><Selector>'
                    '<Timeout duration="soon"><MakeCoffee/></Timeout></Selector></BehaviorTree></root>')
    code, report = check_cli(capsys, str(path), "--problem", COFFEE, "--goal", GOAL)
    assert code == 6 and report["dialect"] == "pytrees" and not report["valid"]
    assert len(report["problems"]) == 1 and report["problems"][0].startswith("py_trees fails at tick 1: ")


def test_a_tree_that_is_not_utf8_names_file_line_and_column(tmp_path, capsys):
    path = tmp_path / "latin1.xml"
    path.write_bytes('<root BTCPP_format="4">\n<BehaviorTree ID="Café"/></root>'.encode("latin-1"))
    assert main(["check", str(path), "--problem", COFFEE]) == 1
    assert capsys.readouterr().err == f"error: {path}:2:22: the tree is not UTF-8 text (byte 0xe9)\n"
