"""Mutex groups: sets of atoms of which at most one holds in any reachable state.

The planner discards a regressed condition that holds two positive atoms of one group — such
a condition can never be true, so expanding it only wastes time (the reference code did this
with hand-written rules for ``RobotNear`` and ``Holding``; here the groups are inferred).

Inference is a simple invariant analysis on the ground task, in the spirit of the monotonicity
proofs of classical planners' translators:

1. *Candidates*: the atoms of one predicate that agree on all argument positions but one
   (``RobotNear(*)``, ``On(Coffee,*)``), then unions of such candidates and single atoms of
   different predicates over the same fixed arguments (``On(Coffee,*)`` with
   ``Holding(Coffee)``; ``at(ball1,*)`` with ``carry(ball1,*)``).
2. *Joint proof by induction* (a greatest fixpoint): keep the candidates with at most one
   atom true initially; assume all kept candidates hold before an action, and drop a
   candidate unless every action adding an atom ``g`` of it (and not requiring two atoms of
   a kept group, which it never can) adds only one, and either
   requires an atom of the group that it deletes (or ``g`` itself), or makes sure every other
   atom of the group that can ever be true is false afterwards: it deletes it, requires it
   false, or requires an atom that a kept group makes mutex with it. Repeat until no
   candidate is dropped; the survivors are jointly inductive, hence invariants.
3. Groups contained in a larger proven group are dropped.

Declared groups (a domain's ``mutexes``) are checked against the initial state and kept even
when this analysis cannot prove them (with a warning): they are the author's invariants.
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Iterable, Sequence

from ..errors import DomainError
from ..logic import Atom
from ..strips import Action, Task
from .model import Domain, MutexDeclaration
from .syntax import is_variable

log = logging.getLogger(__name__)

Group = frozenset[int]


def infer_mutex_groups(task: Task) -> list[Group]:
    """The proven mutex groups of a ground task (maximal ones, at least two atoms each)."""
    analysis = _Analysis(task)
    base = analysis.single_predicate_candidates()
    candidates = list(base) + analysis.extended_candidates(base)
    proven = analysis.prove_all(candidates)
    maximal = [g for g in proven if not any(g < other for other in proven)]
    log.info("%s: %d mutex groups proven among %d candidates", task.name, len(maximal), len(candidates))
    return sorted(maximal, key=lambda g: (min(g), len(g)))


def verify_mutex_group(task: Task, group: Iterable[int], proven: Sequence[Group] = ()) -> bool:
    """True when the simple induction above proves ``group`` (using ``proven`` groups)."""
    analysis = _Analysis(task)
    analysis.accept(proven)
    return analysis.proves(frozenset(group))


def violated_groups(task: Task, state: Iterable[int]) -> list[Group]:
    """The task's mutex groups with two or more atoms true in ``state``."""
    true = set(state)
    return [g for g in task.mutex_groups if len(g & true) > 1]


def declared_mutex_groups(domain: Domain, task: Task, inferred: Sequence[Group] = ()) -> list[Group]:
    """The groups the domain declares, expanded over the task's atoms (``inferred`` groups
    may be used to prove them; unproven ones are kept with a warning).

    Raises :class:`DomainError` when the initial state already holds two atoms of a group.
    """
    result: list[Group] = []
    analysis = _Analysis(task)
    analysis.accept(inferred)
    for declaration in domain.mutexes:
        groups = []
        for group in expand_declaration(domain, task, declaration):
            if len(group & task.init) > 1:
                names = sorted(task.atoms.name(a) for a in group & task.init)
                raise DomainError(
                    f"{domain.source}: declared mutex group {declaration} is violated by the "
                    f"initial state ({', '.join(names)} all hold)"
                )
            if len(group) > 1:
                groups.append(group)
        unproven = [g for g in groups if not analysis.proves(g)]
        if unproven:
            log.warning("%s: declared mutex group %s could not be proven for %d of its %d groups; "
                        "it is trusted as declared", domain.source, declaration, len(unproven), len(groups))
        result.extend(groups)
    return result


def expand_declaration(domain: Domain, task: Task, declaration: MutexDeclaration) -> list[Group]:
    """One group per binding of the declaration's ``?`` variables; ``*`` positions vary."""
    variables: dict[str, list[str]] = {}
    for template in declaration.atoms:
        params = domain.predicates[template.predicate].parameters
        for arg, param in zip(template.args, params):
            if is_variable(arg):
                allowed = domain.objects_of_type(param.type)
                previous = variables.get(arg)
                variables[arg] = allowed if previous is None else [o for o in previous if o in allowed]
    names = list(variables)
    groups = []
    for values in itertools.product(*(variables[n] for n in names)):
        binding = dict(zip(names, values))
        members: set[int] = set()
        for template in declaration.atoms:
            params = domain.predicates[template.predicate].parameters
            choices = [
                domain.objects_of_type(param.type) if arg == "*" else [binding.get(arg, arg)]
                for arg, param in zip(template.args, params)
            ]
            for args in itertools.product(*choices):
                ident = task.atoms.id(str(Atom(template.predicate, tuple(args))))
                if ident is not None:
                    members.add(ident)
        groups.append(frozenset(members))
    return groups


def describe_group(task: Task, group: Iterable[int]) -> str:
    """A short text for a group: ``RobotNear(*)``, ``Holding(Coffee) | On(Coffee,*)``."""
    by_predicate: dict[str, list[tuple[str, ...]]] = {}
    for ident in sorted(group):
        atom = Atom.from_text(task.atoms.name(ident))
        by_predicate.setdefault(atom.predicate, []).append(atom.args)
    parts = []
    for predicate, arg_lists in by_predicate.items():
        if len(arg_lists) == 1:
            parts.append(str(Atom(predicate, arg_lists[0])))
            continue
        varying = [i for i in range(len(arg_lists[0])) if len({a[i] for a in arg_lists}) > 1]
        if len(varying) == 1 and len({len(a) for a in arg_lists}) == 1:
            args = list(arg_lists[0])
            args[varying[0]] = "*"
            parts.append(str(Atom(predicate, tuple(args))))
        else:
            parts.extend(str(Atom(predicate, a)) for a in arg_lists)
    return " | ".join(parts)


class _Analysis:
    """The ground facts the proofs need: adders per atom, atoms that can ever be true."""

    def __init__(self, task: Task):
        self.task = task
        self.parsed = [Atom.from_text(name) for name in task.atoms.names()]
        self.adders: dict[int, list[Action]] = {}
        possible = set(task.init)
        for action in task.actions:
            for atom in action.add:
                self.adders.setdefault(atom, []).append(action)
            possible |= action.add
        self.possible = frozenset(possible)
        self.partners: dict[int, set[int]] = {}
        self._excluded_cache: dict[int, set[int]] = {}

    def single_predicate_candidates(self) -> list[Group]:
        """Atoms of one predicate agreeing on all positions but one (two or more atoms)."""
        buckets: dict[tuple, set[int]] = {}
        for ident, atom in enumerate(self.parsed):
            for position in range(len(atom.args)):
                key = (atom.predicate, position, atom.args[:position] + atom.args[position + 1 :])
                buckets.setdefault(key, set()).add(ident)
        return [frozenset(members) for members in buckets.values() if len(members) > 1]

    def extended_candidates(self, base: Sequence[Group], max_parts: int = 5) -> list[Group]:
        """Unions of parts over the same fixed arguments ``K``, from different predicates: base
        candidates whose fixed arguments are ``K`` and single atoms whose arguments are ``K``
        (``On(Coffee,*)``, ``Holding(Coffee)``, ``Exists(Coffee)``). Every union of two or more
        parts when there are at most ``max_parts``, else the pairs."""
        parts: dict[tuple[str, ...], list[tuple[str, Group]]] = {}
        for group in base:
            sample = [self.parsed[i] for i in itertools.islice(group, 2)]
            varying = [i for i in range(len(sample[0].args)) if sample[0].args[i] != sample[1].args[i]]
            if len(varying) == 1:
                fixed = sample[0].args[: varying[0]] + sample[0].args[varying[0] + 1 :]
                parts.setdefault(fixed, []).append((sample[0].predicate, group))
        for ident, atom in enumerate(self.parsed):
            if atom.args and atom.args in parts:
                parts[atom.args].append((atom.predicate, frozenset((ident,))))
        extended = []
        for options in parts.values():
            sizes = range(2, len(options) + 1) if len(options) <= max_parts else (2,)
            for size in sizes:
                for combination in itertools.combinations(options, size):
                    if len({predicate for predicate, _ in combination}) == size:
                        extended.append(frozenset().union(*(group for _, group in combination)))
        return extended

    def accept(self, groups: Iterable[Group]) -> None:
        self._excluded_cache.clear()
        for group in groups:
            for atom in group:
                self.partners.setdefault(atom, set()).update(group - {atom})

    def prove_all(self, candidates: Sequence[Group]) -> list[Group]:
        """The greatest jointly inductive subset of the candidates."""
        current = [g for g in dict.fromkeys(candidates) if len(g & self.task.init) <= 1]
        while True:
            self.partners = {}
            self.accept(current)
            kept = [g for g in current if self.proves(g)]
            if len(kept) == len(current):
                return kept
            current = kept

    def proves(self, group: Group) -> bool:
        if len(group & self.task.init) > 1:
            return False
        live = group & self.possible
        for atom in live:
            others = live - {atom}
            for action in self.adders.get(atom, ()):
                if self._inapplicable(action):
                    continue
                if len(action.add & group) > 1:
                    return False
                if self._swaps_within(action, group, atom):
                    continue
                remaining = others - action.delete
                if remaining and not self._excluded(action, remaining):
                    return False
        return True

    @staticmethod
    def _swaps_within(action: Action, group: Group, added: int) -> bool:
        """The action requires an atom of the group and deletes it (or re-adds it)."""
        for lit in action.pre:
            if not lit & 1:
                atom = lit >> 1
                if atom in group and (atom == added or atom in action.delete):
                    return True
        return False

    def _inapplicable(self, action: Action) -> bool:
        """The action requires two atoms of one accepted group, so it never applies."""
        positive = [lit >> 1 for lit in action.pre if not lit & 1]
        return any(not self.partners.get(atom, set()).isdisjoint(positive) for atom in positive)

    def _excluded(self, action: Action, atoms: set[int]) -> bool:
        """Every atom is false when the action applies: required false, or mutex (by an
        accepted group) with an atom the action requires."""
        excluded = self._excluded_cache.get(id(action))
        if excluded is None:
            excluded = set()
            for lit in action.pre:
                if lit & 1:
                    excluded.add(lit >> 1)
                else:
                    excluded.update(self.partners.get(lit >> 1, ()))
            self._excluded_cache[id(action)] = excluded
        return atoms <= excluded
