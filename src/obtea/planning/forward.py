"""An optimal forward plan for a goal: the cost bound and the spine of plan-guided expansion.

Two engines give it:

* **Fast Downward** (``up-fast-downward``, the package obtea cross-checks its costs with), its
  search binary run on the ground task written in its translator's output format (:mod:`.sas`;
  the search alone runs, the task being ground already; the driver only where the binary is not
  where the package keeps it, :func:`~obtea.domain.pddl.fast_downward.solve_sas_file`): A* with LM-cut,
  optimal. The task's actions are written under their index (``a0``, ``a1``, …), so every
  step of Fast Downward's plan names exactly one ground action of the task, conditional-effect
  variants included; a goal of several DNF terms becomes one goal atom that a zero-cost action per term
  achieves, so one search finds the cheapest term. Costs that are not integers are scaled by
  the smallest power of ten that makes them integers (up to 10^6; beyond, the engine is not
  used). The time limit Fast Downward gets is what is left of the planning call's, or of this
  process's CPU-time limit (``RLIMIT_CPU``); its memory limit is this process's address-space
  limit. Its files live in a temporary folder removed afterwards.
* **obtea's own A*** over complete states, with h_max recomputed for every state
  (admissible and consistent), when Fast Downward is not installed or cannot take the task.

``OBTEA_FORWARD_PLANNER=fast-downward|astar`` forces one engine (``auto``, the default, takes
Fast Downward when it is installed).
"""

from __future__ import annotations

import heapq
import itertools
import logging
import math
import os
import resource
import tempfile
import time
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

from ..errors import BackendError, LimitExceededError, ObteaError
from ..strips import Action, AtomTable, Condition, State, Task, condition_holds
from .heuristic import hmax_values, relaxation_of
from .limits import Budget
from .sas import task_to_sas

log = logging.getLogger(__name__)

ENGINES: tuple[str, ...] = ("auto", "fast-downward", "astar")
#: The environment variable that forces an engine.
ENGINE_VARIABLE = "OBTEA_FORWARD_PLANNER"
#: The largest power of ten by which non-integer costs are scaled for Fast Downward.
MAX_COST_SCALE = 10 ** 6
_GOAL_ATOM = "obtea_goal_reached"


@dataclass
class ForwardPlan:
    """An optimal plan from the initial state: its actions (of the task), cost, the engine
    that found it (``fast-downward`` or ``astar``) and the seconds it took."""

    actions: list[Action]
    cost: float
    engine: str
    seconds: float


def optimal_plan(task: Task, terms: list[Condition], budget: Budget | None = None,
                 engine: str | None = None, mutex_groups: Iterable[frozenset[int]] = ()) -> ForwardPlan | None:
    """An optimal plan from ``task.init`` to a state satisfying one of ``terms``, or ``None``
    when none can be reached. ``engine`` (default: :data:`ENGINE_VARIABLE`, else ``auto``) is
    one of :data:`ENGINES`. ``mutex_groups``, invariants of the task, may become Fast
    Downward's multi-valued variables (:func:`~obtea.planning.sas.task_to_sas`)."""
    engine = engine or os.environ.get(ENGINE_VARIABLE) or "auto"
    if engine not in ENGINES:
        raise ObteaError(f"unknown forward planner {engine!r} ({ENGINE_VARIABLE}); expected one of "
                         f"{', '.join(ENGINES)}")
    started = time.perf_counter()
    if engine != "astar":
        scale = _cost_scale(task)
        available = _fast_downward_installed()
        if engine == "fast-downward" and not available:
            raise BackendError("the forward plan needs Fast Downward (the up-fast-downward package)")
        if engine == "fast-downward" and scale is None:
            raise BackendError("Fast Downward needs integer costs, and these are not decimals of up to 6 places")
        if available and scale is not None:
            actions = fast_downward_plan(task, terms, scale, budget, mutex_groups)
            return _plan(task, actions, "fast-downward", started)
        log.info("forward plan by obtea's A*: %s", "Fast Downward is not installed" if not available
                 else "the costs cannot be scaled to integers")
    return _plan(task, astar_plan(task, terms, budget), "astar", started)


def _plan(task: Task, actions: list[Action] | None, engine: str, started: float) -> ForwardPlan | None:
    if actions is None:
        return None
    return ForwardPlan(actions, math.fsum(a.cost for a in actions), engine, time.perf_counter() - started)


def _fast_downward_installed() -> bool:
    from ..domain.pddl.fast_downward import fast_downward_available

    return fast_downward_available()


def _cost_scale(task: Task) -> int | None:
    """The smallest power of ten that makes every action cost an integer (None past 10^6)."""
    scale = 1
    while scale <= MAX_COST_SCALE:
        if all(abs(a.cost * scale - round(a.cost * scale)) < 1e-9 for a in task.actions):
            return scale
        scale *= 10
    return None


def fast_downward_plan(task: Task, terms: list[Condition], scale: int = 1, budget: Budget | None = None,
                       mutex_groups: Iterable[frozenset[int]] = ()) -> list[Action] | None:
    """Fast Downward's optimal plan as the task's actions (``None``: proven unreachable), on
    the task written with ``mutex_groups`` (invariants of it) as multi-valued variables.

    Raises :class:`~obtea.errors.LimitExceededError` when it runs out of time or memory and
    :class:`~obtea.errors.BackendError` when it fails otherwise.
    """
    from ..domain.pddl.fast_downward import solve_sas_file

    written, goal = _single_goal_task(task, terms)
    time_limit, memory_mb = _limits_left(budget)
    with tempfile.TemporaryDirectory(prefix="obtea-guide-") as folder:
        sas_file = Path(folder, "task.sas")
        sas_file.write_text(task_to_sas(written, goal, scale, mutex_groups))
        result = solve_sas_file(sas_file, time_limit=time_limit, memory_mb=memory_mb)
    if result.status == "UNSOLVABLE_PROVEN":
        return None
    if result.status in ("TIMEOUT", "OUT_OF_MEMORY"):
        what = "time" if result.status == "TIMEOUT" else "memory"
        raise LimitExceededError(f"planning stopped: Fast Downward ran out of {what} finding the optimal plan "
                                 f"that guides the expansion ({_limit_text(time_limit, memory_mb)})")
    if result.status != "SOLVED_OPTIMALLY":
        raise BackendError(f"Fast Downward failed to plan the guided expansion's spine: {result.error}")
    plan = []
    for step in result.plan:
        index = int(step.strip("() ").lower().removeprefix("a"))
        if index < len(task.actions):  # the goal actions come after the task's
            plan.append(task.actions[index])
    return plan


def _single_goal_task(task: Task, terms: list[Condition]) -> tuple[Task, Condition]:
    """The task and, for several terms, a goal atom that a zero-cost action per term (after
    the task's actions) makes true; and the goal to write. The written operators are named by
    action index (:func:`~obtea.planning.sas.task_to_sas`); the actions keep their names, by
    which the operators are ordered."""
    if len(terms) == 1:
        return task, terms[0]
    names = list(task.atoms.names())
    goal_atom = len(names)
    table = AtomTable([*names, _GOAL_ATOM])
    actions = [*task.actions, *(Action(f"{_GOAL_ATOM}_{i}", term, [goal_atom], [], 0.0)
                                for i, term in enumerate(terms))]
    return Task(table, actions, task.init, name=task.name), frozenset({goal_atom << 1})


def time_left(budget: Budget | None) -> float | None:
    """Seconds left to plan: the least of the planning call's wall time left and this process's
    CPU time left (its children's included); None without a limit."""
    candidates = []
    if budget is not None and budget.deadline is not None:
        candidates.append(budget.deadline - time.monotonic())
    soft_cpu, _ = resource.getrlimit(resource.RLIMIT_CPU)
    if soft_cpu != resource.RLIM_INFINITY:
        # the limit is this process's; the children it ran count against the same budget
        used = [resource.getrusage(who) for who in (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN)]
        candidates.append(soft_cpu - sum(u.ru_utime + u.ru_stime for u in used))
    return min(candidates) if candidates else None


def _limits_left(budget: Budget | None) -> tuple[float | None, int | None]:
    """The time Fast Downward may take (:func:`time_left`) and its memory (this process's
    address-space limit), in MB."""
    time_limit = time_left(budget)
    if time_limit is not None and time_limit < 1:
        raise LimitExceededError("planning stopped: no time is left for the forward plan that guides "
                                 "the expansion (raise it with --time-limit)")
    soft_as, _ = resource.getrlimit(resource.RLIMIT_AS)
    memory_mb = None if soft_as == resource.RLIM_INFINITY else soft_as // (1024 * 1024)
    return time_limit, memory_mb


def _limit_text(time_limit: float | None, memory_mb: int | None) -> str:
    parts = [f"{time_limit:.0f} s" if time_limit is not None else "no time limit",
             f"{memory_mb} MB" if memory_mb is not None else "no memory limit"]
    return ", ".join(parts)


def astar_plan(task: Task, terms: list[Condition], budget: Budget | None = None) -> list[Action] | None:
    """obtea's forward A* over complete states with h_max from each state: an optimal plan
    from ``task.init`` to a state satisfying a term, or ``None`` when none can be reached.

    h_max of a state is the cheapest relaxed cost of its dearest goal literal, for the term
    where that is least; it is recomputed for every state generated (a few numpy passes), so
    this engine suits the small tasks and the machines without Fast Downward.
    """
    arrays = relaxation_of(task)
    literal_count = 2 * len(task.atoms)

    def estimate(state: State) -> float:
        true = [atom << 1 if atom in state else (atom << 1) | 1 for atom in range(len(task.atoms))]
        values = hmax_values(arrays, true)
        return min((max((values[lit] for lit in term if lit < literal_count), default=0.0)
                    if all(lit < literal_count for lit in term) else math.inf) for term in terms)

    def reached(state: State) -> bool:
        return any(condition_holds(term, state) for term in terms)

    start = task.init
    best: dict[State, float] = {start: 0.0}
    parent: dict[State, tuple[State, Action]] = {}
    counter = itertools.count()
    h0 = estimate(start)
    if h0 == math.inf:
        return None
    frontier = [(h0, next(counter), 0.0, start)]
    closed: set[State] = set()
    while frontier:
        _, _, g, state = heapq.heappop(frontier)
        if state in closed or g > best[state]:
            continue
        if budget is not None:
            budget.check(len(best))
        if reached(state):
            return _path(parent, state)
        closed.add(state)
        for action in task.actions:
            if not action.applicable(state):
                continue
            successor = action.apply(state)
            cost = g + action.cost
            if cost >= best.get(successor, math.inf):
                continue
            h = estimate(successor)
            if h == math.inf:
                continue
            best[successor] = cost
            parent[successor] = (state, action)
            closed.discard(successor)
            heapq.heappush(frontier, (cost + h, next(counter), cost, successor))
    return None


def _path(parent: dict[State, tuple[State, Action]], state: State) -> list[Action]:
    steps = []
    while state in parent:
        state, action = parent[state]
        steps.append(action)
    steps.reverse()
    return steps
