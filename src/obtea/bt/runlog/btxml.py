"""The tree as BehaviorTree.CPP shows it in its logs: every node with a ``_uid``, sub-trees
expanded, and a one-tick simulator of the BehaviorTree.CPP built-in nodes over that XML.

BehaviorTree.CPP's ``FileLogger2`` embeds ``WriteTreeToXML(tree, add_metadata=true)``: one
``<BehaviorTree ID=... _fullpath=...>`` per *instance* of a tree (the main tree has the path
``""``, a ``<SubTree ID="X"/>`` without a name the path ``X::<uid>``), every node in the
compact form (``<Sequence name="Sequence" _uid="3">``, ``<On name="On(Coffee,Table1)"
obj="Coffee" .../>``) numbered 1, 2, ... in creation order — depth first, a sub-tree's nodes
right after its ``SubTree`` node. :func:`runtime_xml` rebuilds exactly that from any XML the
exporter writes, so the uids are the ones BehaviorTree.CPP itself would give.

:class:`TickSimulator` then ticks that XML the way BehaviorTree.CPP does — a control node
turns RUNNING when entered and, when it finishes, resets its children to IDLE before taking
its own status, and a reactive one whose child is RUNNING resets the other children at once;
the root is reset after a finished tick, and the whole tree is halted after
a RUNNING one (obtea's runtime starts every tick from an idle tree, DESIGN §6) — and records
every status change, which is what ``FileLogger2`` writes.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import dataclass
from enum import IntEnum

from ...errors import ObteaError
from ..export.btcpp_failures import GATE_NAME, INIT_NAME

EXPLICIT_TAGS = frozenset({"Action", "Condition", "Control", "Decorator", "SubTree"})

CONTROLS = frozenset({"Sequence", "SequenceWithMemory", "ReactiveSequence", "Fallback", "ReactiveFallback"})
DECORATORS = frozenset({"Inverter", "ForceSuccess", "ForceFailure", "RetryUntilSuccessful",
                        "KeepRunningUntilFailure", "Repeat", "SubTree"})
CONSTANT_LEAVES = {"AlwaysSuccess": "SUCCESS", "AlwaysFailure": "FAILURE",
                   # the failure policy's two script leaves (export.btcpp_failures), by name
                   # only: obtea's runs never fail an action, so none is ever given up on
                   "Script": "SUCCESS", "ScriptCondition": "SUCCESS"}
#: The only name each script leaf may have here.
POLICY_SCRIPTS = {"Script": INIT_NAME, "ScriptCondition": GATE_NAME}


class BtStatus(IntEnum):
    """BehaviorTree.CPP's ``NodeStatus`` values, as ``FileLogger2`` stores them."""

    IDLE = 0
    RUNNING = 1
    SUCCESS = 2
    FAILURE = 3
    SKIPPED = 4


@dataclass
class BtNode:
    """One node of the runtime tree: its registration ID, kind, name, uid and children."""

    element: ET.Element
    type_id: str
    kind: str  # Condition, Action, Control, Decorator, SubTree or Leaf (AlwaysSuccess/Failure)
    name: str
    uid: int
    children: list[BtNode]


def runtime_xml(xml_text: str) -> tuple[ET.Element, BtNode]:
    """The log's XML (``<root BTCPP_format="4">``, tree instances, the original TreeNodesModel)
    and the root of the node tree it describes; errors name what BehaviorTree.CPP would reject."""
    try:
        source = ET.fromstring(xml_text)
    except ET.ParseError as err:
        raise ObteaError(f"the BehaviorTree.CPP XML does not parse: {err}") from None
    trees = {tree.get("ID"): tree for tree in source.findall("BehaviorTree")}
    if not trees:
        raise ObteaError("the BehaviorTree.CPP XML has no <BehaviorTree>")
    main_id = source.get("main_tree_to_execute") or next(iter(trees))
    model = source.find("TreeNodesModel")
    kinds = {el.get("ID"): el.tag for el in model} if model is not None else {}
    out = ET.Element("root", {"BTCPP_format": "4"})
    counter = iter(range(1, 1 << 16))
    instances: list[ET.Element] = []  # one <BehaviorTree> per tree instance, in creation order

    def instance(tree_id: str, path: str) -> BtNode:
        tree = trees.get(tree_id)
        if tree is None or len(tree) != 1:
            raise ObteaError(f"the BehaviorTree.CPP XML has no tree {tree_id!r} with exactly one root node")
        holder = ET.Element("BehaviorTree", {"ID": tree_id, "_fullpath": path})
        instances.append(holder)
        return node(tree[0], holder, path)

    def node(element: ET.Element, parent: ET.Element, tree_path: str) -> BtNode:
        tag = element.tag
        type_id = element.get("ID", "") if tag in EXPLICIT_TAGS else tag
        if not type_id:
            raise ObteaError(f"<{tag}> needs an ID attribute")
        try:
            uid = next(counter)
        except StopIteration:
            raise ObteaError("the tree has more than 65535 nodes; a .btlog cannot number them") from None
        name = element.get("name") or type_id
        prefix = f"{tree_path}/" if tree_path else ""
        if tag == "SubTree":
            # BehaviorTree.CPP appends ``::uid`` to a path whose name is just the type ID
            attrs = {"ID": type_id, "_fullpath": prefix + (name if name != type_id else f"{type_id}::{uid}"),
                     "_uid": str(uid)}
            kind = "SubTree"
        else:
            attrs = {"name": name, "_uid": str(uid)}
            kind = _kind(tag, type_id, kinds)
            if type_id in POLICY_SCRIPTS and name != POLICY_SCRIPTS[type_id]:
                raise ObteaError(f"cannot replay <{type_id} name={name!r}>: obtea replays only the failure "
                                 f"policy's {type_id} ({POLICY_SCRIPTS[type_id]!r})")
        attrs.update((k, v) for k, v in element.attrib.items() if k not in ("ID", "name"))
        written = ET.SubElement(parent, "SubTree" if tag == "SubTree" else type_id, attrs)
        result = BtNode(written, type_id, kind, name, uid, [])
        if kind == "SubTree":
            result.children.append(instance(type_id, prefix + (element.get("name") or f"{type_id}::{uid}")))
        else:
            result.children.extend(node(child, written, tree_path) for child in element)
        return result

    root = instance(main_id, "")
    out.extend(instances)
    if model is not None:
        out.append(model)
    ET.indent(out, space="    ")
    return out, root


def _kind(tag: str, type_id: str, kinds: dict[str, str]) -> str:
    if type_id in CONTROLS:
        return "Control"
    if type_id in DECORATORS:
        return "Decorator"
    if type_id in CONSTANT_LEAVES:
        return "Leaf"
    if tag in ("Action", "Condition"):
        return tag
    if type_id in kinds and kinds[type_id] in ("Action", "Condition"):
        return kinds[type_id]
    raise ObteaError(f"cannot replay <{tag}>: not a node obtea knows how to tick (Sequence, Fallback, their "
                     f"reactive forms, Inverter, ForceSuccess/Failure, RetryUntilSuccessful, "
                     f"KeepRunningUntilFailure, Repeat, SubTree, or a declared Condition/Action)")


Leaf = Callable[[BtNode], BtStatus]


class TickSimulator:
    """Ticks a :class:`BtNode` tree like BehaviorTree.CPP and records every status change.

    ``leaf(node)`` gives a Condition's or Action's status for the tick (an action that starts
    returns RUNNING). ``changes`` collects ``(uid, status)`` in the order BehaviorTree.CPP's
    status-change loggers see them.
    """

    def __init__(self, root: BtNode, leaf: Leaf):
        self.root = root
        self.leaf = leaf
        self.status: dict[int, BtStatus] = {}
        self.changes: list[tuple[int, BtStatus]] = []

    def tick_once(self) -> BtStatus:
        """One tick of the root, then the reset (finished) or halt (RUNNING) that follows it."""
        status = self._tick(self.root)
        if status is BtStatus.RUNNING:
            self._halt(self.root)
        else:
            self._set(self.root, BtStatus.IDLE)
        return status

    def _set(self, node: BtNode, status: BtStatus) -> None:
        if self.status.get(node.uid, BtStatus.IDLE) is not status:
            self.status[node.uid] = status
            self.changes.append((node.uid, status))

    def _reset_children(self, node: BtNode, but: BtNode | None = None) -> None:
        for child in node.children:
            if child is but:
                continue
            if self.status.get(child.uid, BtStatus.IDLE) is BtStatus.RUNNING:
                self._halt(child)
            self._set(child, BtStatus.IDLE)

    def _halt(self, node: BtNode) -> None:
        self._reset_children(node)
        self._set(node, BtStatus.IDLE)

    def _tick(self, node: BtNode) -> BtStatus:
        kind = node.kind
        if kind in ("Condition", "Action"):
            status = self.leaf(node)
        elif kind == "Leaf":
            status = BtStatus[CONSTANT_LEAVES[node.type_id]]
        elif kind == "Control":
            self._set(node, BtStatus.RUNNING)
            status = self._control(node)
        else:
            self._set(node, BtStatus.RUNNING)
            status = self._decorator(node)
        self._set(node, status)
        return status

    def _control(self, node: BtNode) -> BtStatus:
        fallback = "Fallback" in node.type_id
        go_on = BtStatus.FAILURE if fallback else BtStatus.SUCCESS
        for child in node.children:
            status = self._tick(child)
            if status is BtStatus.RUNNING:
                if node.type_id.startswith("Reactive"):  # the other children are reset at once
                    self._reset_children(node, but=child)
                return status
            if status is not go_on:
                self._reset_children(node)
                return status
        self._reset_children(node)
        return go_on

    def _decorator(self, node: BtNode) -> BtStatus:
        if len(node.children) != 1:
            raise ObteaError(f"<{node.type_id}> (uid {node.uid}) must have exactly one child")
        child = node.children[0]
        kind = node.type_id
        attempts = _count(node, "num_attempts" if kind == "RetryUntilSuccessful" else "num_cycles")
        done = 0
        while True:
            status = self._tick(child)
            if status is BtStatus.RUNNING:
                return status
            self._reset_children(node)
            done += 1
            if kind == "Inverter":
                return BtStatus.FAILURE if status is BtStatus.SUCCESS else BtStatus.SUCCESS
            if kind == "ForceSuccess":
                return BtStatus.SUCCESS
            if kind == "ForceFailure":
                return BtStatus.FAILURE
            if kind == "KeepRunningUntilFailure":
                return BtStatus.RUNNING if status is BtStatus.SUCCESS else status
            repeat_on = BtStatus.FAILURE if kind == "RetryUntilSuccessful" else BtStatus.SUCCESS
            if kind == "SubTree" or status is not repeat_on:
                return status
            if attempts < 0:  # forever: the state cannot change within a tick, so wait for the next
                return BtStatus.RUNNING
            if done >= attempts:
                return status


def _count(node: BtNode, port: str) -> int:
    text = node.element.get(port, "1")
    try:
        return int(text)
    except ValueError:
        raise ObteaError(f"<{node.type_id}> (uid {node.uid}): {port}={text!r} is not a number") from None
