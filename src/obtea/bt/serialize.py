"""The JSON form of DESIGN §5 and a readable indented text form of behavior trees.

JSON nodes: ``{"type": "fallback"|"sequence", "children": [...]}``, ``{"type": "inverter",
"child": {...}}``, ``{"type": "condition", "literals": ["On(Coffee,Table1)", "~Active(AC)"]}``,
``{"type": "action", "name": "PickUp(Coffee)"}``.
"""

from __future__ import annotations

from typing import Any

from ..errors import ObteaError
from ..strips import Task
from .nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence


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


def from_json(data: Any, task: Task) -> Node:
    """Rebuild a tree from its JSON object; names must exist in ``task``."""
    actions = {action.name: action for action in task.actions}

    def build(item: Any, path: str) -> Node:
        if not isinstance(item, dict) or "type" not in item:
            raise ObteaError(f"behavior tree JSON at {path}: expected an object with a 'type'")
        kind = item["type"]
        if kind == "condition":
            literals = []
            for text in item.get("literals", []):
                name = text[1:] if text.startswith("~") else text
                atom = task.atoms.id(name)
                if atom is None:
                    raise ObteaError(f"behavior tree JSON at {path}: unknown atom {name!r}")
                literals.append((atom << 1) | int(text.startswith("~")))
            return Condition(literals)
        if kind == "action":
            name = item.get("name")
            if name not in actions:
                raise ObteaError(f"behavior tree JSON at {path}: unknown action {name!r}")
            return ActionNode(actions[name])
        if kind == "inverter":
            return Inverter(build(item.get("child"), f"{path}.child"))
        if kind in ("fallback", "sequence"):
            children = [build(child, f"{path}.children[{i}]") for i, child in enumerate(item.get("children", []))]
            return Fallback(children) if kind == "fallback" else Sequence(children)
        raise ObteaError(f"behavior tree JSON at {path}: unknown node type {kind!r}")

    return build(data, "$")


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
