"""Distribution and counts: how a relation spreads over the problem's objects.

"One seedling in each pot", "each bulb into a crate", "two bulbs in every crate" and "the
seedlings into separate pots" do not ask for every pairing of the objects named (every seedling
in every pot) but for an assignment: each object of the *distributing* side ("each"/"every"
before its noun, or a plural whose partner is "separate") gets its own share of the other side,
``k`` distinct objects (the numeral's count; one for "a", "one" and "separate"). A count alone
("water two seedlings") takes that many objects of the kind.

The words are read around each mention (:func:`quantifier`, :func:`counted_positions`); the
assignment is made over the problem's objects in their order (:func:`assignment`): one
grounding, since any one of them is what the person asked for. Counts and "separate" spread
over several requests take different objects (:func:`distinct_counts`).
"""

from __future__ import annotations

from collections.abc import MutableMapping, Sequence
from dataclasses import replace

from .reading import Value
from .text import NUMBER_WORDS, Token, singular

#: Quantifiers that give each of their objects a share of its own.
DISTRIBUTIVE = {"each", "every"}
#: Adjectives that ask for a different object for each of the other side.
SEPARATE = {"separate", "different", "individual"}
#: Articles that ask for one object (of a share, where the other side is distributed).
INDEFINITE = {"a", "an"}
#: Words between a quantifier and its noun ("each of the pots").
_GAP = {"the", "of", "my", "our", "your", "these", "those"}
#: Words before a number that make it a name, not a count ("the 2", "number 3").
_NAMING = {"the", "number", "no", "nr", "num"}


def counted_positions(text: str, tokens: Sequence[Token]) -> dict[int, int]:
    """Token positions of numbers that count the noun after them ("two bulbs", "3 candles",
    "one seedling"), with their count. A number after "the" or "number" names an object."""
    counts: dict[int, int] = {}
    for index, token in enumerate(tokens[:-1]):
        raw = _raw(text, token)
        count = int(raw) if raw.isdigit() else NUMBER_WORDS.get(raw)
        if count is None or count == 0:
            continue
        if index and _raw(text, tokens[index - 1]) in _NAMING:
            continue
        following = _raw(text, tokens[index + 1])
        if not following.isalpha() or following in ("of", "and", "or"):
            continue
        if following != singular(following) or raw == "one":
            counts[index] = count
    return counts


def quantifier(text: str, tokens: Sequence[Token], first: int) -> str | None:
    """What the words before the mention starting at ``first`` say of how it spreads: "each",
    "separate" or "a" (or None)."""
    before = first - 1
    if before >= 0 and _raw(text, tokens[before]) in SEPARATE:
        return "separate"
    while before >= 0 and _raw(text, tokens[before]) in _GAP:
        before -= 1
    word = _raw(text, tokens[before]) if before >= 0 else ""
    if word in DISTRIBUTIVE:
        return "each"
    if word in INDEFINITE and before == first - 1:
        return "a"
    return None


def assignment(values: Sequence[Value]) -> list[tuple[str, ...]] | None:
    """The argument tuples of a distributed relation, or None where the words ask for no
    distribution (or the problem has too few objects for distinct shares)."""
    for over, shared in ((i, j) for i in range(len(values)) for j in range(len(values)) if i != j):
        share = _share(values[over], values[shared])
        if share is None:
            continue
        others = [k for k in range(len(values)) if k not in (over, shared)]
        if any(len(values[k].objects) != 1 for k in others):
            continue
        owners = values[over].objects
        pool = [o for o in values[shared].objects if o not in owners]
        if share * len(owners) > len(pool):
            continue
        rows = []
        for position, owner in enumerate(owners):
            for part in pool[position * share : (position + 1) * share]:
                args = [values[k].objects[0] if k in others else None for k in range(len(values))]
                args[over], args[shared] = owner, part
                rows.append(tuple(args))
        return rows
    return None


def spread_over_places(values: Sequence[Value], place_named_plural: bool) -> list[tuple[str, ...]] | None:
    """"The cups into the buckets", "the pears beside the plates": a plural place (the last
    parameter, ``place_named_plural``: named by a plural noun after its preposition, with no
    count or quantifier) takes each thing to one of its objects, in turn, not every thing to
    every one of them. None where the words ask for no such spread."""
    if len(values) < 2 or not place_named_plural:
        return None
    things, places = values[0], values[-1]
    if (places.mode != "and" or len(places.objects) < 2 or places.count or places.quantifier
            or things.mode not in ("and", "one") or any(len(v.objects) != 1 for v in values[1:-1])):
        return None
    middle = tuple(v.objects[0] for v in values[1:-1])
    pool = [o for o in places.objects if o not in things.objects] or list(places.objects)
    turns = ((thing, pool[index % len(pool)]) for index, thing in enumerate(things.objects))
    return [(thing, *middle, place) for thing, place in turns if thing != place]


def counted(value: Value) -> tuple[str, ...]:
    """The objects a counted value asks for where nothing distributes it: the first ``count``."""
    return value.objects[: value.count] if value.count else value.objects


def distinct_counts(requests: Sequence[MutableMapping[int, Value]]) -> None:
    """Counted values of several requests take different objects, in order: "one bulb on the
    bench and two bulbs in the crate" are three bulbs, "a seedling and a bulb into separate
    pots" two pots. Each request's parameter values are replaced (never changed in place:
    requests may share them). Only relations take objects
    (a thing is in one place; "soak two seedlings" and "pot one seedling" may share one); a
    request that distributes, or a count the objects left cannot meet, keeps its values."""
    taken: set[str] = set()
    for values in requests:
        if len(values) < 2 or assignment([values[index] for index in sorted(values)]) is not None:
            continue
        for index, value in list(values.items()):
            count = value.count or (1 if value.quantifier == "separate" else None)
            if not count:
                continue
            free = tuple(o for o in value.objects if o not in taken)
            if len(free) < count:
                continue
            if value.quantifier == "separate" and not value.count:  # "an apple and a pear on separate plates"
                values[index] = replace(value, objects=free[:1], mode="one")
            else:
                values[index] = replace(value, objects=free if value.mode == "ambiguous" else free[:count])
            taken.update(free[:count])


def _share(over: Value, shared: Value) -> int | None:
    """How many objects of ``shared`` each object of ``over`` gets, if ``over`` distributes."""
    if len(shared.objects) < 2:
        return None
    if over.quantifier == "each" and len(over.objects) > 1:
        if shared.count:
            return shared.count
        return 1 if shared.quantifier in ("a", "separate") else None
    if shared.quantifier == "separate" and over.mode == "and" and len(over.objects) > 1:
        return shared.count or 1
    return None


def _raw(text: str, token: Token) -> str:
    return text[token.start : token.end].lower()
