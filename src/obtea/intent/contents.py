""""Everything in the box": the things the initial state relates to the box, as one mention.

"Take everything out of the carton and put it on the sofa" names the carton's contents,
which only the problem's initial state knows: every object ``a`` with a two-argument fact
``R(a, carton)`` there (inside it, on top of it). The words "everything" / "all" right before
a preposition of place and a mention of one object become a mention of those objects, so that
phrases and pronouns take them like any named group.
"""

from __future__ import annotations

from collections.abc import Collection

from .cues import DETERMINERS
from .mentions import Mention
from .text import Token

#: Words standing for whatever a place holds.
_EVERYTHING = {"everything", "all", "anything"}
#: Prepositions of place between such a word and the place ("out of" ends with "of").
_PLACE = {"from", "in", "inside", "on", "of", "off", "out"}


#: A two-argument fact of the initial state: (predicate, first argument, second argument).
Pair = tuple[str, str, str]


def content_mentions(tokens: list[Token], mentions: list[Mention], pairs: list[Pair],
                     objects: Collection[str]) -> list[Mention]:
    """``mentions`` with a mention for each "everything from <one object>" (see the module docs)."""
    starts = {m.first: m for m in mentions}
    covered = {i for m in mentions for i in range(m.first, m.last + 1)}
    added: list[Mention] = []
    for position, token in enumerate(tokens):
        if token.text not in _EVERYTHING or position in covered:
            continue
        after = position + 1
        if after >= len(tokens) or tokens[after].text not in _PLACE:
            continue
        while after < len(tokens) and tokens[after].text in _PLACE | DETERMINERS:
            after += 1
        place = starts.get(after)
        if place is None or len(place.objects) != 1:
            continue
        held = _held_by(place.objects[0], pairs, objects)
        if held:
            added.append(Mention(position, position, held, plural=True))
    return sorted([*mentions, *added], key=lambda m: m.first) if added else mentions


def _held_by(place: str, pairs: list[Pair], objects: Collection[str]) -> tuple[str, ...]:
    """The objects a two-argument initial fact relates to ``place`` as its second argument."""
    held = {first for _, first, second in pairs if second == place and first != place}
    return tuple(o for o in objects if o in held)
