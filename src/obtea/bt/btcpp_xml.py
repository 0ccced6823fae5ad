"""Reading BehaviorTree.CPP v4 XML written by anyone: its trees, sub-trees and custom leaves.

py_trees 2.6 reads the same layout (``<root>``, ``<BehaviorTree ID>``, ``<SubTree ID>``, leaves
as tags with their ports as attributes) with its own control nodes (``Sequence``,
``Selector`` / ``Fallback`` and ``Parallel`` with a ``memory`` attribute, decorators named
after ``py_trees.decorators``, case-insensitive); ``dialect="pytrees"`` reads such files.

A custom leaf is written either explicitly (``<Condition ID="On" o="Cup"/>``,
``<Action ID="PickUp" .../>``) or compactly, with its node type as the tag
(``<On o="Cup"/>``). Every element whose tag is not one of BehaviorTree.CPP's built-in nodes
is such a leaf; its kind comes from the explicit tag, else from the ``<TreeNodesModel>``,
else it is left for the caller to decide (``"?"``). :func:`read_btcpp` also reports what
BehaviorTree.CPP would refuse (a missing main tree or sub-tree, a decorator without exactly
one child, a custom control node, a sub-tree that includes itself), with the line of the
element.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from xml.parsers import expat

from ..errors import ObteaError
from ..fileio import read_text_file

#: BehaviorTree.CPP 4's built-in nodes by kind (leaves here need no registration).
BUILTIN_CONTROLS = frozenset({
    "Sequence", "SequenceWithMemory", "ReactiveSequence", "Fallback", "ReactiveFallback",
    "AsyncSequence", "AsyncFallback", "Parallel", "ParallelAll", "IfThenElse", "WhileDoElse",
    "Switch2", "Switch3", "Switch4", "Switch5", "Switch6", "TryCatch",
})
BUILTIN_DECORATORS = frozenset({
    "Inverter", "ForceSuccess", "ForceFailure", "KeepRunningUntilFailure", "Repeat",
    "RetryUntilSuccessful", "Timeout", "Delay", "RunOnce", "Precondition", "LoopInt",
    "LoopBool", "LoopDouble", "LoopString", "SkipUnlessUpdated", "WaitValueUpdate",
})
BUILTIN_LEAVES = frozenset({
    "AlwaysSuccess", "AlwaysFailure", "Script", "ScriptCondition", "SetBlackboard",
    "UnsetBlackboard", "Sleep", "WasEntryUpdated",
})
BUILTINS = BUILTIN_CONTROLS | BUILTIN_DECORATORS | BUILTIN_LEAVES | {"SubTree"}
#: py_trees 2.6's XML control nodes (compared in lower case), as its parser knows them.
PYTREES_COMPOSITES = frozenset({"sequence", "selector", "fallback", "parallel"})
PYTREES_DECORATORS = frozenset({
    "condition", "count", "eternalguard", "failureisrunning", "failureissuccess", "foreach",
    "inverter", "oneshot", "passthrough", "repeat", "retry", "runningisfailure",
    "runningissuccess", "statustoblackboard", "successisfailure", "successisrunning", "timeout",
})
#: Attributes that are not ports.
NOT_PORTS = frozenset({"ID", "name", "_description", "_uid", "_fullpath"})


@dataclass
class Leaf:
    """One custom leaf element: its kind (``Condition``, ``Action`` or ``?``), node type,
    port values (in the order written), ``name`` attribute, tree and line."""

    element: ET.Element = field(repr=False)
    kind: str
    id: str
    ports: dict[str, str]
    name: str | None
    tree: str
    line: int

    @property
    def label(self) -> str:
        """How reports show the leaf: ``On(o=Cup)`` and its line."""
        ports = ",".join(f"{k}={v}" for k, v in self.ports.items())
        return f"{self.id}({ports})" if ports else self.id


@dataclass
class BtcppDocument:
    """A parsed BehaviorTree.CPP XML document."""

    root: ET.Element
    main: str
    trees: dict[str, ET.Element]
    leaves: list[Leaf]
    problems: list[str]
    lines: dict[int, int] = field(repr=False, default_factory=dict)
    dialect: str = "btcpp"
    path: Path | None = None  # the file it was read from, if any

    def line(self, element: ET.Element) -> int:
        return self.lines.get(id(element), 0)


def read_btcpp(text: str, source: str = "<xml>", dialect: str = "btcpp") -> BtcppDocument:
    """Parse BehaviorTree.CPP v4 XML (or py_trees' XML, ``dialect="pytrees"``); malformed XML
    is an :class:`ObteaError` with its line. ``dialect="auto"`` picks :func:`guess_dialect`."""
    root, lines = _parse(text, source)
    if dialect == "auto":
        dialect = guess_dialect(root)
    if root.tag != "root":
        raise ObteaError(f"{source}:1: not a BehaviorTree.CPP file: the root element is <{root.tag}>, not <root>")
    problems: list[str] = []
    if root.get("BTCPP_format") not in (None, "4"):
        problems.append(f"{source}:1: BTCPP_format={root.get('BTCPP_format')!r}; this reads version 4")
    trees: dict[str, ET.Element] = {}
    for tree in root.findall("BehaviorTree"):
        tree_id = tree.get("ID") or ""
        if tree_id in trees:
            problems.append(f"{source}:{lines.get(id(tree), 0)}: BehaviorTree {tree_id!r} is defined twice")
        trees[tree_id] = tree
    if not trees:
        raise ObteaError(f"{source}: no <BehaviorTree> in the file")
    main = root.get("main_tree_to_execute") or next(iter(trees))
    if main not in trees:
        problems.append(f"{source}:1: main_tree_to_execute={main!r} names no BehaviorTree")
    model: dict[str, str] = {}
    for models in root.findall("TreeNodesModel"):
        for element in models:
            model[element.get("ID") or ""] = element.tag
    document = BtcppDocument(root, main, trees, [], problems, lines, dialect)
    for tree_id, tree in trees.items():
        if len(tree) != 1:
            problems.append(f"{source}:{document.line(tree)}: BehaviorTree {tree_id!r} must have exactly one child")
        for element in tree.iter():
            if element is not tree:
                _visit(element, tree_id, model, document, source)
    cycle = subtree_cycle(document)
    if cycle:
        element, chain = cycle
        problems.append(f"{source}:{document.line(element)}: SubTree {element.get('ID')!r} includes itself "
                        f"({' -> '.join(chain)})")
    return document


def subtree_cycle(document: BtcppDocument) -> tuple[ET.Element, list[str]] | None:
    """The first ``<SubTree>`` reached from the main tree that includes a tree it is part of, with
    the chain of tree IDs (``["Main", "A", "Main"]``); ``None`` when there is none.

    BehaviorTree.CPP (and py_trees' parser) would expand such a tree forever: BehaviorTree.CPP
    until its stack overflows and the process crashes.
    """
    if document.main not in document.trees:
        return None
    calls = {tree_id: [el for el in tree.iter("SubTree") if el.get("ID") in document.trees]
             for tree_id, tree in document.trees.items()}
    finished: set[str] = set()
    chain = [document.main]
    pending = [iter(calls[document.main])]
    while pending:
        element = next(pending[-1], None)
        if element is None:
            finished.add(chain.pop())
            pending.pop()
            continue
        tree_id = element.get("ID") or ""
        if tree_id in chain:
            return element, chain[chain.index(tree_id):] + [tree_id]
        if tree_id not in finished:
            chain.append(tree_id)
            pending.append(iter(calls[tree_id]))
    return None


def guess_dialect(root: ET.Element) -> str:
    """``pytrees`` for a file without ``BTCPP_format`` that uses py_trees' own control nodes
    (``Selector``, a ``memory`` attribute, a py_trees decorator), else ``btcpp``."""
    if root.get("BTCPP_format") is not None:
        return "btcpp"
    for element in root.iter():
        tag = element.tag.lower()
        if tag == "selector" or "memory" in element.attrib or (tag in PYTREES_DECORATORS and tag != "inverter"):
            return "pytrees"
    return "btcpp"


def read_btcpp_file(path: str | Path, dialect: str = "btcpp") -> BtcppDocument:
    """:func:`read_btcpp` of a file; an unreadable file is an :class:`ObteaError` naming it
    (and, for text that is not UTF-8, the line and column)."""
    document = read_btcpp(read_text_file(path, "the tree"), str(path), dialect)
    document.path = Path(path)
    return document


def _visit(element: ET.Element, tree_id: str, model: dict[str, str], document: BtcppDocument, source: str) -> None:
    tag, line = element.tag, document.line(element)
    where = f"{source}:{line}"
    if document.dialect == "pytrees":
        decorator, builtin = tag.lower() in PYTREES_DECORATORS, tag.lower() in PYTREES_COMPOSITES
    else:
        decorator, builtin = tag in BUILTIN_DECORATORS, tag in BUILTINS
    if decorator and len(element) != 1:
        document.problems.append(f"{where}: {tag} must have exactly one child")
    elif tag == "SubTree":
        if element.get("ID") not in document.trees:
            document.problems.append(f"{where}: SubTree {element.get('ID')!r} names no BehaviorTree")
    elif tag in ("Control", "Decorator"):
        document.problems.append(f"{where}: custom {tag.lower()} node {element.get('ID')!r} is not supported")
    elif not (builtin or decorator):
        explicit = tag in ("Condition", "Action")
        node_id = element.get("ID", "") if explicit else tag
        kind = tag if explicit else model.get(node_id, "?")
        if kind not in ("Condition", "Action"):
            kind = "?"
        if len(element):
            document.problems.append(f"{where}: leaf {node_id!r} has children")
        ports = {k: v for k, v in element.attrib.items() if k not in NOT_PORTS and not k.startswith("_")}
        document.leaves.append(Leaf(element, kind, node_id, ports, element.get("name"), tree_id, line))


def _parse(text: str, source: str) -> tuple[ET.Element, dict[int, int]]:
    """ElementTree elements with the line each starts on (ElementTree itself keeps none)."""
    parser = expat.ParserCreate()
    builder = ET.TreeBuilder()
    lines: dict[int, int] = {}

    def start(tag: str, attributes: dict[str, str]) -> None:
        lines[id(builder.start(tag, attributes))] = parser.CurrentLineNumber

    parser.StartElementHandler = start
    parser.EndElementHandler = builder.end
    parser.CharacterDataHandler = builder.data
    parser.ordered_attributes = False
    try:
        parser.Parse(text, True)
        root = builder.close()
    except expat.ExpatError as err:
        raise ObteaError(f"{source}:{err.lineno}:{err.offset + 1}: invalid XML: {expat.ErrorString(err.code)}") from None
    return root, lines
