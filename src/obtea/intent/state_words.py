"""The states a request names: "wipe the mud and the grease off the bench" asks for the bench
neither muddy nor greasy; "wipe the muddy, greasy bench" too.

A verb may read as several states of the domain ("clean" ends both ``dusty`` and ``stained``).
When the words of the request and of the clauses that continue it name some of those states,
by the predicate's own word ("stained") or by the noun it is made from ("stain", "stains",
"dust": the word without its adjective ending ``-y`` / ``-ed``), the request asks for exactly
those, for every object it names. A request that names none of them is left as read.
"""

from __future__ import annotations

from .clause_reader import ClauseReader
from .clauses import AND
from .induction import split_name
from .lexicon import Phrase
from .reading import Unit
from .text import singular

#: Adjective endings that make a state's name from a noun ("dust" -> "dusty", "stain" -> "stained").
_ENDINGS = ("ied", "ed", "y", "d")


def name_states(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """Each run of a one-argument request and the clauses without a request word after it,
    read with the states its words name (see the module docs). Runs before the phrases are
    lent and inherited, so the clauses it reads take the states as their own."""
    result: list[Unit] = []
    index = 0
    while index < len(units):
        head = units[index]
        end = index + 1
        while end < len(units) and units[end].sentence == head.sentence and units[end].phrase is None:
            end += 1  # "... and the stains off the floor": clauses the request goes on into
        run = units[index:end]
        result += _restated(reader, run) if _one_argument(reader, head) else run
        index = end
    return result


def _one_argument(reader: ClauseReader, unit: Unit) -> bool:
    return (unit.phrase is not None and not unit.inherited and unit.predicate in reader.param_domains
            and len(reader.param_domains[unit.predicate]) == 1)


def _restated(reader: ClauseReader, run: list[Unit]) -> list[Unit]:
    head = run[0]
    alternatives = _alternatives(reader, head)
    if len(alternatives) < 2:
        return run
    named = _named_states(reader, run[0].first, run[-1].last, alternatives)
    if not named or named == [head.predicate]:
        return run
    restated: list[Unit] = []
    for unit in run:
        negated = unit.negated or head.negated
        for number, predicate in enumerate(named):
            copy = unit if number == 0 else _copy(unit)
            copy.inherited = unit is not head
            if copy.inherited:
                copy.cue = set()
            reader.adopt(copy, alternatives[predicate], negated)
            restated.append(copy)
    return restated


def _alternatives(reader: ClauseReader, head: Unit) -> dict[str, Phrase]:
    """The one-argument states the head's very words read as, of its polarity ("clean": not
    dusty, not stained)."""
    found: dict[str, Phrase] = {head.predicate: head.phrase}
    for phrase, _bound, cue in head.options:
        if (cue == head.cue and phrase.negative == head.phrase.negative and phrase.predicate not in found
                and len(reader.param_domains.get(phrase.predicate, ())) == 1):
            found[phrase.predicate] = phrase
    return found


def _named_states(reader: ClauseReader, first: int, last: int, alternatives: dict[str, Phrase]) -> list[str]:
    """The predicates of ``alternatives`` a word between ``first`` and ``last`` names (outside
    object names), in the order the words come."""
    forms = {predicate: state_forms(predicate) for predicate in alternatives}
    named: list[str] = []
    for position in range(first, last + 1):
        if position in reader.in_mention:
            continue
        token = reader.tokens[position]
        words = {token.text, singular(token.text), token.form}
        for predicate, known in forms.items():
            if words & known and predicate not in named:
                named.append(predicate)
    return named


def state_forms(predicate: str) -> set[str]:
    """The words naming a state predicate: its last word, and that word without its adjective
    ending ("stained", "stain"; "dusty", "dust")."""
    words = split_name(predicate).words
    if not words:
        return set()
    word = words[-1]
    forms = {word}
    for ending in _ENDINGS:
        if word.endswith(ending) and len(word) - len(ending) >= 3:
            forms.add(word[: -len(ending)] + ("y" if ending == "ied" else ""))
    return forms


def _copy(unit: Unit) -> Unit:
    copy = Unit(unit.first, unit.last, AND, sentence=unit.sentence)
    copy.mentions, copy.bound, copy.cue = unit.mentions, dict(unit.bound), set(unit.cue)
    copy.inherited, copy.strong, copy.marker = unit.inherited, unit.strong, unit.marker
    return copy
