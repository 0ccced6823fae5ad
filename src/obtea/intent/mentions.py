"""Where an instruction names objects: :class:`Mention` spans over its tokens.

The same phrase index as object narrowing (:mod:`obtea.intent.object_resolution`: names split at case
changes and digits, numbers in any spelling before or after the noun, plurals, misspellings of
long words, the domain's synonyms), but with token spans, so that every literal built from a
mention can point at the words that ask for it. Lists of numbers after one noun ("tables 1
and 3") are one mention of several objects, joined by the list's connective; a number alone
after a numbered name ("to table 2 ... to the third") names the same kind of object. A bare head noun
("the lights", "the table") is a mention of every object it heads, and a distinctive modifier
("the hall") of the few objects it qualifies, both marked inexact.

Names of things the domain does not have (``Domain.related``: "cappuccino" -> closest
``Coffee``) are found as :class:`Unknown` spans.
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

from ..domain.model import ROOT_TYPE, Domain
from .induction import split_name
from .object_resolution import name_index, name_words, spell
from .text import Token, singular

_FILLERS = {"number", "no", "nr", "num", "."}
_LIST_WORDS = {"and": "and", "or": "or", ",": "and"}
#: Words between two numbers that name every number between them ("tables 2 through 5").
_RANGE_WORDS = {"through", "thru"}
_LONGEST_RANGE = 50


@dataclass(frozen=True)
class Mention:
    """Tokens ``first``..``last`` name ``objects``; several objects are joined by ``joiner``
    ("and"/"or"); ``exact`` is False for a bare head noun; ``plural`` when the noun was plural."""

    first: int
    last: int
    objects: tuple[str, ...]
    joiner: str = "and"
    exact: bool = True
    plural: bool = False
    weak: bool = False  # a modifier ("the lunch rush" is no lunch box): fills a slot, starts no request


@dataclass(frozen=True)
class Unknown:
    """Tokens ``first``..``last`` name something the domain lacks; ``closest`` its nearest object."""

    first: int
    last: int
    phrase: str
    closest: tuple[str, ...]
    kind: str | None = None  # a type of the domain of which the problem has no object


def _content(tokens: list[Token]) -> list[int]:
    """Token positions that take part in name matching: fillers before a number are skipped
    ("table number 2", "bar no. 2")."""
    keep = []
    for i, token in enumerate(tokens):
        following = next((t for t in tokens[i + 1 :] if t.text not in _FILLERS), None)
        if token.text in _FILLERS and following is not None and following.text.isdigit():
            continue
        keep.append(i)
    return keep


def find_mentions(tokens: list[Token], domain: Domain, counts: Collection[int] = ()) -> list[Mention]:
    """The object mentions of ``tokens``, longest phrase first, in order; a number at one of
    the ``counts`` positions counts the noun after it ("two bulbs") and names no object."""
    index = name_index(domain)
    positions = _content(tokens)
    words = spell([singular(tokens[i].text) for i in positions], index.vocabulary)
    mentions: list[Mention] = []
    numbered: dict[int, list[str]] = {}
    covered = [False] * len(words)
    start = 0
    while start < len(words):
        found = None
        if positions[start] in counts:
            start += 1
            continue
        for length in range(min(max(index.longest, 3), len(words) - start), 0, -1):
            span = words[start : start + length]
            if any(tokens[positions[start + k]].is_punct for k in range(length)):
                continue
            key = tuple(span)
            names = index.phrases.get(key)
            if names is None and length > 1:  # "soft drink" names Softdrink
                key = ("".join(span),)
                names = index.phrases.get(key)
            if names is not None:
                found = (length, names, key not in index.kinds)
                break
        if found is None:
            start += 1
            continue
        length, names, exact = found
        end = start + length
        objects = list(_ordered(names, domain))
        if len(objects) > 1:  # "mug" names Mug, not also Mugs
            said = "".join(tokens[positions[k]].text for k in range(start, end))
            objects = [o for o in objects if o.lower() == said] or objects
        joiner = "and"
        span = words[start:end]
        # "tables 1 and 3": the same phrase with each further number
        while span[-1].isdigit() and end + 1 < len(words) and words[end] in _LIST_WORDS and words[end + 1].isdigit():
            more = index.phrases.get((*span[:-1], words[end + 1]))
            if not more:
                break
            joiner = _LIST_WORDS[words[end]] if words[end] != "," else joiner
            objects += [o for o in _ordered(more, domain) if o not in objects]
            end += 2
        end = _range_end(span, words, end, index, domain, objects)  # "books 1 through 4"
        covered[start:end] = [True] * (end - start)
        raw = tokens[positions[start]].text
        mentions.append(Mention(positions[start], positions[end - 1], tuple(objects), joiner,
                                exact=exact or len(objects) == 1, plural=raw != singular(raw)))
        if len(objects) == 1:  # "the second table": Table2's words, for "... and the third"
            numbered[positions[end - 1]] = name_words(objects[0])
        start = end
    for k, word in enumerate(words):
        if covered[k] or positions[k] in counts:
            continue
        if word.isdigit() and _stands_alone(words, k):  # "water to table 1 and coffee to the 2nd"
            earlier = [w for at, w in numbered.items() if at < positions[k] and w[-1].isdigit()]
            names = index.phrases.get((*earlier[-1][:-1], word)) if earlier else None
            if names:
                mentions.append(Mention(positions[k], positions[k], tuple(_ordered(names, domain))))
            continue
        heads = index.heads.get(word)  # "the lights"
        modifiers = None if heads else index.modifiers.get(word)  # "the hall"
        if heads or modifiers:
            raw = tokens[positions[k]].text
            mentions.append(Mention(positions[k], positions[k], tuple(_ordered(heads or modifiers, domain)),
                                    exact=False, plural=raw != singular(raw), weak=bool(modifiers)))
    return sorted(mentions, key=lambda m: m.first)


def _range_end(span: list[str], words: list[str], end: int, index, domain: Domain, objects: list[str]) -> int:
    """After a numbered name ("books 1"), "through 4" names every number up to 4: their objects
    join ``objects``; the end of the mention, past the range when there is one."""
    if not (span[-1].isdigit() and end + 1 < len(words) and words[end] in _RANGE_WORDS and words[end + 1].isdigit()):
        return end
    low, high = int(span[-1]), int(words[end + 1])
    if not low < high <= low + _LONGEST_RANGE:
        return end
    named = [index.phrases.get((*span[:-1], str(number))) for number in range(low + 1, high + 1)]
    if not all(named):
        return end
    for names in named:
        objects += [o for o in _ordered(names, domain) if o not in objects]
    return end + 2


def _stands_alone(words: list[str], k: int) -> bool:
    """A number with no noun of its own: after "the", "to", "at" and before a connective or the end."""
    before = words[k - 1] if k else ""
    after = words[k + 1] if k + 1 < len(words) else ""
    return before in ("the", "to", "at", "on", "for") and (after in ("", "and", "or", ",", ".", "?", "!", "please")
                                                           or not after.isalpha())


def _ordered(names, domain: Domain) -> list[str]:
    return [name for name in domain.objects if name in names]


def find_unknowns(tokens: list[Token], domain: Domain) -> list[Unknown]:
    """Spans naming something in ``Domain.related`` (things the domain does not have)."""
    related = {tuple(singular(w) for w in phrase.split()): obj for phrase, obj in domain.related.items()}
    return [Unknown(first, last, _span(tokens, first, last), (obj,)) for first, last, obj in _longest_spans(tokens, related)]


def _longest_spans(tokens: list[Token], table: dict[tuple[str, ...], str]) -> list[tuple[int, int, str]]:
    """Left to right, the longest runs of singular words that are keys of ``table``, with the value."""
    longest = max((len(p) for p in table), default=0)
    words = [singular(t.text) for t in tokens]
    found: list[tuple[int, int, str]] = []
    start = 0
    while start < len(words):
        for length in range(min(longest, len(words) - start), 0, -1):
            key = tuple(words[start : start + length])
            if key in table:
                found.append((start, start + length - 1, table[key]))
                start += length - 1
                break
        start += 1
    return found


def _span(tokens: list[Token], first: int, last: int) -> str:
    return " ".join(t.text for t in tokens[first : last + 1])


def find_absent_kinds(tokens: list[Token], domain: Domain, mentions: list[Mention]) -> list[Unknown]:
    """Spans naming a type of the domain of which the problem has no object ("clean the
    bathtub" with a type ``bathtub_n_01`` and no bathtub): the request is about something the
    problem lacks, and the user should hear so. Words inside a mention are left alone."""
    covered = {i for m in mentions for i in range(m.first, m.last + 1)}
    present = set()  # the types of the problem's objects and their ancestors, in one pass
    for kind in set(domain.objects.values()):
        while kind is not None and kind not in present:
            present.add(kind)
            kind = domain.types.get(kind)
    absent: dict[tuple[str, ...], str] = {}
    for kind in domain.types:
        words = split_name(kind).words
        if kind != ROOT_TYPE and kind not in present and all(w.isalpha() and len(w) >= 3 for w in words):
            absent.setdefault(words, kind)
    return [Unknown(first, last, _span(tokens, first, last), (), kind)
            for first, last, kind in _longest_spans(tokens, absent) if not covered & set(range(first, last + 1))]


def find_missing_instances(tokens: list[Token], mentions: list[Mention],
                           counts: Collection[int] = ()) -> list[Unknown]:
    """Spans naming a numbered object the problem lacks ("seat 1" with only ``seat_n_03_2``): a
    one-word mention followed by a number that none of its objects carries. The mention names
    none of them; the closest are its objects."""
    covered = {i for m in mentions for i in range(m.first, m.last + 1)}
    found: list[Unknown] = []
    for mention in mentions:
        after = mention.last + 1
        if mention.first != mention.last or after >= len(tokens) or after in covered or after in counts:
            continue
        number = tokens[after].text
        if not number.isdigit() or any(_instance(o) == number for o in mention.objects):
            continue
        found.append(Unknown(mention.first, after, _span(tokens, mention.first, after), mention.objects))
    return found


def _instance(name: str) -> str | None:
    """The instance number at the end of an object's name (``seat_n_03_2`` -> "2", ``Table2`` -> "2")."""
    parts = split_name(name)
    if parts.instance is not None:
        return str(int(parts.instance)) if parts.instance.isdigit() else parts.instance
    digits = len(name) - len(name.rstrip("0123456789"))
    return str(int(name[-digits:])) if digits else None
