"""Lexicon induction: the words a domain's own names give, widened by WordNet.

A domain without a hand-written lexicon still names its things: objects ``sweater_n_01_3``,
``WindowTable6``, ``pantry-door``; predicates ``toggled_on``, ``ontop``, ``nextto``; actions
``clean_dusty_rag``. This module turns those names into the words people say:

* :func:`split_name` cuts a name at underscores, hyphens, case changes and digits, and
  recognises a WordNet sense suffix (``_n_01``: the first noun sense) and an instance id
  (the final ``_3``): ``sweater_n_01_3`` is the third object of the kind "sweater" (sense
  ``sweater.n.01``);
* :func:`name_words` splits run-together words of predicate names ("ontop" -> "on top",
  "nextto" -> "next to") where both parts are words;
* :func:`kind_phrases` gives each kind of object the phrases that name all its objects: its
  own words, and from WordNet (:mod:`obtea.intent.wordnet`) the synonyms and the nearer
  hypernyms of its sense ("clothes" for ``apparel_n_01``, "vegetables" for ``tomato_n_01``);
* :func:`opposites` gives a state word's antonyms ("open" -> "closed", "shut"), and
  :func:`verb_alternatives` a verb's synonyms and the verbs for ways of doing it ("clean" ->
  "wash", "dust", "vacuum", "brush").

Hand-written words (the domain's ``[lexicon]``, ``[synonyms]``, ``--lexicon``) come first;
induction only adds.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from functools import lru_cache

from .text import singular
from .wordnet import wordnet

#: ``base_n_01`` or ``base_n_01_3``: a WordNet sense key, and an instance id.
_SENSE_KEY = re.compile(r"^(?P<base>.+?)[_.-](?P<pos>[nvars])[_.-](?P<number>\d{1,2})(?:[_.-](?P<instance>\d+))?$")
_WORDS = re.compile(r"[A-Z]+(?=[A-Z][a-z])|[A-Z]?[a-z]+|[A-Z]+|\d+")
#: Hypernyms this many levels above a kind still name it ("vegetable" two above "tomato").
HYPERNYM_LEVELS = 3
#: ... unless they are this close to the top of WordNet ("object", "whole", "matter"; "food" is deeper).
MIN_HYPERNYM_DEPTH = 4
#: Short words that may end or start a run-together predicate name ("ontop", "nextto").
_PARTICLES = ("on", "to", "in", "at", "by", "of", "off", "up", "out", "top", "next", "into", "onto")


@dataclass(frozen=True)
class NameParts:
    """A name's words (lower case, singular), its WordNet sense if it has one, its instance id."""

    words: tuple[str, ...]
    sense: tuple[str, str, int] | None = None  # (lemma, part of speech, sense number)
    instance: str | None = None

    @property
    def kind(self) -> tuple[str, ...]:
        """The words naming every object of this kind ("sweater" for all the sweaters)."""
        return self.words


def _split(text: str) -> list[str]:
    words: list[str] = []
    for part in re.split(r"[-_\s.]+", text):
        words += [w.lower() for w in _WORDS.findall(part)]
    return words


@lru_cache(maxsize=8192)
def split_name(name: str) -> NameParts:
    """``sweater_n_01_3`` -> words ("sweater",), sense ("sweater", "n", 1), instance "3";
    ``WindowTable6`` -> ("window", "table"), instance "6"; ``pantry-door`` -> ("pantry", "door")."""
    match = _SENSE_KEY.match(name)
    if match:
        base = match.group("base")
        words = tuple(singular(w) for w in _split(base))
        sense = (base.lower().replace("-", "_"), match.group("pos"), int(match.group("number")))
        return NameParts(words, sense, match.group("instance"))
    words = [singular(w) for w in _split(name)] or [name.lower()]
    if len(words) > 1 and words[-1].isdigit():
        return NameParts(tuple(words[:-1]), None, words[-1])
    return NameParts(tuple(words))


def name_words(name: str) -> list[str]:
    """A predicate's or action's name as words, run-together particles split off:
    ``toggled_on`` -> ["toggled", "on"], ``ontop`` -> ["on", "top"], ``nextto`` -> ["next", "to"]."""
    return list(_name_words(name))


@lru_cache(maxsize=8192)
def _name_words(name: str) -> tuple[str, ...]:
    words: list[str] = []
    for word in _split(name):
        words += _unglue(word)
    return tuple(words)


def _unglue(word: str) -> list[str]:
    """"ontop" -> ["on", "top"] when the parts are a particle and a word; else [word]."""
    if _is_word(word):
        return [word]
    for particle in _PARTICLES:
        rest = word[len(particle):]
        if word.startswith(particle) and rest and (rest in _PARTICLES or _is_word(rest)):
            return [particle, rest]
        rest = word[: -len(particle)]
        if word.endswith(particle) and rest and (rest in _PARTICLES or _is_word(rest)):
            return [rest, particle]
    return [word]


@lru_cache(maxsize=4096)
def _is_word(word: str) -> bool:
    net = wordnet()
    if net is None or len(word) < 3:
        return False
    return any(net.base_forms(word, pos) for pos in ("n", "v", "a", "r"))


def kind_phrases(names: tuple[str, ...]) -> dict[tuple[str, ...], frozenset[str]]:
    """Phrases (word tuples) that name every object of a kind, for objects whose names carry
    a WordNet sense: the kind's own words, the synonyms of its sense, and its hypernyms up to
    :data:`HYPERNYM_LEVELS` above (not the most general ones). Own words win: a hypernym that is
    some kind's own name ("dish") names only that kind."""
    kinds: dict[tuple[str, ...], set[str]] = {}
    senses: dict[tuple[str, str, int], set[str]] = {}
    for name in names:
        parts = split_name(name)
        if parts.sense is None:
            continue
        kinds.setdefault(parts.kind, set()).add(name)
        senses.setdefault(parts.sense, set()).add(name)
    widened: dict[tuple[str, ...], set[str]] = {}
    for sense, members in senses.items():
        for phrase in _sense_phrases(sense):
            if phrase not in kinds:
                widened.setdefault(phrase, set()).update(members)
    result = {phrase: frozenset(members) for phrase, members in kinds.items()}
    result.update({phrase: frozenset(members) for phrase, members in widened.items()})
    return result


@lru_cache(maxsize=4096)
def _sense_phrases(sense: tuple[str, str, int]) -> tuple[tuple[str, ...], ...]:
    net = wordnet()
    if net is None:
        return ()
    synset = net.sense(*sense)
    if synset is None:
        return ()
    lemmas = list(synset.lemmas)
    for above, _level in net.hypernyms(synset, HYPERNYM_LEVELS):
        if net.depth(above) >= MIN_HYPERNYM_DEPTH:
            lemmas += above.lemmas
    phrases = []
    for lemma in lemmas:
        words = tuple(singular(w) for w in _split(lemma))
        if words and words not in phrases:
            phrases.append(words)
    return tuple(phrases)


@lru_cache(maxsize=1024)
def opposites(word: str) -> tuple[str, ...]:
    """Antonyms of the state word ``word`` in its first adjective senses ("full" -> "empty")."""
    net = wordnet()
    if net is None:
        return ()
    found: list[str] = []
    for synset in net.synsets(word, "a")[:2]:
        heads = [synset] + [net.follow(p) for p in synset.related("&") if synset.pos == "s"]
        for head in heads:
            for pointer in head.related("!"):
                opposite = net.follow(pointer)
                index = pointer.target - 1 if pointer.target else 0
                lemma = opposite.lemmas[min(index, len(opposite.lemmas) - 1)]
                if "_" not in lemma and lemma not in found:
                    found.append(lemma)
    return tuple(found)


@lru_cache(maxsize=1024)
def verb_alternatives(verb: str) -> tuple[str, ...]:
    """One-word synonyms of the verb's first sense and the verbs one level below it (ways of
    doing it): "clean" -> "brush", "dust", "vacuum", "wash", ..."""
    net = wordnet()
    if net is None:
        return ()
    senses = net.synsets(verb, "v")
    if not senses:
        return ()
    first = senses[0]
    found = [lemma for lemma in first.lemmas if "_" not in lemma and "-" not in lemma and lemma != verb]
    for below in net.hyponyms(first, 1):
        found += [lemma for lemma in below.lemmas if "_" not in lemma and "-" not in lemma]
    return tuple(dict.fromkeys(found))


#: What people say for putting a thing somewhere, whatever the domain calls it.
PLACING_VERBS = ("put", "place", "set")
#: How many of a verb's senses (the most frequent first) it is read in, to reach a verb the domain has.
VERB_SENSES = 2


def places_things(verb: str) -> bool:
    """Is one of the verb's first two senses a way of putting a thing somewhere (its WordNet
    hypernym is "put, set, place": "shelve", "park", "plant")?"""
    net = wordnet()
    if net is None or verb in PLACING_VERBS:
        return False
    for sense in net.synsets(verb, "v")[:VERB_SENSES]:
        for above, _level in net.hypernyms(sense, 1):
            if set(PLACING_VERBS) <= set(above.lemmas):
                return True
    return False
