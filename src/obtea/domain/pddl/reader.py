"""Reading a PDDL domain (and problem) into a :class:`~obtea.domain.model.Domain`.

Supported: STRIPS, ``:typing`` (with ``either``), ``:negative-preconditions``, ``:equality``
(``(not (= ?x ?y))`` in preconditions and conditions), ``:conditional-effects`` and
``forall`` effects whose conditions use only static predicates and inequalities (grounding
flattens them), ``:action-costs`` with ``(increase (total-cost) k)``, and goals built with
``and``/``or``/``not``. Anything else is refused with the file, the line and the construct.

The ``pddl`` package parses; its syntax errors carry line and column. Semantic errors (an
unknown type, predicate or object) come from it or from :func:`validate_domain` and are
located by searching the source text. PDDL names are case-insensitive; obtea keeps the
spelling of the declarations.
"""

from __future__ import annotations

import re
import sys
from pathlib import Path
from typing import Any

from lark.exceptions import LarkError, UnexpectedCharacters, UnexpectedEOF, UnexpectedInput, UnexpectedToken

from ...errors import DomainError
from ...fileio import read_text_file
from ...logic import And as GoalAnd
from ...logic import Atom, Formula
from ...logic import Not as GoalNot
from ...logic import Or as GoalOr
from ..locate import SourceLocator
from ..model import (
    ROOT_TYPE,
    ActionSchema,
    AtomTemplate,
    Domain,
    ForallEffect,
    LiteralTemplate,
    MutexDeclaration,
    Parameter,
    Predicate,
)
from ..syntax import parse_atom
from ..validation import validate_domain

# The construct that needs a requirement, to find the line of a missing-requirement error.
_REQUIREMENT_CONSTRUCTS = {
    ":disjunctive-preconditions": "or", ":negative-preconditions": "not", ":equality": "=",
    ":conditional-effects": "when", ":universal-preconditions": "forall",
    ":existential-preconditions": "exists", ":typing": "-", ":action-costs": "total-cost",
}
_MUTEX_COMMENT = re.compile(r";+\s*@?mutex:?\s+(.*)$", re.IGNORECASE | re.MULTILINE)


def read_pddl(domain_path: str | Path, problem_path: str | Path | None = None) -> Domain:
    """Read a PDDL domain file and, optionally, a problem file (objects, init, goal)."""
    domain_text = _read(Path(domain_path))
    problem_text = None if problem_path is None else _read(Path(problem_path))
    return parse_pddl(domain_text, problem_text, str(domain_path),
                      None if problem_path is None else str(problem_path))


def parse_pddl(domain_text: str, problem_text: str | None = None,
               domain_source: str = "<domain>", problem_source: str | None = None) -> Domain:
    """Parse PDDL text; see the module documentation for what is supported."""
    from pddl.parser.domain import DomainParser
    from pddl.parser.problem import ProblemParser

    parsed_domain = _parse(DomainParser, domain_text, domain_source)
    domain_at = SourceLocator(domain_source, domain_text)
    domain = _DomainBuilder(domain_at).build(parsed_domain, domain_text)
    locator = domain_at
    if problem_text is not None:
        source = problem_source or "<problem>"
        parsed_problem = _parse(ProblemParser, problem_text, source,
                                _problem_requirements(parsed_domain, problem_text))
        problem_at = SourceLocator(source, problem_text)
        _add_problem(domain, parsed_problem, problem_text, problem_at, domain_at)
        locator = _TwoFileLocator(domain_at, problem_at)
    validate_domain(domain, locator)
    if domain.goal is not None:
        from ..goals import validate_goal

        problems = validate_goal(domain, domain.goal)
        if problems:
            first = problems[0]
            where = locator.where(first.name, first.atom.partition("(")[0])
            raise DomainError(f"{where}: goal: {first.error()}")
    return domain


def _read(path: Path) -> str:
    return read_text_file(path, "the PDDL file", DomainError)


def _problem_requirements(parsed_domain: Any, problem_text: str) -> set:
    """The requirements a problem's goal may use: the domain's and the problem's own."""
    from pddl.requirements import Requirements

    requirements = set(parsed_domain.requirements)
    match = re.search(r"\(\s*:requirements([^)]*)\)", problem_text, re.IGNORECASE)
    for word in (match.group(1).split() if match else ()):
        try:
            requirements.add(Requirements(word.lstrip(":").lower()))
        except ValueError:
            pass  # the parser reports unknown requirements itself
    return requirements


def _parse(parser_class: Any, text: str, source: str, requirements: set | None = None) -> Any:
    """Run a ``pddl`` parser, turning its errors into one-line :class:`DomainError`s.

    ``requirements`` (for a problem) are handed to the goal parser: pddl 0.5.1 checks a
    goal's ``or`` against requirements it never receives from the problem file.
    """
    limit = getattr(sys, "tracebacklimit", None)
    try:
        parser = parser_class()
        if requirements is not None:
            from pddl.requirements import _extend_domain_requirements

            goal_parser = parser._transformer._domain_transformer
            goal_parser._requirements = set(requirements)
            goal_parser._extended_requirements = _extend_domain_requirements(set(requirements))
        return parser(text)
    except UnexpectedInput as err:
        kinds = {"DomainParser": "domain", "ProblemParser": "problem"}
        expected = kinds.get(parser_class.__name__)
        found = re.match(r"\s*(?:;[^\n]*\n\s*)*\(\s*define\s*\(\s*(domain|problem)\b", text, re.IGNORECASE)
        if expected and found and found.group(1).lower() != expected:
            raise DomainError(f"{source}: this is a PDDL {found.group(1).lower()} file, where a {expected} "
                              "file was expected (--domain DOMAIN.pddl --problem PROBLEM.pddl)") from None
        raise DomainError(f"{source}:{err.line}:{err.column}: PDDL syntax error: {_syntax_message(err, text)}") from None
    except (LarkError, ValueError, AssertionError) as err:  # semantic checks of the pddl package
        message = str(err) or type(err).__name__
        quoted = re.findall(r"'([^']+)'", message)
        at = SourceLocator(source, text)
        raise DomainError(f"{at.where(*quoted)}: {_explain(message)}") from None
    except Exception as err:
        if type(err).__module__.startswith("pddl"):
            message = str(err)
            at = SourceLocator(source, text)
            needles = re.findall(r"'([^']+)'", message)
            needles += [_REQUIREMENT_CONSTRUCTS.get(r, r) for r in re.findall(r":[a-z\-]+", message)]
            raise DomainError(f"{at.where(*needles)}: {_explain(message)}") from None
        raise
    finally:
        # the pddl package sets sys.tracebacklimit = 0 while parsing and leaves it on errors
        if limit is None:
            if hasattr(sys, "tracebacklimit"):
                del sys.tracebacklimit
        else:
            sys.tracebacklimit = limit


def _syntax_message(err: UnexpectedInput, text: str) -> str:
    if isinstance(err, UnexpectedEOF):
        return "the file ends too early (a parenthesis is not closed?)"
    if isinstance(err, UnexpectedCharacters):
        return f"unexpected character {text[err.pos_in_stream]!r}"
    if isinstance(err, UnexpectedToken):
        found = "the end of the file" if err.token.type == "$END" else repr(str(err.token))
        expected = sorted(err.expected)
        shown = ", ".join(expected[:6]) + (", ..." if len(expected) > 6 else "")
        return f"unexpected {found}; expected {shown}"
    return str(err).splitlines()[0]


def _explain(message: str) -> str:
    message = message.strip().splitlines()[0]
    if message.startswith("Missing PDDL requirement"):
        return f"{message} (add it to :requirements)"
    return message


class _TwoFileLocator(SourceLocator):
    """Finds a construct in the problem file first, then in the domain file."""

    def __init__(self, domain: SourceLocator, problem: SourceLocator):
        self.domain, self.problem = domain, problem
        super().__init__(domain.source, None)

    def line_of(self, *needles: str, after: int = 0) -> int | None:
        return self.domain.line_of(*needles, after=after)

    def where(self, *needles: str, after_line: int | None = None) -> str:
        if after_line is None and self.problem.line_of(*needles) is not None:
            return self.problem.where(*needles)
        return self.domain.where(*needles, after_line=after_line)


def _order(names: list[str], text: str) -> list[str]:
    """Names in their order of first appearance in ``text`` (the pddl package keeps sets)."""
    lowered = text.lower()

    def position(name: str) -> tuple[int, str]:
        match = re.search(rf"(?<![\w?\-]){re.escape(name.lower())}(?![\w\-])", lowered)
        return (match.start() if match else len(lowered), name)

    return sorted(names, key=position)


def _section(text: str, keyword: str) -> str:
    """The text from ``(:keyword`` on (or the whole text when absent)."""
    match = re.search(rf"\(\s*:{keyword}\b", text, re.IGNORECASE)
    return text[match.start():] if match else text


class _DomainBuilder:
    def __init__(self, locator: SourceLocator):
        self.at = locator
        self.schema: str | None = None
        self.names: dict[str, str] = {}  # lower case → declared spelling

    def fail(self, message: str, *needles: str) -> None:
        line = self.at.line_of(self.schema) if self.schema else None
        raise DomainError(f"{self.at.where(*needles, after_line=line)}: {message}")

    def build(self, parsed: Any, text: str) -> Domain:
        types: dict[str, str | None] = {ROOT_TYPE: None}
        declared_types = {str(t): parent for t, parent in parsed.types.items()}
        self.names.update({t.lower(): t for t in declared_types})
        self.names[ROOT_TYPE] = ROOT_TYPE
        for kind in _order(list(declared_types), _section(text, "types")):
            parent = declared_types[kind]
            if kind.lower() != ROOT_TYPE:
                types[kind] = self.spelled(str(parent)) if parent is not None else ROOT_TYPE
        constants = {str(c.name): c for c in parsed.constants}
        by_name = {str(p.name): p for p in parsed.predicates}
        self.names.update({n.lower(): n for n in constants})
        self.names.update({n.lower(): n for n in by_name})
        objects = {}
        for name in _order(list(constants), _section(text, "constants")):
            objects[name] = self.type_of(constants[name].type_tags, f"constant {name}")
        predicates = {}
        for name in _order(list(by_name), _section(text, "predicates")):
            params = tuple(self.parameter(term) for term in by_name[name].terms)
            predicates[name] = Predicate(name, params)
        actions = {str(a.name): a for a in parsed.actions}
        schemas = [self.action(actions[name]) for name in _order(list(actions), _section(text, "action"))]
        mutexes = [
            MutexDeclaration(tuple(parse_atom(part) for part in re.split(r"\s*\|\s*|\s+(?=[A-Za-z_][\w\-]*\()", line.strip())
                                   if part))
            for line in _MUTEX_COMMENT.findall(text)
        ]
        return Domain(name=str(parsed.name), types=types, objects=objects, predicates=predicates,
                      actions=schemas, source=self.at.source, mutexes=mutexes)

    def spelled(self, name: str) -> str:
        return self.names.get(name.lower(), name)

    def type_of(self, tags: Any, what: str) -> str:
        tags = sorted(self.spelled(str(t)) for t in tags)
        if len(tags) > 1:
            self.fail(f"{what}: an object has one type, not (either {' '.join(tags)})", what.split()[-1])
        return tags[0] if tags else ROOT_TYPE

    def parameter(self, variable: Any) -> Parameter:
        tags = sorted(self.spelled(str(t)) for t in variable.type_tags)
        return Parameter(f"?{variable.name}", "|".join(tags) if tags else ROOT_TYPE)

    def term(self, term: Any) -> str:
        from pddl.logic.terms import Variable

        return f"?{term.name}" if isinstance(term, Variable) else self.spelled(str(term.name))

    def action(self, action: Any) -> ActionSchema:
        self.schema = str(action.name)
        params = tuple(self.parameter(v) for v in action.parameters)
        pre, distinct = self.condition(action.precondition, "precondition")
        add: list[AtomTemplate] = []
        delete: list[AtomTemplate] = []
        foralls: list[ForallEffect] = []
        costs: list[float] = []
        self.effect(action.effect, add, delete, foralls, costs)
        if len(costs) > 1:
            self.fail(f"action {self.schema}: increases total-cost more than once", self.schema)
        schema = ActionSchema(name=self.schema, parameters=params, pre=tuple(pre), add=tuple(add),
                              delete=tuple(delete), foralls=tuple(foralls),
                              cost=costs[0] if costs else 1, distinct=tuple(distinct))
        self.schema = None
        return schema

    def atom(self, predicate: Any) -> AtomTemplate:
        return AtomTemplate(self.spelled(str(predicate.name)), tuple(self.term(t) for t in predicate.terms))

    def condition(self, formula: Any, what: str) -> tuple[list[LiteralTemplate], list[tuple[str, str]]]:
        """A conjunction of literals and inequalities."""
        from pddl.logic.base import And, Not, Or
        from pddl.logic.predicates import EqualTo, Predicate as PddlPredicate

        literals: list[LiteralTemplate] = []
        distinct: list[tuple[str, str]] = []
        if formula is None or isinstance(formula, Or) and not formula.operands:
            return literals, distinct
        parts = list(formula.operands) if isinstance(formula, And) else [formula]
        for part in parts:
            if isinstance(part, PddlPredicate):
                literals.append(LiteralTemplate(self.atom(part), True))
            elif isinstance(part, Not) and isinstance(part.argument, PddlPredicate):
                literals.append(LiteralTemplate(self.atom(part.argument), False))
            elif isinstance(part, Not) and isinstance(part.argument, EqualTo):
                distinct.append((self.term(part.argument.left), self.term(part.argument.right)))
            elif isinstance(part, And):
                more, more_distinct = self.condition(part, what)
                literals.extend(more)
                distinct.extend(more_distinct)
            else:
                construct = str(part).split()[0].lstrip("(") or str(part)
                self.fail(f"action {self.schema}: {what} {part} is not supported (only conjunctions of "
                          "literals and (not (= a b)); write one action per case instead of "
                          f"'{construct}')", construct, str(part)[:30])
        return literals, distinct

    def effect(self, formula: Any, add: list, delete: list, foralls: list, costs: list) -> None:
        from pddl.logic.base import And, Not, Or
        from pddl.logic.effects import Forall, When
        from pddl.logic.functions import Increase, NumericFunction, NumericValue
        from pddl.logic.predicates import Predicate as PddlPredicate

        if formula is None or isinstance(formula, Or) and not formula.operands:
            return
        parts = list(formula.operands) if isinstance(formula, And) else [formula]
        for part in parts:
            if isinstance(part, PddlPredicate):
                add.append(self.atom(part))
            elif isinstance(part, Not) and isinstance(part.argument, PddlPredicate):
                delete.append(self.atom(part.argument))
            elif isinstance(part, Increase):
                target, amount = part.operands
                if not (isinstance(target, NumericFunction) and str(target.name).lower() == "total-cost"):
                    self.fail(f"action {self.schema}: only (increase (total-cost) k) is supported, not {part}",
                              "increase")
                if not isinstance(amount, NumericValue):
                    self.fail(f"action {self.schema}: the cost {amount} is not a number; only constant "
                              "costs (increase (total-cost) k) are supported", "increase")
                if amount.value < 0:
                    self.fail(f"action {self.schema}: negative cost {amount.value}", "increase")
                costs.append(amount.value)
            elif isinstance(part, (Forall, When)):
                foralls.extend(self.conditional(part))
            else:
                construct = str(part).split()[0].lstrip("(")
                self.fail(f"action {self.schema}: effect {part} is not supported", construct)

    def conditional(self, part: Any, variables: tuple[Parameter, ...] = (),
                    condition: tuple = (), distinct: tuple = ()) -> list[ForallEffect]:
        """Flatten ``forall``/``when`` nests into :class:`ForallEffect`s."""
        from pddl.logic.effects import Forall, When

        if isinstance(part, Forall):
            inner = tuple(sorted((self.parameter(v) for v in part.variables), key=lambda p: p.name))
            return self.conditional(part.effect, variables + inner, condition, distinct)
        if isinstance(part, When):
            literals, pairs = self.condition(part.condition, "effect condition")
            return self.conditional(part.effect, variables, condition + tuple(literals), distinct + tuple(pairs))
        add: list[AtomTemplate] = []
        delete: list[AtomTemplate] = []
        nested: list[ForallEffect] = []
        costs: list[float] = []
        self.effect(part, add, delete, nested, costs)
        if costs:
            self.fail(f"action {self.schema}: a cost inside a conditional effect is not supported", "increase")
        result = [ForallEffect(variables, condition, tuple(add), tuple(delete), distinct)] if add or delete else []
        for inner in nested:
            result.append(ForallEffect(variables + inner.variables, condition + inner.condition, inner.add,
                                       inner.delete, distinct + inner.distinct))
        return result


def _add_problem(domain: Domain, parsed: Any, text: str, at: SourceLocator, domain_at: SourceLocator) -> None:
    """Objects, initial state and goal of a parsed problem, in the domain's spelling."""
    from pddl.logic.predicates import Predicate as PddlPredicate

    if str(parsed.domain_name).lower() != domain.name.lower():
        raise DomainError(f"{at.where(str(parsed.domain_name))}: the problem is for domain "
                          f"{parsed.domain_name}, not {domain.name}")
    spelled_types = {t.lower(): t for t in domain.types}
    objects = {str(o.name): o for o in parsed.objects}
    for name in _order(list(objects), _section(text, "objects")):
        tags = sorted(str(t) for t in objects[name].type_tags)
        if name in domain.objects:
            raise DomainError(f"{at.where(name)}: object {name} is already a constant of the domain")
        kind = tags[0] if tags else ROOT_TYPE
        domain.objects[name] = spelled_types.get(kind.lower(), kind)
    spelled = {**{n.lower(): n for n in domain.objects}, **{n.lower(): n for n in domain.predicates}}

    def atom(predicate: Any) -> Atom:
        name = str(predicate.name)
        return Atom(spelled.get(name.lower(), name),
                    tuple(spelled.get(str(t.name).lower(), str(t.name)) for t in predicate.terms))

    init = []
    for fact in parsed.init:
        if isinstance(fact, PddlPredicate):
            init.append(str(atom(fact)))
        elif type(fact).__name__ == "EqualTo" and "total-cost" in str(fact).lower():
            continue  # (= (total-cost) 0)
        else:
            raise DomainError(f"{at.where(str(fact)[:20], 'init')}: initial fact {fact} is not supported "
                              "(only atoms; the closed world makes absent atoms false)")
    domain.init = sorted(init)
    domain.goal = _goal(parsed.goal, atom, at)
    domain.source = f"{domain_at.source} + {at.source}"


def _goal(formula: Any, atom: Any, at: SourceLocator) -> Formula | None:
    from pddl.logic.base import And, Not, Or
    from pddl.logic.predicates import Predicate as PddlPredicate

    if isinstance(formula, PddlPredicate):
        return atom(formula)
    if isinstance(formula, Not):
        inner = _goal(formula.argument, atom, at)
        return None if inner is None else GoalNot(inner)
    if isinstance(formula, (And, Or)):
        parts = [p for p in (_goal(op, atom, at) for op in formula.operands) if p is not None]
        if not parts:
            return None
        if len(parts) == 1:
            return parts[0]
        return GoalAnd(tuple(parts)) if isinstance(formula, And) else GoalOr(tuple(parts))
    construct = str(formula).split()[0].lstrip("(")
    raise DomainError(f"{at.where(construct, 'goal')}: goal construct {formula} is not supported "
                      "(only and, or, not over atoms)")
