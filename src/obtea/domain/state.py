"""A current state given by the user (``--init``): reading it and putting it into a task.

A state is written as the atoms that hold, separated by spaces (or commas, or newlines):
``RobotNear(Bar) Holding(Nothing)``, or in PDDL form ``(at cup kitchen)``. ``;`` and ``#``
start a comment that runs to the end of the line. The state is *complete* over the atoms some
action changes (closed world: every such atom not listed is false); atoms no action changes
(static facts such as ``MadeAt(Coffee,CoffeeStation)``) keep the problem's values, since no
state the robot reaches can differ on them. A listed atom must be one the domain (or the
ground task) knows, a static one must hold in the problem, and the state must respect the
task's mutex groups (at most one atom of each holds) — a state that breaks one is not a state
of this world, and planning from it would prune conditions that hold.
"""

from __future__ import annotations

import logging
import re
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from ..errors import DomainError, StateError
from ..logic import Atom
from ..strips import Task
from ..suggest import closest_names
from .grounding import ground
from .model import Domain
from .mutex import describe_group, violated_groups
from .validation import check_ground_atoms

log = logging.getLogger(__name__)

_TOKEN = re.compile(r"[^\s,;#()]+")


@dataclass(frozen=True)
class StateAtom:
    """One atom of a written state, with where it was written (``file:line`` or the option)."""

    text: str
    where: str


def parse_state(text: str, source: str = "--init") -> list[StateAtom]:
    """The atoms of a state text, each in the ``P(a,b)`` spelling.

    Raises :class:`StateError` (naming ``source`` and, for several lines, the line) on an
    unbalanced parenthesis or a negated atom.
    """
    lines = text.splitlines() or [""]
    atoms: list[StateAtom] = []
    for number, line in enumerate(lines, 1):
        where = f"{source}:{number}" if len(lines) > 1 else source
        atoms.extend(_parse_line(_strip_comment(line), where))
    return atoms


def _strip_comment(line: str) -> str:
    cut = min((i for i in (line.find(";"), line.find("#")) if i >= 0), default=len(line))
    return line[:cut]


def _parse_line(line: str, where: str) -> list[StateAtom]:
    atoms: list[StateAtom] = []
    position = 0
    while position < len(line):
        char = line[position]
        if char.isspace() or char == ",":
            position += 1
        elif char == "~" or line.startswith("not ", position) or line.startswith("(not ", position):
            raise StateError(f"{where}: a state lists the atoms that hold; leave an atom out to make it "
                             f"false (column {position + 1})")
        elif char == "(":  # PDDL form: (pred a b)
            end = line.find(")", position)
            if end < 0:
                raise StateError(f"{where}: unclosed '(' at column {position + 1}")
            parts = _TOKEN.findall(line[position + 1:end])
            if not parts or "(" in line[position + 1:end]:
                raise StateError(f"{where}: {line[position:end + 1]!r} is not an atom (column {position + 1})")
            atoms.append(StateAtom(str(Atom(parts[0], tuple(parts[1:]))), where))
            position = end + 1
        elif char == ")":
            raise StateError(f"{where}: unmatched ')' at column {position + 1}")
        else:  # P, P(a,b) or P(a, b)
            match = _TOKEN.match(line, position)
            if match is None:
                raise StateError(f"{where}: unexpected {char!r} at column {position + 1}")
            end = match.end()
            if end < len(line) and line[end] == "(":
                close = line.find(")", end)
                if close < 0:
                    raise StateError(f"{where}: unclosed '(' at column {end + 1}")
                end = close + 1
            atoms.append(StateAtom(str(Atom.from_text(line[position:end])), where))
            position = end
    return atoms


def state_from_domain(domain: Domain, task: Task, atoms: Sequence[StateAtom]) -> Task:
    """The task of ``domain`` with ``task``'s goal, ground again from the written state.

    Names are matched case-insensitively when the exact spelling is unknown (PDDL names are
    case-insensitive); each atom is checked against the domain's predicates, objects and types,
    and the state against ``task``'s mutex groups (those of the problem as written). The task is
    ground again from the new state because a grounder may drop what the problem's own initial
    state cannot reach (Fast Downward's translator does), which the new state may need.
    """
    static = set(domain.static_predicates())
    static_facts = [text for text in domain.init if Atom.from_text(text).predicate in static]
    resolver = _NameResolver(domain)
    fluent: list[StateAtom] = []
    for item in atoms:
        name = resolver.resolve(Atom.from_text(item.text))
        try:
            check_ground_atoms(domain, [name], "state", source=item.where)
        except DomainError as err:
            raise StateError(str(err)) from None
        predicate = Atom.from_text(name).predicate
        if predicate not in static:
            fluent.append(StateAtom(name, item.where))
        elif name not in {str(Atom.from_text(text)) for text in static_facts}:
            raise StateError(
                f"{item.where}: {name} is a static fact (no action changes {predicate}) and it is false "
                "in the problem; the state gives the atoms actions change, static facts come from the problem"
            )
    known = [(task.atoms.id(item.text), item.where) for item in fluent]
    _check_mutexes(task, {ident: where for ident, where in known if ident is not None})
    return ground(domain, init=[item.text for item in fluent] + static_facts, goal=task.goal)


def check_invariants(task: Task, state: Iterable[int], source: str) -> None:
    """Refuse a state (atom ids, written in ``source``) that holds two atoms of one of the
    task's mutex groups: no reachable state does, and the planner prunes by them."""
    _check_mutexes(task, dict.fromkeys(state, source))


def _check_mutexes(task: Task, where: dict[int, str]) -> None:
    """Refuse a state holding two atoms of one of the task's mutex groups (``where``: the
    state's atoms, with where each was written)."""
    state = set(where)
    for group in violated_groups(task, state):
        holding = sorted(group & state, key=task.atoms.name)
        raise StateError(
            f"{where[holding[-1]]}: the state breaks an invariant of the task: at most one of "
            f"{describe_group(task, group)} holds in any reachable state, but "
            f"{' and '.join(task.atoms.name(a) for a in holding)} do"
        )


def state_from_task(task: Task, atoms: Sequence[StateAtom]) -> Task:
    """``task`` starting in the written state: the listed atoms hold, every other atom that
    some action changes is false, the others keep their initial value."""
    table = task.atoms
    changing: set[int] = set()
    for action in task.actions:
        changing.update(action.add)
        changing.update(action.delete)
    state: set[int] = set()
    where: dict[int, str] = {}
    for item in atoms:
        ident = table.id(item.text)
        if ident is None:
            ident = _case_insensitive_id(task, item.text)
        if ident is None:
            hint = closest_names(item.text, table.names())
            raise StateError(f"{item.where}: unknown atom {item.text!r}"
                             + (f"; did you mean {', '.join(hint)}?" if hint else ""))
        if ident not in changing and ident not in task.init:
            raise StateError(f"{item.where}: no action changes {table.name(ident)} and it is false in the "
                             "problem; the state gives the atoms actions change")
        state.add(ident)
        where[ident] = item.where
    _check_mutexes(task, where)
    state |= {atom for atom in task.init if atom not in changing}
    new_task = task.with_init(state)
    log.info("initial state replaced: %d atoms hold", len(state))
    return new_task


def _case_insensitive_id(task: Task, name: str) -> int | None:
    lowered = name.lower()
    hits = [n for n in task.atoms.names() if n.lower() == lowered]
    return task.atoms.id(hits[0]) if len(hits) == 1 else None


class _NameResolver:
    """Predicate and object names of a domain, looked up case-insensitively when the exact
    spelling is unknown and exactly one declared name matches."""

    def __init__(self, domain: Domain):
        self.predicates = self._index(domain.predicates)
        self.objects = self._index(domain.objects)
        self._exact_predicates = set(domain.predicates)
        self._exact_objects = set(domain.objects)

    @staticmethod
    def _index(names) -> dict[str, str]:
        index: dict[str, str | None] = {}
        for name in names:
            key = name.lower()
            index[key] = None if key in index else name
        return {k: v for k, v in index.items() if v is not None}

    def resolve(self, atom: Atom) -> str:
        predicate = atom.predicate if atom.predicate in self._exact_predicates else \
            self.predicates.get(atom.predicate.lower(), atom.predicate)
        args = tuple(a if a in self._exact_objects else self.objects.get(a.lower(), a) for a in atom.args)
        return str(Atom(predicate, args))
