"""The JSON-lines execution log: a header, one line per node status, one per tick, an end line.

::

    {"type": "header", "format": "obtea-runlog", "version": 1, "task": ..., "instruction": ...,
     "goal": "...", "dnf": [[...]], "init": [...], "tree": {DESIGN §5 JSON}, "step_limit": 500}
    {"type": "status", "tick": 1, "path": "0.1.0", "node": "Holding(Coffee)", "status": "failure"}
    ...
    {"type": "tick", "tick": 1, "status": "running", "action": "MoveTo(CoffeeStation)",
     "action_cost": 10, "total_cost": 10, "added": [...], "removed": [...]}
    {"type": "end", "status": "success", "reached": true, "cost": 29, ..., "actions": [...]}

Status lines of a tick come in the order the nodes finished (children before parents, the root
last); ``path`` is the node's position (``"0"`` the root, ``"0.2"`` its third child). Each tick
starts from the root with every node idle (DESIGN §6), so a node's status line is its change
from idle in that tick. ``added``/``removed`` are the atoms the tick's action made true/false.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from ...errors import ObteaError
from ...fileio import atomic_write_text, read_text_file
from ..runtime import Status
from ..serialize import to_json
from .trace import RunTrace, TickRecord, goal_summary

FORMAT = "obtea-runlog"
VERSION = 1


@dataclass
class RunLog:
    """A JSON-lines log read back: the header object, the ticks, and the end line's object."""

    header: dict[str, Any]
    ticks: list[TickRecord] = field(default_factory=list)
    end: dict[str, Any] = field(default_factory=dict)


def run_log(trace: RunTrace, instruction: str | None = None, step_limit: int = 500) -> RunLog:
    """The :class:`RunLog` of a recorded run: what :func:`write_jsonl` writes and
    :func:`read_jsonl` gives back."""
    task = trace.task
    goal, terms = goal_summary(task)
    header = {
        "type": "header", "format": FORMAT, "version": VERSION, "task": task.name,
        "instruction": instruction, "goal": goal, "dnf": terms, "init": task.state_text(trace.states[0]),
        "tree": to_json(trace.tree, task), "step_limit": step_limit,
    }
    run = trace.execution
    end = {"type": "end", "status": run.status.value, "reached": run.reached, **run.metrics.as_dict()}
    return RunLog(header, list(trace.ticks), end)


def jsonl_lines(log: RunLog) -> list[str]:
    """The log as JSON lines (without newlines)."""
    labels = {path: label for path, label, _kind in tree_nodes(log.header["tree"])}
    lines = [_dump(log.header)]
    for record in log.ticks:
        for path, status in record.visits:
            lines.append(_dump({"type": "status", "tick": record.tick, "path": path, "node": labels[path],
                                "status": status.value}))
        lines.append(_dump({
            "type": "tick", "tick": record.tick, "status": record.status.value, "action": record.action,
            "action_cost": record.action_cost, "total_cost": record.total_cost,
            "added": record.added, "removed": record.removed,
        }))
    lines.append(_dump(log.end))
    return lines


def tree_nodes(tree: dict[str, Any]) -> list[tuple[str, str, str]]:
    """``(path, label, type)`` of every node of a DESIGN §5 JSON tree, depth first (parents
    first). A label is ``fallback``, ``sequence``, ``inverter``, the action's name, or the
    condition's literals joined by `` & `` (``true`` when empty)."""
    found: list[tuple[str, str, str]] = []
    stack: list[tuple[dict[str, Any], str]] = [(tree, "0")]
    while stack:
        item, path = stack.pop()
        if not isinstance(item, dict):
            raise ObteaError(f"the log's tree has a node at {path} that is not a JSON object")
        kind = item.get("type", "")
        if kind == "condition":
            literals = item.get("literals", [])
            if not isinstance(literals, list) or not all(isinstance(text, str) for text in literals):
                raise ObteaError(f"the log's tree has a condition at {path} whose literals are not a list of names")
            label = " & ".join(literals) or "true"
        elif kind == "action":
            label = str(item.get("name"))
        else:
            label = str(kind)
        found.append((path, label, kind))
        children = item.get("children", []) if "child" not in item else [item["child"]]
        if not isinstance(children, list):
            raise ObteaError(f"the log's tree has a node at {path} whose children are not a list")
        stack.extend((child, f"{path}.{i}") for i, child in reversed(list(enumerate(children))))
    return found


def write_jsonl(path: str | Path, trace: RunTrace, instruction: str | None = None, step_limit: int = 500) -> None:
    """Write the JSON-lines log of ``trace`` to ``path`` (atomically)."""
    lines = jsonl_lines(run_log(trace, instruction, step_limit))
    atomic_write_text(path, "".join(line + "\n" for line in lines))


def read_jsonl(path: str | Path) -> RunLog:
    """Read a JSON-lines log back; a malformed line (also a header whose tree is malformed, or a
    status of a node the tree does not have) is an :class:`ObteaError` naming file and line."""
    text = read_text_file(path, "the log")
    log: RunLog | None = None
    paths: set[str] = set()  # the nodes of the header's tree
    visits: list[tuple[str, Status]] = []
    for number, line in enumerate(text.splitlines(), start=1):
        if not line.strip():
            continue
        where = f"{path}:{number}"
        try:
            item = json.loads(line)
        except json.JSONDecodeError as err:
            raise ObteaError(f"{where}:{err.colno}: invalid JSON: {err.msg}") from None
        kind = item.get("type") if isinstance(item, dict) else None
        if log is None:
            if kind != "header" or item.get("format") != FORMAT:
                raise ObteaError(f"{where}: not an obtea run log (the first line must be its header)")
            if item.get("version") != VERSION:
                raise ObteaError(f"{where}: log version {item.get('version')!r} is not supported (expected {VERSION})")
            if not isinstance(item.get("tree"), dict) or not isinstance(item.get("init"), list):
                raise ObteaError(f"{where}: the header has no tree or no initial state")
            try:
                paths = {node_path for node_path, _label, _kind in tree_nodes(item["tree"])}
            except ObteaError as err:
                raise ObteaError(f"{where}: {err}") from None
            log = RunLog(item)
            continue
        try:
            if kind == "status":
                visits.append((str(item["path"]), Status(item["status"])))
                if visits[-1][0] not in paths:
                    raise ObteaError(f"{where}: node {visits[-1][0]} is not in the log's tree")
            elif kind == "tick":
                log.ticks.append(TickRecord(
                    int(item["tick"]), Status(item["status"]), visits, item["action"], item["action_cost"],
                    item["total_cost"], list(item["added"]), list(item["removed"]),
                ))
                visits = []
            elif kind == "end":
                log.end = item
            else:
                raise ObteaError(f"{where}: unknown line type {kind!r}")
        except (KeyError, TypeError, ValueError) as err:
            raise ObteaError(f"{where}: malformed {kind} line ({err})") from None
    if log is None:
        raise ObteaError(f"{path}: empty log")
    if visits:
        raise ObteaError(f"{path}: the log ends inside tick {len(log.ticks) + 1} (truncated?)")
    return log


def _dump(item: dict[str, Any]) -> str:
    return json.dumps(item, ensure_ascii=False, separators=(",", ":"))
