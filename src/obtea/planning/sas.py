"""A ground task in Fast Downward's translator output format (SAS+, file format version 3).

Fast Downward's driver takes such a file in place of PDDL and runs its search alone, without
the translator: the task is ground already, and re-translating it written as PDDL (thousands
of parameterless actions) costs more than searching it. Each atom is a binary variable
(value 0: the atom holds, 1: it does not), each action an operator named ``a<index>``, whose
preconditions on atoms it does not change are prevail conditions (an action that changes no
atom is left out); there are no mutex groups or axioms.

Only the part of the task that can matter to the goal is written, pruned the way Fast
Downward's translator prunes its own output: first the actions relevant to the goal
(:func:`relevant`), then the atoms outside the goal's causal ancestry (:func:`necessary`),
with the effects on them. An atom that no precondition leading to the goal reads would
otherwise split every state the search meets into copies that differ only in it: on rovers
p05, four times the states the translator's task has.
Costs are multiplied by ``scale`` and must then be integers.
"""

from __future__ import annotations

from dataclasses import dataclass

from ..strips import Condition, Task


def relevant(task: Task, goal: Condition) -> tuple[list[int], list[int]]:
    """The atoms and actions (indices, ascending) that can matter to reaching ``goal``: the
    achievers of a relevant literal are relevant, and so are their preconditions, from the
    goal's literals on (Fast Downward's translator prunes the same way). An action that
    achieves no relevant literal is on no optimal plan, and an atom no relevant literal
    names changes nothing a relevant action needs."""
    achievers = task.achievers()
    literals = set(goal)
    queue = list(goal)
    chosen: set[int] = set()
    while queue:
        for index in achievers.get(queue.pop(), ()):
            if index not in chosen:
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
    parents: dict[int, set[int]] = {}
    for operator in operators:
        for target in operator.changed:
            parents.setdefault(target, set()).update(atom for atom in operator.required if atom != target)
    found = {lit >> 1 for lit in goal}
    stack = list(found)
    while stack:
        for parent in parents.get(stack.pop(), ()):
            if parent not in found:
                found.add(parent)
                stack.append(parent)
    return found


def task_to_sas(task: Task, goal: Condition, scale: int = 1) -> str:
    """The SAS+ text of the part of ``task`` that can matter to ``goal`` (a condition over the
    task's atoms): operator ``a<i>`` is the task's action ``i``, with its effects on the
    atoms written (those :func:`necessary` keeps)."""
    candidates, chosen = relevant(task, goal)
    candidate_set = set(candidates)
    operators = [op for op in (_operator(task, index, candidate_set) for index in chosen) if op.changed]
    kept = necessary(operators, goal)
    atoms = [atom for atom in candidates if atom in kept]
    variable = {atom: number for number, atom in enumerate(atoms)}
    names = task.atoms.names()
    lines = ["begin_version", "3", "end_version", "begin_metric", "1", "end_metric", str(len(atoms))]
    for atom in atoms:
        text = names[atom].replace("\n", " ")
        lines += ["begin_variable", f"var{variable[atom]}", "-1", "2", f"Atom {text}", f"NegatedAtom {text}",
                  "end_variable"]
    lines.append("0")  # mutex groups
    lines.append("begin_state")
    lines += ["0" if atom in task.init else "1" for atom in atoms]
    lines.append("end_state")
    lines += ["begin_goal", str(len(goal)), *(f"{variable[lit >> 1]} {lit & 1}" for lit in sorted(goal)),
              "end_goal"]
    written: list[str] = []
    count = 0
    for operator in operators:
        changed = {variable[atom]: value for atom, value in operator.changed.items() if atom in variable}
        if not changed:
            continue  # changes only atoms the goal does not depend on: on no optimal plan
        # every atom the operator requires is an ancestor of the atoms it changes: written
        required = {variable[atom]: value for atom, value in operator.required.items()}
        prevail = sorted((var, value) for var, value in required.items() if var not in changed)
        action = task.actions[operator.index]
        cost = action.cost * scale
        if abs(cost - round(cost)) > 1e-9:
            raise ValueError(f"action {action.name} costs {action.cost}: not an integer once scaled by {scale}")
        count += 1
        written += ["begin_operator", f"a{operator.index}", str(len(prevail)),
                    *(f"{v} {value}" for v, value in prevail), str(len(changed)),
                    *(f"0 {var} {required.get(var, -1)} {value}" for var, value in sorted(changed.items())),
                    str(round(cost)), "end_operator"]
    lines += [str(count), *written, "0"]  # no axioms
    return "\n".join(lines) + "\n"
