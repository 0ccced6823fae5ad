"""Goal formulas: AST, parser for both surface syntaxes, NNF/DNF, equivalence, printing."""

from .equivalence import equivalent
from .formula import And, Atom, Formula, Literal, Not, Or, atoms, evaluate
from .normal_forms import DNF, Term, absorb, dnf, dnf_formula, nnf, term_text
from .parser import parse_goal
from .printing import to_text

__all__ = [
    "DNF", "And", "Atom", "Formula", "Literal", "Not", "Or", "Term", "absorb", "atoms",
    "dnf", "dnf_formula", "equivalent", "evaluate", "nnf", "parse_goal", "term_text", "to_text",
]
