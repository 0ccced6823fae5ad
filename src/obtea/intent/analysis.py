"""Reading an instruction's requests: from its words to candidate goal formulas.

The instruction is cut into clauses at connectives and sentence ends
(:mod:`obtea.intent.clauses`, which also joins the requests' formulas with ``&``, ``|`` and
``~`` as the connectives say).

Each clause (a *unit*) is read as one request: the lexicon phrase that reads it best
(:mod:`obtea.intent.lexicon`) gives its predicate and polarity, the object mentions
(:mod:`obtea.intent.mentions`) fill the predicate's parameters by type. A negating word of the
unit ("not", "don't", "never", "avoid", "refrain", "stop", "no") flips the polarity, except in
"don't forget" and "no matter", and in complaints ("not too cold" = "too cold"). Across units:
a unit without a phrase continues the request before it ("clean the floor and the chairs"),
with its negation ("do not put chips on the bar or bar 2" asks for neither), or shares the
phrase after it ("a coffee and a cake to table two"); a parameter a unit leaves open is shared
with its neighbours ("a milk or a yogurt at the bar"); pronouns stand for earlier mentions;
"I am at table 3" sets the place of requests that name none; conditions ("if ...") and reports
("I dropped my cup") ask for nothing; a held object delivered later is a step, not a goal.

Every literal keeps the span of the unit that asks for it (:class:`Anchor`). Where a mention is
ambiguous ("the table" among nine tables, "the light"), every reading is a candidate; the
model may rank them (:mod:`obtea.intent.interpreter`).

The parts: the cue words (:mod:`obtea.intent.cues`), the reading types
(:mod:`obtea.intent.reading`), the one-clause reader (:mod:`obtea.intent.clause_reader`), the
passes across clauses (:mod:`obtea.intent.passes`) and the reports to the user
(:mod:`obtea.intent.reports`); this module drives them.
"""

from __future__ import annotations

import itertools

from ..domain.model import Domain
from ..logic import And, Atom, Formula, Not, Or, to_text
from .anaphora import oblique
from .change import prefer_changes
from .clause_reader import ClauseReader
from .clauses import AND, OR, Part, cut_clauses, join_all, join_sentence, merge_join
from .cues import PLACE_OPENERS
from .distribution import assignment, counted, distinct_counts, spread_over_places
from .passes import PASSES, drop_contradicted, drop_steps
from .reading import Anchor, Reading, Unit, Value
from .reports import report_ungrounded, report_unused
from .text import span_text

MAX_CANDIDATES = 12


def analyse(instruction: str, domain: Domain) -> Reading:
    """Read ``instruction`` against ``domain``'s lexicon and objects (see the module docs):
    clauses into units, each read alone, completed by the passes across clauses, then joined
    into candidate goal formulas."""
    reader = ClauseReader(instruction, domain)
    reading = reader.reading
    for mention in reader.mentions:
        for obj in mention.objects if mention.exact or len(mention.objects) == 1 else ():
            reading.mentioned.setdefault(obj, reader.anchor(mention.first, mention.last))
    units = _read_units(reader)
    for completing in PASSES:
        units = completing(reader, units)
    units = [u for u in units if u.predicate is not None]
    requests = [u for u in units if not reader.is_hint(u)]
    if requests:  # "It's so hot. Turn on the AC": the complaint explains the request
        units = requests
    report_ungrounded(reader, units)
    report_unused(reader, units)
    units = drop_contradicted(reader, drop_steps(reader, units))
    for unit in units:
        reader.settle(unit)
    distinct_counts([u.values for u in units])  # "one bulb here, two bulbs there": three bulbs
    reading.induced = any(u.phrase is not None and u.phrase.derived for u in units)
    alternatives = [unit_formulas(reader, u) for u in units]
    kept = [(u, a) for u, a in zip(units, alternatives) if a]
    if not kept:
        return reading
    units = [u for u, _ in kept]
    for choice in itertools.islice(itertools.product(*(a for _, a in kept)), MAX_CANDIDATES):
        formula = combine(units, list(choice))
        if formula is not None and all(not _same(formula, c) for c in reading.candidates):
            reading.candidates.append(formula)
    reading.candidates = prefer_changes(reading.candidates, reader.init)  # "the floor": the one to change
    return reading


def _read_units(reader: ClauseReader) -> list[Unit]:
    """The instruction's clauses, each read alone; "I am at table 3" is read first (requests
    without a place go there), conditions and reports drop out (their connective passes on)."""
    raw_units = cut_clauses(reader.tokens, reader.in_mention, Unit, PLACE_OPENERS)
    for unit in raw_units:
        unit.mentions = [m for m in reader.mentions if unit.first <= m.first and m.last <= unit.last
                         and m.first not in reader.instruments]  # "use the rag to ...": a means
        if reader.speaker_place(unit, [t.text for t in reader.tokens[unit.first : unit.last + 1]]):
            reader.context = reader.context or unit.context
    units: list[Unit] = []
    for index, unit in enumerate(raw_units):
        if unit.context is None and not reader.not_a_request(unit):
            units += reader.read_unit(unit)
            continue
        following = raw_units[index + 1] if index + 1 < len(raw_units) else None
        if following is not None and following.sentence == unit.sentence and unit.join is not None:
            following.join = merge_join(unit.join, following.join)  # "..., or if not, open ..."
            following.strong = following.strong or unit.strong
    return units


def unit_formulas(reader: ClauseReader, unit: Unit) -> list[Formula]:
    """The readings of one unit (several when a mention is ambiguous); records anchors."""
    domains = reader.param_domains[unit.predicate]
    if any(i not in unit.values for i in range(len(domains))):
        return []
    anchor = reader.anchor(unit.first, unit.last)
    values = [unit.values[index] for index in range(len(domains))]
    distributed = assignment(values)  # "one seedling in each pot": a pot each, not every pairing
    if distributed is None and len(values) > 1 and not unit.negative:  # "the cups into the buckets": a bucket each
        distributed = spread_over_places(values, _plural_place(reader, values[-1]))
    if distributed:
        return [literals(reader, unit, distributed, {"and"}, anchor)]
    options: list[list[tuple[tuple[str, ...], str]]] = []
    for value in values:
        if value.mode == "ambiguous":
            options.append([((o,), "one") for o in value.objects])
        else:
            options.append([(counted(value), value.mode)])
    formulas = []
    for choice in itertools.product(*options):
        # an object is not related to itself ("polish the table ... and put the rag under the table")
        combos = [args for args in itertools.product(*(objects for objects, _ in choice)) if len(set(args)) == len(args)]
        if combos:
            formulas.append(literals(reader, unit, combos, {mode for objects, mode in choice if len(objects) > 1}, anchor))
    if not formulas:
        reader.reading.warnings.append(
            f"'{span_text(reader.text, reader.tokens, unit.first, unit.last)}' would relate a thing to itself; left out")
    return formulas


def _plural_place(reader: ClauseReader, value: Value) -> bool:
    """Is ``value`` a plural noun after a preposition ("into the buckets")?"""
    mention = value.mention
    return (mention is not None and mention.plural and not mention.exact and oblique(reader.tokens, mention)
            and not reader.quantified(mention.first))


def literals(reader: ClauseReader, unit: Unit, combos: list[tuple[str, ...]], modes: set[str],
             anchor: Anchor) -> Formula:
    """The literals of one reading, one per argument tuple of ``combos``: several objects
    joined as their mentions join them (``modes``); a negating word over several objects asks
    for none of them."""
    parts: list[Formula] = []
    for args in combos:
        atom = Atom(unit.predicate, tuple(args))
        literal: Formula = Not(atom) if unit.negative else atom
        parts.append(literal)
        reader.reading.anchors.setdefault(to_text(literal), anchor)
        reader.reading.asked.setdefault((atom, not unit.negative), anchor)
    if len(parts) == 1:
        return parts[0]
    joiner = "or" if modes == {"or"} else "and"
    if unit.negated and joiner == "or":
        joiner = "and"  # "do not bring chips to tables 1 or 2": to neither
    return Or(tuple(parts)) if joiner == "or" else And(tuple(parts))

def combine(units: list[Unit], formulas: list[Formula]) -> Formula | None:
    """Join the unit formulas, sentence by sentence (:func:`obtea.intent.clauses.join_sentence`)."""
    sentences: dict[int, list[Part]] = {}
    for unit, formula in zip(units, formulas):
        join = unit.join
        if unit.inherited and unit.negated and join == OR:
            join = AND  # "not on the bar or bar 2": on neither
        if unit.open_series and not unit.inherited:
            join = AND  # "clean A, put B in C or on D, and ...": the "or" is inside one request
        whole = unit.strong and unit.phrase is not None and not unit.inherited and not unit.phrase.bare
        sentences.setdefault(unit.sentence, []).append(Part(formula, join, unit.marker, unit.strong, whole))
    return join_all(And, [join_sentence(parts) for parts in sentences.values()])


def _same(a: Formula, b: Formula) -> bool:
    return to_text(a) == to_text(b)
