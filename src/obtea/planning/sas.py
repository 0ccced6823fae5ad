"""A ground task in Fast Downward's translator output format (SAS+, file format version 3).

Fast Downward's driver takes such a file in place of PDDL and runs its search alone, without
the translator: the task is ground already, and re-translating it written as PDDL (thousands
of parameterless actions) costs more than searching it. Each atom is a binary variable
(value 0: the atom holds, 1: it does not), each action an operator named ``a<index>``, whose
preconditions on atoms it does not change are prevail conditions (an action that changes no
atom is left out); there are no mutex groups or axioms. Costs are multiplied by ``scale`` and must then be integers.
"""

from __future__ import annotations

from ..strips import Condition, Task


def task_to_sas(task: Task, goal: Condition, scale: int = 1) -> str:
    """The SAS+ text of ``task`` with goal ``goal`` (a condition over the task's atoms)."""
    lines = ["begin_version", "3", "end_version", "begin_metric", "1", "end_metric", str(len(task.atoms))]
    for atom, name in enumerate(task.atoms.names()):
        text = name.replace("\n", " ")
        lines += ["begin_variable", f"var{atom}", "-1", "2", f"Atom {text}", f"NegatedAtom {text}",
                  "end_variable"]
    lines.append("0")  # mutex groups
    lines.append("begin_state")
    lines += ["0" if atom in task.init else "1" for atom in range(len(task.atoms))]
    lines.append("end_state")
    lines += ["begin_goal", str(len(goal)), *(f"{lit >> 1} {lit & 1}" for lit in sorted(goal)), "end_goal"]
    operators: list[str] = []
    count = 0
    for index, action in enumerate(task.actions):
        required = {lit >> 1: lit & 1 for lit in action.pre}
        effects = {atom: 0 for atom in action.add}
        effects.update({atom: 1 for atom in action.delete})
        changed = {atom: value for atom, value in effects.items() if required.get(atom) != value}
        if not changed:
            continue  # changes nothing: on no optimal plan (and the search refuses it)
        prevail = sorted((atom, value) for atom, value in required.items() if atom not in changed)
        cost = action.cost * scale
        if abs(cost - round(cost)) > 1e-9:
            raise ValueError(f"action {action.name} costs {action.cost}: not an integer once scaled by {scale}")
        count += 1
        operators += ["begin_operator", f"a{index}", str(len(prevail)), *(f"{a} {v}" for a, v in prevail),
                  str(len(changed)),
                  *(f"0 {atom} {required.get(atom, -1)} {value}" for atom, value in sorted(changed.items())),
                  str(round(cost)), "end_operator"]
    lines += [str(count), *operators, "0"]  # no axioms
    return "\n".join(lines) + "\n"
