"""Writing behavior trees to files: a registry of export formats chosen by name or extension.

| format       | extension     | what                                                        |
|--------------|---------------|-------------------------------------------------------------|
| `btcpp`      | `.xml`        | BehaviorTree.CPP v4 XML, one node type per predicate/schema with ports (Groot2) |
| `btcpp-flat` |               | BehaviorTree.CPP v4 XML, one node type per ground literal/action, no ports |
| `btcpp-nodes`| `.hpp`, `.h`  | C++ header declaring and registering the node types of the `btcpp` XML |
| `pytrees`    | `.py`         | a runnable Python script building a live py_trees tree      |
| `dot`        | `.dot`, `.gv` | Graphviz DOT text                                           |
| `svg`, `png` | `.svg`, `.png`| pictures, drawn by Graphviz `dot` (must be installed)       |
| `text`       | `.txt`        | the indented text form of :func:`obtea.bt.to_text` (readable back) |
| `json`       | `.json`       | the JSON tree of DESIGN §5 (readable back)                  |
"""

from __future__ import annotations

import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from ...errors import ObteaError
from ...fileio import atomic_write_bytes, parse_json, read_text_file
from ...strips import Task
from ...suggest import closest_names
from ..nodes import Node
from ..robot_runtime import RETRY_ATTEMPTS
from ..serialize import from_json, to_json, to_text
from .btcpp import to_btcpp_xml
from .dot import render, to_dot
from .text import TreeTextError, read_text

if TYPE_CHECKING:
    from ...domain.model import Domain


@dataclass(frozen=True)
class ExportOptions:
    """What some formats need besides the tree and the task.

    ``retries`` is the failure policy of the BehaviorTree.CPP contract form (each action
    retried that many times, never started when its effect holds, the reason of a root
    FAILURE on the blackboard; docs/EXPORTS.md "Failures"); 0 writes the bare contract form.
    """

    domain: Domain | None = None
    plain: bool = False
    subtrees: bool = True
    retries: int = RETRY_ATTEMPTS


@dataclass(frozen=True)
class Format:
    """An export format: its name, file extensions, whether it is binary, and its writer."""

    name: str
    extensions: tuple[str, ...]
    binary: bool
    description: str
    write: Callable[[Node, Task, ExportOptions], str | bytes]


def _pytrees(tree: Node, task: Task, _options: ExportOptions) -> str:
    from .pytrees import to_pytrees_script  # py_trees is slow to import; only load it when used

    return to_pytrees_script(tree, task)


def _btcpp_nodes(tree: Node, task: Task, options: ExportOptions) -> str:
    from .btcpp_nodes import to_btcpp_nodes_header

    return to_btcpp_nodes_header(tree, task, options.domain)


def _json(tree: Node, task: Task, _options: ExportOptions) -> str:
    return json.dumps(to_json(tree, task), indent=2, ensure_ascii=False) + "\n"


FORMATS: dict[str, Format] = {
    f.name: f
    for f in (
        Format("btcpp", (".xml",), False, "BehaviorTree.CPP v4 XML with ports (Groot2)",
               lambda tree, task, o: to_btcpp_xml(tree, task, o.domain, plain=o.plain, subtrees=o.subtrees,
                                                  retries=o.retries)),
        Format("btcpp-flat", (), False, "BehaviorTree.CPP v4 XML, one node type per ground name",
               lambda tree, task, o: to_btcpp_xml(tree, task, o.domain, flat=True, plain=o.plain,
                                                  subtrees=o.subtrees, retries=o.retries)),
        Format("btcpp-nodes", (".hpp", ".h"), False, "C++ header registering the btcpp node types",
               _btcpp_nodes),
        Format("pytrees", (".py",), False, "runnable Python script with a live py_trees tree", _pytrees),
        Format("dot", (".dot", ".gv"), False, "Graphviz DOT", lambda tree, task, _o: to_dot(tree, task)),
        Format("svg", (".svg",), False, "SVG picture (Graphviz dot)",
               lambda tree, task, _o: render(to_dot(tree, task), "svg").decode("utf-8")),
        Format("png", (".png",), True, "PNG picture (Graphviz dot)",
               lambda tree, task, _o: render(to_dot(tree, task), "png")),
        Format("text", (".txt",), False, "indented text", lambda tree, task, _o: to_text(tree, task)),
        Format("json", (".json",), False, "JSON tree (DESIGN §5)", _json),
    )
}

_BY_EXTENSION = {ext: f.name for f in FORMATS.values() for ext in f.extensions}


def get_format(name: str) -> Format:
    """The format called ``name``; an unknown name is an :class:`ObteaError` with suggestions."""
    if name not in FORMATS:
        hint = closest_names(name, FORMATS)
        raise ObteaError(
            f"unknown export format {name!r}; expected one of {', '.join(FORMATS)}"
            + (f" (did you mean {hint[0]}?)" if hint else "")
        )
    return FORMATS[name]


def format_for_path(path: str | Path) -> str:
    """The format name a file's extension implies (``tree.xml`` → ``btcpp``)."""
    suffix = Path(path).suffix.lower()
    if suffix not in _BY_EXTENSION:
        known = ", ".join(sorted(_BY_EXTENSION))
        raise ObteaError(
            f"{path}: cannot tell the export format from the extension {suffix or '(none)'!r}; "
            f"use one of {known} or name the format (--format)"
        )
    return _BY_EXTENSION[suffix]


def export_tree(
    tree: Node,
    task: Task,
    format: str,
    domain: Domain | None = None,
    *,
    plain: bool = False,
    subtrees: bool = True,
    retries: int = RETRY_ATTEMPTS,
) -> str | bytes:
    """The tree in ``format``: text for text formats, bytes for ``png``.

    ``plain``, ``subtrees`` and ``retries`` shape the BehaviorTree.CPP forms (see
    :func:`to_btcpp_xml`); the contract form carries the failure policy with
    :data:`~obtea.bt.robot_runtime.RETRY_ATTEMPTS` retries unless ``retries=0``.
    """
    return get_format(format).write(tree, task, ExportOptions(domain, plain, subtrees, retries))


def write_tree(
    tree: Node,
    task: Task,
    path: str | Path,
    format: str | None = None,
    domain: Domain | None = None,
    *,
    plain: bool = False,
    subtrees: bool = True,
    retries: int = RETRY_ATTEMPTS,
) -> str:
    """Write the tree to ``path`` atomically; the format follows the extension unless given.

    ``domain`` names the ports of the BehaviorTree.CPP forms; ``plain`` writes them with
    obtea's one-action-per-tick semantics instead of the execution contract, and
    ``subtrees=False`` without one sub-tree per DNF alternative; ``retries`` is the contract
    form's failure policy (0: none). Returns the format's name.
    """
    name = format or format_for_path(path)
    data = export_tree(tree, task, name, domain, plain=plain, subtrees=subtrees, retries=retries)
    atomic_write_bytes(path, data if isinstance(data, bytes) else data.encode("utf-8"))
    return name


def read_tree(path: str | Path, task: Task) -> Node:
    """Read a tree written as ``.json`` or ``.txt`` back, over the task it was planned for."""
    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in (".json", ".txt"):
        raise ObteaError(f"{path}: trees are read back from .json or .txt files, not {suffix or 'files without extension'}")
    text = read_text_file(path, "the tree")
    if suffix == ".txt":
        return read_text(text, task, source=str(path))
    return from_json(parse_json(text, str(path)), task, str(path))

__all__ = [
    "FORMATS", "ExportOptions", "Format", "TreeTextError", "export_tree", "format_for_path",
    "get_format", "read_text", "read_tree", "render", "to_btcpp_xml", "to_dot", "write_tree",
]
