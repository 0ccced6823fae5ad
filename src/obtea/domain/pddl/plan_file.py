"""Plans in the IPC format: one ``(action arg ...)`` line per step and a cost comment.

This is what Fast Downward writes and VAL reads::

    (pick ball1 rooma left)
    (move rooma roomb)
    ; cost = 2 (unit cost)

The cost line says ``unit cost`` when every action of the task costs 1, ``general cost``
otherwise, as Fast Downward does.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from pathlib import Path

from ...errors import ObteaError
from ...fileio import atomic_write_text
from ...strips import Task

_GROUND_NAME = re.compile(r"^([^()\s]+)\(([^()]*)\)$")
_STEP = re.compile(r"^\(\s*([^()\s]+)((?:\s+[^()\s]+)*)\s*\)$")


def ipc_step(action_name: str) -> str:
    """``pick(ball1,rooma)`` → ``(pick ball1 rooma)``; a name without arguments → ``(name)``."""
    match = _GROUND_NAME.match(action_name.strip())
    if match is None:
        return f"({action_name.strip()})"
    args = [a.strip() for a in match.group(2).split(",") if a.strip()]
    return f"({' '.join([match.group(1), *args])})"


def format_ipc_plan(task: Task, plan: Sequence[str], cost: float) -> str:
    """The IPC plan text of ``plan`` (task action names) with its ``cost``."""
    unit = all(action.cost == 1 for action in task.actions)
    shown = int(cost) if float(cost).is_integer() else cost
    lines = [ipc_step(name) for name in plan]
    lines.append(f"; cost = {shown} ({'unit' if unit else 'general'} cost)")
    return "\n".join(lines) + "\n"


def write_ipc_plan(task: Task, plan: Sequence[str], cost: float, path: str | Path) -> None:
    """Write the plan file atomically."""
    try:
        atomic_write_text(path, format_ipc_plan(task, plan, cost))
    except OSError as err:
        raise ObteaError(f"{path}: cannot write the plan ({err.strerror})") from None


def parse_ipc_plan(text: str, source: str = "<plan>") -> list[tuple[str, tuple[str, ...]]]:
    """The steps of an IPC plan as ``(action, args)``, lower-cased (PDDL names are
    case-insensitive); ``;`` comments and blank lines are skipped."""
    steps = []
    for number, line in enumerate(text.splitlines(), 1):
        line = line.split(";", 1)[0].strip()
        if not line:
            continue
        match = _STEP.match(line)
        if match is None:
            raise ObteaError(f"{source}:{number}: not a plan step '(action arg ...)': {line!r}")
        steps.append((match.group(1).lower(), tuple(match.group(2).lower().split())))
    return steps
