"""What the reading tells the user besides the goal: things the instruction names that the
domain lacks (with the closest objects), requests left with an open parameter, and objects
named but used by no literal. Each function adds to the reader's
:class:`~obtea.intent.reading.Reading` (``ungrounded``, ``warnings``, ``complete``).
"""

from __future__ import annotations

from ..suggest import closest_names
from .clause_reader import ClauseReader
from .cues import (
    COMMON,
    DETERMINERS,
    EVERY,
    FUNCTION_WORDS,
    NEGATORS,
    PLACE_PREPOSITIONS,
    PRONOUNS,
)
from .distribution import SEPARATE
from .grammar import goal_parameter_types
from .lexicon import Word
from .reading import Unit
from .text import span_text


def report_unused(reader: ClauseReader, units: list[Unit]) -> None:
    """Objects the instruction names that no literal uses."""
    used = {v.mention for u in units for v in u.values.values() if v.mention is not None}
    used_objects = {o for u in units for v in u.values.values() for o in v.objects}
    for mention in reader.mentions:
        if (mention in used or not mention.exact or reader.tokens[mention.first].text in PRONOUNS
                or mention.first in reader.instruments  # a tool to do it with is no goal
                or mention in reader.describing):  # "the box by the door": which box
            continue
        if set(mention.objects) & used_objects:
            continue
        reader.reading.warnings.append(
            f"'{span_text(reader.text, reader.tokens, mention.first, mention.last)}' "
            f"({', '.join(mention.objects)}) is mentioned but not part of the goal")


def report_ungrounded(reader: ClauseReader, units: list[Unit]) -> None:
    """Requests with an open parameter: name the unknown noun and the closest objects."""
    reported: set[str] = set()
    for unknown in reader.unknowns:
        _ungrounded(reader, unknown.phrase, unknown.closest, reported, unknown.kind)
    report_unknown_places(reader, reported)
    for unit in units:
        open_params = [p for p in range(len(reader.param_domains[unit.predicate])) if p not in unit.values]
        if not open_params:
            continue
        word = _unknown_noun(reader, unit)
        kinds = goal_parameter_types(reader.domain, unit.predicate)
        if word is not None and not any(u.first <= word <= u.last for u in reader.unknowns):
            noun = reader.tokens[word].text
            pool = [*reader.domain.objects, *reader.domain.synonyms]
            closest = tuple(dict.fromkeys(reader.domain.synonyms.get(n, n) for n in closest_names(noun, pool)))
            _ungrounded(reader, noun, closest, reported)
        missing = ", ".join(kinds[p] for p in open_params)
        reader.reading.warnings.append(
            f"'{span_text(reader.text, reader.tokens, unit.first, unit.last)}' asks for {unit.predicate} "
            f"but names no {missing}")
        reader.reading.complete = False


def report_unknown_places(reader: ClauseReader, reported: set) -> None:
    """"bring the mug to the patio": a noun after a place preposition that names nothing."""
    vocabulary = {w for p in reader.phrases for e in p.elements if isinstance(e, Word) for w in e.stems}
    for i, token in enumerate(reader.tokens):
        if token.text not in PLACE_PREPOSITIONS:
            continue
        j = i + 1
        while j < len(reader.tokens) and reader.tokens[j].text in DETERMINERS | EVERY | SEPARATE:  # "in each crate"
            j += 1
        if j >= len(reader.tokens) or j in reader.in_mention:
            continue
        noun = reader.tokens[j]
        if (noun.text.isalpha() and len(noun.text) >= 3 and noun.text not in COMMON
                and noun.text not in FUNCTION_WORDS
                and noun.text not in PRONOUNS and noun.form not in vocabulary
                and noun.text not in NEGATORS and not any(u.first <= j <= u.last for u in reader.unknowns)):
            pool = [*reader.domain.objects, *reader.domain.synonyms]
            closest = tuple(dict.fromkeys(reader.domain.synonyms.get(n, n) for n in closest_names(noun.text, pool)))
            _ungrounded(reader, noun.text, closest, reported)


def _ungrounded(reader: ClauseReader, word: str, closest: tuple[str, ...], reported: set,
                kind: str | None = None) -> None:
    if word in reported:
        return
    reported.add(word)
    reader.reading.ungrounded.append({"word": word, "closest": list(closest), **({"type": kind} if kind else {})})
    if kind is not None:
        reader.reading.warnings.append(f"the problem has no '{word}' (no object of the domain's type {kind})")
        return
    hint = f"; closest: {', '.join(closest)}" if closest else ""
    reader.reading.warnings.append(f"no object '{word}' in the domain{hint}")


def _unknown_noun(reader: ClauseReader, unit: Unit) -> int | None:
    for i in range(unit.first + 1, unit.last + 1):
        token = reader.tokens[i]
        if (reader.tokens[i - 1].text in DETERMINERS and token.text.isalpha() and len(token.text) >= 3
                and i not in reader.in_mention and i not in unit.cue and token.text not in COMMON
                and token.text not in PRONOUNS):
            return i
    return None
