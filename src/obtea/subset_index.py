"""A set-trie answering "is some stored set a subset of this query?" quickly.

OBTEA prunes a regressed condition when an already expanded condition is a subset of it
(that condition is reached at no higher cost from every state the new one covers), and the
DNF drops a term when a smaller term is a subset of it (absorption). Scanning all stored
sets would be quadratic; the trie stores each set as its sorted sequence and a query only
descends along items the query contains.
"""

from __future__ import annotations

from collections.abc import Iterable


class _TrieNode:
    __slots__ = ("terminal", "children")

    def __init__(self) -> None:
        self.terminal = False
        self.children: dict[int, _TrieNode] = {}


class SubsetIndex:
    """A growing family of sets of ints with a fast subset-existence query."""

    __slots__ = ("_root", "_size")

    def __init__(self) -> None:
        self._root = _TrieNode()
        self._size = 0

    def __len__(self) -> int:
        return self._size

    def add(self, items: Iterable[int]) -> None:
        node = self._root
        for item in sorted(items):
            child = node.children.get(item)
            if child is None:
                child = node.children[item] = _TrieNode()
            node = child
        if not node.terminal:
            node.terminal = True
            self._size += 1

    def has_subset_of(self, query: Iterable[int]) -> bool:
        """True when some stored set is a subset of ``query`` (the empty set included)."""
        if self._root.terminal:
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
                        if child.terminal:
                            return True
                        stack.append((child, i + 1))
            else:
                for i in range(start, len(items)):
                    child = children.get(items[i])
                    if child is not None:
                        if child.terminal:
                            return True
                        stack.append((child, i + 1))
        return False
