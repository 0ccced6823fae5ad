"""Mapping the leaves of a BehaviorTree.CPP tree to a task's atoms and ground actions.

A leaf written by obtea is found exactly: its node type and ports (or, in the flat form, its
node type alone) are what the exporter writes for one atom or ground action. A leaf written
by someone else is matched more loosely, in this order:

1. node type and port names as obtea would write them (``<On o="Cup" p="Table1"/>``);
2. a flat node type (``On_Cup_Table1``);
3. the ``name`` attribute as a ground name (``name="On(Cup,Table1)"``);
4. the node type, ignoring case and ``_``, with the port values taken in the order written
   (``<moveto target="Table1"/>`` → ``MoveTo(Table1)``).

A leaf's kind, when the XML states it, must agree (a ``<Condition>`` is never grounded to an
action). Among copies of one action (the café paper protocol's ``MoveTo(Bar)0``,
``MoveTo(Bar)1``) the one named by ``name`` wins, else the cheapest. Whatever matches nothing
is reported with the closest node types.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass
from typing import TYPE_CHECKING

from ..strips import Action, Task
from ..suggest import closest_names
from .btcpp_xml import Leaf
from .export.btcpp import NodeTypes

if TYPE_CHECKING:
    from ..domain.model import Domain


@dataclass(frozen=True)
class Grounded:
    """A leaf's meaning: a condition on ``atom`` or the ground ``action``; ``how`` it matched."""

    kind: str
    text: str
    atom: int | None = None
    action: Action | None = None
    how: str = "ports"


def _loose(node_id: str) -> str:
    return node_id.replace("_", "").lower()


class LeafGrounder:
    """Indexes a task's atoms and actions by the node types and ports obtea writes for them."""

    def __init__(self, task: Task, domain: Domain | None = None):
        self.task = task
        ports_types, flat_types = NodeTypes(domain, flat=False), NodeTypes(domain, flat=True)
        self.by_ports: dict[tuple, list[Grounded]] = defaultdict(list)
        self.by_flat: dict[str, list[Grounded]] = defaultdict(list)
        self.by_name: dict[str, list[Grounded]] = defaultdict(list)
        self.by_values: dict[tuple, list[Grounded]] = defaultdict(list)
        entries = [("Condition", name, Grounded("Condition", name, atom=atom))
                   for atom, name in enumerate(task.atoms.names())]
        entries += [("Action", a.name, Grounded("Action", a.name, action=a)) for a in task.actions]
        for kind, text, grounded in entries:
            node_type, ports = ports_types.leaf(kind, text)
            self.by_ports[(node_type.id, tuple(sorted(ports.items())))].append(grounded)
            self.by_values[(_loose(node_type.id), tuple(ports.values()))].append(grounded)
            self.by_flat[flat_types.leaf(kind, text)[0].id].append(grounded)
            self.by_name[text].append(grounded)
        self.node_ids = sorted({key[0] for key in self.by_ports})

    def ground(self, leaf: Leaf) -> Grounded | str:
        """The leaf's meaning, or why it has none (a one-line reason)."""
        attempts = (
            ("ports", self.by_ports.get((leaf.id, tuple(sorted(leaf.ports.items()))))),
            ("flat", self.by_flat.get(leaf.id) if not leaf.ports else None),
            ("name", self.by_name.get((leaf.name or "").strip())),
            ("position", self.by_values.get((_loose(leaf.id), tuple(leaf.ports.values())))),
        )
        for how, candidates in attempts:
            candidates = [c for c in candidates or () if leaf.kind in ("?", c.kind)]
            if candidates:
                return self._pick(candidates, leaf, how)
        hint = closest_names(leaf.id, self.node_ids)
        known = any(_loose(leaf.id) == _loose(node_id) for node_id in self.node_ids)
        what = "no atom or action of the task has these ports" if known else "no predicate or action schema of the task is called so"
        return f"{leaf.label}: {what}" + (f" (closest: {', '.join(hint)})" if hint and not known else "")

    @staticmethod
    def _pick(candidates: list[Grounded], leaf: Leaf, how: str) -> Grounded:
        named = [c for c in candidates if c.text == leaf.name]
        best = named[0] if named else min(candidates, key=lambda c: c.action.cost if c.action else 0)
        return Grounded(best.kind, best.text, best.atom, best.action, how)
