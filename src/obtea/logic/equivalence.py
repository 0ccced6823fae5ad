"""Exact logical equivalence of goal formulas (no sympy: its parser renames atoms like ``E``).

The truth table is evaluated with Python integers as bit vectors, one bit per assignment of
up to :data:`BLOCK_ATOMS` atoms at a time; the remaining atoms (up to
:data:`TRUTH_TABLE_LIMIT` in all) are enumerated block by block with constant columns.
Beyond that a small DPLL solver decides whether ``f xor g`` is satisfiable, on a Tseitin
encoding.
"""

from __future__ import annotations

import itertools

from .formula import And, Atom, Formula, Not, atoms

TRUTH_TABLE_LIMIT = 22
BLOCK_ATOMS = 14


def equivalent(left: Formula, right: Formula) -> bool:
    """True when the formulas have the same truth value under every assignment."""
    names = list(dict.fromkeys([*atoms(left), *atoms(right)]))
    if len(names) > TRUTH_TABLE_LIMIT:
        return not _satisfiable_xor(left, right)
    block, rest = names[:BLOCK_ATOMS], names[BLOCK_ATOMS:]
    columns = _truth_columns(block)
    full = (1 << (1 << len(block))) - 1
    for values in itertools.product((0, full), repeat=len(rest)):
        columns.update(zip(rest, values))
        if _evaluate_bits(left, columns, full) != _evaluate_bits(right, columns, full):
            return False
    return True


def _truth_columns(names: list[Atom]) -> dict[Atom, int]:
    """For n atoms, bit k of atom i's column is bit i of k: every assignment once."""
    size = 1 << len(names)
    columns = {}
    for i, name in enumerate(names):
        width = 1 << (i + 1)
        pattern = ((1 << (1 << i)) - 1) << (1 << i)  # one period: 2^i zeros, then 2^i ones
        while width < size:  # repeat the period by doubling
            pattern |= pattern << width
            width <<= 1
        columns[name] = pattern
    return columns


def _evaluate_bits(formula: Formula, columns: dict[Atom, int], full: int) -> int:
    if isinstance(formula, Atom):
        return columns[formula]
    if isinstance(formula, Not):
        return full ^ _evaluate_bits(formula.operand, columns, full)
    values = [_evaluate_bits(part, columns, full) for part in formula.operands]
    result = values[0]
    for value in values[1:]:
        result = result & value if isinstance(formula, And) else result | value
    return result


# --- DPLL over a Tseitin encoding, for formulas with many atoms -------------------------

Clause = tuple[int, ...]


class _Encoder:
    def __init__(self) -> None:
        self.variables: dict[object, int] = {}
        self.clauses: list[Clause] = []
        self._fresh = itertools.count(1)

    def var(self, key: object) -> int:
        if key not in self.variables:
            self.variables[key] = next(self._fresh)
        return self.variables[key]

    def encode(self, formula: Formula) -> int:
        """A variable equivalent to ``formula`` (clauses added for the definition)."""
        if isinstance(formula, Atom):
            return self.var(formula)
        if isinstance(formula, Not):
            return -self.encode(formula.operand)
        parts = [self.encode(part) for part in formula.operands]
        out = self.var(object())
        if isinstance(formula, And):
            for part in parts:
                self.clauses.append((-out, part))
            self.clauses.append((out, *(-p for p in parts)))
        else:
            for part in parts:
                self.clauses.append((out, -part))
            self.clauses.append((-out, *parts))
        return out


def _satisfiable_xor(left: Formula, right: Formula) -> bool:
    encoder = _Encoder()
    a, b = encoder.encode(left), encoder.encode(right)
    encoder.clauses += [(a, b), (-a, -b)]  # exactly one of them holds
    return _dpll(encoder.clauses, {})


def _dpll(clauses: list[Clause], assignment: dict[int, bool]) -> bool:
    clauses = list(clauses)
    while True:
        simplified = []
        unit = None
        for clause in clauses:
            remaining = []
            satisfied = False
            for lit in clause:
                value = assignment.get(abs(lit))
                if value is None:
                    remaining.append(lit)
                elif value == (lit > 0):
                    satisfied = True
                    break
            if satisfied:
                continue
            if not remaining:
                return False
            if len(remaining) == 1 and unit is None:
                unit = remaining[0]
            simplified.append(tuple(remaining))
        if not simplified:
            return True
        clauses = simplified
        if unit is None:
            break
        assignment = {**assignment, abs(unit): unit > 0}
    variable = abs(min(clauses, key=len)[0])  # branch inside a shortest clause
    return any(_dpll(clauses, {**assignment, variable: value}) for value in (True, False))
