"""``obtea export`` and the format registry: formats by extension, atomic writes, stdout, errors."""

from __future__ import annotations

import argparse
import json
import shutil
import xml.etree.ElementTree as ET

import pytest

from export_helpers import EXAMPLES, btcpp_problems, coffee_task, coffee_tree
from obtea.bt import execute, to_json
from obtea.bt.export import FORMATS, export_tree, format_for_path, read_tree, write_tree
from obtea.bt.export.pytrees import World, run
from obtea.cli import export
from obtea.errors import ObteaError
from obtea.logic import parse_goal
from obtea.planning import plan
from obtea.strips.problem_file import problem_from_json, read_problem

COFFEE = str(EXAMPLES / "coffee.json")


def obtea_export(*argv: str) -> int:
    """Run ``obtea export`` through its own parser (the other subcommands are not needed)."""
    parser = argparse.ArgumentParser(prog="obtea")
    export.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["export", *argv])
    return args.handler(args)


@pytest.mark.parametrize(
    "name, fmt", [("t.xml", "btcpp"), ("t.py", "pytrees"), ("t.dot", "dot"), ("t.gv", "dot"), ("t.svg", "svg"),
                  ("T.PNG", "png"), ("t.txt", "text"), ("t.json", "json")],
)
def test_the_extension_picks_the_format(name, fmt):
    assert format_for_path(name) == fmt


def test_unknown_extension_and_format_are_clear_errors(tmp_path):
    task = coffee_task()
    with pytest.raises(ObteaError, match=r"cannot tell the export format from the extension '\.yaml'"):
        write_tree(coffee_tree(task), task, tmp_path / "t.yaml")
    with pytest.raises(ObteaError, match="did you mean btcpp"):
        export_tree(coffee_tree(task), task, "btcp")
    assert list(tmp_path.iterdir()) == []


def test_write_tree_writes_atomically_and_reads_back(tmp_path):
    task = coffee_task()
    tree = coffee_tree(task)
    for suffix in (".json", ".txt"):
        path = tmp_path / f"tree{suffix}"
        assert write_tree(tree, task, path) == ("json" if suffix == ".json" else "text")
        assert to_json(read_tree(path, task), task) == to_json(tree, task)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["tree.json", "tree.txt"]  # no temporary files left
    with pytest.raises(ObteaError, match="read back from .json or .txt"):
        read_tree(tmp_path / "tree.xml", task)


def test_every_format_exports_the_coffee_tree():
    task = coffee_task()
    for name, fmt in FORMATS.items():
        if name in ("svg", "png") and not shutil.which("dot"):
            continue
        data = export_tree(coffee_tree(task), task, name)
        assert isinstance(data, bytes) == fmt.binary
        assert data


def test_cli_plans_and_writes_btcpp_xml(tmp_path, capsys):
    out = tmp_path / "tree.xml"
    assert obtea_export("--problem", COFFEE, "--goal", "On(Coffee,Table1)", "--out", str(out)) == 0
    assert capsys.readouterr().out.startswith(f"wrote {out} (btcpp, ")
    xml_text = out.read_text(encoding="utf-8")
    assert btcpp_problems(xml_text) == []
    root = ET.fromstring(xml_text)
    action_ids = {e.get("ID") for e in root.find("TreeNodesModel").iter("Action")}
    names = {e.get("name") for t in root.findall("BehaviorTree") for e in t.iter() if e.tag in action_ids}
    task = coffee_task()
    assert set(plan(task, parse_goal("On(Coffee,Table1)")).plan) <= names


def test_cli_prints_text_formats_to_stdout(capsys):
    assert obtea_export("--problem", COFFEE, "--goal", "On(Tea,Table1)", "--format", "json", "--out", "-") == 0
    data = json.loads(capsys.readouterr().out)
    task = coffee_task()
    assert data == to_json(plan(task, parse_goal("On(Tea,Table1)")).tree, task)


def test_cli_refuses_binary_or_unnamed_stdout():
    with pytest.raises(ObteaError, match="png is a binary format"):
        obtea_export("--problem", COFFEE, "--format", "png", "--out", "-")
    with pytest.raises(ObteaError, match="needs --format"):
        obtea_export("--problem", COFFEE, "--out", "-")


def test_cli_converts_a_saved_tree(tmp_path, capsys):
    task = coffee_task()
    saved = tmp_path / "tree.txt"
    write_tree(coffee_tree(task), task, saved)
    out = tmp_path / "tree.py"
    assert obtea_export("--problem", COFFEE, "--tree", str(saved), "--out", str(out)) == 0
    namespace: dict = {}
    exec(compile(out.read_text(encoding="utf-8"), str(out), "exec"), namespace)  # the script's definitions
    world = World(problem_from_json(namespace["PROBLEM"]))
    got = run(namespace["create_tree"](world), world)
    assert got.metrics.actions == execute(coffee_tree(task), task.init).metrics.actions


def test_cli_plain_and_flat_flags(tmp_path):
    out = tmp_path / "tree.xml"
    obtea_export("--problem", COFFEE, "--format", "btcpp-flat", "--out", str(out))
    root = ET.parse(out).getroot()
    tags = {e.tag for t in root.findall("BehaviorTree") for e in t.iter()}
    assert {"ReactiveFallback", "KeepRunningUntilFailure", "SubTree"} <= tags and "Fallback" not in tags
    obtea_export("--problem", COFFEE, "--format", "btcpp-flat", "--plain", "--flat", "--out", str(out))
    root = ET.parse(out).getroot()
    assert len(root.findall("BehaviorTree")) == 1
    tags = {e.tag for e in root.find("BehaviorTree").iter()}
    assert "Fallback" in tags and not {"ReactiveFallback", "KeepRunningUntilFailure", "SubTree"} & tags


def _retried_actions(root: ET.Element) -> list[tuple[str | None, str | None]]:
    """``(num_attempts, action name)`` of every action leaf, ``None`` where no retry wraps it."""
    action_ids = {e.get("ID") for e in root.find("TreeNodesModel").iter("Action")}
    parents = {child: parent for t in root.findall("BehaviorTree") for parent in t.iter() for child in parent}
    found = []
    for tree in root.findall("BehaviorTree"):
        for leaf in tree.iter():
            if leaf.tag in action_ids:
                retry = parents.get(parents.get(leaf))  # RetryUntilSuccessful > KeepRunningUntilFailure > action
                attempts = retry.get("num_attempts") if retry is not None and retry.tag == "RetryUntilSuccessful" else None
                found.append((attempts, leaf.get("name")))
    return found


def test_cli_writes_the_failure_policy_by_default_and_retries_sets_or_drops_it(tmp_path):
    out = tmp_path / "tree.xml"
    for argv, attempts in (((), "5"), (("--retries", "3"), "3"), (("--retries", "0"), None)):
        for fmt in ("btcpp", "btcpp-flat"):
            assert obtea_export("--problem", COFFEE, "--goal", "On(Coffee,Table1)", "--format", fmt,
                                *argv, "--out", str(out)) == 0
            xml_text = out.read_text(encoding="utf-8")
            assert btcpp_problems(xml_text) == []
            root = ET.fromstring(xml_text)
            retried = _retried_actions(root)
            assert retried and all(count == attempts for count, _name in retried), (argv, fmt, retried)
            guard = root.find("BehaviorTree").find(".//ReactiveFallback[@name='goal guard']")
            assert ("_onFailure" in guard.attrib) == (attempts is not None)
            counted = [leaf for leaf in root.iter() if "_onFailure" in leaf.attrib and leaf is not guard]
            assert len(counted) == len(retried) if attempts else counted == []  # one failure count per action
            if attempts:
                assert all(f">= {attempts})" in leaf.get("_onFailure") for leaf in counted)
    task = read_problem(COFFEE, goal="On(Coffee,Table1)")  # the bare form is exactly the library's retries=0
    assert out.read_text(encoding="utf-8") == export_tree(plan(task).tree, task, "btcpp-flat", retries=0)


@pytest.mark.parametrize("argv, message", [
    (("--format", "text", "--retries", "2"), "--retries is for the BehaviorTree.CPP XML formats"),
    (("--format", "btcpp", "--plain", "--retries", "2"), "--plain has no failure policy"),
])
def test_cli_retries_where_it_means_nothing_is_an_error(tmp_path, argv, message):
    out = tmp_path / "tree.out"
    with pytest.raises(ObteaError, match=message):
        obtea_export("--problem", COFFEE, *argv, "--out", str(out))
    assert not out.exists()


def test_cli_retries_must_be_a_whole_number_at_least_zero(capsys):
    for value in ("-1", "two"):
        with pytest.raises(SystemExit):
            obtea_export("--problem", COFFEE, "--retries", value, "--out", "-", "--format", "btcpp")
        assert "--retries" in capsys.readouterr().err


def test_plan_and_solve_write_the_policy_into_out_and_want_out_for_retries(tmp_path):
    from obtea.cli.main import main

    out = tmp_path / "tree.xml"
    assert main(["plan", "--problem", COFFEE, "--out", str(out), "--retries", "2"]) == 0
    assert {count for count, _name in _retried_actions(ET.parse(out).getroot())} == {"2"}
    assert main(["plan", "--problem", COFFEE, "--retries", "2"]) == 1
    assert main(["solve", "Put the coffee on table 2", "--domain", "cafe", "--yes", "--retries", "2"]) == 1
