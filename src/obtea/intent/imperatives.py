"""A clause that opens with a word naming both a thing and an action, followed by a determiner,
opens with the action: "Vacuum the rugs" asks to vacuum, it names no vacuum cleaner; "Iron
every shirt" no iron.

The word must be a verb in WordNet (:mod:`obtea.intent.wordnet`); without WordNet nothing
changes. "A vacuum to the hall, please" and "the iron is hot" keep their things.

A clause that opens with a verb of its own (:func:`opens_with_verb`) is a request of its own:
the things listed before it do not borrow its verb ("buff the bowl and the plate, and set the
cup under the counter" sets only the cup).
"""

from __future__ import annotations

from .cues import DETERMINERS, EVERY
from .mentions import Mention
from .text import SENTENCE_END, Token
from .wordnet import wordnet

#: Words after which a new clause (and so an imperative verb) may begin.
_CLAUSE_OPENERS = SENTENCE_END | {",", "then", "and", "please", "also", ":"}


def drop_opening_verbs(tokens: list[Token], mentions: list[Mention]) -> list[Mention]:
    """``mentions`` without the one-word mentions that are the verb opening a clause."""
    lexicon = wordnet()
    if lexicon is None:
        return mentions
    return [m for m in mentions if not _opening_verb(tokens, m, lexicon)]


def _opening_verb(tokens: list[Token], mention: Mention, lexicon) -> bool:
    if mention.first != mention.last or mention.last + 1 >= len(tokens):
        return False
    opens = mention.first == 0 or tokens[mention.first - 1].text in _CLAUSE_OPENERS
    followed = tokens[mention.last + 1].text in DETERMINERS | EVERY
    return opens and followed and bool(lexicon.synsets(tokens[mention.first].text, "v"))


def opens_with_verb(tokens: list[Token], in_mention: set[int], first: int) -> bool:
    """Does the clause starting at ``first`` open with a verb (a word that names no object, is a
    verb in WordNet and is followed by a determiner, a quantifier or a named object)?"""
    lexicon = wordnet()
    if lexicon is None or first + 1 >= len(tokens) or first in in_mention:
        return False
    following = tokens[first + 1].text in DETERMINERS | EVERY or first + 1 in in_mention
    return following and bool(lexicon.synsets(tokens[first].text, "v"))
