"""S-expressions of PDDL text, each node carrying the line it starts on.

The PDDL reader works on these trees so that every error can name the exact line of the
construct (``not supported: :durative-action (line 12)``). Parsing is iterative (a stack,
no recursion), so deeply nested input is an error message, not a ``RecursionError``.
Comments run from ``;`` to the end of the line. Symbols keep their spelling; PDDL names are
case-insensitive, so callers compare :meth:`Symbol.key`.
"""

from __future__ import annotations

import re
from typing import Union

from ...errors import DomainError

MAX_DEPTH = 200  # far beyond any real domain; bounds the work of every later recursive walk

_TOKEN = re.compile(r"\s+|;[^\n]*|\(|\)|[^\s();]+")
# Keywords that open a section of a define: one nested deeper means a ')' is missing before it.
_SECTIONS = frozenset({":requirements", ":types", ":constants", ":predicates", ":functions", ":action",
                       ":derived", ":durative-action", ":objects", ":init", ":goal", ":metric"})


class Symbol(str):
    """A word of the text (``move``, ``?x``, ``:effect``, ``3.5``) and its 1-based line."""

    line: int

    def __new__(cls, text: str, line: int) -> Symbol:
        value = super().__new__(cls, text)
        value.line = line
        return value

    @property
    def key(self) -> str:
        """The case-insensitive identity of the name."""
        return self.lower()


class SList(list):
    """A parenthesised list of nodes and the line of its opening parenthesis."""

    line: int

    def __init__(self, line: int, items: list | None = None):
        super().__init__(items or [])
        self.line = line

    @property
    def head(self) -> str:
        """The lower-cased first symbol (``and``, ``:action``), or ``""``."""
        return self[0].key if self and isinstance(self[0], Symbol) else ""


Node = Union[Symbol, SList]  # noqa: UP007 (an alias used at run time, Python 3.10 included)


def parse_sexpr(text: str, source: str) -> SList:
    """The single top-level list of ``text`` (a ``(define ...)``); errors name ``source``
    and the line."""
    stack: list[SList] = []
    top: list[Node] = []
    line = 1
    misplaced: Symbol | None = None  # the first section keyword found inside another section
    for match in _TOKEN.finditer(text):
        token = match.group()
        if token[0].isspace() or token[0] == ";":
            line += token.count("\n")
            continue
        if token == "(":
            if len(stack) >= MAX_DEPTH:
                raise DomainError(f"{source}:{line}: PDDL nesting deeper than {MAX_DEPTH} levels")
            stack.append(SList(line))
        elif token == ")":
            if not stack:
                raise DomainError(f"{source}:{line}: PDDL syntax error: ')' without a matching '('")
            done = stack.pop()
            (stack[-1] if stack else top).append(done)
        else:
            symbol = Symbol(token, line)
            if len(stack) > 2 and not stack[-1] and misplaced is None and symbol.key in _SECTIONS:
                misplaced = symbol
            (stack[-1] if stack else top).append(symbol)
    if stack:
        if misplaced is not None:
            raise DomainError(f"{source}:{misplaced.line}: PDDL syntax error: ({misplaced} ...) is inside "
                              "the section before it; a ')' is missing before this line")
        raise DomainError(f"{source}:{stack[-1].line}: PDDL syntax error: this '(' is never closed "
                          "(the file ends too early)")
    if not top:
        raise DomainError(f"{source}: PDDL syntax error: the file is empty")
    first = top[0]
    if not isinstance(first, SList):
        raise DomainError(f"{source}:{first.line}: PDDL syntax error: expected '(define ...', not {short(first)}")
    if len(top) > 1:
        extra = top[1]
        raise DomainError(f"{source}:{extra.line}: PDDL syntax error: text after the end of the definition "
                          f"({short(extra)})")
    return first


def to_text(node: Node) -> str:
    """The node printed back as PDDL (one line)."""
    if isinstance(node, SList):
        return "(" + " ".join(to_text(item) for item in node) + ")"
    return str(node)


def short(node: Node, limit: int = 60) -> str:
    """The node as text, abbreviated for messages."""
    text = to_text(node)
    return text if len(text) <= limit else text[: limit - 3] + "..."
