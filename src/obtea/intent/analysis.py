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
"""

from __future__ import annotations

import itertools
import logging
from dataclasses import dataclass, field, replace

from ..domain.model import Domain
from ..logic import And, Atom, Formula, Not, Or, to_text
from ..suggest import closest_names
from .clauses import AND, CONNECTIVE_WORDS, OR, Clause, Part, cut_clauses, join_all, join_sentence, merge_join
from .grammar import goal_parameter_types, goal_predicates
from .lexicon import Phrase, Slot, Word, domain_phrases
from .mentions import Mention, find_mentions, find_unknowns
from .text import SENTENCE_END, span_text, tokenize

log = logging.getLogger(__name__)

_NEGATORS = {"not", "never", "no", "avoid", "refrain", "stop", "nothing", "neither", "nor", "prevent"}
_CANCEL_NEGATION = {"forget", "fail", "hesitate"}  # "don't forget to ..." asks for it
#: "no matter what", "no problem": a "no" that negates nothing.
_NOT_NEGATING_AFTER_NO = {"matter", "problem", "worries", "worry", "rush", "hurry", "doubt"}
#: Words opening a clause that is no request: a condition, and subjects of a report.
_CONDITIONS = {"if", "when", "whenever", "unless", "because"}
_SUBJECTS = {"i", "we", "someone", "somebody", "he", "she", "they", "you"}
_PAST = {"dropped", "left", "spilled", "spilt", "forgot", "lost", "broke", "made", "got", "had", "was",
         "were", "did", "put", "took", "brought", "came", "went", "saw", "finished", "already"}
_OPENERS = {"oh", "so", "well", "hey", "hi", "hello", "um", "and", "ok", "okay", "also", "by"}
#: Prepositions before a place ("to the patio": a place the domain may not have).
_PLACE_PREPOSITIONS = {"to", "at", "on", "onto", "into", "in", "inside"}
#: Quantifiers before a singular noun that mean all its objects.
_EVERY = {"every", "each", "all", "both"}
#: Words that stand for several things named earlier.
_PLURAL_ANAPHORS = {"them", "both", "those", "these"}
#: Words that stand for something named earlier ("put it down", "whip one up").
_ANAPHORS = {"it", "them", "one", "those", "these", "both", "there"}
#: Words that wrap a request without changing it ("make sure", "please"): never phrase words.
_WRAPPERS = {("make", "sure"), ("make", "certain"), ("see", "to")}
_DETERMINERS = {"a", "an", "some", "the", "my", "any", "this", "that", "our", "your", "more"}
_SPEAKER = {("i", "am"), ("we", "are"), ("i", "will", "be"), ("we", "will", "be"), ("i", "sit"), ("my", "table", "is")}
_PRONOUNS = {"me", "us", "i", "you", "it", "them"}
#: Words that never name an object the domain lacks (for "no object '...'" reports).
_COMMON = {
    "moment", "minute", "second", "while", "time", "bit", "lot", "way", "thing", "something", "one",
    "area", "place", "spot", "side", "good", "nice", "little", "favor", "favour", "hand", "heads",
    "please", "thanks", "sure", "same", "other", "rest", "order", "serving", "cup", "glass", "bottle",
    "bag", "piece", "plate", "bowl", "can", "box", "couple", "few", "pair", "quick", "look", "chance",
    "room", "here", "there", "now", "today", "again", "too", "very", "fresh", "hot", "cold", "new",
    "clean", "treat", "kind", "sort", "type", "delivery", "help", "favourite", "favorite",
    "least", "most", "case", "all", "once", "end", "front", "back", "middle", "corner", "top", "general",
    "addition", "particular", "fact", "mind", "future", "meantime", "morning", "evening", "afternoon",
}
_FUNCTION_WORDS = CONNECTIVE_WORDS | {"what", "which"}
#: Words too common to make a phrase match on their own, unless every slot is bound.
_WEAK_WORDS = {"is", "are", "be", "to", "at", "on", "for", "in", "of", "from", "with", "by", "off",
               "over", "stays", "stay", "away", "up", "down", "the", "it", "there", "out", "into", "onto"}
MAX_GAP = 3  # tokens a phrase may skip between two of its elements
MAX_CANDIDATES = 12


@dataclass(frozen=True)
class Anchor:
    """The characters ``start``..``end`` of the instruction that ask for a literal."""

    start: int
    end: int
    text: str

    def to_json(self) -> dict:
        return {"text": self.text, "start": self.start, "end": self.end}


@dataclass
class _Value:
    """What fills one parameter: objects, how several of them combine, where they come from."""

    objects: tuple[str, ...]
    mode: str = "one"  # one | and | or | ambiguous
    mention: Mention | None = None


@dataclass
class _Unit(Clause):
    """One request of the instruction: a clause, and what the analysis reads in it."""

    mentions: list[Mention] = field(default_factory=list)
    phrase: Phrase | None = None
    bound: dict[int, Mention] = field(default_factory=dict)
    cue: set[int] = field(default_factory=set)  # token positions of the phrase words
    negated: bool = False
    inherited: bool = False
    values: dict[int, _Value] = field(default_factory=dict)
    predicate: str | None = None
    negative: bool = False
    context: str | None = None  # "I am at table 3": a place, not a request
    rejected: Phrase | None = None  # a phrase that matched but cannot take the unit's objects
    options: list = field(default_factory=list)  # every phrase that reads the unit: (phrase, bound, cue)


@dataclass
class Reading:
    """The analysis of one instruction.

    ``candidates`` are goal formulas, best first (empty: the structure found no request);
    ``anchors`` map each literal of the candidates (``to_text``) to its span; ``asked`` the
    signed atoms some unit asks for (every reading), ``mentioned`` every object named,
    ``cued`` the predicates some phrase names, ``negations`` the spans of negating words;
    ``ungrounded`` names of things the domain lacks with their closest objects; ``warnings``
    what the user should know (words left out, parameters left open).
    """

    instruction: str
    candidates: list[Formula] = field(default_factory=list)
    anchors: dict[str, Anchor] = field(default_factory=dict)
    asked: dict[tuple[Atom, bool], Anchor] = field(default_factory=dict)
    mentioned: dict[str, Anchor] = field(default_factory=dict)
    cued: set[str] = field(default_factory=set)
    negations: list[Anchor] = field(default_factory=list)
    ungrounded: list[dict] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    complete: bool = True

    @property
    def ambiguous(self) -> bool:
        return len(self.candidates) > 1


def analyse(instruction: str, domain: Domain) -> Reading:
    """Read ``instruction`` against ``domain``'s lexicon and objects (see the module docs)."""
    return _Analysis(instruction, domain).run()


class _Analysis:
    def __init__(self, instruction: str, domain: Domain):
        self.text = instruction
        self.domain = domain
        self.tokens = tokenize(instruction)
        self.mentions = find_mentions(self.tokens, domain)
        self.unknowns = [u for u in find_unknowns(self.tokens, domain)
                         if not any(m.first <= u.last and u.first <= m.last for m in self.mentions if m.exact)]
        self.mentions = _resolve_heads(self.mentions)
        self.in_mention = {i for m in self.mentions for i in range(m.first, m.last + 1)}
        self.wrapped = self._wrapped()
        self.phrases = [p for p in domain_phrases(domain) if p.words]
        self.reading = Reading(instruction)
        self.param_domains = {
            name: [set(domain.objects_of_type(t)) for t in goal_parameter_types(domain, name)]
            for name in goal_predicates(domain)
        }
        # where things can be: the last parameter of a relation ("On(item, place)")
        relations = [d for d in self.param_domains.values() if len(d) >= 2]
        self.places = set().union(*(d[-1] - d[0] for d in relations)) if relations else set()
        self.context: str | None = None  # where the speaker is ("I'm at table 3")

    # -- driver ------------------------------------------------------------------------------
    def run(self) -> Reading:
        reading = self.reading
        for mention in self.mentions:
            for obj in mention.objects if mention.exact or len(mention.objects) == 1 else ():
                reading.mentioned.setdefault(obj, self.anchor(mention.first, mention.last))
        raw_units = cut_clauses(self.tokens, self.in_mention, _Unit)
        for unit in raw_units:  # "I am at table 3" first: requests without a place go there
            unit.mentions = [m for m in self.mentions if unit.first <= m.first and m.last <= unit.last]
            if self._speaker_place(unit, [t.text for t in self.tokens[unit.first : unit.last + 1]]):
                self.context = self.context or unit.context
        units: list[_Unit] = []
        for index, unit in enumerate(raw_units):
            if unit.context is None and not self._not_a_request(unit):
                units += self.read_unit(unit)
                continue
            following = raw_units[index + 1] if index + 1 < len(raw_units) else None
            if following is not None and following.sentence == unit.sentence and unit.join is not None:
                following.join = merge_join(unit.join, following.join)  # "..., or if not, open ..."
                following.strong = following.strong or unit.strong
        context = self.context
        units = self.lend_triggers(units)
        self.inherit(units)
        self.align(units)
        self.share_arguments(units, context)
        self.repair(units)
        units = [u for u in units if u.predicate is not None]
        requests = [u for u in units if not self.is_hint(u)]
        if requests:  # "It's so hot. Turn on the AC": the complaint explains the request
            units = requests
        self.report_ungrounded(units)
        self.report_unused(units)
        units = self.drop_contradicted(self.drop_steps(units))
        for unit in units:
            self.settle(unit)
        alternatives = [self.unit_formulas(u) for u in units]
        kept = [(u, a) for u, a in zip(units, alternatives) if a]
        if not kept:
            return reading
        units = [u for u, _ in kept]
        for choice in itertools.islice(itertools.product(*(a for _, a in kept)), MAX_CANDIDATES):
            formula = self.combine(units, list(choice))
            if formula is not None and all(not _same(formula, c) for c in reading.candidates):
                reading.candidates.append(formula)
        return reading

    def anchor(self, first: int, last: int) -> Anchor:
        return Anchor(self.tokens[first].start, self.tokens[last].end, span_text(self.text, self.tokens, first, last))

    def raw(self, index: int) -> str:
        token = self.tokens[index]
        return self.text[token.start : token.end].lower()

    # -- segmentation --------------------------------------------------------------------------
    def _wrapped(self) -> set[int]:
        """Positions of words that only wrap a request ("make" of "make sure")."""
        words = [t.text for t in self.tokens]
        wrapped = set()
        for i in range(len(words)):
            for pair in _WRAPPERS:
                if tuple(words[i : i + len(pair)]) == pair:
                    wrapped.update(range(i, i + len(pair)))
        return wrapped

    # -- one unit ------------------------------------------------------------------------------
    def read_unit(self, unit: _Unit) -> list[_Unit]:
        """Phrase, polarity and arguments of ``unit``; a second request in the same words
        ("go to the exit with empty hands") comes back as a further unit."""
        best = self.best_phrase(unit, set(), set())
        if best is not None:
            unit.phrase, unit.bound, unit.cue = best
        negators = [i for i in self._negators(unit) if i not in unit.cue]  # "no {makable}" is its own
        unit.negated = bool(negators)
        if unit.phrase is not None and unit.phrase.complaint and unit.phrase.text.startswith("too"):
            unit.negated = False  # "not too cold" asks what "too cold" asks
        unit.negated ^= unit.negated_by_connective
        self.reading.negations += [self.anchor(i, i) for i in negators]
        if unit.phrase is None:
            return [unit]
        self._adopt(unit, unit.phrase, unit.negated)
        if unit.phrase.negative:
            self.reading.negations.append(self.anchor(min(unit.cue), max(unit.cue)))
        extra = self.second_request(unit)
        return [unit] if extra is None else [unit, extra]

    def _adopt(self, unit: _Unit, phrase: Phrase, negated: bool) -> None:
        unit.phrase, unit.predicate, unit.negated = phrase, phrase.predicate, negated
        unit.negative = phrase.negative ^ negated
        self.reading.cued.add(phrase.predicate)
        unit.values = {}
        self.fill(unit)

    def best_phrase(self, unit: _Unit, used: set, cue_taken: set) -> tuple[Phrase, dict, set] | None:
        """The phrase that reads ``unit`` best: one that can fill its predicate, with the most
        words matched, then the most arguments bound (the domain's own phrases before derived ones)."""
        best: tuple | None = None
        real = [m for m in self.real_mentions(unit) if m not in used]
        for phrase in self.phrases:
            found = self.match(phrase, unit, used, cue_taken)
            if found is None:
                continue
            bound, cue = found
            domains = self.param_domains[phrase.predicate]
            complete = self.fillable(phrase, unit, bound, used)
            fits = not real or any(o in allowed for m in real for allowed in domains for o in m.objects) \
                or all(self._default(phrase, i) is not None for i in range(len(domains)))  # "turn the AC down"
            score = (fits, complete, len(bound), len(cue), not phrase.derived)
            if fits and not used:
                unit.options.append((phrase, bound, cue))
            if best is None or score > best[0]:
                best = (score, phrase, bound, cue)
        if best is None:
            return None
        if not best[0][0]:  # "wipe the bar": the phrase does not take what the unit names
            if not used:
                unit.rejected = best[1]
            return None
        return best[1], best[2], best[3]

    def second_request(self, unit: _Unit) -> _Unit | None:
        """A further phrase in the unit over mentions the first left unused."""
        used = {v.mention for v in unit.values.values() if v.mention is not None}
        spare = [m for m in self.real_mentions(unit) if m not in used]
        found = self.best_phrase(unit, used, unit.cue)
        if found is None:
            return None
        phrase, bound, cue = found
        if not (set(bound.values()) & set(spare)) and len(cue) < 2:
            return None
        extra = _Unit(unit.first, unit.last, AND, None, False, unit.sentence)
        extra.mentions = [m for m in unit.mentions if m not in used]
        extra.bound, extra.cue = bound, cue
        self._adopt(extra, phrase, unit.negated)
        if not self._complete(extra):
            return None
        if phrase.negative:
            self.reading.negations.append(self.anchor(min(cue), max(cue)))
        return extra

    def _not_a_request(self, unit: _Unit) -> bool:
        """A condition ("if you are holding chips") or a report of the past ("I dropped my
        cup") asks for nothing; its objects stay for the pronouns after it."""
        words = [t.text for t in self.tokens[unit.first : unit.last + 1]]
        while words and words[0] in _OPENERS:
            words = words[1:]
        if not words:
            return False
        if words[0] in _CONDITIONS:
            return True
        if words[0] in _SUBJECTS and len(words) > 1:
            verb = words[1]
            return verb in _PAST or verb.endswith("ed") and verb not in ("need", "feed", "seed")
        return False

    def _negators(self, unit: _Unit) -> list[int]:
        """Positions of the unit's negating words, unless they cancel ("don't forget")."""
        found = []
        for i in range(unit.first, unit.last + 1):
            word = self.tokens[i].text
            if word not in _NEGATORS or i in self.in_mention:
                continue
            following = self.tokens[i + 1].text if i + 1 < len(self.tokens) else ""
            if word == "no" and following in _NOT_NEGATING_AFTER_NO:
                continue
            found.append(i)
        if any(t.text in _CANCEL_NEGATION for t in self.tokens[unit.first : unit.last + 1]):
            return []
        return found

    def _speaker_place(self, unit: _Unit, words: list[str]) -> bool:
        """"I am at table 3", "we're by the window table 6": remember the place."""
        for start in range(min(len(words), 3)):
            for pattern in _SPEAKER:
                if tuple(words[start : start + len(pattern)]) == pattern:
                    places = [m for m in unit.mentions if m.exact and len(m.objects) == 1]
                    if places and all(m.objects[0] in self.places for m in places):
                        unit.context = places[-1].objects[0]
                        return True
        return False

    def match(self, phrase: Phrase, unit: _Unit, used: set = frozenset(), cue_taken: set = frozenset(),
              supplied: int = 0) -> tuple[dict[int, Mention], set[int]] | None:
        """Match ``phrase`` inside ``unit``: its words in order (gaps of at most
        :data:`MAX_GAP` tokens), slots bound to well-typed mentions where there are some. A
        word before a later slot may be missing with its slot ("bring {item} to {place}"
        matches "bring a coffee"), to be filled from the unit's neighbours."""
        starts = {m.first: m for m in unit.mentions if m not in used and not m.weak}
        domains = self.param_domains[phrase.predicate]
        elements = phrase.elements
        best: tuple | None = None

        def step(index: int, pos: int, first: bool, bound: dict, cue: set) -> None:
            nonlocal best
            if index == len(elements):
                key = (len(bound), -max(cue, default=0))
                if best is None or key > best[0]:
                    best = (key, dict(bound), set(cue))
                return
            element = elements[index]
            limit = unit.last if first else min(unit.last, pos + MAX_GAP)
            if isinstance(element, Word):
                if (cue and index + 1 < len(elements) and isinstance(elements[index + 1], Slot)
                        and any(isinstance(e, Slot) for e in elements[:index])):
                    step(index + 2, pos, False, bound, cue)  # "bring {item} [to {place}]"
                for j in range(pos, limit + 1):
                    token = self.tokens[j]
                    if j in self.in_mention or j in self.wrapped or j in cue_taken:
                        continue
                    if token.form in element.stems or token.text in element.stems:
                        step(index + 1, j + 1, False, bound, cue | {j})
                        if first:
                            continue
                        break
                return
            assert isinstance(element, Slot)
            for j in range(pos, limit + 1):
                mention = starts.get(j)
                if mention is None or mention in bound.values():
                    continue
                if any(o in domains[element.parameter] for o in mention.objects):
                    step(index + 1, mention.last + 1, False, {**bound, element.parameter: mention}, cue)
                    break
            step(index + 1, pos, first, bound, cue)  # the slot may stay open

        step(0, unit.first, True, {}, set())
        if best is None or not best[2]:
            return None
        bound, cue = best[1], best[2]
        slots = sum(isinstance(e, Slot) for e in elements)
        if all(self.tokens[j].text in _WEAK_WORDS for j in cue) and len(bound) + supplied < slots:
            return None  # "the chips are tasty" is no "{item} are on {place}"
        return bound, cue

    def fillable(self, phrase: Phrase, unit: _Unit, bound: dict[int, Mention], used: set = frozenset()) -> bool:
        """Can every parameter of the phrase's predicate be filled within the unit?"""
        domains = self.param_domains[phrase.predicate]
        taken = set(bound.values()) | set(used)
        for index, allowed in enumerate(domains):
            if index in bound:
                continue
            mention = next((m for m in sorted(unit.mentions, key=lambda m: m.weak)
                            if m not in taken and any(o in allowed for o in m.objects)), None)
            if mention is not None:
                taken.add(mention)
            elif self._default(phrase, index) is None and self.antecedent(unit, allowed) is None \
                    and self.context not in allowed:
                return False
        return True

    def _default(self, phrase: Phrase | None, index: int) -> _Value | None:
        if phrase is not None:
            for element in phrase.elements:
                if isinstance(element, Slot) and element.parameter == index and element.defaults:
                    return _Value(element.defaults, "or" if len(element.defaults) > 1 else "one")
        if phrase is not None:
            allowed = self.param_domains[phrase.predicate][index]
            if len(allowed) == 1:
                return _Value(tuple(allowed))
        return None

    def antecedent(self, unit: _Unit, allowed: set[str]) -> Mention | None:
        """What "it", "them" or "one" of the unit stands for: the last earlier mention that fits."""
        said = {self.raw(i) for i in range(unit.first, unit.last + 1) if i not in self.in_mention}
        if not said & _ANAPHORS:
            return None
        if said & _ANAPHORS == {"there"}:  # "bring a yogurt there": a place named before
            allowed = allowed & self.places
        earlier = [m for m in self.mentions if m.last < unit.first and m.exact
                   and self.tokens[m.first].text not in _PRONOUNS and any(o in allowed for o in m.objects)]
        return earlier[-1] if earlier else None

    def antecedents(self, unit: _Unit, allowed: set[str]) -> tuple[str, ...]:
        """The objects a pronoun of the unit stands for: "them" after "the coffee nor the
        dessert" is both, "it" the last one."""
        last = self.antecedent(unit, allowed)
        if last is None:
            return ()
        said = {self.raw(i) for i in range(unit.first, unit.last + 1) if i not in self.in_mention}
        if not said & _PLURAL_ANAPHORS:
            return tuple(o for o in last.objects if o in allowed)
        sentence = [t for t in self.tokens[: last.first] if t.text in SENTENCE_END]
        start = self.tokens.index(sentence[-1]) if sentence else -1
        group = [m for m in self.mentions if start < m.first and m.last < unit.first and m.exact
                 and self.tokens[m.first].text not in _PRONOUNS and any(o in allowed for o in m.objects)]
        return tuple(dict.fromkeys(o for m in group for o in m.objects if o in allowed))

    def fill(self, unit: _Unit) -> None:
        """Parameters from the bound slots, then from the unit's other mentions by type, then
        from the phrase's defaults or what a pronoun stands for."""
        domains = self.param_domains[unit.predicate]
        for index, mention in list(unit.bound.items()):
            if self.tokens[mention.first].text in _PRONOUNS:  # "join me at the bar": the bar
                other = [m for m in self.real_mentions(unit) if m not in unit.bound.values()
                         and any(o in domains[index] for o in m.objects)]
                if other:
                    unit.bound[index] = other[0]
        used = set(unit.bound.values())
        for index, mention in unit.bound.items():
            unit.values[index] = self.value(mention, domains[index], unit)
        for index, allowed in enumerate(domains):
            if index in unit.values:
                continue
            candidates = [m for m in unit.mentions if m not in used and any(o in allowed for o in m.objects)]
            candidates.sort(key=lambda m: (m.weak, self.tokens[m.first].text in _PRONOUNS))
            if candidates:
                used.add(candidates[0])
                unit.values[index] = self.value(candidates[0], allowed, unit)
                continue
            default = self._default(unit.phrase, index)
            earlier = self.antecedents(unit, allowed)
            if earlier and (default is None or len(allowed) > 1):
                unit.values[index] = _Value(earlier, "and", None)
            elif default is not None:
                unit.values[index] = default

    def value(self, mention: Mention, allowed: set[str], unit: _Unit | None = None) -> _Value:
        objects = tuple(o for o in mention.objects if o in allowed)
        if not mention.exact and unit is not None:  # "the light in the hall": the hall light
            for other in unit.mentions:
                narrowed = tuple(o for o in objects if o in other.objects)
                if other.weak and other is not mention and narrowed:
                    objects = narrowed
                    break
        if len(objects) == 1:
            return _Value(objects, "one", mention)
        if mention.exact:
            return _Value(objects, mention.joiner, mention)
        every = mention.first > 0 and self.tokens[mention.first - 1].text in _EVERY  # "every light"
        return _Value(objects, "and" if mention.plural or every else "ambiguous", mention)

    def settle(self, unit: _Unit) -> None:
        """Under a negating word "the light" means any light: "without turning on the light"."""
        if unit.negated:
            for value in unit.values.values():
                if value.mode == "ambiguous":
                    value.mode = "and"

    # -- across units --------------------------------------------------------------------------
    def lend_triggers(self, units: list[_Unit]) -> list[_Unit]:
        """A request word with nothing to act on ("pick up and hold the water", "bring either
        coffee or tea") passes its phrase to the next unit and is dropped."""
        kept: list[_Unit] = []
        for index, unit in enumerate(units):
            empty = not self.real_mentions(unit) and not self._complete(unit)
            if not empty:
                kept.append(unit)
                continue
            following = units[index + 1] if index + 1 < len(units) else None
            if unit.phrase is not None and following is not None and following.phrase is None \
                    and not following.excepted \
                    and self.real_mentions(following) and self._fits(following, unit.predicate):
                following.cue = set(unit.cue)
                self._adopt(following, unit.phrase, following.negated or unit.negated)
            if following is not None:  # keep the connective and group marker of the dropped unit
                following.join = following.join if unit.join is None else merge_join(unit.join, following.join)
                following.marker = following.marker or unit.marker
                following.strong = following.strong or unit.strong
        return kept

    def is_hint(self, unit: _Unit) -> bool:
        """A complaint that names nothing ("it is too dark"): a request only when nothing
        else in the instruction is one."""
        return (unit.phrase is not None and unit.phrase.complaint and not unit.negated
                and not self.real_mentions(unit) and all(v.mention is None for v in unit.values.values()))

    def real_mentions(self, unit: _Unit) -> list[Mention]:
        """The unit's mentions other than pronouns ("me" names the customer)."""
        return [m for m in unit.mentions if self.tokens[m.first].text not in _PRONOUNS and not m.weak]

    def _complete(self, unit: _Unit) -> bool:
        if unit.predicate is None:
            return False
        return all(i in unit.values for i in range(len(self.param_domains[unit.predicate])))

    def _fits(self, unit: _Unit, predicate: str | None) -> bool:
        """Does some mention of the unit fit a parameter of ``predicate``?"""
        if predicate is None:
            return False
        domains = self.param_domains[predicate]
        return any(o in allowed for m in self.real_mentions(unit) for allowed in domains for o in m.objects)

    def inherit(self, units: list[_Unit]) -> None:
        """A unit without a phrase continues the request before it ("clean the floor and the
        chairs"), or else shares the phrase after it ("the chips and the cake to table 2",
        "neither the tube light nor the hall light should be on"); with neither, it takes the
        only relation its mentions fit."""
        previous: _Unit | None = None
        for index, unit in enumerate(units):
            later = self._next_phrase(units, index) if unit.phrase is None else None
            if unit.rejected is not None and later is not None and not self._first_role(unit, later.predicate):
                later = None  # "wipe the bar and put the cake on the table": the bar is no cake
            if unit.phrase is None and unit.rejected is not None and later is None:
                names = ", ".join(o for m in self.real_mentions(unit) for o in m.objects)
                self.reading.warnings.append(
                    f"'{span_text(self.text, self.tokens, unit.first, unit.last)}' reads as "
                    f"{unit.rejected.predicate}, which does not apply to {names}")
                self.reading.complete = False
            elif unit.phrase is None and self.real_mentions(unit):
                if previous is not None and unit.rejected is None and self._fits(unit, previous.predicate):
                    unit.inherited = True
                    if unit.excepted:  # "switch the lights off, except the tube light"
                        listed = {o for v in previous.values.values() for o in v.objects}
                        if self._complete(previous) and any(set(m.objects) & listed for m in self.real_mentions(unit)):
                            # an exception from the objects the request lists (not "clean everything")
                            self._adopt(unit, previous.phrase, not previous.negated)
                            self._except(previous, unit)
                    else:
                        self._adopt(unit, previous.phrase, previous.negated or unit.negated)
                elif later is not None:
                    unit.inherited = True
                    self._adopt(unit, later.phrase, unit.negated or later.negated)
                    if unit.negated and not later.negated and later.join == OR:
                        # "I don't want the hall light or the tube light on": neither
                        later.join = AND
                        self._adopt(later, later.phrase, True)
                elif not self.elliptic_relation(unit, previous):
                    self.by_types(unit)
            if unit.phrase is not None:
                previous = unit

    def _except(self, request: _Unit, exception: _Unit) -> None:
        """Take the excepted objects out of the request ("the lights ... except the tube light")."""
        for param, value in exception.values.items():
            mine = request.values.get(param)
            if mine is None or value.mention is None:
                continue
            left = tuple(o for o in mine.objects if o not in value.objects)
            if left and left != mine.objects:
                request.values[param] = _Value(left, mine.mode if len(left) > 1 else "one", mine.mention)

    def align(self, units: list[_Unit]) -> None:
        """A verb read one way alone may belong to the request the next unit completes:
        "take a cake and a coffee over to table 1" is a delivery of both, not a cake held."""
        for unit, following in zip(units, units[1:]):
            if (unit.phrase is None or unit.inherited or following.sentence != unit.sentence
                    or following.join not in (AND, OR) or following.predicate in (None, unit.predicate)
                    or not (following.inherited or following.phrase is not None and following.phrase.bare)):
                continue
            for phrase, bound, cue in unit.options:
                if phrase.predicate == following.predicate and cue & unit.cue and not phrase.bare:
                    unit.bound, unit.cue = dict(bound), set(cue)
                    self._adopt(unit, phrase, unit.negated)
                    break

    def _first_role(self, unit: _Unit, predicate: str | None) -> bool:
        """Does the unit's first mention fit the first parameter of ``predicate``?"""
        real = self.real_mentions(unit)
        return predicate is not None and bool(real) and bool(set(real[0].objects) & self.param_domains[predicate][0])

    def _next_phrase(self, units: list[_Unit], index: int) -> _Unit | None:
        unit = units[index]
        for other in units[index + 1 :]:
            if other.sentence != unit.sentence:
                return None
            if other.phrase is not None:
                return other if self._fits(unit, other.predicate) else None
        return None

    def elliptic_relation(self, unit: _Unit, previous: _Unit | None) -> bool:
        """"dessert is available but not on the bar": a place with a relation word, about the
        object of the request before."""
        if previous is None or previous.sentence != unit.sentence:
            return False
        before = {o for v in previous.values.values() for o in v.objects}
        for phrase in self.phrases:
            domains = self.param_domains[phrase.predicate]
            if not phrase.bare or len(domains) != 2 or not before & domains[0]:
                continue
            found = self.match(phrase, unit, supplied=1)
            if found is None or 1 not in found[0] or 0 in found[0]:
                continue
            unit.bound, unit.cue = {1: found[0][1]}, found[1]
            self._adopt(unit, phrase, unit.negated)
            unit.values[0] = _Value(tuple(o for o in before if o in domains[0]), "and", None)
            return True
        return False

    def by_types(self, unit: _Unit) -> None:
        """The one goal relation whose parameters the unit's mentions fill exactly."""
        fits = []
        mentions = self.real_mentions(unit)
        for name, domains in self.param_domains.items():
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
        for index, (mention, allowed) in enumerate(zip(mentions, self.param_domains[fits[0]])):
            unit.values[index] = self.value(mention, allowed)

    def share_arguments(self, units: list[_Unit], context: str | None) -> None:
        """Open parameters from the neighbours that ask for the same predicate (the nearest
        after first, "coffee and dessert to table 3"; then before), then from "I am at ..."."""
        for index, unit in enumerate(units):
            if unit.predicate is None:
                continue
            for param in range(len(self.param_domains[unit.predicate])):
                if param in unit.values:
                    continue
                value = self._neighbour_value(units, index, param)
                if value is None and context is not None and context in self.param_domains[unit.predicate][param]:
                    value = _Value((context,))
                if value is not None:
                    unit.values[param] = value

    def _neighbour_value(self, units: list[_Unit], index: int, param: int,
                         predicate: str | None = None) -> _Value | None:
        unit = units[index]
        predicate = predicate or unit.predicate
        after = []
        for other in units[index + 1 :]:
            if other.phrase is not None and not other.inherited and not other.phrase.bare \
                    and other.phrase is not unit.phrase:
                break
            after.append(other)
        for other in [*after, *reversed(units[:index])]:
            if other.sentence == unit.sentence and other.predicate == predicate and param in other.values:
                return other.values[param]
        return None

    def repair(self, units: list[_Unit]) -> None:
        """A request left incomplete takes the predicate of a neighbour its mentions complete
        ("get a coffee and a dessert made": both are to be made)."""
        for index, unit in enumerate(units):
            if unit.predicate is None or self._complete(unit):
                continue
            neighbours = [u for u in [*units[index + 1 : index + 2], *units[max(index - 1, 0) : index]]
                          if u.sentence == unit.sentence and u.predicate not in (None, unit.predicate)
                          and u.phrase is not None and self._complete(u)]
            for other in neighbours:
                if not self._fits(unit, other.predicate):
                    continue
                saved = (unit.phrase, unit.predicate, unit.negated, unit.negative, unit.values, unit.bound)
                unit.bound = {}
                self._adopt(unit, other.phrase, unit.negated)
                for param in range(len(self.param_domains[unit.predicate])):
                    if param not in unit.values:
                        value = self._neighbour_value(units, index, param)
                        if value is not None:
                            unit.values[param] = value
                if self._complete(unit):
                    break
                unit.phrase, unit.predicate, unit.negated, unit.negative, unit.values, unit.bound = saved

    def drop_steps(self, units: list[_Unit]) -> list[_Unit]:
        """"Grab the yogurt and bring it to table 3": holding the yogurt is a step, undone by
        the delivery (an action adding the later literal deletes the earlier one over the same
        object), so only the delivery is the goal."""
        consumed = _consumed_pairs(self.domain)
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

    def drop_contradicted(self, units: list[_Unit]) -> list[_Unit]:
        """A request undone by a later one over the same literal ("hold the mug ... put the
        mug down") is dropped: the later words win, and the goal stays satisfiable."""
        def signed(unit: _Unit) -> set[tuple[tuple, bool]]:
            domains = len(self.param_domains[unit.predicate])
            if any(i not in unit.values for i in range(domains)):
                return set()
            args = itertools.product(*(unit.values[i].objects for i in range(domains)))
            return {((unit.predicate, a), not unit.negative) for a in args}

        kept = []
        for index, unit in enumerate(units):
            mine = signed(unit)
            later = set().union(*(signed(u) for u in units[index + 1 :] if u.join != OR)) if index + 1 < len(units) else set()
            if any((atom, not sign) in later for atom, sign in mine):
                self.reading.warnings.append(
                    f"'{span_text(self.text, self.tokens, unit.first, unit.last)}' is undone by a later request; "
                    "the later one is kept")
            else:
                kept.append(unit)
        return kept

    def report_unused(self, units: list[_Unit]) -> None:
        """Objects the instruction names that no literal uses."""
        used = {v.mention for u in units for v in u.values.values() if v.mention is not None}
        used_objects = {o for u in units for v in u.values.values() for o in v.objects}
        for mention in self.mentions:
            if mention in used or not mention.exact or self.tokens[mention.first].text in _PRONOUNS:
                continue
            if set(mention.objects) & used_objects:
                continue
            self.reading.warnings.append(
                f"'{span_text(self.text, self.tokens, mention.first, mention.last)}' "
                f"({', '.join(mention.objects)}) is mentioned but not part of the goal")

    def report_ungrounded(self, units: list[_Unit]) -> None:
        """Requests with an open parameter: name the unknown noun and the closest objects."""
        reported: set[str] = set()
        for unknown in self.unknowns:
            self._ungrounded(unknown.phrase, unknown.closest, reported)
        self.report_unknown_places(reported)
        for unit in units:
            open_params = [p for p in range(len(self.param_domains[unit.predicate])) if p not in unit.values]
            if not open_params:
                continue
            word = self._unknown_noun(unit)
            kinds = goal_parameter_types(self.domain, unit.predicate)
            if word is not None and not any(u.first <= word <= u.last for u in self.unknowns):
                noun = self.tokens[word].text
                pool = [*self.domain.objects, *self.domain.synonyms]
                closest = tuple(dict.fromkeys(self.domain.synonyms.get(n, n) for n in closest_names(noun, pool)))
                self._ungrounded(noun, closest, reported)
            missing = ", ".join(kinds[p] for p in open_params)
            self.reading.warnings.append(
                f"'{span_text(self.text, self.tokens, unit.first, unit.last)}' asks for {unit.predicate} "
                f"but names no {missing}")
            self.reading.complete = False

    def report_unknown_places(self, reported: set) -> None:
        """"bring the mug to the patio": a noun after a place preposition that names nothing."""
        vocabulary = {w for p in self.phrases for e in p.elements if isinstance(e, Word) for w in e.stems}
        for i, token in enumerate(self.tokens):
            if token.text not in _PLACE_PREPOSITIONS:
                continue
            j = i + 1
            while j < len(self.tokens) and self.tokens[j].text in _DETERMINERS:
                j += 1
            if j >= len(self.tokens) or j in self.in_mention:
                continue
            noun = self.tokens[j]
            if (noun.text.isalpha() and len(noun.text) >= 3 and noun.text not in _COMMON
                    and noun.text not in _FUNCTION_WORDS
                    and noun.text not in _PRONOUNS and noun.form not in vocabulary
                    and noun.text not in _NEGATORS and not any(u.first <= j <= u.last for u in self.unknowns)):
                pool = [*self.domain.objects, *self.domain.synonyms]
                closest = tuple(dict.fromkeys(self.domain.synonyms.get(n, n) for n in closest_names(noun.text, pool)))
                self._ungrounded(noun.text, closest, reported)

    def _ungrounded(self, word: str, closest: tuple[str, ...], reported: set) -> None:
        if word in reported:
            return
        reported.add(word)
        self.reading.ungrounded.append({"word": word, "closest": list(closest)})
        hint = f"; closest: {', '.join(closest)}" if closest else ""
        self.reading.warnings.append(f"no object '{word}' in the domain{hint}")

    def _unknown_noun(self, unit: _Unit) -> int | None:
        for i in range(unit.first + 1, unit.last + 1):
            token = self.tokens[i]
            if (self.tokens[i - 1].text in _DETERMINERS and token.text.isalpha() and len(token.text) >= 3
                    and i not in self.in_mention and i not in unit.cue and token.text not in _COMMON
                    and token.text not in _PRONOUNS):
                return i
        return None

    # -- formulas ------------------------------------------------------------------------------
    def unit_formulas(self, unit: _Unit) -> list[Formula]:
        """The readings of one unit (several when a mention is ambiguous); records anchors."""
        domains = self.param_domains[unit.predicate]
        if any(i not in unit.values for i in range(len(domains))):
            return []
        anchor = self.anchor(unit.first, unit.last)
        options: list[list[tuple[tuple[str, ...], str]]] = []
        for index in range(len(domains)):
            value = unit.values[index]
            if value.mode == "ambiguous":
                options.append([((o,), "one") for o in value.objects])
            else:
                options.append([(value.objects, value.mode)])
        return [self.literals(unit, choice, anchor) for choice in itertools.product(*options)]

    def literals(self, unit: _Unit, choice, anchor: Anchor) -> Formula:
        """The literals of one reading: several objects joined as their mention joins them; a
        negating word over several objects asks for none of them."""
        combos = list(itertools.product(*(objects for objects, _ in choice)))
        modes = {mode for objects, mode in choice if len(objects) > 1}
        parts: list[Formula] = []
        for args in combos:
            atom = Atom(unit.predicate, tuple(args))
            literal: Formula = Not(atom) if unit.negative else atom
            parts.append(literal)
            self.reading.anchors.setdefault(to_text(literal), anchor)
            self.reading.asked.setdefault((atom, not unit.negative), anchor)
        if len(parts) == 1:
            return parts[0]
        joiner = "or" if modes == {"or"} else "and"
        if unit.negated and joiner == "or":
            joiner = "and"  # "do not bring chips to tables 1 or 2": to neither
        return Or(tuple(parts)) if joiner == "or" else And(tuple(parts))


    def combine(self, units: list[_Unit], formulas: list[Formula]) -> Formula | None:
        """Join the unit formulas, sentence by sentence (:func:`obtea.intent.clauses.join_sentence`)."""
        sentences: dict[int, list[Part]] = {}
        for unit, formula in zip(units, formulas):
            join = unit.join
            if unit.inherited and unit.negated and join == OR:
                join = AND  # "not on the bar or bar 2": on neither
            whole = unit.strong and unit.phrase is not None and not unit.inherited and not unit.phrase.bare
            sentences.setdefault(unit.sentence, []).append(Part(formula, join, unit.marker, unit.strong, whole))
        return join_all(And, [join_sentence(parts) for parts in sentences.values()])


def _resolve_heads(mentions: list[Mention]) -> list[Mention]:
    """A bare head noun means the object of its kind the instruction names exactly: "my
    table at table 3", "bring it to table 2 ... the table"."""
    resolved = []
    for mention in mentions:
        if not mention.exact and not mention.weak and not mention.plural:  # "the lights" stay all
            named = [o for m in mentions if m.exact for o in m.objects if o in mention.objects]
            if named:
                mention = replace(mention, objects=tuple(dict.fromkeys(named)))
        resolved.append(mention)
    return resolved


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


def _same(a: Formula, b: Formula) -> bool:
    return to_text(a) == to_text(b)
