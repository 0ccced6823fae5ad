"""Reading one clause of an instruction as one request.

:class:`ClauseReader` holds what every part of the reading shares (the instruction's tokens,
its object mentions, the domain's phrases and parameter domains, the :class:`Reading` being
built) and reads each clause (a :class:`~obtea.intent.reading.Unit`): the lexicon phrase that
reads it best (:mod:`obtea.intent.lexicon`) gives its predicate and polarity, the object
mentions (:mod:`obtea.intent.mentions`) fill the predicate's parameters by type. A negating
word of the unit flips the polarity, except in "don't forget" and "no matter", and in
complaints ("not too cold" = "too cold"); conditions ("if ...") and reports ("I dropped my
cup") ask for nothing; "I am at table 3" sets the place of requests that name none; pronouns
stand for earlier mentions.

The passes across clauses (:mod:`obtea.intent.passes`) use its helpers (``adopt``, ``fits``,
``complete``, ``match``) to move phrases and arguments between units.
"""

from __future__ import annotations

import itertools
from collections import Counter
from dataclasses import replace

from ..domain.model import Domain
from ..logic import Atom
from .anaphora import SLOT_PRONOUNS, antecedent_objects, oblique
from .clauses import AND
from .contents import Pair, content_mentions
from .cues import (
    ANAPHORS,
    CANCEL_NEGATION,
    CONDITIONS,
    DETERMINERS,
    EVERY,
    NEGATORS,
    NOT_NEGATING_AFTER_NO,
    OPENERS,
    PAST,
    PLACE_OPENERS,
    PLURAL_ANAPHORS,
    PRONOUNS,
    QUANTIFIER_GAP,
    SPEAKER,
    SUBJECTS,
    WEAK_WORDS,
    WRAPPERS,
)
from .distribution import counted_positions, quantifier
from .grammar import goal_parameter_types, goal_predicates
from .imperatives import LIGHT_VERBS, drop_opening_verbs, known_verbs
from .induction import split_name
from .lexicon import Phrase, Slot, Word, domain_phrases
from .locators import located_mentions
from .mentions import Mention, Unknown, find_absent_kinds, find_mentions, find_missing_instances, find_unknowns
from .reading import Anchor, Reading, Unit, Value
from .text import SENTENCE_END, span_text, tokenize

MAX_GAP = 3  # tokens a phrase may skip between two of its elements

#: Words after which a noun phrase has ended.
_PHRASE_ENDS = SENTENCE_END | {",", ":", "and", "or", "but", "then", "please"}
#: Words that join the nouns of one list, over which a leading "all" carries.
_LIST_JOINERS = {",", "and"}


class ClauseReader:
    """The shared state of one instruction's reading, and the reader of its single clauses."""

    def __init__(self, instruction: str, domain: Domain):
        self.text = instruction
        self.domain = domain
        self.tokens = tokenize(instruction)
        self.counts = counted_positions(instruction, self.tokens)  # "two bulbs": a count, not bulb 2
        self.mentions = [replace(m, weak=False) if self._names_by_itself(m) else m
                         for m in find_mentions(self.tokens, domain, self.counts)]
        # "the vegetables" are no vegetable oil: a plural word that only modifies a name names nothing;
        # "I can't see": a word right after a subject is a verb ("can" names no watering can)
        self.mentions = [m for m in self.mentions if not (m.weak and m.plural and m.first == m.last)
                         and not (m.first == m.last and not m.exact and m.first > 0
                                  and self.tokens[m.first - 1].text in SUBJECTS)]
        self.unknowns = [u for u in find_unknowns(self.tokens, domain)
                         if not any(m.first <= u.last and u.first <= m.last for m in self.mentions if m.exact)]
        missing = find_missing_instances(self.tokens, self.mentions, self.counts)  # "seat 1", only seat 2 here
        self.unknowns += missing
        self.mentions = [m for m in self.mentions if not any(u.first == m.first for u in missing)]
        self.mentions = _resolve_heads(drop_opening_verbs(self.tokens, self.mentions))  # "Vacuum the rugs"
        atoms = [Atom.from_text(fact) for fact in domain.init]
        #: The initial state's two-argument facts (predicate, thing, place): where things are.
        self.pairs: list[Pair] = [(atom.predicate, *atom.args) for atom in atoms if len(atom.args) == 2]
        #: How many of each relation's initial facts have each object as their last argument (the place).
        self.held = Counter((atom.predicate, atom.args[-1]) for atom in atoms if len(atom.args) >= 2)
        self.mentions = content_mentions(self.tokens, self.mentions, self.pairs, domain.objects)  # "everything in the box"
        self.mentions, described = located_mentions(self.tokens, self.mentions, self.pairs)  # "the tub located on the floor"
        self.in_mention = {i for m in [*self.mentions, *described] for i in range(m.first, m.last + 1)}
        self.unknowns += find_absent_kinds(self.tokens, domain, [*self.mentions, *described])  # "the bathtub", none here
        #: The words of the domain's one-argument predicates ("sliced", "stained"): adjectives.
        self.state_words = {word for p in domain.predicates.values() if len(p.parameters) == 1
                            for word in split_name(p.name).words}
        self.wrapped = self._wrapped()
        self.phrases = [p for p in domain_phrases(domain) if p.words]
        self.reading = Reading(instruction)
        self.typed_domains = {
            name: [set(domain.objects_of_type(t)) for t in goal_parameter_types(domain, name)]
            for name in goal_predicates(domain)
        }
        self.param_domains = {name: _named_kinds(domain, name, typed) for name, typed in self.typed_domains.items()}
        self.tokens = known_verbs(self.tokens, self.in_mention, self._state_verbs())  # "scrub the pans": clean them
        # where things can be: the last parameter of a relation ("On(item, place)")
        relations = [d for d in self.param_domains.values() if len(d) >= 2]
        self.places = set().union(*(d[-1] - d[0] for d in relations)) if relations else set()
        self.context: str | None = None  # where the speaker is ("I'm at table 3")
        self.init = set(domain.init)
        static = set(domain.static_predicates())
        #: Things the initial state places somewhere by a relation some action changes: they can move.
        self.movable = {thing for name, thing, place in self.pairs if name not in static and thing != place}
        self.instruments = self._instruments()
        self.describing: set[Mention] = set()  # mentions that say where a place is (no request of their own)

    def _names_by_itself(self, mention: Mention) -> bool:
        """Does a word of an object's name that only modifies it there name the object by
        itself: a singular word that ends its noun phrase, governed by no preposition ("water
        the basil and the cactus" for cactus-pot)? Before another noun it only qualifies it
        ("the lunch rush"), after a preposition it is a place ("the light in the hall"), and a
        plural one is a kind ("the oils")."""
        after = mention.last + 1
        return (mention.weak and not mention.plural and mention.first == mention.last
                and (after >= len(self.tokens) or self.tokens[after].text in _PHRASE_ENDS)
                and not oblique(self.tokens, mention))

    def _state_verbs(self) -> set[str]:
        """Stems of the verbs that open a request for the state of one of several things
        ("clean {x}", "close {x}"), light verbs ("get", "make") aside."""
        verbs: set[str] = set()
        for phrase in self.phrases:
            domains = self.param_domains.get(phrase.predicate)
            if domains and len(domains) == 1 and len(domains[0]) > 1 and isinstance(phrase.elements[0], Word):
                verbs |= phrase.elements[0].stems
        return verbs - LIGHT_VERBS

    def anchor(self, first: int, last: int) -> Anchor:
        return Anchor(self.tokens[first].start, self.tokens[last].end, span_text(self.text, self.tokens, first, last))

    def raw(self, index: int) -> str:
        token = self.tokens[index]
        return self.text[token.start : token.end].lower()

    def _instruments(self) -> set[int]:
        """Positions of the words naming what a request is done *with*: between "use" and its
        "to" ("use the rag and the brush to scrub ..."), and after "using" to the next
        connective or sentence end ("... using a wet cloth")."""
        positions: set[int] = set()
        words = [t.text for t in self.tokens]
        for i, word in enumerate(words):
            if word == "use":
                end = next((j for j in range(i + 1, len(words)) if words[j] == "to" or words[j] in SENTENCE_END), None)
                if end is not None and words[end] == "to":
                    positions.update(range(i + 1, end))
            elif word == "using":
                end = next((j for j in range(i + 1, len(words)) if words[j] in SENTENCE_END or words[j] == "then"),
                           len(words))
                positions.update(range(i + 1, end))
        return positions

    def _wrapped(self) -> set[int]:
        """Positions of words that only wrap a request ("make" of "make sure")."""
        words = [t.text for t in self.tokens]
        wrapped = set()
        for i in range(len(words)):
            for pair in WRAPPERS:
                if tuple(words[i : i + len(pair)]) == pair:
                    wrapped.update(range(i, i + len(pair)))
        return wrapped

    def read_unit(self, unit: Unit) -> list[Unit]:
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
        self.adopt(unit, unit.phrase, unit.negated)
        if unit.phrase.negative:
            self.reading.negations.append(self.anchor(min(unit.cue), max(unit.cue)))
        readings = self.same_words(unit)
        extra = self.second_request(unit) or self.located_place(unit)
        return readings if extra is None else [*readings, extra]

    def adopt(self, unit: Unit, phrase: Phrase, negated: bool) -> None:
        unit.phrase, unit.predicate, unit.negated = phrase, phrase.predicate, negated
        unit.negative = phrase.negative ^ negated
        self.reading.cued.add(phrase.predicate)
        unit.values = {}
        self.fill(unit)

    def best_phrase(self, unit: Unit, used: set, cue_taken: set) -> tuple[Phrase, dict, set] | None:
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
                or all(self.default(phrase, i) is not None for i in range(len(domains)))  # "turn the AC down"
            narrowest = -sum(len(domains[i]) for i in bound)  # "on the floor": onfloor before ontop
            score = (fits, complete, len(bound), -self._skipped(real, bound, cue), len(cue), not phrase.derived,
                     narrowest, self._holds(phrase.predicate, bound))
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

    @staticmethod
    def _skipped(real: list[Mention], bound: dict[int, Mention], cue: set[int]) -> int:
        """How many mentions a reading passes over between its words and arguments: "the cups in
        the bucket next to the sink" puts them in the bucket, the place named first."""
        taken = set(bound.values())
        positions = [*cue, *(m.first for m in taken)]
        if not positions:
            return 0
        first, last = min(positions), max(positions)
        return sum(1 for m in real if m not in taken and first < m.first < last)

    def _holds(self, predicate: str, bound: dict[int, Mention]) -> int:
        """How many initial facts of the relation ``predicate`` have a bound place as their
        place: "move the cup to the counter" means on it when things lie on it already."""
        last = len(self.param_domains[predicate]) - 1
        if last < 1 or last not in bound:
            return 0
        return sum(self.held[predicate, place] for place in set(bound[last].objects))

    def same_words(self, unit: Unit) -> list[Unit]:
        """Every state the unit's very words ask for, where the domain has several actions of
        one name ("clean" removes both stains and dust): the unit, and a copy of it for each
        further predicate. Of these, the ones that change the initial state of the named objects
        are kept ("clean the stained tub" is about the stains); all of them when none does."""
        group = [unit]
        if len(self.param_domains[unit.predicate]) != 1:
            return group
        for phrase, bound, cue in unit.options:
            if (phrase.predicate in {u.predicate for u in group} or phrase.negative != unit.phrase.negative
                    or cue != unit.cue or set(bound.values()) != set(unit.bound.values()) or not phrase.derived):
                continue
            copy = Unit(unit.first, unit.last, AND, sentence=unit.sentence)
            copy.mentions, copy.bound, copy.cue = unit.mentions, dict(bound), set(cue)
            self.adopt(copy, phrase, unit.negated)
            if self.complete(copy):
                group.append(copy)
        if len(group) == 1:
            return group
        return [u for u in group if self.changes_init(u)] or group

    def changes_init(self, unit: Unit) -> bool:
        """Does the unit's literal differ from the initial state for some of its objects?"""
        arity = len(self.param_domains[unit.predicate])
        for args in itertools.product(*(unit.values[i].objects for i in range(arity))):
            holds = f"{unit.predicate}({','.join(args)})" in self.init
            if holds == unit.negative:
                return True
        return False

    def second_request(self, unit: Unit) -> Unit | None:
        """A further phrase in the unit over mentions the first left unused."""
        used = {v.mention for v in unit.values.values() if v.mention is not None}
        spare = [m for m in self.real_mentions(unit) if m not in used]
        found = self.best_phrase(unit, used, unit.cue)
        if found is None:
            return None
        phrase, bound, cue = found
        if not (set(bound.values()) & set(spare)) and len(cue) < 2:
            return None
        extra = Unit(unit.first, unit.last, AND, None, False, unit.sentence)
        extra.mentions = [m for m in unit.mentions if m not in used]
        extra.bound, extra.cue = bound, cue
        self.adopt(extra, phrase, unit.negated)
        if not self.complete(extra):
            return None
        if phrase.negative:
            self.reading.negations.append(self.anchor(min(cue), max(cue)))
        return extra

    def located_place(self, unit: Unit) -> Unit | None:
        """"Put the toys in the box by the door": a place named right after the request's
        place says where that place is. Of several boxes it picks the one the initial state has
        there; a single box that things can move (one the initial state places somewhere) is
        asked to be there too, as a request of its own. A fixed place ("the floor by the
        stove") only says where on it."""
        last = len(self.param_domains[unit.predicate]) - 1
        place = unit.values.get(last)
        if last < 1 or place is None or place.mention is None or unit.negative:
            return None
        used = {v.mention for v in unit.values.values()}
        after = place.mention.last + 1
        while after <= unit.last and self.tokens[after].text in PLACE_OPENERS | DETERMINERS | {"to", "of", "top"}:
            after += 1
        located = next((m for m in unit.mentions if m.first == after and m not in used), None)
        if located is None or after == place.mention.last + 1:
            return None
        related = {thing for _, thing, there in self.pairs if thing in place.objects and there in located.objects}
        self.describing.add(located)
        if len(place.objects) > 1:
            if related:
                unit.values[last] = Value(tuple(o for o in place.objects if o in related), place.mode, place.mention)
            return None
        if related or place.objects[0] not in self.movable:
            return None
        extra = Unit(place.mention.first, located.last, AND, None, False, unit.sentence)
        extra.mentions = [place.mention, located]
        found = self.best_phrase(extra, set(), set())
        if found is None:
            return None
        extra.phrase, extra.bound, extra.cue = found
        self.adopt(extra, extra.phrase, False)
        return extra if self.complete(extra) and not extra.negative else None

    def not_a_request(self, unit: Unit) -> bool:
        """A condition ("if you are holding chips") or a report of the past ("I dropped my
        cup") asks for nothing; its objects stay for the pronouns after it."""
        words = [t.text for t in self.tokens[unit.first : unit.last + 1]]
        while words and words[0] in OPENERS:
            words = words[1:]
        if not words:
            return False
        if words[0] in CONDITIONS:
            return True
        if words[0] in SUBJECTS and len(words) > 1:
            verb = words[1]
            return verb in PAST or verb.endswith("ed") and verb not in ("need", "feed", "seed")
        return False

    def _negators(self, unit: Unit) -> list[int]:
        """Positions of the unit's negating words, unless they cancel ("don't forget")."""
        found = []
        for i in range(unit.first, unit.last + 1):
            word = self.tokens[i].text
            if word not in NEGATORS or i in self.in_mention:
                continue
            following = self.tokens[i + 1].text if i + 1 < len(self.tokens) else ""
            if word == "no" and following in NOT_NEGATING_AFTER_NO:
                continue
            found.append(i)
        if any(t.text in CANCEL_NEGATION for t in self.tokens[unit.first : unit.last + 1]):
            return []
        return found

    def speaker_place(self, unit: Unit, words: list[str]) -> bool:
        """"I am at table 3", "we're by the window table 6": remember the place."""
        for start in range(min(len(words), 3)):
            for pattern in SPEAKER:
                if tuple(words[start : start + len(pattern)]) == pattern:
                    places = [m for m in unit.mentions if m.exact and len(m.objects) == 1]
                    if places and all(m.objects[0] in self.places for m in places):
                        unit.context = places[-1].objects[0]
                        return True
        return False

    def match(self, phrase: Phrase, unit: Unit, used: set = frozenset(), cue_taken: set = frozenset(),
              supplied: int = 0) -> tuple[dict[int, Mention], set[int]] | None:
        """Match ``phrase`` inside ``unit``: its words in order (gaps of at most
        :data:`MAX_GAP` tokens), slots bound to well-typed mentions where there are some. A
        word before a later slot may be missing with its slot ("bring {item} to {place}"
        matches "bring a coffee"), to be filled from the unit's neighbours."""
        starts = {m.first: m for m in unit.mentions if m not in used and not m.weak}
        pronoun = self.pronoun(unit)
        domains = self.param_domains[phrase.predicate]
        elements = phrase.elements
        best: tuple | None = None

        def step(index: int, pos: int, first: bool, bound: dict, cue: set) -> None:
            nonlocal best
            if index == len(elements):
                key = (len(bound), len(cue), -max(cue, default=0))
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
                if mention is None and j == pronoun:  # "put them on the bed": them fills a slot
                    taken = {o for m in bound.values() for o in m.objects}  # "put crate 1 on it": not on itself
                    mention = self.pronoun_mention(j, domains[element.parameter] - taken)
                    if mention is None:
                        break  # "them" stands for nothing named: the slot is its, and stays open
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
        if all(self.tokens[j].text in WEAK_WORDS for j in cue) and len(bound) + supplied < slots:
            return None  # "the chips are tasty" is no "{item} are on {place}"
        if phrase.derived and phrase.bare and elements[0].parameter not in bound and not supplied:
            return None  # "stains off the floor": a state word with nothing before it is a noun
        return bound, cue

    def fillable(self, phrase: Phrase, unit: Unit, bound: dict[int, Mention], used: set = frozenset()) -> bool:
        """Can every parameter of the phrase's predicate be filled within the unit?"""
        domains = self.param_domains[phrase.predicate]
        taken = set(bound.values()) | set(used)
        for index, allowed in enumerate(domains):
            if index in bound:
                continue
            mention = next((m for m in sorted(unit.mentions, key=lambda m: m.weak)
                            if m not in taken and any(o in allowed for o in m.objects)
                            and not self._behind_orphan(unit, index, m)), None)
            if mention is not None:
                taken.add(mention)
            elif self.default(phrase, index) is None and not self.antecedents(unit, allowed) \
                    and self.context not in allowed:
                return False
        return True

    def default(self, phrase: Phrase | None, index: int) -> Value | None:
        if phrase is not None:
            for element in phrase.elements:
                if isinstance(element, Slot) and element.parameter == index and element.defaults:
                    return Value(element.defaults, "or" if len(element.defaults) > 1 else "one")
        if phrase is not None:
            allowed = self.param_domains[phrase.predicate][index]
            if len(allowed) == 1 and len(self.typed_domains[phrase.predicate][index]) == 1:
                return Value(tuple(allowed))  # the only object of its type (not just of its name)
        return None

    def antecedent(self, unit: Unit, allowed: set[str]) -> Mention | None:
        """What "one" or "there" of the unit stands for: the last earlier mention that fits
        (the pronouns of :data:`~obtea.intent.anaphora.SLOT_PRONOUNS`: :meth:`antecedents`)."""
        said = {self.raw(i) for i in range(unit.first, unit.last + 1) if i not in self.in_mention}
        if not said & ANAPHORS - SLOT_PRONOUNS:
            return None
        if said & ANAPHORS == {"there"}:  # "bring a yogurt there": a place named before
            allowed = allowed & self.places
        earlier = [m for m in self.mentions if m.last < unit.first and m.exact
                   and self.tokens[m.first].text not in PRONOUNS and any(o in allowed for o in m.objects)]
        return earlier[-1] if earlier else None

    def pronoun(self, unit: Unit) -> int | None:
        """The position of the unit's first "it", "them", "they", ... (none inside a mention)."""
        return next((i for i in range(unit.first, unit.last + 1)
                     if i not in self.in_mention and self.raw(i) in SLOT_PRONOUNS), None)

    def _after_place_word(self, mention: Mention | Unknown) -> bool:
        """Does a preposition of place come right before ``mention`` (its determiners aside)?"""
        before = mention.first - 1
        while before >= 0 and self.tokens[before].text in DETERMINERS | EVERY:
            before -= 1
        return before >= 0 and self.tokens[before].text in PLACE_OPENERS

    def names_missing_thing(self, unit: Unit) -> bool:
        """Does the unit name, before all its objects, a thing the problem lacks ("put the
        ladder in the shed" without a ladder, "seat 1" with only seat 2)? That thing is what
        the request is about: no other thing fills its place."""
        first = min((m.first for m in self.real_mentions(unit)), default=unit.last + 1)
        return any(unit.first <= u.first and u.last < first for u in self.unknowns)

    def names_missing_place(self, unit: Unit) -> bool:
        """Does the unit name, after a preposition of place, a place the problem lacks ("put the
        screwdriver in the toolbox" without a toolbox)? No other place stands in for it."""
        return any(unit.first <= u.first <= unit.last and self._after_place_word(u) for u in self.unknowns)

    def _behind_orphan(self, unit: Unit, index: int, mention: Mention) -> bool:
        """Is ``mention`` after words of the unit that name nothing the problem has (a pronoun
        that stands for nothing named, a thing the domain lacks), offered for the first
        parameter? "Put them into the bin" with nothing before, "put the ladder in the shed"
        without a ladder: the bin and the shed are places, never the thing put."""
        if index != 0:
            return False
        if any(unit.first <= u.first and u.last < mention.first for u in self.unknowns):
            return True
        position = self.pronoun(unit)
        return (position is not None and mention.first > position
                and self.pronoun_mention(position, set(self.domain.objects)) is None)

    def pronoun_mention(self, position: int, allowed: set[str]) -> Mention | None:
        """The pronoun at ``position`` as a mention of what it stands for among ``allowed``."""
        objects = antecedent_objects(self.tokens, self.mentions, position, allowed, self.quantified)
        if not objects:
            return None
        return Mention(position, position, objects, plural=self.raw(position) in PLURAL_ANAPHORS)

    def antecedents(self, unit: Unit, allowed: set[str]) -> tuple[str, ...]:
        """The objects a pronoun of the unit stands for: "them" after "the coffee nor the
        dessert" is both, "it" the last one (:mod:`obtea.intent.anaphora`)."""
        position = self.pronoun(unit)
        if position is not None:
            return antecedent_objects(self.tokens, self.mentions, position, allowed, self.quantified)
        last = self.antecedent(unit, allowed)
        return () if last is None else tuple(o for o in last.objects if o in allowed)

    def fill(self, unit: Unit) -> None:
        """Parameters from the bound slots, then from the unit's other mentions by type, then
        from the phrase's defaults or what a pronoun stands for."""
        domains = self.param_domains[unit.predicate]
        for index, mention in list(unit.bound.items()):
            if self.tokens[mention.first].text in PRONOUNS - SLOT_PRONOUNS:  # "join me at the bar": the bar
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
            # the thing of a relation is no place named after a preposition ("... in the fridge")
            candidates = [m for m in unit.mentions if m not in used and any(o in allowed for o in m.objects)
                          and not self._behind_orphan(unit, index, m)
                          and not (index == 0 and len(domains) > 1 and self._after_place_word(m))]
            candidates.sort(key=lambda m: (m.weak, self.tokens[m.first].text in PRONOUNS))
            if candidates:
                used.add(candidates[0])
                unit.values[index] = self.value(candidates[0], allowed, unit)
                continue
            default = self.default(unit.phrase, index)
            earlier = self.antecedents(unit, allowed)
            if earlier and (default is None or len(allowed) > 1):
                unit.values[index] = Value(earlier, "and", None)
            elif default is not None:
                unit.values[index] = default

    def value(self, mention: Mention, allowed: set[str], unit: Unit | None = None) -> Value:
        """The objects of ``mention`` that fit a parameter, how they combine, and how the
        words around it spread them (a count, "each", "separate", "a")."""
        value = self._combined(mention, allowed, unit)
        value.count = self.counts.get(mention.first - 1)
        value.quantifier = quantifier(self.text, self.tokens, mention.first - (value.count is not None))
        if value.count == 1 and value.mode == "and" and not mention.exact:  # "one seedling": any one
            value.mode = "ambiguous"
        return value

    def _combined(self, mention: Mention, allowed: set[str], unit: Unit | None = None) -> Value:
        objects = tuple(o for o in mention.objects if o in allowed)
        if not mention.exact and unit is not None:  # "the light in the hall": the hall light
            for other in unit.mentions:
                narrowed = tuple(o for o in objects if o in other.objects)
                if other.weak and other is not mention and narrowed:
                    objects = narrowed
                    break
        if len(objects) == 1:
            return Value(objects, "one", mention)
        if mention.exact:
            return Value(objects, mention.joiner, mention)
        every = self.quantified(mention.first)  # "every light", "all the lights", "each of the jars"
        return Value(objects, "and" if mention.plural or every else "ambiguous", mention)

    def quantified(self, position: int) -> bool:
        """Does a word meaning "all of them" come before the noun at ``position``, over
        determiners, "of" and the domain's state words ("all the fruit", "each of my jars",
        "all sliced tomato"), or before the first noun
        of the list it ends ("all pasta and sauce", "all the cups, bowls and plates")?"""
        before = position - 1
        while before >= 0 and (self.tokens[before].text in QUANTIFIER_GAP or self.tokens[before].text in self.state_words):
            before -= 1  # "all the sliced tomatoes"
        if before >= 0 and self.tokens[before].text in EVERY:
            return True
        if before < 0 or self.tokens[before].text not in _LIST_JOINERS:
            return False
        while before >= 0 and self.tokens[before].text in _LIST_JOINERS:
            before -= 1
        previous = next((m for m in self.mentions if m.last == before and not m.weak), None)
        return previous is not None and self.quantified(previous.first)

    def settle(self, unit: Unit) -> None:
        """Under a negating word "the light" means any light: "without turning on the light"."""
        if unit.negated:
            for value in unit.values.values():
                if value.mode == "ambiguous":
                    value.mode = "and"

    def is_hint(self, unit: Unit) -> bool:
        """A complaint that names nothing ("it is too dark"): a request only when nothing
        else in the instruction is one."""
        return (unit.phrase is not None and unit.phrase.complaint and not unit.negated
                and not self.real_mentions(unit) and all(v.mention is None for v in unit.values.values()))

    def real_mentions(self, unit: Unit) -> list[Mention]:
        """The unit's mentions other than pronouns ("me" names the customer)."""
        return [m for m in unit.mentions if self.tokens[m.first].text not in PRONOUNS and not m.weak]

    def complete(self, unit: Unit) -> bool:
        if unit.predicate is None:
            return False
        return all(i in unit.values for i in range(len(self.param_domains[unit.predicate])))

    def fits(self, unit: Unit, predicate: str | None) -> bool:
        """Does some mention of the unit fit a parameter of ``predicate``?"""
        if predicate is None:
            return False
        domains = self.param_domains[predicate]
        return any(o in allowed for m in self.real_mentions(unit) for allowed in domains for o in m.objects)


def _named_kinds(domain: Domain, predicate: str, domains: list[set[str]]) -> list[set[str]]:
    """Parameters whose names name a kind of the problem's objects take only those objects:
    ``onfloor(?obj1, ?floor1)`` over the floors, even when both are typed ``object``."""
    kinds: dict[str, set[str]] = {}
    for name in domain.objects:
        for word in split_name(name).words:
            kinds.setdefault(word, set()).add(name)
    narrowed = []
    for parameter, allowed in zip(domain.predicates[predicate].parameters, domains):
        words = split_name(parameter.name.lstrip("?")).words
        named = kinds.get(words[-1], set()) & allowed if len(words) == 1 and len(words[-1]) >= 3 else set()
        narrowed.append(named or allowed)
    return narrowed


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
