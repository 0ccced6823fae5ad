"""Consistency checks of a :class:`~obtea.domain.model.Domain`, with file and line in errors.

Readers (native, PDDL) build a domain, then call :func:`validate_domain`; grounding can then
assume every name is declared, every arity right and every argument well typed.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable

from ..errors import DomainError, abbreviate
from ..logic import Atom
from ..suggest import closest_names
from .locate import SourceLocator
from .model import ROOT_TYPE, ActionSchema, AtomTemplate, Domain, Parameter, type_names
from .syntax import is_variable


def validate_domain(domain: Domain, locator: SourceLocator | None = None, *, init_types: bool = True) -> None:
    """Raise :class:`DomainError` at the first inconsistency (unknown type, predicate or
    object, wrong arity, ill-typed argument, fluent condition in a forall effect, ...).

    ``init_types=False`` accepts initial atoms whose objects lie outside the predicate's
    parameter types, as PDDL planners do (the EAI VirtualHome problems have such atoms).
    """
    _Checker(domain, locator or SourceLocator(domain.source, None), init_types).run()


class _Checker:
    def __init__(self, domain: Domain, locator: SourceLocator, init_types: bool = True):
        self.domain = domain
        self.at = locator
        self.init_types = init_types

    def fail(self, message: str, *needles: str, after_line: int | None = None) -> None:
        raise DomainError(f"{self.at.where(*needles, after_line=after_line)}: {message}")

    def run(self) -> None:
        self.check_types()
        for obj, kind in self.domain.objects.items():
            if kind not in self.domain.types:
                self.fail(f"object {obj}: unknown type {kind!r}{self.hint(kind, self.domain.types)}", obj)
        for pred in self.domain.predicates.values():
            for param in pred.parameters:
                self.check_type_expr(param.type, f"predicate {pred.name}", pred.name)
            if pred.goal_types and len(pred.goal_types) != pred.arity:
                self.fail(f"predicate {pred.name}: {len(pred.goal_types)} goal types for "
                          f"{pred.arity} parameters", pred.name)
            for kind in pred.goal_types:
                self.check_type_expr(kind, f"predicate {pred.name} (goal types)", pred.name)
        static = set(self.domain.static_predicates())
        seen: set[str] = set()
        for schema in self.domain.actions:
            if schema.name in seen:
                self.fail(f"action {schema.name} is defined twice", schema.name)
            seen.add(schema.name)
            self.check_schema(schema, static)
        for text in self.domain.init:
            self.check_ground_atom(Atom.from_text(text), "init", text, types=self.init_types)
        for phrase, obj in self.domain.synonyms.items():
            if obj not in self.domain.objects:
                self.fail(f"synonym {phrase!r} names unknown object {obj!r}"
                          f"{self.hint(obj, self.domain.objects)}", phrase)
        for pred_name, phrases in self.domain.lexicon.items():
            if pred_name not in self.domain.predicates:
                self.fail(f"[lexicon.{pred_name}]: unknown predicate {pred_name!r}"
                          f"{self.hint(pred_name, self.domain.predicates)}", pred_name)
            for phrase in (*phrases.positive, *phrases.negative):
                self.check_phrase(pred_name, phrase)
        for phrase, obj in self.domain.related.items():
            if obj not in self.domain.objects:
                self.fail(f"related name {phrase!r} names unknown object {obj!r}"
                          f"{self.hint(obj, self.domain.objects)}", phrase)
        for declaration in self.domain.mutexes:
            for atom in declaration.atoms:
                self.check_atom_shape(atom, f"mutex group {declaration}", str(atom))
                for arg in atom.args:
                    if arg != "*" and not is_variable(arg) and arg not in self.domain.objects:
                        self.fail(f"mutex group {declaration}: unknown object {arg!r}", arg)

    def check_phrase(self, pred_name: str, phrase: str) -> None:
        """A lexicon phrase's ``{slot}``s name a parameter (by name or type) of its predicate,
        or give default objects of the domain (``{a=TubeLight|HallLight}``)."""
        predicate = self.domain.predicates[pred_name]
        for slot in re.findall(r"\{([^}]*)\}", phrase):
            key, _, defaults = slot.partition("=")
            key = key.strip()
            names = {p.name.lstrip("?") for p in predicate.parameters}
            kinds = {t for p in predicate.parameters for t in p.types}
            if key not in names and not any(self.domain.is_subtype(key, k) or self.domain.is_subtype(k, key)
                                            for k in kinds if key in self.domain.types):
                self.fail(f"[lexicon.{pred_name}] phrase {phrase!r}: slot {{{key}}} is no parameter "
                          f"of {predicate.signature()}", phrase)
            for obj in filter(None, (d.strip() for d in defaults.split("|"))):
                if obj not in self.domain.objects:
                    self.fail(f"[lexicon.{pred_name}] phrase {phrase!r}: unknown object {obj!r}"
                              f"{self.hint(obj, self.domain.objects)}", phrase)

    # -- types -----------------------------------------------------------------------------
    def check_types(self) -> None:
        types = self.domain.types
        if ROOT_TYPE not in types:
            types[ROOT_TYPE] = None
        for kind, parent in types.items():
            if parent is not None and parent not in types:
                self.fail(f"type {kind}: unknown parent type {parent!r}{self.hint(parent, types)}", kind)
            seen = {kind}
            current = parent
            while current is not None:
                if current in seen:
                    self.fail(f"type {kind}: the type hierarchy has a cycle through {current}", kind)
                seen.add(current)
                current = types.get(current)

    def check_type_expr(self, expr: str, what: str, *needles: str, after_line: int | None = None) -> None:
        members = type_names(expr)
        if not members:
            self.fail(f"{what}: empty type", *needles, after_line=after_line)
        for member in members:
            if member not in self.domain.types:
                self.fail(f"{what}: unknown type {member!r}{self.hint(member, self.domain.types)}",
                          member, *needles, after_line=after_line)

    def hint(self, name: str, candidates: Iterable[str]) -> str:
        found = closest_names(name, candidates)
        return f"; did you mean {', '.join(found)}?" if found else ""

    # -- schemas ---------------------------------------------------------------------------
    def check_schema(self, schema: ActionSchema, static: set[str]) -> None:
        line = self.at.line_of(schema.name)
        where = f"action {schema.name}"
        scope: dict[str, str] = {}
        for param in schema.parameters:
            self.check_param(param, scope, where, line)
        for lit in schema.pre:
            self.check_template(lit.atom, scope, f"{where}: precondition {lit}", line)
        for atom in (*schema.add, *schema.delete):
            self.check_template(atom, scope, f"{where}: effect {atom}", line)
        for left, right in schema.distinct:
            self.check_terms((left, right), scope, f"{where}: constraint {left} != {right}", line)
        if schema.label is not None:
            _, _, rest = schema.label.partition("(")
            for arg in rest.rstrip(")").split(","):
                arg = arg.strip()
                if is_variable(arg) and arg not in scope:
                    self.fail(f"{where}: label {schema.label} uses {arg}, which is not a parameter",
                              schema.label, after_line=line)
        for forall in schema.foralls:
            inner = dict(scope)
            for var in forall.variables:
                self.check_param(var, inner, f"{where}: forall", line)
            for lit in forall.condition:
                self.check_template(lit.atom, inner, f"{where}: forall condition {lit}", line)
                if lit.atom.predicate not in static and not schema.needs_translator:
                    self.fail(
                        f"{where}: the conditional effect depends on {lit.atom.predicate}, which "
                        "actions change; only static predicates and (in)equalities can be "
                        "flattened at grounding time", str(lit.atom), lit.atom.predicate, after_line=line)
            for atom in (*forall.add, *forall.delete):
                self.check_template(atom, inner, f"{where}: forall effect {atom}", line)
            for left, right in forall.distinct:
                self.check_terms((left, right), inner, f"{where}: forall constraint {left} != {right}", line)
        if not isinstance(schema.cost, (int, float)) or not _finite(schema.cost) or schema.cost < 0:
            self.fail(f"{where}: cost must be a number ≥ 0, not {abbreviate(repr(schema.cost))}", "cost",
                      after_line=line)

    def check_param(self, param: Parameter, scope: dict[str, str], where: str, line: int | None) -> None:
        if not is_variable(param.name):
            self.fail(f"{where}: parameter {param.name!r} must start with '?'", param.name, after_line=line)
        if param.name in scope:
            self.fail(f"{where}: parameter {param.name} is declared twice", param.name, after_line=line)
        self.check_type_expr(param.type, f"{where}: parameter {param.name}", param.name, after_line=line)
        scope[param.name] = param.type

    def check_terms(self, terms: Iterable[str], scope: dict[str, str], where: str, line: int | None,
                    context: str = "") -> None:
        for term in terms:
            if is_variable(term):
                if term not in scope:
                    self.fail(f"{where}: {term} is not a parameter in scope", context, term, after_line=line)
            elif term not in self.domain.objects:
                self.fail(f"{where}: unknown object {term!r}{self.hint(term, self.domain.objects)}",
                          context, term, after_line=line)

    def check_atom_shape(self, atom: AtomTemplate, where: str, needle: str, line: int | None = None) -> None:
        pred = self.domain.predicates.get(atom.predicate)
        if pred is None:
            self.fail(f"{where}: unknown predicate {atom.predicate!r}"
                      f"{self.hint(atom.predicate, self.domain.predicates)}", atom.predicate, needle,
                      after_line=line)
        if len(atom.args) != pred.arity:
            self.fail(f"{where}: {atom.predicate} takes {pred.arity} argument(s) ({pred.signature()}), "
                      f"not {len(atom.args)}", needle, atom.predicate, after_line=line)

    def check_template(self, atom: AtomTemplate, scope: dict[str, str], where: str, line: int | None) -> None:
        self.check_atom_shape(atom, where, str(atom), line)
        self.check_terms(atom.args, scope, where, line, str(atom))
        pred = self.domain.predicates[atom.predicate]
        for index, (arg, param) in enumerate(zip(atom.args, pred.parameters), start=1):
            kind = scope[arg] if is_variable(arg) else self.domain.objects[arg]
            if not self.domain.type_within(kind, param.type):
                self.fail(f"{where}: argument {index} ({arg}) is of type {kind} but {atom.predicate} "
                          f"expects type {param.type} there", str(atom), arg, atom.predicate, after_line=line)

    def check_ground_atom(self, atom: Atom, where: str, needle: str, types: bool = True) -> None:
        template = AtomTemplate(atom.predicate, atom.args)
        self.check_atom_shape(template, f"{where} atom {needle}", needle)
        pred = self.domain.predicates[atom.predicate]
        for index, (arg, param) in enumerate(zip(atom.args, pred.parameters), start=1):
            kind = self.domain.objects.get(arg)
            if kind is None:
                self.fail(f"{where} atom {needle}: unknown object {arg!r}{self.hint(arg, self.domain.objects)}",
                          needle, arg)
            if types and not self.domain.is_subtype(kind, param.type):
                self.fail(f"{where} atom {needle}: argument {index} ({arg}) is of type {kind} but "
                          f"{atom.predicate} expects type {param.type} there", needle, arg)


def check_ground_atoms(domain: Domain, texts: Iterable[str], where: str, source: str | None = None) -> None:
    """Raise :class:`DomainError` for the first atom text that is not a well-typed ground
    atom of the domain (``where`` names the list, e.g. ``init``; ``source`` the place the
    message starts with, ``where`` by default)."""
    checker = _Checker(domain, SourceLocator(source or where, None))
    for text in texts:
        checker.check_ground_atom(Atom.from_text(text), where, text)


def _finite(number: float) -> bool:
    """Whether ``number`` is a finite float (an integer of many digits is not)."""
    try:
        return math.isfinite(number)
    except OverflowError:  # an int too large for a float
        return False
