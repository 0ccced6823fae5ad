"""A ground task in Fast Downward's translator output format (SAS+, file format version 3).

Fast Downward's driver takes such a file in place of PDDL and runs its search alone, without
the translator: the task is ground already, and re-translating it written as PDDL (thousands
of parameterless actions) costs more than searching it. Each atom is a binary variable
(value 0: the atom holds, 1: it does not), each action an operator named ``a<index>``, whose
preconditions on atoms it does not change are prevail conditions (an action that changes no
atom is left out); there are no mutex groups or axioms. Only the part of the task relevant to
the goal is written (:func:`relevant`). Costs are multiplied by ``scale`` and must then be integers.
"""

from __future__ import annotations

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


def task_to_sas(task: Task, goal: Condition, scale: int = 1) -> str:
    """The SAS+ text of the part of ``task`` relevant to ``goal`` (a condition over the task's
    atoms): operator ``a<i>`` is the task's action ``i``."""
    atoms, chosen = relevant(task, goal)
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
    operators: list[str] = []
    count = 0
    for index in chosen:
        action = task.actions[index]
        required = {variable[lit >> 1]: lit & 1 for lit in action.pre}
        effects = {variable[atom]: 0 for atom in action.add if atom in variable}
        effects.update({variable[atom]: 1 for atom in action.delete if atom in variable})
        changed = {var: value for var, value in effects.items() if required.get(var) != value}
        if not changed:
            continue  # changes nothing: on no optimal plan (and the search refuses it)
        prevail = sorted((var, value) for var, value in required.items() if var not in changed)
        cost = action.cost * scale
        if abs(cost - round(cost)) > 1e-9:
            raise ValueError(f"action {action.name} costs {action.cost}: not an integer once scaled by {scale}")
        count += 1
        operators += ["begin_operator", f"a{index}", str(len(prevail)), *(f"{v} {value}" for v, value in prevail),
                      str(len(changed)),
                      *(f"0 {var} {required.get(var, -1)} {value}" for var, value in sorted(changed.items())),
                      str(round(cost)), "end_operator"]
    lines += [str(count), *operators, "0"]  # no axioms
    return "\n".join(lines) + "\n"
