"""The steps of a described procedure: each verb that names an action of the domain, with the
objects its words name.

"I go over to the desk, pick up the lamp and switch it on" is three steps: ``walk_*`` to the
desk, ``grab`` the lamp, ``switch_on`` it. A step starts at a verb that is the first word of an action's
name (``switch_on`` → "switch") or an everyday synonym of it (:data:`VERB_SYNONYMS`: "take"
for "grab"/"grasp", "turn" for "switch"/"toggle"), and runs to the next such verb or the end
of the sentence. Among the actions a verb may name, the one whose other name words appear in
the step ("switch *on*", "put ... *inside*" for "in"), whose parameters the step's objects
fill, and whose role parameters (``?room``) the objects can play wins. A parameter whose type
has a single object (the agent) takes it; a parameter no object of the step fills takes the
object of a pronoun ("it", "them") or of the step before ("walk to the sofa and sit").

Which objects can play a role is read from the problem: the objects that stand at a predicate
position whose parameter bears the role's name (``inside_room ?obj ?room`` makes every room of
the initial state a ``room``).
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import lru_cache

from ..domain.model import Domain
from .induction import split_name
from .mentions import Mention, find_mentions
from .text import SENTENCE_END, Token, singular, tokenize
from .wordnet import wordnet

#: Everyday verbs and the first words of action names they may stand for (general English,
#: for domains whose action names use other verbs); an action's own first word always counts.
VERB_SYNONYMS: dict[str, tuple[str, ...]] = {
    "go": ("walk", "navigate"), "walk": ("navigate",), "head": ("walk", "navigate"),
    "come": ("walk", "navigate"), "run": ("walk", "navigate"), "move": ("walk", "navigate"),
    "enter": ("walk", "navigate"), "approach": ("walk", "navigate"), "navigate": ("walk",),
    "take": ("grab", "grasp"), "pick": ("grab", "grasp"), "get": ("grab", "grasp"),
    "fetch": ("grab", "grasp"), "hold": ("grab", "grasp"), "lift": ("grab", "grasp"),
    "carry": ("grab", "grasp"), "collect": ("grab", "grasp"), "grab": ("grasp",), "grasp": ("grab",),
    "turn": ("switch", "toggle"), "switch": ("toggle",), "toggle": ("switch",), "power": ("switch", "toggle"),
    "shut": ("close",), "place": ("put",), "put": ("place",), "set": ("put", "place"),
    "leave": ("put", "place", "drop"), "lay": ("put", "place", "lie"), "store": ("put", "place"),
    "load": ("put", "place"), "stack": ("put", "place"), "hang": ("put", "place"),
    "seat": ("sit",), "rest": ("sit", "lie"), "look": ("watch",), "view": ("watch", "look"),
    "see": ("watch", "look"), "watch": ("look",), "face": ("turn",), "scrub": ("wash", "wipe", "clean"),
    "rinse": ("wash", "clean"), "clean": ("wash", "wipe"), "wash": ("clean",), "wipe": ("clean",),
    "unplug": ("plug",), "chop": ("cut", "slice"), "dice": ("cut", "slice"), "cut": ("slice",),
    "slice": ("cut",), "sip": ("drink",), "release": ("drop",), "drop": ("release",),
    "stand": ("standup",), "fill": ("pour",), "dry": ("wipe",),
    "start": ("switch", "toggle", "turn"), "stop": ("switch", "toggle", "turn"),
    "activate": ("switch", "toggle", "turn"), "deactivate": ("switch", "toggle", "turn"),
}
#: The particle a verb says by itself ("start the dishwasher" is switching it *on*).
VERB_PARTICLES: dict[str, str] = {"start": "on", "activate": "on", "stop": "off", "deactivate": "off"}
#: Words people use for the other words of an action's name ("in" for ``put_inside``).
PARTICLES: dict[str, frozenset[str]] = {
    "towards": frozenset({"to", "toward", "towards", "over"}),
    "to": frozenset({"to", "toward", "towards"}),
    "into": frozenset({"into", "in", "inside", "enter"}),
    "inside": frozenset({"in", "into", "inside"}),
    "in": frozenset({"in", "into", "inside"}),
    "on": frozenset({"on", "onto"}),
    "ontop": frozenset({"on", "onto", "top"}),
    "off": frozenset({"off", "unplug"}),
    "out": frozenset({"out", "unplug"}),
    "up": frozenset({"up"}),
    "at": frozenset({"at"}),
    "nextto": frozenset({"next", "beside", "near", "by"}),
    "under": frozenset({"under", "below", "beneath", "underneath"}),
    "onfloor": frozenset({"floor", "ground"}),
}
#: Readings kept per step (action and arguments).
MAX_OPTIONS = 8
#: Readings that fit the words this much worse than the best are not kept: "turn on the tap"
#: is switching it on (or, where it has no switch, nothing), not turning towards it.
MAX_FIT_GAP = 2.5
#: Words by which a person names themselves as the object of an action (``put_on_character``).
REFLEXIVES = frozenset({"me", "myself", "yourself", "himself", "herself", "themselves", "ourselves"})
PRONOUNS = frozenset({"it", "them", "this", "that", "these", "those", "one"})
#: Pronouns that can only stand for a thing named before them.
_OBJECT_PRONOUNS = frozenset({"it", "them"})
#: Words that name nothing: a step of only these (and particles) names no object of its own.
FUNCTION_WORDS = frozenset({"the", "a", "an", "my", "your", "his", "her", "our", "their", "some", "down",
                            "there", "here", "again", "back", "now", "then", "for", "while", "with",
                            "and", "of", "from", "so", "just", "all", "around", "away", "too"})
_ALL_PARTICLES = frozenset().union(*PARTICLES.values())
#: Where a stretch of words without an action ends.
_SEGMENT_ENDS = SENTENCE_END | {",", "and", "then"}


@dataclass(frozen=True)
class Step:
    """One step: the actions it may mean with their arguments, best reading first (the
    simulation takes the first that can apply), and the characters ``start``..``end`` of the
    instruction that describe it (``text``)."""

    options: tuple[tuple[str, tuple[str | None, ...]], ...]
    start: int
    end: int
    text: str
    approach: bool = False  # words naming an object but no action: the agent goes to it
    placing: bool = False  # a preposition puts the agent in a relation to the object ("relax on the sofa")
    # readings the words fit far worse, taken only where the others would change nothing
    fallbacks: tuple[tuple[str, tuple[str | None, ...]], ...] = ()

    @property
    def action(self) -> str:
        return self.options[0][0]

    @property
    def args(self) -> tuple[str | None, ...]:
        return self.options[0][1]


@dataclass
class StepReading:
    """The steps of an instruction, and the parts that name no action of the domain."""

    steps: list[Step] = field(default_factory=list)
    unread: list[str] = field(default_factory=list)
    moves: bool = False  # a verb names a movement ("walk to the office"), read or not


def action_words(name: str) -> list[str]:
    """The words of an action's name: ``put_on_character`` → ``["put", "on", "character"]``."""
    return [w for w in name.lower().replace("-", "_").split("_") if w]


def _verb_index(domain: Domain) -> dict[str, list[str]]:
    """Each verb (a first name word or a synonym of one) → the actions it may name."""
    by_first: dict[str, list[str]] = {}
    for schema in domain.actions:
        words = action_words(schema.name)
        if words:
            by_first.setdefault(words[0], []).append(schema.name)
    index: dict[str, list[str]] = {verb: list(names) for verb, names in by_first.items()}
    for verb, meanings in VERB_SYNONYMS.items():
        for meaning in meanings:
            for name in by_first.get(meaning, ()):
                if name not in index.setdefault(verb, []):
                    index[verb].append(name)
    return index


def role_objects(domain: Domain) -> dict[str, set[str]]:
    """Parameter name → the objects the initial state puts at a position of that name."""
    roles: dict[str, set[str]] = {}
    for text in domain.init:
        predicate, _, rest = text.partition("(")
        entry = domain.predicates.get(predicate)
        if entry is None:
            continue
        args = [a.strip() for a in rest.rstrip(")").split(",") if a.strip()]
        for parameter, arg in zip(entry.parameters, args):
            roles.setdefault(parameter.name.lstrip("?").lower(), set()).add(arg)
    return roles


def agents_by_type(domain: Domain) -> dict[str, str]:
    """Action parameter types (other than the root type) that only one object has: the agent
    (``?char - character``), which every step binds without naming it."""
    kinds = sorted({p.type for schema in domain.actions for p in schema.parameters} - {"object"})
    return {kind: objects[0] for kind in kinds if len(objects := domain.objects_of_type(kind)) == 1}


#: Senses of a plain object name whose words name it ("television": the set, not the broadcast).
NAME_SENSES = 2


def plain_name_synonyms(domain: Domain) -> dict[str, str]:
    """Phrases for objects whose names carry no WordNet sense (``television``, ``couch``): the
    words of the name's first :data:`NAME_SENSES` noun senses whose own first sense that is,
    and of their direct hypernyms whose first or second sense it is ("tv", "sofa", "book" for
    ``novel``; not "place" for ``chair``), each kept only where it names one object of the problem, not the agent, and
    is not some object's own name. Names with a sense suffix are the lexicon
    induction's (:func:`obtea.intent.induction.kind_phrases`)."""
    candidates: dict[str, set[str]] = {}
    own = {" ".join(w for w in name.lower().replace("-", "_").split("_") if w) for name in domain.objects}
    agents = set(agents_by_type(domain).values())
    for name in domain.objects:
        if split_name(name).sense is None and name not in agents:
            for phrase in _name_phrases(name.lower()):
                candidates.setdefault(phrase, set()).add(name)
    return {phrase: next(iter(names)) for phrase, names in sorted(candidates.items())
            if len(names) == 1 and phrase not in own and phrase not in domain.synonyms}


@lru_cache(maxsize=4096)
def _name_phrases(name: str) -> tuple[str, ...]:
    net = wordnet()
    if net is None:
        return ()
    lemma = "_".join(w for w in name.replace("-", "_").split("_") if w)
    phrases: list[str] = []
    for synset in net.synsets(lemma, "n")[:NAME_SENSES]:
        for level, entry in [(0, synset), *((1, above) for above, _ in net.hypernyms(synset, 1))]:
            for word in entry.lemmas:  # what the word means first (a kind: first or second)
                senses = [sense.offset for sense in net.synsets(word, "n")[: 1 + level]]
                if entry.offset in senses:
                    phrases.append(word.replace("_", " ").lower())
    return tuple(dict.fromkeys(phrases))


class StepReader:
    """Reads the steps of instructions over one domain (its verb index, roles and agent)."""

    def __init__(self, domain: Domain, movements: Iterable[str] = ()):
        self.domain = domain
        self.movements = [schema.name for schema in domain.actions if schema.name.lower() in set(movements)]
        self.verbs = _verb_index(domain)
        self.schemas = {schema.name: schema for schema in domain.actions}
        self.roles = role_objects(domain)
        self.singletons = agents_by_type(domain)
        self.agent_types = {word for kind in self.singletons for word in action_words(kind)}
        first_words: dict[str, list[str]] = {}
        for name in domain.objects:
            words = split_name(name).words
            if len(words) > 1:
                first_words.setdefault(words[0].lower(), []).append(name)
        self.first_words = {word: tuple(names) for word, names in first_words.items()}
        self._kinds: list[Mention] = []
        # the domain as the steps' nouns are matched against it: with WordNet's words for plain names
        self.named = dataclasses.replace(domain, synonyms={**plain_name_synonyms(domain), **domain.synonyms})

    def read(self, instruction: str) -> StepReading:
        tokens = tokenize(instruction)
        mentions = find_mentions(tokens, self.named)
        mentions = [m for m in mentions if not (m.weak and m.plural and m.first == m.last)]  # kinds, below
        self._kinds = self._plural_kinds(tokens, mentions)
        mentions = sorted([*mentions, *self._kinds], key=lambda m: m.first)
        inside = {k for m in mentions for k in range(m.first, m.last + 1)}  # "washing machine" names a thing
        starts = [i for i in range(len(tokens)) if i not in inside and self._verb(tokens, i)]
        result = StepReading()
        movements = set(self.movements)
        result.moves = any(movements & set(self.verbs.get(tokens[i].text) or self.verbs.get(tokens[i].form) or ())
                           for i in starts)
        previous: list[str] = []
        orphans: set[int] = set()  # the words of steps whose pronoun stands for nothing
        for number, first in enumerate(starts):
            last = (starts[number + 1] - 1) if number + 1 < len(starts) else len(tokens) - 1
            stop = next((k for k in range(first + 1, last + 1) if tokens[k].text in SENTENCE_END), None)
            last = stop - 1 if stop is not None else last
            while last > first and tokens[last].text in _SEGMENT_ENDS:  # "..., then" joins, says nothing
                last -= 1
            words = [t.text for t in tokens[first : last + 1]]
            inside_step = [m for m in mentions if first <= m.first and m.last <= last]
            named = [(m.first, obj) for m in inside_step for obj in _objects(m)]
            group = next((m.objects for m in inside_step if m.plural and m.exact and len(m.objects) > 1
                          and m in self._kinds), ())
            orphan = False  # "gather the tins and put them in the bin", no tin named: "them" is nothing
            for k in range(first + 1, last + 1):  # a pronoun stands for the last thing named before it
                if tokens[k].text in PRONOUNS and (antecedent := self._antecedent(mentions, first)):
                    named.append((k, antecedent))
                elif tokens[k].text in _OBJECT_PRONOUNS:
                    orphan = True
            if orphan:
                result.unread.append(instruction[tokens[first].start : tokens[last].end])
                orphans.update(range(first, last + 1))
                continue
            objects = [obj for _, obj in sorted(named, key=lambda item: item[0])]
            # a step that names nothing ("and sit down") acts on what the step before named
            bare = all(w in PRONOUNS or w in FUNCTION_WORDS or w in _ALL_PARTICLES for w in words[1:])
            start, end = tokens[first].start, tokens[last].end
            # "put all the clothes in the machine": the step once for each of them
            variants = [[o for o in objects if o not in group or o == one] for one in group] or [objects]
            readings = [self._step(tokens, first, words, variant, previous if bare else []) for variant in variants]
            options, fallbacks = readings[0]
            if not options:
                result.unread.append(instruction[start:end])
                continue
            for options, fallbacks in readings:
                if options:
                    result.steps.append(Step(tuple(options), start, end, instruction[start:end],
                                             fallbacks=tuple(fallbacks)))
            previous = [o for o in objects if o not in self.singletons.values()] or [
                a for a in options[0][1] if a is not None and a not in self.singletons.values()] or previous
        result.steps += self._approaches(instruction, tokens, mentions, result.steps, orphans)
        result.steps.sort(key=lambda step: step.start)
        return result

    def _plural_kinds(self, tokens: list[Token], mentions: list[Mention]) -> list[Mention]:
        """Plural words no mention covers that are the first name word of several objects
        ("the clothes": ``clothes_shirt``, ``clothes_pants``, ...): a mention of all of them."""
        covered = {k for m in mentions for k in range(m.first, m.last + 1)}
        found = []
        for k, token in enumerate(tokens):
            if k in covered or token.is_punct or singular(token.text) == token.text:
                continue
            members = self.first_words.get(token.text) or self.first_words.get(singular(token.text))
            after = tokens[k + 1] if k + 1 < len(tokens) else None
            heads = after is None or after.is_punct or after.text in FUNCTION_WORDS or after.text in _ALL_PARTICLES \
                or self._verb(tokens, k + 1)  # the noun's head ("the clothes in"), not a modifier ("clothes basket")
            if members and len(members) > 1 and heads:
                found.append(Mention(k, k, members, plural=True))
        return found

    def _approaches(self, instruction: str, tokens: list[Token], mentions: list[Mention],
                    steps: list[Step], skipped: set[int]) -> list[Step]:
        """A stretch of words that names an object but no action of the domain ("pet the cat")
        is something done at the object: the agent goes to it (a movement action). Words of
        ``skipped`` steps are no such stretch."""
        covered = {k for k, token in enumerate(tokens) for step in steps if step.start <= token.start < step.end}
        covered |= skipped
        found: list[Step] = []
        for mention in mentions:
            if mention.first in covered or not self.movements:
                continue
            first, last = mention.first, mention.last
            while first > 0 and first - 1 not in covered and tokens[first - 1].text not in _SEGMENT_ENDS:
                first -= 1
            while last + 1 < len(tokens) and last + 1 not in covered and tokens[last + 1].text not in _SEGMENT_ENDS:
                last += 1
            if first == mention.first:  # a bare noun phrase ("Dinner table."), not something done
                continue
            covered.update(range(first, last + 1))
            options = [(name, args) for name in self.movements
                       for args in self._bindings(name, list(_objects(mention)), []) if None not in args]
            options.sort(key=lambda option: -self._fit(option[0], option[1], set()))
            placing = self._placing(tokens, first, mention)
            if options or placing:
                start, end = tokens[first].start, tokens[last].end
                found.append(Step(tuple((placing + options)[:MAX_OPTIONS]), start, end, instruction[start:end],
                                  approach=not placing, placing=bool(placing)))
        return found

    def _placing(self, tokens: list[Token], first: int, mention: Mention) -> list[tuple[str, tuple[str | None, ...]]]:
        """For words that name no action but put the agent in a relation to an object by a
        preposition ("relax *on* the sofa", "wait *in* the hall"), the actions that make
        that relation (a fact over the agent and the object whose predicate the preposition
        names: "on" for ``ontop``), bound to the agent and the object."""
        k = mention.first - 1
        while k >= first and tokens[k].text in FUNCTION_WORDS:
            k -= 1
        if k < first or tokens[k].text not in _ALL_PARTICLES or tokens[k].text in PARTICLES["to"]:
            return []
        particle = tokens[k].text
        objects = list(_objects(mention))[:1]
        found: list[tuple[str, tuple[str | None, ...]]] = []
        for name, schema in self.schemas.items():
            kinds = {p.name: p.type for p in schema.parameters}
            for atom in schema.add:
                if (len(atom.args) == 2 and kinds.get(atom.args[0]) in self.singletons
                        and _names_relation(particle, atom.predicate)):
                    found += [(name, args) for args in self._bindings(name, objects, []) if None not in args]
                    break
        return found

    def _antecedent(self, mentions: list[Mention], first: int) -> str | None:
        """The object of the last mention before the step (``first``) that is not the agent
        ("put the can on it": the shelf of the step before, not the can)."""
        agents = set(self.singletons.values())
        before = [m for m in mentions if m.last < first and not set(_objects(m)) <= agents]
        return _objects(before[-1])[0] if before else None

    def _verb(self, tokens: list[Token], i: int) -> bool:
        token = tokens[i]
        return token.text in self.verbs or token.form in self.verbs

    def _step(self, tokens: list[Token], first: int, words: list[str], objects: list[str],
              previous: list[str]) -> tuple[list[tuple[str, tuple[str | None, ...]]],
                                            list[tuple[str, tuple[str | None, ...]]]]:
        """The actions the step's verb may name with arguments from its objects, best first:
        the name's other words said, roles filled, objects in the order of mention; and the
        readings that fit the words far worse (:data:`MAX_FIT_GAP`), kept apart."""
        verb = tokens[first]
        names = self.verbs.get(verb.text) or self.verbs.get(verb.form) or []
        rest = set(words[1:])
        if verb.text in VERB_PARTICLES:
            rest.add(VERB_PARTICLES[verb.text])
        if not rest & REFLEXIVES:  # "put it on" the agent ("put_on_character") needs "me", "yourself"
            names = [name for name in names if not set(action_words(name)[1:]) & self.agent_types]
        scored: list[tuple[float, int, str, tuple[str, ...]]] = []
        for rank, name in enumerate(names):
            for order, args in enumerate(dict.fromkeys(self._bindings(name, objects, previous))):
                score = self._fit(name, args, rest) - 0.25 * rank - 0.5 * order - 1.5 * args.count(None)
                scored.append((score, len(scored), name, args))
        scored.sort(key=lambda item: (-item[0], item[1]))
        kept = [(name, args) for _, _, name, args in scored[:MAX_OPTIONS]]
        if scored:  # "turn on the tap": switching it, or nothing; not turning towards it
            best = scored[0][0]
            kept = [(name, args) for score, _, name, args in scored if score > best - MAX_FIT_GAP][:MAX_OPTIONS]
        return kept, [(name, args) for _, _, name, args in scored if (name, args) not in kept][:MAX_OPTIONS]

    def _bindings(self, name: str, objects: list[str], previous: list[str]) -> list[tuple[str | None, ...]]:
        """Arguments for ``name``'s parameters: the agent, then the step's objects (in order of
        mention first, then other orders), then the earlier step's; a parameter none of them
        fills is left open (``None``), for the simulation to fill with the one object that fits."""
        pool = list(dict.fromkeys(objects)) + [o for o in previous if o not in objects]
        parameters = self.schemas[name].parameters
        fixed = {}
        open_params = []
        for index, parameter in enumerate(parameters):
            single = self.singletons.get(parameter.type)
            if single is not None and parameter.type != "object":
                fixed[index] = single
            else:
                open_params.append((index, parameter.type))
        found: list[tuple[str | None, ...]] = []
        if len(pool) < len(open_params):  # the rest is left open: the one object that fits, if any
            pool = pool + [None] * (len(open_params) - len(pool))  # type: ignore[list-item]
        for chosen in itertools.permutations(pool, len(open_params)):
            if not all(o is None or self.domain.is_subtype(self.domain.objects.get(o, ""), kind)
                       for o, (_, kind) in zip(chosen, open_params)):
                continue
            args = dict(fixed)
            args.update({index: o for o, (index, _) in zip(chosen, open_params)})
            found.append(tuple(args[i] for i in range(len(parameters))))
            if len(found) >= MAX_OPTIONS:
                break
        return found

    def _fit(self, name: str, args: tuple[str | None, ...], rest: set[str]) -> float:
        """How well ``name`` reads the step: its name's other words said, its roles filled."""
        score = 0.0
        for word in action_words(name)[1:]:
            said = PARTICLES.get(word, frozenset({word}))
            score += 2.0 if said & rest or word in rest else -1.0
        for parameter, arg in zip(self.schemas[name].parameters, args):
            role = parameter.name.lstrip("?").lower()
            if role in self.roles and arg is not None:
                score += 2.0 if arg in self.roles[role] else -3.0
        return score


def _names_relation(particle: str, predicate: str) -> bool:
    """Does the preposition name the predicate ("on" names ``ontop``, "in" ``inside``)?"""
    return any(particle == part or particle in PARTICLES.get(part, frozenset()) for part in action_words(predicate))


def _objects(mention: Mention) -> tuple[str, ...]:
    """The objects a mention stands for in a step: all of a list, the first of an ambiguous one."""
    if mention.exact or len(mention.objects) == 1:
        return mention.objects
    return mention.objects[:1]
