"""The ground STRIPS task: interned atoms, signed literals, actions, closed-world states.

Atoms are interned to small integers. A *signed literal* is the integer ``2*atom`` for the
atom and ``2*atom + 1`` for its negation, so ``lit ^ 1`` negates and ``lit >> 1`` is the
atom. A *condition* is a frozenset of signed literals (a conjunction), a *state* a frozenset
of atom ids (closed world: an absent atom is false). These are compact hashable values the
planner can store by the hundred thousand.
"""

from __future__ import annotations

import logging
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

from ..logic import DNF, Atom, Formula, Literal, dnf

log = logging.getLogger(__name__)

Condition = frozenset[int]
State = frozenset[int]


def positive(atom: int) -> int:
    """The signed literal saying ``atom`` holds."""
    return atom << 1


def negative(atom: int) -> int:
    """The signed literal saying ``atom`` does not hold."""
    return (atom << 1) | 1


def atom_of(literal: int) -> int:
    return literal >> 1


def is_negative(literal: int) -> bool:
    return bool(literal & 1)


def literal_holds(literal: int, state: State) -> bool:
    """Closed-world truth of a signed literal in a state."""
    return ((literal >> 1) in state) != bool(literal & 1)


def condition_holds(condition: Iterable[int], state: State) -> bool:
    """True when every literal of the condition holds in the state."""
    return all(((lit >> 1) in state) != bool(lit & 1) for lit in condition)


def consistent(condition: Iterable[int]) -> bool:
    """True when the condition holds no literal together with its negation."""
    literals = set(condition)
    return not any((lit ^ 1) in literals for lit in literals if not lit & 1)


class AtomTable:
    """Two-way map between atom names (``On(Coffee,Table1)``) and ids."""

    def __init__(self, names: Iterable[str] = ()):
        self._names: list[str] = []
        self._ids: dict[str, int] = {}
        for name in names:
            self.intern(name)

    def intern(self, name: str) -> int:
        """The id of ``name``, adding it if new."""
        found = self._ids.get(name)
        if found is None:
            found = len(self._names)
            self._ids[name] = found
            self._names.append(name)
        return found

    def id(self, name: str) -> int | None:
        return self._ids.get(name)

    def name(self, atom: int) -> str:
        return self._names[atom]

    def names(self) -> Sequence[str]:
        return self._names

    def __len__(self) -> int:
        return len(self._names)

    def __contains__(self, name: object) -> bool:
        return name in self._ids

    def literal_text(self, literal: int) -> str:
        """``On(Coffee,Table1)`` or ``~On(Coffee,Table1)``."""
        text = self._names[literal >> 1]
        return f"~{text}" if literal & 1 else text


class Action:
    """A ground action: signed preconditions, add and delete effects (atom ids), a cost ≥ 0.

    ``achieves`` and ``clobbers`` are the signed literals the action makes true and false
    (DESIGN §2): it achieves ``p`` if ``p ∈ add`` and ``~p`` if ``p ∈ del \\ add``.
    """

    __slots__ = ("name", "pre", "add", "delete", "cost", "achieves", "clobbers")

    def __init__(
        self,
        name: str,
        pre: Iterable[int],
        add: Iterable[int],
        delete: Iterable[int],
        cost: float = 1.0,
    ):
        if cost < 0:
            raise ValueError(f"action {name}: negative cost {cost}")
        self.name = name
        self.pre: Condition = frozenset(pre)
        self.add: frozenset[int] = frozenset(add)
        self.delete: frozenset[int] = frozenset(delete) - self.add
        self.cost = cost
        self.achieves: Condition = frozenset(
            [a << 1 for a in self.add] + [(d << 1) | 1 for d in self.delete]
        )
        self.clobbers: Condition = frozenset(lit ^ 1 for lit in self.achieves)

    def applicable(self, state: State) -> bool:
        return condition_holds(self.pre, state)

    def apply(self, state: State) -> State:
        """The successor state (the caller checks applicability)."""
        return (state - self.delete) | self.add

    def regress(self, condition: Condition) -> Condition | None:
        """The regression of ``condition`` through this action, or ``None``.

        Defined when the action achieves some literal of the condition and clobbers none;
        the result ``pre ∪ (condition \\ achieves)`` is discarded when it holds a literal
        and its negation.
        """
        if self.clobbers.isdisjoint(condition) and not self.achieves.isdisjoint(condition):
            result = self.pre | (condition - self.achieves)
            if consistent(result):
                return result
        return None

    def __repr__(self) -> str:
        return f"Action({self.name!r}, cost={self.cost})"


@dataclass
class Task:
    """A ground planning task: atoms, actions, initial state, goal, optional mutex groups.

    ``mutex_groups`` are sets of atom ids of which at most one holds in any reachable state;
    the planner discards conditions that require two atoms of one group.

    ``negations`` maps a predicate to the predicate of its *explicit* negation, for domains
    written the way the paper's reference code writes them (``Not On(a,b)`` is an atom of its
    own, so ``On`` and ``Not On`` may both hold or both be false): a goal literal ``~On(a,b)``
    then means the atom ``NotOn(a,b)``.
    """

    atoms: AtomTable
    actions: list[Action]
    init: State
    goal: Formula | None = None
    mutex_groups: tuple[frozenset[int], ...] = ()
    name: str = "task"
    negations: dict[str, str] = field(default_factory=dict)
    #: Data other layers derive from the task once and keep with it (the planner's h_max).
    derived: dict[str, object] = field(default_factory=dict, repr=False, compare=False)
    _achievers: dict[int, list[int]] | None = field(default=None, repr=False, compare=False)
    _achievers_by_cost: tuple[dict[int, list[int]], list[Action]] | None = field(
        default=None, repr=False, compare=False)

    def with_actions(self, actions: list[Action], name: str | None = None) -> Task:
        """The same task (own atom table) with other actions, e.g. other costs."""
        return Task(AtomTable(self.atoms.names()), actions, self.init, self.goal, self.mutex_groups,
                    name=name or self.name, negations=dict(self.negations))

    def with_init(self, init: Iterable[int]) -> Task:
        """The same task starting in another state. The atom table and actions are shared
        (and the achiever indexes, which depend on the actions only); ``derived`` starts empty,
        since what is kept there may depend on the initial state (``dataclasses.replace``
        would share the original's dict, and every later entry with it)."""
        return Task(self.atoms, self.actions, frozenset(init), self.goal, self.mutex_groups, name=self.name,
                    negations=self.negations, _achievers=self._achievers,
                    _achievers_by_cost=self._achievers_by_cost)

    def literal(self, literal: Literal) -> int:
        """The signed literal of a logic literal, interning its atom when new."""
        negation = None if literal.positive else self.negations.get(literal.atom.predicate)
        if negation is not None:
            literal = Literal(Atom(negation, literal.atom.args), True)
        atom = self.atoms.id(str(literal.atom))
        if atom is None:
            log.warning("goal atom %s is not mentioned by any action or the initial state", literal.atom)
            atom = self.atoms.intern(str(literal.atom))
        return (atom << 1) | (0 if literal.positive else 1)

    def goal_terms(self, goal: Formula | None = None) -> list[Condition]:
        """The goal's DNF as conditions, in DNF order."""
        formula = self.goal if goal is None else goal
        if formula is None:
            raise ValueError("the task has no goal")
        return self.conditions(dnf(formula))

    def conditions(self, terms: DNF) -> list[Condition]:
        """The terms as conditions; atoms the task does not know are added, with one warning."""
        unknown = sorted({str(lit.atom) for term in terms for lit in term if str(lit.atom) not in self.atoms})
        if unknown:
            shown = ", ".join(unknown[:5]) + (f" and {len(unknown) - 5:,} more" if len(unknown) > 5 else "")
            log.warning("%d goal atom(s) are not mentioned by any action or the initial state: %s",
                        len(unknown), shown)
            for name in unknown:
                self.atoms.intern(name)
        return [frozenset(self.literal(lit) for lit in term) for term in terms]

    def achievers(self) -> dict[int, list[int]]:
        """Index: signed literal → indices of the actions that achieve it (built once)."""
        if self._achievers is None:
            index: defaultdict[int, list[int]] = defaultdict(list)
            for i, action in enumerate(self.actions):
                for lit in action.achieves:
                    index[lit].append(i)
            self._achievers = dict(index)
        return self._achievers

    def achievers_by_cost(self) -> tuple[dict[int, list[int]], list[Action]]:
        """Index (built once): the actions ranked cheapest first (ties in task order), and for
        every signed literal the ranks of its achievers. OBTEA takes a condition's achievers in
        rank order, so that it can stop before the dear ones once the search is decided."""
        if self._achievers_by_cost is None:
            ranked = sorted(self.actions, key=lambda action: action.cost)  # stable: ties keep task order
            index: defaultdict[int, list[int]] = defaultdict(list)
            for rank, action in enumerate(ranked):
                for lit in action.achieves:
                    index[lit].append(rank)
            self._achievers_by_cost = (dict(index), ranked)
        return self._achievers_by_cost

    def condition_text(self, condition: Iterable[int]) -> list[str]:
        """A condition's literals as sorted strings."""
        texts = [self.atoms.literal_text(lit) for lit in condition]
        return sorted(texts, key=lambda s: (s.lstrip("~"), s.startswith("~")))

    def state_text(self, state: Iterable[int]) -> list[str]:
        return sorted(self.atoms.name(a) for a in state)

    def parse_literal(self, text: str) -> int:
        """A signed literal from ``P(a)`` / ``~P(a)`` text (atom interned when new)."""
        lit = Literal.from_text(text)
        return self.literal(lit)

