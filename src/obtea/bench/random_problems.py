"""The paper's first-order random test sets (its Table of cases 0-9).

A problem is about one object ``o`` out of ``objects``. Its condition predicates are the ids
``0 .. cond_predicates-1``; an atom is a predicate on an object, named ``P3(o17)``.
It is generated, all from one random stream, as:

1. a random start state (each predicate kept with probability ½) and the task object;
2. a *main path* of 10 action schemas, each built from the current state: preconditions a
   random subset of the state, add effects a random subset of the other predicates, delete
   effects a random subset of the predicates not added, a cost 0-100, and a random set of
   valid objects (always including the task object); the state advances through each one;
3. ``extra_action_predicates`` more schemas, each built from a fresh random state;
4. every schema grounded on each of its valid objects (``a4(o17)``);
5. with ``max_copies`` > 0, each main-path schema gets 0..max_copies extra copies on the task
   object only, each with a fresh cost 1-100 (``a4_copy2(o17)``): parallel paths of different
   costs, where a cost-blind planner pays more;
6. the goal is the last new state of the main path (its true predicates, on the task object).

The random draws are the reference generator's, one for one, so ``seed`` 1 gives the paper's
problems: the same sizes (Literals / States / Actions) and the same start, goal and costs.
That needs two details. The sets of small integers are built with the same operations as the
reference builds them, because ``random.sample`` draws from a set in its iteration order, and
CPython's order for small integers depends on how a set was built. And sets are passed to
``random.sample`` as tuples, which is what Python before 3.11 did itself.

The figures reported per problem follow the reference:

* **Literals**: distinct ground atoms mentioned in some action's pre, add or delete set;
* **States**: over the states the generator visits (start, main path, and each extra schema's
  random state and successor), the number of valid objects of the schema that produced each
  *new* state, summed: a size proxy, not a count of reachable states;
* **Actions**: ground actions, copies included.
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from dataclasses import dataclass

from ..logic import Atom, Formula
from ..logic.formula import conjunction
from ..strips import Action, AtomTable, Task, positive

MAIN_PATH_LENGTH = 10


@dataclass(frozen=True)
class RandomCase:
    """The parameters of one random test set.

    ``action_predicates`` (the paper's |Pa|) is the main path's 10 schemas plus the extra ones.
    """

    objects: int
    cond_predicates: int
    extra_action_predicates: int
    max_copies: int

    def __post_init__(self) -> None:
        if self.objects < 2:
            raise ValueError("a random case needs at least 2 objects")
        if self.cond_predicates < 1:
            raise ValueError("a random case needs at least 1 condition predicate")
        if self.extra_action_predicates < 0 or self.max_copies < 0:
            raise ValueError("extra action predicates and copies cannot be negative")

    @property
    def action_predicates(self) -> int:
        return MAIN_PATH_LENGTH + self.extra_action_predicates

    def label(self) -> str:
        return (f"O={self.objects} Pc={self.cond_predicates} "
                f"Pa={self.action_predicates} MAC={self.max_copies}")


# The paper's cases 0-9: (|O|, |Pc|, |Pa|, MAC) with |Pa| = 10 + extra action predicates.
CASES: dict[int, RandomCase] = {
    0: RandomCase(100, 10, 0, 0),
    1: RandomCase(100, 10, 40, 0),
    2: RandomCase(500, 50, 40, 0),
    3: RandomCase(100, 10, 0, 5),
    4: RandomCase(100, 30, 0, 5),
    5: RandomCase(100, 50, 0, 5),
    6: RandomCase(100, 50, 20, 5),
    7: RandomCase(100, 50, 40, 5),
    8: RandomCase(300, 50, 40, 5),
    9: RandomCase(500, 50, 40, 5),
}


@dataclass(frozen=True)
class Schema:
    """A lifted action: predicate ids it needs, adds and deletes, its cost and valid objects.

    ``objects`` keeps the order the actions are grounded in.
    """

    number: int
    pre: frozenset[int]
    add: frozenset[int]
    delete: frozenset[int]
    cost: int
    objects: tuple[int, ...]


@dataclass(frozen=True)
class Copy:
    """An extra copy of main-path schema ``number`` on the task object, with its own cost."""

    number: int
    copy: int
    cost: int


@dataclass(frozen=True)
class RandomProblem:
    """One generated problem, compact enough to send to a worker process.

    ``index`` is the problem's position in its sequence (0-based); ``states`` is the
    reference's state figure, which only the generator can compute.
    """

    case: RandomCase
    seed: int
    index: int
    task_object: int
    start: frozenset[int]
    goal: frozenset[int]
    schemas: tuple[Schema, ...]
    copies: tuple[Copy, ...]
    states: int

    @property
    def name(self) -> str:
        return f"random-{self.index}"

    @property
    def action_count(self) -> int:
        return sum(len(s.objects) for s in self.schemas) + len(self.copies)

    @property
    def literal_count(self) -> int:
        """Distinct ground atoms mentioned by some action (copies add none: their schemas
        are already grounded on the task object)."""
        per_object: dict[int, set[int]] = {}
        for schema in self.schemas:
            mentioned = schema.pre | schema.add | schema.delete
            if not mentioned:
                continue
            for obj in schema.objects:
                per_object.setdefault(obj, set()).update(mentioned)
        return sum(len(ids) for ids in per_object.values())

    def figures(self) -> dict[str, int]:
        """Literals / States / Actions, as the paper's table reports them."""
        return {"literals": self.literal_count, "states": self.states, "actions": self.action_count}

    def goal_formula(self) -> Formula | None:
        """The goal as a conjunction of atoms; ``None`` when the goal state is empty (then
        every state satisfies it)."""
        parts: list[Formula] = [_atom(p, self.task_object) for p in sorted(self.goal)]
        return conjunction(parts) if parts else None

    def to_task(self) -> Task:
        """The ground STRIPS task, actions in the reference's order (schemas, then copies)."""
        atoms = AtomTable()
        tables: dict[int, dict[int, int]] = {}  # object -> predicate -> atom id

        def ids(predicates: frozenset[int], obj: int) -> list[int]:
            table = tables.get(obj)
            if table is None:
                table = tables[obj] = {}
            found = []
            for predicate in sorted(predicates):
                atom = table.get(predicate)
                if atom is None:
                    atom = table[predicate] = atoms.intern(_atom_name(predicate, obj))
                found.append(atom)
            return found

        ids(frozenset(range(self.case.cond_predicates)), self.task_object)  # the task's atoms first

        def holds(predicates: frozenset[int], obj: int) -> list[int]:
            return [positive(atom) for atom in ids(predicates, obj)]

        actions: list[Action] = []
        for schema in self.schemas:
            for obj in schema.objects:
                actions.append(Action(f"a{schema.number}(o{obj})", holds(schema.pre, obj),
                                      ids(schema.add, obj), ids(schema.delete, obj), schema.cost))
        by_number = {schema.number: schema for schema in self.schemas}
        for extra in self.copies:
            schema, obj = by_number[extra.number], self.task_object
            actions.append(Action(f"a{extra.number}_copy{extra.copy}(o{obj})", holds(schema.pre, obj),
                                  ids(schema.add, obj), ids(schema.delete, obj), extra.cost))
        init = frozenset(ids(self.start, self.task_object))
        return Task(atoms, actions, init, self.goal_formula(), name=self.name)


def _atom_name(predicate: int, obj: int) -> str:
    return f"P{predicate}(o{obj})"


def _atom(predicate: int, obj: int) -> Atom:
    return Atom(f"P{predicate}", (f"o{obj}",))


class _Draws:
    """The reference's random draws, in its order, over sets built the way it builds them."""

    def __init__(self, rng: random.Random, case: RandomCase):
        self.rng = rng
        self.case = case
        self.predicates = set(range(case.cond_predicates))
        # never changes, so one tuple serves every draw (same iteration order as the set)
        self.object_pool = tuple(set(range(case.objects)))

    def random_state(self) -> set[int]:
        state = set()
        for predicate in range(self.case.cond_predicates):
            if self.rng.random() > 0.5:
                state.add(predicate)
        return state

    def schema(self, state: set[int], task_object: int | None) -> tuple[set, set, set, set]:
        """pre, add, delete and valid objects of a schema drawn from ``state``."""
        rng = self.rng
        pre = set(rng.sample(tuple(state), rng.randint(0, len(state))))
        add_pool = self.predicates - pre
        add = set(rng.sample(tuple(add_pool), rng.randint(0, len(add_pool))))
        delete_pool = self.predicates - add
        delete = set(rng.sample(tuple(delete_pool), rng.randint(0, len(delete_pool))))
        valid = set(rng.sample(self.object_pool, rng.randint(1, self.case.objects - 1)))
        if task_object is not None:
            valid.add(task_object)
        return pre, add, delete, valid


def generate(case: RandomCase, count: int, seed: int = 1) -> Iterator[RandomProblem]:
    """The first ``count`` problems of ``case`` from ``seed``, in sequence.

    One random stream runs through all problems, so the first k problems of a longer run
    are exactly the problems of a run with ``count=k``.
    """
    draws = _Draws(random.Random(seed), case)
    for index in range(count):
        yield _problem(draws, seed, index)


def _problem(draws: _Draws, seed: int, index: int) -> RandomProblem:
    rng, case = draws.rng, draws.case
    start = draws.random_state()
    state = set(list(start))  # noqa: C414 the reference deep-copies the start state, which rebuilds it so
    seen = {frozenset(state)}  # the states visited so far (membership only: order is not drawn)
    goal = state
    task_object = rng.randint(0, case.objects - 1)
    state_figure = 0
    schemas: list[Schema] = []

    def add_schema(pre: set, add: set, delete: set, valid: set, cost: int) -> None:
        schemas.append(Schema(len(schemas) + 1, frozenset(pre), frozenset(add),
                              frozenset(delete), cost, tuple(valid)))

    def visit(visited: set, valid: set) -> bool:
        """Count a state the generator reaches; True when it is new."""
        nonlocal state_figure
        key = frozenset(visited)
        if key in seen:
            return False
        seen.add(key)
        state_figure += len(valid)
        return True

    for _ in range(MAIN_PATH_LENGTH):
        pre, add, delete, valid = draws.schema(state, task_object)
        add_schema(pre, add, delete, valid, rng.randint(0, 100))
        state = (state | add) - delete
        if visit(state, valid):
            goal = state  # the goal is the last new state of the main path

    for _ in range(case.extra_action_predicates):
        state = draws.random_state()
        pre, add, delete, valid = draws.schema(state, None)
        add_schema(pre, add, delete, valid, rng.randint(0, 100))
        visit(state, valid)
        visit((state | add) - delete, valid)

    copies: list[Copy] = []
    if case.max_copies:
        for schema in schemas[:MAIN_PATH_LENGTH]:
            for number in range(1, rng.randint(0, case.max_copies) + 1):
                copies.append(Copy(schema.number, number, rng.randint(1, 100)))

    return RandomProblem(case, seed, index, task_object, frozenset(start), frozenset(goal),
                         tuple(schemas), tuple(copies), state_figure)
