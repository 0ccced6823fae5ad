"""Graphviz pictures of behavior trees: DOT text always, SVG and PNG through the ``dot`` program.

The usual drawing: a fallback is a small box marked ``?``, a sequence a small box marked
``→``, an inverter a diamond marked ``¬``, a condition an ellipse holding its literals (one
a line), an action a filled box. Children are drawn left to right in tick order.
"""

from __future__ import annotations

import shutil
import subprocess

from ...errors import ObteaError
from ...strips import Task
from ..nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence

#: Output formats of the ``dot`` program that :func:`render` accepts.
PICTURE_FORMATS = ("svg", "png")

_INSTALL_HINT = (
    "install Graphviz (Debian/Ubuntu: `apt-get install graphviz`, macOS: `brew install graphviz`) "
    "or export the tree as .dot and render it elsewhere"
)

_STYLE = {
    "fallback": 'shape=box, label="?", width=0.4, height=0.4, fixedsize=true, fontsize=18, style=bold',
    "sequence": 'shape=box, label="→", width=0.4, height=0.4, fixedsize=true, fontsize=18, style=bold',
    "inverter": 'shape=diamond, label="¬", width=0.5, height=0.5, fixedsize=true, fontsize=16',
    "condition": 'shape=ellipse, style=filled, fillcolor="#e8f4e8"',
    "action": 'shape=box, style="rounded,filled", fillcolor="#fde9c9"',
}


def _quote(text: str) -> str:
    """A DOT double-quoted string holding ``text`` (lines joined by DOT's centred line break)."""
    escaped = text.replace("\\", "\\\\").replace('"', '\\"')
    return '"' + "\\n".join(escaped.split("\n")) + '"'


def to_dot(tree: Node, task: Task, graph_name: str = "BehaviorTree") -> str:
    """The DOT text of ``tree``; node ids ``n0, n1...`` follow a depth-first walk."""
    lines = [
        f"digraph {_quote(graph_name)} {{",
        "  graph [ordering=out, nodesep=0.25, ranksep=0.45, splines=line];",
        '  node [fontname="DejaVu Sans", fontsize=12];',
        "  edge [arrowhead=none, tailport=s, headport=n];",
    ]
    counter = 0
    stack: list[tuple[Node, str | None]] = [(tree, None)]
    while stack:
        node, parent = stack.pop()
        ident = f"n{counter}"
        counter += 1
        if isinstance(node, Condition):
            label = "\n".join(task.atoms.literal_text(lit) for lit in node.literals) or "true"
            lines.append(f"  {ident} [{_STYLE['condition']}, label={_quote(label)}];")
        elif isinstance(node, ActionNode):
            lines.append(f"  {ident} [{_STYLE['action']}, label={_quote(node.action.name)}];")
        elif isinstance(node, Inverter):
            lines.append(f"  {ident} [{_STYLE['inverter']}];")
        elif isinstance(node, (Fallback, Sequence)):
            lines.append(f"  {ident} [{_STYLE['fallback' if isinstance(node, Fallback) else 'sequence']}];")
        else:
            raise TypeError(f"not a behavior-tree node: {node!r}")
        if parent is not None:
            lines.append(f"  {parent} -> {ident};")
        stack.extend((child, ident) for child in reversed(node.children_of()))
    lines.append("}")
    return "\n".join(lines) + "\n"


def render(dot_text: str, fmt: str, timeout: float = 120.0) -> bytes:
    """Run Graphviz ``dot`` on DOT text; ``fmt`` is ``svg`` or ``png``.

    Raises :class:`~obtea.errors.ObteaError` when ``dot`` is not installed or fails.
    """
    if fmt not in PICTURE_FORMATS:
        raise ObteaError(f"unknown picture format {fmt!r}; expected {' or '.join(PICTURE_FORMATS)}")
    program = shutil.which("dot")
    if program is None:
        raise ObteaError(f"cannot write {fmt.upper()}: the Graphviz program `dot` is not installed; {_INSTALL_HINT}")
    try:
        done = subprocess.run(
            [program, f"-T{fmt}"], input=dot_text.encode("utf-8"), capture_output=True, timeout=timeout, check=False
        )
    except subprocess.TimeoutExpired:
        raise ObteaError(f"Graphviz `dot` did not finish within {timeout:g} s; export the tree as .dot") from None
    if done.returncode != 0:
        message = done.stderr.decode("utf-8", "replace").strip().splitlines()
        raise ObteaError(f"Graphviz `dot` failed (exit {done.returncode}): {message[0] if message else 'no message'}")
    return done.stdout
