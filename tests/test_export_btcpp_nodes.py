"""The ports form runs: the C++ node header compiles and registers every node type with the XML's
ports, and the same XML ticks from Python in BehaviorTree.CPP with one Python node type per
predicate / action schema (NodeRegistry)."""

from __future__ import annotations

import json
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from btcpp_build import compile_against_btcpp, requires_btcpp
from export_helpers import EXAMPLES, coffee_task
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
ROBOT = Path(__file__).resolve().parent / "data" / "btcpp_robot" / "robot.cpp"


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


# --- the domain's node library -----------------------------------------------------------

#: Goals that use different node types (the second alone needs Clean, IsClean, Turn, Active).
DOMAIN_GOALS = ("On(Coffee,Table2)", "IsClean(Floor) & Active(AC) & On(Water,Table1)")


def test_the_domain_header_declares_every_node_type_of_every_tree():
    """Every ports-form tree of the domain uses node types of the domain header, with its
    ports: one compiled library runs them all, whichever goal was planned."""
    from obtea.bt.export.btcpp_nodes import to_btcpp_domain_header

    domain = load_cafe_domain()
    header = to_btcpp_domain_header(domain)
    registered = set(re.findall(r'registerBuilder<nodes::\w+>\("(\w+)"', header))
    ports = {cls: re.findall(r'InputPort<std::string>\("(\w+)"', body)
             for cls, body in re.findall(r"class (\w+) final .*?providedPorts\(\) \{ return \{(.*?)\}; \}", header, re.DOTALL)}
    for goal in DOMAIN_GOALS:
        task = cafe_task(goal=goal)
        declared = model(export_tree(plan(task).tree, task, "btcpp", domain))
        for node_id, (_kind, names) in declared.items():
            assert node_id in registered
            assert ports[node_id] == names
    assert {"On", "Holding", "RobotNear", "IsClean", "Active", "MoveTo", "PutDown", "PickUp", "Make",
            "Clean", "Turn"} <= registered
    assert 'InputPort<std::string>("o", "item")' in header


def test_node_type_ids_do_not_depend_on_the_tree():
    """With a domain, an ID is the domain's, not the first-come one of the tree."""
    from obtea.bt.export.btcpp import NodeTypes

    domain = load_cafe_domain()
    forward, backward = NodeTypes(domain, flat=False), NodeTypes(domain, flat=False)
    names = ["Clean(Floor)", "Turn(AC,On)", "MoveTo(Table1)", "PutDown(Coffee,Table1)"]
    for name in names:
        forward.leaf("Action", name)
    for name in reversed(names):
        backward.leaf("Action", name)
    assert sorted((t.id, t.ports) for t in forward.all()) == sorted((t.id, t.ports) for t in backward.all())


def test_export_writes_the_domain_header_without_a_goal(tmp_path, capsys):
    from test_export_cli import obtea_export

    out = tmp_path / "cafe_nodes.hpp"
    assert obtea_export("--domain", "cafe", "--format", "btcpp-nodes", "--out", str(out)) == 0
    header = out.read_text(encoding="utf-8")
    assert "Every node type of the domain" in header and '"Turn"' in header
    assert obtea_export("--domain", "cafe", "--out", "-", "--format", "btcpp-nodes") == 0
    assert capsys.readouterr().out.endswith(header)
    with pytest.raises(ObteaError, match="--nodes is for --format btcpp-nodes"):
        obtea_export("--domain", "cafe", "--goal", "On(Coffee,Table1)", "--nodes", "tree", "--out", str(tmp_path / "t.xml"))
    with pytest.raises(ObteaError, match="--nodes domain needs --domain"):
        obtea_export("--problem", str(EXAMPLES / "coffee.json"), "--nodes", "domain", "--out", str(out))


def test_the_tree_header_is_still_there_on_request(tmp_path):
    from test_export_cli import obtea_export

    out = tmp_path / "tree_nodes.hpp"
    assert obtea_export("--domain", "cafe", "--goal", "On(Coffee,Table2)", "--nodes", "tree", "--out", str(out)) == 0
    header = out.read_text(encoding="utf-8")
    assert "The node types of one tree" in header and '"Turn"' not in header


@pytest.mark.skipif(shutil.which("g++") is None, reason="needs g++")
@pytest.mark.slow
@pytest.mark.parametrize("name", ["cafe", "blocksworld", "gripper", "kitchen"])
def test_every_domain_header_compiles_and_registers_its_node_types(name, tmp_path):
    """The domain headers of the café and of the PDDL examples (hyphenated names, constants in
    labels) compile with -Werror and register one node type per predicate and schema family."""
    from obtea.bt.export.btcpp import domain_signatures
    from obtea.bt.export.btcpp_nodes import to_btcpp_domain_header
    from obtea.domain import load_domain

    domain = load_cafe_domain() if name == "cafe" else load_domain(EXAMPLES / "pddl" / name / "domain.pddl")
    lines = compile_and_run(to_btcpp_domain_header(domain), tmp_path)
    started = {line.split(" ")[0] for line in lines if " start " in line}
    checked = {line.split(" ")[0] for line in lines if " holds " in line}
    signatures = domain_signatures(domain)
    assert len(checked) == sum(kind == "Condition" for kind, _, _ in signatures)
    assert len(started) == sum(kind == "Action" for kind, _, _ in signatures)


@requires_btcpp
@pytest.mark.slow
def test_one_compiled_program_runs_two_goals_trees(tmp_path):
    """The domain header compiled once (``-Wall -Wextra -Werror``, real BehaviorTree.CPP 4.10)
    runs the trees of two goals that need different node types, to the goal."""
    from test_export_cli import obtea_export

    assert obtea_export("--domain", "cafe", "--format", "btcpp-nodes", "--out", str(tmp_path / "nodes.hpp")) == 0
    binary = tmp_path / "robot"
    compile_against_btcpp(ROBOT, binary, tmp_path)
    domain = load_cafe_domain()
    trees, plans = [], []
    for number, goal in enumerate(DOMAIN_GOALS):
        task = cafe_task(goal=goal)
        result = plan(task)
        trees.append(tmp_path / f"tree{number}.xml")
        trees[-1].write_text(export_tree(result.tree, task, "btcpp", domain), encoding="utf-8")
        plans.append(result.plan)
    atoms = task.atoms
    world = {"state": sorted(atoms.name(a) for a in task.init),
             "actions": {a.name: {"pre": [atoms.literal_text(lit) for lit in a.pre],
                                  "add": [atoms.name(x) for x in a.add], "del": [atoms.name(x) for x in a.delete]}
                         for a in task.actions}}
    (tmp_path / "world.json").write_text(json.dumps(world), encoding="utf-8")
    done = subprocess.run([str(binary), str(tmp_path / "world.json"), *map(str, trees)],
                          capture_output=True, text=True, check=True)
    runs = [json.loads(line) for line in done.stdout.splitlines()]
    assert [run["status"] for run in runs] == ["SUCCESS", "SUCCESS"], runs
    assert [run["done"] for run in runs] == plans
    assert [run["halted"] for run in runs] == [0, 0]
    assert runs[0]["ticks"] == 2 * len(plans[0]) + 1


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


def test_python_node_types_read_their_ports_through_btcpp():
    """One registration per node type, the values read when ticked: a port holding a
    blackboard reference gets the entry's value, as in C++."""
    import behaviortreepy as bt

    seen: list[tuple[str, dict[str, str]]] = []

    class MoveTo(Action):
        def on_start(self) -> Status:
            seen.append(("MoveTo", self.ports))
            return Status.RUNNING

        def on_running(self) -> Status:
            return Status.SUCCESS

    nodes = NodeRegistry()
    nodes.action("MoveTo", MoveTo)
    nodes.condition("On", lambda o, p: seen.append(("On", {"o": o, "p": p})) is None)
    xml_text = """<root BTCPP_format="4" main_tree_to_execute="Main"><BehaviorTree ID="Main"><Sequence>
      <Script code="target:='Table1'"/>
      <On o="Coffee" p="{target}"/><MoveTo x="{target}"/><MoveTo x="Bar"/>
    </Sequence></BehaviorTree>
    <TreeNodesModel><Action ID="MoveTo"><input_port name="x"/></Action>
      <Condition ID="On"><input_port name="o"/><input_port name="p"/></Condition></TreeNodesModel></root>"""
    assert nodes.load(xml_text).tick_while_running(0) == bt.NodeStatus.SUCCESS
    assert seen == [("On", {"o": "Coffee", "p": "Table1"}), ("MoveTo", {"x": "Table1"}), ("MoveTo", {"x": "Bar"})]
