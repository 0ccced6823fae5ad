""""The cup located on the counter": a place that says which thing is meant, not where to put it.

A participle of position ("located", "sitting", "standing", ...) or "that is" / "which is"
between a noun and a preposition of place makes the place a description of the noun (a
reduced relative clause). The place's mention is then no argument of the clause's request:
"clean the tub located on the floor" asks to clean a tub, never the floor. It narrows the
noun's objects to those the initial state relates to the place, when some are ("the cup
sitting on the counter" among two cups: the one a fact puts there).

"Make sure the cup is placed on the counter" is no description: "is" before the participle
makes the place the request's.
"""

from __future__ import annotations

from dataclasses import replace

from .contents import Pair
from .cues import DETERMINERS, SUBJECTS
from .mentions import Mention
from .text import Token

#: Participles that describe where a thing already is.
POSITION_PARTICIPLES = {"located", "situated", "sitting", "lying", "standing", "resting", "kept"}
#: Relative pronouns that open the same description with "is" / "are" ("the cup that is on ...").
_RELATIVES = {"that", "which"}
_BE = {"is", "are", "am", "was", "were"}
#: Prepositions of place a description may use (the first word of "next to", "on top of").
_PLACE = {"on", "in", "inside", "at", "under", "beneath", "near", "next", "beside", "by", "behind", "onto", "within"}
#: Words between the preposition and the place's mention.
_PLACE_FILLERS = DETERMINERS | {"to", "top", "of"}


def located_mentions(tokens: list[Token], mentions: list[Mention],
                     pairs: list[Pair]) -> tuple[list[Mention], list[Mention]]:
    """``mentions`` without the places of descriptions, each described noun narrowed to the
    objects the initial state relates to its place (see the module docs), and those places."""
    by_last = {m.last: m for m in mentions}
    by_first = {m.first: m for m in mentions}
    dropped: set[Mention] = set()
    narrowed: dict[Mention, Mention] = {}
    for position in range(1, len(tokens)):
        after = _description_end(tokens, position)
        if after is None:
            continue
        while after < len(tokens) and tokens[after].text in _PLACE_FILLERS and after not in by_first:
            after += 1
        place = by_first.get(after)
        if place is None:
            continue
        dropped.add(place)
        head = by_last.get(position - 1)
        if head is not None and len(head.objects) > 1:
            related = _related(head.objects, place.objects, pairs)
            if related and len(related) < len(head.objects):
                narrowed[head] = replace(head, objects=related, exact=True)
    kept = [narrowed.get(m, m) for m in mentions if m not in dropped]
    return kept, sorted(dropped, key=lambda m: m.first)


def _description_end(tokens: list[Token], position: int) -> int | None:
    """Where the preposition of a description opening at ``position`` is, or None: after
    "located" (not after "is located") or after "that is"."""
    word = tokens[position].text
    before = tokens[position - 1].text
    if word in POSITION_PARTICIPLES and before not in _BE | SUBJECTS | {"be", "been", "being", "get", "gets", "stay", "stays"}:
        preposition = position + 1
    elif word in _RELATIVES and position + 2 < len(tokens) and tokens[position + 1].text in _BE:
        preposition = position + 2
        if tokens[preposition].text in POSITION_PARTICIPLES:
            preposition += 1
    else:
        return None
    if preposition >= len(tokens) or tokens[preposition].text not in _PLACE:
        return None
    return preposition + 1


def _related(things: tuple[str, ...], places: tuple[str, ...], pairs: list[Pair]) -> tuple[str, ...]:
    """The ``things`` a two-argument initial fact relates to one of ``places``."""
    related = {first for _, first, second in pairs if first in things and second in places}
    return tuple(o for o in things if o in related)
