"""The intent lexicon: how people say each predicate, compiled into matchable phrases.

A domain's ``[lexicon.<Predicate>]`` tables (:class:`obtea.domain.model.PredicatePhrases`)
list phrases that ask for the predicate (``says``) and for its negation (``negated``). A
phrase is a sequence of

* words, compared by stem ("bring" matches "bringing", "brings"); ``a|b`` gives alternatives
  for one word;
* ``{slot}`` — an argument: a parameter of the predicate, by name (``{o}``) or type
  (``{item}``), optionally with default objects used when the instruction names none
  (``{a=TubeLight|HallLight}``: "it is too dark" asks for one of the lights).

A phrase of complaint words with default objects ("too dark {a=TubeLight|HallLight}") is a
*complaint*: the reason for a request, and a request only when the instruction makes no other.
One that starts with ``too`` keeps its polarity under a negator ("not too cold" asks for what
"too cold" asks).

Every phrase of verb words before one final slot is also read in the passive order ("turn off
{appliance}" matches "the lights turned off"). Predicates without lexicon entries get phrases derived from names (for PDDL domains): the
predicate's own words (``is-open`` -> "{0} is open", "open {0}"; ``at`` -> "{0} at {1}") and
the action schemas that change it (``switch-on`` adds ``lit(?l)`` -> "switch on {l}" asks for
``lit``; ``close-door ?d - door`` deletes ``open(?d)`` -> "close {d}" asks for its negation;
words naming a parameter's type are left out), split at hyphens, underscores and case changes.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from ..domain.model import Domain, PredicatePhrases
from .grammar import goal_predicates
from .induction import name_words, opposites, places_things, split_name, verb_alternatives
from .text import normal_word, stem

_SLOT = re.compile(r"^\{([^}=]*)(?:=([^}]*))?\}$")
#: Words of a complaint ("it is too dark", "so hot in here"): a reason for a request, and a
#: request only when the instruction makes no other.
_COMPLAINT_WORDS = {stem(w) for w in (
    "too", "so", "really", "very", "bit", "quite", "rather", "pitch", "hot", "warm", "cold", "chilly",
    "dark", "bright", "stuffy", "muggy", "humid", "freezing", "boiling", "roasting", "sunny",
    "gloomy", "dim", "black", "sweating", "shivering", "glaring", "blinding")}
#: Everyday alternatives of words in derived phrases ("close" is also said "shut").
_ALTERNATIVES = {
    "close": "close|shut", "shut": "shut|close", "switch": "switch|turn", "turn": "turn|switch", "toggle": "toggle|turn|switch",
    "go": "go|move|walk|head|drive", "move": "move|go|walk", "pick": "pick|grab|take", "put": "put|place|set",
    "open": "open", "start": "start|activate", "stop": "stop|deactivate", "clean": "clean|wipe|tidy|wash",
    "fill": "fill|refill", "lock": "lock", "unlock": "unlock", "bring": "bring|take|carry|deliver",
    "at": "at|in|on|inside|into", "in": "in|inside|into|at",
}
#: State words of predicate names and their opposites ("switched-on": "the light is off").
_STATES = {"on": "off", "off": "on", "open": "closed|shut", "closed": "open", "clean": "dirty",
           "dirty": "clean", "full": "empty", "empty": "full", "locked": "unlocked", "unlocked": "locked",
           "lit": "dark|off", "running": "off|stopped", "active": "inactive|off"}
#: Name words of a predicate saying where the agent is.
_AGENTS = {"robot", "robby", "agent", "rover", "me", "self"}
#: Name words of a relation of place.
_PLACE_WORDS = {"at", "in", "on", "inside", "into"}
#: Relations of place named by their words ("ontop" is "on top"): what people say for each.
_RELATIONS = {
    ("inside",): "in|into|inside", ("on", "top"): "on|onto|atop", ("next", "to"): "next to|beside|near|by",
    ("nextto",): "next to|beside|near|by", ("under",): "under|beneath|below|underneath",
    ("on", "floor"): "on|onto", ("near",): "near|beside|by|next to",
}
#: Name words that carry no meaning of their own in a derived phrase.
_NAME_FILLERS = {"is", "has", "robot", "the", "a"}


@dataclass(frozen=True)
class Word:
    """One word position of a phrase: the stems it accepts."""

    stems: frozenset[str]


@dataclass(frozen=True)
class Slot:
    """An argument position: the predicate's parameter index, and default objects."""

    parameter: int
    defaults: tuple[str, ...] = ()


@dataclass(frozen=True)
class Phrase:
    """A compiled lexicon phrase for ``predicate``; ``negative`` when it asks for the negation."""

    predicate: str
    negative: bool
    elements: tuple[Word | Slot, ...]
    text: str
    complaint: bool = False
    derived: bool = False

    @property
    def words(self) -> int:
        return sum(isinstance(e, Word) for e in self.elements)

    @property
    def bare(self) -> bool:
        """A phrase that starts with its argument ("{item} at {place}") describes a state
        rather than naming a request verb; it does not end a shared-argument list."""
        return bool(self.elements) and isinstance(self.elements[0], Slot)


def opposite_state_words(word: str) -> set[str]:
    """The words naming the opposite of the state word ``word`` ("clean" -> "dirty"), from the
    table of common states (empty when ``word`` is none of them)."""
    return {w for w in _STATES.get(word, "").split("|") if w}


def _slot_index(key: str, predicate: str, domain: Domain) -> int:
    params = domain.predicates[predicate].parameters
    for index, param in enumerate(params):
        if param.name.lstrip("?") == key:
            return index
    for index, param in enumerate(params):
        if key in domain.types and any(domain.is_subtype(key, t) or domain.is_subtype(t, key) for t in param.types):
            return index
    if key.isdigit() and int(key) < len(params):
        return int(key)
    raise ValueError(f"slot {{{key}}} is no parameter of {predicate}")


def compile_phrase(text: str, predicate: str, negative: bool, domain: Domain, derived: bool = False) -> Phrase:
    """One phrase of the lexicon as matchable elements."""
    elements: list[Word | Slot] = []
    for piece in text.split():
        slot = _SLOT.match(piece)
        if slot:
            defaults = tuple(d.strip() for d in (slot.group(2) or "").split("|") if d.strip())
            elements.append(Slot(_slot_index(slot.group(1).strip(), predicate, domain), defaults))
        else:
            elements.append(Word(frozenset(stem(normal_word(w)) for w in piece.lower().split("|") if w)))
    words = [w for e in elements if isinstance(e, Word) for w in e.stems]
    defaults = any(isinstance(e, Slot) and e.defaults for e in elements)
    complaint = defaults and bool(words) and all(w in _COMPLAINT_WORDS for w in words)
    return Phrase(predicate, negative, tuple(elements), text, complaint, derived)


def _derived(domain: Domain, predicate: str, verbs: dict[str, tuple[str, bool, bool]]) -> PredicatePhrases:
    """Phrases from the predicate's name and from the names of actions that change it, with
    the everyday English around such names: an agent's place ("robot-at": "go to", "wait
    in"), a state word ("switched-on": "{0} is on", "leave {0} on", negated "{0} is off"), a
    relation of place ("at ?o ?r": "put {0} in {1}", "{0} ends up in {1}")."""
    pred = domain.predicates[predicate]
    all_words = name_words(predicate)
    words = [w for w in all_words if w not in _NAME_FILLERS] or all_words
    slots = [f"{{{i}}}" for i in range(pred.arity)]
    said = " ".join(_ALTERNATIVES.get(w, w) for w in words)
    positive: list[str] = []
    negative: list[str] = []
    if pred.arity == 0:
        positive.append(said)
    elif pred.arity == 1:
        changed = any(a.predicate == predicate for schema in domain.actions for a in (*schema.add, *schema.delete))
        if not set(words) <= _PLACE_WORDS:  # a bare "in {0}" would read "a thing in the pantry"
            positive.append(f"{slots[0]} {said}")
            if not changed or not _is_state(words[-1]):  # "the stained tub" names the tub: no request
                positive.append(f"{said} {slots[0]}")
        positive.append(f"{slots[0]} is|are|be {said}")
        state = words[-1]
        opposite = _STATES.get(state) or "|".join(opposites(state))
        if opposite:
            positive += [f"{slots[0]} is|are|be|stay|stays {state}", f"leave|keep|make {slots[0]} {state}"]
            negative += [f"{slots[0]} is|are|be|stay|stays {opposite}", f"leave|keep {slots[0]} {opposite}",
                         f"{slots[0]} {opposite}"]
        if set(all_words) & _AGENTS:  # where the robot is
            positive += [f"go|move|walk|head|come|get to|into|over {slots[0]}",
                         f"wait|stay|stand|be|remain at|in|by|near {slots[0]}", f"go out into {slots[0]}"]
            negative += [f"leave {slots[0]}", f"stay|keep|get away from {slots[0]}", f"out of {slots[0]}"]
    elif pred.arity == 2 and tuple(words) in _RELATIONS:  # "put {0} on top of {1}"
        for preposition in _RELATIONS[tuple(words)].split("|"):
            positive += [f"{slots[0]} {preposition} {slots[1]}", f"{slots[0]} is|are|be {preposition} {slots[1]}",
                         f"bring|take|put|carry|move|place|leave|set|store|keep {slots[0]} {preposition} {slots[1]}",
                         f"{slots[0]} end|ends up {preposition} {slots[1]}", f"{slots[0]} belongs {preposition} {slots[1]}"]
            negative += [f"{slots[0]} not {preposition} {slots[1]}"]
        if words == ["on", "top"]:
            positive += [f"{slots[0]} on top of {slots[1]}", f"put|place|set|leave {slots[0]} on top of {slots[1]}"]
        # "move the box to the floor": every relation of place reads it; the reader takes the one
        # the place's type or its initial facts suggest (ClauseReader.best_phrase)
        positive.append(f"bring|take|carry|move|deliver {slots[0]} to {slots[1]}")
        negative += [f"remove {slots[0]} from {slots[1]}", f"take {slots[0]} out of|from|off {slots[1]}",
                     f"take {slots[0]} from|off {slots[1]}", f"keep {slots[0]} out of|off|away from {slots[1]}"]
    else:
        positive.append(" ".join([slots[0], said, *slots[1:]]))
        positive.append(" ".join([said, *slots]))
        if pred.arity == 2 and set(words) & _PLACE_WORDS:
            positive += [f"bring|take|put|carry|move|deliver|place|leave|set {slots[0]} to|in|into|on|at {slots[1]}",
                         f"{slots[0]} end|ends up in|at|on {slots[1]}", f"{slots[0]} belongs in|at|on {slots[1]}"]
            negative += [f"remove {slots[0]} from {slots[1]}", f"take {slots[0]} out of|from|off {slots[1]}",
                         f"take {slots[0]} from|off {slots[1]}", f"keep {slots[0]} out of|off {slots[1]}"]
    for schema in domain.actions:
        verb, whole, adds = verbs[schema.name]
        names = [p.name for p in schema.parameters]
        # what the action is for: its additions; a deletion only when it adds nothing to ask
        # for ("close" deletes open; "place" deletes holding, but is for where things go)
        for effects, sign in ((schema.add, positive), (() if adds else schema.delete, negative)):
            for atom in effects:
                if atom.predicate != predicate or not verb or (len(atom.args) > 1 and not whole):
                    continue  # "place_nextto" without its "next to" is no relation
                objects = [f"{{{atom.args.index(n)}}}" for n in names if n in atom.args]
                sign.append(" ".join([verb, *objects]))
                if len(objects) == 2 and sign is positive and places_things(verb.split("|")[0]):
                    # "shelve {0} {1}" is also "put {0} on {1}": the action is a way of putting
                    sign.append(f"put|place|set|leave {objects[0]} on|onto|in|into|at {objects[1]}")
                verb_words = verb.split()
                if len(verb_words) == 2 and len(objects) == 1:  # "switch on {0}": "switch {0} on"
                    sign.append(f"{verb_words[0]} {objects[0]} {verb_words[1]}")
    return PredicatePhrases(tuple(dict.fromkeys(positive)), tuple(dict.fromkeys(negative)))


def _is_state(word: str) -> bool:
    """A participle or adjective naming a state ("stained", "dusty", "open", "toggled")."""
    return word in _STATES or word.endswith(("ed", "en", "y")) or bool(opposites(word))


def _action_verbs(domain: Domain) -> dict[str, tuple[str, bool, bool]]:
    """Per action: what people say for it, whether that keeps its whole name, and whether it
    adds some goal predicate (:func:`_action_verb`)."""
    goals = set(goal_predicates(domain))
    states = {w for name in domain.predicates for w in name_words(name) if len(w) >= 4}
    return {schema.name: (*_action_verb(schema, states), any(a.predicate in goals for a in schema.add))
            for schema in domain.actions}


def _action_verb(schema, states: set[str]) -> tuple[str, bool]:
    """What people say for an action, from its name: its words up to the first that names a
    state or a kind of object (``clean_stained_rag`` -> "clean", ``close-door ?d - door`` ->
    "close"), each with its everyday and WordNet alternatives ("clean|wipe|wash|dust|..."),
    and whether that kept every word of the name but the kinds."""
    kinds = {w for p in schema.parameters for t in p.types for w in (t, *split_name(t).words)}
    words: list[str] = []
    whole = True
    for word in name_words(schema.name):
        if word in kinds:
            break
        if word in states and words:
            whole = False
            break
        if word not in _NAME_FILLERS:
            words.append(word)
    said = []
    for index, word in enumerate(words):
        alternatives = _ALTERNATIVES.get(word, word)
        if index == 0 and len(words) == 1:
            alternatives = "|".join(dict.fromkeys([*alternatives.split("|"), *verb_alternatives(word)]))
        said.append(alternatives)
    return " ".join(said), whole


_cache: dict[tuple, tuple[Domain, tuple[Phrase, ...]]] = {}


def _passive(phrase: Phrase) -> Phrase | None:
    """"turn off {appliance}" also as "{appliance} turned off", "draw back {furnishing}" as
    "{furnishing} drawn back": verb words before one final slot, said after it (stems match
    the participle). Counted as derived, so a written phrase wins a tie."""
    *words, last = phrase.elements
    if not isinstance(last, Slot) or not words or not all(isinstance(w, Word) for w in words):
        return None
    if phrase.complaint or any(isinstance(e, Slot) for e in words):
        return None
    return Phrase(phrase.predicate, phrase.negative, (last, *words), f"{phrase.text} (passive)",
                  phrase.complaint, derived=True)


def domain_lexicon(domain: Domain) -> dict[str, tuple[PredicatePhrases, bool]]:
    """The phrase texts of each goal predicate as the intent stage reads them: the domain's own
    lexicon entry, else the one induced from the domain's names (flagged True), which
    ``obtea domain show D --lexicon`` writes out for a user to read and correct."""
    verbs = _action_verbs(domain)
    lexicon: dict[str, tuple[PredicatePhrases, bool]] = {}
    for predicate in goal_predicates(domain):
        entry = domain.lexicon.get(predicate)
        lexicon[predicate] = (entry, False) if entry is not None else (_derived(domain, predicate, verbs), True)
    return lexicon


def domain_phrases(domain: Domain) -> tuple[Phrase, ...]:
    """Every phrase of ``domain``'s goal predicates: its lexicon, else phrases derived from names."""
    key = (id(domain), tuple(sorted(domain.lexicon)), len(domain.objects))
    cached = _cache.get(key)
    if cached is not None and cached[0] is domain:
        return cached[1]
    phrases: list[Phrase] = []
    for predicate, (entry, derived) in domain_lexicon(domain).items():
        for negative, texts in ((False, entry.positive), (True, entry.negative)):
            for text in texts:
                phrase = compile_phrase(text, predicate, negative, domain, derived)
                phrases.append(phrase)
                passive = _passive(phrase)
                if passive is not None:
                    phrases.append(passive)
    result = tuple(phrases)
    if len(_cache) > 16:
        _cache.clear()
    _cache[key] = (domain, result)
    return result
