"""BehaviorTree.CPP v4 XML, the format Groot2 opens and a C++ robot program loads.

Two forms:

* **ports** (the default): one node type per predicate and per action schema, whose
  arguments are input ports —
  ``<Condition ID="On" obj="Coffee" place="Table1" name="On(Coffee,Table1)"/>`` — with port
  names taken from the domain's parameter names (``arg0, arg1, ...`` without a domain);
* **flat**: one node type per ground atom and per ground action, without ports —
  ``<Condition ID="On_Coffee_Table1" name="On(Coffee,Table1)"/>`` — for quick loading with
  simple callbacks (the Python binding ``behaviortreepy`` registers exactly such nodes).

Either way a ``<TreeNodesModel>`` declares every custom node type with its ports, which is
how Groot2 and BehaviorTree.CPP's XML checker learn them. A conjunction condition becomes a
``Sequence`` of one-literal conditions, a negative literal an ``Inverter`` around the
positive condition, so each literal is one leaf and the leaves ticked equal obtea's
``literal_checks``.

Control nodes: obtea's memory-less Fallback and Sequence are written as ``Fallback`` and
``Sequence``; ticked from the root on every tick (a driver halts the tree between ticks, as
obtea's runtime does) they behave exactly like obtea's. With ``reactive=True`` they are
written as ``ReactiveFallback`` / ``ReactiveSequence``, which re-check every condition on
each tick by themselves while an action keeps RUNNING — what a robot whose actions take
several ticks needs. BehaviorTree.CPP 4 rejects explicit ``<Condition ID=...>`` tags directly
under a ``ReactiveSequence`` ("Unknown node type: Condition"), so the reactive form writes
leaves in the equivalent compact form ``<On obj="Coffee" .../>``.
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ...strips import Task
from ..nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence
from .names import identifier, split_ground_name, unique

if TYPE_CHECKING:
    from ...domain.model import Domain

log = logging.getLogger(__name__)

#: Node IDs BehaviorTree.CPP 4 registers itself; custom node types must not reuse them.
BUILTIN_IDS = frozenset({
    "AlwaysFailure", "AlwaysSuccess", "Delay", "Fallback", "ForceFailure", "ForceSuccess",
    "IfThenElse", "Inverter", "KeepRunningUntilFailure", "LoopBool", "LoopDouble", "LoopInt",
    "LoopString", "Parallel", "ParallelAll", "Precondition", "ReactiveFallback",
    "ReactiveSequence", "Repeat", "RetryUntilSuccessful", "RunOnce", "Script",
    "ScriptCondition", "Sequence", "SequenceWithMemory", "SetBlackboard", "Sleep", "SubTree",
    "Switch2", "Switch3", "Switch4", "Switch5", "Switch6", "Timeout", "TryCatch",
    "UnsetBlackboard", "WasEntryUpdated", "WhileDoElse", "SkipUnlessUpdated", "WaitValueUpdate",
})

#: Element names of the XML format itself, which a compact leaf tag must not be either.
XML_TAGS = frozenset({
    "root", "BehaviorTree", "TreeNodesModel", "Action", "Condition", "Control", "Decorator",
    "input_port", "output_port", "inout_port",
})

#: Attributes BehaviorTree.CPP gives a meaning of its own; they cannot be port names.
RESERVED_ATTRIBUTES = frozenset({
    "name", "ID", "_autoremap", "_skipIf", "_failureIf", "_successIf", "_while",
    "_onSuccess", "_onFailure", "_onHalted", "_post",
})

MAIN_TREE = "MainTree"


@dataclass(frozen=True)
class NodeType:
    """A custom node type of the model: ``Condition`` or ``Action``, its ID, its port names."""

    kind: str
    id: str
    ports: tuple[str, ...] = ()


class _NodeTypes:
    """Assigns each predicate / action schema (or each ground name, when flat) a unique ID."""

    def __init__(self, domain: Domain | None, flat: bool):
        self.domain = domain
        self.flat = flat
        self.taken: set[str] = set(BUILTIN_IDS | XML_TAGS)
        self.by_key: dict[tuple, NodeType] = {}

    def leaf(self, kind: str, ground: str) -> tuple[NodeType, dict[str, str]]:
        """The node type of a ground atom (kind ``Condition``) or action, and its port values."""
        if self.flat:
            key: tuple = (kind, ground)
            if key not in self.by_key:
                self.by_key[key] = NodeType(kind, unique(identifier(ground), self.taken))
            return self.by_key[key], {}
        name = split_ground_name(ground)
        key = (kind, name.schema, len(name.args))
        if key not in self.by_key:
            ports = _port_names(self._parameter_names(kind, name.schema, len(name.args)), len(name.args))
            self.by_key[key] = NodeType(kind, unique(identifier(name.schema), self.taken), ports)
        node_type = self.by_key[key]
        return node_type, dict(zip(node_type.ports, name.args))

    def _parameter_names(self, kind: str, schema: str, arity: int) -> list[str | None]:
        """For each argument position, the domain's parameter name there (``None``: unknown).

        A condition's names are its predicate's parameters. A ground action is printed with
        its schema's label (``Make(?x)``, ``Turn(?a,On)``) or ``name(params)``; every schema of
        the printed family and arity is consulted, and a position keeps a name when the schemas
        with a parameter there all call it the same (a constant in a label, like ``On`` in
        ``Turn(?a,On)``, names nothing).
        """
        unknown: list[str | None] = [None] * arity
        if self.domain is None:
            return unknown
        if kind == "Condition":
            predicate = self.domain.predicates.get(schema)
            if predicate is None or predicate.arity != arity:
                log.debug("predicate %s/%d is not in domain %s; ports are named argN", schema, arity, self.domain.name)
                return unknown
            return [p.name for p in predicate.parameters]
        candidates: list[set[str]] = [set() for _ in range(arity)]
        for action_schema in self.domain.actions:
            if action_schema.family != schema:
                continue
            label = action_schema.label
            parameters = {p.name for p in action_schema.parameters}
            args = (
                [arg.strip() for arg in label.partition("(")[2].rstrip(")").split(",") if arg.strip()]
                if label is not None
                else [p.name for p in action_schema.parameters]
            )
            if len(args) == arity:
                for position, arg in enumerate(args):
                    if arg in parameters:
                        candidates[position].add(arg)
        return [next(iter(names)) if len(names) == 1 else None for names in candidates]

    def all(self) -> list[NodeType]:
        return list(self.by_key.values())


def _port_names(parameters: list[str | None], arity: int) -> tuple[str, ...]:
    """Valid, distinct port names: the parameters' names (without ``?``), else ``argN``."""
    taken: set[str] = set()
    names = []
    for position, text in enumerate(parameters):
        name = identifier(text.lstrip("?")) if text else f"arg{position}"
        if name.startswith("_"):  # a name starting with a digit; ports may not
            name = f"arg{name}"
        if name in RESERVED_ATTRIBUTES:
            name = f"{name}_arg"
        names.append(unique(name, taken))
    return tuple(names)


def to_btcpp_xml(
    tree: Node, task: Task, domain: Domain | None = None, *, flat: bool = False, reactive: bool = False
) -> str:
    """The BehaviorTree.CPP v4 XML of ``tree`` (see the module docstring for the forms)."""
    types = _NodeTypes(domain, flat)
    root = ET.Element("root", {"BTCPP_format": "4", "main_tree_to_execute": MAIN_TREE})
    main = ET.SubElement(root, "BehaviorTree", {"ID": MAIN_TREE})
    _Writer(task, types, reactive).write(tree, main)
    model = ET.SubElement(root, "TreeNodesModel")
    for node_type in types.all():
        declared = ET.SubElement(model, node_type.kind, {"ID": node_type.id})
        for port in node_type.ports:
            ET.SubElement(declared, "input_port", {"name": port, "type": "std::string"})
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


class _Writer:
    """Turns obtea nodes into XML elements under a parent element."""

    def __init__(self, task: Task, types: _NodeTypes, reactive: bool):
        self.task = task
        self.types = types
        self.reactive = reactive

    def write(self, node: Node, parent: ET.Element) -> None:
        if isinstance(node, Condition):
            self._condition(node.literals, parent)
        elif isinstance(node, ActionNode):
            self._leaf("Action", node.action.name, parent)
        elif isinstance(node, Inverter):
            self.write(node.child, ET.SubElement(parent, "Inverter"))
        elif isinstance(node, (Fallback, Sequence)):
            fallback = isinstance(node, Fallback)
            if not node.children:  # an empty fallback fails, an empty sequence succeeds
                ET.SubElement(parent, "AlwaysFailure" if fallback else "AlwaysSuccess")
                return
            tag = ("Reactive" if self.reactive else "") + ("Fallback" if fallback else "Sequence")
            element = ET.SubElement(parent, tag)
            for child in node.children:
                self.write(child, element)
        else:
            raise TypeError(f"not a behavior-tree node: {node!r}")

    def _condition(self, literals: tuple[int, ...], parent: ET.Element) -> None:
        if not literals:
            ET.SubElement(parent, "AlwaysSuccess", {"name": "true"})
            return
        if len(literals) > 1:
            texts = [self.task.atoms.literal_text(lit) for lit in literals]
            # Conditions never return RUNNING, so a plain Sequence is reactive enough here.
            parent = ET.SubElement(parent, "Sequence", {"name": " & ".join(texts)})
        for lit in literals:
            target = ET.SubElement(parent, "Inverter") if lit & 1 else parent
            self._leaf("Condition", self.task.atoms.name(lit >> 1), target)

    def _leaf(self, kind: str, ground: str, parent: ET.Element) -> None:
        node_type, ports = self.types.leaf(kind, ground)
        if self.reactive:
            element = ET.SubElement(parent, node_type.id)
        else:
            element = ET.SubElement(parent, kind, {"ID": node_type.id})
        element.attrib.update(ports)
        element.set("name", ground)
