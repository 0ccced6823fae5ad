"""Splitting ground names into a schema and arguments, and making safe node-type identifiers.

Ground atoms print as ``On(Coffee,Table1)``; ground actions as ``PutDown(Coffee,Table1)``, and
the café paper protocol adds a copy index after the parenthesis (``MoveTo(Bar)0``). Exporters
need the predicate or schema name and the arguments separately, and identifiers that every
target accepts (BehaviorTree.CPP forbids `` \\t\\n\\r<>&"'/\\\\:*?|.`` in IDs and port names).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ...logic import Atom

_GROUND = re.compile(r"^(?P<head>[^()]+)\((?P<args>[^()]*)\)(?P<suffix>[^()]*)$")
_NOT_IDENT = re.compile(r"[^A-Za-z0-9_]+")


@dataclass(frozen=True)
class GroundName:
    """A ground atom or action name taken apart: ``MoveTo(Bar)0`` → ``MoveTo``, ``(Bar,)``, ``0``."""

    text: str
    schema: str
    args: tuple[str, ...]
    suffix: str = ""


def split_ground_name(text: str) -> GroundName:
    """Take a ground name apart; a name without parentheses is a schema without arguments."""
    text = text.strip()
    match = _GROUND.match(text)
    if match is None:
        return GroundName(text, text, ())
    atom = Atom.from_text(f"{match['head']}({match['args']})")
    return GroundName(text, atom.predicate, atom.args, match["suffix"].strip())


def identifier(text: str) -> str:
    """``text`` as a C-style identifier: runs of other characters become one ``_``.

    ``On(Coffee,Table1)`` → ``On_Coffee_Table1``, ``MoveTo(Bar)0`` → ``MoveTo_Bar_0``,
    ``pick-up`` → ``pick_up``; a leading digit gets a ``_`` in front.
    """
    ident = _NOT_IDENT.sub("_", text).strip("_") or "_"
    return f"_{ident}" if ident[0].isdigit() else ident


def unique(candidate: str, taken: set[str], separator: str = "_") -> str:
    """``candidate``, or ``candidate_2``, ``candidate_3``... (``separator`` before the number)
    whichever is not in ``taken`` (then added)."""
    name, n = candidate, 1
    while name in taken:
        n += 1
        name = f"{candidate}{separator}{n}"
    taken.add(name)
    return name
