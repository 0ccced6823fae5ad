"""Names of a PDDL file being read: case-insensitive lookup, errors with the exact line.

PDDL names are case-insensitive (``At(Cup,Dining)`` is ``(at cup dining)``); obtea keeps the
spelling of the first declaration and resolves every later use through :class:`Names`.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator
from typing import NoReturn

from ...errors import DomainError
from ...suggest import closest_names
from ..model import ROOT_TYPE
from .sexpr import Node, SList, Symbol, short


class Names:
    """Declared names of one kind (types, objects, predicates...): key → spelling."""

    def __init__(self, kind: str):
        self.kind = kind
        self.spelling: dict[str, str] = {}
        self.lines: dict[str, int] = {}

    def declare(self, name: Symbol, reader: Reader, *, twice_ok: bool = False) -> str:
        """Add ``name`` (an error when it is declared already, unless ``twice_ok``)."""
        found = self.spelling.get(name.key)
        if found is not None:
            if twice_ok:
                return found
            reader.fail(name, f"{self.kind} {name} is declared twice (first at line {self.lines[name.key]})")
        self.spelling[name.key] = str(name)
        self.lines[name.key] = name.line
        return str(name)

    def get(self, name: str) -> str | None:
        return self.spelling.get(name.lower())

    def __contains__(self, name: object) -> bool:
        return isinstance(name, str) and name.lower() in self.spelling

    def resolve(self, name: Symbol, reader: Reader, what: str = "") -> str:
        """The declared spelling of ``name``, or an error with suggestions."""
        found = self.get(name)
        if found is None:
            hint = closest_names(name, self.spelling.values())
            reader.fail(name, f"{what + ': ' if what else ''}unknown {self.kind} {str(name)!r}"
                        + (f"; did you mean {', '.join(hint)}?" if hint else ""))
        return found


class Reader:
    """Shared helpers of the domain and problem readers: one source name, located errors."""

    def __init__(self, source: str):
        self.source = source

    def fail(self, node: Node | None, message: str) -> NoReturn:
        where = f"{self.source}:{node.line}" if node is not None else self.source
        raise DomainError(f"{where}: {message}")

    def unsupported(self, node: Node, what: str) -> NoReturn:
        self.fail(node, f"not supported: {what}")

    def symbol(self, node: Node, what: str) -> Symbol:
        if not isinstance(node, Symbol):
            self.fail(node, f"{what}: expected a name, not {short(node)}")
        return node

    def slist(self, node: Node, what: str) -> SList:
        if not isinstance(node, SList):
            self.fail(node, f"{what}: expected a parenthesised list, not {short(node)}")
        return node

    def typed_list(self, items: Iterable[Node], what: str) -> Iterator[tuple[Node, Node | None]]:
        """``a b - t c`` → (a, t), (b, t), (c, None): each item and the type node after its
        ``-`` (a name or ``(either ...)``), None when untyped."""
        pending: list[Node] = []
        items = list(items)
        index = 0
        while index < len(items):
            item = items[index]
            if isinstance(item, Symbol) and item == "-":
                if index + 1 >= len(items):
                    self.fail(item, f"{what}: '-' must be followed by a type")
                kind = items[index + 1]
                if not pending:
                    self.fail(item, f"{what}: '- {short(kind)}' has no names before it")
                for name in pending:
                    yield name, kind
                pending = []
                index += 2
                continue
            pending.append(item)
            index += 1
        for name in pending:
            yield name, None

    def type_expr(self, node: Node | None, types: Names, what: str, *, allow_either: bool = True) -> str:
        """A type node as obtea's type expression (``a|b`` for ``(either a b)``)."""
        if node is None:
            return ROOT_TYPE
        if isinstance(node, SList):
            if node.head != "either" or len(node) < 2:
                self.fail(node, f"{what}: a type is a name or (either t1 t2 ...), not {short(node)}")
            if not allow_either:
                self.unsupported(node, f"{what}: (either ...) here")
            members = [self.type_expr(self.symbol(part, what), types, what) for part in node[1:]]
            return "|".join(sorted(dict.fromkeys(members)))
        if node.key == ROOT_TYPE:
            return ROOT_TYPE
        return types.resolve(node, self, what)
