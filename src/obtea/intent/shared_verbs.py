"""Two verbs over one object: "peel and slice the apples" asks for the apples peeled and sliced.

The clauses are cut at "and", so the first verb stands alone ("peel") and the object comes
with the second ("slice the apples"). A clause that is nothing but a request word, followed in
the same sentence by "and" and a request over named things, takes those things as its own.
"""

from __future__ import annotations

from .clause_reader import ClauseReader
from .clauses import AND
from .cues import BARE_REQUEST_WORDS, OPENERS
from .reading import Unit

#: Words around a lone verb that ask nothing of their own ("please", "first", "then").
_POLITE = BARE_REQUEST_WORDS | OPENERS | {"first", "to"}


def share_objects_with_next_verb(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """Give each lone verb the things of the request after it (see the module docs)."""
    for unit, following in zip(units, units[1:]):
        if (unit.phrase is None or unit.values or reader.real_mentions(unit) or unit.negated
                or following.phrase is None or following.join != AND or following.sentence != unit.sentence
                or not reader.real_mentions(following) or not _only_cue(reader, unit)):
            continue
        unit.mentions = list(following.mentions)
        reader.adopt(unit, unit.phrase, unit.negated)
        if not reader.complete(unit):
            unit.mentions, unit.values = [], {}
    return units


def _only_cue(reader: ClauseReader, unit: Unit) -> bool:
    """Is the clause its request words alone ("slice", "please peel", "make sure to wash")?"""
    return all(i in unit.cue or i in reader.wrapped or reader.tokens[i].text in _POLITE
               for i in range(unit.first, unit.last + 1))
