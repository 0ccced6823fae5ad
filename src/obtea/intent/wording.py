"""A goal formula in plain words, from the domain's predicate descriptions.

``On(Coffee,Table1) & ~Active(HallLight)`` over the café reads "Coffee stands on Table1, and
HallLight is not switched on". A predicate without a description is read from its name
(``at(milk,kitchen)`` -> "at milk kitchen"). People see this before the tree is planned, so
that a wrong reading is caught by the person who gave the instruction.
"""

from __future__ import annotations

import re

from ..domain.model import Domain
from ..logic import And, Atom, Formula, Not, Or
from .lexicon import name_words

_NEGATABLE = re.compile(r"\b(is|are|has|holds)\b")


def atom_words(atom: Atom, domain: Domain) -> str:
    """One atom in words: its predicate's description with the arguments filled in."""
    predicate = domain.predicates.get(atom.predicate)
    if predicate is None or not predicate.description:
        return " ".join([*name_words(atom.predicate), *atom.args])
    text = predicate.description
    for param, arg in sorted(zip(predicate.parameters, atom.args), key=lambda pa: -len(pa[0].name)):
        text = text.replace(f"?{param.name.lstrip('?')}", arg)
    return re.sub(r"\s*\(.*?\)", "", text)


def goal_words(formula: Formula, domain: Domain) -> str:
    """``formula`` in words: "A, and B"; "either A or B"; "not A"."""
    if isinstance(formula, Atom):
        return atom_words(formula, domain)
    if isinstance(formula, Not):
        if isinstance(formula.operand, Atom):
            positive = atom_words(formula.operand, domain)
            negated, count = _NEGATABLE.subn(lambda m: f"{m.group(1)} not", positive, count=1)
            return negated if count else f"not: {positive}"
        return f"not ({goal_words(formula.operand, domain)})"
    parts = [_grouped(part, domain) for part in formula.operands]
    if isinstance(formula, And):
        return ", and ".join(parts)
    assert isinstance(formula, Or)
    return "either " + " or ".join(parts)


def _grouped(formula: Formula, domain: Domain) -> str:
    text = goal_words(formula, domain)
    return f"({text})" if isinstance(formula, (And, Or)) else text
