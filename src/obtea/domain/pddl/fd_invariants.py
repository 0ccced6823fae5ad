"""Mutex groups from Fast Downward's translator invariant synthesis (Helmert 2009).

The translator proves *invariants* — sets of atoms of which at most one is true in any
reachable state — by checking that every action that can make one of them true also makes a
true one false. This module writes the ground task as PDDL (:mod:`.writer`), runs the
translator's parser, normaliser (:func:`.fd_translator.normalize_texts`, shared with the
translator-based grounding) and ``invariant_finder`` in-process, and instantiates the
groups it reports (``holding(?X)`` with ``handempty()``) over the task's atoms. The result
complements :mod:`obtea.domain.mutex` (which proves what the translator cannot, e.g. the
café's ``RobotNear(*)`` where ``MoveTo`` deletes every other place without requiring one); the
grounder merges both.

The translator reads the written task, whose size grows with the ground actions' effects, so
tasks larger than :data:`MAX_EFFECTS` are skipped (the café's 32,000 effects take seconds and
give nothing the own analysis misses).

A PDDL domain grounded by the translator (:mod:`.fd_grounding`) needs no written task: its
lifted, normalised task goes to the invariant finder as the translator's own ``translate``
gives it, with the action parameters relaxed reachability allows (:func:`lifted_mutex_groups`).
The synthesis then checks each action schema once instead of each ground action (sokoban p05:
888 ground actions; 5.5 s of CPU time profiled against a fraction of a second).
"""

from __future__ import annotations

import logging
from collections import defaultdict
from typing import Any

from ...strips import Task
from .fd_translator import normalize_texts, quiet, translator_available
from .writer import task_to_pddl

log = logging.getLogger(__name__)

#: Largest task (preconditions + effects over all actions) handed to the translator.
MAX_EFFECTS = 20000

Group = frozenset[int]


def fd_invariants_available() -> bool:
    """True when Fast Downward's translator is importable (``pip install up-fast-downward``)."""
    return translator_available()


def fd_mutex_groups(task: Task) -> list[Group]:
    """The translator's mutex groups of ``task`` as sets of its atom ids (two atoms or more);
    ``[]`` when the translator is missing, the task too large or has no atoms."""
    size = sum(len(a.pre) + len(a.add) + len(a.delete) for a in task.actions)
    if not task.init or not translator_available():
        return []
    if size > MAX_EFFECTS:
        log.info("%s: %d preconditions and effects: too large for the translator's invariant "
                 "synthesis (limit %d); skipped", task.name, size, MAX_EFFECTS)
        return []
    from fast_downward.translate import invariant_finder

    some_atom = min(task.init)
    domain_text, problem_text, names = task_to_pddl(task, frozenset({some_atom << 1}))
    parsed = normalize_texts(domain_text, problem_text, task.name)
    with quiet():
        found = invariant_finder.get_groups(parsed)
    by_predicate: defaultdict[str, list[tuple[tuple[str, ...], int]]] = defaultdict(list)
    for key, atom in names.atoms.items():
        by_predicate[key[0]].append((key[1:], atom))
    return _instantiated(task, found, by_predicate)


def lifted_mutex_groups(task: Task, normalized: Any, reachable_parameters: Any) -> list[Group]:
    """The translator's mutex groups of the lifted ``normalized`` task (the translator's, with
    the ``reachable_parameters`` its ``instantiate.explore`` found) as sets of the atom ids of
    ``task``, its ground task; atoms are matched by name, case-insensitively."""
    from fast_downward.translate import invariant_finder

    with quiet():
        found = invariant_finder.get_groups(normalized, reachable_parameters)
    by_predicate: defaultdict[str, list[tuple[tuple[str, ...], int]]] = defaultdict(list)
    for atom, name in enumerate(task.atoms.names()):
        predicate, _, rest = name.partition("(")
        args = tuple(arg.strip().lower() for arg in rest.rstrip(")").split(",")) if rest else ()
        by_predicate[predicate.lower()].append((args, atom))
    return _instantiated(task, found, by_predicate)


def _instantiated(task: Task, found: list, by_predicate) -> list[Group]:
    groups = []
    for members in found:
        group = frozenset(atom for pattern in members for atom in _matches(pattern, by_predicate))
        if len(group) > 1:
            groups.append(group)
    log.info("%s: the translator proved %d mutex groups", task.name, len(groups))
    return groups


def _matches(pattern, by_predicate) -> list[int]:
    """The task's atoms an invariant atom (``on(?X, a)``: ``?`` arguments free) stands for."""
    args = tuple(str(a).lower() for a in pattern.args)
    return [atom for candidate, atom in by_predicate.get(pattern.predicate.lower(), ())
            if len(candidate) == len(args)
            and all(a.startswith("?") or a == c for a, c in zip(args, candidate))]
