"""Leaves whose ports read the blackboard, which ``obtea check`` cannot ground.

The usual BehaviorTree.CPP idiom passes values through the blackboard: a ``Script``
(``item := 'Coffee'``) or ``SetBlackboard`` writes an entry, a ``<SubTree item="{item}"/>``
remaps it into a sub-tree, and a leaf reads it as ``<PickUp obj="{item}"/>``. The checker
grounds a leaf by the values written in the XML; a ``{...}`` value is known only while the
tree runs, so such leaves are set apart and reported once, in one finding, instead of one
"no atom or action has these ports" line each.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..bt.btcpp_xml import BtcppDocument, Leaf

#: A port value that is a blackboard reference: ``{item}`` (``{=}`` passes the port's own name).
BLACKBOARD_REFERENCE = re.compile(r"^\s*\{[^{}]*\}\s*$")
#: Nodes that write the blackboard, named in the finding when the file has them.
WRITERS = ("Script", "SetBlackboard")
#: Lines listed in the finding before "and N more".
SHOWN_LINES = 6


def reads_blackboard(leaf: Leaf) -> bool:
    """Whether one of the leaf's ports is a blackboard reference."""
    return any(BLACKBOARD_REFERENCE.match(value) for value in leaf.ports.values())


@dataclass(frozen=True)
class BlackboardUse:
    """The leaves that read the blackboard, and the lines of what writes or remaps it."""

    leaves: list[Leaf]
    writers: list[tuple[str, int]]
    remaps: list[int]

    def finding(self, source: str) -> str:
        """The one line that says what is not understood and where."""
        lines = [leaf.line for leaf in self.leaves]
        first = f"{self.leaves[0].label} at line {lines[0]}{_more(lines[1:])}"
        parts = [f"{len(lines)} lea{'f' if len(lines) == 1 else 'ves'} read their ports from the blackboard ({first})"]
        for tag in WRITERS:
            at = [line for name, line in self.writers if name == tag]
            if at:
                parts.append(f"{tag} at line{'s' if len(at) > 1 else ''} {_lines(at)}")
        if self.remaps:
            parts.append(f"SubTree port remapping at line{'s' if len(self.remaps) > 1 else ''} {_lines(self.remaps)}")
        return (f"{source}: not supported: {'; '.join(parts)}. obtea check grounds a leaf by the values "
                "written in it and does not follow the blackboard, so these leaves are not checked; "
                "write the values into the leaves (as obtea's exports do)")


def blackboard_use(document: BtcppDocument) -> BlackboardUse | None:
    """What of the blackboard idiom the document uses, or ``None`` when no leaf reads it."""
    leaves = [leaf for leaf in document.leaves if reads_blackboard(leaf)]
    if not leaves:
        return None
    writers, remaps = [], []
    for tree in document.trees.values():
        for element in tree.iter():
            if element.tag in WRITERS:
                writers.append((element.tag, document.line(element)))
            elif element.tag == "SubTree" and any(k not in ("ID", "name") for k in element.attrib):
                remaps.append(document.line(element))
    return BlackboardUse(leaves, sorted(writers, key=lambda w: w[1]), sorted(remaps))


def _lines(lines: list[int]) -> str:
    shown = ", ".join(str(line) for line in lines[:SHOWN_LINES])
    return shown + (f" and {len(lines) - SHOWN_LINES} more" if len(lines) > SHOWN_LINES else "")


def _more(lines: list[int]) -> str:
    return f", and at lines {_lines(lines)}" if lines else ""
