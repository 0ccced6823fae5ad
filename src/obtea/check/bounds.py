"""What ``obtea check`` accepts before any work: the size of the file and of the tree it expands to.

BehaviorTree.CPP (and py_trees' parser) instantiate every ``<SubTree>`` reference as a copy
of the tree it names, so a file of a few kilobytes whose trees each call the next twice
expands to millions of nodes: 22 such trees need gigabytes. The number of nodes the
document instantiates is computed here from the XML alone, one tree at a time (a tree's
size is its own elements plus the sizes of the trees it calls), so refusing such a file
costs a few milliseconds whatever it would expand to.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..bt.btcpp_xml import BtcppDocument
from ..errors import LimitExceededError

#: Largest tree file read (obtea's own largest exports are about 1 MB).
MAX_TREE_BYTES = 8_000_000
#: Most nodes a checked tree may instantiate once its sub-trees are expanded.
MAX_EXPANDED_NODES = 200_000
#: Deepest nesting of sub-trees (BehaviorTree.CPP builds them recursively).
MAX_SUBTREE_NESTING = 100


def check_file_size(path: str | Path) -> None:
    """Refuse a tree file larger than :data:`MAX_TREE_BYTES` (a missing file is left to the reader)."""
    try:
        size = os.path.getsize(path)
    except OSError:
        return
    if size > MAX_TREE_BYTES:
        raise LimitExceededError(f"{path}: the tree file has {size:,} bytes, more than the limit of {MAX_TREE_BYTES:,}")


def check_expansion(document: BtcppDocument) -> None:
    """Refuse a document whose main tree expands to more than :data:`MAX_EXPANDED_NODES`
    nodes or nests sub-trees more than :data:`MAX_SUBTREE_NESTING` levels deep.

    Sub-trees that include themselves are the reader's finding (``read_btcpp``) and are not
    followed here.
    """
    if document.main not in document.trees:
        return
    _check_nesting(document)  # bounds the recursion of measure() below
    sizes: dict[str, int] = {}

    def measure(tree_id: str, calling: frozenset[str]) -> int:
        if tree_id not in sizes:
            size = 0
            for element in document.trees[tree_id].iter():
                size += 1
                called = element.get("ID") if element.tag == "SubTree" else None
                if called in document.trees and called not in calling:
                    size += measure(called, calling | {called})
            sizes[tree_id] = size
        return sizes[tree_id]

    size = measure(document.main, frozenset({document.main}))
    if size > MAX_EXPANDED_NODES:
        raise LimitExceededError(f"{document.path or 'the tree'}: the tree expands to {size:,} nodes through its "
                                 f"sub-trees, more than the limit of {MAX_EXPANDED_NODES:,}")


def _check_nesting(document: BtcppDocument) -> None:
    """Refuse sub-trees nested deeper than :data:`MAX_SUBTREE_NESTING`: a depth-first walk of the
    calls from the main tree, without recursion, that stops at that depth (a tree is walked
    again only when reached deeper than before)."""
    calls = {tree_id: [el.get("ID") for el in tree.iter("SubTree") if el.get("ID") in document.trees]
             for tree_id, tree in document.trees.items()}
    depth_of: dict[str, int] = {}
    stack: list[tuple[str, int]] = [(document.main, 0)]
    while stack:
        tree_id, depth = stack.pop()
        if depth > MAX_SUBTREE_NESTING:
            raise LimitExceededError(f"{document.path or 'the tree'}: sub-trees are nested more than "
                                     f"{MAX_SUBTREE_NESTING} levels deep (the limit)")
        if depth_of.get(tree_id, -1) >= depth:
            continue
        depth_of[tree_id] = depth
        stack.extend((called, depth + 1) for called in calls[tree_id] if called is not None)
