"""Negation and disjunctive normal forms of goal formulas.

A DNF is a tuple of *terms*; a term is a frozenset of :class:`Literal` (a conjunction).
Terms that contain both ``p`` and ``~p`` are dropped (they can never hold) and so are terms
absorbed by a smaller term (``A | A & B`` is ``A``). Terms keep the order in which the
formula produces them, left to right, so the output is deterministic.

The number of terms can grow exponentially (``(a1 | b1) & ... & (an | bn)`` has ``2**n``), so
:func:`dnf` computes the size the expansion would reach before expanding and refuses a goal
above ``max_terms`` (:data:`MAX_DNF_TERMS` by default) with that number.
"""

from __future__ import annotations

from ..errors import LimitExceededError
from ..subset_index import SubsetIndex
from .formula import And, Atom, Formula, Literal, Not, Or, conjunction, disjunction, literal_formula

#: Most terms a goal's DNF may have (docs/ERRORS.md).
MAX_DNF_TERMS = 10_000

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


def dnf(formula: Formula, max_terms: int | None = MAX_DNF_TERMS) -> DNF:
    """The DNF of ``formula`` as terms (frozensets of literals), absorbed and consistent.

    An unsatisfiable formula gives ``()``; a formula that is always true is not expressible
    over literals and cannot come out of a goal written with atoms only unless a term is
    empty, which the planner treats as "already holds". Raises :class:`LimitExceededError`
    when the expansion would produce more than ``max_terms`` terms (``None``: no limit).
    """
    term = _literal_conjunction(formula)
    if term is not None:
        return (term,) if consistent(term) else ()
    normal = nnf(formula)
    if max_terms is not None:
        size = dnf_size(normal)
        if size > max_terms:
            shown = f"{size:,}" if size < 10**15 else f"about 10^{len(str(size)) - 1}"
            raise LimitExceededError(
                f"the goal's DNF would have {shown} terms, more than the limit of {max_terms:,}; "
                "write the goal with fewer disjunctions inside conjunctions"
            )
    return absorb(_dnf(normal))


def _literal_conjunction(formula: Formula) -> Term | None:
    """The one term of a literal or a conjunction of literals (the shape of most goals: every
    random-set goal, most café goals), ``None`` for any other formula. Such a formula is its
    own DNF, so the general expansion, its size check and the absorption are skipped: on small
    tasks they took a fifth of a whole planning call."""
    parts = formula.operands if isinstance(formula, And) else (formula,)
    term: list[Literal] = []
    for part in parts:
        if isinstance(part, Atom):
            term.append(Literal(part, True))
        elif isinstance(part, Not) and isinstance(part.operand, Atom):
            term.append(Literal(part.operand, False))
        else:
            return None
    return frozenset(term)


def dnf_size(formula: Formula) -> int:
    """How many terms expanding the NNF ``formula`` produces before contradictory and
    absorbed terms are removed: 1 per literal, sums over ``|``, products over ``&``."""
    if isinstance(formula, (Atom, Not)):
        return 1
    sizes = [dnf_size(part) for part in formula.operands]
    if isinstance(formula, Or):
        return sum(sizes)
    product = 1
    for size in sizes:
        product *= size
    return product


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
    # A conjunction: its literal parts form one term at once; only the other parts multiply.
    base: set[Literal] = set()
    compound: list[Formula] = []
    for part in formula.operands:
        if isinstance(part, Atom):
            base.add(Literal(part, True))
        elif isinstance(part, Not):
            base.add(Literal(part.operand, False))
        else:
            compound.append(part)
    start = frozenset(base)
    if not consistent(start):
        return []
    product: list[Term] = [start]
    for part in compound:
        factor = _dnf(part)
        product = [term for left in product for right in factor if consistent(term := left | right)]
    return product


def consistent(term: Term) -> bool:
    """True when the term does not hold a literal together with its negation."""
    positive = {lit.atom for lit in term if lit.positive}
    return len(positive) == len(term) or not any(lit.atom in positive for lit in term if not lit.positive)


def absorb(terms: list[Term] | tuple[Term, ...]) -> DNF:
    """Remove inconsistent, repeated and absorbed terms, keeping first-seen order.

    Terms are visited smallest first; a term is absorbed when a kept term is a subset of it,
    which a set-trie answers without comparing every pair.
    """
    unique = dict.fromkeys(term for term in terms if consistent(term))
    numbers: dict[Literal, int] = {}
    index = SubsetIndex()
    kept: set[Term] = set()
    for term in sorted(unique, key=len):  # stable: equal sizes keep their order
        encoded = [numbers.setdefault(lit, len(numbers)) for lit in term]
        if not index.has_subset_of(encoded):
            index.add(encoded)
            kept.add(term)
    return tuple(term for term in unique if term in kept)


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
