"""A request asks for a change: of several readings of an ambiguous mention, one whose literals
all hold in the initial state already is dropped (when another asks for something to be done),
and the others are ordered by how many of their literals hold already, fewest first.

"Lay the tiles on the floor" with two floors, the tiles lying on the first: the second floor is
meant (the first reading would ask for nothing to be done). The order is otherwise kept, so
readings that change as much stay in the order the analysis found them.
"""

from __future__ import annotations

from collections.abc import Collection

from ..errors import LimitExceededError
from ..logic import Formula, dnf


def prefer_changes(candidates: list[Formula], init: Collection[str]) -> list[Formula]:
    """``candidates`` ordered by how many literals of their first DNF term already hold in
    ``init`` (atom strings ``P(a,b)``), fewest first; ties keep their order."""
    if len(candidates) < 2:
        return candidates
    held = set(init)
    counted = [(_already_true(formula, held), formula) for formula in candidates]
    changing = [(count, formula) for count, formula in counted if count[0] < count[1]]
    kept = changing or counted  # a reading that asks for nothing to be done goes, if another asks for something
    return [formula for _, formula in sorted(kept, key=lambda pair: pair[0][0])]


def _already_true(formula: Formula, init: set[str]) -> tuple[int, int]:
    """How many literals of the first DNF term of ``formula`` hold in ``init``, of how many."""
    try:
        terms = dnf(formula)
    except LimitExceededError:
        return 0, 1
    if not terms:
        return 0, 1
    term = next(iter(terms))
    return sum((str(literal.atom) in init) == literal.positive for literal in term), len(term)
