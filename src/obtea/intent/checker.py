"""Checking a model's answer: does it parse, and does it only use what the domain has?

Two checkers, as in the paper:

* the **syntax** checker parses the answer with :func:`obtea.logic.parse_goal` (either goal
  syntax) and reports the column of the first error;
* the **semantic** checker looks at every atom with the domain's own goal validation
  (:func:`obtea.domain.goals.validate_atom`: unknown predicate, unknown object, an object of
  the wrong type for that argument, the wrong number of arguments), and adds what only a
  model's answer needs: a bare object used as a condition, the arguments of an unknown
  predicate, and a goal that can never hold (``A & ~A``). Every name problem carries the
  closest valid names, which the feedback passes on to the model.

An answer is *grammatical* (the paper's GA) when both find nothing.

Dataset-style names are split at underscores, so an object whose name contains ``_`` comes
out in pieces; the semantic checker joins the pieces back when that gives objects of the
right types (``On_paper_cup_table_1`` → ``On(paper_cup,table_1)``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..domain.goals import GoalProblem, suggest_objects, validate_atom
from ..domain.model import Domain
from ..errors import GoalSyntaxError
from ..logic import And, Atom, Formula, Not, Or, atoms, dnf, parse_goal
from .grammar import goal_predicates

#: Problem kinds, in the order the feedback lists them.
KINDS = ("syntax", "predicate", "object", "type", "arity", "literal", "unsatisfiable", "anchor", "negation")


@dataclass(frozen=True)
class Problem:
    """One thing wrong with an answer.

    ``name`` is the offending text: the token where parsing failed (``syntax``), the unknown
    predicate or object, or the malformed literal in the dataset spelling (``type``,
    ``arity``, ``literal``). ``suggestions`` are valid names close to it, best first.
    """

    kind: str
    name: str
    message: str
    suggestions: tuple[str, ...] = ()
    column: int | None = None

    def to_json(self) -> dict:
        data = {"kind": self.kind, "name": self.name, "message": self.message,
                "suggestions": list(self.suggestions)}
        if self.column is not None:
            data["column"] = self.column
        return data


@dataclass(frozen=True)
class CheckResult:
    """The checked answer: the formula (``None`` when it does not parse) and its problems."""

    text: str
    goal: Formula | None
    problems: tuple[Problem, ...] = field(default=())

    @property
    def valid(self) -> bool:
        return self.goal is not None and not self.problems


def extract_formula(answer: str) -> str:
    """The formula part of a raw answer: without code fences, a ``Goal:`` label or later lines.

    Models asked for "only the formula" still wrap it now and then; this removes the
    wrapping, never changes the formula itself.
    """
    lines = [line.strip() for line in answer.strip().splitlines()]
    lines = [line for line in lines if line and not line.startswith("```")]
    text = lines[0] if lines else ""
    text = text.strip("`").strip()
    for label in ("goal:", "formula:", "answer:"):
        if text.lower().startswith(label):
            text = text[len(label):].strip()
    return text


def check_syntax(text: str, domain: Domain) -> tuple[Formula | None, list[Problem]]:
    """Parse ``text`` against the domain's predicate names; a syntax error becomes a problem."""
    try:
        return parse_goal(text, domain.predicate_names()), []
    except GoalSyntaxError as err:
        reason = str(err).split("\n", 1)[0].removeprefix("goal syntax error at ")
        return None, [Problem("syntax", _token_at(text, err.column), f"syntax error at {reason}",
                              column=err.column)]


def _token_at(text: str, column: int) -> str:
    """The text at a 1-based column up to the next space (one character for an operator)."""
    rest = text[column - 1:]
    if not rest:
        return ""
    if not (rest[0].isalnum() or rest[0] == "_"):
        return rest[0]
    end = 0
    while end < len(rest) and (rest[end].isalnum() or rest[end] in "_.-"):
        end += 1
    return rest[:end]


class _Signatures:
    """What the semantic checker needs of a domain beyond :func:`validate_atom`."""

    def __init__(self, domain: Domain):
        self.domain = domain
        self.predicates = goal_predicates(domain)
        self.domains = {name: [set(d) for d in domain.parameter_domains(name)] for name in domain.predicates}


def check_semantics(formula: Formula, domain: Domain) -> tuple[Formula, list[Problem]]:
    """All name, type and arity problems of ``formula``, and the formula with split object
    names joined back (unchanged when nothing needed joining)."""
    signatures = _Signatures(domain)
    problems: list[Problem] = []
    replacements: dict[Atom, Atom] = {}
    for atom in atoms(formula):
        fixed, found = _check_atom(atom, signatures)
        problems.extend(found)
        if fixed != atom:
            replacements[atom] = fixed
    if replacements:
        formula = _replace_atoms(formula, replacements)
    if not problems and not dnf(formula):
        problems.append(_unsatisfiable(formula))
    return formula, problems


def check_goal(answer: str, domain: Domain) -> CheckResult:
    """Run both checkers on a raw model answer."""
    text = extract_formula(answer)
    formula, problems = check_syntax(text, domain)
    if formula is None:
        return CheckResult(text, None, tuple(problems))
    formula, problems = check_semantics(formula, domain)
    return CheckResult(text, formula, tuple(problems))


def _check_atom(atom: Atom, sig: _Signatures) -> tuple[Atom, list[Problem]]:
    """The problems of one atom (by :func:`obtea.domain.goals.validate_atom`), after joining
    split object names back; a bare object and the arguments of an unknown dataset-style
    predicate are looked at too, so the feedback can name everything at once."""
    domain = sig.domain
    literal = atom.dataset_name()
    predicate = domain.predicates.get(atom.predicate)
    if predicate is None:
        name, args = atom.predicate, atom.args
        if not args and "_" in name:  # dataset spelling with an unknown predicate
            name, *rest = name.split("_")
            args = tuple(rest)
        if not args and name in domain.objects:
            return atom, [Problem(
                "literal", name,
                f"{name} is an object, not a condition; write a condition about it, "
                f"such as {_example_use(name, sig)}",
                _predicates_taking(name, sig),
            )]
    elif len(atom.args) != predicate.arity:
        regrouped = _regroup(atom.args, sig.domains[atom.predicate])
        if regrouped is not None:
            atom = Atom(atom.predicate, regrouped)
    problems = [_problem(found, atom, sig) for found in validate_atom(domain, atom)]
    if predicate is None:
        problems += [
            Problem("object", arg, f"unknown object {arg!r} in {literal}", suggest_objects(domain, arg, list(domain.objects)))
            for arg in args if arg not in domain.objects
        ]
    return atom, problems


def _problem(found: GoalProblem, atom: Atom, sig: _Signatures) -> Problem:
    """A domain goal problem as the intent stage reports it: malformed literals by their
    dataset spelling, and something valid to offer where spelling finds nothing close."""
    literal = atom.dataset_name()
    name = literal if found.kind in ("type", "arity") else found.name
    message = found.message if literal in found.message else f"{found.message} in {literal}"
    suggestions = found.suggestions
    if found.kind == "arity":
        suggestions = (_pattern(atom.predicate, sig),)
    elif found.kind == "type" and not suggestions and found.position is not None:
        suggestions = tuple(sig.domain.parameter_domains(atom.predicate)[found.position - 1][:3])
    return Problem(found.kind, name, message, suggestions)


def _pattern(predicate: str, sig: _Signatures) -> str:
    """``On_<item>_<place>``: how a predicate's literals are written."""
    parameters = sig.domain.predicates[predicate].parameters
    return "_".join([predicate, *(f"<{p.type}>" for p in parameters)])


def _regroup(parts: tuple[str, ...], domains: list[set[str]]) -> tuple[str, ...] | None:
    """Join consecutive ``parts`` with ``_`` into one object per parameter, if possible."""
    if len(parts) < len(domains) or not domains:
        return None

    def search(start: int, index: int) -> tuple[str, ...] | None:
        if index == len(domains):
            return () if start == len(parts) else None
        for end in range(start + 1, len(parts) - (len(domains) - index - 1) + 1):
            name = "_".join(parts[start:end])
            if name in domains[index]:
                rest = search(end, index + 1)
                if rest is not None:
                    return (name, *rest)
        return None

    return search(0, 0)


def _predicates_taking(obj: str, sig: _Signatures) -> tuple[str, ...]:
    return tuple(
        name for name in sig.predicates if any(obj in allowed for allowed in sig.domains[name])
    )[:3]


def _example_use(obj: str, sig: _Signatures) -> str:
    """A literal pattern using ``obj``: ``On_Coffee_<place>``."""
    for name in sig.predicates:
        for index, allowed in enumerate(sig.domains[name]):
            if obj in allowed:
                parts = _pattern(name, sig).split("_")
                parts[index + 1] = obj
                return "_".join(parts)
    return f"<predicate>_{obj}"


def _unsatisfiable(formula: Formula) -> Problem:
    clashes = sorted({a.dataset_name() for a in atoms(formula)})
    return Problem(
        "unsatisfiable", "",
        "the goal can never hold: every alternative asks for a condition and its negation "
        f"(atoms: {', '.join(clashes)})",
    )


def _replace_atoms(formula: Formula, mapping: dict[Atom, Atom]) -> Formula:
    if isinstance(formula, Atom):
        return mapping.get(formula, formula)
    if isinstance(formula, Not):
        return Not(_replace_atoms(formula.operand, mapping))
    parts = tuple(_replace_atoms(part, mapping) for part in formula.operands)
    return And(parts) if isinstance(formula, And) else Or(parts)
