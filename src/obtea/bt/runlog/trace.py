"""A run with every node status of every tick: what the execution logs and the viewer show.

:func:`record_run` ticks the tree exactly like :func:`obtea.bt.execute` (same statuses,
actions and metrics) through a probed copy (:func:`obtea.bt.runtime.probed`), and keeps, for
each tick, the status of every node visited — by its path in the tree (``"0"`` is the root,
``"0.1.0"`` the first child of its second child) — the action executed and the change of the
world state.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ...logic import dnf, term_text, to_text
from ...strips import Action, State, Task
from ..nodes import Node
from ..runtime import Execution, Probe, Status, execute, probed


@dataclass
class TickRecord:
    """One tick: the statuses of the nodes it visited (post-order: children before parents,
    so the last one is the root's), the action executed (when RUNNING) and its effect."""

    tick: int
    status: Status
    visits: list[tuple[str, Status]] = field(default_factory=list)
    action: str | None = None
    action_cost: float = 0
    total_cost: float = 0
    added: list[str] = field(default_factory=list)
    removed: list[str] = field(default_factory=list)


@dataclass
class RunTrace:
    """A recorded run: the tree and task, the outcome, and one :class:`TickRecord` per tick.

    ``states[k]`` is the state that tick ``k + 1`` saw; the last entry is the final state.
    """

    tree: Node
    task: Task
    execution: Execution
    ticks: list[TickRecord]
    states: list[State]


class _Recorder:
    """The observer of a probed run: collects the visits of each tick and applies its action."""

    def __init__(self, task: Task, state: State):
        self.task = task
        self.state = state
        self.states = [state]
        self.ticks: list[TickRecord] = []
        self.visits: list[tuple[str, Status]] = []
        self.total: float = 0

    def enter(self, probe: Probe) -> None:
        pass

    def leave(self, probe: Probe, status: Status, action: Action | None) -> None:
        self.visits.append((probe.path, status))
        if probe.path == "0":
            self._end_tick(status, action)

    def _end_tick(self, status: Status, action: Action | None) -> None:
        record = TickRecord(len(self.ticks) + 1, status, self.visits)
        self.visits = []
        if status is Status.RUNNING and action is not None:
            after = action.apply(self.state)
            self.total += action.cost
            record.action, record.action_cost, record.total_cost = action.name, action.cost, self.total
            record.added = self.task.state_text(after - self.state)
            record.removed = self.task.state_text(self.state - after)
            self.state = after
            self.states.append(after)
        else:
            record.total_cost = self.total
        self.ticks.append(record)


def record_run(tree: Node, task: Task, init: State | None = None, step_limit: int = 500) -> RunTrace:
    """Execute ``tree`` from ``init`` (default: the task's) and record every tick."""
    start = task.init if init is None else init
    recorder = _Recorder(task, start)
    execution = execute(probed(tree, recorder), start, step_limit)
    return RunTrace(tree, task, execution, recorder.ticks, recorder.states)


def goal_summary(task: Task) -> tuple[str | None, list[list[str]]]:
    """The task's goal as text and its DNF as lists of literal texts (``None, []`` without a goal)."""
    if task.goal is None:
        return None, []
    return to_text(task.goal), [term_text(term) for term in dnf(task.goal)]
