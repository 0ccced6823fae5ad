"""Grounding a typed first-order :class:`Domain` into a ground STRIPS :class:`~obtea.strips.Task`.

* Parameters range over the objects of their type and its sub-types (per-type object lists
  are computed once).
* Static predicates (no action changes them) are fixed by the initial state: preconditions
  and forall conditions on them are evaluated here, and their atoms do not enter the task.
  Positive static preconditions also *narrow* the candidates of a parameter through an index
  of the true static atoms, so a schema like ``Make(?x, ?p)`` with ``MadeAt(?x, ?p)`` costs
  the number of true ``MadeAt`` atoms, not ``|x| × |p|``.
* ``forall`` effects (with static / inequality conditions) are flattened into plain add and
  delete effects: ``MoveTo(?x)`` deleting ``RobotNear(?y)`` for every other ``?y``.
* Ground actions whose precondition holds a literal and its negation are dropped.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field

from ..errors import DomainError
from ..logic import Atom, Formula, atoms
from ..strips import Action, AtomTable, Task, consistent
from .goals import resolve_goal
from .model import ActionSchema, AtomTemplate, Domain, ForallEffect, LiteralTemplate, Parameter
from .validation import check_ground_atoms

log = logging.getLogger(__name__)

Binding = dict[str, str]


@dataclass
class GroundingReport:
    """What grounding produced: ``literals`` ground atoms (the task's atom table, static
    atoms excluded) and ``actions`` ground actions, per schema, and the time it took."""

    literals: int
    actions: int
    static_predicates: list[str]
    static_atoms: int
    actions_by_schema: dict[str, int] = field(default_factory=dict)
    literals_by_predicate: dict[str, int] = field(default_factory=dict)
    dropped_inconsistent: int = 0
    seconds: float = 0.0
    grounder: str = "obtea"  # or "translator" (Fast Downward's)


GROUNDERS = ("auto", "obtea", "translator")


def ground(
    domain: Domain,
    *,
    init: Iterable[str] | None = None,
    goal: str | Formula | None = None,
    mutexes: bool = True,
    grounder: str = "auto",
) -> Task:
    """The ground task of ``domain`` (its ``init`` and ``goal`` unless given).

    ``goal`` may be formula text in either syntax, or PDDL (``(and (at cup dining))``) for
    a PDDL domain (dataset names are split by the domain's predicates); it is validated
    against the domain (unknown names raise :class:`~obtea.errors.UnknownNameError` with
    suggestions). With ``mutexes`` the task's mutex groups are inferred
    (:mod:`obtea.domain.mutex` and Fast Downward's invariant synthesis,
    :mod:`obtea.domain.pddl.fd_invariants`, unless the domain says not to) and the declared
    ones added.

    ``grounder``: ``obtea`` (this module), ``translator`` (Fast Downward's, for PDDL
    domains: ADL, derived predicates, reachability pruning; :mod:`obtea.domain.pddl.fd_grounding`)
    or ``auto``: the translator for PDDL domains when it is installed.
    """
    return ground_with_report(domain, init=init, goal=goal, mutexes=mutexes, grounder=grounder)[0]


def ground_with_report(
    domain: Domain,
    *,
    init: Iterable[str] | None = None,
    goal: str | Formula | None = None,
    mutexes: bool = True,
    grounder: str = "auto",
) -> tuple[Task, GroundingReport]:
    """:func:`ground`, also returning the :class:`GroundingReport` (counts and time)."""
    started = time.perf_counter()
    formula = resolve_goal(domain, goal)
    init_atoms = list(domain.init if init is None else init)
    if init is not None:
        check_ground_atoms(domain, init_atoms, "init")
    if _use_translator(domain, grounder):
        from .pddl.fd_grounding import translator_ground

        # the translator's invariants come from the lifted task it has parsed: the ground
        # task written back as PDDL would make the synthesis check every ground action
        task, _, fd_groups = translator_ground(domain, init_atoms, formula,
                                               invariants=mutexes and domain.infer_mutexes)
        report = _translator_report(domain, task)
    else:
        task, report = _own_ground(domain, init_atoms, formula)
        fd_groups = None
    if mutexes:
        from .mutex import declared_mutex_groups, infer_mutex_groups
        from .pddl.fd_invariants import fd_mutex_groups

        if domain.infer_mutexes and fd_groups is None:
            fd_groups = fd_mutex_groups(task)
        inferred = _merged(infer_mutex_groups(task), fd_groups) if domain.infer_mutexes else []
        declared = declared_mutex_groups(domain, task, inferred)
        task.mutex_groups = tuple(dict.fromkeys(declared + inferred))
    report.seconds = time.perf_counter() - started
    log.info("grounded %s (%s): %d literals, %d actions in %.3f s", domain.name, report.grounder,
             report.literals, report.actions, report.seconds)
    return task, report


def _use_translator(domain: Domain, grounder: str) -> bool:
    """Whether Fast Downward's translator grounds ``domain``; refuses what obtea's own
    grounder cannot ground when the translator is not to be used."""
    if grounder not in GROUNDERS:
        raise ValueError(f"grounder must be one of {', '.join(GROUNDERS)}, not {grounder!r}")
    from .pddl.fd_translator import translator_available

    if grounder == "translator" or (grounder == "auto" and domain.pddl is not None and translator_available()):
        if domain.pddl is None:
            raise DomainError(f"{domain.source}: Fast Downward's translator grounds PDDL domains only")
        return True
    needs = next((s for s in domain.actions if s.needs_translator), None)
    hint = ("; install up-fast-downward (Fast Downward's translator grounds it)" if grounder == "auto"
            else "; ground it with Fast Downward's translator")
    if needs is not None:
        raise DomainError(f"{domain.source}: not supported by obtea's own grounder: action {needs.name} uses "
                          f"{needs.needs_translator}{hint}")
    if domain.derived:
        name, line = next(iter(domain.derived.items()))
        raise DomainError(f"{domain.source}: not supported by obtea's own grounder: the derived predicate "
                          f"{name} (:derived, line {line}){hint}")
    return False


def _own_ground(domain: Domain, init_atoms: list[str], formula: Formula | None) -> tuple[Task, GroundingReport]:
    grounder = _Grounder(domain)
    state = grounder.set_init(init_atoms)
    actions = grounder.ground_actions()
    if formula is not None:
        state |= grounder.intern_goal_atoms(formula)
    task = Task(grounder.table, actions, frozenset(state), formula, (), name=domain.name,
                negations=dict(domain.negations))
    report = GroundingReport(
        literals=len(grounder.table),
        actions=len(actions),
        static_predicates=sorted(grounder.static),
        static_atoms=len(grounder.static_facts),
        actions_by_schema=grounder.actions_by_schema,
        literals_by_predicate=grounder.literals_by_predicate(),
        dropped_inconsistent=grounder.dropped,
    )
    return task, report


def _translator_report(domain: Domain, task: Task) -> GroundingReport:
    static = set(domain.static_predicates())
    by_schema = {schema.name: 0 for schema in domain.actions}
    for action in task.actions:
        family = action.name.partition("(")[0]
        by_schema[family] = by_schema.get(family, 0) + 1
    by_predicate = {name: 0 for name in domain.predicates if name not in static}
    for name in task.atoms.names():
        predicate = name.partition("(")[0]
        by_predicate[predicate] = by_predicate.get(predicate, 0) + 1
    return GroundingReport(
        literals=len(task.atoms),
        actions=len(task.actions),
        static_predicates=sorted(static),
        static_atoms=sum(1 for text in domain.init if text.partition("(")[0] in static),
        actions_by_schema=by_schema,
        literals_by_predicate=by_predicate,
        grounder="translator",
    )


def _merged(*families: list[frozenset[int]]) -> list[frozenset[int]]:
    """The groups of several analyses, without repeats or groups inside a larger one."""
    groups = list(dict.fromkeys(g for family in families for g in family))
    return [g for g in groups if not any(g < other for other in groups)]


class _Grounder:
    """One grounding run: the atom table, the static facts and their index."""

    def __init__(self, domain: Domain):
        self.domain = domain
        self.static = set(domain.static_predicates())
        self.table = AtomTable()
        self._ids: dict[tuple[str, tuple[str, ...]], int] = {}
        self._objects: dict[str, tuple[str, ...]] = {}
        self.static_facts: set[tuple[str, tuple[str, ...]]] = set()
        self._index: dict[tuple[str, int], dict[tuple[str, ...], set[str]]] = {}
        self.actions_by_schema: dict[str, int] = {}
        self.dropped = 0

    # -- atoms -----------------------------------------------------------------------------
    def atom_id(self, predicate: str, args: tuple[str, ...]) -> int:
        key = (predicate, args)
        found = self._ids.get(key)
        if found is None:
            name = f"{predicate}({','.join(args)})" if args else predicate
            found = self.table.intern(name)
            self._ids[key] = found
        return found

    def objects(self, type_expr: str) -> tuple[str, ...]:
        found = self._objects.get(type_expr)
        if found is None:
            found = tuple(self.domain.objects_of_type(type_expr))
            self._objects[type_expr] = found
        return found

    def set_init(self, init: Sequence[str]) -> set[int]:
        state: set[int] = set()
        for text in init:
            atom = Atom.from_text(text)
            if atom.predicate in self.static:
                self.static_facts.add((atom.predicate, atom.args))
            else:
                state.add(self.atom_id(atom.predicate, atom.args))
        return state

    def intern_goal_atoms(self, formula: Formula) -> set[int]:
        """Intern the goal's atoms; return those of static predicates that hold (they hold
        forever, so they belong to the initial state)."""
        true_static: set[int] = set()
        for atom in atoms(formula):
            ident = self.atom_id(atom.predicate, atom.args)
            if atom.predicate in self.static and (atom.predicate, atom.args) in self.static_facts:
                true_static.add(ident)
        return true_static

    def literals_by_predicate(self) -> dict[str, int]:
        counts = {name: 0 for name in self.domain.predicates if name not in self.static}
        for predicate, _ in self._ids:
            counts[predicate] = counts.get(predicate, 0) + 1
        return counts

    # -- static facts ----------------------------------------------------------------------
    def holds_static(self, lit: LiteralTemplate, binding: Mapping[str, str]) -> bool:
        args = tuple(binding.get(a, a) for a in lit.atom.args)
        return ((lit.atom.predicate, args) in self.static_facts) == lit.positive

    def candidates_from_index(self, atom: AtomTemplate, position: int, binding: Mapping[str, str]) -> set[str]:
        """Values of argument ``position`` that make the static ``atom`` true, the other
        arguments being bound."""
        index = self._index.get((atom.predicate, position))
        if index is None:
            index = {}
            for predicate, args in self.static_facts:
                if predicate == atom.predicate:
                    key = args[:position] + args[position + 1 :]
                    index.setdefault(key, set()).add(args[position])
            self._index[(atom.predicate, position)] = index
        key = tuple(binding.get(a, a) for i, a in enumerate(atom.args) if i != position)
        return index.get(key, set())

    # -- bindings --------------------------------------------------------------------------
    def bindings(
        self,
        params: Sequence[Parameter],
        static_literals: Sequence[LiteralTemplate],
        distinct: Sequence[tuple[str, str]],
        outer: Mapping[str, str],
    ) -> Iterator[Binding]:
        """Every binding of ``params`` to objects of their types satisfying the static
        literals and inequalities, each constraint checked as soon as its variables are bound."""
        order = [p.name for p in params]
        position = {name: i for i, name in enumerate(order)}
        checks: list[list] = [[] for _ in order]
        narrowers: list[list[tuple[AtomTemplate, int]]] = [[] for _ in order]
        for lit in static_literals:
            bound_here = [position[a] for a in lit.atom.args if a in position]
            if not bound_here:
                if not self.holds_static(lit, outer):
                    return
                continue
            last = max(bound_here)
            var = order[last]
            if lit.positive and lit.atom.args.count(var) == 1:
                narrowers[last].append((lit.atom, lit.atom.args.index(var)))
            else:
                checks[last].append(lit)
        for left, right in distinct:
            bound_here = [position[t] for t in (left, right) if t in position]
            if not bound_here:
                if outer.get(left, left) == outer.get(right, right):
                    return
                continue
            checks[max(bound_here)].append((left, right))
        domains = [self.objects(p.type) for p in params]
        binding: Binding = dict(outer)

        def extend(depth: int) -> Iterator[Binding]:
            if depth == len(order):
                yield dict(binding)
                return
            candidates: Iterable[str] = domains[depth]
            for atom, pos in narrowers[depth]:
                allowed = self.candidates_from_index(atom, pos, binding)
                candidates = [c for c in candidates if c in allowed]
            var = order[depth]
            for value in candidates:
                binding[var] = value
                if all(
                    self.holds_static(check, binding) if isinstance(check, LiteralTemplate)
                    else binding.get(check[0], check[0]) != binding.get(check[1], check[1])
                    for check in checks[depth]
                ):
                    yield from extend(depth + 1)
            binding.pop(var, None)

        yield from extend(0)

    # -- actions ---------------------------------------------------------------------------
    def ground_actions(self) -> list[Action]:
        actions: list[Action] = []
        owners: dict[str, str] = {}
        for schema in self.domain.actions:
            count = 0
            for action in self.ground_schema(schema):
                owner = owners.get(action.name)
                if owner is not None:
                    raise DomainError(
                        f"{self.domain.source}: ground action {action.name} is produced by both "
                        f"{owner} and {schema.name}; give the schemas distinct labels"
                    )
                owners[action.name] = schema.name
                actions.append(action)
                count += 1
            self.actions_by_schema[schema.name] = count
        return actions

    def ground_schema(self, schema: ActionSchema) -> Iterator[Action]:
        static_pre = [lit for lit in schema.pre if lit.atom.predicate in self.static]
        fluent_pre = [lit for lit in schema.pre if lit.atom.predicate not in self.static]
        cost = int(schema.cost) if float(schema.cost).is_integer() else schema.cost
        function = schema.cost_function
        outer_vars = {p.name for p in schema.parameters}
        foralls = [self.forall_plan(forall, outer_vars) for forall in schema.foralls]
        for binding in self.bindings(schema.parameters, static_pre, schema.distinct, {}):
            pre = [
                (self.ground_atom(lit.atom, binding) << 1) | (0 if lit.positive else 1)
                for lit in fluent_pre
            ]
            add = [self.ground_atom(atom, binding) for atom in schema.add]
            delete = [self.ground_atom(atom, binding) for atom in schema.delete]
            for plan in foralls:
                plan.expand(binding, add, delete)
            name = schema.ground_name(binding)
            if not consistent(pre):
                self.dropped += 1
                log.debug("dropping %s: its precondition contradicts itself", name)
                continue
            if function is not None:
                value = self.function_cost(function, binding)
                if value is None:  # an undefined cost makes the action inapplicable (PDDL 2.1)
                    log.debug("dropping %s: its cost %s has no value", name, function)
                    continue
            yield Action(name, pre, add, delete, cost if function is None else value)

    def function_cost(self, function: AtomTemplate, binding: Mapping[str, str]) -> float | None:
        """The value of a static cost function for one binding (``road-length(a,b)``), None
        when ``:init`` gives none."""
        return self.domain.function_value(function, binding)

    def forall_plan(self, forall: ForallEffect, outer_vars: set[str]) -> _ForallPlan:
        """The forall's own bindings, computed once from the constraints on its variables;
        constraints mentioning the schema's parameters are checked per schema binding."""
        def mentions_outer(terms: Iterable[str]) -> bool:
            return any(t in outer_vars for t in terms)

        inner_static = [lit for lit in forall.condition if not mentions_outer(lit.atom.args)]
        inner_distinct = [pair for pair in forall.distinct if not mentions_outer(pair)]
        inner = list(self.bindings(forall.variables, inner_static, inner_distinct, {}))
        return _ForallPlan(
            self, forall, inner,
            [lit for lit in forall.condition if mentions_outer(lit.atom.args)],
            [pair for pair in forall.distinct if mentions_outer(pair)],
        )

    def ground_atom(self, atom: AtomTemplate, binding: Mapping[str, str]) -> int:
        return self.atom_id(atom.predicate, tuple([binding.get(a, a) for a in atom.args]))


class _ForallPlan:
    """A forall effect ready to flatten: its inner bindings and its effect templates split
    into constant/parameter parts (resolved once per schema binding) and inner parts."""

    def __init__(self, grounder: _Grounder, forall: ForallEffect, inner: list[Binding],
                 outer_static: list[LiteralTemplate], outer_distinct: list[tuple[str, str]]):
        self.grounder = grounder
        self.inner = inner
        self.outer_static = outer_static
        self.outer_distinct = outer_distinct
        names = {v.name for v in forall.variables}
        self.add = [(a.predicate, a.args, [(i, t) for i, t in enumerate(a.args) if t in names]) for a in forall.add]
        self.delete = [(a.predicate, a.args, [(i, t) for i, t in enumerate(a.args) if t in names])
                       for a in forall.delete]
        self.names = names

    def expand(self, binding: Mapping[str, str], add: list[int], delete: list[int]) -> None:
        """Append the flattened effects for one binding of the schema's parameters."""
        checks = []  # (inner variable, value it must differ from)
        for left, right in self.outer_distinct:
            if left in self.names:
                checks.append((left, binding.get(right, right)))
            elif right in self.names:
                checks.append((right, binding.get(left, left)))
            elif binding.get(left, left) == binding.get(right, right):
                return
        templates = [
            (target, predicate, [binding.get(t, t) for t in args], inner_positions)
            for target, specs in ((add, self.add), (delete, self.delete))
            for predicate, args, inner_positions in specs
        ]
        atom_id = self.grounder.atom_id
        for inner in self.inner:
            if any(inner[var] == value for var, value in checks):
                continue
            if self.outer_static and not all(
                self.grounder.holds_static(lit, {**binding, **inner}) for lit in self.outer_static
            ):
                continue
            for target, predicate, partial, inner_positions in templates:
                args = list(partial)
                for index, var in inner_positions:
                    args[index] = inner[var]
                target.append(atom_id(predicate, tuple(args)))
