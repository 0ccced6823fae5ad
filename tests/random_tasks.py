"""Small random STRIPS tasks and an independent brute-force optimum, for planner tests.

The brute force is a forward uniform-cost (Dijkstra) search over complete states; it shares
no code with the planners beyond the task model.
"""

from __future__ import annotations

import heapq
import itertools
import random

from obtea.logic import And, Atom, Formula, Not, Or, evaluate
from obtea.strips import Action, AtomTable, State, Task


def random_formula(rng: random.Random, names: list[str], depth: int = 2) -> Formula:
    """A random formula with ~, & and | over the given atom names."""
    if depth == 0 or rng.random() < 0.3:
        atom: Formula = Atom(rng.choice(names))
        return Not(atom) if rng.random() < 0.3 else atom
    parts = tuple(random_formula(rng, names, depth - 1) for _ in range(rng.randint(2, 3)))
    node: Formula = And(parts) if rng.random() < 0.5 else Or(parts)
    return Not(node) if rng.random() < 0.15 else node


def random_task(seed: int, atoms: int = 6, actions: int = 10) -> Task:
    """A task with negative preconditions, zero-cost actions, action copies and a formula goal."""
    rng = random.Random(seed)
    names = [f"p{i}" for i in range(atoms)]
    table = AtomTable(names)
    result: list[Action] = []
    for k in range(actions):
        pre = {}
        for atom in rng.sample(range(atoms), rng.randint(0, 3)):
            pre[atom] = rng.random() < 0.7
        add = set(rng.sample(range(atoms), rng.randint(1, 2)))
        delete = set(rng.sample(range(atoms), rng.randint(0, 2))) - add
        signed = [(a << 1) | (0 if positive else 1) for a, positive in pre.items()]
        cost = rng.choice([0, 1, 1, 2, 3, 5, 8])
        result.append(Action(f"a{k}", signed, add, delete, cost))
        if rng.random() < 0.25:  # a copy of the same action with another cost
            result.append(Action(f"a{k}_copy", signed, add, delete, rng.randint(0, 9)))
    init = frozenset(a for a in range(atoms) if rng.random() < 0.4)
    goal = random_formula(rng, names)
    return Task(table, result, init, goal)


def brute_force_cost(task: Task, goal: Formula, start: State | None = None) -> float | None:
    """The cheapest cost from ``start`` (default init) to a state satisfying ``goal``."""
    names = task.atoms

    def satisfied(state: State) -> bool:
        return evaluate(goal, {Atom.from_text(names.name(a)) for a in state})

    start = task.init if start is None else start
    best = {start: 0.0}
    counter = itertools.count()
    frontier = [(0.0, next(counter), start)]
    while frontier:
        cost, _, state = heapq.heappop(frontier)
        if cost > best[state]:
            continue
        if satisfied(state):
            return cost
        for action in task.actions:
            if all(((lit >> 1) in state) != bool(lit & 1) for lit in action.pre):
                succ = (state - action.delete) | action.add
                new = cost + action.cost
                if new < best.get(succ, float("inf")):
                    best[succ] = new
                    heapq.heappush(frontier, (new, next(counter), succ))
    return None


def all_states(task: Task) -> list[State]:
    atoms = range(len(task.atoms))
    return [
        frozenset(a for a, bit in zip(atoms, bits) if bit)
        for bits in itertools.product((0, 1), repeat=len(task.atoms))
    ]


def random_grouped_task(seed: int, groups: int = 3, free: int = 2, actions: int = 12) -> Task:
    """A task whose atoms are mostly values of a few mutex groups (a robot's place, what a
    hand holds), each group an invariant by construction, and its groups: an action moves a
    group from one atom to another (from any, deleting them all), or empties it; it may need
    atoms of other groups and free atoms, positive or negative (a negative one on a group's
    atom keeps the group from being one multi-valued variable); now and then one needs two
    atoms of one group, and applies in no reachable state. The goal is a formula."""
    rng = random.Random(seed)
    members = [[f"g{g}v{v}" for v in range(rng.randint(2, 4))] for g in range(groups)]
    names = [name for group in members for name in group] + [f"f{i}" for i in range(free)]
    table = AtomTable(names)
    ids = [[table.intern(name) for name in group] for group in members]
    free_ids = [table.intern(f"f{i}") for i in range(free)]
    result: list[Action] = []
    for k in range(actions):
        moved = rng.randrange(groups)
        pre: dict[int, bool] = {}
        source = rng.choice([None, *ids[moved]])
        if source is not None:
            pre[source] = True
        if rng.random() < 0.8:
            target = rng.choice(ids[moved])
            add = {target}
            delete = {source} - add if source is not None else set(ids[moved]) - add
        else:
            add, delete = set(), {source} if source is not None else set(ids[moved])
        for other in rng.sample(range(groups), rng.randint(0, 2)):
            if other != moved:
                pre[rng.choice(ids[other])] = rng.random() < 0.85
        if rng.random() < 0.15:
            for atom in rng.sample(rng.choice(ids), 2):
                pre[atom] = True
        for atom in rng.sample(free_ids, rng.randint(0, len(free_ids))):
            choice = rng.random()
            if choice < 0.4:
                pre[atom] = choice < 0.25
            elif choice < 0.7:
                add.add(atom)
            else:
                delete.add(atom)
        signed = [(a << 1) | (0 if positive else 1) for a, positive in pre.items()]
        result.append(Action(f"a{k}", signed, add, delete - add, rng.choice([0, 1, 1, 2, 3, 5])))
    init = frozenset([rng.choice(group) for group in ids if rng.random() < 0.85]
                     + [atom for atom in free_ids if rng.random() < 0.4])
    goal = random_formula(rng, names)
    return Task(table, result, init, goal, tuple(frozenset(group) for group in ids))
