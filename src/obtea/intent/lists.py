"""A list of things under one verb, with the place at its end: "Put the pens, the rulers, and
the stapler into the drawer" asks for each of them in the drawer.

The clauses are cut at the commas, so the verb's clause ("put the pens") is a request that
lacks its place, the middle items ("the rulers") are bare names, and the last item carries the
place ("the stapler into the drawer"). :func:`share_list_destination` finds such a run and
reads every item with the verb's phrase whose words before the missing slot ("into") stand
before a mention in the last clause that fits the slot: the first such place after the last
item ("into the drawer by the desk": the drawer). The verb alone does not choose the relation
("put" reads as in, on, next to, ...); the preposition at the list's end does.

An item may carry a state word before its name ("a sliced pear"): it is an item like the others
and asks for that state as well. Adjectives before a name ("a whole melon") belong to the item.
"""

from __future__ import annotations

from .clause_reader import ClauseReader
from .clauses import AND
from .cues import DETERMINERS, EVERY, PLACE_OPENERS
from .distribution import SEPARATE
from .lexicon import Phrase, Slot, Word
from .mentions import Mention
from .reading import Unit, Value
from .wordnet import wordnet

#: Words a bare list item may hold besides its name ("and the rulers", "all three cups").
_ITEM_WORDS = {",", "and", "also", "then", "plus"} | DETERMINERS | EVERY


def share_list_destination(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """Read each run "verb item, item, ..., item prep place" as the verb's request for every
    item (see the module docs); other units stay as they are."""
    index = 0
    while index < len(units):
        head = units[index]
        end = index + 1
        states: list[Unit] = []  # "a sliced pear": the item's state, asked for as well
        while end < len(units) and units[end].sentence == head.sentence and (
                _bare(reader, units[end]) or _attributed(reader, units[end])):
            if units[end].phrase is not None:
                states.append(_state_of(reader, units[end]))
            end += 1
        if end < len(units) and units[end].sentence == head.sentence and _incomplete_head(reader, head) \
                and (end > index + 1 or _opens_with_item(reader, units[end])):
            shared = _share(reader, head, units[index + 1 : end], units[end])
            if shared is False:
                del units[end]  # "..., and a stapler into the drawer" with no stapler: it only named the place
            elif shared:
                units[end + 1 : end + 1] = states
                end += len(states)
        index = end
    return units


def _attributed(reader: ClauseReader, unit: Unit) -> bool:
    """A clause that names a thing with a state word before it ("a sliced pear"): a one-argument
    request whose words all stand right before the thing's name."""
    real = reader.real_mentions(unit)
    if unit.phrase is None or unit.negated or len(real) != 1 or len(reader.param_domains[unit.predicate]) != 1:
        return False
    thing = real[0]
    return bool(unit.cue) and max(unit.cue) < thing.first and all(
        i in unit.cue or i in reader.in_mention or reader.tokens[i].text in _ITEM_WORDS or _adjective(reader, i)
        for i in range(unit.first, unit.last + 1))


def _state_of(reader: ClauseReader, unit: Unit) -> Unit:
    """A copy of an attributed item's request for its state, before the list's phrase reads it."""
    state = Unit(unit.first, unit.last, AND, sentence=unit.sentence)
    state.mentions, state.bound, state.cue = unit.mentions, dict(unit.bound), set(unit.cue)
    reader.adopt(state, unit.phrase, False)
    return state


def _adjective(reader: ClauseReader, position: int) -> bool:
    """Is the word at ``position`` an adjective right before a name ("a whole melon")?"""
    lexicon = wordnet()
    word = reader.tokens[position].text
    before_name = position + 1 in reader.in_mention
    return before_name and lexicon is not None and bool(lexicon.synsets(word, "a") or lexicon.synsets(word, "s"))


def _incomplete_head(reader: ClauseReader, unit: Unit) -> bool:
    """A verb's clause that names its first argument and lacks a later one ("put the pens")."""
    return unit.phrase is not None and not unit.negated and 0 in unit.values and not reader.complete(unit)


def _bare(reader: ClauseReader, unit: Unit) -> bool:
    """A clause that only names things ("the rulers", "and two cups")."""
    if unit.phrase is not None or not reader.real_mentions(unit):
        return False
    return all(i in reader.in_mention or reader.tokens[i].text in _ITEM_WORDS or reader.tokens[i].text.isdigit()
               or _adjective(reader, i) for i in range(unit.first, unit.last + 1))


def _opens_with_item(reader: ClauseReader, unit: Unit) -> bool:
    """Does the clause begin with a name ("the ruler and the stapler next to ...", "a whole
    melon on ...")?"""
    first = unit.first
    while first <= unit.last and (reader.tokens[first].text in _ITEM_WORDS or _adjective(reader, first)):
        first += 1
    return any(m.first == first for m in reader.real_mentions(unit)) or _missing_item(reader, unit, first)


def _missing_item(reader: ClauseReader, unit: Unit, position: int) -> bool:
    """Is the word at ``position`` a noun the problem has nothing for, right before a preposition
    of place ("... and drinks on the table" with no drink): an item, though it names nothing."""
    lexicon = wordnet()
    after = position + 1
    return (lexicon is not None and after <= unit.last and position not in reader.in_mention
            and reader.tokens[after].text in PLACE_OPENERS and bool(lexicon.synsets(reader.tokens[position].text, "n")))


def _share(reader: ClauseReader, head: Unit, items: list[Unit], last: Unit) -> bool | None:
    """Read the run with the phrase its end chooses; False when the last clause names no item
    of its own (only the place), None when it names no place for the head's verb."""
    found = _destination(reader, head, last)
    if found is None:
        return None
    phrase, parameter, place, position = found
    final = [m for m in reader.real_mentions(last) if m.last < position]
    for unit, thing in [(head, head.values[0].mention), *((u, reader.real_mentions(u)[0]) for u in items),
                        *([(last, final[0])] if final else [])]:
        if thing is None:
            continue
        unit.bound, unit.cue = {0: thing, parameter: place}, set(head.cue)
        unit.inherited = unit is not head
        reader.adopt(unit, phrase, head.negated)
    if len(final) > 1:  # "... the ruler and the stapler next to the lamp": both
        allowed = reader.param_domains[phrase.predicate][0]
        objects = tuple(dict.fromkeys(o for m in final for o in m.objects if o in allowed))
        last.values[0] = Value(objects, "and" if len(objects) > 1 else "one", final[0])
    return bool(final)


def _destination(reader: ClauseReader, head: Unit, last: Unit) -> tuple[Phrase, int, Mention, int] | None:
    """The head's phrase (among those opening with its words) whose words before its missing slot
    stand first in ``last`` before a mention that fits the slot: the phrase, the slot's
    parameter, the mention and the position of those words."""
    best: tuple[tuple[int, int, int], tuple[Phrase, int, Mention, int]] | None = None
    for phrase in _verb_phrases(reader, head):
        domains = reader.param_domains[phrase.predicate]
        missing = [i for i in range(len(domains)) if i not in head.values]
        if len(missing) != 1:
            continue
        words = _words_before(phrase, missing[0])
        if not words:
            continue
        for position in range(last.first, last.last - len(words) + 1):
            if not all(_accepts(reader, position + k, word) for k, word in enumerate(words)):
                continue
            after = position + len(words)
            while after <= last.last and reader.tokens[after].text in DETERMINERS | EVERY | SEPARATE:
                after += 1  # "on separate plates"
            place = next((m for m in reader.real_mentions(last) if m.first == after
                          and any(o in domains[missing[0]] for o in m.objects)), None)
            if place is not None:
                # the first place after the items; "next to" before "to"; "on the floor": onfloor before ontop
                key = (-position, len(words), -len(domains[missing[0]]))
                if best is None or key > best[0]:
                    best = (key, (phrase, missing[0], place, position))
                break
    return None if best is None else best[1]


def _verb_phrases(reader: ClauseReader, head: Unit) -> list[Phrase]:
    """The phrases that open with the head's very words and then its first argument ("put
    {0} next to {1}", "put {0} into {1}", ...), whatever follows."""
    cue = sorted(head.cue)
    found = []
    for phrase in reader.phrases:
        if phrase.negative or phrase.predicate not in reader.param_domains or not phrase.elements:
            continue
        first_slot = next((i for i, e in enumerate(phrase.elements) if isinstance(e, Slot)), None)
        if first_slot is None or first_slot != len(cue) or phrase.elements[first_slot].parameter != 0:
            continue
        if all(_accepts(reader, position, word) for position, word in zip(cue, phrase.elements[:first_slot])):
            found.append(phrase)
    return found


def _words_before(phrase: Phrase, parameter: int) -> list[Word]:
    """The words of ``phrase`` right before the slot of ``parameter`` ("next", "to")."""
    elements = list(phrase.elements)
    slot = next((i for i, e in enumerate(elements) if isinstance(e, Slot) and e.parameter == parameter), None)
    if slot is None:
        return []
    words: list[Word] = []
    for element in reversed(elements[:slot]):
        if not isinstance(element, Word):
            break
        words.insert(0, element)
    return words


def _accepts(reader: ClauseReader, position: int, word: Word) -> bool:
    token = reader.tokens[position]
    return position not in reader.in_mention and (token.form in word.stems or token.text in word.stems)
