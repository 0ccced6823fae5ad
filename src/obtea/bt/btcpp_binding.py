"""Ticking BehaviorTree.CPP XML in BehaviorTree.CPP itself, from Python (``behaviortreepy``).

``behaviortreepy`` registers simple nodes without ports, and BehaviorTree.CPP refuses a leaf
whose XML passes ports its registration does not declare ("a port with name [o] is found in
the XML but not in the providedPorts()"). :func:`load_tree` therefore binds every custom
leaf *element* to its own callbacks: it gives each leaf a private node type, drops the port
attributes from the text it hands to BehaviorTree.CPP, and calls back with the leaf (node
type and port values) it stands for. Control nodes, decorators, sub-trees and built-in
leaves are BehaviorTree.CPP's own, so the tree ticks with BehaviorTree.CPP's semantics.

:class:`NodeRegistry` is the ports form's Python registration, the counterpart of the C++
header ``obtea export --format btcpp-nodes`` writes: one condition function and one action
class per node type (predicate / action schema), registered once under the node type's ID
and called with the ports' values as keyword arguments. The values travel through
BehaviorTree.CPP: since ``behaviortreepy`` cannot declare ports on a Python node, each leaf
with ports is loaded as an unnamed ``<SubTree>`` that passes them as literal values —
BehaviorTree.CPP's own sub-tree remapping, ``<SubTree ID="..." item="Coffee"/>`` — to a
sub-tree holding the bare leaf, and the node reads them from its blackboard when ticked.
"""

from __future__ import annotations

import copy
import xml.etree.ElementTree as ET
from collections.abc import Callable
from typing import Any, Protocol

from ..errors import ObteaError
from .btcpp_xml import BtcppDocument, Leaf, read_btcpp, subtree_cycle
from .runtime import Status

#: A leaf's attributes BehaviorTree.CPP evaluates itself (the failure policy's counters).
SCRIPT_ATTRIBUTES = frozenset({"_skipIf", "_failureIf", "_successIf", "_while",
                               "_onSuccess", "_onFailure", "_onHalted", "_post"})


class Job(Protocol):
    """What an action leaf runs: ``start`` then ``running`` each tick until not RUNNING; ``halt``."""

    def start(self) -> Status: ...

    def running(self) -> Status: ...

    def halt(self) -> None: ...


#: For a leaf: the condition it checks (a function of no arguments), or None for an action.
ConditionFor = Callable[[Leaf], Callable[[], bool] | None]
#: For an action leaf: a factory of the job one execution of it runs.
ActionFor = Callable[[Leaf], Callable[[], Job]]


class LoadedTree:
    """A ``behaviortreepy`` tree together with the factory that built it.

    The tree's nodes keep pointers into the factory's registrations (BehaviorTree.CPP reads
    them to name a node in an error, such as a missing ``num_cycles`` port of ``Repeat``),
    so a factory freed before its tree makes such an error read freed memory and crash the
    process. Everything else (``tick_once``, ``tick_while_running``, ``halt_tree``, ...) is
    the tree's own.
    """

    def __init__(self, tree: Any, factory: Any):
        self.tree = tree
        self.factory = factory

    def __getattr__(self, name: str) -> Any:
        return getattr(self.tree, name)


def load_tree(document: BtcppDocument | str, condition_for: ConditionFor, action_for: ActionFor) -> LoadedTree:
    """A ``behaviortreepy`` tree of the document, each custom leaf bound through the callbacks.

    ``condition_for(leaf)`` returns the leaf's check when it is a condition (a leaf of kind
    ``?`` is asked too), ``None`` when it is an action; ``action_for(leaf)`` then returns a
    factory of :class:`Job`; one job runs per start of the node. BehaviorTree.CPP's own
    refusal to build the tree is an :class:`ObteaError`, and so is a sub-tree that includes
    itself (BehaviorTree.CPP would crash on it).
    """
    import behaviortreepy as bt

    if isinstance(document, str):
        document = read_btcpp(document)
    cycle = subtree_cycle(document)
    if cycle is not None:  # BehaviorTree.CPP would recurse until the process crashes
        raise ObteaError(f"BehaviorTree.CPP cannot build the tree: the sub-trees {' -> '.join(cycle[1])} include themselves")
    status = {Status.SUCCESS: bt.NodeStatus.SUCCESS, Status.FAILURE: bt.NodeStatus.FAILURE,
              Status.RUNNING: bt.NodeStatus.RUNNING}
    factory = bt.BehaviorTreeFactory()
    root, copies = _working_copy(document)
    for number, leaf in enumerate(document.leaves):
        element = copies[id(leaf.element)]
        node_id = f"obtea_leaf_{number}"
        element.tag = node_id
        scripts = {key: value for key, value in element.attrib.items() if key in SCRIPT_ATTRIBUTES}
        element.attrib.clear()
        element.set("name", leaf.name or leaf.label)
        element.attrib.update(scripts)  # the leaf's pre- and post-condition scripts stay BehaviorTree.CPP's
        check = condition_for(leaf)
        if check is not None:
            factory.register_simple_condition(
                node_id, lambda _node, check=check: bt.NodeStatus.SUCCESS if check() else bt.NodeStatus.FAILURE)
            continue
        make_job = action_for(leaf)
        jobs: list[Job] = []

        def start(_node, make_job=make_job, jobs=jobs):
            jobs[:] = [make_job()]
            return status[jobs[0].start()]

        def running(_node, jobs=jobs):
            return status[jobs[0].running()]

        def halted(_node, jobs=jobs):
            if jobs:
                jobs[0].halt()

        factory.register_simple_stateful_action(node_id, start, running, halted)
    text = ET.tostring(root, encoding="unicode")
    try:
        return LoadedTree(factory.create_tree_from_text(text), factory)
    except RuntimeError as err:
        raise ObteaError(f"BehaviorTree.CPP refuses the tree: {btcpp_message(err)}") from None


def btcpp_message(err: Exception) -> str:
    """BehaviorTree.CPP's message on one line (its script errors draw a caret over several)."""
    return " ".join(str(err).split())


class Action:
    """Base class of a Python action node type of :class:`NodeRegistry`.

    An instance is made per start with the leaf's ports as keyword arguments; ``on_start``
    and ``on_running`` return a :class:`~obtea.bt.Status`, ``on_halted`` stops the motion.
    """

    def __init__(self, **ports: str):
        self.ports = ports

    def on_start(self) -> Status:
        return self.on_running()

    def on_running(self) -> Status:
        raise NotImplementedError

    def on_halted(self) -> None:
        """Stop the action; the default does nothing."""


class NodeRegistry:
    """Python node types for the ports form: conditions are functions, actions classes.

    ``nodes.condition("On", lambda o, p: ...)`` and ``nodes.action("PickUp", PickUp)`` (a
    subclass of :class:`Action`) register node types by ID; ``nodes.load(xml_text)`` returns
    the ``behaviortreepy`` tree, to tick with ``tick_while_running()`` (docs/EXPORTS.md).
    """

    def __init__(self) -> None:
        self.conditions: dict[str, Callable[..., bool]] = {}
        self.actions: dict[str, type[Action]] = {}

    def condition(self, node_id: str, check: Callable[..., bool]) -> None:
        self.conditions[node_id] = check

    def action(self, node_id: str, action: type[Action]) -> None:
        self.actions[node_id] = action

    def load(self, xml_text: str, source: str = "<xml>") -> LoadedTree:
        """The tree of ``xml_text``; a leaf of an unregistered node type is an :class:`ObteaError`."""
        import behaviortreepy as bt

        document = read_btcpp(xml_text, source)
        missing = sorted({leaf.id for leaf in document.leaves} - set(self.conditions) - set(self.actions))
        if missing:
            raise ObteaError(f"{source}: no Python node type registered for {', '.join(missing)}")
        cycle = subtree_cycle(document)
        if cycle is not None:
            raise ObteaError(f"BehaviorTree.CPP cannot build the tree: the sub-trees {' -> '.join(cycle[1])} include themselves")
        ports = _port_names(document)
        factory = bt.BehaviorTreeFactory()
        for node_id in sorted({leaf.id for leaf in document.leaves}):
            read = _port_reader(ports.get(node_id, ()))
            if node_id in self.conditions:
                factory.register_simple_condition(node_id, _condition_callback(self.conditions[node_id], read, bt))
            else:
                factory.register_simple_stateful_action(node_id, *_action_callbacks(self.actions[node_id], read, bt))
        text = ET.tostring(_ports_through_subtrees(document), encoding="unicode")
        try:
            return LoadedTree(factory.create_tree_from_text(text), factory)
        except RuntimeError as err:
            raise ObteaError(f"BehaviorTree.CPP refuses the tree: {btcpp_message(err)}") from None


#: The ID prefix of the sub-trees that carry one leaf's port values.
PORTS_TREE = "obtea_ports_"


def _port_names(document: BtcppDocument) -> dict[str, tuple[str, ...]]:
    """Each node type's ports: as the ``<TreeNodesModel>`` declares them, else as its leaves use them."""
    names: dict[str, tuple[str, ...]] = {}
    for models in document.root.findall("TreeNodesModel"):
        for entry in models:
            if entry.tag in ("Condition", "Action"):
                names[entry.get("ID") or ""] = tuple(port.get("name") or "" for port in entry)
    for leaf in document.leaves:
        if leaf.id not in names:
            names[leaf.id] = tuple(leaf.ports)
    return names


def _working_copy(document: BtcppDocument) -> tuple[ET.Element, dict[int, ET.Element]]:
    """A copy of the document's XML to rewrite for the binding, without its node models, and
    each original element's twin in it (by ``id``)."""
    root = copy.deepcopy(document.root)
    copies = {id(original): twin for original, twin in zip(document.root.iter(), root.iter())}
    for models in root.findall("TreeNodesModel"):
        root.remove(models)
    return root, copies


def _ports_through_subtrees(document: BtcppDocument) -> ET.Element:
    """The document's XML with every leaf that has ports replaced by an unnamed ``<SubTree>``
    passing them (as literal values) to a sub-tree of its own holding the bare leaf."""
    root, copies = _working_copy(document)
    for number, leaf in enumerate(document.leaves):
        element = copies[id(leaf.element)]
        bare = ET.Element(leaf.id, {"name": leaf.name or leaf.id})
        if not leaf.ports:
            element.tag, element.attrib = bare.tag, bare.attrib
            continue
        tree_id = f"{PORTS_TREE}{number}"
        element.tag, element.attrib = "SubTree", {"ID": tree_id, **leaf.ports}
        ET.SubElement(root, "BehaviorTree", {"ID": tree_id}).append(bare)
    return root


def _port_reader(names: tuple[str, ...]) -> Callable[[Any], dict[str, str]]:
    """Reads a node's port values from the blackboard its ``<SubTree>`` filled."""
    def read(node: Any) -> dict[str, str]:
        if not names:
            return {}
        blackboard = node.config().blackboard
        return {name: blackboard.get_string(name) for name in names}
    return read


def _condition_callback(check: Callable[..., bool], read: Callable[[Any], dict[str, str]], bt: Any) -> Callable[[Any], Any]:
    def tick(node: Any) -> Any:
        return bt.NodeStatus.SUCCESS if check(**read(node)) else bt.NodeStatus.FAILURE
    return tick


def _action_callbacks(cls: type[Action], read: Callable[[Any], dict[str, str]], bt: Any) -> tuple[Callable, ...]:
    """``on_start``, ``on_running``, ``on_halted`` of a node type: one :class:`Action` per start
    of each node (by its uid), made with the port values the node reads then."""
    status = {Status.SUCCESS: bt.NodeStatus.SUCCESS, Status.FAILURE: bt.NodeStatus.FAILURE,
              Status.RUNNING: bt.NodeStatus.RUNNING}
    running: dict[int, Action] = {}

    def start(node: Any) -> Any:
        action = running[node.uid()] = cls(**read(node))
        return status[action.on_start()]

    def resume(node: Any) -> Any:
        return status[running[node.uid()].on_running()]

    def halted(node: Any) -> None:
        action = running.pop(node.uid(), None)
        if action is not None:
            action.on_halted()

    return start, resume, halted
