"""Grounding a PDDL domain with Fast Downward's translator into an obtea :class:`Task`.

The translator normalises ADL and keeps only what relaxed reachability allows from the
initial state: atoms no action can make true, and actions whose preconditions can never hold,
are gone before the search starts. What its ground actions still carry that a STRIPS
:class:`~obtea.strips.Action` has not is compiled away here:

* **axioms** (derived predicates, and the translator's own for ``exists`` / ``forall`` /
  ``or`` inside conditions) are replaced by their definitions: a derived atom is the
  disjunction of its rules' bodies, its negation the conjunction of the negated bodies;
  recursive rules are refused by name;
* **conditional effects**: one action per combination of active effect conditions, the
  conditions (or their negations) added to the precondition, split into conjunctions. A
  condition on an atom that no ground action changes is decided first by the atom's initial
  value (VirtualHome's ``walk_towards`` has one conditional effect per object, but only the
  ``obj_next_to`` atoms of objects that can be put somewhere ever change).

A size guard bounds both: a ground action that would need more than
:data:`MAX_VARIANTS` STRIPS actions is refused with its name and the count. Costs are
obtea's own (the increase or the static function's value, exact for non-integer costs);
the translator's integer cost is checked against them.
"""

from __future__ import annotations

import logging
from collections.abc import Iterable, Sequence
from typing import Any

from ...errors import DomainError, UnreachableGoalError
from ...logic import And, Atom, Formula, Not, atoms
from ...strips import Action, AtomTable, Task, consistent
from ...subset_index import SubsetIndex
from ..model import Domain
from .exclusive import ExclusionProver
from .fd_invariants import lifted_mutex_groups
from .fd_translator import explore, name_map, normalized_task
from .formulas import conjoin, disjoin

log = logging.getLogger(__name__)

MAX_VARIANTS = 4096  # STRIPS actions one ground action may compile into
Term = frozenset[int]  # a conjunction of signed literals (atom id << 1 | negated)


def translator_ground(domain: Domain, init: Iterable[str] | None = None, goal: Formula | None = None,
                      invariants: bool = False) -> tuple[Task, dict[str, int], list[frozenset[int]]]:
    """The ground task of ``domain`` from the initial state ``init`` (default the domain's)
    to ``goal`` (atoms of derived predicates replaced by their definitions), counts of what
    the translator produced and, with ``invariants``, the mutex groups the translator's
    invariant synthesis proves on the lifted task (:func:`.fd_invariants.lifted_mutex_groups`;
    else ``[]``)."""
    facts = list(domain.init if init is None else init)
    task = normalized_task(domain, facts)
    _, fluent_atoms, actions, _, axioms, parameters = explore(task)
    changing = {(atom.predicate, tuple(atom.args)) for action in actions
                for _, atom in (*action.add_effects, *action.del_effects)}
    initially_true = [(a.predicate, tuple(a.args)) for a in task.init if hasattr(a, "predicate") and not a.negated]
    converter = _Converter(domain, facts, axioms, changing, ExclusionProver(actions, initially_true))
    ground: list[Action] = []
    seen: set[tuple] = set()
    for fd_action in sorted(actions, key=lambda a: a.name):
        for action in converter.actions(fd_action):
            key = (action.name, action.pre, action.add, action.delete)
            if key not in seen:  # a split disjunction may give the same action twice
                seen.add(key)
                ground.append(action)
    formula = None if goal is None else converter.goal(goal)
    if formula is False:
        raise UnreachableGoalError(f"{domain.source}: the goal is false in every state once its derived "
                                   "predicates are replaced by their rules")
    if formula is True:
        raise DomainError(f"{domain.source}: the goal holds in every state (its derived predicates are always "
                          "true); give another goal")
    if formula is not None:
        for atom in atoms(formula):
            converter.table.intern(str(atom))
    state = frozenset(converter.table.id(text) for text in converter.init if text in converter.table)
    result = Task(converter.table, ground, state, formula, (), name=domain.name, negations=dict(domain.negations))
    counts = {"translator_atoms": len(fluent_atoms), "translator_actions": len(actions), "axioms": len(axioms)}
    log.info("translator grounding of %s: %d atoms, %d ground actions (%d axioms compiled)", domain.name,
             len(converter.table), len(ground), len(axioms))
    groups = lifted_mutex_groups(result, task, parameters) if invariants and result.init else []
    return result, counts, groups


class _Converter:
    """Maps the translator's lower-case ground objects back to obtea's names and ids."""

    def __init__(self, domain: Domain, init: Sequence[str], axioms: Sequence[Any], changing: set[tuple],
                 exclusion: ExclusionProver | None = None):
        self.domain = domain
        self.exclusion = exclusion  # proves at-most-one groups (:mod:`.exclusive`)
        self.changing = changing  # atoms some ground action adds or deletes
        self.names = name_map(domain)
        self.schemas = {schema.name.lower(): schema for schema in domain.actions}
        self.table = AtomTable()
        self.init = {str(Atom.from_text(text)) for text in init}
        self.ids: dict[tuple, int] = {}  # (predicate, args) of the translator → atom id
        self.rules: dict[tuple, list[list[Any]]] = {}
        self.derived_predicates = {name.lower() for name in domain.derived} | {a.effect.predicate for a in axioms}
        for axiom in axioms:
            self.rules.setdefault(self.key(axiom.effect), []).append(list(axiom.condition))
        self.expanding: set[tuple] = set()
        self.cache: dict[tuple, list[Term]] = {}

    @staticmethod
    def key(atom: Any) -> tuple:
        return (atom.predicate, tuple(atom.args))

    def atom_name(self, atom: Any) -> str:
        predicate = self.names.get(atom.predicate, atom.predicate)
        args = [self.names.get(arg, arg) for arg in atom.args]
        return f"{predicate}({','.join(args)})" if args else predicate

    def is_derived(self, atom: Any) -> bool:
        return atom.predicate in self.derived_predicates or "@" in atom.predicate

    def literal(self, literal: Any) -> int:
        key = (literal.predicate, literal.args)
        ident = self.ids.get(key)
        if ident is None:
            ident = self.ids[key] = self.table.intern(self.atom_name(literal))
        return (ident << 1) | (1 if literal.negated else 0)

    def fixed(self, literal: Any) -> bool | None:
        """The truth of a literal whose atom no action changes (its initial value), else None."""
        if self.is_derived(literal) or self.key(literal) in self.changing:
            return None
        return (self.atom_name(literal) in self.init) != literal.negated

    def settle(self, condition: Sequence[Any]) -> tuple | None:
        """An effect condition without its literals on unchanging atoms; None when one of them
        is false (the effect never happens)."""
        kept = []
        for literal in condition:
            value = self.fixed(literal)
            if value is False:
                return None
            if value is None:
                kept.append(literal)
        return tuple(kept)

    def goal(self, formula: Formula) -> Formula | bool:
        """The goal with each derived atom replaced by the disjunction of its expansions."""
        if isinstance(formula, Atom):
            if formula.predicate not in self.domain.derived:
                return formula
            from fast_downward.translate.pddl import Atom as FdAtom

            fd_atom = FdAtom(formula.predicate.lower(), [arg.lower() for arg in formula.args])
            terms = self.derived(fd_atom, f"goal atom {formula}")
            parts = [conjoin([self.formula_literal(lit) for lit in sorted(term)]) for term in terms]
            return disjoin(parts)
        if isinstance(formula, Not):
            inner = self.goal(formula.operand)
            return (not inner) if isinstance(inner, bool) else Not(inner)
        parts = [self.goal(part) for part in formula.operands]
        return conjoin(parts) if isinstance(formula, And) else disjoin(parts)

    def formula_literal(self, literal: int) -> Formula:
        atom = Atom.from_text(self.table.name(literal >> 1))
        return Not(atom) if literal & 1 else atom

    # -- conditions ------------------------------------------------------------------------
    def conjunction(self, literals: Iterable[Any], what: str) -> list[Term]:
        """A conjunction of translator literals (derived ones expanded) as a DNF."""
        literals = list(literals)
        if not any(self.is_derived(literal) for literal in literals):
            term = frozenset(self.literal(literal) for literal in literals)
            return [term] if consistent(term) else []
        terms: list[Term] = [frozenset()]
        for literal in literals:
            if self.is_derived(literal):
                expansion = self.derived(literal, what)
            else:
                expansion = [frozenset([self.literal(literal)])]
            terms = self.product(terms, expansion, what)
            if not terms:
                return []
        return terms

    def derived(self, literal: Any, what: str) -> list[Term]:
        key = (self.key(literal), literal.negated)
        found = self.cache.get(key)
        if found is not None:
            return found
        if self.key(literal) in self.expanding:
            raise DomainError(f"{self.domain.source}: not supported: the derived predicate "
                              f"{self.names.get(literal.predicate, literal.predicate)} is recursive ({what})")
        self.expanding.add(self.key(literal))
        try:
            bodies = self.rules.get(self.key(literal), [])  # no rule reachable: the atom is false
            if not literal.negated:
                result = [term for body in bodies for term in self.conjunction(body, what)]
            else:  # not (b1 or b2 ...) = (not b1) and (not b2) ...
                group = self.exclusive_group(bodies)
                result = [frozenset()]
                for body in bodies:
                    if group is None:
                        negated = [t for lit in body for t in self.conjunction([lit.negate()], what)]
                    else:
                        negated = self.disjoint_negation(body, group, what)
                    result = self.product(result, negated, what, self.positive_ids(group))
                    if not result:
                        break
        finally:
            self.expanding.discard(self.key(literal))
        result = _minimal(result)
        self.cache[key] = result
        return result

    def exclusive_group(self, bodies: Sequence[Sequence[Any]]) -> frozenset | None:
        """A proven at-most-one group holding the one changing positive atom of each body (two
        bodies or more), or None (:mod:`.exclusive`)."""
        if self.exclusion is None or len(bodies) < 2:
            return None
        candidate = set()
        for body in bodies:
            positive = self.changing_positives(body)
            if len(positive) != 1:
                return None
            candidate.add(self.key(positive[0]))
        group = self.exclusion.group(candidate) if len(candidate) > 1 else None
        if group is not None:
            log.debug("at most one of %d atoms holds (%s, ...): a negated existential splits per atom",
                      len(group), self.atom_name_of(next(iter(sorted(candidate)))))
        return group

    def changing_positives(self, body: Sequence[Any]) -> list[Any]:
        """The body's positive literals of atoms some ground action changes (not derived)."""
        return [lit for lit in body if not lit.negated and not self.is_derived(lit) and self.key(lit) in self.changing]

    def atom_name_of(self, key: tuple) -> str:
        predicate, args = key
        return f"{self.names.get(predicate, predicate)}({','.join(self.names.get(a, a) for a in args)})"

    def disjoint_negation(self, body: Sequence[Any], group: frozenset, what: str) -> list[Term]:
        """not (p and rest) as the disjoint (not p) or (p and not rest), p the body's atom of
        ``group``: the cases that hold two atoms of the group can then be dropped."""
        (atom,) = [lit for lit in self.changing_positives(body) if self.key(lit) in group]
        rest = [lit for lit in body if lit is not atom]
        terms = list(self.conjunction([atom.negate()], what))
        for lit in rest:
            terms += self.conjunction([atom, lit.negate()], what)
        return _minimal(terms)

    def positive_ids(self, group: frozenset | None) -> frozenset[int]:
        """The positive literals of a group's atoms that are in the table."""
        if group is None:
            return frozenset()
        return frozenset(self.ids[key] << 1 for key in group if key in self.ids)

    def product(self, left: list[Term], right: list[Term], what: str,
                exclusive: frozenset[int] = frozenset()) -> list[Term]:
        """The conjunction of two DNFs; a term holding two literals of ``exclusive`` (a proven
        at-most-one group) is dropped, as no reachable state satisfies it."""
        if len(left) * len(right) > MAX_VARIANTS * 8:
            self.too_big(what, len(left) * len(right))
        terms = [a | b for a in left for b in right]
        terms = _minimal([t for t in terms if consistent(t) and len(t & exclusive) <= 1])
        if len(terms) > MAX_VARIANTS:
            self.too_big(what, len(terms))
        return terms

    def too_big(self, what: str, count: int) -> None:
        raise DomainError(f"{self.domain.source}: not supported: {what} compiles into {count} or more STRIPS "
                          f"actions (derived predicates or conditional effects; the limit is {MAX_VARIANTS})")

    # -- actions ---------------------------------------------------------------------------
    def actions(self, fd_action: Any) -> list[Action]:
        words = fd_action.name.strip("()").split()
        schema = self.schemas.get(words[0])
        args = [self.names.get(arg, arg) for arg in words[1:]]
        name = f"{schema.name if schema else words[0]}({','.join(args)})" if args else (
            schema.name if schema else words[0])
        cost = self.cost(schema, args, fd_action.cost)
        if cost is None:  # an undefined cost makes the action inapplicable (PDDL 2.1)
            return []
        pre_terms = self.conjunction(fd_action.precondition, f"action {name}")
        # conditions on atoms that no action changes are decided here (they keep their initial value)
        effects = [(self.settle(cond), atom, True) for cond, atom in fd_action.add_effects]
        effects += [(self.settle(cond), atom, False) for cond, atom in fd_action.del_effects]
        effects = [(_without_own_literal(cond, atom, add), atom, add) for cond, atom, add in effects
                   if cond is not None]
        plain = [(atom, add) for cond, atom, add in effects if not cond]
        conditions = list(dict.fromkeys(cond for cond, _, _ in effects if cond))
        # one case per consistent choice of active conditions, built condition by condition
        cases: list[tuple[Term, frozenset]] = [(term, frozenset()) for term in pre_terms]
        for cond in conditions:
            on = self.conjunction(cond, f"action {name}")
            off = self.negation(cond, name)
            cases = list(dict.fromkeys(
                (term | extra, active | {cond} if enabled else active)
                for term, active in cases
                for enabled, choice in ((True, on), (False, off))
                for extra in choice
                if consistent(term | extra)
            ))
            if len(cases) > MAX_VARIANTS:
                self.too_big(f"action {name}", len(cases))
        result = []
        for term, active in cases:
            chosen = plain + [(atom, add) for cond, atom, add in effects if cond in active]
            add = [self.literal(atom) >> 1 for atom, positive in chosen if positive]
            delete = [self.literal(atom) >> 1 for atom, positive in chosen if not positive]
            result.append(Action(name, term, add, delete, cost))
        return result

    def negation(self, condition: Sequence[Any], name: str) -> list[Term]:
        """not (l1 and l2 ...) as a DNF: one term per negated literal."""
        return _minimal([t for lit in condition for t in self.conjunction([lit.negate()], f"action {name}")])

    def cost(self, schema: Any, args: list[str], translator_cost: int) -> float | None:
        """obtea's cost of a ground action (None when its cost function has no value)."""
        if schema is None:
            return translator_cost
        if schema.cost_function is None:
            value = schema.cost
        else:
            value = self.domain.function_value(schema.cost_function,
                                               {p.name: arg for p, arg in zip(schema.parameters, args)})
            if value is None:
                return None
        if float(value).is_integer() and int(value) != translator_cost:
            log.warning("cost of %s(%s): obtea %s, Fast Downward's translator %s", schema.name, ",".join(args),
                        value, translator_cost)
        return int(value) if float(value).is_integer() else value


def _without_own_literal(condition: tuple, atom: Any, add: bool) -> tuple:
    """An effect condition without the literal that only says the effect changes something:
    ``when p (not p)`` deletes p exactly as ``(not p)`` does (a false atom stays false), and
    ``when (not p) p`` adds it as ``p`` does. BEHAVIOR's ``navigate_to`` puts every other object
    out of reach that way; kept as conditions, its 9 other objects made 2^9 actions per target."""
    return tuple(lit for lit in condition
                 if not (lit.predicate == atom.predicate and tuple(lit.args) == tuple(atom.args)
                         and lit.negated == add))


def _minimal(terms: list[Term]) -> list[Term]:
    """Distinct terms, without those that contain another term (they add nothing).

    Only a shorter term can absorb one (distinct terms of one length never contain each
    other), so the terms are taken length by length, each checked against the shorter ones
    kept, which live in a set-trie (:class:`~obtea.subset_index.SubsetIndex`). A scan of every
    kept term for every term was quadratic: on BEHAVIOR's cleaning_cupboards, whose negated
    existential splits into thousands of terms of one length per action, it took 58 of the
    114 s of its grounding."""
    kept: list[Term] = []
    shorter = SubsetIndex()
    by_length: dict[int, list[Term]] = {}
    for term in set(terms):
        by_length.setdefault(len(term), []).append(term)
    for length in sorted(by_length):
        group = [t for t in by_length[length] if not kept or not shorter.has_subset_of(t)]
        for term in group:
            shorter.add(term)
        kept.extend(group)
    return kept
