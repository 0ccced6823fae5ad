"""Object resolution: which of a domain's objects does an instruction plausibly mention?

A small model cannot pick the right names among eighty objects, but it can among five. This
module narrows the object list by matching the instruction against phrases derived from each
object's name and from the domain's synonym table:

* the name itself, case-insensitively (``vacuumcup``), and split at case changes and digits
  (``VacuumCup`` -> "vacuum cup", ``WindowTable6`` -> "window table 6");
* numbers in digits, words or ordinals, before or after the noun ("table 2", "table two",
  "second table", "2nd table", "table number 2" all mean ``Table2``);
* simple plurals ("curtains", "coffees", "candies");
* near-misses of one long word ("yoghurt" -> ``Yogurt``);
* names with a WordNet sense suffix and an instance id (``sweater_n_01_3``) as "sweater 3",
  and every object of the kind as "the sweaters", as the kind's WordNet synonyms and as its
  nearer hypernyms ("clothes", "vegetables"; :func:`obtea.intent.induction.kind_phrases`);
* the domain's synonyms (``Domain.synonyms``: "air conditioner" -> ``AC``), also inside longer
  names (a synonym "larder" of ``pantry`` names ``pantry-door`` as "larder door");
* a bare head noun mentions every object named by it ("the lights" -> ``TubeLight``,
  ``HallLight``) unless a longer phrase covers that word ("the tube light");
* a predicate named in the instruction ("clean", "activate", "close") keeps every object of its
  small parameter types (three pieces of furniture, not eighty items).

The result is in domain order, ``[]`` when nothing matches (callers then offer all objects).
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from functools import lru_cache

from ..domain.model import Domain
from .grammar import goal_parameter_types, goal_predicates
from .induction import kind_phrases, split_name
from .text import NUMBER_WORDS, ORDINAL_WORDS, singular
from .wordnet import wordnet

#: Parameter types with at most this many objects are kept whole when their predicate is named.
SMALL_TYPE = 8
#: A bare head noun expands to at most this many objects (more is no narrowing at all).
MAX_HEAD_OBJECTS = 12
#: A modifier word ("hall", "bottled") names the objects it qualifies if there are this few.
MAX_MODIFIER_OBJECTS = 3
#: Similarity (difflib ratio) above which a long word counts as a misspelling of a name word.
FUZZY_RATIO = 0.84
FUZZY_MIN_LENGTH = 5

_FILLERS = {"number", "no", "nr", "num"}
_LIST_WORDS = {"and", "or"}
_PREDICATE_PREFIXES = {"is", "has", "can"}
_ORDINAL_DIGITS = re.compile(r"^(\d+)(st|nd|rd|th)$")


def _word_tokens(text: str) -> list[str]:
    """Lower-case words with digits split off letters ("bar2" -> "bar", "2")."""
    tokens: list[str] = []
    for raw in re.findall(r"[A-Za-z]+|\d+(?:st|nd|rd|th)?", text):
        tokens.append(raw.lower())
    return tokens


def normalize(text: str) -> list[str]:
    """Normalised words of free text: numbers as digits, fillers dropped, singular nouns."""
    words: list[str] = []
    for token in _word_tokens(text):
        ordinal = _ORDINAL_DIGITS.match(token)
        if ordinal:
            words.append(ordinal.group(1))
        elif token in NUMBER_WORDS:
            words.append(str(NUMBER_WORDS[token]))
        elif token in ORDINAL_WORDS:
            words.append(str(ORDINAL_WORDS[token]))
        elif token in _FILLERS:
            continue
        else:
            words.append(singular(token))
    return words


def name_words(name: str) -> list[str]:
    """``WindowTable6`` -> ["window", "table", "6"]; ``ADMilk`` -> ["ad", "milk"];
    ``sweater_n_01_3`` -> ["sweater", "3"] (the WordNet sense suffix is no word anyone says;
    :func:`obtea.intent.induction.split_name`)."""
    parts = split_name(name)
    return [*parts.words, parts.instance] if parts.instance is not None else list(parts.words)


def _object_phrases(name: str) -> set[tuple[str, ...]]:
    """The word sequences that mention object ``name`` by its own name."""
    words = name_words(name)
    phrases = {tuple(words), (compact(name),)}
    if len(words) > 1 and words[-1].isdigit():  # "table 2" also as "2 table", "window 6 table"
        number, rest = words[-1], words[:-1]
        phrases.add((number, *rest))
        phrases.add((*rest[:-1], number, rest[-1]))
    return phrases


def compact(name: str) -> str:
    """An object name as one lower-case singular word: ``Softdrink`` and "soft drinks" agree."""
    return singular(name.lower())


@dataclass(frozen=True)
class NameIndex:
    phrases: dict[tuple[str, ...], frozenset[str]]  # phrase -> objects it names
    kinds: frozenset[tuple[str, ...]]  # phrases that name every object of a kind, not one
    heads: dict[str, frozenset[str]]  # head noun -> objects whose name ends with it
    modifiers: dict[str, frozenset[str]]  # distinctive non-head name word -> its objects
    vocabulary: frozenset[str]  # every word of every phrase (for misspellings)
    keywords: dict[str, frozenset[str]]  # predicate keyword -> objects of its small types
    small_types: tuple[frozenset[str], ...]  # small parameter types, kept whole once touched
    longest: int  # words in the longest phrase


@lru_cache(maxsize=16)
def _name_index_cached(objects: tuple[str, ...], synonyms: tuple, predicates: tuple) -> NameIndex:
    phrases: dict[tuple[str, ...], set[str]] = {}
    heads: dict[str, set[str]] = {}
    modifiers: dict[str, set[str]] = {}
    for name in objects:
        for phrase in _object_phrases(name):
            phrases.setdefault(phrase, set()).add(name)
        words = [w for w in name_words(name) if not w.isdigit()]
        if words and len(name_words(name)) > 1:  # "TubeLight" and "Table2" have a head noun
            heads.setdefault(words[-1], set()).add(name)
            for word in words[:-1]:
                modifiers.setdefault(word, set()).add(name)
    named = {name: tuple(name_words(name)) for name in objects}
    for phrase, name in synonyms:
        words = tuple(normalize(phrase))
        if words:
            phrases.setdefault(words, set()).add(name)
            # "larder" = pantry also names pantry-door as "larder door"
            for other, other_words in named.items():
                prefix = named[name]
                if other != name and len(other_words) > len(prefix) and other_words[: len(prefix)] == prefix:
                    phrases.setdefault(words + other_words[len(prefix):], set()).add(other)
    # "the sweaters", "vegetables": phrases naming every object of a kind (induced)
    kinds = set()
    for phrase, members in kind_phrases(objects).items():
        if phrase not in phrases:
            phrases[phrase] = set(members)
            kinds.add(phrase)
    whole_names = {p[0] for p in phrases if len(p) == 1}
    keywords: dict[str, set[str]] = {}
    small_types = []
    for predicate_name, types in predicates:
        small_types += [frozenset(t) for t in types]
        for word in name_words(predicate_name):
            if len(word) >= 3 and word not in _PREDICATE_PREFIXES and types:
                keywords.setdefault(word, set()).update(*types)
    return NameIndex(
        phrases={p: frozenset(o) for p, o in phrases.items()},
        kinds=frozenset(p for p in kinds if len(phrases[p]) > 1),
        heads={h: frozenset(o) for h, o in heads.items() if len(o) <= MAX_HEAD_OBJECTS},
        modifiers={
            m: frozenset(o) for m, o in modifiers.items()
            if len(o) <= MAX_MODIFIER_OBJECTS and len(m) >= 3 and m not in whole_names
        },
        vocabulary=frozenset(w for phrase in phrases for w in phrase if not w.isdigit()),
        keywords={k: frozenset(o) for k, o in keywords.items()},
        small_types=tuple(sorted(set(small_types), key=sorted)),
        longest=max((len(p) for p in phrases), default=1),
    )


def name_index(domain: Domain) -> NameIndex:
    """The (cached) phrase index of ``domain``, rebuilt only when its names change."""
    predicates = []
    for name in goal_predicates(domain):
        types = []
        for kind in goal_parameter_types(domain, name):
            members = domain.objects_of_type(kind)
            if 0 < len(members) <= SMALL_TYPE:
                types.append(tuple(members))
        predicates.append((name, tuple(types)))
    synonyms = tuple(sorted((p, o) for p, o in domain.synonyms.items() if o in domain.objects))
    return _name_index_cached(tuple(domain.objects), synonyms, tuple(predicates))


def _swapped(word: str, vocabulary: frozenset[str]) -> str | None:
    """The vocabulary word ``word`` is with two neighbouring letters swapped, if any."""
    for i in range(len(word) - 1):
        candidate = word[:i] + word[i + 1] + word[i] + word[i + 2 :]
        if candidate != word and candidate in vocabulary:
            return candidate
    return None


def spell(words: list[str], vocabulary: frozenset[str]) -> list[str]:
    """Map words onto the vocabulary where they plainly mean one of its words:
    "flooring" -> "floor", "yoghurt" -> "yogurt", "tabel" -> "table" (long words only, or two
    swapped letters, to avoid false friends)."""
    fixed = []
    for word in words:
        if word in vocabulary or word.isdigit():
            fixed.append(word)
        elif word.endswith("ing") and word[:-3] in vocabulary:
            fixed.append(word[:-3])
        elif len(word) >= 4 and _swapped(word, vocabulary):  # "tabel" -> "table"
            fixed.append(_swapped(word, vocabulary))
        elif len(word) >= FUZZY_MIN_LENGTH:
            close = difflib.get_close_matches(word, vocabulary, n=1, cutoff=FUZZY_RATIO)
            fixed.append(close[0] if close and not _other_word(word, close[0]) else word)
        else:
            fixed.append(word)
    return fixed


def _other_word(word: str, close: str) -> bool:
    """Is ``word`` a word of its own (in WordNet) that does not mean ``close``? "stool" is no
    misspelt "tool"; "yoghurt" is a spelling of "yogurt" (a synonym) and "toothpaste" of
    ``tooth_paste``, so they may be corrected."""
    lexicon = wordnet()
    joined = close.replace("_", "").replace("-", "")
    if lexicon is None or joined == word:  # "toothpaste" for tooth_paste
        return False
    senses = [s for pos in ("n", "v", "a") for s in lexicon.synsets(word, pos)]
    return bool(senses) and not any(joined == lemma.lower().replace("_", "") for s in senses for lemma in s.lemmas)


def _stem_match(keyword: str, word: str) -> bool:
    """"activ(e)" ~ "activate", "clos(ed)" ~ "close", "clean" ~ "cleaning", "low" ~ "lower"."""
    stem = keyword[:-1] if len(keyword) > 4 and keyword.endswith(("e", "d")) else keyword
    stem = stem[:-1] if len(stem) > 4 and stem.endswith("e") else stem
    return word.startswith(stem)


def _mentions(words: list[str], index: NameIndex) -> tuple[set[str], list[bool]]:
    """Objects named by phrases (longest match first), and which words those phrases cover."""
    found: set[str] = set()
    covered = [False] * len(words)
    for start in range(len(words)):
        for length in range(min(max(index.longest, 3), len(words) - start), 0, -1):
            span = words[start : start + length]
            names = index.phrases.get(tuple(span))
            if names is None and length > 1:  # "soft drink" names Softdrink
                names = index.phrases.get(("".join(span),))
            if names is None:
                continue
            if not all(covered[start : start + length]):  # not inside a longer mention
                found.update(names)
            end = start + length
            covered[start:end] = [True] * length
            # "tables 1 and 3": the same phrase with each further number
            while span[-1].isdigit() and end + 1 < len(words) and words[end] in _LIST_WORDS \
                    and words[end + 1].isdigit():
                found.update(index.phrases.get((*span[:-1], words[end + 1]), ()))
                covered[end : end + 2] = [True, True]
                end += 2
            break
    return found, covered


def candidate_objects(instruction: str, domain: Domain) -> list[str]:
    """The objects ``instruction`` plausibly mentions, in domain order; ``[]`` if none."""
    index = name_index(domain)
    words = spell(normalize(instruction), index.vocabulary)
    found, covered = _mentions(words, index)
    for position, word in enumerate(words):
        if not covered[position]:
            found.update(index.heads.get(word, ()))  # "the lights"
            found.update(index.modifiers.get(word, ()))  # "the light in the hall"
    for keyword, names in index.keywords.items():
        if any(_stem_match(keyword, word) for word in words):
            found.update(names)
    for members in index.small_types:  # "the tube light": the other lights are alternatives
        if found & members:
            found.update(members)
    return [name for name in domain.objects if name in found]
