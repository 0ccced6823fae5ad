"""Reading a PDDL problem (objects, initial state, function values, metric, goal) into the
:class:`~obtea.domain.model.Domain` of its domain file (:mod:`.reader`)."""

from __future__ import annotations

import logging
from typing import TYPE_CHECKING

from ...errors import DomainError, UnreachableGoalError
from ...suggest import closest_names
from ..model import Domain
from .formulas import GoalReader, Scope
from .scope import Reader
from .sections import PROBLEM_SECTIONS, check_requirements, file_header, file_sections
from .sexpr import SList, Symbol, short

if TYPE_CHECKING:
    from .reader import DomainReader

log = logging.getLogger(__name__)


class ProblemReader(Reader):
    """Reads a problem into the domain its :class:`DomainReader` read: objects, the initial
    state with function values, the metric, the goal."""

    def __init__(self, source: str, domain_reader: DomainReader):
        super().__init__(source)
        self.domain_reader = domain_reader

    def read(self, top: SList, domain: Domain) -> None:
        name = file_header(self, top, "problem")
        sections = {}
        for section in file_sections(self, top, PROBLEM_SECTIONS, "problem"):
            if section.head in sections:
                self.fail(section, f"{section.head} is given twice (first at line {sections[section.head].line})")
            sections[section.head] = section
        target = sections.get(":domain")
        if target is None or len(target) != 2:
            self.fail(target or top, "a problem names its domain: (:domain NAME)")
        if self.symbol(target[1], ":domain").key != domain.name.lower():
            self.fail(target[1], f"the problem is for domain {target[1]}, not {domain.name}")
        if ":requirements" in sections:
            check_requirements(self, sections[":requirements"])
        late = self.read_objects(sections.get(":objects"), domain)
        metric = self.read_metric(sections.get(":metric"))
        self.domain_reader.finish(domain, metric=metric, late=late)
        self.read_init(sections.get(":init"), domain)
        goal = sections.get(":goal")
        if goal is None or len(goal) != 2:
            self.fail(goal or top, "a problem has one goal: (:goal FORMULA)")
        self.read_goal(goal[1], domain)
        domain.pddl.problem_name = str(name)
        domain.source = f"{self.domain_reader.source} + {self.source}"

    def read_objects(self, section: SList | None, domain: Domain) -> dict[str, str]:
        """Declare the objects; return those the domain used as constants (key → type)."""
        late: dict[str, str] = {}
        if section is None:
            return late
        names = self.domain_reader.objects
        constants = set(domain.objects)
        for obj, kind in self.typed_list(section[1:], ":objects"):
            obj = self.symbol(obj, ":objects")
            spelled = names.get(obj)
            if spelled is not None:
                first = "a constant of the domain" if spelled in constants else f"declared at line {names.lines[obj.key]}"
                self.fail(obj, f"object {obj} is already {first}")
            type_expr = self.type_expr(kind, self.domain_reader.types, f"object {obj}", allow_either=False)
            used = self.domain_reader.scope.undeclared.get(obj.key)
            if used is not None:  # keep the spelling the domain's actions use
                obj = Symbol(str(used), obj.line)
                late[obj.key] = type_expr
            names.declare(obj, self)
            domain.objects[str(obj)] = type_expr
        return late

    def read_metric(self, section: SList | None) -> bool:
        if section is None:
            return False
        direction = self.symbol(section[1], ":metric") if len(section) == 3 else self.fail(
            section, ":metric takes a direction and an expression: (:metric minimize (total-cost))")
        if direction.key == "maximize":
            self.unsupported(direction, ":metric maximize (obtea minimises plan cost)")
        if direction.key != "minimize":
            self.fail(direction, f":metric direction must be minimize, not {direction}")
        expression = section[2]
        if not (isinstance(expression, SList) and expression.head == "total-cost" and len(expression) == 1):
            self.unsupported(expression, f":metric minimize {short(expression)} (only (total-cost))")
        return True

    def read_init(self, section: SList | None, domain: Domain) -> None:
        scope = self.domain_reader.scope
        init: dict[str, None] = {}
        negated: dict[str, int] = {}
        for fact in (section[1:] if section is not None else ()):
            fact = self.slist(fact, ":init")
            if fact.head == "=":
                self.function_value(fact, domain)
                continue
            if fact.head == "not":
                atom = self.ground_atom(self.slist(fact[1] if len(fact) == 2 else fact, ":init"), scope)
                negated.setdefault(atom, fact.line)  # the closed world makes it false anyway
                continue
            if fact.head in ("at", "always") and len(fact) == 3 and isinstance(fact[1], Symbol) \
                    and fact[1].replace(".", "", 1).isdigit():
                self.unsupported(fact, f"timed initial literal {short(fact)}")
            init[self.ground_atom(fact, scope)] = None
        for atom, line in negated.items():
            if atom in init:
                raise DomainError(f"{self.source}:{line}: :init says both {atom} and (not {atom})")
        domain.init = sorted(init)

    def ground_atom(self, node: SList, scope: Scope) -> str:
        atom = self.domain_reader.formulas.atom(node, scope, "init")
        for arg, term in zip(atom.args, node[1:]):
            if arg not in self.domain_reader.objects:
                self.fail(term, f"init: unknown object {arg!r}"
                          + self._hint(arg, self.domain_reader.objects.spelling.values()))
        return str(atom)

    def function_value(self, fact: SList, domain: Domain) -> None:
        if len(fact) != 3 or not isinstance(fact[1], SList) or not isinstance(fact[2], Symbol):
            self.unsupported(fact, f"initial fact {short(fact)} (only atoms and (= (function ...) number))")
        term = fact[1]
        function = self.domain_reader.functions.resolve(self.symbol(term[0] if term else term, ":init"), self, "init")
        try:
            value = float(fact[2])
        except ValueError:
            self.fail(fact[2], f"init: {fact[2]} is not a number")
        if function.lower() == "total-cost":
            return
        if not 0 <= value < float("inf"):
            self.fail(fact[2], f"init: the value of {short(term)} must be a finite number >= 0")
        args = []
        for arg in term[1:]:
            arg = self.symbol(arg, "init")
            spelled = self.domain_reader.objects.get(arg)
            if spelled is None:
                self.fail(arg, f"init: unknown object {str(arg)!r}")
            args.append(spelled)
        expected = self.domain_reader.arity[f"function {function.lower()}"]
        if len(args) != expected:
            self.fail(term, f"init: function {function} takes {expected} argument(s), not {len(args)}")
        domain.functions[f"{function}({','.join(args)})" if args else function] = value

    def read_goal(self, node, domain: Domain) -> None:
        from ..goals import validate_goal

        goal = GoalReader(domain, self).goal(node)
        if goal is False:  # no state reaches it: the unreachable goal's exit code, not bad input
            raise UnreachableGoalError(f"{self.source}:{node.line}: goal: the goal is false whatever the state "
                                       "(an equality between different objects?)")
        if goal is True:
            log.info("%s: the goal holds in every state; give --goal to plan for another", self.source)
            domain.goal = None
            return
        # objects outside a parameter's type are accepted, as in :init (Fast Downward does)
        problems = [problem for problem in validate_goal(domain, goal) if problem.kind != "type"]
        if problems:
            first = problems[0]
            self.fail(self._line_of(node, first.name), f"goal: {first.error()}")
        domain.goal = goal

    def _line_of(self, node, name: str):
        """The first node under ``node`` spelled ``name`` (case-insensitive)."""
        stack = [node]
        while stack:
            current = stack.pop()
            if isinstance(current, Symbol):
                if current.key == name.lower():
                    return current
            else:
                stack.extend(reversed(current))
        return node

    @staticmethod
    def _hint(name: str, candidates) -> str:
        found = closest_names(name, candidates)
        return f"; did you mean {', '.join(found)}?" if found else ""
