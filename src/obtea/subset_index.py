"""A set-trie answering "is some stored set a subset of this query?" quickly.

OBTEA prunes a regressed condition when an already expanded condition is a subset of it
(that condition is reached at no higher cost from every state the new one covers), and the
DNF drops a term when a smaller term is a subset of it (absorption). Scanning all stored
sets would be quadratic; the trie stores each set as its sorted sequence and a query only
descends along items the query contains. A family of a few sets is scanned instead (C-level
subset tests beat the trie's Python-level descent there), and moved into the trie when it grows.
"""

from __future__ import annotations

import math
from collections.abc import Iterable


class _TrieNode:
    __slots__ = ("value", "children")

    def __init__(self) -> None:
        self.value: float | None = None  # set when a stored set ends here: its smallest value
        self.children: dict[int, _TrieNode] = {}


#: Up to this many sets, a query scans them; beyond, they live in the trie.
SCAN_LIMIT = 32


class SubsetIndex:
    """A growing family of sets of ints, each with a value (A* stores a cost), and a fast
    query: is some stored set with value at most ``at_most`` a subset of this one?"""

    __slots__ = ("_root", "_size", "_few", "_scan_limit")

    def __init__(self, scan_limit: int = SCAN_LIMIT) -> None:
        self._root = _TrieNode()
        self._size = 0
        self._few: dict[frozenset[int], float] | None = {}  # the family while it is small
        self._scan_limit = scan_limit

    def __len__(self) -> int:
        return self._size if self._few is None else len(self._few)

    def add(self, items: Iterable[int], value: float = 0.0) -> None:
        few = self._few
        if few is not None:
            key = frozenset(items)
            if value < few.get(key, math.inf):
                few[key] = value
            if len(few) > self._scan_limit:
                self._few = None
                for stored, stored_value in few.items():
                    self._add_to_trie(stored, stored_value)
            return
        self._add_to_trie(items, value)

    def _add_to_trie(self, items: Iterable[int], value: float) -> None:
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
        few = self._few
        if few is not None:
            if not isinstance(query, (set, frozenset)):
                query = frozenset(query)
            return any(value <= at_most and stored <= query for stored, value in few.items())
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
