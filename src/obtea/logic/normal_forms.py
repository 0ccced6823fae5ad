"""Negation and disjunctive normal forms of goal formulas.

A DNF is a tuple of *terms*; a term is a frozenset of :class:`Literal` (a conjunction).
Terms that contain both ``p`` and ``~p`` are dropped (they can never hold) and so are terms
absorbed by a smaller term (``A | A & B`` is ``A``). Terms keep the order in which the
formula produces them, left to right, so the output is deterministic.
"""

from __future__ import annotations

from .formula import And, Atom, Formula, Literal, Not, Or, conjunction, disjunction, literal_formula

Term = frozenset[Literal]
DNF = tuple[Term, ...]


def nnf(formula: Formula) -> Formula:
    """Push negations down to the atoms (De Morgan) and remove double negations."""
    return _nnf(formula, positive=True)


def _nnf(formula: Formula, positive: bool) -> Formula:
    if isinstance(formula, Atom):
        return formula if positive else Not(formula)
    if isinstance(formula, Not):
        return _nnf(formula.operand, not positive)
    parts = [_nnf(part, positive) for part in formula.operands]
    keeps_connective = isinstance(formula, And) == positive
    return conjunction(parts) if keeps_connective else disjunction(parts)


def dnf(formula: Formula) -> DNF:
    """The DNF of ``formula`` as terms (frozensets of literals), absorbed and consistent.

    An unsatisfiable formula gives ``()``; a formula that is always true is not expressible
    over literals and cannot come out of a goal written with atoms only unless a term is
    empty, which the planner treats as "already holds".
    """
    return absorb(_dnf(nnf(formula)))


def _dnf(formula: Formula) -> list[Term]:
    if isinstance(formula, Atom):
        return [frozenset({Literal(formula, True)})]
    if isinstance(formula, Not):  # in NNF the operand is an atom
        return [frozenset({Literal(formula.operand, False)})]
    if isinstance(formula, Or):
        terms: list[Term] = []
        for part in formula.operands:
            terms.extend(_dnf(part))
        return terms
    product: list[Term] = [frozenset()]
    for part in formula.operands:
        product = [left | right for left in product for right in _dnf(part) if consistent(left | right)]
    return product


def consistent(term: Term) -> bool:
    """True when the term does not hold a literal together with its negation."""
    return not any(lit.negated() in term for lit in term if lit.positive)


def absorb(terms: list[Term] | tuple[Term, ...]) -> DNF:
    """Remove inconsistent, repeated and absorbed terms, keeping first-seen order."""
    kept: list[Term] = []
    for term in terms:
        if not consistent(term) or term in kept:
            continue
        if any(other < term for other in terms if consistent(other)):
            continue
        kept.append(term)
    return tuple(kept)


def dnf_formula(terms: DNF) -> Formula | None:
    """A formula for a DNF (``None`` for the empty, unsatisfiable DNF)."""
    if not terms:
        return None
    parts = []
    for term in terms:
        literals = sorted(term, key=str)
        parts.append(conjunction([literal_formula(lit) for lit in literals]) if literals else None)
    if any(part is None for part in parts):
        raise ValueError("a DNF with an empty term (always true) has no formula over literals")
    return disjunction(parts)


def term_text(term: Term) -> list[str]:
    """The literals of a term as strings, sorted, e.g. ``['On(Coffee,Table1)', '~Active(AC)']``."""
    return sorted((str(lit) for lit in term), key=lambda s: (s.lstrip("~"), s.startswith("~")))
