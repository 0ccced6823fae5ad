"""Checking a goal formula against a domain: every predicate, object, arity and type.

:func:`validate_goal` returns *all* problems (the intent stage's semantic checker turns them
into feedback for the language model); :func:`check_goal` raises the first as an error.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..errors import DomainError, ObteaError, UnknownNameError
from ..logic import Atom, Formula, atoms
from ..suggest import closest_names
from .model import Domain

KINDS = ("predicate", "object", "arity", "type")


@dataclass(frozen=True)
class GoalProblem:
    """One problem of a goal atom.

    ``kind`` is ``predicate`` (unknown predicate), ``object`` (unknown object), ``arity``
    (wrong number of arguments) or ``type`` (an object outside the parameter's type);
    ``name`` is the offending predicate or object; ``suggestions`` the closest valid names
    (synonyms first); ``atom`` the goal atom as written; ``position`` the 1-based argument.
    """

    kind: str
    name: str
    atom: str
    message: str
    suggestions: tuple[str, ...] = ()
    position: int | None = None

    def error(self) -> ObteaError:
        """The exception a command reports for this problem."""
        if self.kind in ("predicate", "object"):
            error = UnknownNameError(self.kind, self.name, self.suggestions)
            error.args = (f"{error} (in goal atom {self.atom})",)
            return error
        hint = f"; did you mean {', '.join(self.suggestions)}?" if self.suggestions else ""
        return DomainError(f"goal atom {self.atom}: {self.message}{hint}")


def validate_goal(domain: Domain, formula: Formula) -> list[GoalProblem]:
    """All problems of the goal's atoms, in order of appearance (empty when valid)."""
    problems: list[GoalProblem] = []
    for atom in atoms(formula):
        problems.extend(validate_atom(domain, atom))
    return problems


def check_goal(domain: Domain, formula: Formula) -> None:
    """Raise the first problem of :func:`validate_goal` as an error."""
    problems = validate_goal(domain, formula)
    if problems:
        raise problems[0].error()


def validate_atom(domain: Domain, atom: Atom) -> list[GoalProblem]:
    """The problems of one goal atom."""
    text = str(atom)
    pred = domain.predicates.get(atom.predicate)
    if pred is None:
        return [_unknown_predicate(domain, atom)]
    if len(atom.args) != pred.arity:
        return [GoalProblem(
            "arity", atom.predicate, text,
            f"{atom.predicate} takes {pred.arity} argument(s) ({pred.signature()}), not {len(atom.args)}",
        )]
    problems = []
    for position, (arg, param) in enumerate(zip(atom.args, pred.parameters), start=1):
        valid = domain.objects_of_type(param.type)
        kind = domain.objects.get(arg)
        if kind is None:
            problems.append(GoalProblem(
                "object", arg, text, f"unknown object {arg!r}", suggest_objects(domain, arg, valid), position,
            ))
        elif not domain.is_subtype(kind, param.type):
            problems.append(GoalProblem(
                "type", arg, text,
                f"argument {position} of {atom.predicate} must be of type {param.type}; {arg} is of type {kind}",
                suggest_objects(domain, arg, valid), position,
            ))
    return problems


def suggest_objects(domain: Domain, name: str, valid: list[str], limit: int = 3) -> tuple[str, ...]:
    """Closest valid objects for a wrong name: a synonym's object first, then by spelling."""
    found: list[str] = []
    phrase = name.lower()
    spaced = "".join(" " + c.lower() if c.isupper() else c for c in name).strip().replace("_", " ")
    for key in (phrase, spaced):
        target = domain.synonyms.get(key)
        if target is not None and target in valid and target not in found:
            found.append(target)
    found.extend(s for s in closest_names(name, valid, limit) if s not in found)
    return tuple(found[:limit])


def _unknown_predicate(domain: Domain, atom: Atom) -> GoalProblem:
    """An unknown predicate; a dataset-style name that did not split (``Onn_Coffee_Bar``)
    is reported by its first part."""
    name = atom.predicate
    if not atom.args and "_" in name:
        name = name.split("_", 1)[0]
    suggestions = closest_names(name, domain.predicate_names())
    return GoalProblem("predicate", name, str(atom), f"unknown predicate {name!r}", suggestions)
