"""Reading and writing the ground problem file of DESIGN §4 (JSON).

```json
{"actions": [{"name": "PickUp(Coffee)", "pre": ["RobotNear(Coffee)", "~Holding(Coffee)"],
              "add": ["Holding(Coffee)"], "del": ["HandEmpty"], "cost": 2}],
 "init": ["RobotNear(Coffee)", "HandEmpty"],
 "goal": "Holding(Coffee) | On(Tea,Table1)"}
```
Every problem is reported with the file and the field it is in; nothing is guessed.
"""

from __future__ import annotations

import json
import logging
import math
import re
from pathlib import Path
from typing import Any

from ..errors import GoalSyntaxError, ProblemFileError, abbreviate
from ..fileio import atomic_write_text, parse_json, read_text_file
from ..logic import Atom, Formula, atoms, parse_goal, to_text
from .task import Action, AtomTable, Task

log = logging.getLogger(__name__)

_NAME = r"[A-Za-z0-9_][A-Za-z0-9_.\-]*"
_ATOM = re.compile(rf"^{_NAME}(\(\s*({_NAME}(\s*,\s*{_NAME})*)?\s*\))?$")
_TOP_FIELDS = {"actions", "init", "goal", "mutex_groups", "name"}
_ACTION_FIELDS = {"name", "pre", "add", "del", "cost"}


def read_problem(path: str | Path, goal: str | None = None) -> Task:
    """Load a problem file; ``goal`` (a formula) overrides or supplies the file's goal."""
    text = read_text_file(path, "the problem file", ProblemFileError)
    return problem_from_json(parse_json(text, str(path), ProblemFileError), source=str(path), goal=goal)


def problem_from_json(data: Any, source: str = "<problem>", goal: str | None = None) -> Task:
    """Build a :class:`Task` from the decoded JSON of a problem file, validating every field."""
    if not isinstance(data, dict):
        raise ProblemFileError(f"{source}: the problem must be a JSON object")
    unknown = set(data) - _TOP_FIELDS
    if unknown:
        raise ProblemFileError(
            f"{source}: unknown field {abbreviate(sorted(unknown)[0])!r}; expected {', '.join(sorted(_TOP_FIELDS))}"
        )
    if not isinstance(data.get("actions"), list):
        raise ProblemFileError(f"{source}: 'actions' must be a list of action objects")
    table = AtomTable()
    actions: list[Action] = []
    names: set[str] = set()
    for index, raw in enumerate(data["actions"]):
        action = _read_action(raw, index, table, source)
        if action.name in names:
            raise ProblemFileError(f"{source}: action {abbreviate(action.name)!r}: the name is used twice")
        names.add(action.name)
        actions.append(action)
    init = frozenset(table.intern(_atom_name(a, source, "init")) for a in _string_list(data, "init", source))
    mutexes = tuple(
        frozenset(table.intern(_atom_name(a, source, "mutex_groups")) for a in group)
        for group in _groups(data.get("mutex_groups", []), source)
    )
    for number, group in enumerate(mutexes, 1):
        if len(group & init) > 1:
            held = ", ".join(sorted(table.name(a) for a in group & init))
            raise ProblemFileError(
                f"{source}: field 'mutex_groups': group #{number} is violated by 'init' "
                f"({abbreviate(held, 200)} all hold; at most one atom of a group may be true)"
            )
    known_atoms = set(table.names())
    goal_text = goal if goal is not None else data.get("goal")
    formula: Formula | None = None
    if goal_text is not None:
        if not isinstance(goal_text, str):
            raise ProblemFileError(f"{source}: 'goal' must be a string holding a formula")
        formula = parse_task_goal(goal_text, table, source)
        unknown = [str(atom) for atom in atoms(formula) if str(atom) not in known_atoms]
        if unknown:
            _warn_unmentioned(source, unknown)
            for name in unknown:  # known from now on: planning does not warn about them again
                table.intern(name)
    return Task(table, actions, init, formula, mutexes, name=str(data.get("name", Path(source).stem)))


def _warn_unmentioned(source: str, names: list[str]) -> None:
    """One warning for the goal atoms no action and not init mention (a few of them named)."""
    if len(names) == 1:
        log.warning("%s: goal atom %s is mentioned by no action and not by init", source, abbreviate(names[0]))
        return
    shown = ", ".join(abbreviate(name) for name in names[:5])
    more = f" and {len(names) - 5:,} more" if len(names) > 5 else ""
    log.warning("%s: %d goal atoms are mentioned by no action and not by init: %s%s",
                source, len(names), shown, more)


def parse_task_goal(text: str, table: AtomTable, source: str = "<goal>") -> Formula:
    """Parse a goal over a task's atoms; dataset-style names are split by the atoms' predicates."""
    predicates = {Atom.from_text(name).predicate for name in table.names() if "(" in name}
    try:
        return parse_goal(text, predicates or None)
    except GoalSyntaxError as err:
        raise ProblemFileError(f"{source}: goal: {err}") from None


def _read_action(raw: Any, index: int, table: AtomTable, source: str) -> Action:
    where = f"{source}: action #{index + 1}"
    if not isinstance(raw, dict):
        raise ProblemFileError(f"{where}: must be an object with name, pre, add, del, cost")
    name = raw.get("name")
    if not isinstance(name, str) or not name.strip():
        raise ProblemFileError(f"{where}: 'name' must be a non-empty string")
    where = f"{source}: action {abbreviate(name)!r}"
    unknown = set(raw) - _ACTION_FIELDS
    if unknown:
        raise ProblemFileError(
            f"{where}: unknown field {abbreviate(sorted(unknown)[0])!r}; expected {', '.join(sorted(_ACTION_FIELDS))}"
        )
    pre = []
    for text in _string_list(raw, "pre", where):
        negated = text.strip().startswith("~")
        atom = table.intern(_atom_name(text.strip().lstrip("~"), where, "pre"))
        pre.append((atom << 1) | int(negated))
    effects = {}
    for key in ("add", "del"):
        ids = []
        for text in _string_list(raw, key, where):
            if text.strip().startswith("~"):
                raise ProblemFileError(
                    f"{where}: field {key!r}: {abbreviate(text)!r} is negated; {key!r} holds atoms "
                    f"(put the atom in {'del' if key == 'add' else 'add'!r} instead)"
                )
            ids.append(table.intern(_atom_name(text, where, key)))
        effects[key] = ids
    cost = raw.get("cost", 1)
    if isinstance(cost, bool) or not isinstance(cost, (int, float)) or not _finite(cost):
        raise ProblemFileError(f"{where}: field 'cost' must be a number, not {abbreviate(repr(cost))}")
    if cost < 0:
        raise ProblemFileError(f"{where}: field 'cost' is negative ({cost}); costs must be ≥ 0")
    return Action(name, pre, effects["add"], effects["del"], cost)


def _string_list(data: dict, key: str, where: str) -> list[str]:
    value = data.get(key, [])
    if not isinstance(value, list) or not all(isinstance(item, str) for item in value):
        raise ProblemFileError(f"{where}: field {key!r} must be a list of strings")
    return value


def _groups(value: Any, source: str) -> list[list[str]]:
    if not isinstance(value, list) or not all(
        isinstance(group, list) and all(isinstance(a, str) for a in group) for group in value
    ):
        raise ProblemFileError(f"{source}: field 'mutex_groups' must be a list of lists of atoms")
    return value


def _atom_name(text: str, where: str, key: str) -> str:
    text = text.strip()
    if not _ATOM.match(text):
        raise ProblemFileError(
            f"{where}: field {key!r}: {abbreviate(text)!r} is not an atom name (letters, digits, _ . -, "
            "optionally followed by (arg,...))"
        )
    return str(Atom.from_text(text))


def task_to_json(task: Task) -> dict[str, Any]:
    """The problem-file object of a task (round-trips through :func:`problem_from_json`)."""
    names = task.atoms
    data: dict[str, Any] = {
        "actions": [
            {
                "name": action.name,
                "pre": task.condition_text(action.pre),
                "add": sorted(names.name(a) for a in action.add),
                "del": sorted(names.name(a) for a in action.delete),
                "cost": action.cost,
            }
            for action in task.actions
        ],
        "init": task.state_text(task.init),
    }
    if task.goal is not None:
        data["goal"] = to_text(task.goal)
    if task.mutex_groups:
        data["mutex_groups"] = [sorted(names.name(a) for a in group) for group in task.mutex_groups]
    return data


def write_problem(task: Task, path: str | Path) -> None:
    """Write a task as a problem file, atomically."""
    atomic_write_text(path, json.dumps(task_to_json(task), indent=1) + "\n")


def _finite(number: float) -> bool:
    """Whether ``number`` is a finite float (a JSON integer of many digits is not)."""
    try:
        return math.isfinite(number)
    except OverflowError:  # an int too large for a float
        return False
