"""Behavior-tree node types (DESIGN §5, §6).

Leaves are :class:`Condition` (a conjunction of signed literals of a :class:`~obtea.strips.Task`)
and :class:`ActionNode` (a ground action); composites are the memory-less
:class:`Sequence` and :class:`Fallback`, and the decorator :class:`Inverter`.
Nodes are plain mutable objects so the planner can build trees in place, without copies.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field

from ..strips import Action


class Node:
    """Base class of all nodes."""

    __slots__ = ()

    def children_of(self) -> list[Node]:
        return []


@dataclass(eq=False, slots=True)
class Condition(Node):
    """Holds when all its literals hold; literals are checked in order, stopping at the first false."""

    literals: tuple[int, ...]

    def __init__(self, literals):
        self.literals = tuple(sorted(literals))


@dataclass(eq=False, slots=True)
class ActionNode(Node):
    """Runs a ground action: FAILURE when its preconditions fail, else executes and is RUNNING."""

    action: Action


@dataclass(eq=False, slots=True)
class Sequence(Node):
    """Ticks children in order; the first non-SUCCESS status is returned (no memory)."""

    children: list[Node] = field(default_factory=list)

    def children_of(self) -> list[Node]:
        return self.children


@dataclass(eq=False, slots=True)
class Fallback(Node):
    """Ticks children in order; the first non-FAILURE status is returned (no memory)."""

    children: list[Node] = field(default_factory=list)

    def children_of(self) -> list[Node]:
        return self.children


@dataclass(eq=False, slots=True)
class Inverter(Node):
    """Swaps SUCCESS and FAILURE of its child; RUNNING passes through."""

    child: Node

    def children_of(self) -> list[Node]:
        return [self.child]


def walk(root: Node) -> Iterator[Node]:
    """All nodes, depth first, parents before children, children left to right."""
    stack = [root]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(node.children_of()))


@dataclass(frozen=True)
class TreeSize:
    """Counts of a tree's nodes, for reports."""

    nodes: int
    conditions: int
    actions: int
    literals: int
    depth: int


def tree_size(root: Node) -> TreeSize:
    nodes = conditions = actions = literals = depth = 0
    stack: list[tuple[Node, int]] = [(root, 1)]
    while stack:
        node, level = stack.pop()
        nodes += 1
        depth = max(depth, level)
        if isinstance(node, Condition):
            conditions += 1
            literals += len(node.literals)
        elif isinstance(node, ActionNode):
            actions += 1
        stack.extend((child, level + 1) for child in node.children_of())
    return TreeSize(nodes, conditions, actions, literals, depth)
