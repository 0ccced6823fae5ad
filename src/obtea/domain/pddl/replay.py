"""Checking a plan against PDDL files by replaying it, the way VAL does.

The checker reads the domain and problem text itself (its own S-expression reader, not the
PDDL reader obtea plans with, so a reader bug cannot hide a wrong plan), then applies the
plan step by step from the initial state: every step must name an action of the domain with
objects of the right types, its precondition must hold, its effects are applied (conditional
and universal effects included, all conditions read in the state before the step, deletes
before adds); at the end the goal must hold. The plan's cost follows the IPC: with a
``(:metric minimize (total-cost))`` an action costs what its ``increase`` of ``total-cost``
says (a number or a function value from ``:init``; 0 without one), otherwise every action
costs 1.

Supported formulas: ``and``, ``or``, ``not``, ``imply``, ``exists``, ``forall``, ``=``.
Derived predicates and numeric fluents other than ``total-cost`` are refused by name.
"""

from __future__ import annotations

from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Union

from ...errors import ObteaError

SExpr = Union[str, list["SExpr"]]  # noqa: UP007 (a recursive alias: | cannot take the string)
Fact = tuple[str, ...]


class ReplayError(ObteaError):
    """The files cannot be replayed (malformed, or a construct the checker does not know)."""


@dataclass
class ReplayResult:
    """``valid`` when every step applies and the goal holds at the end; ``error`` says why not."""

    valid: bool
    cost: float
    steps: int
    error: str | None = None


def replay_files(domain_path: str | Path, problem_path: str | Path,
                 plan: Sequence[tuple[str, tuple[str, ...]]]) -> ReplayResult:
    """Replay ``plan`` (steps as ``(action, args)``) on the PDDL files."""
    texts = []
    for path in (domain_path, problem_path):
        try:
            texts.append(Path(path).read_text(encoding="utf-8", errors="replace"))
        except OSError as err:
            raise ReplayError(f"{path}: cannot read the file ({err.strerror})") from None
    return PddlWorld(texts[0], texts[1]).replay(plan)


def parse_sexpr(text: str) -> list[SExpr]:
    """The top-level S-expressions of PDDL text, names lower-cased, comments dropped."""
    tokens = []
    for line in text.splitlines():
        line = line.split(";", 1)[0].lower()
        tokens.extend(line.replace("(", " ( ").replace(")", " ) ").split())
    stack: list[list[SExpr]] = [[]]
    for token in tokens:
        if token == "(":
            stack.append([])
        elif token == ")":
            if len(stack) == 1:
                raise ReplayError("unbalanced ')'")
            done = stack.pop()
            stack[-1].append(done)
        else:
            stack[-1].append(token)
    if len(stack) != 1:
        raise ReplayError("unbalanced '('")
    return stack[0]


def _sections(define: SExpr) -> dict[str, list[SExpr]]:
    if not (isinstance(define, list) and define and define[0] == "define"):
        raise ReplayError("expected (define ...)")
    sections: dict[str, list[SExpr]] = {}
    for part in define[1:]:
        if isinstance(part, list) and part and isinstance(part[0], str):
            sections.setdefault(part[0], []).append(part)
    return sections


def _typed_list(items: Sequence[SExpr]) -> list[tuple[str, tuple[str, ...]]]:
    """``a b - t c - (either u v) d`` → ``[(a, (t,)), (b, (t,)), (c, (u, v)), (d, (object,))]``."""
    result: list[tuple[str, tuple[str, ...]]] = []
    pending: list[str] = []
    index = 0
    while index < len(items):
        item = items[index]
        if item == "-":
            kind = items[index + 1]
            kinds = tuple(kind[1:]) if isinstance(kind, list) else (kind,)
            result.extend((name, kinds) for name in pending)
            pending = []
            index += 2
            continue
        pending.append(item)  # type: ignore[arg-type]
        index += 1
    result.extend((name, ("object",)) for name in pending)
    return result


@dataclass
class _Action:
    name: str
    parameters: list[tuple[str, tuple[str, ...]]]
    precondition: SExpr | None
    effect: SExpr | None


@dataclass
class PddlWorld:
    """A domain and problem ready to replay plans on."""

    domain_text: str
    problem_text: str
    actions: dict[str, _Action] = field(init=False)

    def __post_init__(self) -> None:
        domain = _sections(parse_sexpr(self.domain_text)[0])
        problem = _sections(parse_sexpr(self.problem_text)[0])
        if ":derived" in domain:
            raise ReplayError("derived predicates are not replayed")
        self.parents: dict[str, set[str]] = {"object": set()}
        for section in domain.get(":types", []):
            for name, kinds in _typed_list(section[1:]):
                self.parents.setdefault(name, set()).update(kinds)
        self.type_of: dict[str, tuple[str, ...]] = {}
        for key, sections in ((":constants", domain), (":objects", problem)):
            for section in sections.get(key, []):
                self.type_of.update(_typed_list(section[1:]))
        self.actions = {}
        for section in domain.get(":action", []):
            fields = dict(zip(section[2::2], section[3::2]))
            self.actions[section[1]] = _Action(
                section[1], _typed_list(fields.get(":parameters", [])),
                fields.get(":precondition"), fields.get(":effect"))
        self.init: set[Fact] = set()
        self.values: dict[Fact, float] = {}
        for section in problem.get(":init", []):
            for fact in section[1:]:
                if isinstance(fact, list) and fact and fact[0] == "=":
                    self.values[tuple(self._flat(fact[1]))] = float(fact[2])
                elif isinstance(fact, list) and fact and fact[0] == "not":
                    continue  # closed world: a negative init fact says nothing new
                else:
                    self.init.add(tuple(self._flat(fact)))
        goals = problem.get(":goal", [])
        self.goal = goals[0][1] if goals else ["and"]
        metric = problem.get(":metric", [])
        self.total_cost = bool(metric) and metric[0][1] == "minimize" and metric[0][2] == ["total-cost"]
        if metric and not self.total_cost:
            raise ReplayError(f"metric {metric[0][1:]} is not replayed (only minimize total-cost)")

    @staticmethod
    def _flat(expr: SExpr) -> list[str]:
        if isinstance(expr, str):
            return [expr]
        if any(isinstance(part, list) for part in expr):
            raise ReplayError(f"expected a ground atom, got {expr}")
        return list(expr)  # type: ignore[arg-type]

    # -- types -----------------------------------------------------------------------------
    def _is_a(self, kind: str, wanted: Iterable[str]) -> bool:
        wanted = set(wanted)
        if "object" in wanted:
            return True
        seen, todo = set(), [kind]
        while todo:
            current = todo.pop()
            if current in wanted:
                return True
            if current not in seen:
                seen.add(current)
                todo.extend(self.parents.get(current, ()))
        return False

    def _has_type(self, obj: str, kinds: tuple[str, ...]) -> bool:
        own = self.type_of.get(obj)
        return own is not None and any(self._is_a(k, kinds) for k in own)

    def _objects(self, kinds: tuple[str, ...]) -> list[str]:
        return [obj for obj in self.type_of if self._has_type(obj, kinds)]

    # -- formulas --------------------------------------------------------------------------
    def holds(self, formula: SExpr | None, state: set[Fact], binding: dict[str, str]) -> bool:
        if formula is None or formula == [] or formula == ["and"]:
            return True
        if isinstance(formula, str):
            return (formula,) in state
        head, args = formula[0], formula[1:]
        if head == "and":
            return all(self.holds(part, state, binding) for part in args)
        if head == "or":
            return any(self.holds(part, state, binding) for part in args)
        if head == "not":
            return not self.holds(args[0], state, binding)
        if head == "imply":
            return not self.holds(args[0], state, binding) or self.holds(args[1], state, binding)
        if head in ("exists", "forall"):
            quantify = any if head == "exists" else all
            return quantify(self.holds(args[1], state, inner) for inner in self._bindings(args[0], binding))
        if head == "=":
            return self._term(args[0], binding) == self._term(args[1], binding)
        return (head, *(self._term(a, binding) for a in args)) in state

    def _term(self, term: SExpr, binding: dict[str, str]) -> str:
        if not isinstance(term, str):
            raise ReplayError(f"expected a term, got {term}")
        return binding.get(term, term)

    def _bindings(self, variables: Sequence[SExpr], outer: dict[str, str]):
        typed = _typed_list(variables)
        bindings = [dict(outer)]
        for name, kinds in typed:
            bindings = [{**b, name: obj} for b in bindings for obj in self._objects(kinds)]
        return bindings

    def false_part(self, formula: SExpr | None, state: set[Fact], binding: dict[str, str]) -> SExpr | None:
        """The first conjunct of ``formula`` that is false (the formula itself if not a conjunction)."""
        if isinstance(formula, list) and formula and formula[0] == "and":
            for part in formula[1:]:
                found = self.false_part(part, state, binding)
                if found is not None:
                    return found
            return None
        return None if self.holds(formula, state, binding) else formula

    # -- effects ---------------------------------------------------------------------------
    def effects(self, effect: SExpr | None, state: set[Fact], binding: dict[str, str],
                adds: set[Fact], deletes: set[Fact]) -> float:
        """Collect the effect's adds and deletes in ``state``; return the total-cost increase."""
        if effect is None or effect == [] or isinstance(effect, str):
            return 0.0
        head, args = effect[0], effect[1:]
        if head == "and":
            return sum(self.effects(part, state, binding, adds, deletes) for part in args)
        if head == "forall":
            return sum(self.effects(args[1], state, inner, adds, deletes) for inner in self._bindings(args[0], binding))
        if head == "when":
            return self.effects(args[1], state, binding, adds, deletes) if self.holds(args[0], state, binding) else 0.0
        if head == "not":
            deletes.add(self._ground(args[0], binding))
            return 0.0
        if head == "increase":
            if args[0] != ["total-cost"]:
                raise ReplayError(f"numeric fluent {args[0]} is not replayed (only total-cost)")
            amount = args[1]
            if isinstance(amount, str):
                return float(amount)
            key = tuple(self._term(a, binding) for a in amount)
            if key not in self.values:
                raise ReplayError(f"no value for {' '.join(key)} in :init")
            return self.values[key]
        if head in ("decrease", "assign", "scale-up", "scale-down"):
            raise ReplayError(f"numeric effect {head} is not replayed")
        adds.add(self._ground(effect, binding))
        return 0.0

    def _ground(self, atom: SExpr, binding: dict[str, str]) -> Fact:
        if isinstance(atom, str):
            return (atom,)
        return (atom[0], *(self._term(a, binding) for a in atom[1:]))  # type: ignore[list-item]

    # -- the replay ------------------------------------------------------------------------
    def replay(self, plan: Sequence[tuple[str, tuple[str, ...]]]) -> ReplayResult:
        state = set(self.init)
        cost = 0.0
        for number, (name, args) in enumerate(plan, 1):
            shown = f"step {number} ({' '.join([name, *args])})"
            action = self.actions.get(name.lower())
            if action is None:
                return ReplayResult(False, cost, number - 1, f"{shown}: the domain has no action {name}")
            if len(args) != len(action.parameters):
                return ReplayResult(False, cost, number - 1,
                                    f"{shown}: {name} takes {len(action.parameters)} argument(s)")
            binding = {}
            for value, (param, kinds) in zip(args, action.parameters):
                value = value.lower()
                if not self._has_type(value, kinds):
                    return ReplayResult(False, cost, number - 1,
                                        f"{shown}: {value} is not an object of type {' or '.join(kinds)}")
                binding[param] = value
            failed = self.false_part(action.precondition, state, binding)
            if failed is not None:
                return ReplayResult(False, cost, number - 1, f"{shown}: precondition {_show(failed, binding)} is false")
            adds: set[Fact] = set()
            deletes: set[Fact] = set()
            increase = self.effects(action.effect, state, binding, adds, deletes)
            state = (state - deletes) | adds
            cost += increase if self.total_cost else 1.0
        failed = self.false_part(self.goal, state, {})
        if failed is not None:
            return ReplayResult(False, cost, len(plan), f"after the plan the goal {_show(failed)} is false")
        return ReplayResult(True, cost, len(plan))


def _show(expr: SExpr, binding: dict[str, str] | None = None) -> str:
    """PDDL text of an expression, with the bound variables replaced by their objects."""
    if isinstance(expr, str):
        return (binding or {}).get(expr, expr)
    return "(" + " ".join(_show(part, binding) for part in expr) + ")"
