"""Execution logs: the recorded trace matches the run, the JSON-lines and ``.btlog`` files read
back to the same run, and the ``.btlog`` is what BehaviorTree.CPP's own FileLogger2 writes."""

from __future__ import annotations

import json
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from export_helpers import EXAMPLES, coffee_task, coffee_tree, random_tasks, random_trees
from obtea.bt import Status, execute, from_json, to_json
from obtea.bt.export.btcpp import to_btcpp_xml
from obtea.bt.runlog import (
    BtStatus,
    btlog_from_trace,
    decode_btlog,
    encode_btlog,
    read_btlog,
    read_jsonl,
    record_run,
    write_log,
)
from obtea.cli.main import main
from obtea.domain.cafe import cafe_task
from obtea.errors import ObteaError
from obtea.planning import plan
from obtea.viewer import view_from_btlog


def test_the_recorded_run_is_the_run() -> None:
    task = coffee_task()
    tree = coffee_tree(task)
    trace = record_run(tree, task)
    plain = execute(tree, task.init)
    assert trace.execution.metrics == plain.metrics and trace.execution.state == plain.state
    assert [t.action for t in trace.ticks if t.action] == plain.metrics.actions
    assert [t.status for t in trace.ticks] == [Status.RUNNING] * 5 + [Status.SUCCESS]
    assert trace.ticks[-1].total_cost == plain.metrics.cost == 29
    # the root finishes every tick; a shared sub-tree object is told apart by its position
    assert all(t.visits[-1] == ("0", t.status) for t in trace.ticks)
    first = dict(trace.ticks[0].visits)
    assert first["0.1.0.1.0.1.1"] is Status.RUNNING  # MoveTo(CoffeeStation) inside "make coffee"
    assert "0.1.0.1.1" not in first  # the same fallback object, later in the sequence: not reached


@settings(max_examples=25, deadline=None)
@given(st.data())
def test_recording_never_changes_a_run(data) -> None:
    task = data.draw(random_tasks())
    tree = data.draw(random_trees(task))
    trace = record_run(tree, task, step_limit=20)
    plain = execute(tree, task.init, 20)
    assert (trace.execution.status, trace.execution.metrics) == (plain.status, plain.metrics)
    assert len(trace.ticks) == plain.metrics.steps and len(trace.states) == len(plain.metrics.actions) + 1


def test_json_lines_read_back_to_the_same_run(tmp_path: Path) -> None:
    task = coffee_task()
    tree = coffee_tree(task)
    trace = record_run(tree, task)
    path = tmp_path / "run.jsonl"
    write_log(path, trace, instruction="Bring me a coffee")
    log = read_jsonl(path)
    assert log.ticks == trace.ticks
    assert log.header["instruction"] == "Bring me a coffee"
    assert log.header["dnf"] == [["On(Coffee,Table1)"], ["On(Tea,Table1)"]]
    assert to_json(from_json(log.header["tree"], task), task) == to_json(tree, task)
    assert log.end["reached"] and log.end["actions"] == trace.execution.metrics.actions
    # the state changes, applied from the initial state, give the final state
    state = set(log.header["init"])
    for tick in log.ticks:
        state = (state - set(tick.removed)) | set(tick.added)
    assert state == set(task.state_text(trace.execution.state))
    lines = [json.loads(line) for line in path.read_text().splitlines()]
    assert {line["type"] for line in lines} == {"header", "status", "tick", "end"}
    assert lines[1] == {"type": "status", "tick": 1, "path": "0.0", "node": "On(Coffee,Table1)", "status": "failure"}


def _transitions(log) -> list[tuple[int, int]]:
    return [(t.uid, int(t.status)) for t in log.transitions]


def test_btlog_reads_back_and_replays_the_run(tmp_path: Path) -> None:
    task = coffee_task()
    tree = coffee_tree(task)
    trace = record_run(tree, task)
    path = tmp_path / "run.btlog"
    write_log(path, trace, start_usec=1_700_000_000_000_000)
    log = read_btlog(path)
    assert encode_btlog(log) == path.read_bytes()
    assert log.start_usec == 1_700_000_000_000_000
    nodes = log.nodes()
    assert sorted(nodes) == list(range(1, len(nodes) + 1))  # BehaviorTree.CPP numbers nodes 1..N
    # the form `obtea export --format btcpp` writes: the failure policy's Script, then the goal guard
    assert nodes[1].tag == "Sequence" and nodes[2].tag == "Script"
    assert any(node.tag == "ReactiveFallback" and node.get("name") == "goal guard" for node in nodes.values())
    root_uid = 1
    root_changes = [t.status for t in log.transitions if t.uid == root_uid]
    assert root_changes == [BtStatus.RUNNING, BtStatus.IDLE] * 5 + [BtStatus.RUNNING, BtStatus.SUCCESS, BtStatus.IDLE]
    started = [nodes[t.uid].get("name") for t in log.transitions
               if t.status is BtStatus.RUNNING and nodes[t.uid].get("name") in {a.name for a in task.actions}]
    assert started == trace.execution.metrics.actions
    ticks = sorted({t.usec // 100_000 for t in log.transitions})
    assert ticks == list(range(6))  # one tick every 100 ms


def test_btlog_refuses_an_xml_that_does_not_do_what_the_tree_does() -> None:
    task = coffee_task()
    tree = coffee_tree(task)
    other = from_json({"type": "sequence", "children": [{"type": "action", "name": "MoveTo(Table1)"}]}, task)
    with pytest.raises(ObteaError, match="tick 1: the exported XML returns RUNNING starting"):
        btlog_from_trace(record_run(tree, task), to_btcpp_xml(other, task), 0)


@pytest.mark.parametrize("damage, message", [
    (lambda b: b"XX" + b[2:], "not a BehaviorTree.CPP FileLogger2 log"),
    (lambda b: b[:-4], "stray bytes after the last 9-byte transition"),
    (lambda b: b[:30], "truncated"),
])
def test_damaged_btlogs_are_reported(damage, message) -> None:
    task = coffee_task()
    trace = record_run(coffee_tree(task), task)
    data = encode_btlog(btlog_from_trace(trace, to_btcpp_xml(trace.tree, task), 0))
    with pytest.raises(ObteaError, match=message):
        decode_btlog(damage(data), "x.btlog")


def test_damaged_json_lines_name_file_and_line(tmp_path: Path) -> None:
    task = coffee_task()
    path = tmp_path / "run.jsonl"
    write_log(path, record_run(coffee_tree(task), task))
    lines = path.read_text().splitlines()
    path.write_text("\n".join(lines[:3] + ["{oops"] + lines[4:]))
    with pytest.raises(ObteaError, match=r"run.jsonl:4:2: invalid JSON"):
        read_jsonl(path)
    path.write_text("\n".join(lines[:3]))
    with pytest.raises(ObteaError, match="ends inside tick 1"):
        read_jsonl(path)


def test_run_log_option_writes_both_formats(tmp_path: Path, capsys) -> None:
    btlog, jsonl = tmp_path / "run.btlog", tmp_path / "run.jsonl"
    command = ["run", "--problem", str(EXAMPLES / "coffee.json")]
    assert main(command + ["--json", "--log", str(btlog), "--log", str(jsonl)]) == 0
    report = json.loads(capsys.readouterr().out)
    log = read_jsonl(jsonl)
    assert log.end["actions"] == report["actions"] and log.ticks[-1].total_cost == report["cost"]
    assert read_btlog(btlog).transitions
    assert main(command + ["--log", str(tmp_path / "run.txt")]) == 1
    assert capsys.readouterr().err == f"error: {tmp_path / 'run.txt'}: a log file ends in .btlog " \
        "(BehaviorTree.CPP, Groot2) or .jsonl (JSON lines)\n"


# --- the same bytes as BehaviorTree.CPP's own FileLogger2 -------------------------------------


def _subtree_variant(xml_text: str) -> str:
    """The coffee tree with its second branch in a SubTree, and inside it the 'holding' branch in
    a named SubTree under a RetryUntilSuccessful: the constructs a structured export uses."""
    root = ET.fromstring(xml_text)
    main = root.find("BehaviorTree")[0]
    branch = main[1]
    main.remove(branch)
    ET.SubElement(main, "SubTree", {"ID": "Deliver"})
    deliver = ET.Element("BehaviorTree", {"ID": "Deliver"})
    sequence = ET.SubElement(deliver, "Sequence")
    retry = ET.SubElement(sequence, "RetryUntilSuccessful", {"num_attempts": "2"})
    ET.SubElement(retry, "SubTree", {"ID": "Hold", "name": "holding"})
    hold = ET.Element("BehaviorTree", {"ID": "Hold"})
    hold.append(branch[0])
    sequence.extend(list(branch)[1:])
    root.insert(1, deliver)
    root.insert(2, hold)
    return ET.tostring(root, encoding="unicode")


@pytest.mark.parametrize("form", ["plain", "retry-subtrees", "contract", "cafe-contract"])
def test_btlog_equals_behaviortree_cpp_filelogger2(tmp_path: Path, form: str) -> None:
    """BehaviorTree.CPP, halted after every RUNNING tick as obtea's runtime is, logs exactly
    the transitions and the XML obtea writes — for the plain form, for named and unnamed
    sub-trees under a retry, and for the execution contract's guard and decorators (on the
    coffee tree, and on a planned café tree with one sub-tree per DNF alternative)."""
    pytest.importorskip("behaviortreepy")
    from export_helpers import run_flat_btcpp

    if form == "cafe-contract":
        task = cafe_task(goal="On(Coffee,Table1) & (Active(AC) | Closed(Curtain))")
        tree = plan(task).tree
    else:
        task = coffee_task()
        tree = coffee_tree(task)
    xml_text = to_btcpp_xml(tree, task, flat=True, plain=form in ("plain", "retry-subtrees"))
    if form == "retry-subtrees":
        xml_text = _subtree_variant(to_btcpp_xml(tree, task, flat=True, plain=True, subtrees=False))
    real_path = tmp_path / "real.btlog"
    real_run = run_flat_btcpp(xml_text, task, halt=True, log_path=str(real_path))
    real = read_btlog(real_path)
    ours = btlog_from_trace(record_run(tree, task), xml_text, 0)
    assert real_run.actions == execute(tree, task.init).metrics.actions
    assert _transitions(ours) == _transitions(real)

    def shape(xml: str) -> list[tuple[str, dict[str, str]]]:
        return [(el.tag, el.attrib) for tree in ET.fromstring(xml).findall("BehaviorTree") for el in tree.iter()]

    assert shape(ours.xml) == shape(real.xml)
    assert len(view_from_btlog(real)["ticks"]) == len(real_run.actions) + 1  # the viewer reads BT.CPP's log
    if form == "retry-subtrees":
        assert [el.get("_fullpath") for el in ET.fromstring(real.xml).findall("BehaviorTree")] == \
            ["", "Deliver::3", "Deliver::3/holding"]


def test_a_tree_that_succeeds_without_the_goal_is_logged_in_the_plain_form(tmp_path: Path, caplog) -> None:
    task = coffee_task()
    tree = from_json({"type": "condition", "literals": ["HandEmpty"]}, task)  # holds, the goal does not
    path = tmp_path / "run.btlog"
    write_log(path, record_run(tree, task), start_usec=0)
    assert "logging the plain form" in caplog.text
    nodes = read_btlog(path).nodes()
    assert [el.tag for el in nodes.values()] == ["HandEmpty"]


def test_a_log_header_without_its_tree_is_reported(tmp_path: Path) -> None:
    path = tmp_path / "run.jsonl"
    path.write_text('{"type":"header","format":"obtea-runlog","version":1,"init":[]}\n')
    with pytest.raises(ObteaError, match=r"run.jsonl:1: the header has no tree"):
        read_jsonl(path)


@pytest.mark.parametrize("tree, line, message", [
    ({"type": "sequence", "children": [5]}, 1, "the log's tree has a node at 0.0 that is not a JSON object"),
    ({"type": "condition", "literals": [1, 2]}, 1, "the log's tree has a condition at 0 whose literals are not a list"),
    ({"type": "fallback", "children": {"a": 1}}, 1, "the log's tree has a node at 0 whose children are not a list"),
    ({"type": "action", "name": "MakeCoffee"}, 2, "node 0.3 is not in the log's tree"),
])
def test_a_log_whose_tree_is_malformed_names_file_and_line(tmp_path: Path, tree, line, message) -> None:
    path = tmp_path / "run.jsonl"
    header = {"type": "header", "format": "obtea-runlog", "version": 1, "tree": tree, "init": []}
    status = {"type": "status", "tick": 1, "path": "0.3", "status": "running"}
    path.write_text(json.dumps(header) + "\n" + json.dumps(status) + "\n")
    with pytest.raises(ObteaError) as raised:
        read_jsonl(path)
    assert str(raised.value).startswith(f"{path}:{line}: {message}")


def test_view_opens_the_btlog_of_a_one_term_goal(tmp_path: Path) -> None:
    """Such a tree's ``Goal`` and ``Alternative1`` sub-trees once shared a path, and the
    viewer refused its log ("tree instance ... twice")."""
    task = cafe_task(goal="On(Coffee,Table2)")
    trace = record_run(plan(task).tree, task)
    write_log(tmp_path / "run.btlog", trace, start_usec=0)
    log = read_btlog(tmp_path / "run.btlog")
    paths = [tree.get("_fullpath") for tree in ET.fromstring(log.xml).findall("BehaviorTree")]
    assert len(paths) == len(set(paths)) > 2
    view = view_from_btlog(log)
    assert view["ticks"][-1]["st"] == int(BtStatus.SUCCESS)
    assert "goal: On(Coffee,Table2)" in view["hint"] and "On(Coffee,Table2)" in view["hint"]
