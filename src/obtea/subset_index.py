"""A set-trie answering "is some stored set a subset of this query?" quickly.

OBTEA prunes a regressed condition when an already expanded condition is a subset of it
(that condition is reached at no higher cost from every state the new one covers), and the
DNF drops a term when a smaller term is a subset of it (absorption). Scanning all stored
sets would be quadratic; the trie stores each set as its sorted sequence and a query only
descends along items the query contains.
"""

from __future__ import annotations

import math
from collections.abc import Iterable


class _TrieNode:
    __slots__ = ("value", "children")

    def __init__(self) -> None:
        self.value: float | None = None  # set when a stored set ends here: its smallest value
        self.children: dict[int, _TrieNode] = {}


class SubsetIndex:
    """A growing family of sets of ints, each with a value (A* stores a cost), and a fast
    query: is some stored set with value at most ``at_most`` a subset of this one?"""

    __slots__ = ("_root", "_size")

    def __init__(self) -> None:
        self._root = _TrieNode()
        self._size = 0

    def __len__(self) -> int:
        return self._size

    def add(self, items: Iterable[int], value: float = 0.0) -> None:
        node = self._root
        for item in sorted(items):
            child = node.children.get(item)
            if child is None:
                child = node.children[item] = _TrieNode()
            node = child
        if node.value is None:
            node.value = value
            self._size += 1
        elif value < node.value:
            node.value = value

    def has_subset_of(self, query: Iterable[int], at_most: float = math.inf) -> bool:
        """True when some stored set with value ``<= at_most`` is a subset of ``query`` (the
        empty set included)."""
        root = self._root.value
        if root is not None and root <= at_most:
            return True
        items = sorted(query)
        position = {item: i for i, item in enumerate(items)}
        # Depth-first over (trie node, first query index still usable).
        stack = [(self._root, 0)]
        while stack:
            node, start = stack.pop()
            children = node.children
            if len(children) <= len(items) - start:
                for item, child in children.items():
                    i = position.get(item)  # children hold larger items, so i >= start
                    if i is not None:
                        if child.value is not None and child.value <= at_most:
                            return True
                        stack.append((child, i + 1))
            else:
                for i in range(start, len(items)):
                    child = children.get(items[i])
                    if child is not None:
                        if child.value is not None and child.value <= at_most:
                            return True
                        stack.append((child, i + 1))
        return False
