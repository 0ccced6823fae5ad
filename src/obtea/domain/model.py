"""Typed first-order planning domains: types, objects, predicates, action schemas.

A :class:`Domain` is what a user writes (natively or in PDDL) and what the intent stage reads
to build its prompt and grammar; :mod:`obtea.domain.grounding` turns it into a ground
:class:`~obtea.strips.Task`.

A parameter's type is a type name or a union of type names written ``a|b`` (PDDL's
``(either a b)``); an object belongs to a type when its declared type is that type or one of
its descendants.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field

from ..logic import Formula

ROOT_TYPE = "object"


def type_names(type_expr: str) -> tuple[str, ...]:
    """The member types of a type expression: ``"item|hand"`` → ``("item", "hand")``."""
    return tuple(part.strip() for part in type_expr.split("|") if part.strip())


@dataclass(frozen=True)
class Parameter:
    """A typed parameter ``?name - type`` of a predicate or an action schema (``type`` may be
    a union ``a|b``)."""

    name: str
    type: str = ROOT_TYPE

    @property
    def types(self) -> tuple[str, ...]:
        return type_names(self.type)

    def __str__(self) -> str:
        return f"?{self.name.lstrip('?')} - {self.type}"


@dataclass(frozen=True)
class Predicate:
    """A condition predicate with typed parameters, e.g. ``On(obj - item, place - place)``.

    ``goal_types`` optionally narrows, per parameter, the objects a goal usefully mentions
    (what a prompt lists): ``Exists`` is declared over every item, but only the makable items
    can ever change, so its goal type is ``makable``. Empty means the declared types.
    """

    name: str
    parameters: tuple[Parameter, ...] = ()
    description: str = ""
    goal_types: tuple[str, ...] = ()

    @property
    def arity(self) -> int:
        return len(self.parameters)

    def signature(self) -> str:
        """``On(?o - item, ?p - place)``."""
        if not self.parameters:
            return self.name
        return f"{self.name}({', '.join(str(p) for p in self.parameters)})"


@dataclass(frozen=True)
class AtomTemplate:
    """An atom over parameters and constants, e.g. ``On(?o, ?p)``: args starting with ``?``
    are parameters, others are object constants."""

    predicate: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return f"{self.predicate}({','.join(self.args)})" if self.args else self.predicate


@dataclass(frozen=True)
class LiteralTemplate:
    atom: AtomTemplate
    positive: bool = True

    def __str__(self) -> str:
        return str(self.atom) if self.positive else f"~{self.atom}"


@dataclass(frozen=True)
class ForallEffect:
    """``forall ?v - type [when cond]: add/del atom`` — e.g. MoveTo(x) deleting RobotNear(y)
    for every other y. ``condition`` may only use static predicates and (in)equalities, so
    grounding can flatten it."""

    variables: tuple[Parameter, ...]
    condition: tuple[LiteralTemplate, ...]
    add: tuple[AtomTemplate, ...] = ()
    delete: tuple[AtomTemplate, ...] = ()
    distinct: tuple[tuple[str, str], ...] = ()  # pairs of terms that must differ


@dataclass(frozen=True)
class ActionSchema:
    """A parameterised action: signed preconditions, add/delete effects, forall effects, cost.

    ``label`` is the template of the ground actions' names, e.g. ``Turn(?a,On)`` for a schema
    ``TurnOn(?a)``; several schemas may share one label family (the café's ``MoveTo`` over
    items and over places). Without a label a ground action is named ``name(arg,...)``.
    """

    name: str
    parameters: tuple[Parameter, ...] = ()
    pre: tuple[LiteralTemplate, ...] = ()
    add: tuple[AtomTemplate, ...] = ()
    delete: tuple[AtomTemplate, ...] = ()
    foralls: tuple[ForallEffect, ...] = ()
    cost: float = 1.0
    distinct: tuple[tuple[str, str], ...] = ()  # parameter pairs that must bind different objects
    label: str | None = None
    description: str = ""
    cost_function: AtomTemplate | None = None  # a static function term whose value is the cost
    needs_translator: str = ""  # why only Fast Downward's translator grounds it (an ADL construct)

    @property
    def family(self) -> str:
        """The name ground actions are printed with, before the parenthesis (``MoveTo``)."""
        return (self.label or self.name).partition("(")[0]

    def ground_name(self, binding: Mapping[str, str]) -> str:
        """The name of the ground action for a parameter binding (``?x`` → object)."""
        if self.label is None:
            args = [binding[p.name] for p in self.parameters]
            return f"{self.name}({','.join(args)})" if args else self.name
        family, paren, rest = self.label.partition("(")
        if not paren:
            return family
        args = [binding.get(arg.strip(), arg.strip()) for arg in rest.rstrip(")").split(",") if arg.strip()]
        return f"{family}({','.join(args)})"


@dataclass(frozen=True)
class MutexDeclaration:
    """A declared mutex group pattern: atom templates whose ``*`` positions vary inside one
    group and whose ``?v`` variables make one group per binding — ``["Holding(?o)",
    "On(?o,*)"]`` says an object is held or on one place, never two of these."""

    atoms: tuple[AtomTemplate, ...]

    def __str__(self) -> str:
        return " | ".join(str(a) for a in self.atoms)


@dataclass(frozen=True)
class PredicatePhrases:
    """How people say a predicate (the intent lexicon): phrases that ask for it and phrases
    that ask for its negation, with ``{slot}`` arguments (a parameter name or type, e.g.
    ``"bring {item} to {place}"``; docs/DOMAINS.md gives the phrase syntax)."""

    positive: tuple[str, ...] = ()
    negative: tuple[str, ...] = ()


@dataclass
class Domain:
    """Types (each with its parent), objects with their type, predicates, action schemas.

    ``synonyms`` maps lower-case phrases people use ("air conditioner") to object names
    (``AC``); ``lexicon`` the phrases of each predicate (:class:`PredicatePhrases`);
    ``related`` maps names of things the domain does *not* have ("cappuccino") to the closest
    object it has (``Coffee``), so the intent stage can say so; ``init`` is the default
    initial state as atom strings ``P(a,b)``; ``goal`` a default goal (a PDDL problem's);
    ``mutexes`` declared mutex groups, and with ``infer_mutexes`` false the only ones (no
    inference). ``negations`` maps a predicate to the predicate of its explicit negation (the
    paper's reference writes ``Not On(a,b)`` as an atom of its own): a goal literal
    ``~On(a,b)`` then means ``NotOn(a,b)``.
    """

    name: str
    types: dict[str, str | None] = field(default_factory=lambda: {ROOT_TYPE: None})
    objects: dict[str, str] = field(default_factory=dict)
    predicates: dict[str, Predicate] = field(default_factory=dict)
    actions: list[ActionSchema] = field(default_factory=list)
    init: list[str] = field(default_factory=list)
    synonyms: dict[str, str] = field(default_factory=dict)
    lexicon: dict[str, PredicatePhrases] = field(default_factory=dict)
    related: dict[str, str] = field(default_factory=dict)
    source: str = "<domain>"
    goal: Formula | None = None
    mutexes: list[MutexDeclaration] = field(default_factory=list)
    description: str = ""
    negations: dict[str, str] = field(default_factory=dict)
    infer_mutexes: bool = True
    functions: dict[str, float] = field(default_factory=dict)
    derived: dict[str, int] = field(default_factory=dict)
    pddl: object | None = None
    case_insensitive: bool = False

    def function_value(self, function: AtomTemplate, binding: Mapping[str, str]) -> float | None:
        """The value of a function term for a parameter binding (``travel-slow(?f1,?f2)`` →
        ``functions["travel-slow(n0,n1)"]``), None when ``:init`` gives none; integral
        values as ints."""
        lowered = {key.lower(): value for key, value in binding.items()}
        args = [lowered.get(a.lower(), a) for a in function.args]
        value = self.functions.get(f"{function.predicate}({','.join(args)})" if args else function.predicate)
        if value is None:
            return None
        return int(value) if float(value).is_integer() else value

    def is_subtype(self, child: str, ancestor: str) -> bool:
        """True when ``child`` is ``ancestor`` or one of its descendants (``ancestor`` may be
        a union ``a|b``)."""
        targets = set(type_names(ancestor))
        if ROOT_TYPE in targets:
            return True
        seen = set()
        current: str | None = child
        while current is not None and current not in seen:
            if current in targets:
                return True
            seen.add(current)
            current = self.types.get(current)
        return False

    def type_within(self, narrow: str, wide: str) -> bool:
        """True when every member type of ``narrow`` lies within ``wide`` (both may be unions)."""
        return all(self.is_subtype(member, wide) for member in type_names(narrow))

    def objects_of_type(self, type_name: str) -> list[str]:
        """Objects whose type is ``type_name`` or a sub-type of it (``type_name`` may be a
        union ``a|b``), in declaration order."""
        return [obj for obj, kind in self.objects.items() if self.is_subtype(kind, type_name)]

    def objects_by_type(self) -> dict[str, list[str]]:
        """Objects grouped by their declared (most specific) type, in declaration order."""
        groups: dict[str, list[str]] = {}
        for obj, kind in self.objects.items():
            groups.setdefault(kind, []).append(obj)
        return groups

    def parameter_domains(self, predicate: str) -> list[list[str]]:
        """For each parameter of ``predicate``, the objects it accepts."""
        return [self.objects_of_type(p.type) for p in self.predicates[predicate].parameters]

    def goal_domains(self, predicate: str) -> list[list[str]]:
        """For each parameter of ``predicate``, the objects a goal usefully mentions (the
        predicate's ``goal_types`` where given, else its declared types) — what a prompt lists."""
        pred = self.predicates[predicate]
        kinds = pred.goal_types or tuple(p.type for p in pred.parameters)
        return [self.objects_of_type(kind) for kind in kinds]

    def predicate_names(self) -> list[str]:
        return list(self.predicates)

    def subtypes(self, type_name: str) -> Iterable[str]:
        return [t for t in self.types if self.is_subtype(t, type_name)]

    def static_predicates(self) -> list[str]:
        """Predicates no action changes: their atoms are fixed by the initial state (derived
        predicates are never static: their rules follow the state)."""
        changed = set(self.derived)
        for schema in self.actions:
            changed.update(a.predicate for a in (*schema.add, *schema.delete))
            for forall in schema.foralls:
                changed.update(a.predicate for a in (*forall.add, *forall.delete))
        return [name for name in self.predicates if name not in changed]

    def fluent_predicates(self) -> list[str]:
        """Predicates some action changes (the ones a goal is about)."""
        static = set(self.static_predicates())
        return [name for name in self.predicates if name not in static]
