"""Goal formulas of a domain: reading them (:func:`resolve_goal`, either syntax), and checking
them against it: every predicate, object, arity and type.

:func:`validate_goal` returns *all* problems (the intent stage's semantic checker turns them
into feedback for the language model); :func:`check_goal` raises the first as an error.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..errors import DomainError, ObteaError, UnknownNameError, UnreachableGoalError
from ..logic import Atom, Formula, Not, atoms, parse_goal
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


def resolve_goal(domain: Domain, goal: str | Formula | None) -> Formula | None:
    """The goal as a validated formula: parsed from text (either syntax) or taken as given;
    the domain's own goal when ``goal`` is None."""
    if goal is None:
        return domain.goal  # checked by the domain's reader
    if isinstance(goal, str) and domain.pddl is not None and _PDDL_GOAL.match(goal):
        from .pddl import parse_pddl_goal

        formula = parse_pddl_goal(goal, domain)
        if formula is False:  # e.g. (= a b): no state reaches it
            raise UnreachableGoalError(f"--goal {goal}: the goal is false in every state")
        if formula is True:
            raise DomainError(f"--goal {goal}: the goal is true in every state; there is nothing to do")
    elif isinstance(goal, str):
        formula = parse_goal(goal, domain.predicate_names())
    else:
        formula = goal
    if domain.case_insensitive:
        formula = canonical_names(domain, formula)
    check_goal(domain, formula)
    return formula


_PDDL_GOAL = re.compile(r"^\s*\(\s*(?:(?:and|or|not|imply|exists|forall)\s*\(|[^\s(),&|~!]+\s+[^\s(),&|~!])",
                        re.IGNORECASE)  # (and (...)) or (pred arg ...), not (A & B) nor (P(a))


def canonical_names(domain: Domain, formula: Formula) -> Formula:
    """The formula with predicates and objects in the domain's spelling, matched without
    regard to case (PDDL names are case-insensitive: ``At(Cup,Dining)`` is ``at(cup,dining)``)."""
    predicates = {name.lower(): name for name in domain.predicates}
    objects = {name.lower(): name for name in domain.objects}

    def rename(node: Formula) -> Formula:
        if isinstance(node, Atom):
            return Atom(predicates.get(node.predicate.lower(), node.predicate),
                        tuple(objects.get(arg.lower(), arg) for arg in node.args))
        if isinstance(node, Not):
            return Not(rename(node.operand))
        return type(node)(tuple(rename(part) for part in node.operands))

    return rename(formula)


def true_static_goal_atoms(domain: Domain, formula: Formula) -> list[str]:
    """The goal's atoms of static predicates that hold initially (so always)."""
    static = set(domain.static_predicates())
    facts = {str(Atom.from_text(text)) for text in domain.init}
    return [str(atom) for atom in atoms(formula) if atom.predicate in static and str(atom) in facts]
