"""Typed first-order planning domains: types, objects, predicates, action schemas.

A :class:`Domain` is what a user writes (natively or in PDDL) and what the intent stage reads
to build its prompt and grammar; :mod:`obtea.domain.grounding` turns it into a ground
:class:`~obtea.strips.Task`.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass, field

ROOT_TYPE = "object"


@dataclass(frozen=True)
class Parameter:
    """A typed parameter ``?name - type`` of a predicate or an action schema."""

    name: str
    type: str = ROOT_TYPE


@dataclass(frozen=True)
class Predicate:
    """A condition predicate with typed parameters, e.g. ``On(obj - item, place - place)``."""

    name: str
    parameters: tuple[Parameter, ...] = ()
    description: str = ""

    @property
    def arity(self) -> int:
        return len(self.parameters)


@dataclass(frozen=True)
class AtomTemplate:
    """An atom over parameters and constants, e.g. ``On(?o, ?p)``: args starting with ``?``
    are parameters, others are object constants."""

    predicate: str
    args: tuple[str, ...] = ()


@dataclass(frozen=True)
class LiteralTemplate:
    atom: AtomTemplate
    positive: bool = True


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
    """A parameterised action: signed preconditions, add/delete effects, forall effects, cost."""

    name: str
    parameters: tuple[Parameter, ...] = ()
    pre: tuple[LiteralTemplate, ...] = ()
    add: tuple[AtomTemplate, ...] = ()
    delete: tuple[AtomTemplate, ...] = ()
    foralls: tuple[ForallEffect, ...] = ()
    cost: float = 1.0
    distinct: tuple[tuple[str, str], ...] = ()  # parameter pairs that must bind different objects


@dataclass
class Domain:
    """Types (each with its parent), objects with their type, predicates, action schemas.

    ``synonyms`` maps lower-case phrases people use ("air conditioner") to object names
    (``AC``); ``init`` is the default initial state as atom strings ``P(a,b)``.
    """

    name: str
    types: dict[str, str | None] = field(default_factory=lambda: {ROOT_TYPE: None})
    objects: dict[str, str] = field(default_factory=dict)
    predicates: dict[str, Predicate] = field(default_factory=dict)
    actions: list[ActionSchema] = field(default_factory=list)
    init: list[str] = field(default_factory=list)
    synonyms: dict[str, str] = field(default_factory=dict)
    source: str = "<domain>"

    def is_subtype(self, child: str, ancestor: str) -> bool:
        """True when ``child`` is ``ancestor`` or one of its descendants."""
        seen = set()
        current: str | None = child
        while current is not None and current not in seen:
            if current == ancestor:
                return True
            seen.add(current)
            current = self.types.get(current)
        return ancestor == ROOT_TYPE

    def objects_of_type(self, type_name: str) -> list[str]:
        """Objects whose type is ``type_name`` or a sub-type of it, in declaration order."""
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

    def predicate_names(self) -> list[str]:
        return list(self.predicates)

    def subtypes(self, type_name: str) -> Iterable[str]:
        return [t for t in self.types if self.is_subtype(t, type_name)]
