"""The small text syntax of native domain files: typed parameters, atom and literal templates.

* parameter: ``?o - item`` or ``?x - item|place`` (a bare ``?o`` has the root type);
* atom: ``On(?o,?p)``, ``Active(AC)``, ``Closed`` (no arguments);
* literal: an atom, ``~atom`` (also ``not atom``), or ``?x != ?y`` (a distinctness constraint).

Each parser raises :class:`ValueError` with a short reason; readers add the file and line.
"""

from __future__ import annotations

import re

from .model import ROOT_TYPE, AtomTemplate, LiteralTemplate, Parameter

NAME = r"[A-Za-z_][A-Za-z0-9_\-]*"
_TERM = rf"\??{NAME}|\*"
_ATOM = re.compile(rf"^\s*({NAME})\s*(?:\(\s*((?:{_TERM})(?:\s*,\s*(?:{_TERM}))*)?\s*\))?\s*$")
_PARAM = re.compile(rf"^\s*\?({NAME})\s*(?:-\s*({NAME}(?:\s*\|\s*{NAME})*))?\s*$")
_DISTINCT = re.compile(rf"^\s*(\??{NAME})\s*!=\s*(\??{NAME})\s*$")
_NEGATION = re.compile(r"^\s*(?:~|not\s+)", re.IGNORECASE)


def parse_parameter(text: str) -> Parameter:
    """``?o - item`` → ``Parameter("?o", "item")``."""
    match = _PARAM.match(text)
    if not match:
        raise ValueError(f"{text!r} is not a parameter; write ?name - type")
    kind = match.group(2) or ROOT_TYPE
    return Parameter("?" + match.group(1), "|".join(part.strip() for part in kind.split("|")))


def parse_atom(text: str) -> AtomTemplate:
    """``On(?o,Bar)`` → ``AtomTemplate("On", ("?o", "Bar"))``."""
    match = _ATOM.match(text)
    if not match:
        raise ValueError(f"{text!r} is not an atom; write Predicate(arg,...) or Predicate")
    args = tuple(a.strip() for a in match.group(2).split(",")) if match.group(2) else ()
    return AtomTemplate(match.group(1), args)


def parse_literal(text: str) -> LiteralTemplate | tuple[str, str]:
    """A literal template, or a ``(term, term)`` pair for ``?x != ?y``."""
    distinct = _DISTINCT.match(text)
    if distinct:
        return distinct.group(1), distinct.group(2)
    negation = _NEGATION.match(text)
    if negation:
        return LiteralTemplate(parse_atom(text[negation.end():]), positive=False)
    return LiteralTemplate(parse_atom(text), positive=True)


def is_variable(term: str) -> bool:
    return term.startswith("?")
