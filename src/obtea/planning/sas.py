"""A ground task in Fast Downward's translator output format (SAS+, file format version 3).

Fast Downward's driver takes such a file in place of PDDL and runs its search alone, without
the translator: the task is ground already, and re-translating it written as PDDL (thousands
of parameterless actions) costs more than searching it. Each action is an operator named
``a<index>``, whose preconditions on variables it does not change are prevail conditions (an
action that changes nothing is left out); there are no axioms.

The variables are the translator's (:func:`variables`): each mutex group given becomes one
variable whose value is the group's atom that holds (or none of them), when the actions can
be written that way; every other atom is a binary variable (value 0: the atom holds, 1: it
does not). With fewer variables and facts, each state costs the search and LM-cut less: on
elevators p05 (85 atoms in 11 groups), a quarter less time per state. The variables and the
operators come in the translator's order too (:func:`_in_causal_order`): LM-cut's ties, and
so its values, follow it.

Only the part of the task that can matter to the goal is written, pruned the way the
translator prunes its own output: first the actions whose precondition needs two atoms of one
mutex group (:func:`applicable_somewhere`; they apply in no reachable state), then the actions
irrelevant to the goal (:func:`relevant`), then the atoms outside the goal's causal ancestry
(:func:`necessary`), with the effects on them. An atom that no precondition leading to the goal reads would otherwise split every
state the search meets into copies that differ only in it: on rovers p05, four times the
states the translator's task has. On hanoi, the dropped actions move a disc from itself
(``move(d1,d1,d2)`` needs ``clear(d1)`` and ``on(d1,d1)``, which the invariant ``clear(d1)`` or
one disc on d1 excludes): 60 of the 558 operators of pfile9, all of them relaxed reachable, so
LM-cut explored them in every state.
Costs are multiplied by ``scale`` and must then be integers.
"""

from __future__ import annotations

import heapq
from collections.abc import Collection, Iterable
from dataclasses import dataclass

from ..strips import Condition, Task
from .causal_order import causal_order
from .mutex import MutexIndex


def applicable_somewhere(task: Task, groups: Iterable[frozenset[int]]) -> set[int]:
    """The indices of the actions whose precondition needs no two atoms of one of ``groups``
    (mutex groups: at most one of a group's atoms holds in any reachable state). Any other
    action applies in no reachable state, so no plan from the initial state takes it; Fast
    Downward's translator drops these operators too."""
    mutex = MutexIndex(groups)
    return {index for index, action in enumerate(task.actions) if not mutex.violated(action.pre)}


def relevant(task: Task, goal: Condition, among: Collection[int] | None = None) -> tuple[list[int], list[int]]:
    """The atoms and actions (indices, ascending) that can matter to reaching ``goal``: the
    achievers of a relevant literal are relevant, and so are their preconditions, from the
    goal's literals on (Fast Downward's translator prunes the same way). An action that
    achieves no relevant literal is on no optimal plan, and an atom no relevant literal
    names changes nothing a relevant action needs. ``among``: the actions that may be chosen
    (default all)."""
    achievers = task.achievers()
    literals = set(goal)
    queue = list(goal)
    chosen: set[int] = set()
    while queue:
        for index in achievers.get(queue.pop(), ()):
            if index not in chosen and (among is None or index in among):
                chosen.add(index)
                fresh = task.actions[index].pre - literals
                literals |= fresh
                queue.extend(fresh)
    return sorted({lit >> 1 for lit in literals}), sorted(chosen)


@dataclass(frozen=True)
class _Operator:
    """An action as the search sees it: the values it requires (atom -> 0 true, 1 false) and
    the values it changes, on atoms it requires a value of or not."""

    index: int
    required: dict[int, int]
    changed: dict[int, int]


def _operator(task: Task, index: int, atoms: set[int]) -> _Operator:
    """Action ``index`` as an operator over ``atoms`` (its effects on other atoms left out)."""
    action = task.actions[index]
    required = {lit >> 1: lit & 1 for lit in action.pre}
    effects = {atom: 0 for atom in action.add if atom in atoms}
    effects.update({atom: 1 for atom in action.delete if atom in atoms})
    changed = {atom: value for atom, value in effects.items() if required.get(atom) != value}
    return _Operator(index, required, changed)


def necessary(operators: list[_Operator], goal: Condition) -> set[int]:
    """The atoms of the goal and their ancestors in the causal graph: an atom an operator
    requires is a parent of every other atom it changes (Fast Downward's translator keeps
    these variables only). The value of any other atom never decides whether an operator
    that leads to the goal applies, so the effects on it can be left out of the task."""
    changing: dict[int, list[_Operator]] = {}
    for operator in operators:
        for target in operator.changed:
            changing.setdefault(target, []).append(operator)
    found = {lit >> 1 for lit in goal}
    stack = list(found)
    seen: set[int] = set()  # operators whose required atoms are found already
    while stack:
        for operator in changing.get(stack.pop(), ()):
            if operator.index in seen:
                continue
            seen.add(operator.index)
            for parent in operator.required:
                if parent not in found:
                    found.add(parent)
                    stack.append(parent)
    return found


@dataclass(frozen=True)
class Variable:
    """A variable of the written task: its atoms, value ``i`` meaning that ``atoms[i]`` holds;
    ``none`` (the value after them) that none of them does, when that can happen. A single
    atom is a binary variable, whose second value is the atom's negation."""

    atoms: tuple[int, ...]
    none: bool = True

    @property
    def binary(self) -> bool:
        return len(self.atoms) == 1

    @property
    def size(self) -> int:
        return len(self.atoms) + self.none


def _encodable(group: set[int], operators: list[_Operator], goal: Condition, init) -> bool:
    """True when ``group`` (a mutex group: at most one of its atoms holds in any reachable
    state) can be one variable: no precondition or goal needs one of its atoms false, no
    action needs two or adds two of them, and an action that makes one false without making
    another true requires one of them (without, the variable's new value would depend on the
    state: a conditional effect, which LM-cut does not take). Nor may the goal or the
    initial state hold two of them."""
    in_goal = [lit & 1 for lit in goal if lit >> 1 in group]
    if any(in_goal) or len(in_goal) > 1 or sum(atom in init for atom in group) > 1:
        return False
    for operator in operators:
        required = [atom for atom in operator.required if atom in group]
        if len(required) > 1 or any(operator.required[atom] for atom in required):
            return False
        added = [atom for atom, value in operator.changed.items() if value == 0 and atom in group]
        if len(added) > 1:
            return False
        if not added and not required and any(atom in group for atom in operator.changed):
            return False
    return True


def _can_empty(group: set[int], operators: list[_Operator]) -> bool:
    """True when an operator makes an atom of ``group`` false without making another true."""
    for operator in operators:
        touched = [value for atom, value in operator.changed.items() if atom in group]
        if touched and 0 not in touched:
            return True
    return False


def variables(atoms: list[int], groups: Iterable[frozenset[int]], operators: list[_Operator],
              goal: Condition, init) -> list[Variable]:
    """The written task's variables over ``atoms``: the translator's greedy choice, the group
    with the most atoms not yet in a variable first (the first given among equals), each
    group that can be one variable (:func:`_encodable`) taken, and each atom left over a
    binary variable."""
    left = set(atoms)
    touching: dict[int, list[_Operator]] = {}
    for operator in operators:
        for atom in {*operator.required, *operator.changed}:
            touching.setdefault(atom, []).append(operator)
    pending = [set(group) & left for group in groups]
    heap = [(-len(group), number) for number, group in enumerate(pending) if len(group) > 1]
    heapq.heapify(heap)
    chosen: list[Variable] = []
    while heap:
        size, number = heapq.heappop(heap)
        group = pending[number] = pending[number] & left
        if len(group) != -size:  # atoms of it went to a larger group since
            if len(group) > 1:
                heapq.heappush(heap, (-len(group), number))
            continue
        near = list({op.index: op for atom in group for op in touching.get(atom, ())}.values())
        if not _encodable(group, near, goal, init):
            continue
        members = tuple(sorted(group))
        chosen.append(Variable(members, none=_can_empty(group, near) or not any(atom in init for atom in members)))
        left -= group
    chosen += [Variable((atom,)) for atom in sorted(left)]
    return sorted(chosen, key=lambda variable: variable.atoms[0])


def _conditions_and_effects(operator: _Operator, where: dict[int, tuple[int, int]],
                            written: list[Variable]) -> tuple[dict[int, int], dict[int, int]]:
    """The operator's required values and new values, by variable number."""
    required: dict[int, int] = {}
    for atom, value in operator.required.items():
        number, position = where[atom]
        required[number] = position + value  # a binary variable's value 1 is the atom's negation
    changed: dict[int, int] = {}
    for atom, value in operator.changed.items():
        if atom not in where:
            continue
        number, position = where[atom]
        variable = written[number]
        if value == 0:
            changed[number] = position  # over a deleted atom's "none"
        elif variable.binary:
            changed[number] = 1
        elif required.get(number) == position:
            # none of the group's atoms holds any more, unless the operator adds another one
            changed.setdefault(number, len(variable.atoms))
        # else: the atom is false already (the operator requires another atom of its group)
    return required, {number: value for number, value in changed.items() if required.get(number) != value}


def _positions(written: list[Variable]) -> dict[int, tuple[int, int]]:
    """Each written atom's variable number and value."""
    return {atom: (number, position) for number, variable in enumerate(written)
            for position, atom in enumerate(variable.atoms)}


def _in_causal_order(written: list[Variable], operators: list[_Operator], goal: Condition,
                     names: list[str]) -> tuple[list[Variable], list[tuple[dict[int, int], dict[int, int]]]]:
    """The variables as the translator orders them: first numbered by their atoms' names (a
    group's atoms sorted by name, in lower case as the translator reads them), then ordered
    along the causal graph (:mod:`.causal_order`, whose ties follow that numbering); and each
    operator's required and new values (:func:`_conditions_and_effects`) by the variables'
    numbers in that order."""
    def key(atom: int) -> str:
        return names[atom].lower()

    written = sorted((Variable(tuple(sorted(variable.atoms, key=key)), variable.none) for variable in written),
                     key=lambda variable: [key(atom) for atom in variable.atoms])
    where = _positions(written)
    arcs = [_conditions_and_effects(operator, where, written) for operator in operators]
    order = causal_order(len(written), arcs, {where[lit >> 1][0] for lit in goal})
    renumber = {old: new for new, old in enumerate(order)}
    arcs = [({renumber[n]: v for n, v in required.items()}, {renumber[n]: v for n, v in changed.items()})
            for required, changed in arcs]
    return [written[number] for number in order], arcs


def task_to_sas(task: Task, goal: Condition, scale: int = 1, groups: Iterable[frozenset[int]] = ()) -> str:
    """The SAS+ text of the part of ``task`` that can matter to ``goal`` (a condition over the
    task's atoms): operator ``a<i>`` is the task's action ``i``, with its effects on the
    atoms written (those :func:`necessary` keeps). ``groups`` are mutex groups, of which at most
    one atom holds in any reachable state, that may become variables: pass only groups that
    are invariants of the task (an atom written as the value of a wrong one would be assumed
    false whenever another of the group's atoms is made true, and an action needing two atoms
    of a wrong one would be left out)."""
    groups = list(groups)
    candidates, chosen = relevant(task, goal, applicable_somewhere(task, groups))
    candidate_set = set(candidates)
    operators = [op for op in (_operator(task, index, candidate_set) for index in chosen) if op.changed]
    kept = necessary(operators, goal)
    operators = [op for op in operators if any(atom in kept for atom in op.changed)]
    names = task.atoms.names()
    written, arcs = _in_causal_order(variables([atom for atom in candidates if atom in kept], groups, operators,
                                               goal, task.init), operators, goal, names)
    where = _positions(written)
    lines = ["begin_version", "3", "end_version", "begin_metric", "1", "end_metric", str(len(written))]
    for number, variable in enumerate(written):
        texts = [names[atom].replace("\n", " ") for atom in variable.atoms]
        values = [f"Atom {text}" for text in texts]
        if variable.none:
            values.append(f"NegatedAtom {texts[0]}" if variable.binary else "<none of those>")
        lines += ["begin_variable", f"var{number}", "-1", str(variable.size), *values, "end_variable"]
    lines.append("0")  # mutex groups: the search does not use them
    lines.append("begin_state")
    for variable in written:
        holding = [position for position, atom in enumerate(variable.atoms) if atom in task.init]
        lines.append(str(holding[0] if holding else len(variable.atoms)))
    lines.append("end_state")
    targets = sorted((where[lit >> 1][0], where[lit >> 1][1] + (lit & 1)) for lit in goal)
    lines += ["begin_goal", str(len(targets)), *(f"{number} {value}" for number, value in targets), "end_goal"]
    text: list[str] = []
    count = 0
    in_order = sorted(zip(operators, arcs, strict=True), key=lambda pair: task.actions[pair[0].index].name.lower())
    for operator, (required, changed) in in_order:  # the translator's order
        if not changed:
            continue  # deletes only atoms its group's required atom rules out already: changes nothing
        prevail = sorted((number, value) for number, value in required.items() if number not in changed)
        action = task.actions[operator.index]
        cost = action.cost * scale
        if abs(cost - round(cost)) > 1e-9:
            raise ValueError(f"action {action.name} costs {action.cost}: not an integer once scaled by {scale}")
        count += 1
        text += ["begin_operator", f"a{operator.index}", str(len(prevail)),
                 *(f"{number} {value}" for number, value in prevail), str(len(changed)),
                 *(f"0 {number} {required.get(number, -1)} {value}" for number, value in sorted(changed.items())),
                 str(round(cost)), "end_operator"]
    lines += [str(count), *text, "0"]  # no axioms
    return "\n".join(lines) + "\n"
