"""A clause that opens with a word naming both a thing and an action, followed by a determiner,
opens with the action: "Vacuum the rugs" asks to vacuum, it names no vacuum cleaner; "Iron
every shirt" no iron.

The word must be a verb in WordNet (:mod:`obtea.intent.wordnet`); without WordNet nothing
changes. "A vacuum to the hall, please" and "the iron is hot" keep their things.

A verb the domain's words lack, opening a clause, reads as its nearest WordNet hypernym (up to
two levels, in its first two senses) that the domain's words use to open a request for a state (:func:`known_verbs`):
"scrub the pans" as "clean", "seal the jar" as "close", "dice the onion" as "cut".

A clause that opens with a verb of its own (:func:`opens_with_verb`) is a request of its own:
the things listed before it do not borrow its verb ("buff the bowl and the plate, and set the
cup under the counter" sets only the cup).
"""

from __future__ import annotations

from dataclasses import replace

from .cues import DETERMINERS, EVERY, PLACE_OPENERS
from .induction import VERB_SENSES
from .mentions import Mention
from .text import SENTENCE_END, Token, stem
from .wordnet import wordnet

#: Stems of verbs too light to stand for a verb the domain lacks ("release", "make", "get").
LIGHT_VERBS = {stem(v) for v in ("be", "get", "go", "make", "keep", "stay", "remain", "leave", "hold", "come", "turn",
                                 "have", "do", "take", "put", "set", "walk", "wait", "stand", "head", "draw", "hang",
                                 "move", "release", "let", "give")}
#: Prepositions of where things come from.
_SOURCES = {"from", "off", "out"}
#: How many levels of WordNet hypernyms a verb the domain lacks climbs to one it has.
VERB_HYPERNYM_DEPTH = 2

#: Words after which a new clause (and so an imperative verb) may begin.
_CLAUSE_OPENERS = SENTENCE_END | {",", "then", "and", "please", "also", ":"}


def drop_opening_verbs(tokens: list[Token], mentions: list[Mention]) -> list[Mention]:
    """``mentions`` without the one-word mentions that are the verb opening a clause."""
    if wordnet() is None:
        return mentions
    return [m for m in mentions if not _opening_verb(tokens, m)]


def known_verbs(tokens: list[Token], in_mention: set[int], state_verbs: set[str]) -> list[Token]:
    """``tokens`` with each clause-opening verb outside ``state_verbs`` (stems) compared as its
    nearest hypernym inside them (see the module docs); the words themselves are kept."""
    lexicon = wordnet()
    if lexicon is None or not state_verbs:
        return tokens
    result = list(tokens)
    for position, token in enumerate(tokens):
        if token.form in state_verbs or not _opens_clause(tokens, position):
            continue
        if not opens_with_verb(tokens, in_mention, position) or _names_a_place(tokens, position):
            continue
        known = _nearest_known(lexicon, token.text, state_verbs)
        if known is not None:
            result[position] = replace(token, form=known)
    return result


def _names_a_place(tokens: list[Token], position: int) -> bool:
    """Does the clause opening at ``position`` have a preposition of place ("pack the socks in
    the bag", "take everything from the box")? Its verb moves things; it names no state."""
    for index in range(position + 1, len(tokens)):
        word = tokens[index].text
        if word in SENTENCE_END or word in _CLAUSE_OPENERS and opens_with_verb(tokens, set(), index + 1):
            return False
        if word in PLACE_OPENERS or word in _SOURCES:
            return True
    return False


def _nearest_known(lexicon, word: str, state_verbs: set[str]) -> str | None:
    """The stem of the nearest hypernym lemma of ``word`` (a verb) in ``state_verbs``: by depth,
    then by sense order."""
    found = [(level, number, place, order, stem(lemma))
             for number, sense in enumerate(lexicon.synsets(word, "v")[:VERB_SENSES])
             for place, (hypernym, level) in enumerate(lexicon.hypernyms(sense, VERB_HYPERNYM_DEPTH))
             for order, lemma in enumerate(hypernym.lemmas) if "_" not in lemma and stem(lemma) in state_verbs]
    return min(found)[-1] if found else None


def _opening_verb(tokens: list[Token], mention: Mention) -> bool:
    """Is the one-word ``mention`` the verb that opens its clause (before a determiner)?"""
    return (mention.first == mention.last and _opens_clause(tokens, mention.first)
            and opens_with_verb(tokens, set(), mention.first))


def _opens_clause(tokens: list[Token], position: int) -> bool:
    """May a clause (and so an imperative verb) begin at ``position``?"""
    return position == 0 or tokens[position - 1].text in _CLAUSE_OPENERS


def opens_with_verb(tokens: list[Token], in_mention: set[int], first: int) -> bool:
    """Does the clause starting at ``first`` open with a verb (a word that names no object, is a
    verb in WordNet and is followed by a determiner, a quantifier or a named object)?"""
    lexicon = wordnet()
    if lexicon is None or first + 1 >= len(tokens) or first in in_mention:
        return False
    following = tokens[first + 1].text in DETERMINERS | EVERY or first + 1 in in_mention
    return following and bool(lexicon.synsets(tokens[first].text, "v"))
