"""The JSON form of DESIGN §5 and a readable indented text form of behavior trees.

JSON nodes: ``{"type": "fallback"|"sequence", "children": [...]}``, ``{"type": "inverter",
"child": {...}}``, ``{"type": "condition", "literals": ["On(Coffee,Table1)", "~Active(AC)"]}``,
``{"type": "action", "name": "PickUp(Coffee)"}``.
"""

from __future__ import annotations

from typing import Any

from ..errors import ObteaError, abbreviate
from ..strips import Task
from .nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence

#: Deepest tree that is read back (planned trees are a few levels deep; ticking recurses).
MAX_TREE_DEPTH = 200


def to_json(node: Node, task: Task) -> dict[str, Any]:
    """The JSON object of a tree (literal and action names taken from ``task``)."""
    if isinstance(node, Condition):
        return {"type": "condition", "literals": [task.atoms.literal_text(lit) for lit in node.literals]}
    if isinstance(node, ActionNode):
        return {"type": "action", "name": node.action.name}
    if isinstance(node, Inverter):
        return {"type": "inverter", "child": to_json(node.child, task)}
    kind = "fallback" if isinstance(node, Fallback) else "sequence"
    return {"type": kind, "children": [to_json(child, task) for child in node.children]}


def from_json(data: Any, task: Task, source: str | None = None) -> Node:
    """Rebuild a tree from its JSON object; names must exist in ``task``.

    Every field is checked (a node is an object with a known ``type``, ``literals`` a list
    of strings, ``children`` a list), and trees deeper than :data:`MAX_TREE_DEPTH` are
    refused: ticking and printing walk the tree recursively. Errors start with ``source``
    (the file the JSON came from) when it is given.
    """
    actions = {action.name: action for action in task.actions}
    prefix = f"{source}: " if source else ""

    def fail(path: str, message: str) -> ObteaError:
        return ObteaError(f"{prefix}behavior tree JSON at {abbreviate(path)}: {message}")

    def build(item: Any, path: str, depth: int) -> Node:
        if depth > MAX_TREE_DEPTH:
            raise fail(path, f"the tree is more than {MAX_TREE_DEPTH} levels deep")
        if not isinstance(item, dict) or "type" not in item:
            raise fail(path, "expected an object with a 'type'")
        kind = item["type"]
        if kind == "condition":
            texts = item.get("literals", [])
            if not isinstance(texts, list) or not all(isinstance(text, str) for text in texts):
                raise fail(path, "'literals' must be a list of strings such as [\"HandEmpty\", \"~Holding(Coffee)\"]")
            literals = []
            for text in texts:
                name = text[1:] if text.startswith("~") else text
                atom = task.atoms.id(name)
                if atom is None:
                    raise fail(path, f"unknown atom {abbreviate(name)!r}")
                literals.append((atom << 1) | int(text.startswith("~")))
            return Condition(literals)
        if kind == "action":
            name = item.get("name")
            if not isinstance(name, str) or name not in actions:
                raise fail(path, f"unknown action {abbreviate(repr(name))}")
            return ActionNode(actions[name])
        if kind == "inverter":
            return Inverter(build(item.get("child"), f"{path}.child", depth + 1))
        if kind in ("fallback", "sequence"):
            children = item.get("children", [])
            if not isinstance(children, list):
                raise fail(path, "'children' must be a list of nodes")
            built = [build(child, f"{path}.children[{i}]", depth + 1) for i, child in enumerate(children)]
            return Fallback(built) if kind == "fallback" else Sequence(built)
        raise fail(path, f"unknown node type {abbreviate(repr(kind))}")

    return build(data, "$", 1)


def to_text(node: Node, task: Task, indent: str = "  ") -> str:
    """An indented rendering, one node a line::

        fallback
          condition On(Coffee,Table1)
          sequence
            condition Holding(Coffee) & RobotNear(Table1)
            action PutDown(Coffee,Table1)
    """
    lines: list[str] = []

    def render(item: Node, depth: int) -> None:
        pad = indent * depth
        if isinstance(item, Condition):
            literals = " & ".join(task.atoms.literal_text(lit) for lit in item.literals) or "true"
            lines.append(f"{pad}condition {literals}")
        elif isinstance(item, ActionNode):
            lines.append(f"{pad}action {item.action.name}")
        elif isinstance(item, Inverter):
            lines.append(f"{pad}inverter")
            render(item.child, depth + 1)
        else:
            lines.append(f"{pad}{'fallback' if isinstance(item, Fallback) else 'sequence'}")
            for child in item.children:
                render(child, depth + 1)

    render(node, 0)
    return "\n".join(lines) + "\n"
