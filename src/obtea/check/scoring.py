"""Scoring a BehaviorTree.CPP tree written by anyone against a domain, a problem and a goal.

:func:`check_tree` answers what a person handed an LLM-written (or hand-written, or
exported) tree wants to know:

* **valid**: BehaviorTree.CPP builds it and ticks it without an error (structure problems are
  listed with their lines);
* **grounded**: every custom leaf maps to one of the task's conditions or actions
  (:class:`~obtea.bt.leaf_grounding.LeafGrounder`); each leaf that maps to nothing is listed;
* **reaches the goal** from the initial state when ticked in BehaviorTree.CPP the ordinary
  way over a simulated robot (:func:`~obtea.bt.btcpp_sim.simulate`; each action is done in
  the tick that starts it, so a plain sequence of actions runs in one tick), or in py_trees for py_trees' XML (:func:`~obtea.bt.pytrees_xml.simulate_pytrees_xml`),
  with its root status, ticks, executed cost and actions, next to the OBTEA optimum;
* **coverage**: the share of sampled reachable start states from which it reaches the goal,
  and in how many of them at the optimal cost. The optimum of a start state is OBTEA's
  optimal cost planned from it. The states obtea's own tree (planned from the initial state,
  under the contract's goal guard: :func:`~obtea.bt.export.btcpp.guarded_tree`) covers, and
  its cost from each, are reported too: an exported tree reaches the goal from all of them at
  that cost, which is the optimum from the initial state and may exceed it elsewhere (OBTEA
  stops expanding once the initial state is covered).
"""

from __future__ import annotations

import logging
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

from ..bt import Node, Status, execute
from ..bt.btcpp_sim import simulate
from ..bt.btcpp_xml import BtcppDocument
from ..bt.export.btcpp import guarded_tree
from ..bt.leaf_grounding import Grounded, LeafGrounder
from ..bt.simulation import SimulatedWorld
from ..errors import ObteaError, UnreachableGoalError
from ..planning import plan
from ..strips import State, Task
from .sampling import reachable_states

if TYPE_CHECKING:
    from ..domain.model import Domain

log = logging.getLogger(__name__)


@dataclass
class StartResult:
    """The tree ticked from one start state, next to the optimum from there."""

    status: str
    reached: bool
    ticks: int
    cost: float
    actions: list[str]
    optimum: float | None  # None: the goal is unreachable from that state
    #: obtea's tree (planned from the initial state, under the contract's goal guard) from here;
    #: None where it does not reach the goal
    obtea_tree_cost: float | None

    @property
    def optimal(self) -> bool:
        return self.reached and self.optimum is not None and abs(self.cost - self.optimum) < 1e-9


@dataclass
class CheckReport:
    """Everything :func:`check_tree` found; :meth:`to_json` is the ``obtea check --json`` object."""

    source: str
    valid: bool
    problems: list[str]
    leaves: int
    ungrounded: list[dict[str, Any]]
    initial: StartResult | None
    samples: list[StartResult] = field(default_factory=list)
    dialect: str = "btcpp"
    #: how the grounded leaves were matched: ports, flat, name or position (LeafGrounder)
    matched: dict[str, int] = field(default_factory=dict)

    @property
    def grounded(self) -> bool:
        return not self.ungrounded

    @property
    def reaches_goal(self) -> bool:
        return self.initial is not None and self.initial.reached

    def coverage(self) -> dict[str, Any]:
        states = self.samples
        reached = [s for s in states if s.reached]
        covered = [s for s in states if s.obtea_tree_cost is not None]
        return {
            "states": len(states),
            "reached": len(reached),
            "coverage": len(reached) / len(states) if states else None,
            "optimal": sum(s.optimal for s in states),
            "solvable": sum(s.optimum is not None for s in states),
            "obtea_covers": len(covered),
            "reached_where_obtea_covers": sum(s.reached for s in covered),
            "same_cost_as_obtea_tree": sum(s.reached and s.cost == s.obtea_tree_cost for s in covered),
        }

    def to_json(self) -> dict[str, Any]:
        def start(result: StartResult | None) -> dict[str, Any] | None:
            return None if result is None else {**asdict(result), "optimal": result.optimal}

        return {
            "tree": self.source,
            "dialect": self.dialect,
            "valid": self.valid,
            "problems": self.problems,
            "grounded": self.grounded,
            "leaves": self.leaves,
            "matched": self.matched,
            "ungrounded": self.ungrounded,
            "reaches_goal": self.reaches_goal,
            "initial": start(self.initial),
            "samples": self.coverage(),
        }


def check_tree(
    document: BtcppDocument,
    task: Task,
    domain: Domain | None = None,
    *,
    samples: int = 20,
    seed: int = 0,
    tick_limit: int = 500,
) -> CheckReport:
    """Score ``document`` on ``task`` (its goal must be set); see the module docstring."""
    if task.goal is None:
        raise ObteaError("checking a tree needs a goal; give --goal FORMULA")
    grounder = LeafGrounder(task, domain)
    groundings = {n: grounder.ground(leaf) for n, leaf in enumerate(document.leaves)}
    ungrounded = [
        {"line": leaf.line, "leaf": leaf.label, "name": leaf.name, "reason": groundings[n]}
        for n, leaf in enumerate(document.leaves) if isinstance(groundings[n], str)
    ]
    report = CheckReport(str(document.path or document.main), not document.problems, list(document.problems),
                         len(document.leaves), ungrounded, None, dialect=document.dialect)
    for grounded in groundings.values():
        if isinstance(grounded, Grounded):
            report.matched[grounded.how] = report.matched.get(grounded.how, 0) + 1
    if document.problems:
        return report
    try:
        obtea_tree = guarded_tree(plan(task).tree, task)
    except UnreachableGoalError:
        obtea_tree = None
    if document.dialect == "pytrees" and document.path is None:
        raise ObteaError("py_trees' XML is checked from a file (read_btcpp_file)")
    try:
        report.initial = _run(document, task, task.init, grounder, groundings, obtea_tree, tick_limit)
        for state in reachable_states(task, samples, seed):
            report.samples.append(_run(document, task, state, grounder, groundings, obtea_tree, tick_limit))
    except _Refused as err:
        report.valid = False
        report.problems.append(str(err))
    return report


class _Refused(ObteaError):
    """BehaviorTree.CPP (or py_trees) refuses to build the tree, or fails while ticking it."""


def _run(
    document: BtcppDocument,
    task: Task,
    state: State,
    grounder: LeafGrounder,
    groundings: dict[int, Grounded | str],
    obtea_tree: Node | None,
    tick_limit: int,
) -> StartResult:
    """The tree ticked from ``state``, the optimum from there, and what obtea's tree costs from there."""
    start = Task(task.atoms, task.actions, state, task.goal, task.mutex_groups, name=task.name)
    world = SimulatedWorld(start)
    try:
        if document.dialect == "pytrees":
            from ..bt.pytrees_xml import simulate_pytrees_xml  # py_trees is slow to import

            run = simulate_pytrees_xml(document.path, document, world, grounder, tick_limit=tick_limit)
        else:
            run = simulate(document, world, tick_limit=tick_limit, groundings=groundings)
    except ObteaError as err:
        raise _Refused(str(err)) from None
    reached = run.status is Status.SUCCESS and world.goal_holds()
    try:
        optimum = plan(start).cost
    except UnreachableGoalError:
        optimum = None
    reference = execute(obtea_tree, state, tick_limit) if obtea_tree is not None else None
    reference_cost = reference.metrics.cost if reference is not None and reference.reached else None
    return StartResult(run.status.value, reached, run.ticks, world.metrics.cost,
                       list(world.metrics.actions), optimum, reference_cost)

