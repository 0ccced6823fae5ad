"""A clause that opens with a word naming both a thing and an action, followed by a determiner,
opens with the action: "Vacuum the rugs" asks to vacuum, it names no vacuum cleaner; "Iron
every shirt" no iron.

The word must be a verb in WordNet (:mod:`obtea.intent.wordnet`); without WordNet nothing
changes. "A vacuum to the hall, please" and "the iron is hot" keep their things.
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
