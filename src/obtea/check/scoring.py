"""Scoring a BehaviorTree.CPP tree written by anyone against a domain, a problem and a goal.

:func:`check_tree` answers what a person handed an LLM-written (or hand-written, or
exported) tree wants to know:

* **valid**: BehaviorTree.CPP builds it and ticks it without an error (structure problems are
  listed with their lines, and so are ``SubTree`` instance paths that BehaviorTree.CPP 4.8.4
  and later refuse: :mod:`~obtea.check.subtree_paths`);
* **grounded**: every custom leaf maps to one of the task's conditions or actions
  (:class:`~obtea.bt.leaf_grounding.LeafGrounder`); each leaf that maps to nothing is listed;
* **supported**: leaves that read their ports from the blackboard (``{item}``, written by a
  ``Script`` or remapped into a ``SubTree``) cannot be grounded before the tree runs; they
  are one finding (:mod:`~obtea.check.blackboard`), not one line each;
* **reaches the goal** from the initial state when ticked in BehaviorTree.CPP the ordinary
  way over a simulated robot (:func:`~obtea.bt.btcpp_sim.simulate`), or in py_trees for
  py_trees' XML (:func:`~obtea.bt.pytrees_xml.simulate_pytrees_xml`), with its root status,
  ticks, executed cost and actions, next to the OBTEA optimum. A robot's actions take time,
  and a tree that works when each action is done in the tick that starts it may restart
  or cancel them when they take longer, so the tree is ticked once per entry of
  :data:`DURATIONS` (every action 1, 2 or 3 ticks, and 1 to 3 ticks by action): it reaches
  the goal only if it does under all of them, and the run reported is the first that fails,
  else the dearest;
* **safe**: an action the tree starts (from the initial state, under any duration) while
  its precondition is false is an error with its line (``would run PutDown(Coffee,Table2)
  while RobotNear(Table2) is false``): the simulated robot refuses it, a real one would not
  know it should;
* **coverage**: the share of sampled reachable start states from which it reaches the goal,
  and in how many of them at the optimal cost. The optimum of a start state is OBTEA's
  optimal cost planned from it. The states obtea's own tree (planned from the initial state,
  under the contract's goal guard: :func:`~obtea.bt.export.btcpp.guarded_tree`) covers, and
  its cost from each, are reported too: an exported tree reaches the goal from all of them at
  that cost, which is the optimum from the initial state and may exceed it elsewhere (OBTEA
  stops expanding once the initial state is covered).

:attr:`CheckReport.verdict` sums it up in one of :data:`VERDICTS`; ``obtea check`` exits with
the verdict's code (docs/ERRORS.md). ``limits`` bound the whole check in time (the optima are
planned within it); :mod:`~obtea.check.bounds` bounds what is read.
"""

from __future__ import annotations

import logging
import time
import zlib
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

from ..bt import Node, Status
from ..bt.btcpp_sim import simulate
from ..bt.btcpp_xml import BtcppDocument
from ..bt.export.btcpp import guarded_tree
from ..bt.incremental import execute_to_end
from ..bt.leaf_grounding import Grounded, LeafGrounder
from ..bt.simulation import SimulatedWorld
from ..errors import LimitExceededError, ObteaError, UnreachableGoalError
from ..planning import plan
from ..planning.limits import SearchLimits
from ..strips import Action, State, Task
from .blackboard import blackboard_use, reads_blackboard
from .bounds import check_expansion
from .sampling import reachable_states
from .subtree_paths import duplicate_subtree_paths

if TYPE_CHECKING:
    from ..domain.model import Domain

log = logging.getLogger(__name__)


def _one_to_three(action: Action) -> int:
    """1, 2 or 3 ticks, fixed per action name (the same in every run and on every machine)."""
    return 1 + zlib.crc32(action.name.encode()) % 3


#: How long actions take in the runs of a check: a label and the ticks of each action.
DURATIONS: tuple[tuple[str, Callable[[Action], int]], ...] = (
    ("1 tick", lambda _action: 1),
    ("2 ticks", lambda _action: 2),
    ("3 ticks", lambda _action: 3),
    ("1-3 ticks by action", _one_to_three),
)
#: The verdicts of a check, best first, with the exit code of ``obtea check``.
VERDICTS: dict[str, int] = {"optimal": 0, "suboptimal": 5, "does not reach the goal": 3, "invalid": 6}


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
    #: how long the actions took in the run reported (a label of DURATIONS)
    durations: str = "1 tick"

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
    #: the one finding about leaves that read the blackboard (None: there are none)
    unsupported: str | None = None
    #: actions started from the initial state while their precondition is false, one line each
    unsafe: list[str] = field(default_factory=list)
    #: the labels of DURATIONS the tree was ticked under
    durations: list[str] = field(default_factory=list)

    @property
    def grounded(self) -> bool:
        return not self.ungrounded and self.unsupported is None

    @property
    def verdict(self) -> str:
        """One of :data:`VERDICTS`: invalid (refused, not grounded, not supported, or running an
        action whose precondition is false), does not reach the goal, suboptimal, optimal."""
        if not self.valid or not self.grounded or self.unsafe:
            return "invalid"
        if not self.reaches_goal:
            return "does not reach the goal"
        return "optimal" if self.initial is not None and self.initial.optimal else "suboptimal"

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
            "verdict": self.verdict,
            "valid": self.valid,
            "problems": self.problems,
            "grounded": self.grounded,
            "leaves": self.leaves,
            "matched": self.matched,
            "ungrounded": self.ungrounded,
            "unsupported": self.unsupported,
            "unsafe": self.unsafe,
            "durations": self.durations,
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
    limits: SearchLimits | None = None,
) -> CheckReport:
    """Score ``document`` on ``task`` (its goal must be set); see the module docstring.

    ``limits.seconds`` bounds the whole check (a :class:`~obtea.errors.LimitExceededError`
    when it is reached), ``limits.max_conditions`` each planning of an optimum.
    """
    if task.goal is None:
        raise ObteaError("checking a tree needs a goal; give --goal FORMULA")
    clock = _Clock(limits or SearchLimits())
    grounder = LeafGrounder(task, domain)
    groundings = {n: grounder.ground(leaf) for n, leaf in enumerate(document.leaves)}
    blackboard = blackboard_use(document)
    ungrounded = [
        {"line": leaf.line, "leaf": leaf.label, "name": leaf.name, "reason": groundings[n]}
        for n, leaf in enumerate(document.leaves) if isinstance(groundings[n], str) and not reads_blackboard(leaf)
    ]
    source = str(document.path or document.main)
    problems = list(document.problems)
    if document.dialect == "btcpp":
        problems += duplicate_subtree_paths(document)
    report = CheckReport(source, not problems, problems, len(document.leaves), ungrounded,
                         None, dialect=document.dialect,
                         unsupported=None if blackboard is None else blackboard.finding(source))
    for grounded in groundings.values():
        if isinstance(grounded, Grounded):
            report.matched[grounded.how] = report.matched.get(grounded.how, 0) + 1
    if problems:
        return report
    check_expansion(document)
    try:
        obtea_tree = guarded_tree(plan(task, limits=clock.limits()).tree, task)
    except UnreachableGoalError:
        obtea_tree = None
    if document.dialect == "pytrees" and document.path is None:
        raise ObteaError("py_trees' XML is checked from a file (read_btcpp_file)")
    lines = _action_lines(document, groundings)
    report.durations = [label for label, _ in DURATIONS]
    run = _Runner(document, task, grounder, groundings, obtea_tree, tick_limit, clock)
    try:
        report.initial = run.start(task.init, unready=report.unsafe, lines=lines)
        for state in reachable_states(task, samples, seed):
            report.samples.append(run.start(state))
    except _Refused as err:
        report.valid = False
        report.problems.append(str(err))
    return report


class _Refused(ObteaError):
    """BehaviorTree.CPP (or py_trees) refuses to build the tree, or fails while ticking it."""


class _Clock:
    """The deadline of one check, from ``limits.seconds``."""

    def __init__(self, limits: SearchLimits):
        self.limits_given = limits
        self.deadline = None if limits.seconds is None else time.monotonic() + limits.seconds

    def check(self, what: str) -> None:
        if self.deadline is not None and time.monotonic() > self.deadline:
            raise LimitExceededError(f"check stopped: the time limit of {self.limits_given.seconds:g} s was "
                                     f"reached {what} (raise it with --time-limit)")

    def limits(self) -> SearchLimits:
        """The limits of one planning call within the check: the time that is left."""
        if self.deadline is None:
            return self.limits_given
        self.check("before planning an optimum")
        return SearchLimits(self.deadline - time.monotonic(), self.limits_given.max_conditions)


def _action_lines(document: BtcppDocument, groundings: dict[int, Grounded | str]) -> dict[str, int]:
    """The line of the first leaf that runs each ground action."""
    lines: dict[str, int] = {}
    for number, leaf in enumerate(document.leaves):
        grounded = groundings[number]
        if isinstance(grounded, Grounded) and grounded.action is not None:
            lines.setdefault(grounded.action.name, leaf.line)
    return lines


@dataclass
class _Runner:
    """Ticks the document from start states under every entry of :data:`DURATIONS`."""

    document: BtcppDocument
    task: Task
    grounder: LeafGrounder
    groundings: dict[int, Grounded | str]
    obtea_tree: Node | None
    tick_limit: int
    clock: _Clock

    def start(self, state: State, unready: list[str] | None = None, lines: dict[str, int] | None = None) -> StartResult:
        """The tree ticked from ``state`` under each duration, the optimum from there, and what
        obtea's tree costs from there. Starts of an action whose precondition is false are
        added to ``unready`` (one line per action, with the line of its leaf)."""
        start = Task(self.task.atoms, self.task.actions, state, self.task.goal, self.task.mutex_groups,
                     name=self.task.name)
        runs = []
        for label, duration in DURATIONS:
            world = SimulatedWorld(start, duration=duration)
            run = self._tick(world)
            reached = run.status is Status.SUCCESS and world.goal_holds()
            runs.append((reached, label, run, world))
            if unready is not None:
                self._report_unready(world, unready, lines or {})
        failed = [r for r in runs if not r[0]]
        reached, label, run, world = failed[0] if failed else max(runs, key=lambda r: r[3].metrics.cost)
        try:
            optimum = plan(start, limits=self.clock.limits()).cost
        except UnreachableGoalError:
            optimum = None
        reference_cost = None
        if self.obtea_tree is not None:
            reference = execute_to_end(self.obtea_tree, state, self.tick_limit,
                                       lambda: self.clock.check("while ticking obtea's tree"))
            reference_cost = reference.metrics.cost if reference.reached else None
        return StartResult(run.status.value, reached, run.ticks, world.metrics.cost,
                           list(world.metrics.actions), optimum, reference_cost, label)

    def _tick(self, world: SimulatedWorld):
        def on_time(_ticks: int, _world: SimulatedWorld) -> None:
            self.clock.check("while ticking the tree")

        try:
            if self.document.dialect == "pytrees":
                from ..bt.pytrees_xml import (
                    simulate_pytrees_xml,  # py_trees is slow to import
                )

                return simulate_pytrees_xml(self.document.path, self.document, world, self.grounder,
                                            tick_limit=self.tick_limit)
            return simulate(self.document, world, tick_limit=self.tick_limit, groundings=self.groundings,
                            between_ticks=on_time)
        except ObteaError as err:
            raise _Refused(str(err)) from None

    def _report_unready(self, world: SimulatedWorld, unready: list[str], lines: dict[str, int]) -> None:
        source = str(self.document.path or self.document.main)
        for action, false in world.unready:
            facts = " and ".join(f"{self.task.atoms.name(lit >> 1)} is {'true' if lit & 1 else 'false'}"
                                 for lit in false)
            message = f"{source}:{lines.get(action.name, 0)}: would run {action.name} while {facts}"
            if not any(line.startswith(f"{source}:{lines.get(action.name, 0)}: would run {action.name} ")
                       for line in unready):
                unready.append(message)
