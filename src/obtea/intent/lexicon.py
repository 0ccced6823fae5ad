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
from .text import normal_word, stem

_SLOT = re.compile(r"^\{([^}=]*)(?:=([^}]*))?\}$")
_NAME_WORDS = re.compile(r"[A-Z]+(?=[A-Z][a-z])|[A-Z]?[a-z]+|[A-Z]+|\d+")
#: Words of a complaint ("it is too dark", "so hot in here"): a reason for a request, and a
#: request only when the instruction makes no other.
_COMPLAINT_WORDS = {stem(w) for w in (
    "too", "so", "really", "very", "bit", "quite", "rather", "pitch", "hot", "warm", "cold", "chilly",
    "dark", "bright", "stuffy", "muggy", "humid", "freezing", "boiling", "roasting", "sunny",
    "gloomy", "dim", "black", "sweating", "shivering", "glaring", "blinding")}
#: Everyday alternatives of words in derived phrases ("close" is also said "shut").
_ALTERNATIVES = {
    "close": "close|shut", "shut": "shut|close", "switch": "switch|turn", "turn": "turn|switch",
    "go": "go|move|walk|head|drive", "move": "move|go|walk", "pick": "pick|grab|take", "put": "put|place|set",
    "open": "open", "start": "start|activate", "stop": "stop|deactivate", "clean": "clean|wipe|tidy|wash",
    "fill": "fill|refill", "lock": "lock", "unlock": "unlock", "bring": "bring|take|carry|deliver",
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


def name_words(name: str) -> list[str]:
    """``switch-on`` -> ["switch", "on"]; ``RobotNear`` -> ["robot", "near"]; ``is_open`` ->
    ["is", "open"]."""
    words: list[str] = []
    for part in re.split(r"[-_\s]+", name):
        words += [w.lower() for w in _NAME_WORDS.findall(part)]
    return words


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


def _derived(domain: Domain, predicate: str) -> PredicatePhrases:
    """Phrases from the predicate's name and from the names of actions that change it."""
    pred = domain.predicates[predicate]
    words = [w for w in name_words(predicate) if w not in _NAME_FILLERS] or name_words(predicate)
    slots = [f"{{{i}}}" for i in range(pred.arity)]
    said = " ".join(words)
    positive = []
    if pred.arity == 0:
        positive.append(said)
    elif pred.arity == 1:
        positive += [f"{slots[0]} {said}", f"{said} {slots[0]}", f"{slots[0]} is|are {said}"]
    else:
        positive.append(" ".join([slots[0], said, *slots[1:]]))
        positive.append(" ".join([said, *slots]))
    negative = []
    for schema in domain.actions:
        kinds = {t for p in schema.parameters for t in p.types}  # "close-door ?d - door": "close {d}"
        verb = " ".join(_ALTERNATIVES.get(w, w) for w in name_words(schema.name)
                        if w not in _NAME_FILLERS and w not in kinds)
        names = [p.name for p in schema.parameters]
        for effects, sign in ((schema.add, positive), (schema.delete, negative)):
            for atom in effects:
                if atom.predicate != predicate or not verb:
                    continue
                objects = [f"{{{atom.args.index(n)}}}" for n in names if n in atom.args]
                sign.append(" ".join([verb, *objects]))
    return PredicatePhrases(tuple(dict.fromkeys(positive)), tuple(dict.fromkeys(negative)))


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


def domain_phrases(domain: Domain) -> tuple[Phrase, ...]:
    """Every phrase of ``domain``'s goal predicates: its lexicon, else phrases derived from names."""
    key = (id(domain), tuple(sorted(domain.lexicon)), len(domain.objects))
    cached = _cache.get(key)
    if cached is not None and cached[0] is domain:
        return cached[1]
    phrases: list[Phrase] = []
    for predicate in goal_predicates(domain):
        entry = domain.lexicon.get(predicate)
        derived = entry is None
        if entry is None:
            entry = _derived(domain, predicate)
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
