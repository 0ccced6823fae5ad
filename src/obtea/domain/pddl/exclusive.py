"""At-most-one groups of ground atoms, proven on the translator's ground actions, so that a
negated existential compiles into one case per member instead of one per subset.

BEHAVIOR's ``grasp`` requires that the object is inside no closed container, ``(not (exists
(?c) (and (inside ?obj ?c) (not (open ?c)))))``: for a ground ``grasp`` a conjunction, over every
container ``c`` whose atoms change, of ``not inside(obj,c) or open(c)``. Split into STRIPS
conjunctions that is 2^k actions for k containers (1,024 per object on
assembling_gift_baskets, 8,192 and more where the grounding guard refuses the problem). Yet an
object is inside at most one thing at a time: ``place_inside`` needs it held and lets go of it,
``grasp`` takes it out of everything. Fast Downward's invariant synthesis does not prove this
(``grasp`` adds ``holding`` without a precondition atom of the group to balance it; it deletes
the others with a universal effect instead), so this module proves it on the ground actions:

a set G of atoms holds at most one true atom in every reachable state when at most one holds
initially, and every action that may add an atom of G adds one at most and either deletes every
other atom of G unconditionally, or requires an atom of G that it deletes unconditionally (by
induction the others are then false). An action that requires an atom p outside G and deletes it
(``place_inside`` requires ``holding(obj)``) puts p into G, and the check starts again.

With ``inside(obj,*)`` so proven, each disjunct ``not (inside(obj,c) and not open(c))`` is
written as the disjoint ``not inside(obj,c)`` or ``inside(obj,c) and open(c)``, and the cases
holding two ``inside`` atoms are dropped: k + 1 cases, each the exact precondition in the states
the invariant allows (no reachable state is lost, none is added).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable, Sequence
from typing import Any

Key = tuple  # (predicate, args) of a translator atom

#: Rounds of adding required-and-deleted atoms to a candidate group before giving up.
MAX_EXTENSIONS = 4


class ExclusionProver:
    """Proves candidate groups on the translator's ground actions and initial atoms."""

    def __init__(self, actions: Sequence[Any], initially_true: Iterable[Key]):
        self.initially_true = set(initially_true)
        self.adders: defaultdict[Key, list[Any]] = defaultdict(list)
        for action in actions:
            for key in {_key(atom) for _, atom in action.add_effects}:
                self.adders[key].append(action)
        self.cache: dict[frozenset, frozenset | None] = {}

    def group(self, candidate: Iterable[Key]) -> frozenset | None:
        """The proven group containing ``candidate`` (perhaps with required-and-deleted atoms
        added), or ``None`` when the check fails."""
        start = frozenset(candidate)
        if start not in self.cache:
            self.cache[start] = self._prove(set(start))
        return self.cache[start]

    def _prove(self, group: set) -> frozenset | None:
        for _ in range(MAX_EXTENSIONS + 1):
            if len(group & self.initially_true) > 1:
                return None
            extension: set = set()
            actions = {id(a): a for key in group for a in self.adders.get(key, ())}
            for action in actions.values():
                found = self._check(action, group)
                if found is None:
                    return None
                extension |= found
            if not extension:
                return frozenset(group)
            group |= extension
        return None

    @staticmethod
    def _check(action: Any, group: set) -> set | None:
        """``set()`` when ``action`` keeps ``group`` at most one, the atoms to add to the group
        when it would with them, ``None`` when it does not."""
        added = {_key(atom) for _, atom in action.add_effects} & group
        if len(added) > 1:
            return None
        deleted = {_key(atom) for condition, atom in action.del_effects if not condition}
        if group - added <= deleted:
            return set()
        required = {_key(lit) for lit in action.precondition if not lit.negated}
        swapped = required & deleted
        if swapped & group:
            return set()
        return set(sorted(swapped)[:1]) if swapped else None


def _key(atom: Any) -> Key:
    return (atom.predicate, tuple(atom.args))
