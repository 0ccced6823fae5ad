"""Shared pieces of the export tests: a hand-made café-like tree, random trees, and a
BehaviorTree.CPP driver (via ``behaviortreepy``) that ticks an exported flat XML over a
simulated world, and a checker of the TreeNodesModel rules."""

from __future__ import annotations

import gc
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from hypothesis import strategies as st

from obtea.bt import ActionNode, Condition, Fallback, Inverter, Node, Sequence
from obtea.strips import Action, AtomTable, Task, read_problem

EXAMPLES = Path(__file__).resolve().parent.parent / "examples"


def coffee_task() -> Task:
    return read_problem(EXAMPLES / "coffee.json")


def coffee_tree(task: Task) -> Node:
    """A backward-chained tree for On(Coffee,Table1) over ``examples/coffee.json``, written by hand."""
    actions = {a.name: a for a in task.actions}

    def cond(*texts: str) -> Condition:
        return Condition([task.parse_literal(t) for t in texts])

    def act(name: str) -> ActionNode:
        return ActionNode(actions[name])

    near_station = Fallback([cond("RobotNear(CoffeeStation)"), act("MoveTo(CoffeeStation)")])
    coffee_at_station = Fallback([
        cond("On(Coffee,CoffeeStation)"),
        Sequence([cond("HandEmpty", "~Exists(Coffee)"), near_station, act("MakeCoffee")]),
    ])
    holding = Fallback([
        cond("Holding(Coffee)"),
        Sequence([coffee_at_station, near_station, cond("HandEmpty"), act("PickUp(Coffee)")]),
    ])
    near_table = Fallback([cond("RobotNear(Table1)"), act("MoveTo(Table1)")])
    return Fallback([
        cond("On(Coffee,Table1)"),
        Sequence([holding, near_table, act("PutDown(Coffee,Table1)")]),
    ])


# --- random tasks and trees, for property tests -------------------------------------------

ATOMS = ("A", "B(x)", "C(x,y)", "D(y)", "E")


@st.composite
def random_tasks(draw) -> Task:
    """A small task over five atoms with two to five actions of random effects and costs."""
    table = AtomTable(ATOMS)
    n = len(ATOMS)
    literals = st.integers(0, 2 * n - 1)
    actions = []
    for i in range(draw(st.integers(2, 5))):
        pre = draw(st.frozensets(literals, max_size=2).filter(lambda c: not any(lit ^ 1 in c for lit in c)))
        add = draw(st.frozensets(st.integers(0, n - 1), min_size=1, max_size=2))
        delete = draw(st.frozensets(st.integers(0, n - 1), max_size=2)) - add
        name = draw(st.sampled_from(["Go", "Take", "Put"])) + f"(o{i})" + draw(st.sampled_from(["", "0", "1"]))
        actions.append(Action(name, pre, add, delete, draw(st.integers(0, 9))))
    init = draw(st.frozensets(st.integers(0, n - 1)))
    return Task(table, actions, init)


def random_trees(task: Task, max_leaves: int = 12) -> st.SearchStrategy[Node]:
    n = len(task.atoms)
    condition = st.lists(st.integers(0, 2 * n - 1), min_size=1, max_size=3, unique=True).map(Condition)
    action = st.sampled_from(task.actions).map(ActionNode)
    leaf = st.one_of(condition, condition, action)
    return st.recursive(
        leaf,
        lambda children: st.one_of(
            st.lists(children, min_size=1, max_size=4).map(Fallback),
            st.lists(children, min_size=1, max_size=4).map(Sequence),
            children.map(Inverter),
        ),
        max_leaves=max_leaves,
    )


# --- BehaviorTree.CPP driver ----------------------------------------------------------------


@dataclass
class BtcppRun:
    status: str
    actions: list[str] = field(default_factory=list)
    cost: float = 0.0
    condition_leaf_ticks: int = 0
    steps: int = 0


def run_flat_btcpp(
    xml_text: str, task: Task, halt: bool, step_limit: int = 500, log_path: str | None = None
) -> BtcppRun:
    """Load a flat BehaviorTree.CPP export with behaviortreepy and tick it over a simulated world.

    Every condition ID is a Python callback checking its atom (found through the leaf's
    ``name``); every action ID a stateful action that executes the ground action when its
    preconditions hold (RUNNING) and fails otherwise: obtea's one-action-per-tick reference.
    With ``halt`` (the plain form) the driver halts the tree after each RUNNING tick, so each
    tick starts at the root; the contract form is ticked without halting.
    ``log_path`` (``.btlog``) attaches BehaviorTree.CPP's own FileLogger2 to the run.
    """
    import behaviortreepy as bt

    actions = {a.name: a for a in task.actions}
    root = ET.fromstring(xml_text)
    model = {el.get("ID"): el.tag for el in root.find("TreeNodesModel") if el.tag != "SubTree"}
    ground: dict[str, str] = {}
    for tree_element in root.findall("BehaviorTree"):
        for element in tree_element.iter():
            node_id = element.get("ID") if element.tag in ("Condition", "Action") else element.tag
            if node_id in model:
                assert ground.setdefault(node_id, element.get("name")) == element.get("name")

    run = BtcppRun("RUNNING")
    world = {"state": task.init}
    factory = bt.BehaviorTreeFactory()

    def condition(atom_name: str):
        atom = task.atoms.id(atom_name)

        def tick(_node):
            run.condition_leaf_ticks += 1
            return bt.NodeStatus.SUCCESS if atom in world["state"] else bt.NodeStatus.FAILURE
        return tick

    def action(action_name: str):
        ground_action = actions[action_name]

        def tick(_node):
            if not ground_action.applicable(world["state"]):
                return bt.NodeStatus.FAILURE
            world["state"] = ground_action.apply(world["state"])
            run.actions.append(ground_action.name)
            run.cost += ground_action.cost
            return bt.NodeStatus.RUNNING
        return tick

    for node_id, kind in model.items():
        if kind == "Condition":
            factory.register_simple_condition(node_id, condition(ground[node_id]))
        else:
            tick = action(ground[node_id])
            factory.register_simple_stateful_action(node_id, tick, tick, lambda _node: None)
    tree = factory.create_tree_from_text(xml_text)
    logger = bt.FileLogger(tree, log_path) if log_path else None
    while run.steps < step_limit:
        run.steps += 1
        status = tree.tick_once()
        if status != bt.NodeStatus.RUNNING:
            run.status = "SUCCESS" if status == bt.NodeStatus.SUCCESS else "FAILURE"
            break
        if halt:
            tree.halt_tree()
    if logger is not None:
        # Log the run, not the teardown, and destroy the tree before its logger: the tree sits
        # in a reference cycle, and when the collector freed it after the logger, its halting
        # nodes called back into the freed logger (stray IDLE records in later logs, crashes).
        logger.set_enabled(False)
        del tree
        gc.collect()
        logger.flush()
        del logger  # the file is complete once the logger's writer thread has stopped
    return run


FORBIDDEN = set(" \t\n\r<>&\"'/\\:*?|.")
RESERVED = {"name", "ID", "_autoremap", "_skipIf", "_failureIf", "_successIf", "_while",
            "_onSuccess", "_onFailure", "_onHalted", "_post"}
CONTROLS = {"Fallback", "Sequence", "ReactiveFallback", "ReactiveSequence"}
BUILTIN_LEAVES = {"AlwaysSuccess", "AlwaysFailure", "Script", "ScriptCondition"}
DECORATORS = {"Inverter", "ForceFailure", "KeepRunningUntilFailure", "RetryUntilSuccessful"}


def btcpp_problems(xml_text: str) -> list[str]:
    """What BehaviorTree.CPP or Groot2 would object to in an exported XML (empty when fine).

    Checks the root element; one ``MainTree`` and every other ``<BehaviorTree>`` each with one
    child, every ``<SubTree>`` referring to a tree that exists and is declared as a SubTree in
    the ``TreeNodesModel`` (and every declared or written tree used); known control tags and
    one child per decorator; that every leaf's ID is declared under the same kind with exactly
    the ports the leaf uses; and BehaviorTree.CPP's rules for IDs and port names.
    """
    problems: list[str] = []
    root = ET.fromstring(xml_text)
    if root.tag != "root" or root.get("BTCPP_format") != "4" or root.get("main_tree_to_execute") != "MainTree":
        problems.append(f"bad root element {root.tag} {root.attrib}")
    trees = {t.get("ID"): t for t in root.findall("BehaviorTree")}
    models = root.findall("TreeNodesModel")
    if "MainTree" not in trees or len(trees) != len(root.findall("BehaviorTree")):
        return problems + ["expected a BehaviorTree ID=MainTree and distinct tree IDs"]
    if len(models) != 1:
        return problems + ["expected exactly one TreeNodesModel"]
    declared: dict[str, tuple[str, set[str]]] = {}
    for element in models[0]:
        ports = {p.get("name") for p in element}
        if any(p.tag != "input_port" or p.get("type") != "std::string" for p in element):
            problems.append(f"model {element.get('ID')}: ports must be input_port of type std::string")
        if element.get("ID") in declared:
            problems.append(f"model {element.get('ID')} declared twice")
        declared[element.get("ID")] = (element.tag, ports)
    used: set[str] = set()
    referenced: set[str] = set()
    for tree_id, tree in trees.items():
        if len(tree) != 1:
            problems.append(f"BehaviorTree {tree_id} must have one child")
        for element in tree.iter():
            if element is tree or element.tag in CONTROLS or element.tag in BUILTIN_LEAVES:
                continue
            if element.tag in DECORATORS:
                if len(element) != 1:
                    problems.append(f"{element.tag} must have one child")
                continue
            if element.tag == "SubTree":
                sub = element.get("ID")
                referenced.add(sub)
                used.add(sub)
                if sub not in trees:
                    problems.append(f"SubTree {sub!r} has no BehaviorTree")
                if declared.get(sub, ("?",))[0] != "SubTree":
                    problems.append(f"SubTree {sub!r} is not declared as a SubTree in TreeNodesModel")
                if set(element.attrib) - {"ID", "name"} or len(element):
                    problems.append(f"SubTree {sub!r} has ports or children")
                continue
            tag = element.tag
            node_id = element.get("ID") if tag in ("Condition", "Action") else tag
            kind = tag if tag in ("Condition", "Action") else (declared.get(tag, ("?",))[0])
            if node_id not in declared:
                problems.append(f"leaf {node_id!r} is not declared in TreeNodesModel")
                continue
            used.add(node_id)
            model_kind, ports = declared[node_id]
            if model_kind != kind:
                problems.append(f"leaf {node_id!r} is a {kind} but declared as {model_kind}")
            attributes = set(element.attrib) - RESERVED  # the failure policy's scripts are no ports
            if attributes != ports:
                problems.append(f"leaf {node_id!r} uses ports {sorted(attributes)}, declared {sorted(ports)}")
            if len(element):
                problems.append(f"leaf {node_id!r} has children")
    problems += duplicate_subtree_paths(trees)
    for tree_id in trees:
        if tree_id != "MainTree" and tree_id not in referenced:
            problems.append(f"BehaviorTree {tree_id!r} is never used")
    for node_id, (_kind, ports) in declared.items():
        if FORBIDDEN & set(node_id):
            problems.append(f"ID {node_id!r} has a forbidden character")
        for port in ports:
            if FORBIDDEN & set(port) or port[0].isdigit() or port in RESERVED:
                problems.append(f"port {port!r} of {node_id!r} is not allowed")
        if node_id not in used:
            problems.append(f"model {node_id!r} is declared but not used")
    return problems


def duplicate_subtree_paths(trees: dict[str, ET.Element], main: str = "MainTree") -> list[str]:
    """The sub-tree instance paths that occur twice, which BehaviorTree.CPP 4.8.4+ refuses.

    An instance's path is its parent instance's path, ``/``, and its ``name`` (an unnamed
    ``<SubTree>`` gets ``ID::uid``, unique by construction, so it is never a duplicate).
    """
    seen: set[str] = set()
    problems: list[str] = []
    pending = [(main, "")]
    while pending:
        tree_id, path = pending.pop()
        if tree_id not in trees or len(seen) > 10_000:
            continue
        for element in trees[tree_id].iter("SubTree"):
            name = element.get("name") or f"{element.get('ID')}::{id(element)}"
            child = f"{path}/{name}" if path else name
            if child in seen:
                problems.append(f"duplicate SubTree path {child!r}")
            seen.add(child)
            pending.append((element.get("ID"), child))
    return problems


def planned_trees(seeds: range, starts: int = 3):
    """(task, tree, start state) for planner trees of the random tasks of ``random_tasks.py``.

    Besides the initial state, each tree is also started from a few other states, where its
    reactive fallbacks take other branches.
    """
    import random

    from obtea.errors import UnreachableGoalError
    from obtea.planning import plan
    from random_tasks import all_states, random_task

    for seed in seeds:
        task = random_task(seed)
        try:
            result = plan(task)
        except UnreachableGoalError:
            continue
        others = random.Random(seed).sample(all_states(task), starts)
        for state in [task.init, *others]:
            yield task, result.tree, state
