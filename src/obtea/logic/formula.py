"""Goal formulas: ground atoms, literals and the connectives ¬, ∧, ∨.

Formulas are immutable, hashable values; ``And`` and ``Or`` are n-ary (two or more parts)
and keep the order and nesting they were written with, so printing and re-parsing a formula
gives back an equal value.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass
from typing import Union


@dataclass(frozen=True, order=True)
class Atom:
    """A ground atom ``predicate(arg1,...)``; an atom without arguments prints bare."""

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        if not self.args:
            return self.predicate
        return f"{self.predicate}({','.join(self.args)})"

    def dataset_name(self) -> str:
        """The paper dataset's spelling: predicate and arguments joined by ``_``."""
        return "_".join((self.predicate, *self.args))

    @classmethod
    def from_text(cls, text: str) -> Atom:
        """Read ``P(a,b)`` or a bare name; anything else is taken as an opaque name."""
        text = text.strip()
        if text.endswith(")") and "(" in text:
            predicate, _, rest = text.partition("(")
            args = tuple(a.strip() for a in rest[:-1].split(",") if a.strip())
            return cls(predicate.strip(), args)
        return cls(text)


@dataclass(frozen=True, order=True)
class Literal:
    """An atom or its negation; ``~On(Coffee,Table1)`` prints with a leading ``~``."""

    atom: Atom
    positive: bool = True

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"~{self.atom}"

    def negated(self) -> Literal:
        return Literal(self.atom, not self.positive)

    @classmethod
    def from_text(cls, text: str) -> Literal:
        """Read ``P(a)`` or ``~P(a)`` (the literal syntax of problem files)."""
        text = text.strip()
        if text.startswith("~"):
            return cls(Atom.from_text(text[1:]), False)
        return cls(Atom.from_text(text), True)


@dataclass(frozen=True)
class Not:
    """Negation of a formula."""

    operand: Formula


@dataclass(frozen=True)
class And:
    """Conjunction of two or more formulas."""

    operands: tuple[Formula, ...]

    def __post_init__(self) -> None:
        if len(self.operands) < 2:
            raise ValueError("And needs at least two operands")


@dataclass(frozen=True)
class Or:
    """Disjunction of two or more formulas."""

    operands: tuple[Formula, ...]

    def __post_init__(self) -> None:
        if len(self.operands) < 2:
            raise ValueError("Or needs at least two operands")


Formula = Union[Atom, Not, And, Or]  # noqa: UP007 (an alias used at run time, Python 3.10 included)


def conjunction(parts: list[Formula]) -> Formula:
    """``And`` of the parts, or the single part itself."""
    return parts[0] if len(parts) == 1 else And(tuple(parts))


def disjunction(parts: list[Formula]) -> Formula:
    """``Or`` of the parts, or the single part itself."""
    return parts[0] if len(parts) == 1 else Or(tuple(parts))


def atoms(formula: Formula) -> Iterator[Atom]:
    """The atoms of a formula, in order of first appearance, without repeats."""
    seen: set[Atom] = set()
    stack = [formula]
    order: list[Atom] = []
    while stack:
        node = stack.pop()
        if isinstance(node, Atom):
            if node not in seen:
                seen.add(node)
                order.append(node)
        elif isinstance(node, Not):
            stack.append(node.operand)
        else:
            stack.extend(reversed(node.operands))
    return iter(order)


def evaluate(formula: Formula, true_atoms: set[Atom] | frozenset[Atom]) -> bool:
    """Truth value under the closed-world assignment where exactly ``true_atoms`` hold."""
    if isinstance(formula, Atom):
        return formula in true_atoms
    if isinstance(formula, Not):
        return not evaluate(formula.operand, true_atoms)
    if isinstance(formula, And):
        return all(evaluate(part, true_atoms) for part in formula.operands)
    return any(evaluate(part, true_atoms) for part in formula.operands)


def literal_formula(literal: Literal) -> Formula:
    """The formula of one literal: the atom, or its negation."""
    return literal.atom if literal.positive else Not(literal.atom)
