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
from obtea.strips.problem_file import problem_from_json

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
