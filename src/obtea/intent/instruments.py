"""The state a request's instrument is named in: "scrub the tub using a wet sponge" asks for the
sponge wet as well (the means must be so to serve), while "scrub the greasy tub" describes the
tub as it is.

What a request is done with ("use the sponge to ...", "... using a sponge") is found by the
clause reader (``ClauseReader.instruments``). An adjective right before such a mention that
names a one-argument state of the domain, by the predicate's own word or a WordNet synonym of
it ("wet" and ``soaked`` share a synset), asks for that state of the mention and of the
instruments listed with it ("wet rags and brushes": both).
"""

from __future__ import annotations

from .anaphora import group_ending
from .clause_reader import ClauseReader
from .clauses import AND
from .lexicon import Phrase, Slot
from .mentions import Mention
from .reading import Unit, Value
from .state_words import state_forms
from .wordnet import wordnet


def instrument_states(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """``units`` and a request for each state an instrument is named in (see the module docs)."""
    if not reader.instruments or not units:
        return units
    states = _state_phrases(reader)
    added: list[Unit] = []
    tools = [m for m in reader.mentions if m.first in reader.instruments]
    for index, mention in enumerate(tools):
        before = mention.first - 1
        if before < 0 or before in reader.in_mention or before not in reader.instruments:
            continue
        predicate = _named_state(reader.tokens[before].text, states)
        if predicate is None:
            continue
        following = [m for m in tools[index:] if m is not mention]
        group = [mention]
        for other in following:  # "wet rags and scrub brushes": the list the adjective opens
            if group_ending(reader.tokens, [*group, other], other) != [*group, other]:
                break
            group.append(other)
        added.append(_request(reader, units, predicate, states[predicate], before, group))
    return [*units, *added]


def _state_phrases(reader: ClauseReader) -> dict[str, Phrase]:
    """A positive phrase of each one-argument predicate, by predicate."""
    found: dict[str, Phrase] = {}
    for phrase in reader.phrases:
        if (not phrase.negative and len(reader.param_domains.get(phrase.predicate, ())) == 1
                and any(isinstance(e, Slot) for e in phrase.elements)):
            found.setdefault(phrase.predicate, phrase)
    return found


def _named_state(word: str, states: dict[str, Phrase]) -> str | None:
    """The state predicate ``word`` names, by the predicate's word or a WordNet synonym."""
    synonyms = {word}
    lexicon = wordnet()
    if lexicon is not None:
        for pos in ("a", "s"):
            for synset in lexicon.synsets(word, pos):
                synonyms.update(lemma.lower() for lemma in synset.lemmas)
    for predicate in states:
        if state_forms(predicate) & synonyms:
            return predicate
    return None


def _request(reader: ClauseReader, units: list[Unit], predicate: str, phrase: Phrase, first: int,
             group: list[Mention]) -> Unit:
    sentence = next((u.sentence for u in units if u.first <= first <= u.last), units[-1].sentence)
    unit = Unit(first, group[-1].last, AND, sentence=sentence)
    unit.mentions, unit.bound = list(group), {0: group[0]}
    reader.adopt(unit, phrase, False)
    allowed = reader.param_domains[predicate][0]
    objects = tuple(dict.fromkeys(o for m in group for o in m.objects if o in allowed))
    if objects:
        unit.values[0] = Value(objects, "and" if len(objects) > 1 else "one", group[0])
    return unit
