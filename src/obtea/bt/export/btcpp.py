"""BehaviorTree.CPP v4 XML, the format Groot2 opens and a C++ robot program loads.

Leaf naming, two forms:

* **ports** (the default): one node type per predicate and per action schema, whose
  arguments are input ports — ``<On obj="Coffee" place="Table1" name="On(Coffee,Table1)"/>``
  — with port names taken from the domain's parameter names (``arg0, arg1, ...`` without a
  domain);
* **flat**: one node type per ground atom and per ground action, without ports —
  ``<On_Coffee_Table1 name="On(Coffee,Table1)"/>`` — for quick loading with simple callbacks.

Either way a ``<TreeNodesModel>`` declares every custom node type with its ports and every
sub-tree, which is how Groot2 and BehaviorTree.CPP's XML checker learn them. A conjunction
condition becomes a ``Sequence`` of one-literal conditions, a negative literal an
``Inverter`` around the positive condition, so each literal is one leaf.

Ticking, two forms:

* **contract** (the default; docs/EXPORTS.md "Execution contract"): ticked in an ordinary
  ``tickOnce()`` / ``tickWhileRunning()`` loop, the tree returns SUCCESS only when the goal
  holds, RUNNING while it makes progress and FAILURE when no branch applies. The root is a
  *goal guard* ``ReactiveFallback(SubTree Goal, ForceFailure(plan))``; obtea's memory-less
  Fallback / Sequence are ``ReactiveFallback`` / ``ReactiveSequence``, which re-check the
  conditions on every tick and halt a running action whose branch no longer applies; and
  every action sits in a ``KeepRunningUntilFailure``, so a finished action (SUCCESS) makes
  the tree re-decide from the root on the next tick — obtea's "an action ends the tick" —
  while an action still RUNNING is ticked on, not restarted. BehaviorTree.CPP 4 rejects
  explicit ``<Condition ID=...>`` / ``<Action ID=...>`` tags directly under a
  ``ReactiveSequence`` ("Unknown node type: Condition"), so this form writes leaves in the
  compact form ``<On obj="Coffee" .../>``.
* **plain**: ``Fallback`` / ``Sequence`` and explicit ``<Condition ID=...>`` /
  ``<Action ID=...>`` leaves with no guard: obtea's one-action-per-tick reference semantics
  (DESIGN §6) for a driver that halts the tree after every RUNNING tick.

Structure: a planned tree's DNF alternatives (the sub-goal trees under the root fallback)
each become a ``<BehaviorTree>`` referenced by ``<SubTree ID="Alternative1" .../>``, the
goal guard's condition is the ``Goal`` sub-tree, and every large sub-goal branch of a
fallback (``Sequence(Condition(c), ...)``, at least :data:`SUBGOAL_NODES` nodes) is a
sub-tree named after ``c``, so Groot2 opens the main tree with the alternatives folded and
each level stays small. ``subtrees=False`` inlines everything into ``MainTree``.

Sub-tree instance names: BehaviorTree.CPP gives each sub-tree instance the path of its
``name`` under its parent's path, and since 4.8.4 refuses a file where two instances get
the same path ("Duplicate SubTree path detected"); Groot2 and the loggers' ``_fullpath``
need them distinct too. The goal guard's sub-tree is therefore named ``goal: <goal>`` (an
alternative of a one-term goal is named after that same term), and a name repeated under
the same parent gets `` #2``, `` #3``, ...
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ...strips import Task
from ..btcpp_xml import BUILTINS
from ..nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence, tree_size
from .btcpp_failures import (
    counted_action,
    failure_script,
    given_up_gate,
    policy_main,
    retried_action_parent,
    set_counters,
)
from .names import identifier, split_ground_name, unique

if TYPE_CHECKING:
    from ...domain.model import ActionSchema, Domain

log = logging.getLogger(__name__)

#: Node IDs BehaviorTree.CPP 4 registers itself; custom node types must not reuse them.
BUILTIN_IDS = BUILTINS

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


class NodeTypes:
    """Assigns each predicate / action schema (or each ground name, when flat) a unique ID.

    With a domain, the ports form first gives every predicate and action-schema family of the
    domain its ID, in the domain's order, so that the IDs do not depend on which of them a
    tree happens to use first: every tree planned in the domain uses the node types of the
    domain-wide header (``obtea export --format btcpp-nodes --domain D``).
    """

    def __init__(self, domain: Domain | None, flat: bool):
        self.domain = domain
        self.flat = flat
        self.taken: set[str] = set(BUILTIN_IDS | XML_TAGS)
        self.by_key: dict[tuple, NodeType] = {}
        self.used: dict[tuple, NodeType] = {}  # the node types leaves asked for, in that order
        if domain is not None and not flat:
            for kind, schema, arity in domain_signatures(domain):
                self._declare(kind, schema, arity)

    def _declare(self, kind: str, schema: str, arity: int) -> NodeType:
        key = (kind, schema, arity)
        if key not in self.by_key:
            ports = _port_names(self._parameter_names(kind, schema, arity), arity)
            self.by_key[key] = NodeType(kind, unique(identifier(schema), self.taken), ports)
        return self.by_key[key]

    def leaf(self, kind: str, ground: str) -> tuple[NodeType, dict[str, str]]:
        """The node type of a ground atom (kind ``Condition``) or action, and its port values."""
        if self.flat:
            key: tuple = (kind, ground)
            if key not in self.by_key:
                self.by_key[key] = NodeType(kind, unique(identifier(ground), self.taken))
            self.used.setdefault(key, self.by_key[key])
            return self.by_key[key], {}
        name = split_ground_name(ground)
        node_type = self._declare(kind, name.schema, len(name.args))
        self.used.setdefault((kind, name.schema, len(name.args)), node_type)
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
            parameters = {p.name for p in action_schema.parameters}
            args = label_arguments(action_schema)
            if len(args) == arity:
                for position, arg in enumerate(args):
                    if arg in parameters:
                        candidates[position].add(arg)
        return [next(iter(names)) if len(names) == 1 else None for names in candidates]

    def all(self) -> list[NodeType]:
        """The node types the leaves used so far, in the order first used."""
        return list(self.used.values())

    def declared(self) -> list[tuple[str, NodeType]]:
        """Every node type known so far with its predicate or action-schema family name (the
        domain's, when there is one), in declaration order."""
        return [(key[1], node_type) for key, node_type in self.by_key.items()]


def domain_signatures(domain: Domain) -> list[tuple[str, str, int]]:
    """``(kind, name, arity)`` of every node type of the domain's ports form, in domain order:
    each predicate, then each action-schema family with the arity of its printed names
    (a label's arguments, ``Turn(?a,On)``: 2; else the schema's parameters)."""
    signatures: list[tuple[str, str, int]] = [
        ("Condition", predicate.name, predicate.arity) for predicate in domain.predicates.values()]
    for schema in domain.actions:
        signature = ("Action", schema.family, len(label_arguments(schema)))
        if signature not in signatures:
            signatures.append(signature)
    return signatures


def label_arguments(schema: ActionSchema) -> list[str]:
    """The arguments a schema's ground names print, as written in its label (parameters
    ``?x`` or constants), else its parameters' names."""
    if schema.label is None:
        return [p.name for p in schema.parameters]
    return [arg.strip() for arg in schema.label.partition("(")[2].rstrip(")").split(",") if arg.strip()]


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


#: The sub-tree holding the goal guard's condition.
GOAL_TREE = "Goal"
#: What its instance name starts with, so that it differs from an alternative's (the goal's own term).
GOAL_NAME_PREFIX = "goal: "
#: Prefix of the sub-trees of the DNF alternatives: ``Alternative1``, ``Alternative2``, ...
ALTERNATIVE_TREE = "Alternative"
#: A sub-goal branch of at least this many nodes (obtea's count) gets a sub-tree of its own.
SUBGOAL_NODES = 40


def to_btcpp_xml(
    tree: Node,
    task: Task,
    domain: Domain | None = None,
    *,
    flat: bool = False,
    plain: bool = False,
    subtrees: bool = True,
    retries: int = 0,
) -> str:
    """The BehaviorTree.CPP v4 XML of ``tree`` (see the module docstring for the forms).

    ``retries`` > 0 writes the contract form with the failure policy of
    :mod:`~obtea.bt.export.btcpp_failures` (each action retried that many times, never started
    when its effect holds, the reason of a root FAILURE on the blackboard).

    ``flat`` names node types after ground names (no ports); ``plain`` writes obtea's
    reference semantics instead of the execution contract; ``subtrees=False`` writes one
    inlined ``MainTree``. The contract's goal guard needs ``task.goal``; without a goal the
    plan is written unguarded.
    """
    types = NodeTypes(domain, flat)
    root = ET.Element("root", {"BTCPP_format": "4", "main_tree_to_execute": MAIN_TREE})
    main = ET.SubElement(root, "BehaviorTree", {"ID": MAIN_TREE})
    writer = _Writer(task, types, reactive=not plain, root=root if subtrees else None, retries=retries)
    parent = main
    init = None
    if not plain and task.goal is not None:
        terms = task.goal_terms()
        if retries:
            main, init = policy_main(main)
            writer.counters = {}
        guard = ET.SubElement(main, "ReactiveFallback", {"name": "goal guard",
                                                         **(failure_script(retries) if retries else {})})
        goal = Fallback([Condition(term) for term in terms]) if len(terms) > 1 else Condition(terms[0])
        goal_name = GOAL_NAME_PREFIX + (" | ".join(" & ".join(task.condition_text(term)) for term in terms) or "true")
        writer.write(goal, writer.subtree(guard, GOAL_TREE, goal_name) if subtrees else guard)
        writer.current = MAIN_TREE
        parent = ET.SubElement(given_up_gate(guard) if retries else guard, "ForceFailure",
                               {"name": "no success without the goal"})
    alternatives = _alternatives(tree) if subtrees else None
    if alternatives is None:
        writer.write(tree, parent)
    else:
        if len(alternatives) > 1:
            parent = ET.SubElement(parent, "ReactiveFallback" if writer.reactive else "Fallback",
                                   {"name": "alternatives"})
        for number, (term, node) in enumerate(alternatives, 1):
            writer.write(node, writer.subtree(parent, f"{ALTERNATIVE_TREE}{number}", _conjunction(task, term.literals)))
            writer.current = MAIN_TREE
    if init is not None and writer.counters is not None:
        set_counters(init, len(writer.counters))
    model = ET.SubElement(root, "TreeNodesModel")
    for node_type in types.all():
        declared = ET.SubElement(model, node_type.kind, {"ID": node_type.id})
        for port in node_type.ports:
            ET.SubElement(declared, "input_port", {"name": port, "type": "std::string"})
    for node_id in writer.trees:
        ET.SubElement(model, "SubTree", {"ID": node_id})
    ET.indent(root)
    return ET.tostring(root, encoding="unicode", xml_declaration=True) + "\n"


def _conjunction(task: Task, literals: tuple[int, ...]) -> str:
    """A sub-tree's name: its condition's literals joined by `` & `` (``true`` when there are none)."""
    return " & ".join(task.condition_text(literals)) or "true"


def guarded_tree(tree: Node, task: Task) -> Node:
    """What the contract form executes, in obtea's terms: the goal, else ``tree`` but never its SUCCESS.

    ``Fallback(goal terms..., Sequence(tree, Fallback()))`` (an empty fallback fails, like
    ``ForceFailure``); ticked by :func:`obtea.bt.execute` it takes the actions the exported
    XML takes with one-tick actions. Without a goal it is ``tree`` itself.
    """
    if task.goal is None:
        return tree
    return Fallback([*(Condition(term) for term in task.goal_terms()), Sequence([tree, Fallback([])])])


def _alternatives(tree: Node) -> list[tuple[Condition, Node]] | None:
    """A planned tree's DNF alternatives: (sub-goal condition, sub-goal tree), in tick order.

    The planner puts one sub-goal tree per reachable DNF term under the root fallback (a lone
    term is the root itself); a sub-goal tree is ``Fallback(Condition(term), ...)``, or the
    bare condition when the term holds initially. ``None`` for trees of another shape.
    """
    def lead(node: Node) -> Condition | None:
        if isinstance(node, Condition):
            return node
        if isinstance(node, Fallback) and node.children and isinstance(node.children[0], Condition):
            return node.children[0]
        return None

    if isinstance(tree, Fallback) and len(tree.children) > 1:
        leads = [lead(child) for child in tree.children]
        if all(leads) and not isinstance(tree.children[0], Condition):
            return list(zip(leads, tree.children))  # type: ignore[arg-type]
    single = lead(tree)
    return None if single is None or isinstance(tree, Condition) else [(single, tree)]


class _Writer:
    """Turns obtea nodes into XML elements under a parent element.

    With a ``root`` element it writes sub-trees: :meth:`subtree` opens one, and a branch of a
    fallback that is a sub-goal — ``Sequence(Condition(c), ...)`` of at least
    :data:`SUBGOAL_NODES` nodes — becomes its own ``<BehaviorTree>``, named after ``c``
    (``Alternative1_2`` for the second such branch in ``Alternative1``).
    """

    def __init__(self, task: Task, types: NodeTypes, reactive: bool, root: ET.Element | None = None,
                 retries: int = 0):
        self.task = task
        self.retries = retries
        self.types = types
        self.reactive = reactive
        self.root = root
        self.trees: list[str] = []
        self.current = MAIN_TREE
        #: The failure policy's counter of each action (by name), when the guard keeps them.
        self.counters: dict[str, int] | None = None
        self.branches: dict[str, int] = {}
        self.instance_names: dict[str, set[str]] = {}  # the sub-tree names used in each tree

    def subtree(self, parent: ET.Element, node_id: str, name: str) -> ET.Element:
        """A ``<SubTree>`` reference under ``parent`` and the ``<BehaviorTree>`` it opens.

        Its instance name is unique within the tree that holds it, so that every instance's
        path (its parents' names and its own) is unique, as BehaviorTree.CPP 4.8.4+ demands.
        """
        assert self.root is not None
        node_id = unique(node_id, self.types.taken)
        name = unique(name, self.instance_names.setdefault(self.current, set()), " #")
        ET.SubElement(parent, "SubTree", {"ID": node_id, "name": name})
        self.trees.append(node_id)
        self.current = node_id
        return ET.SubElement(self.root, "BehaviorTree", {"ID": node_id})

    def _branch(self, node: Node, parent: ET.Element) -> None:
        """A fallback's child: a large sub-goal branch goes into a sub-tree of its own."""
        if (self.root is None or not isinstance(node, Sequence) or len(node.children) < 2
                or not isinstance(node.children[0], Condition) or tree_size(node).nodes < SUBGOAL_NODES):
            self.write(node, parent)
            return
        outer = self.current
        number = self.branches[outer] = self.branches.get(outer, 0) + 1
        self.write(node, self.subtree(parent, f"{outer}_{number}", _conjunction(self.task, node.children[0].literals)))
        self.current = outer

    def write(self, node: Node, parent: ET.Element) -> None:
        if isinstance(node, Condition):
            self._condition(node.literals, parent)
        elif isinstance(node, ActionNode):
            if self.reactive and self.retries:
                parent = retried_action_parent(self, node.action, parent, self.retries)
            if self.reactive:  # the contract: a finished action makes the tree re-decide
                parent = ET.SubElement(parent, "KeepRunningUntilFailure")
            leaf = self._leaf("Action", node.action.name, parent)
            if self.counters is not None:
                counter = self.counters.setdefault(node.action.name, len(self.counters) + 1)
                counted_action(leaf, node.action, counter, self.retries)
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
                if fallback:
                    self._branch(child, element)
                else:
                    self.write(child, element)
        else:
            raise TypeError(f"not a behavior-tree node: {node!r}")

    def write_condition(self, literals: tuple[int, ...], parent: ET.Element) -> None:
        """Leaves that check the conjunction ``literals`` under ``parent``."""
        self._condition(literals, parent)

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

    def _leaf(self, kind: str, ground: str, parent: ET.Element) -> ET.Element:
        node_type, ports = self.types.leaf(kind, ground)
        if self.reactive:
            element = ET.SubElement(parent, node_type.id)
        else:
            element = ET.SubElement(parent, kind, {"ID": node_type.id})
        element.attrib.update(ports)
        element.set("name", ground)
        return element
