"""SubTree instance paths, which BehaviorTree.CPP 4.8.4 and later require to be unique.

BehaviorTree.CPP gives each sub-tree instance a path: its parent's path, ``/``, and the
``name`` of the ``<SubTree>`` element (``ID::uid`` when it has none, which is unique). Two
``<SubTree>`` elements with the same ``name`` in one ``<BehaviorTree>`` therefore get the same
path wherever that tree is instantiated, and the library refuses the file ("Duplicate SubTree
path detected"); Groot2 and the loggers could not tell the two apart either. The 4.8.2 that
``behaviortreepy`` bundles loads such a file, so the checker finds it in the XML.
"""

from __future__ import annotations

from ..bt.btcpp_xml import BtcppDocument


def duplicate_subtree_paths(document: BtcppDocument) -> list[str]:
    """One problem (with its line) per ``<SubTree>`` named like an earlier one of its tree."""
    source = str(document.path or "<xml>")
    problems = []
    for tree in document.trees.values():
        first: dict[str, int] = {}
        for element in tree.iter("SubTree"):
            name = element.get("name")
            if not name:
                continue
            line = document.line(element)
            if name in first:
                problems.append(
                    f"{source}:{line}: SubTree {element.get('ID')!r} is named {name!r} like the SubTree at line "
                    f"{first[name]} of the same tree: BehaviorTree.CPP 4.8.4 and later refuse the file "
                    "(Duplicate SubTree path)")
            else:
                first[name] = line
    return problems
