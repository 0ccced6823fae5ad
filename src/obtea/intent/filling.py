""""Pack the bag with the socks and a book": a verb of filling names the container first and
the things that go into it after "with", the other way round from "put the socks in the bag".

A verb fills when WordNet makes one of its senses "fill" ("make full") or a sense one or two
levels below it ("pack", "load", "stuff"); without WordNet nothing changes. The request asks
for each thing listed after "with" (the mentions of the unit and of the phrase-less clauses that
continue its list) in the container, by the domain's relation of containment: the two-place
predicate with a bare phrase "{thing} in {container}". A request another phrase already reads
(a verb of the domain's own) is left alone.
"""

from __future__ import annotations

from functools import lru_cache

from .anaphora import MEMBER_WORDS
from .clause_reader import ClauseReader
from .clauses import AND, COMMA
from .cues import DETERMINERS
from .lexicon import Phrase, Slot, Word
from .reading import Unit, Value
from .wordnet import wordnet

#: Senses of "fill" whose verb and the verbs below it fill a container.
_FILL_SENSES = (("fill", 1),)
#: Levels below a sense of filling at which a verb still fills ("load" -> "fill").
_LEVELS = 2
#: Words that may come before the verb ("please pack ...").
_BEFORE_VERB = {"please", "now", "then", "also", "just"}


def fill_with(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """``units`` with each "fill X with Y, Z" request read as Y and Z in X (see the module docs)."""
    phrase = _containment(reader)
    if phrase is None:
        return units
    kept: list[Unit] = []
    index = 0
    while index < len(units):
        unit = units[index]
        index += 1
        container, things = _frame(reader, unit)
        if container is None:
            kept.append(unit)
            continue
        while index < len(units) and _continues_list(reader, unit, units[index]):
            things += reader.real_mentions(units[index])
            unit.last = units[index].last
            index += 1
        domains = reader.param_domains[phrase.predicate]
        objects = tuple(dict.fromkeys(o for m in things for o in m.objects if o in domains[0] and o != container))
        if not objects:
            kept.append(unit)
            continue
        unit.phrase, unit.predicate, unit.negative = phrase, phrase.predicate, unit.negated
        unit.values = {0: Value(objects, "and" if len(objects) > 1 else "one"), 1: Value((container,))}
        kept.append(unit)
    return kept


def _frame(reader: ClauseReader, unit: Unit) -> tuple[str | None, list]:
    """The container and the things after "with" of a unit opening with a verb of filling."""
    tokens = reader.tokens
    if unit.phrase is not None and not unit.phrase.derived:
        return None, []
    verb = unit.first
    while verb <= unit.last and tokens[verb].text in _BEFORE_VERB:
        verb += 1
    if verb > unit.last or verb in reader.in_mention or not _fills(tokens[verb].text):
        return None, []
    position = verb + 1
    while position <= unit.last and tokens[position].text in DETERMINERS:
        position += 1
    container = next((m for m in unit.mentions if m.first == position and len(m.objects) == 1), None)
    if container is None or container.last + 1 > unit.last or tokens[container.last + 1].text != "with":
        return None, []
    things = [m for m in reader.real_mentions(unit) if m.first > container.last + 1]
    return container.objects[0], things


def _continues_list(reader: ClauseReader, unit: Unit, following: Unit) -> bool:
    """Is ``following`` one more item of the list after "with" ("..., a book, and a pen"), one
    the problem has or a short one naming nothing ("..., a kettle, ...")?"""
    if following.sentence != unit.sentence or following.join not in (AND, COMMA) or following.phrase is not None:
        return False
    words = range(following.first, following.last + 1)
    if reader.real_mentions(following):
        return all(reader.tokens[i].text in DETERMINERS or i in reader.in_mention for i in words)
    return len(words) <= MEMBER_WORDS and all(reader.tokens[i].text.isalpha() for i in words)


def _containment(reader: ClauseReader) -> Phrase | None:
    """The bare phrase "{thing} in {container}" of the domain's relation of containment."""
    for phrase in reader.phrases:
        elements = phrase.elements
        if (phrase.bare and not phrase.negative and len(elements) == 3
                and isinstance(elements[0], Slot) and isinstance(elements[2], Slot)
                and isinstance(elements[1], Word) and elements[1].stems & {"in", "into"}
                and len(reader.param_domains.get(phrase.predicate, ())) == 2):
            return phrase
    return None


@lru_cache(maxsize=1024)
def _fills(word: str) -> bool:
    """Does a sense of the verb ``word`` fill (see the module docs)?"""
    lexicon = wordnet()
    if lexicon is None:
        return False
    targets = {lexicon.sense(lemma, "v", number) for lemma, number in _FILL_SENSES} - {None}
    for synset in lexicon.synsets(word, "v"):
        if synset in targets or any(h in targets for h, _ in lexicon.hypernyms(synset, _LEVELS)):
            return True
    return False
