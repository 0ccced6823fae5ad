"""Ticking a behavior tree against a simulated closed-world state, with metrics (DESIGN §6).

Each tick starts at the root. An action whose preconditions hold is executed at once
(effects applied, cost paid) and returns RUNNING, which ends the tick. Execution stops when
the root returns SUCCESS (goal reached) or FAILURE, or after ``step_limit`` ticks.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Protocol

from ..strips import Action, State
from .nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence


class Status(Enum):
    SUCCESS = "success"
    FAILURE = "failure"
    RUNNING = "running"


@dataclass
class Metrics:
    """What one execution cost and how much checking it did.

    * ``cost``: sum of the costs of the executed actions;
    * ``condition_ticks``: condition nodes ticked (one per node visit);
    * ``literal_checks``: literals evaluated, short-circuiting at the first false one;
    * ``reference_condition_ticks``: the paper's counter, ``len(literals)`` per condition visit;
    * ``steps``: ticks of the root; ``actions``: names of the executed actions, in order.
    """

    cost: float = 0  # stays an int when all action costs are ints
    condition_ticks: int = 0
    literal_checks: int = 0
    reference_condition_ticks: int = 0
    steps: int = 0
    actions: list[str] = field(default_factory=list)

    def as_dict(self) -> dict:
        return {
            "cost": self.cost,
            "condition_ticks": self.condition_ticks,
            "literal_checks": self.literal_checks,
            "reference_condition_ticks": self.reference_condition_ticks,
            "steps": self.steps,
            "actions": list(self.actions),
        }


@dataclass
class Execution:
    """The outcome of :func:`execute`: final status and state, and the metrics."""

    status: Status
    state: State
    metrics: Metrics

    @property
    def reached(self) -> bool:
        return self.status is Status.SUCCESS


def tick(node: Node, state: State, metrics: Metrics) -> tuple[Status, Action | None]:
    """One tick of ``node``; returns the status and the action to execute if RUNNING."""
    if isinstance(node, Condition):
        metrics.condition_ticks += 1
        metrics.reference_condition_ticks += len(node.literals)
        for lit in node.literals:
            metrics.literal_checks += 1
            if ((lit >> 1) in state) == bool(lit & 1):
                return Status.FAILURE, None
        return Status.SUCCESS, None
    if isinstance(node, ActionNode):
        if node.action.applicable(state):
            return Status.RUNNING, node.action
        return Status.FAILURE, None
    if isinstance(node, Fallback):
        for child in node.children:
            status, action = tick(child, state, metrics)
            if status is not Status.FAILURE:
                return status, action
        return Status.FAILURE, None
    if isinstance(node, Sequence):
        for child in node.children:
            status, action = tick(child, state, metrics)
            if status is not Status.SUCCESS:
                return status, action
        return Status.SUCCESS, None
    if isinstance(node, Inverter):
        status, action = tick(node.child, state, metrics)
        if status is Status.SUCCESS:
            return Status.FAILURE, None
        if status is Status.FAILURE:
            return Status.SUCCESS, None
        return status, action
    if isinstance(node, Probe):  # last: trees without probes never get here
        node.observer.enter(node)
        status, action = tick(node.node, state, metrics)
        node.observer.leave(node, status, action)
        return status, action
    raise TypeError(f"not a behavior-tree node: {node!r}")


class Observer(Protocol):
    """Told about every visit of a probed node: ``enter`` before it is ticked, ``leave`` after.

    ``leave`` receives the node's status and, when RUNNING, the action to execute.
    """

    def enter(self, probe: Probe) -> None: ...

    def leave(self, probe: Probe, status: Status, action: Action | None) -> None: ...


@dataclass(eq=False, slots=True)
class Probe(Node):
    """Stands in for ``node`` at ``path`` (child indices from the root, ``"0"``, ``"0.2.1"``)
    and reports its visits to ``observer``; made by :func:`probed`."""

    node: Node
    path: str
    observer: Observer

    def children_of(self) -> list[Node]:
        return [self.node]


def probed(root: Node, observer: Observer) -> Probe:
    """A copy of the tree with every node wrapped in a :class:`Probe` reporting to ``observer``.

    Ticking the copy gives the same statuses, actions and metrics as ticking ``root`` (probes
    are not conditions), and tells ``observer`` each node's status by its position, so a node
    object that appears at two places is told apart. The runtime itself has no hook: ticking
    an unprobed tree costs exactly what it did.
    """

    def wrap(node: Node, path: str) -> Probe:
        if isinstance(node, Fallback):
            inner: Node = Fallback([wrap(c, f"{path}.{i}") for i, c in enumerate(node.children)])
        elif isinstance(node, Sequence):
            inner = Sequence([wrap(c, f"{path}.{i}") for i, c in enumerate(node.children)])
        elif isinstance(node, Inverter):
            inner = Inverter(wrap(node.child, f"{path}.0"))
        else:
            inner = node
        return Probe(inner, path, observer)

    return wrap(root, "0")


def execute(root: Node, state: State, step_limit: int = 500) -> Execution:
    """Tick ``root`` from ``state`` until SUCCESS, FAILURE or ``step_limit`` root ticks."""
    metrics = Metrics()
    status = Status.RUNNING
    while metrics.steps < step_limit:
        metrics.steps += 1
        status, action = tick(root, state, metrics)
        if status is not Status.RUNNING:
            break
        assert action is not None
        state = action.apply(state)
        metrics.cost += action.cost
        metrics.actions.append(action.name)
    return Execution(status, state, metrics)
