"""What the clause reading produces: :class:`Reading` (candidate goals and their anchors),
and the working types of the reading, :class:`Unit` (one request) and :class:`Value` (what
fills one parameter).

:class:`Anchor` and :class:`Reading` are what the interpreter and the anchoring of
model-written goals consume (:mod:`obtea.intent.interpreter`, :mod:`obtea.intent.anchoring`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..logic import Atom, Formula
from .clauses import Clause
from .lexicon import Phrase
from .mentions import Mention


@dataclass(frozen=True)
class Anchor:
    """The characters ``start``..``end`` of the instruction that ask for a literal."""

    start: int
    end: int
    text: str

    def to_json(self) -> dict:
        return {"text": self.text, "start": self.start, "end": self.end}


@dataclass
class Value:
    """What fills one parameter: objects, how several of them combine, where they come from."""

    objects: tuple[str, ...]
    mode: str = "one"  # one | and | or | ambiguous
    mention: Mention | None = None
    count: int | None = None  # "two bulbs": how many of the objects are asked for
    quantifier: str | None = None  # each | separate | a: how the value spreads (obtea.intent.distribution)


@dataclass
class Unit(Clause):
    """One request of the instruction: a clause, and what the analysis reads in it."""

    mentions: list[Mention] = field(default_factory=list)
    phrase: Phrase | None = None
    bound: dict[int, Mention] = field(default_factory=dict)
    cue: set[int] = field(default_factory=set)  # token positions of the phrase words
    negated: bool = False
    inherited: bool = False
    values: dict[int, Value] = field(default_factory=dict)
    predicate: str | None = None
    negative: bool = False
    context: str | None = None  # "I am at table 3": a place, not a request
    rejected: Phrase | None = None  # a phrase that matched but cannot take the unit's objects
    options: list = field(default_factory=list)  # every phrase that reads the unit: (phrase, bound, cue)
    correction: bool = False  # after "or rather": it replaces the request before it


@dataclass
class Reading:
    """The analysis of one instruction.

    ``candidates`` are goal formulas, best first (empty: the structure found no request);
    ``anchors`` map each literal of the candidates (``to_text``) to its span; ``asked`` the
    signed atoms some unit asks for (every reading), ``mentioned`` every object named,
    ``cued`` the predicates some phrase names, ``negations`` the spans of negating words;
    ``ungrounded`` names of things the domain lacks with their closest objects; ``warnings``
    what the user should know (words left out, parameters left open).
    """

    instruction: str
    candidates: list[Formula] = field(default_factory=list)
    anchors: dict[str, Anchor] = field(default_factory=dict)
    asked: dict[tuple[Atom, bool], Anchor] = field(default_factory=dict)
    mentioned: dict[str, Anchor] = field(default_factory=dict)
    cued: set[str] = field(default_factory=set)
    negations: list[Anchor] = field(default_factory=list)
    ungrounded: list[dict] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)
    complete: bool = True
    induced: bool = False  # some request was read through a phrase induced from the domain's names

    @property
    def ambiguous(self) -> bool:
        return len(self.candidates) > 1
