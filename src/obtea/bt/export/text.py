"""Reading back the indented text form that :func:`obtea.bt.to_text` writes.

One node a line; a child is indented deeper than its parent, siblings equally::

    fallback
      condition On(Coffee,Table1)
      sequence
        condition Holding(Coffee) & RobotNear(Table1)
        action PutDown(Coffee,Table1)

``condition`` takes literals joined by ``&`` (``true`` for none), ``action`` a ground action
name of the task; ``inverter`` has exactly one child. Blank lines are ignored. Every error
names the line.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ...errors import ObteaError, UnknownNameError
from ...strips import Task
from ...suggest import closest_names
from ..nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence
from ..serialize import MAX_TREE_DEPTH

_COMPOSITES = ("fallback", "sequence", "inverter")
_KEYWORDS = (*_COMPOSITES, "condition", "action")


class TreeTextError(ObteaError):
    """A tree text that cannot be read; the message names the source and the line."""


@dataclass
class _Open:
    """A node read so far, with the indentation of its line and, for composites, its children."""

    kind: str
    indent: int
    line: int
    node: Node | None = None
    children: list[Node] = field(default_factory=list)
    child_indent: int | None = None


def read_text(text: str, task: Task, source: str = "<tree text>") -> Node:
    """The tree an indented text describes; names must be atoms and actions of ``task``."""
    actions = {action.name: action for action in task.actions}
    stack: list[_Open] = []
    root: Node | None = None

    def fail(line: int, message: str) -> TreeTextError:
        return TreeTextError(f"{source}:{line}: {message}")

    def close_until(indent: int) -> None:
        nonlocal root
        while stack and stack[-1].indent >= indent:
            done = stack.pop()
            node = _finish(done, fail)
            if stack:
                stack[-1].children.append(node)
            else:
                root = node

    for number, raw in enumerate(text.splitlines(), start=1):
        if not raw.strip():
            continue
        body = raw.lstrip(" ")
        if body[0] == "\t":
            raise fail(number, "indent with spaces, not tabs")
        indent = len(raw) - len(body)
        keyword, _, rest = body.rstrip().partition(" ")
        if keyword not in _KEYWORDS:
            hint = closest_names(keyword, _KEYWORDS)
            raise fail(number, f"unknown node {keyword!r}; expected one of {', '.join(_KEYWORDS)}"
                       + (f" (did you mean {hint[0]}?)" if hint else ""))
        close_until(indent)
        if root is not None:
            raise fail(number, "a second root node; a tree has exactly one node at the outermost indentation")
        if stack:
            parent = stack[-1]
            if parent.kind not in _COMPOSITES:
                raise fail(number, f"a {parent.kind} (line {parent.line}) cannot have children")
            if parent.kind == "inverter" and parent.children:
                raise fail(number, f"the inverter of line {parent.line} has a second child; it takes exactly one")
            if parent.child_indent is None:
                parent.child_indent = indent
            elif parent.child_indent != indent:
                raise fail(number, f"indented by {indent} spaces, but its siblings by {parent.child_indent}")
        if len(stack) >= MAX_TREE_DEPTH:
            raise fail(number, f"the tree is more than {MAX_TREE_DEPTH} levels deep")
        current = _Open(keyword, indent, number)
        if keyword in _COMPOSITES:
            if rest.strip():
                raise fail(number, f"{keyword} takes no argument, found {rest.strip()!r}")
        elif keyword == "action":
            name = rest.strip()
            if not name:
                raise fail(number, "action needs the name of a ground action")
            if name not in actions:
                error = UnknownNameError("action", name, closest_names(name, actions))
                raise fail(number, str(error))
            current.node = ActionNode(actions[name])
        else:
            current.node = Condition(_literals(rest, task, lambda message: fail(number, message)))  # noqa: B023 (called at once)
        stack.append(current)
    close_until(-1)
    if root is None:
        raise TreeTextError(f"{source}: no tree: the text holds no node")
    return root


def _finish(item: _Open, fail) -> Node:
    if item.kind == "inverter":
        if len(item.children) != 1:
            raise fail(item.line, "an inverter needs exactly one child, indented below it")
        return Inverter(item.children[0])
    if item.kind == "fallback":
        return Fallback(item.children)
    if item.kind == "sequence":
        return Sequence(item.children)
    assert item.node is not None
    return item.node


def _literals(rest: str, task: Task, fail) -> list[int]:
    text = rest.strip()
    if not text:
        raise fail("condition needs literals joined by '&', or 'true'")
    if text == "true":
        return []
    literals = []
    for part in text.split("&"):
        part = part.strip()
        negated = part.startswith("~")
        name = part[1:].strip() if negated else part
        if not name:
            raise fail(f"empty literal in {text!r}")
        atom = task.atoms.id(name)
        if atom is None:
            error = UnknownNameError("atom", name, closest_names(name, task.atoms.names()))
            raise fail(str(error))
        literals.append((atom << 1) | int(negated))
    return literals
