"""PDDL conditions, effects and goals, read from s-expressions into obtea's model.

* Preconditions: a conjunction of literals and inequalities becomes ``pre`` / ``distinct``;
  anything richer (``or``, ``imply``, ``exists``, ``forall``, ``=``) is checked name by name
  and marked as needing Fast Downward's translator, which normalises ADL when grounding.
* Effects: literals, ``forall`` / ``when`` (flattened into :class:`ForallEffect`), and the one
  ``(increase (total-cost) k)`` with a number or a static function term as ``k``.
* Goals are ground: quantifiers are expanded over the problem's objects, equalities decided.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field

from ...logic import And, Atom, Formula, Not, Or
from ..model import ROOT_TYPE, AtomTemplate, Domain, ForallEffect, LiteralTemplate, Parameter
from .scope import Names, Reader
from .sexpr import Node, SList, Symbol, short

MAX_GOAL_NODES = 100_000  # a quantified goal expanded beyond this is refused
_NUMERIC = {"<", "<=", ">", ">=", "+", "-", "*", "/"}
_NUMERIC_EFFECTS = {"increase", "decrease", "assign", "scale-up", "scale-down"}


@dataclass
class Scope:
    """What a formula of an action may mention: its variables (key → parameter) and the
    domain's names; constants used before any declaration are collected in ``undeclared``."""

    predicates: Names
    objects: Names
    functions: Names
    arity: dict[str, int]
    variables: dict[str, Parameter] = field(default_factory=dict)
    undeclared: dict[str, Symbol] = field(default_factory=dict)

    def inner(self, params: list[Parameter]) -> Scope:
        return Scope(self.predicates, self.objects, self.functions, self.arity,
                     {**self.variables, **{p.name.lower(): p for p in params}}, self.undeclared)


@dataclass
class Condition:
    """A read precondition: its literals and inequalities when it is a plain conjunction;
    ``complex`` is the first construct that is not (then only the translator grounds it)."""

    literals: list[LiteralTemplate] = field(default_factory=list)
    distinct: list[tuple[str, str]] = field(default_factory=list)
    complex: Node | None = None


@dataclass
class Effects:
    """A read effect: plain add/delete atoms, flattened forall/when effects, the cost."""

    add: list[AtomTemplate] = field(default_factory=list)
    delete: list[AtomTemplate] = field(default_factory=list)
    foralls: list[ForallEffect] = field(default_factory=list)
    cost: float | None = None
    cost_function: AtomTemplate | None = None
    cost_node: Node | None = None
    complex: Node | None = None  # a conditional effect whose condition is not a literal conjunction


class FormulaReader:
    """Reads the formulas of one file; ``reader`` locates the errors."""

    def __init__(self, reader: Reader, parameters: Callable[[Node, str], list[Parameter]]):
        self.reader = reader
        self.parameters = parameters  # a typed variable list node → its parameters

    # -- terms and atoms -------------------------------------------------------------------
    def term(self, node: Node, scope: Scope, what: str) -> str:
        name = self.reader.symbol(node, what)
        if name.startswith("?"):
            found = scope.variables.get(name.key)
            if found is None:
                self.reader.fail(name, f"{what}: {name} is not a parameter in scope")
            return found.name
        spelled = scope.objects.get(name)
        if spelled is None:
            scope.undeclared.setdefault(name.key, name)
            return str(name)
        return spelled

    def atom(self, node: SList, scope: Scope, what: str) -> AtomTemplate:
        head = self.reader.symbol(node[0], what) if node else self.reader.fail(node, f"{what}: empty ()")
        predicate = scope.predicates.resolve(head, self.reader, what)
        args = tuple(self.term(arg, scope, what) for arg in node[1:])
        expected = scope.arity[predicate.lower()]
        if len(args) != expected:
            self.reader.fail(node, f"{what}: {predicate} takes {expected} argument(s), not {len(args)} "
                             f"in {short(node)}")
        return AtomTemplate(predicate, args)

    # -- conditions ------------------------------------------------------------------------
    def condition(self, node: Node | None, scope: Scope, what: str) -> Condition:
        result = Condition()
        if node is not None:
            self._condition(node, scope, what, result, top=True)
        return result

    def _condition(self, node: Node, scope: Scope, what: str, out: Condition, top: bool) -> None:
        node = self.reader.slist(node, what)
        head = node.head
        if not node:
            return  # () is the empty condition
        if head == "and":
            for part in node[1:]:
                self._condition(part, scope, what, out, top)
            return
        if head == "not":
            if len(node) != 2:
                self.reader.fail(node, f"{what}: (not ...) takes one formula")
            inner = self.reader.slist(node[1], what)
            if inner.head == "=" and top:
                left, right = self.equality(inner, scope, what)
                out.distinct.append((left, right))
            elif inner.head not in _CONNECTIVES and inner.head != "=" and top:
                out.literals.append(LiteralTemplate(self.atom(inner, scope, what), False))
            else:
                self._complex(inner, scope, what, out)
            return
        if head in _CONNECTIVES or head == "=":
            self._complex(node, scope, what, out)
            return
        if head in _NUMERIC:
            self.reader.unsupported(node, f"{what}: numeric condition {short(node)}")
        literal = LiteralTemplate(self.atom(node, scope, what), True)
        if top:
            out.literals.append(literal)

    def _complex(self, node: SList, scope: Scope, what: str, out: Condition) -> None:
        """Check an ADL construct's names; remember the first one for the reason."""
        if out.complex is None:
            out.complex = node
        head = node.head
        if head in ("and", "or"):
            for part in node[1:]:
                self._condition(part, scope, what, out, top=False)
        elif head == "not":
            if len(node) != 2:
                self.reader.fail(node, f"{what}: (not ...) takes one formula")
            self._condition(node[1], scope, what, out, top=False)
        elif head == "imply":
            if len(node) != 3:
                self.reader.fail(node, f"{what}: (imply A B) takes two formulas")
            self._condition(node[1], scope, what, out, top=False)
            self._condition(node[2], scope, what, out, top=False)
        elif head in ("exists", "forall"):
            if len(node) != 3:
                self.reader.fail(node, f"{what}: ({head} (?v - type) formula) takes variables and a formula")
            inner = scope.inner(self.parameters(node[1], f"{what}: {head}"))
            self._condition(node[2], inner, what, out, top=False)
        elif head == "=":
            self.equality(node, scope, what)
        else:
            self._condition(node, scope, what, out, top=False)

    def equality(self, node: SList, scope: Scope, what: str) -> tuple[str, str]:
        if len(node) != 3 or any(isinstance(part, SList) for part in node[1:]):
            self.reader.unsupported(node, f"{what}: numeric comparison {short(node)}")
        return self.term(node[1], scope, what), self.term(node[2], scope, what)

    # -- effects ---------------------------------------------------------------------------
    def effects(self, node: Node | None, scope: Scope, what: str) -> Effects:
        out = Effects()
        if node is not None:
            self._effect(node, scope, what, out, (), (), ())
        return out

    def _effect(self, node: Node, scope: Scope, what: str, out: Effects,
                variables: tuple[Parameter, ...], condition: tuple, distinct: tuple) -> None:
        node = self.reader.slist(node, what)
        if not node:
            return
        head = node.head
        nested = bool(variables or condition or distinct)
        if head == "and":
            for part in node[1:]:
                self._effect(part, scope, what, out, variables, condition, distinct)
        elif head == "forall":
            if len(node) != 3:
                self.reader.fail(node, f"{what}: (forall (?v - type) effect) takes variables and an effect")
            params = self.parameters(node[1], f"{what}: forall")
            self._effect(node[2], scope.inner(params), what, out, variables + tuple(params), condition, distinct)
        elif head == "when":
            if len(node) != 3:
                self.reader.fail(node, f"{what}: (when condition effect) takes a condition and an effect")
            read = self.condition(node[1], scope, f"{what}: effect condition")
            if read.complex is not None and out.complex is None:
                out.complex = read.complex
            self._effect(node[2], scope, what, out, variables, condition + tuple(read.literals),
                         distinct + tuple(read.distinct))
        elif head in _NUMERIC_EFFECTS:
            if nested:
                self.reader.unsupported(node, f"{what}: a cost inside a conditional effect")
            self.cost(node, scope, what, out)
        elif head == "not":
            if len(node) != 2:
                self.reader.fail(node, f"{what}: (not ...) takes one atom")
            atom = self.atom(self.reader.slist(node[1], what), scope, what)
            self._add(out, nested, variables, condition, distinct, delete=atom)
        elif head in _CONNECTIVES:
            self.reader.unsupported(node, f"{what}: '{head}' in an effect")
        else:
            self._add(out, nested, variables, condition, distinct, add=self.atom(node, scope, what))

    @staticmethod
    def _add(out: Effects, nested: bool, variables: tuple, condition: tuple, distinct: tuple,
             add: AtomTemplate | None = None, delete: AtomTemplate | None = None) -> None:
        if not nested:
            (out.add if add is not None else out.delete).append(add or delete)
            return
        effect = ForallEffect(tuple(variables), tuple(condition), (add,) if add else (), (delete,) if delete else (),
                              tuple(distinct))
        out.foralls.append(effect)

    def cost(self, node: SList, scope: Scope, what: str, out: Effects) -> None:
        target = node[1] if len(node) == 3 else None
        if not (node.head == "increase" and isinstance(target, SList) and target.head == "total-cost"
                and len(target) == 1):
            self.reader.unsupported(node, f"{what}: numeric effect {short(node)} (only (increase (total-cost) k))")
        if out.cost_node is not None:
            self.reader.fail(node, f"{what}: increases total-cost more than once (also line {out.cost_node.line})")
        out.cost_node = node
        amount = node[2]
        if isinstance(amount, Symbol):
            try:
                value = float(amount)
            except ValueError:
                self.reader.fail(amount, f"{what}: the cost {amount} is not a number or a function term")
            if not 0 <= value < float("inf"):
                self.reader.fail(amount, f"{what}: cost {amount} must be a finite number >= 0")
            out.cost = value
            return
        function = self.reader.symbol(amount[0], what) if amount else self.reader.fail(amount, f"{what}: empty cost")
        if function.key in _NUMERIC:
            self.reader.unsupported(amount, f"{what}: arithmetic in a cost {short(amount)}")
        name = scope.functions.resolve(function, self.reader, what)
        args = tuple(self.term(arg, scope, what) for arg in amount[1:])
        if len(args) != scope.arity[f"function {name.lower()}"]:
            self.reader.fail(amount, f"{what}: function {name} takes {scope.arity[f'function {name.lower()}']} "
                             f"argument(s), not {len(args)}")
        out.cost_function = AtomTemplate(name, args)


_CONNECTIVES = {"and", "or", "not", "imply", "exists", "forall", "when"}


class GoalReader:
    """Ground goals over a domain's objects: quantifiers expanded, equalities decided."""

    def __init__(self, domain: Domain, reader: Reader):
        self.domain = domain
        self.reader = reader
        self.predicates = {name.lower(): name for name in domain.predicates}
        self.objects = {name.lower(): name for name in domain.objects}
        self.nodes = 0

    def goal(self, node: Node) -> Formula | bool:
        """The goal formula, or True / False when it is decided without any atom."""
        return self._goal(self.reader.slist(node, "goal"), {})

    def _goal(self, node: Node, binding: dict[str, str]) -> Formula | bool:
        self.nodes += 1
        if self.nodes > MAX_GOAL_NODES:
            self.reader.fail(node, f"goal: more than {MAX_GOAL_NODES} parts once its quantifiers are expanded")
        node = self.reader.slist(node, "goal")
        head = node.head
        if not node or head == "and":
            return conjoin([self._goal(part, binding) for part in node[1:]])
        if head == "or":
            return disjoin([self._goal(part, binding) for part in node[1:]])
        if head == "not":
            if len(node) != 2:
                self.reader.fail(node, "goal: (not ...) takes one formula")
            inner = self._goal(node[1], binding)
            return (not inner) if isinstance(inner, bool) else Not(inner)
        if head == "imply":
            if len(node) != 3:
                self.reader.fail(node, "goal: (imply A B) takes two formulas")
            premise = self._goal(node[1], binding)
            negated = (not premise) if isinstance(premise, bool) else Not(premise)
            return disjoin([negated, self._goal(node[2], binding)])
        if head in ("exists", "forall"):
            if len(node) != 3:
                self.reader.fail(node, f"goal: ({head} (?v - type) formula) takes variables and a formula")
            bindings = [dict(binding)]
            for var, kind in self.reader.typed_list(self.reader.slist(node[1], "goal"), "goal"):
                var = self.reader.symbol(var, "goal")
                type_expr = self._type(kind)
                values = self.domain.objects_of_type(type_expr)
                bindings = [{**b, var.key: value} for b in bindings for value in values]
                if len(bindings) > MAX_GOAL_NODES:
                    self.reader.fail(node, f"goal: {head} over more than {MAX_GOAL_NODES} bindings")
            parts = [self._goal(node[2], b) for b in bindings]
            return disjoin(parts) if head == "exists" else conjoin(parts)
        if head == "=":
            if len(node) != 3:
                self.reader.fail(node, "goal: (= a b) takes two terms")
            return self._term(node[1], binding) == self._term(node[2], binding)
        if head in _NUMERIC:
            self.reader.unsupported(node, f"goal: numeric condition {short(node)}")
        if head in _CONNECTIVES:
            self.reader.unsupported(node, f"goal: '{head}'")
        return self._atom(node, binding)

    def _type(self, node: Node | None) -> str:
        if node is None:
            return ROOT_TYPE
        name = self.reader.symbol(node, "goal: type")
        types = {t.lower(): t for t in self.domain.types}
        if name.key not in types:
            self.reader.fail(name, f"goal: unknown type {str(name)!r}")
        return types[name.key]

    def _term(self, node: Node, binding: dict[str, str]) -> str:
        name = self.reader.symbol(node, "goal")
        if name.startswith("?"):
            if name.key not in binding:
                self.reader.fail(name, f"goal: {name} is not bound by a quantifier")
            return binding[name.key]
        return self.objects.get(name.key, str(name))

    def _atom(self, node: SList, binding: dict[str, str]) -> Atom:
        head = self.reader.symbol(node[0], "goal")
        return Atom(self.predicates.get(head.key, str(head)), tuple(self._term(arg, binding) for arg in node[1:]))


def conjoin(parts: list[Formula | bool]) -> Formula | bool:
    """The conjunction of formulas and truth values, simplified (True when empty)."""
    if any(part is False for part in parts):
        return False
    kept = [part for part in parts if part is not True]
    return True if not kept else kept[0] if len(kept) == 1 else And(tuple(kept))


def disjoin(parts: list[Formula | bool]) -> Formula | bool:
    """The disjunction of formulas and truth values, simplified (False when empty)."""
    if any(part is True for part in parts):
        return True
    kept = [part for part in parts if part is not False]
    return False if not kept else kept[0] if len(kept) == 1 else Or(tuple(kept))
