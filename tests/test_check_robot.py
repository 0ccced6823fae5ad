"""``obtea check`` as a gate for robots (issue 20): the bad trees of tests/data/check, each with
its verdict and exit code, and the limits of what it reads and how long it runs (issue 22, item 2)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from obtea.check.bounds import MAX_EXPANDED_NODES, MAX_SUBTREE_NESTING, MAX_TREE_BYTES
from obtea.cli.main import main

pytest.importorskip("behaviortreepy")

ROOT = Path(__file__).resolve().parent.parent
FIXTURES = ROOT / "tests" / "data" / "check"
CAFE = ["--domain", "cafe", "--goal", "On(Coffee,Table2)"]


def check(capsys, tree: Path | str, *options: str) -> tuple[int, dict]:
    code = main(["check", str(tree), *CAFE, "--samples", "2", *options, "--json"])
    return code, json.loads(capsys.readouterr().out)


def test_a_reactive_sequence_of_actions_fails_once_actions_take_time(capsys):
    code, report = check(capsys, FIXTURES / "reactive_sequence_of_actions.xml")
    assert report["durations"] == ["1 tick", "2 ticks", "3 ticks", "1-3 ticks by action"]
    initial = report["initial"]
    assert not report["reaches_goal"] and initial["durations"] == "2 ticks" and initial["status"] == "failure"
    assert initial["actions"] == ["Make(Coffee)"]  # done, then started again: the coffee exists
    path = FIXTURES / "reactive_sequence_of_actions.xml"
    assert report["unsafe"] == [f"{path}:9: would run Make(Coffee) while Exists(Coffee) is true"]
    assert report["verdict"] == "invalid" and code == 6


def test_a_put_down_without_its_robot_near_check_is_an_error_with_its_line(capsys):
    path = FIXTURES / "putdown_without_robotnear.xml"
    code, report = check(capsys, path)
    assert report["reaches_goal"] and report["initial"]["optimal"]  # the simulated robot refuses the PutDown
    assert report["unsafe"] == [f"{path}:14: would run PutDown(Coffee,Table2) while RobotNear(Table2) is false"]
    assert report["verdict"] == "invalid" and code == 6
    main(["check", str(path), *CAFE, "--samples", "0"])
    out = capsys.readouterr().out.splitlines()
    assert "unsafe: 1 action started while the precondition is false" in out
    assert out[-1] == "verdict: invalid"


def test_a_suboptimal_tree_has_its_own_exit_code(capsys):
    code, report = check(capsys, FIXTURES / "detour.xml")
    initial = report["initial"]
    assert report["valid"] and report["grounded"] and report["reaches_goal"] and not report["unsafe"]
    assert initial["cost"] == 134 and initial["optimum"] == 124 and not initial["optimal"]
    assert initial["actions"][0] == "MoveTo(Table1)"
    assert report["verdict"] == "suboptimal" and code == 5


def test_blackboard_ports_script_and_remapping_are_one_finding(capsys):
    path = FIXTURES / "blackboard_idiom.xml"
    code, report = check(capsys, path)
    assert report["ungrounded"] == [] and not report["grounded"]
    assert report["unsupported"] == (
        f"{path}: not supported: 6 leaves read their ports from the blackboard (On(o={{item}},p={{place}}) at "
        "line 14, and at lines 16, 17, 18, 19, 20); Script at line 8; SubTree port remapping at line 9. obtea "
        "check grounds a leaf by the values written in it and does not follow the blackboard, so these leaves "
        "are not checked; write the values into the leaves (as obtea's exports do)")
    assert report["verdict"] == "invalid" and code == 6
    main(["check", str(path), *CAFE, "--samples", "0"])
    out = capsys.readouterr().out
    assert out.count("not supported") == 1 and "no atom or action" not in out


def test_obtea_s_own_tree_passes_under_every_duration(tmp_path, capsys):
    """The counterpart of the bad trees: obtea's tree in the contract form, optimal, exit 0."""
    path = tmp_path / "tree.xml"
    assert main(["export", *CAFE, "--format", "btcpp", "--out", str(path)]) == 0
    capsys.readouterr()
    code, report = check(capsys, path)
    assert report["verdict"] == "optimal" and code == 0
    assert report["initial"]["optimal"] and not report["unsafe"] and report["unsupported"] is None
    assert report["samples"]["reached_where_obtea_covers"] == report["samples"]["obtea_covers"]


def nested_subtrees(levels: int, calls: int) -> str:
    """``levels`` trees, each calling the next ``calls`` times; the last is one leaf."""
    trees = [f'<BehaviorTree ID="T{n}"><Sequence>'
             + f'<SubTree ID="T{n + 1}"/>' * calls + "</Sequence></BehaviorTree>" for n in range(levels - 1)]
    trees.append(f'<BehaviorTree ID="T{levels - 1}"><Make x="Coffee"/></BehaviorTree>')
    return '<root BTCPP_format="4" main_tree_to_execute="T0">' + "".join(trees) + "</root>"


def test_sub_trees_that_double_at_every_level_are_refused_before_they_are_built(tmp_path, capsys):
    """22 trees each calling the next twice: 2 KB of XML, millions of nodes once expanded."""
    path = tmp_path / "doubling.xml"
    path.write_text(nested_subtrees(22, 2))
    assert path.stat().st_size < 2_500
    assert main(["check", str(path), *CAFE]) == 4
    err = capsys.readouterr().err
    assert err.startswith(f"error: {path}: the tree expands to ") and err.endswith(
        f"nodes through its sub-trees, more than the limit of {MAX_EXPANDED_NODES:,}\n")
    path.write_text(nested_subtrees(10, 2))  # 1,500 nodes: built and ticked (Make(Coffee) 512 times over)
    code, report = check(capsys, path)
    assert report["valid"] and report["initial"]["actions"] == ["Make(Coffee)"]
    assert code == 6 and report["unsafe"][0].endswith("would run Make(Coffee) while Exists(Coffee) is true")


def test_sub_trees_nested_too_deep_are_refused(tmp_path, capsys):
    path = tmp_path / "deep.xml"
    path.write_text(nested_subtrees(MAX_SUBTREE_NESTING + 2, 1))
    assert main(["check", str(path), *CAFE]) == 4
    assert capsys.readouterr().err == (f"error: {path}: sub-trees are nested more than {MAX_SUBTREE_NESTING} "
                                       "levels deep (the limit)\n")


def test_a_file_past_the_size_limit_is_refused_unread(tmp_path, capsys):
    path = tmp_path / "big.xml"
    path.write_bytes(b"<root>" + b" " * MAX_TREE_BYTES + b"</root>")
    assert main(["check", str(path), *CAFE]) == 4
    assert capsys.readouterr().err == (f"error: {path}: the tree file has {MAX_TREE_BYTES + 13:,} bytes, more "
                                       f"than the limit of {MAX_TREE_BYTES:,}\n")


def test_the_time_limit_bounds_the_whole_check(capsys, tmp_path):
    # a ground problem file, so that the limit meets the check itself and not the domain's grounding
    problem = tmp_path / "cafe.json"
    assert main(["ground", *CAFE, "--out", str(problem)]) == 0
    capsys.readouterr()
    assert main(["check", str(FIXTURES / "detour.xml"), "--problem", str(problem), "--time-limit", "0.000001"]) == 4
    assert capsys.readouterr().err == ("error: check stopped: the time limit of 1e-06 s was reached before "
                                       "planning an optimum (raise it with --time-limit)\n")
    assert main(["check", str(FIXTURES / "detour.xml"), *CAFE, "--time-limit", "0.000001"]) == 4
    assert "took more than --time-limit" in capsys.readouterr().err
    assert main(["check", str(FIXTURES / "detour.xml"), *CAFE, "--time-limit", "-1"]) == 1


@pytest.mark.slow
def test_the_memory_limit_is_the_one_plan_takes():
    """In a process of its own: the limit applies to the whole process."""
    run = subprocess.run([sys.executable, "-m", "obtea", "check", str(FIXTURES / "detour.xml"), *CAFE,
                          "--samples", "0", "--memory-limit", "4000"], capture_output=True, text=True, check=False)
    assert run.returncode == 5, run.stderr
    run = subprocess.run([sys.executable, "-m", "obtea", "check", str(FIXTURES / "detour.xml"), *CAFE,
                          "--memory-limit", "0"], capture_output=True, text=True, check=False)
    assert run.returncode == 1 and run.stderr == "error: --memory-limit must be more than 0 and at most 1,073,741,824 MB, not 0\n"


def test_sub_tree_instances_with_one_path_are_invalid_as_in_behaviortree_cpp_4_10(capsys):
    """4.8.2 (behaviortreepy) would load and run it; 4.8.4 and later refuse it."""
    path = FIXTURES / "duplicate_subtree_names.xml"
    code, report = check(capsys, path)
    problem = (f"{path}:9: SubTree 'Deliver' is named 'On(Coffee,Table2)' like the SubTree at line 8 of the same "
               "tree: BehaviorTree.CPP 4.8.4 and later refuse the file (Duplicate SubTree path)")
    assert report["problems"] == [problem]
    assert not report["valid"] and report["verdict"] == "invalid" and code == 6
