"""Pruning conditions that need two atoms of one mutex group (at most one is ever true)."""

from __future__ import annotations

from collections.abc import Iterable

from ..strips import Condition


class MutexIndex:
    """Maps each atom to its mutex groups; tests whether a condition is mutex-inconsistent."""

    __slots__ = ("_groups_of",)

    def __init__(self, groups: Iterable[frozenset[int]]):
        groups_of: dict[int, tuple[int, ...]] = {}
        for index, group in enumerate(groups):
            for atom in group:
                groups_of[atom] = groups_of.get(atom, ()) + (index,)
        self._groups_of = groups_of

    def __bool__(self) -> bool:
        return bool(self._groups_of)

    def groups_of(self, atom: int) -> tuple[int, ...]:
        """The indices of the groups ``atom`` belongs to."""
        return self._groups_of.get(atom, ())

    def violated(self, condition: Condition) -> bool:
        """True when two positive literals of the condition belong to one group."""
        groups_of = self._groups_of
        seen: set[int] = set()
        for lit in condition:
            if lit & 1:
                continue
            for group in groups_of.get(lit >> 1, ()):
                if group in seen:
                    return True
                seen.add(group)
        return False
