"""The order in which sympy prints the terms of a DNF, for reproducing the paper's code.

The reference implementation plans the terms of ``str(sympy.to_dnf(goal, simplify=True))``
left to right and runs the first reachable one, so which term executes depends on sympy's
printing order. sympy keeps the arguments of ``Or``/``And`` in its canonical order: first by
the number of nodes of the expression tree (a symbol 1, ``~x`` 2, ``x & y`` 3, ...), then by
the default sort key (class, then the number of arguments, then the arguments' keys; symbols
before negations, symbols by name). Atoms are named the dataset's way (``On_Coffee_Table1``).
This module computes that order without sympy.
"""

from __future__ import annotations

from .formula import Literal
from .normal_forms import DNF, Term

_SYMBOL, _NOT, _AND = (2, 0, "Symbol"), (5, 0, "Not"), (5, 0, "And")


def _literal_key(lit: Literal) -> tuple:
    symbol = (_SYMBOL, (1, (lit.atom.dataset_name(),)))
    return symbol if lit.positive else (_NOT, (1, (symbol,)))


def _literal_nodes(lit: Literal) -> int:
    return 1 if lit.positive else 2


def _ordered_literals(term: Term) -> list[Literal]:
    return sorted(term, key=lambda lit: (_literal_nodes(lit), _literal_key(lit)))


def _term_key(term: Term) -> tuple:
    literals = _ordered_literals(term)
    if len(literals) == 1:
        return _literal_nodes(literals[0]), _literal_key(literals[0])
    nodes = 1 + sum(_literal_nodes(lit) for lit in literals)
    return nodes, (_AND, (len(literals), tuple(_literal_key(lit) for lit in literals)))


def sympy_term_order(terms: DNF) -> DNF:
    """``terms`` in the order sympy prints them in an ``Or`` (a lone term stays as it is)."""
    return tuple(sorted(terms, key=_term_key))
