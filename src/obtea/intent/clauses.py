"""Clauses and connectives: where an instruction's requests begin and end, and how the goal
formulas of the requests are joined.

:func:`cut_clauses` cuts the tokens at connectives and sentence ends:

* "and", "also", "as well as", "plus", "then", "but", "though", a comma -> ``&``;
* "or", "or else", "otherwise", "alternatively" -> ``|``; "either ... or" groups its alternatives;
* "neither ... nor" -> ``~(a | b)``; "without", "instead of", "rather than" negate the clause after;
  "except", "apart from", "other than" make it an exception to the request before;
* a bare comma takes the kind of the next connective of its sentence ("coffee, tea, or water");
* a connective after a comma, or "otherwise"/"or else", is *strong*: it may join whole requests.

:func:`join_sentence` joins the formulas of one sentence's requests: either/neither groups
first, then strong joins between whole requests split the sentence (", or else bring ..."),
and inside, ``&`` binds looser than ``|`` ("turn on the AC and bring chips or water").
Sentences are joined by ``&``.
"""

from __future__ import annotations

from collections.abc import Callable, Container, Sequence
from dataclasses import dataclass

from ..logic import And, Formula, Not, Or
from .text import SENTENCE_END, Token

AND, OR, NOR, COMMA = "and", "or", "nor", ","
EITHER, NEITHER = "either", "neither"
#: Connective words and word pairs, and the kind of join they make.
CONNECTIVES = {
    ("and",): AND, ("also",): AND, ("plus",): AND, ("then",): AND, ("but",): AND,
    ("as", "well", "as"): AND, ("along", "with"): AND, ("after", "that"): AND,
    ("afterwards",): AND, ("afterward",): AND, ("while",): AND, ("additionally",): AND,
    ("though",): AND, ("although",): AND, ("however",): AND, ("yet",): AND, ("and", "then"): AND,
    ("or", "else"): OR, ("or", "perhaps"): OR, ("or", "maybe"): OR, ("or", "instead"): OR,
    ("or",): OR, ("otherwise",): OR, ("alternatively",): OR, ("else",): OR, ("nor",): NOR,
    (",",): COMMA, (":",): COMMA,
}
NEGATING_CONNECTIVES = {("without",), ("instead", "of"), ("rather", "than")}
#: "except", "apart from", "but not": what follows is excepted from the request before.
EXCEPTING_CONNECTIVES = {("except",), ("except", "for"), ("apart", "from"), ("other", "than"), ("save", "for")}
#: Every word of a connective.
CONNECTIVE_WORDS = {w for key in (*CONNECTIVES, *NEGATING_CONNECTIVES, *EXCEPTING_CONNECTIVES) for w in key} \
    | {EITHER, NEITHER}


@dataclass
class Clause:
    """Tokens ``first``..``last`` between connectives: ``join`` to the clause before
    (``None`` first in a sentence), ``marker`` "either"/"neither" when one opens a group here,
    ``negated_by_connective`` after "without", ``sentence`` its number, ``strong`` when its
    connective came after a comma or is "otherwise"/"or else", ``excepted`` after "except",
    ``open_series`` when its join is a bare comma's that took an "or" from later in the
    sentence although another comma follows that "or" ("A, B or C, D": the "or" may join only
    B and C)."""

    first: int
    last: int
    join: str | None = None
    marker: str | None = None
    negated_by_connective: bool = False
    sentence: int = 0
    strong: bool = False
    excepted: bool = False
    open_series: bool = False


@dataclass(frozen=True)
class Part:
    """One request's formula with how it joins the one before: ``join``, ``marker`` and
    ``strong`` as in its :class:`Clause`; ``whole`` when a strong join starts a whole request."""

    formula: Formula
    join: str | None
    marker: str | None = None
    strong: bool = False
    whole: bool = False


def merge_join(first: str | None, second: str | None) -> str | None:
    """Two connectives with nothing between them (", and", ", or"): the one that is no comma."""
    if first in (None, COMMA):
        return second if second is not None else first
    return first


def _connective_at(tokens: Sequence[Token], i: int) -> tuple[int, str] | None:
    words = [t.text for t in tokens[i : i + 3]]
    if words[0] in (EITHER, NEITHER):
        return 1, words[0]
    for pair in sorted(EXCEPTING_CONNECTIVES, key=len, reverse=True):
        if tuple(words[: len(pair)]) == pair:
            return len(pair), "except"
    for pair in NEGATING_CONNECTIVES:
        if tuple(words[: len(pair)]) == pair:
            return len(pair), "negate"
    for size in (3, 2, 1):
        kind = CONNECTIVES.get(tuple(words[:size]))
        if kind is not None:
            return size, kind
    return None


def cut_clauses(tokens: Sequence[Token], skip: Container[int], make: Callable[..., Clause] = Clause,
                prepositions: Container[str] = ()) -> list:
    """The clauses of ``tokens`` (``skip``: positions inside object names, never cut there),
    built with ``make(first, last, join, marker, negated, sentence)``. An "either" before one
    of ``prepositions`` opens no group of requests: in "set the lamp either beside or under
    the desk" the alternatives are places of one request."""
    clauses: list[Clause] = []
    state = {"start": 0, "join": None, "marker": None, "negate": False, "strong": False, "comma": False,
             "except": False}
    sentence = 0

    def close(end: int) -> None:
        if end >= state["start"]:
            clause = make(state["start"], end, state["join"], state["marker"], state["negate"], sentence)
            clause.strong, clause.excepted = state["strong"], state["except"]
            clauses.append(clause)
            state.update(join=None, marker=None, negate=False, strong=False, **{"except": False})

    i = 0
    while i < len(tokens):
        if i in skip:
            i += 1
            continue
        if tokens[i].text in SENTENCE_END:
            close(i - 1)
            state.update(start=i + 1, join=None, marker=None, negate=False, strong=False, comma=False)
            sentence += 1
            i += 1
            continue
        matched = _connective_at(tokens, i)
        if matched is not None and matched[1] == EITHER and i + 1 < len(tokens) and tokens[i + 1].text in prepositions:
            matched = None
        if matched is None:
            state["comma"] = False
            i += 1
            continue
        length, kind = matched
        close(i - 1)
        state["start"] = i + length
        if kind in (EITHER, NEITHER):
            state["marker"] = kind
        elif kind == "negate":
            state["join"], state["negate"] = merge_join(state["join"], AND), True
        elif kind == "except":
            state["join"], state["except"] = merge_join(state["join"], AND), True
        else:
            if kind != COMMA and (state["comma"] or kind == OR and tokens[i].text != "or"):
                state["strong"] = True  # ", or", ", and", "otherwise": joins whole requests
            state["join"] = merge_join(state["join"], kind)
        state["comma"] = kind == COMMA
        i += length
    close(len(tokens) - 1)
    for index, clause in enumerate(clauses):  # a bare comma joins like the next connective
        if clause.join == COMMA:
            later = [c for c in clauses[index + 1 :] if c.sentence == clause.sentence]
            connective = next((k for k, c in enumerate(later) if c.join not in (None, COMMA)), None)
            if clause.marker is not None:  # ", either A or B": the "or" is the group's own
                connective = None
            clause.join = AND if connective is None else later[connective].join
            clause.open_series = connective is not None and later[connective].join == OR and any(
                c.join == COMMA or c.strong for c in later[connective + 1 :])
    return clauses


def join_sentence(parts: Sequence[Part]) -> Formula | None:
    """The formula of one sentence's requests (see the module docs)."""
    joined: list[tuple[str | None, bool, Formula]] = []
    index = 0
    while index < len(parts):
        part = parts[index]
        join = part.join if joined else None
        whole = bool(joined) and part.whole
        if part.marker in (EITHER, NEITHER):
            group = [part.formula]
            index += 1
            while index < len(parts) and parts[index].join in (OR, NOR, COMMA):
                alternative = [(None, parts[index].formula)]
                index += 1
                if parts[index - 1].strong:  # "either A, or B and C": B and C together
                    while index < len(parts) and parts[index].join == AND and not parts[index].strong:
                        alternative.append((AND, parts[index].formula))
                        index += 1
                group.append(_weak(alternative))
            if part.marker == NEITHER:
                value = And(tuple(negate(f) for f in group)) if len(group) > 1 else negate(group[0])
            else:
                value = join_all(Or, group)
            joined.append((join, whole, value))
            continue
        formula = part.formula
        if join == NOR:
            formula, join = negate(formula), AND
        joined.append((join, whole, formula))
        index += 1
    segments: list[tuple[str | None, list[tuple[str | None, Formula]]]] = []
    for join, whole, formula in joined:
        if whole or not segments:
            segments.append((join if whole else None, [(join, formula)]))
        else:
            segments[-1][1].append((join, formula))
    alternatives: list[list[Formula]] = []
    for join, members in segments:
        value = _weak(members)
        if join == OR and alternatives:
            alternatives.append([value])
        elif alternatives:
            alternatives[-1].append(value)
        else:
            alternatives.append([value])
    return join_all(Or, [join_all(And, group) for group in alternatives])


def _weak(parts: list[tuple[str | None, Formula]]) -> Formula | None:
    """Formulas joined by plain connectives: ``&`` binds looser than ``|``."""
    conjuncts: list[list[Formula]] = []
    for position, (join, formula) in enumerate(parts):
        if join == OR and position and conjuncts:
            conjuncts[-1].append(formula)
        else:
            conjuncts.append([formula])
    return join_all(And, [join_all(Or, group) for group in conjuncts])


def negate(formula: Formula) -> Formula:
    return formula.operand if isinstance(formula, Not) else Not(formula)


def join_all(kind, parts: Sequence[Formula | None]) -> Formula | None:
    """``kind`` (And or Or) of the parts, flattened and without repeats; one part alone as it is."""
    flat: list[Formula] = []
    for part in parts:
        if part is None:
            continue
        flat.extend(part.operands if isinstance(part, kind) else (part,))
    unique = list(dict.fromkeys(flat))
    if not unique:
        return None
    return unique[0] if len(unique) == 1 else kind(tuple(unique))
