"""Printing formulas back in either surface syntax with the fewest parentheses.

Precedence is ``~`` > ``&`` > ``|``. A nested ``And`` inside an ``And`` (and ``Or`` inside
``Or``) is parenthesised so that parsing the text rebuilds the same nesting.
"""

from __future__ import annotations

from typing import Literal as Style

from .formula import And, Atom, Formula, Not, Or

_PRECEDENCE = {Or: 1, And: 2, Not: 3, Atom: 4}


def to_text(formula: Formula, style: Style["paper", "dataset"] = "paper") -> str:
    """Render ``formula``: ``paper`` gives ``On(Coffee,Table1)``, ``dataset`` ``On_Coffee_Table1``."""
    if isinstance(formula, Atom):
        return str(formula) if style == "paper" else formula.dataset_name()
    if isinstance(formula, Not):
        inner = to_text(formula.operand, style)
        if isinstance(formula.operand, (And, Or)):
            inner = f"({inner})"
        return f"~{inner}"
    symbol = " & " if isinstance(formula, And) else " | "
    parts = []
    for operand in formula.operands:
        text = to_text(operand, style)
        if _PRECEDENCE[type(operand)] <= _PRECEDENCE[type(formula)]:
            text = f"({text})"
        parts.append(text)
    return symbol.join(parts)
