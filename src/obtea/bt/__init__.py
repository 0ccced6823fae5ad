"""Behavior trees: node types, tick semantics and metrics, serialisation, exporters."""

from .nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence, TreeSize, tree_size, walk
from .runtime import Execution, Metrics, Status, execute, tick
from .serialize import from_json, to_json, to_text

__all__ = [
    "ActionNode", "Condition", "Execution", "Fallback", "Inverter", "Metrics", "Node",
    "Sequence", "Status", "TreeSize", "execute", "from_json", "tick", "to_json", "to_text",
    "tree_size", "walk",
]
