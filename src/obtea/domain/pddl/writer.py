"""Writing a ground task as a PDDL domain + problem (for Fast Downward and other planners).

Each ground action becomes a parameterless PDDL action; each atom ``On(Coffee,Table1)``
becomes ``(On Coffee Table1)`` over constants, so the files stay readable. Requirements are
``:strips :negative-preconditions :action-costs`` (plus ``:disjunctive-preconditions`` for a
goal with ``or``); costs must be integers (``cost_scale`` multiplies them first).

Names are made valid PDDL identifiers and unique without regard to case (PDDL is
case-insensitive); :class:`PddlNames` maps the PDDL action names back to the task's.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from ...errors import DomainError
from ...fileio import atomic_write_text
from ...logic import And, Atom, Formula, Not, Or, nnf
from ...strips import Condition, Task

_VALID = re.compile(r"^[A-Za-z][-_A-Za-z0-9]*$")
_RESERVED = {  # words the pddl package and Fast Downward do not accept as names
    "and", "or", "not", "imply", "forall", "exists", "when", "either", "object", "define",
    "domain", "problem", "increase", "decrease", "assign", "scale-up", "scale-down", "oneof",
    "total-cost", "number", "minimize", "maximize",
}


class _Namer:
    """Valid, case-insensitively unique PDDL identifiers for arbitrary names."""

    def __init__(self, prefix: str):
        self.prefix = prefix
        self.given: dict[object, str] = {}
        self.used: set[str] = set()

    def __call__(self, key: object, text: str) -> str:
        found = self.given.get(key)
        if found is not None:
            return found
        base = text if _VALID.match(text) else re.sub(r"[^-_A-Za-z0-9]+", "_", text).strip("_")
        if not base or not base[0].isalpha():
            base = f"{self.prefix}{base}"
        candidate, counter = base, 2
        while candidate.lower() in self.used or candidate.lower() in _RESERVED:
            candidate, counter = f"{base}_{counter}", counter + 1
        self.used.add(candidate.lower())
        self.given[key] = candidate
        return candidate


@dataclass
class PddlNames:
    """The PDDL names given to a task's actions (``action`` maps PDDL name → task name, the
    PDDL name in lower case as planners print it) and atoms (``atoms`` maps the lower-case
    predicate and arguments, as the translator prints them, to the task's atom id)."""

    actions: dict[str, str] = field(default_factory=dict)
    atoms: dict[tuple[str, ...], int] = field(default_factory=dict)

    def task_action(self, pddl_name: str) -> str:
        try:
            return self.actions[pddl_name.lower()]
        except KeyError:
            raise DomainError(f"the plan names an action {pddl_name!r} that the PDDL task does not have") from None


def task_to_pddl(
    task: Task,
    goal: Formula | Condition | None = None,
    name: str | None = None,
    cost_scale: int = 1,
) -> tuple[str, str, PddlNames]:
    """The PDDL domain text, problem text and names of a ground task.

    ``goal`` is a formula, a condition (frozenset of signed literals) or None for the task's
    goal.
    """
    formula = nnf(_goal_formula(task, goal))
    domain_name = _Namer("d")(None, name or task.name or "obtea")
    predicates = _Namer("p")
    objects = _Namer("o")
    action_names = _Namer("a")
    signatures: dict[tuple[str, int], str] = {}

    def atom_text(atom: Atom) -> str:
        key = (atom.predicate, len(atom.args))
        pred = signatures.get(key)
        if pred is None:
            pred = predicates(key, atom.predicate)
            signatures[key] = pred
        args = [objects(arg, arg) for arg in atom.args]
        return f"({' '.join([pred, *args])})"

    parsed = [Atom.from_text(text) for text in task.atoms.names()]
    atom_texts = [atom_text(atom) for atom in parsed]

    def literal_text(lit: int) -> str:
        text = atom_texts[lit >> 1]
        return f"(not {text})" if lit & 1 else text

    goal_text = _formula_text(formula, atom_text)
    names = PddlNames()
    names.atoms = {tuple(text[1:-1].lower().split()): atom for atom, text in enumerate(atom_texts)}
    action_blocks = []
    for action in task.actions:
        cost = action.cost * cost_scale
        if float(cost) != int(cost):
            raise DomainError(
                f"action {action.name} costs {action.cost}: PDDL planners need integer costs; "
                "pass a cost scale that makes every cost an integer"
            )
        pddl_name = action_names(action.name, action.name)
        names.actions[pddl_name.lower()] = action.name
        pre = " ".join(literal_text(lit) for lit in sorted(action.pre))
        effects = [atom_texts[a] for a in sorted(action.add)]
        effects += [f"(not {atom_texts[d]})" for d in sorted(action.delete)]
        effects.append(f"(increase (total-cost) {int(cost)})")
        action_blocks.append(
            f"  (:action {pddl_name}\n"
            f"    :parameters ()\n"
            f"    :precondition (and {pre})\n"
            f"    :effect (and {' '.join(effects)}))"
        )
    predicate_decls = " ".join(
        f"({pred}{''.join(f' ?a{i}' for i in range(arity))})"
        for (_, arity), pred in signatures.items()
    )
    constants = " ".join(objects.given.values())
    requirements = ":strips :negative-preconditions :action-costs"
    if _has_or(formula):
        requirements += " :disjunctive-preconditions"
    domain_text = (
        f"(define (domain {domain_name})\n"
        f"  (:requirements {requirements})\n"
        + (f"  (:constants {constants})\n" if constants else "")
        + f"  (:predicates {predicate_decls})\n"
        "  (:functions (total-cost) - number)\n"
        + "\n".join(action_blocks)
        + "\n)\n"
    )
    init = " ".join(atom_texts[a] for a in sorted(task.init))
    problem_text = (
        f"(define (problem {domain_name}-problem)\n"
        f"  (:domain {domain_name})\n"
        f"  (:init {init} (= (total-cost) 0))\n"
        f"  (:goal {goal_text})\n"
        "  (:metric minimize (total-cost))\n"
        ")\n"
    )
    return domain_text, problem_text, names


def write_pddl(
    task: Task,
    domain_path: str | Path,
    problem_path: str | Path,
    goal: Formula | Condition | None = None,
    cost_scale: int = 1,
) -> PddlNames:
    """Write :func:`task_to_pddl` to two files, atomically."""
    domain_text, problem_text, names = task_to_pddl(task, goal, cost_scale=cost_scale)
    atomic_write_text(domain_path, domain_text)
    atomic_write_text(problem_path, problem_text)
    return names


def _goal_formula(task: Task, goal: Formula | Condition | None) -> Formula:
    if goal is None:
        if task.goal is None:
            raise DomainError("the task has no goal to write")
        return task.goal
    if isinstance(goal, frozenset):
        parts: list[Formula] = []
        for lit in sorted(goal):
            atom = Atom.from_text(task.atoms.name(lit >> 1))
            parts.append(Not(atom) if lit & 1 else atom)
        if not parts:
            raise DomainError("the goal condition is empty")
        return parts[0] if len(parts) == 1 else And(tuple(parts))
    return goal


def _formula_text(formula: Formula, atom_text) -> str:
    """PDDL text of a formula in negation normal form."""

    def text(node: Formula) -> str:
        if isinstance(node, Atom):
            return atom_text(node)
        if isinstance(node, Not):
            return f"(not {text(node.operand)})"
        word = "and" if isinstance(node, And) else "or"
        return f"({word} {' '.join(text(part) for part in node.operands)})"

    body = text(formula)
    return body if body.startswith(("(and", "(or")) else f"(and {body})"


def _has_or(formula: Formula) -> bool:
    stack: list[Formula] = [formula]
    while stack:
        node = stack.pop()
        if isinstance(node, Or):
            return True
        if isinstance(node, And):
            stack.extend(node.operands)
        elif isinstance(node, Not):
            stack.append(node.operand)
    return False


