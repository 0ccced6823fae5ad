"""The passes across clauses: each takes the units (one request per clause, as
:class:`~obtea.intent.clause_reader.ClauseReader` read them) and returns them completed.

In order (:data:`PASSES`, run by :func:`obtea.intent.analysis.analyse`):

* :func:`mark_corrections` — "or rather" marks a correction, "Otherwise, ..." an alternative;
* :func:`~obtea.intent.filling.fill_with` — "pack the bag with the socks and a book": the
  things after "with" into the bag;
* :func:`~obtea.intent.lists.share_list_destination` — "put the pens, the rulers and the
  stapler into the drawer": every item into the drawer;
* :func:`~obtea.intent.state_words.name_states` — "clean the dust and the stains off the
  floor": the states the words name, of those the verb reads as;
* :func:`~obtea.intent.shared_verbs.share_objects_with_next_verb` — "peel and slice the
  apples": both verbs over the apples;
* :func:`lend_triggers` — a request word with nothing to act on passes its phrase on;
* :func:`inherit` — a unit without a phrase continues the request before it ("clean the floor
  and the chairs"), with its negation, names a second place for its things ("next to the
  shelf and on the floor"), or shares the phrase after it ("a coffee and a cake to table two");
* :func:`align` — a verb read one way alone joins the request the next unit completes;
* :func:`deliver_to_speaker` — "I'm at table 3. A water, please.": the thing to the speaker;
* :func:`share_arguments` — a parameter a unit leaves open is shared with its neighbours
  ("a milk or a yogurt at the bar", "beside or under the desk"), or set by "I am at table 3";
* :func:`repair` — an incomplete request takes a neighbour's predicate its mentions complete;
* :func:`remedy_described` — "the AC is on; please fix that" asks for the opposite state;
* :func:`apply_corrections` — a correction replaces the request it corrects;
* :func:`~obtea.intent.instruments.instrument_states` — "... using a wet sponge": the sponge
  wet too.

After them, once the units have predicates, :func:`drop_steps` drops a held object delivered
later (a step, not a goal) and :func:`drop_contradicted` a request a later one undoes.
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Callable

from ..domain.model import Domain
from .clause_reader import ClauseReader
from .clauses import AND, COMMA, NOR, OR, merge_join
from .cues import ALTERNATIVES, BARE_REQUEST_WORDS, CORRECTIONS, DETERMINERS, PLACE_OPENERS, REMEDIES, REMEDY_OBJECTS
from .filling import fill_with
from .imperatives import opens_with_verb
from .induction import split_name
from .instruments import instrument_states
from .lexicon import Phrase, Word, opposite_state_words
from .lists import share_list_destination
from .reading import Unit, Value
from .shared_verbs import share_objects_with_next_verb
from .state_words import name_states
from .text import SENTENCE_END, span_text

log = logging.getLogger(__name__)


def mark_corrections(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """"a water to table 2 — or rather a coffee": the unit after "or rather" is a correction of
    the request before, to replace it at the end of the passes (:func:`apply_corrections`). A
    correction, or an alternative opening a sentence ("... to table 2. Otherwise, a water."),
    joins the sentence before with ``|``, so it shares that request's arguments."""
    words = [t.text for t in reader.tokens]
    for position in range(len(words)):
        correcting = any(tuple(words[position : position + len(cue)]) == cue for cue in CORRECTIONS)
        opening = words[position] in ALTERNATIVES and (position == 0 or words[position - 1] in SENTENCE_END)
        if not (correcting or opening):
            continue
        index = next((i for i, u in enumerate(units) if u.first > position and reader.real_mentions(u)), None)
        before = next((u for u in reversed(units[:index or 0]) if u.last < position and reader.real_mentions(u)),
                      None)
        if index is None or before is None:
            continue
        unit = units[index]
        unit.correction, unit.join = unit.correction or correcting, OR
        unit.strong = unit.strong or opening  # "... Otherwise, open the curtains": whole requests
        moved = unit.sentence
        for later in units[index:]:
            if later.sentence == moved:
                later.sentence = before.sentence
    return units


def apply_corrections(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """Each correction replaces the nearest earlier request of the same predicate, and takes
    its place in the connectives ("bring a water to table 2, or rather a coffee": the coffee)."""
    dropped: set[int] = set()
    for index, unit in enumerate(units):
        if not unit.correction or unit.predicate is None:
            continue
        earlier = next((i for i in range(index - 1, -1, -1) if i not in dropped
                        and units[i].predicate == unit.predicate and units[i].sentence == unit.sentence), None)
        if earlier is None:
            continue
        dropped.add(earlier)
        unit.join, unit.marker, unit.strong = units[earlier].join, units[earlier].marker, units[earlier].strong
        log.debug("'%s' corrected by a later request",
                  span_text(reader.text, reader.tokens, units[earlier].first, units[earlier].last))
    return [u for i, u in enumerate(units) if i not in dropped]


def lend_triggers(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """A request word with nothing to act on ("pick up and hold the water", "bring either
    coffee or tea") passes its phrase to the next unit and is dropped."""
    kept: list[Unit] = []
    for index, unit in enumerate(units):
        empty = not reader.real_mentions(unit) and not reader.complete(unit)
        if not empty:
            kept.append(unit)
            continue
        following = units[index + 1] if index + 1 < len(units) else None
        if unit.phrase is not None and following is not None and following.phrase is None \
                and not following.excepted \
                and reader.real_mentions(following) and reader.fits(following, unit.predicate):
            following.cue = set(unit.cue)
            reader.adopt(following, unit.phrase, following.negated or unit.negated)
        if following is not None:  # keep the connective and group marker of the dropped unit
            if unit.join is not None and (unit.phrase is not None or following.join in (None, COMMA)):
                # a clause naming nothing known ("or on top of the shelf" with no shelf)
                # leaves the next request its own connective
                following.join = merge_join(unit.join, following.join)
            following.marker = following.marker or unit.marker
            following.strong = following.strong or unit.strong
    return kept


def inherit(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """A unit without a phrase continues the request before it ("clean the floor and the
    chairs"), or else shares the phrase after it ("the chips and the cake to table 2",
    "neither the tube light nor the hall light should be on"); with neither, it takes the
    only relation its mentions fit."""
    previous: Unit | None = None
    for index, unit in enumerate(units):
        later = _next_phrase(reader, units, index) if unit.phrase is None else None
        if unit.rejected is not None and later is not None and not _first_role(reader, unit, later.predicate):
            later = None  # "wipe the bar and put the cake on the table": the bar is no cake
        if unit.phrase is None and unit.rejected is not None and later is None:
            names = ", ".join(o for m in reader.real_mentions(unit) for o in m.objects)
            reader.reading.warnings.append(
                f"'{span_text(reader.text, reader.tokens, unit.first, unit.last)}' reads as "
                f"{unit.rejected.predicate}, which does not apply to {names}")
            reader.reading.complete = False
        elif unit.phrase is None and reader.real_mentions(unit):
            if reader.tokens[unit.first].text in PLACE_OPENERS and elliptic_relation(reader, unit, previous):
                pass  # "... next to the shelf and on the floor": a second place for the same things
            elif previous is not None and unit.rejected is None and reader.fits(unit, previous.predicate):
                unit.inherited = True
                if unit.excepted:  # "switch the lights off, except the tube light"
                    listed = {o for v in previous.values.values() for o in v.objects}
                    if reader.complete(previous) and any(set(m.objects) & listed for m in reader.real_mentions(unit)):
                        # an exception from the objects the request lists (not "clean everything")
                        reader.adopt(unit, previous.phrase, not previous.negated)
                        _except(reader, previous, unit)
                else:
                    reader.adopt(unit, previous.phrase, _continued_negation(unit, previous))
            elif later is not None:
                unit.inherited = True
                reader.adopt(unit, later.phrase, unit.negated or later.negated)
                if unit.negated and not later.negated and later.join == OR:
                    # "I don't want the hall light or the tube light on": neither
                    later.join = AND
                    reader.adopt(later, later.phrase, True)
            elif not elliptic_relation(reader, unit, previous):
                by_types(reader, unit)
        if unit.phrase is not None:
            previous = unit
    return units


def _continued_negation(unit: Unit, previous: Unit) -> bool:
    """Is an elliptical unit that continues ``previous`` negated? It carries the negation of the
    request before ("don't turn on the AC, and the hall light too": neither), except after
    "nor", whose join negates it already ("don't turn on the AC nor the hall light")."""
    if unit.join == NOR and unit.marker is None:
        return unit.negated
    return previous.negated or unit.negated


def _except(reader: ClauseReader, request: Unit, exception: Unit) -> None:
    """Take the excepted objects out of the request ("the lights ... except the tube light")."""
    for param, value in exception.values.items():
        mine = request.values.get(param)
        if mine is None or value.mention is None:
            continue
        left = tuple(o for o in mine.objects if o not in value.objects)
        if left and left != mine.objects:
            request.values[param] = Value(left, mine.mode if len(left) > 1 else "one", mine.mention)


def align(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """A verb read one way alone may belong to the request the next unit completes:
    "take a cake and a coffee over to table 1" is a delivery of both, not a cake held."""
    for unit, following in itertools.pairwise(units):
        if (unit.phrase is None or unit.inherited or following.sentence != unit.sentence
                or following.join not in (AND, OR) or following.predicate in (None, unit.predicate)
                or not (following.inherited or following.phrase is not None and following.phrase.bare)
                or len(reader.param_domains[unit.predicate]) > 1 and (reader.complete(unit) or _stranded(reader, unit))):
            # a relation whose place is named, or whose preposition ends it, stays
            # ("next to the shelf and on the floor", "beside or under the desk")
            continue
        for phrase, bound, cue in unit.options:
            if phrase.predicate == following.predicate and cue & unit.cue and not phrase.bare:
                unit.bound, unit.cue = dict(bound), set(cue)
                reader.adopt(unit, phrase, unit.negated)
                break
    return units


def _first_role(reader: ClauseReader, unit: Unit, predicate: str | None) -> bool:
    """Does the unit's first mention fit the first parameter of ``predicate``?"""
    real = reader.real_mentions(unit)
    return predicate is not None and bool(real) and bool(set(real[0].objects) & reader.param_domains[predicate][0])


def _next_phrase(reader: ClauseReader, units: list[Unit], index: int) -> Unit | None:
    unit = units[index]
    for other in units[index + 1 :]:
        if other.sentence != unit.sentence:
            return None
        if other.phrase is not None:
            if _opens_with_verb(reader, other) and _opens_with_verb(reader, _run_head(units, index)):
                return None  # "buff the bowl and the plate, and set the cup ...": two requests, two verbs
            return other if reader.fits(unit, other.predicate) else None
    return None


def _run_head(units: list[Unit], index: int) -> Unit:
    """The first of the units without a phrase that end at ``index`` in one sentence ("buff
    the bowl" for "the plate" in "buff the bowl and the plate")."""
    head = index
    while head > 0 and units[head - 1].phrase is None and units[head - 1].sentence == units[index].sentence:
        head -= 1
    return units[head]


def _opens_with_verb(reader: ClauseReader, unit: Unit) -> bool:
    return opens_with_verb(reader.tokens, reader.in_mention, unit.first)


def elliptic_relation(reader: ClauseReader, unit: Unit, previous: Unit | None) -> bool:
    """"dessert is available but not on the bar": a place with a relation word, about the
    object of the request before."""
    if previous is None or previous.sentence != unit.sentence:
        return False
    before = {o for v in previous.values.values() for o in v.objects}
    matches = []
    for phrase in reader.phrases:
        domains = reader.param_domains[phrase.predicate]
        if not phrase.bare or len(domains) != 2 or not before & domains[0]:
            continue
        found = reader.match(phrase, unit, supplied=1)
        if found is not None and 1 in found[0] and 0 not in found[0]:
            matches.append((phrase, found))
    if not matches:
        return False
    # the relation made for the place named ("on the floor": on the floor, not on top of it)
    phrase, found = min(matches, key=lambda match: len(reader.param_domains[match[0].predicate][1]))
    domains = reader.param_domains[phrase.predicate]
    unit.bound, unit.cue = {1: found[0][1]}, found[1]
    reader.adopt(unit, phrase, unit.negated)
    unit.values[0] = Value(tuple(o for o in previous.values[0].objects if o in domains[0])
                           if 0 in previous.values else tuple(sorted(o for o in before if o in domains[0])), "and", None)
    return True


def by_types(reader: ClauseReader, unit: Unit) -> None:
    """The one goal relation whose parameters the unit's mentions fill exactly."""
    fits = []
    mentions = reader.real_mentions(unit)
    for name, domains in reader.param_domains.items():
        # only relations: "milk to the kitchen" is at(milk,kitchen), but "the door" alone
        # says nothing of whether it should be open
        if len(domains) != len(mentions) or len(domains) < 2:
            continue
        if all(any(o in allowed for o in m.objects) for m, allowed in zip(mentions, domains)):
            fits.append(name)
    if len(fits) != 1:
        return
    unit.predicate = fits[0]
    unit.negative = unit.negated
    for index, (mention, allowed) in enumerate(zip(mentions, reader.param_domains[fits[0]])):
        unit.values[index] = reader.value(mention, allowed)


def deliver_to_speaker(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """"I'm at table three. A water, please.": a request that names only things to serve, with
    the speaker's place known, asks for them at that place (the one relation of a thing and a
    place whose places include the speaker's). Words other than politeness ("the coffee was
    cold") make it no request."""
    context = reader.context
    if context is None:
        return units
    for unit in units:
        mentions = reader.real_mentions(unit)
        if unit.predicate is not None or unit.rejected is not None or not mentions or unit.negated:
            continue
        words = {reader.tokens[i].text for i in range(unit.first, unit.last + 1) if i not in reader.in_mention}
        if not words <= BARE_REQUEST_WORDS | DETERMINERS | {",", "!"}:
            continue
        relations = [name for name, domains in reader.param_domains.items()
                     if len(domains) == 2 and context in domains[1]
                     and all(set(m.objects) & domains[0] for m in mentions)]
        if len(relations) != 1:
            continue
        unit.predicate, unit.negative = relations[0], False
        domains = reader.param_domains[unit.predicate]
        unit.values[0] = reader.value(mentions[0], domains[0], unit) if len(mentions) == 1 else \
            Value(tuple(o for m in mentions for o in m.objects if o in domains[0]), "and", None)
        unit.values[1] = Value((context,))
    return units


def share_arguments(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """Open parameters from the neighbours that ask for the same predicate (the nearest
    after first, "coffee and dessert to table 3"; then before), then from "I am at ..."."""
    context = reader.context
    for index, unit in enumerate(units):
        if unit.predicate is None:
            continue
        last = len(reader.param_domains[unit.predicate]) - 1
        if (0 not in unit.values and reader.names_missing_thing(unit)
                or last > 0 and last not in unit.values and reader.names_missing_place(unit)):
            unit.predicate = None  # about a thing or a place the problem lacks (reported): no other instead
            continue
        for param in range(len(reader.param_domains[unit.predicate])):
            if param in unit.values:
                continue
            value = _on_top_of_previous(reader, units, index, param)
            if value is None:
                value = _neighbour_value(reader, units, index, param)
            if value is None and index + 1 < len(units) and _stranded(reader, unit):
                value = _stranded_place(reader, unit, units[index + 1], param)
            if value is None and context is not None and context in reader.param_domains[unit.predicate][param]:
                value = Value((context,))
            if value is not None:
                unit.values[param] = value
    return units


def _on_top_of_previous(reader: ClauseReader, units: list[Unit], index: int, param: int) -> Value | None:
    """"Set the tray on the desk and the lamp on top": a place said as a bare "on top"
    (no "of") is the thing the request before put down."""
    unit = units[index]
    words = [t.text for t in reader.tokens[unit.first : unit.last + 1]]
    if index == 0 or param != len(reader.param_domains[unit.predicate]) - 1 or words[-2:] != ["on", "top"]:
        return None
    previous = units[index - 1]
    thing = previous.values.get(0) if previous.sentence == unit.sentence and previous.predicate else None
    if thing is None or not set(thing.objects) <= reader.param_domains[unit.predicate][param]:
        return None
    return thing


#: Words that end a request whose place the next clause names ("next to or on", "on top of or in").
_STRANDED = PLACE_OPENERS | {"of"}


def _stranded(reader: ClauseReader, unit: Unit) -> bool:
    """Does the unit end in a preposition whose place the next clause names ("beside or under
    the desk")?"""
    return reader.tokens[unit.last].text in _STRANDED and unit.last not in reader.in_mention


def _stranded_place(reader: ClauseReader, unit: Unit, following: Unit, param: int) -> Value | None:
    """"set the lamp beside or under the desk": a request ending in its preposition shares
    the place of the next clause, which names it after a preposition of its own."""
    if (following.sentence != unit.sentence or following.predicate is None or param not in following.values
            or len(reader.param_domains[following.predicate]) != len(reader.param_domains[unit.predicate])):
        return None
    value = following.values[param]
    allowed = reader.param_domains[unit.predicate][param]
    objects = tuple(o for o in value.objects if o in allowed)
    return Value(objects, value.mode if len(objects) > 1 else "one", value.mention) if objects else None


def _neighbour_value(reader: ClauseReader, units: list[Unit], index: int, param: int,
                     predicate: str | None = None) -> Value | None:
    unit = units[index]
    predicate = predicate or unit.predicate
    after = []
    for other in units[index + 1 :]:
        if other.phrase is not None and not other.inherited and not other.phrase.bare \
                and other.phrase is not unit.phrase:
            break
        after.append(other)
    before = list(reversed(units[:index]))
    # "the milk to table 1 or table 2 and ...": an alternative shares with the request before
    for other in [*before, *after] if unit.join == OR else [*after, *before]:
        if other.sentence == unit.sentence and other.predicate == predicate and param in other.values:
            return other.values[param]
    return None


def repair(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """A request left incomplete takes the predicate of a neighbour its mentions complete
    ("get a coffee and a dessert made": both are to be made)."""
    for index, unit in enumerate(units):
        if unit.predicate is None or reader.complete(unit):
            continue
        neighbours = [u for u in [*units[index + 1 : index + 2], *units[max(index - 1, 0) : index]]
                      if u.sentence == unit.sentence and u.predicate not in (None, unit.predicate)
                      and u.phrase is not None and reader.complete(u)]
        for other in neighbours:
            if not reader.fits(unit, other.predicate):
                continue
            saved = (unit.phrase, unit.predicate, unit.negated, unit.negative, unit.values, unit.bound)
            unit.bound = {}
            reader.adopt(unit, other.phrase, unit.negated)
            for param in range(len(reader.param_domains[unit.predicate])):
                if param not in unit.values:
                    value = _neighbour_value(reader, units, index, param)
                    if value is not None:
                        unit.values[param] = value
            if reader.complete(unit):
                break
            unit.phrase, unit.predicate, unit.negated, unit.negative, unit.values, unit.bound = saved
    return units


def remedy_described(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """"The AC is on and the curtains are open; please fix that": a description of the state
    followed by a request to remedy it asks for the opposite of what it describes. A phrase
    that asks for its predicate in words naming the opposite state ("the floor is dirty" read
    as ``IsClean``) already reads the remedy and keeps its polarity."""
    remedy = _remedy_position(reader)
    if remedy is None:
        return units
    for unit in units:
        if unit.last < remedy and unit.phrase is not None and unit.phrase.bare \
                and not (_names_opposite(unit.phrase) and not unit.phrase.negative):
            unit.negative = not unit.negative
            log.debug("%s: a described state to remedy, polarity flipped", unit.predicate)
    return units


def _remedy_position(reader: ClauseReader) -> int | None:
    """Where a request to remedy what was described begins ("fix that", "sort it out")."""
    words = [t.text for t in reader.tokens]
    for i in range(len(words)):
        for cue in REMEDIES:
            end = i + len(cue)
            if tuple(words[i:end]) == cue and set(words[end : end + 2]) & REMEDY_OBJECTS:
                return i
    return None


def _names_opposite(phrase: Phrase) -> bool:
    """Do the phrase's words name the opposite of its predicate's state ("dirty" of IsClean)?"""
    opposite = set().union(*(opposite_state_words(w) for w in split_name(phrase.predicate).words))
    return any(opposite & element.stems for element in phrase.elements if isinstance(element, Word))


def drop_steps(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """"Grab the yogurt and bring it to table 3": holding the yogurt is a step, undone by
    the delivery (an action adding the later literal deletes the earlier one over the same
    object), so only the delivery is the goal."""
    consumed = _consumed_pairs(reader.domain)
    kept = []
    for index, unit in enumerate(units):
        objects = {o for v in unit.values.values() for o in v.objects}
        later = units[index + 1 :]
        step = not unit.negative and any(
            other.sentence == unit.sentence and not other.negative and other.join != OR
            and (unit.predicate, other.predicate) in consumed
            and objects & {o for v in other.values.values() for o in v.objects}
            for other in later)
        if step:
            log.debug("dropped %s: a step of a later request", unit.predicate)
        else:
            kept.append(unit)
    return kept


def drop_contradicted(reader: ClauseReader, units: list[Unit]) -> list[Unit]:
    """A request undone by a later one over the same literal ("hold the mug ... put the
    mug down") is dropped: the later words win, and the goal stays satisfiable."""
    def signed(unit: Unit) -> set[tuple[tuple, bool]]:
        domains = len(reader.param_domains[unit.predicate])
        if any(i not in unit.values for i in range(domains)):
            return set()
        args = itertools.product(*(unit.values[i].objects for i in range(domains)))
        return {((unit.predicate, a), not unit.negative) for a in args}

    kept = []
    for index, unit in enumerate(units):
        mine = signed(unit)
        later = set().union(*(signed(u) for u in units[index + 1 :] if u.join != OR)) if index + 1 < len(units) else set()
        if any((atom, not sign) in later for atom, sign in mine):
            reader.reading.warnings.append(
                f"'{span_text(reader.text, reader.tokens, unit.first, unit.last)}' is undone by a later request; "
                "the later one is kept")
        else:
            kept.append(unit)
    return kept



def _consumed_pairs(domain: Domain) -> set[tuple[str, str]]:
    """(earlier, later): some action adds a ``later`` atom and deletes an ``earlier`` atom
    that shares a parameter with it (PutDown adds ``On(?o,?p)``, deletes ``Holding(?o)``)."""
    pairs = set()
    for schema in domain.actions:
        deletes = [*schema.delete, *(d for f in schema.foralls for d in f.delete)]
        for added in schema.add:
            for deleted in deletes:
                if deleted.predicate != added.predicate and set(deleted.args) & set(added.args):
                    pairs.add((deleted.predicate, added.predicate))
    return pairs


#: The passes that complete the units, in the order they run.
PASSES: tuple[Callable[[ClauseReader, list[Unit]], list[Unit]], ...] = (
    mark_corrections, fill_with, share_list_destination, name_states, share_objects_with_next_verb, lend_triggers, inherit, align, deliver_to_speaker, share_arguments, repair, remedy_described,
    apply_corrections, instrument_states)
