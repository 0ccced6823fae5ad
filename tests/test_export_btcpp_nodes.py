"""The ports form runs: the C++ node header compiles and registers every node type with the XML's
ports, and the same XML ticks from Python in BehaviorTree.CPP with one Python node type per
predicate / action schema (NodeRegistry)."""

from __future__ import annotations

import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from export_helpers import coffee_task
from obtea.bt import ActionNode, Condition, Fallback, Status
from obtea.bt.btcpp_binding import Action, NodeRegistry
from obtea.bt.export import export_tree
from obtea.bt.export.btcpp_nodes import to_btcpp_nodes_header
from obtea.domain.cafe import cafe_task, load_cafe_domain
from obtea.errors import ObteaError
from obtea.planning import plan
from obtea.strips import Action as GroundAction
from obtea.strips import AtomTable, Task
from optional import needs_behaviortreepy

STUB = Path(__file__).resolve().parent / "data" / "btcpp_stub"


def model(xml_text: str) -> dict[str, tuple[str, list[str]]]:
    """TreeNodesModel: node type → (kind, port names in order)."""
    return {e.get("ID"): (e.tag, [p.get("name") for p in e])
            for e in ET.fromstring(xml_text).find("TreeNodesModel") if e.tag != "SubTree"}


def compile_and_run(header: str, tmp_path: Path) -> list[str]:
    """Build the header against the BehaviorTree.CPP API stub and run the registration check."""
    (tmp_path / "nodes.hpp").write_text(header, encoding="utf-8")
    binary = tmp_path / "check_nodes"
    subprocess.run(
        ["g++", "-std=c++17", "-Wall", "-Wextra", "-Werror", f"-I{STUB}", f"-I{tmp_path}",
         str(STUB / "check_nodes.cpp"), "-o", str(binary)],
        check=True, capture_output=True, text=True,
    )
    return subprocess.run([str(binary)], check=True, capture_output=True, text=True).stdout.splitlines()


def cases():
    domain = load_cafe_domain()
    task = cafe_task(goal="On(Coffee,Table1) & IsClean_Floor")
    yield "cafe", task, plan(task).tree, domain
    coffee = coffee_task()
    yield "coffee", coffee, plan(coffee).tree, None
    keywords = Task(AtomTable(["delete(a)", "class"]), [GroundAction("new(a)", [], [0, 1], [])], frozenset())
    yield "keywords", keywords, Fallback([Condition([0, 2]), ActionNode(keywords.actions[0])]), None


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("g++") is None, reason="needs g++")
@pytest.mark.parametrize("name", ["cafe", "coffee", "keywords"])
def test_the_node_header_compiles_and_registers_the_xml_node_types(name, tmp_path):
    task, tree, domain = next((t, tr, d) for n, t, tr, d in cases() if n == name)
    xml_text = export_tree(tree, task, "btcpp", domain)
    header = to_btcpp_nodes_header(tree, task, domain)
    lines = compile_and_run(header, tmp_path)
    declared = model(xml_text)
    leaves = {e.tag: e.get("name") for t in ET.fromstring(xml_text).findall("BehaviorTree") for e in t.iter()}
    for node_id, (kind, ports) in declared.items():
        schema = leaves[node_id].split("(")[0]
        args = "".join(f" <{p}>" for p in ports)
        mine = [line for line in lines if line.split(" ")[0] == node_id]
        if kind == "Condition":
            assert mine == [f"{node_id} holds {schema}{args} -> {'SUCCESS' if len(ports) % 2 == 0 else 'FAILURE'}"]
        else:
            assert mine == [
                f"{node_id} start {schema}{args} -> RUNNING",
                f"{node_id} running {schema}{args} -> SUCCESS",
                f"{node_id} start {schema}{args}, halt {schema}{args}",
            ]
    assert len([line for line in lines if not line.startswith("error")]) == sum(
        1 if kind == "Condition" else 3 for kind, _ in declared.values())
    if any(ports for _, ports in declared.values()):
        assert lines[-1].startswith("error node bare: missing input port ")
    if name == "keywords":
        assert "class delete_ final" in header and "class new_ final" in header and "class class_ final" in header


def test_the_header_is_a_format_of_export():
    task = coffee_task()
    header = export_tree(plan(task).tree, task, "btcpp-nodes")
    assert "#include <behaviortree_cpp/bt_factory.h>" in header
    assert "inline void registerNodes(BT::BehaviorTreeFactory& factory, Robot& robot)" in header


# --- the ports form ticked from Python ---------------------------------------------------



def python_nodes(task: Task, xml_text: str, world: dict) -> NodeRegistry:
    """One Python condition and one action class per node type, acting on ``world["state"]``."""
    actions = {a.name: a for a in task.actions}
    nodes = NodeRegistry()

    def ground(schema: str, ports: dict[str, str]) -> str:
        return f"{schema}({','.join(ports.values())})" if ports else schema

    for node_id, (kind, _ports) in model(xml_text).items():
        if kind == "Condition":
            nodes.condition(node_id, lambda schema=node_id, **ports: task.atoms.id(ground(schema, ports)) in world["state"])
            continue

        class Ground(Action):
            schema = node_id

            def on_start(self) -> Status:
                self.action = actions[ground(self.schema, self.ports)]
                if not self.action.applicable(world["state"]):
                    return Status.FAILURE
                self.ticks = 0
                return Status.RUNNING

            def on_running(self) -> Status:
                self.ticks += 1
                if self.ticks < 2:
                    return Status.RUNNING
                world["state"] = self.action.apply(world["state"])
                world["done"].append(self.action.name)
                return Status.SUCCESS

        nodes.action(node_id, Ground)
    return nodes


@needs_behaviortreepy
def test_the_ports_form_ticks_from_python_in_btcpp():
    import behaviortreepy as bt

    task = coffee_task()
    result = plan(task)
    xml_text = export_tree(result.tree, task, "btcpp")
    world = {"state": task.init, "done": []}
    tree = python_nodes(task, xml_text, world).load(xml_text)
    assert tree.tick_while_running(0) == bt.NodeStatus.SUCCESS
    assert world["done"] == result.plan


@needs_behaviortreepy
def test_an_unregistered_node_type_is_named():
    task = coffee_task()
    xml_text = export_tree(plan(task).tree, task, "btcpp")
    nodes = NodeRegistry()
    nodes.condition("On", lambda **ports: False)
    with pytest.raises(ObteaError, match=r"no Python node type registered for .*MoveTo"):
        nodes.load(xml_text)
