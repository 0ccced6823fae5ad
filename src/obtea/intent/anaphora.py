"""What a pronoun stands for: the thing acted on before, not the place it went to.

"Place the lamp under the desk and make sure it is on": "it" is the lamp, the object of the
earlier request, not the desk its preposition names. A mention right after a preposition
("under the desk", "next to the bed", "into the box") is *oblique*: an antecedent is taken
among the other mentions first, and only among oblique ones when there is no other.

"Fold every shirt, then hang them up": a plural pronoun
stands for the last *group* of things named together, the run of mentions joined by list
words ("the cups, bowls and plates"), quantified or plural kinds included ("every shirt",
"all the cups").
"""

from __future__ import annotations

from collections.abc import Callable

from .cues import DETERMINERS, EVERY, PLURAL_ANAPHORS, PRONOUNS, QUANTIFIER_GAP
from .mentions import Mention
from .text import Token

#: Pronouns that may fill a slot of a phrase themselves ("put them on the bed").
SLOT_PRONOUNS = {"it", "them", "they", "these", "those"}

#: Words that make the noun after them a place or a means rather than the thing acted on.
PREPOSITIONS = {"to", "at", "on", "onto", "into", "in", "inside", "under", "underneath", "beneath", "below",
                "above", "over", "near", "beside", "behind", "by", "from", "off", "of", "with", "within",
                "between", "against", "toward", "towards", "through", "across", "around", "top"}
#: Words skipped between a preposition and its noun ("under all the beds").
_SKIPPED = (DETERMINERS | EVERY | QUANTIFIER_GAP) - PREPOSITIONS
#: Words whose "of" picks out some of a group ("each of the jars"), not a place.
_PARTITIVE = EVERY | {"none", "some", "any", "most", "one", "two", "three", "few", "several", "many", "rest"}
#: Words that may stand between two mentions of one group ("the cups, the bowls and all plates").
_LIST_GAP = {",", "and", "or", "nor", "neither", "either", "&", "also", "as", "well"} | DETERMINERS | EVERY | QUANTIFIER_GAP
#: The words that separate the members of a list.
_JOINERS = {",", "and", "or", "&"}
#: The most words of a list member that names nothing ("electric kettles").
MEMBER_WORDS = 3


def oblique(tokens: list[Token], mention: Mention) -> bool:
    """Does a preposition govern ``mention`` ("under the desk", "next to all the beds")?"""
    before = mention.first - 1
    while before >= 0 and tokens[before].text in _SKIPPED:
        before -= 1
    if before < 0 or tokens[before].text not in PREPOSITIONS:
        return False
    # "all of the cups", "none of them": a quantifier's "of", not a place
    return not (tokens[before].text == "of" and before > 0 and tokens[before - 1].text in _PARTITIVE)


def preferred(tokens: list[Token], mentions: list[Mention]) -> list[Mention]:
    """``mentions`` (in order) without the oblique ones, unless all of them are."""
    direct = [m for m in mentions if not oblique(tokens, m)]
    return direct or mentions


def group_ending(tokens: list[Token], mentions: list[Mention], last: Mention) -> list[Mention]:
    """The run of ``mentions`` that ends with ``last`` and is joined by list words (and counts:
    "the cloth, two bowls and three cups") only: the things a plural pronoun after them stands for.
    A member naming nothing the problem has stays part of the list ("the pans, kettles and
    teapots" where no kettle is there)."""
    group = [last]
    earlier = [m for m in mentions if m.last < last.first]
    for mention in reversed(earlier):
        gap = tokens[mention.last + 1 : group[0].first]
        if not _list_gap([t.text for t in gap]) or oblique(tokens, group[0]):
            break
        group.insert(0, mention)
    return group


def antecedent_objects(tokens: list[Token], mentions: list[Mention], position: int, allowed: set[str],
                       quantified: Callable[[int], bool]) -> tuple[str, ...]:
    """The objects the pronoun at ``position`` stands for, among those ``allowed``: for "it" the
    last fitting mention of one thing, for "them" the last group naming several (number
    agreement), direct objects before oblique ones; ``quantified(i)`` tells whether a word
    meaning "all" stands before the noun at ``i`` ("every shirt")."""
    plural = tokens[position].text in PLURAL_ANAPHORS
    earlier = [m for m in mentions if m.last < position and tokens[m.first].text not in PRONOUNS
               and (m.exact or plural and (m.plural or quantified(m.first)))
               and any(o in allowed for o in m.objects)]
    earlier = preferred(tokens, earlier)
    if not earlier:
        return ()

    def fitting(group: list[Mention]) -> tuple[str, ...]:
        return tuple(dict.fromkeys(o for m in group for o in m.objects if o in allowed))

    if not plural:
        single = [m for m in earlier if not m.plural and len(fitting([m])) == 1]
        return fitting([(single or earlier)[-1]])
    for last in reversed(earlier):
        objects = fitting(group_ending(tokens, earlier, last))
        if len(objects) > 1:
            return objects
    return fitting(group_ending(tokens, earlier, earlier[-1]))


def _list_gap(words: list[str]) -> bool:
    """Do ``words``, between two mentions, only join them into one list? Besides list words and
    counts, a short run of words between two joiners is a member of the list that names no
    object (", kettles,")."""
    index = 0
    while index < len(words):
        if words[index] in _LIST_GAP or words[index].isdigit():
            index += 1
            continue
        end = index
        while end < len(words) and words[end] not in _LIST_GAP and words[end].isalpha():
            end += 1
        bounded = index > 0 and words[index - 1] in _JOINERS and end < len(words) and words[end] in _JOINERS
        if not bounded or end - index > MEMBER_WORDS:
            return False
        index = end
    return True
