"""Reading a PDDL domain (and problem) into a :class:`~obtea.domain.model.Domain`.

Read: STRIPS, ``:typing`` (``either``, ``object`` declared as a type, parents never declared),
negative preconditions, equality, ``:action-costs`` (``(increase (total-cost) k)`` with a
number or a static function term), conditional and universal effects, and ADL conditions
(``or``, ``imply``, ``exists``, ``forall``) and ``:derived`` predicates, which Fast Downward's
translator grounds (:mod:`obtea.domain.pddl.fd_grounding`). Goals may use every connective
and quantifier (expanded over the objects). Names are case-insensitive everywhere; obtea keeps
the spelling of the first declaration. Constants may be used before they are declared (the
problem's objects declare them). Requirements are not enforced (as Fast Downward does);
anything that is not supported is refused by name and line: ``not supported: X``.

Costs follow the IPC: with ``(:metric minimize (total-cost))`` an action costs its increase
(0 without one); without a metric every action costs 1; ``maximize`` is refused. A domain
read without a problem is costed as if the metric were given when it declares ``total-cost``.
"""

from __future__ import annotations

import dataclasses
import logging
import re
from dataclasses import dataclass, field
from pathlib import Path

from ...errors import DomainError
from ...fileio import read_text_file
from ...suggest import closest_names
from ..locate import SourceLocator
from ..model import ROOT_TYPE, ActionSchema, Domain, MutexDeclaration, Parameter, Predicate
from ..syntax import parse_atom
from ..validation import validate_domain
from .formulas import FormulaReader, GoalReader, Scope
from .problem_reader import ProblemReader
from .scope import Names, Reader
from .sections import DOMAIN_SECTIONS, check_requirements, file_header, file_sections
from .sexpr import SList, Symbol, parse_sexpr, short

log = logging.getLogger(__name__)

_ACTION_KEYS = (":parameters", ":precondition", ":effect")
_MUTEX_COMMENT = re.compile(r";+\s*@?mutex:?\s+(.*)$", re.IGNORECASE | re.MULTILINE)


@dataclass
class PddlSource:
    """What Fast Downward's translator needs to ground a domain read from PDDL: the domain's
    s-expression, the constants the domain uses before any declaration (declared by the
    problem; name → type), the problem's name and whether it has a total-cost metric."""

    domain: SList
    late_constants: dict[str, str] = field(default_factory=dict)
    problem_name: str = "problem"
    metric: bool = False
    derived: dict[str, int] = field(default_factory=dict)  # derived predicate → line


def read_pddl(domain_path: str | Path, problem_path: str | Path | None = None) -> Domain:
    """Read a PDDL domain file and, optionally, a problem file (objects, init, goal)."""
    domain_text = _read(Path(domain_path))
    problem_text = None if problem_path is None else _read(Path(problem_path))
    return parse_pddl(domain_text, problem_text, str(domain_path),
                      None if problem_path is None else str(problem_path))


def parse_pddl(domain_text: str, problem_text: str | None = None,
               domain_source: str = "<domain>", problem_source: str | None = None) -> Domain:
    """Parse PDDL text; see the module documentation for what is supported."""
    builder = DomainReader(domain_source)
    domain = builder.read(parse_sexpr(domain_text, domain_source), domain_text)
    locator = SourceLocator(domain_source, domain_text)
    if problem_text is not None:
        source = problem_source or "<problem>"
        ProblemReader(source, builder).read(parse_sexpr(problem_text, source), domain)
    else:
        builder.finish(domain, metric=builder.declares_total_cost, late={})
    validate_domain(domain, locator, init_types=False)
    return domain


def parse_pddl_goal(text: str, domain: Domain, source: str = "--goal") -> object:
    """A goal written in PDDL syntax (``(and (at cup dining))``), case-insensitive, over the
    domain's objects; True / False when it is decided without any atom."""
    return GoalReader(domain, Reader(source)).goal(parse_sexpr(text, source))


def _read(path: Path) -> str:
    return read_text_file(path, "the PDDL file", DomainError)


class DomainReader(Reader):
    """Reads a domain file: types, constants, predicates, functions, actions, derived predicates."""

    def __init__(self, source: str):
        super().__init__(source)
        self.types = Names("type")
        self.objects = Names("constant")
        self.predicates = Names("predicate")
        self.functions = Names("function")
        self.actions = Names("action")
        self.arity: dict[str, int] = {}
        self.declares_total_cost = False
        self.formulas = FormulaReader(self, self.parameters)
        self.scope = Scope(self.predicates, self.objects, self.functions, self.arity)
        self.schema_costs: dict[str, tuple[float | None, object]] = {}  # action → (increase, cost function)
        self.complex: dict[str, str] = {}  # action → why only the translator grounds it

    def parameters(self, node, what: str, *, repeats: bool = False) -> list[Parameter]:
        """Typed variables; ``repeats`` accepts a name twice (a predicate's ``(in ?obj ?obj)``,
        whose names only carry the types)."""
        params = []
        seen: dict[str, int] = {}
        for var, kind in self.typed_list(self.slist(node, what), what):
            var = self.symbol(var, what)
            if not var.startswith("?") or len(var) == 1:
                self.fail(var, f"{what}: parameter {var} must be ?name")
            if var.key in seen and not repeats:
                self.fail(var, f"{what}: parameter {var} is declared twice")
            seen[var.key] = var.line
            params.append(Parameter(str(var), self.type_expr(kind, self.types, what)))
        return params

    def read(self, top: SList, text: str) -> Domain:
        name = file_header(self, top, "domain")
        types: dict[str, str | None] = {ROOT_TYPE: None}
        objects: dict[str, str] = {}
        predicates: dict[str, Predicate] = {}
        actions: list[SList] = []
        derived: list[SList] = []
        for section in file_sections(self, top, DOMAIN_SECTIONS, "domain"):
            head = section.head
            if head == ":requirements":
                check_requirements(self, section)
            elif head == ":types":
                self.read_types(section, types)
            elif head == ":constants":
                for const, kind in self.typed_list(section[1:], ":constants"):
                    const = self.symbol(const, ":constants")
                    objects[self.objects.declare(const, self)] = self.type_expr(kind, self.types, f"constant {const}",
                                                                               allow_either=False)
            elif head == ":predicates":
                for node in section[1:]:
                    node = self.slist(node, ":predicates")
                    pred = self.predicates.declare(self.symbol(node[0] if node else node, ":predicates"), self)
                    params = self.parameters(SList(node.line, node[1:]), f"predicate {pred}", repeats=True)
                    predicates[pred] = Predicate(pred, tuple(params))
                    self.arity[pred.lower()] = len(params)
            elif head == ":functions":
                self.read_functions(section)
            elif head == ":action":
                actions.append(section)
            else:
                derived.append(section)
        schemas = [self.action(node) for node in actions]
        source = PddlSource(top, derived={self.derived(node): node.line for node in derived})
        mutexes = [
            MutexDeclaration(tuple(parse_atom(part) for part in re.split(r"\s*\|\s*|\s+(?=[A-Za-z_][\w\-]*\()",
                                                                       line.strip()) if part))
            for line in _MUTEX_COMMENT.findall(text)
        ]
        return Domain(name=str(name), types=types, objects=objects, predicates=predicates, actions=schemas,
                      source=self.source, mutexes=mutexes, pddl=source, derived=dict(source.derived),
                      case_insensitive=True)

    def read_types(self, section: SList, types: dict[str, str | None]) -> None:
        pairs = list(self.typed_list(section[1:], ":types"))
        for kind, _ in pairs:
            kind = self.symbol(kind, ":types")
            if kind.key != ROOT_TYPE:
                self.types.declare(kind, self, twice_ok=True)
        for kind, parent in pairs:
            if parent is not None and isinstance(parent, SList):
                self.unsupported(parent, f"type {kind}: (either ...) as a parent type")
            if parent is not None and parent.key != ROOT_TYPE and parent not in self.types:
                self.types.declare(parent, self)  # a parent never declared is a type below object
                types[str(parent)] = ROOT_TYPE
            if kind.key == ROOT_TYPE:
                continue
            spelled = self.types.get(kind)
            types[spelled] = ROOT_TYPE if parent is None or parent.key == ROOT_TYPE else self.types.get(parent)

    def read_functions(self, section: SList) -> None:
        for node, kind in self.typed_list(section[1:], ":functions"):
            node = self.slist(node, ":functions")
            if kind is not None and (not isinstance(kind, Symbol) or kind.key != "number"):
                self.unsupported(kind, f"function type {short(kind)} (only number)")
            name = self.functions.declare(self.symbol(node[0] if node else node, ":functions"), self)
            params = self.parameters(SList(node.line, node[1:]), f"function {name}")
            self.arity[f"function {name.lower()}"] = len(params)
            if name.lower() == "total-cost":
                self.declares_total_cost = True

    def action(self, node: SList) -> ActionSchema:
        name = self.actions.declare(self.symbol(node[1] if len(node) > 1 else node, ":action"), self)
        what = f"action {name}"
        parts: dict[str, object] = {}
        index = 2
        while index < len(node):
            key = self.symbol(node[index], what)
            if key.key not in _ACTION_KEYS:
                hint = closest_names(key.key, _ACTION_KEYS)
                self.fail(key, f"{what}: unknown keyword {key}" + (f"; did you mean {', '.join(hint)}?" if hint else ""))
            if key.key in parts:
                self.fail(key, f"{what}: {key.key} is given twice")
            if index + 1 >= len(node):
                self.fail(key, f"{what}: {key.key} has no value")
            parts[key.key] = node[index + 1]
            index += 2
        params = self.parameters(parts.get(":parameters", SList(node.line)), what)
        scope = self.scope.inner(params)
        pre = self.formulas.condition(parts.get(":precondition"), scope, f"{what}: precondition")
        effects = self.formulas.effects(parts.get(":effect"), scope, f"{what}: effect")
        complex_node = pre.complex or effects.complex
        if complex_node is not None:
            self.complex[name] = f"{short(complex_node, 40)} (line {complex_node.line})"
        self.schema_costs[name] = (effects.cost, effects.cost_function)
        return ActionSchema(name=name, parameters=tuple(params), pre=tuple(pre.literals), add=tuple(effects.add),
                            delete=tuple(effects.delete), foralls=tuple(effects.foralls),
                            distinct=tuple(pre.distinct), cost_function=effects.cost_function,
                            needs_translator=self.complex.get(name, ""))

    def derived(self, node: SList) -> str:
        if len(node) != 3:
            self.fail(node, "(:derived (predicate ?x ...) condition) takes an atom and a condition")
        head = self.slist(node[1], ":derived")
        name = self.predicates.resolve(self.symbol(head[0] if head else head, ":derived"), self, ":derived")
        params = self.parameters(SList(head.line, head[1:]), f"derived predicate {name}")
        self.formulas.condition(node[2], self.scope.inner(params), f"derived predicate {name}")
        return name

    def finish(self, domain: Domain, *, metric: bool, late: dict[str, str]) -> None:
        """Costs under the metric (or unit costs), fluent conditional effects marked, and the
        constants used before their declaration resolved against ``late`` (the problem's
        objects)."""
        for key, symbol in self.scope.undeclared.items():
            if key not in late:
                hint = closest_names(symbol, list(domain.objects))
                self.fail(symbol, f"unknown constant {str(symbol)!r}" + (f"; did you mean {', '.join(hint)}?" if hint else ""))
        static = set(domain.static_predicates())
        schemas = []
        for schema in domain.actions:
            increase, function = self.schema_costs[schema.name]
            reason = schema.needs_translator
            fluent = next((lit for forall in schema.foralls for lit in forall.condition
                           if lit.atom.predicate not in static), None)
            if not reason and fluent is not None:
                reason = f"a conditional effect on the fluent {fluent}"
            derived = next((lit.atom.predicate for lit in schema.pre if lit.atom.predicate in domain.derived), None)
            if not reason and derived is not None:
                reason = f"the derived predicate {derived}"
            if metric:  # the increase, or 0 without one; a function's value is looked up when grounding
                cost = increase if increase is not None else 0.0
            else:
                cost, function = 1.0, None
            schemas.append(dataclasses.replace(schema, cost=cost, cost_function=function, needs_translator=reason))
        domain.actions = schemas
        domain.pddl.metric = metric
        domain.pddl.late_constants = {key: late[key] for key in self.scope.undeclared}
