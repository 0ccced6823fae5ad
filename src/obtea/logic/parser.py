"""Parsing goal formulas in both surface syntaxes of DESIGN §3.

* paper style: ``On(Coffee,Table1) & (Active(AC) | ~Closed(Curtain))``
* dataset style: ``On_Coffee_Table1 & (Active_AC | ~Closed_Curtain)``

Operators may be written ``~ & |``, ``¬ ∧ ∨`` or ``not and or``; ``~`` binds tightest, then
``&``, then ``|``. Dataset-style names are split with the domain's predicate names, which the
caller passes in; without them a name is kept whole (an opaque atom, as in problem files).
"""

from __future__ import annotations

from collections.abc import Iterable
from functools import lru_cache

from lark import Lark, Token, Transformer, Tree, UnexpectedCharacters, UnexpectedEOF, UnexpectedToken

from ..errors import GoalSyntaxError, abbreviate
from .formula import And, Atom, Formula, Not, Or

#: Deepest nesting of connectives a goal may have (normal forms and printing recurse on it).
MAX_GOAL_DEPTH = 100

_GRAMMAR = r"""
?start: disj
?disj: conj (OR conj)*
?conj: unary (AND unary)*
?unary: NOT unary -> neg
      | atom
      | "(" disj ")"
atom: NAME [LPAR [NAME ("," NAME)*] ")"]
LPAR: "("
OR.2: /\||∨|\bor\b/i
AND.2: /&|∧|\band\b/i
NOT.2: /~|¬|\bnot\b/i
NAME: /[A-Za-z0-9_][A-Za-z0-9_.\-]*/
%import common.WS
%ignore WS
"""

_TERMINAL_TEXT = {
    "NAME": "an atom",
    "NOT": "'~'",
    "LPAR": "'('",
    "RPAR": "')'",
    "AND": "'&'",
    "OR": "'|'",
    "COMMA": "','",
    "$END": "the end of the goal",
}


@lru_cache(maxsize=1)
def _lark() -> Lark:
    return Lark(_GRAMMAR, parser="lalr", propagate_positions=False, maybe_placeholders=True)


class _Builder(Transformer):
    def __init__(self, text: str, predicates: tuple[str, ...] | None):
        super().__init__()
        self._text = text
        # Longest names first, so that a predicate that prefixes another does not win.
        self._predicates = (
            None if predicates is None else sorted(set(predicates), key=len, reverse=True)
        )

    def disj(self, items: list) -> Formula:
        return Or(tuple(item for item in items if not isinstance(item, Token)))

    def conj(self, items: list) -> Formula:
        return And(tuple(item for item in items if not isinstance(item, Token)))

    def neg(self, items: list) -> Formula:
        return Not(items[1])

    def atom(self, items: list) -> Atom:
        name: Token = items[0]
        if items[1] is None:  # no parentheses: a bare or dataset-style name
            return self._split(name)
        args = tuple(str(arg) for arg in items[2:] if arg is not None)
        if self._predicates is not None and name not in self._predicates:
            split = self._split(name)
            if split.args:
                raise GoalSyntaxError(
                    self._text,
                    name.column,
                    f"{name}(...) mixes the two syntaxes; write "
                    f"{Atom(split.predicate, split.args + args)} or "
                    f"{Atom(split.predicate, split.args + args).dataset_name()}",
                )
        return Atom(str(name), args)

    def _split(self, name: Token) -> Atom:
        if self._predicates is None or name in self._predicates:
            return Atom(str(name))
        for predicate in self._predicates:
            if name.startswith(predicate + "_"):
                args = tuple(name[len(predicate) + 1 :].split("_"))
                if "" in args:
                    raise GoalSyntaxError(
                        self._text, name.column,
                        f"{abbreviate(str(name))} splits into {predicate} with an empty argument; "
                        f"write {predicate}_a_b or {predicate}(a,b)",
                    )
                return Atom(predicate, args)
        return Atom(str(name))


def _expected(tokens: Iterable[str]) -> tuple[str, ...]:
    return tuple(sorted({_TERMINAL_TEXT.get(t, t) for t in tokens}))


def parse_goal(text: str, predicates: Iterable[str] | None = None) -> Formula:
    """Parse a goal formula.

    ``predicates`` are the domain's predicate names, needed to split dataset-style names
    such as ``On_Coffee_Table1``. Raises :class:`GoalSyntaxError` with the column and what
    was expected there.
    """
    if not text.strip():
        raise GoalSyntaxError(text, 1, "the goal is empty; expected an atom", ("an atom",))
    try:
        tree = _lark().parse(text)
    except UnexpectedCharacters as err:
        expected = _expected(err.allowed or ())
        raise GoalSyntaxError(
            text,
            err.column,
            f"unexpected character {text[err.pos_in_stream]!r}; expected {' or '.join(expected)}",
            expected,
        ) from None
    except UnexpectedEOF as err:
        expected = _expected(err.expected)
        raise GoalSyntaxError(
            text, len(text) + 1, f"the goal ends too early; expected {' or '.join(expected)}", expected
        ) from None
    except UnexpectedToken as err:
        expected = _expected(err.accepts or err.expected)
        if err.token.type == "$END":
            column, found = len(text.rstrip()) + 1, "the goal ends too early"
        else:
            column, found = err.column, f"unexpected {abbreviate(str(err.token))!r}"
        raise GoalSyntaxError(text, column, f"{found}; expected {' or '.join(expected)}", expected) from None
    _check_depth(tree, text)
    builder = _Builder(text, None if predicates is None else tuple(predicates))
    try:
        return builder.transform(tree)
    except Exception as err:  # lark wraps errors raised inside the transformer
        cause = getattr(err, "orig_exc", err)
        if isinstance(cause, GoalSyntaxError):
            raise cause from None
        raise


def _check_depth(tree: Tree | Token, text: str) -> None:
    """Refuse a goal nested deeper than :data:`MAX_GOAL_DEPTH` (walked without recursion)."""
    stack: list[tuple[Tree | Token, int]] = [(tree, 0)]
    while stack:
        node, depth = stack.pop()
        if not isinstance(node, Tree) or node.data == "atom":
            continue
        if depth >= MAX_GOAL_DEPTH:
            raise GoalSyntaxError(
                text, _first_column(node),
                f"the goal is nested more than {MAX_GOAL_DEPTH} levels deep; write it flatter",
            )
        stack.extend((child, depth + 1) for child in node.children)


def _first_column(node: Tree) -> int:
    """The column of the first token under ``node``."""
    while isinstance(node, Tree):
        node = next(child for child in node.children if child is not None)
    return node.column
