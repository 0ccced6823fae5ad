"""Planning a whole goal: one search per DNF term, then compaction and assembly.

Each term of the goal's DNF is planned separately with fresh search state. The reachable
sub-trees go under one root fallback. With the default ``assembly="cost"``: for OBTEA in
ascending cost ``D(T_i)``, so the cheapest reachable sub-goal is the one that runs; for the
BT Expansion baseline in DNF order (it knows no costs). With ``assembly="reference"`` both
keep the terms in the order the paper's code plans them (sympy's printing order of the DNF,
:mod:`obtea.logic.sympy_order`; for OBTEA a term that holds initially first, as the code's
OBTEA then returns at once), whose assembly never sorts: the first reachable term runs, not the cheapest. Unreachable terms are dropped with a warning; when none is reachable the
goal is unreachable.
"""

from __future__ import annotations

import gc
import logging
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import partial
from typing import Any, Literal

from ..bt import ActionNode, Fallback, Node, to_json, walk
from ..bt import Condition as ConditionNode
from ..bt.incremental import execute_to_end
from ..errors import ObteaError, UnreachableGoalError, abbreviate
from ..logic import DNF, Formula, dnf, term_text
from ..logic.sympy_order import sympy_term_order
from ..strips import Task, condition_holds
from . import bt_expansion, guided, obtea
from .compaction import compact
from .forward import optimal_plan
from .guided import DEFAULT_EXTRA_BUDGET, ExtraBudget
from .heuristic import h2_of, hmax_of, relaxation_of
from .limits import SearchLimits, default_limits
from .mutex import MutexIndex
from .search import SubgoalSearch

log = logging.getLogger(__name__)

Algorithm = Literal["obtea", "bt-expansion"]
ALGORITHMS: tuple[str, ...] = ("obtea", "bt-expansion")
#: How sub-trees are ordered under the root: by cost, or as the paper's code does.
ASSEMBLIES: tuple[str, ...] = ("cost", "reference")
#: OBTEA's search order: by cost (the paper's), or A* by cost + h_max, or by cost + h^2, or
#: guided by an optimal forward plan (:mod:`.guided`).
SEARCHES: tuple[str, ...] = ("dijkstra", "astar", "astar-h2", "guided")
#: The default compaction depth: unbounded. The ablation (docs/BENCHMARKS.md, ``bench
#: compaction``) found deeper never worse, so the paper's 3 for one-term goals is not kept.
DEFAULT_COMPACTION_DEPTH = 500
#: From this many actions, the first plan on a task runs the garbage collector once after
#: building its indexes (see :func:`_index`).
COLLECT_AFTER_INDEXING = 10_000


@dataclass
class PlanResult:
    """A planned goal: the behavior tree, its cost and plan from the initial state, statistics."""

    task: Task
    dnf: list[list[str]]
    tree: Node
    uncompacted: Node
    cost: float
    plan: list[str]
    subgoals: list[SubgoalSearch]
    algorithm: str
    seconds: float
    compaction_depth: int
    stats: dict[str, Any] = field(default_factory=dict)
    mutex: MutexIndex | None = None

    def recompacted(self, depth: int) -> Node:
        """The tree this plan gives with compaction depth ``depth`` (same assembly)."""
        reachable = [s for s in self.subgoals if s.cost is not None]
        if self.stats.get("assembly", "cost") == "cost" and self.algorithm == "obtea":
            reachable.sort(key=lambda s: s.cost)
        return _assemble(_compacted(reachable, depth, self.mutex, self.algorithm))

    def to_json(self) -> dict[str, Any]:
        """The output object of DESIGN §5."""
        return {
            "goal_dnf": self.dnf,
            "cost": self.cost,
            "plan": self.plan,
            "bt": to_json(self.tree, self.task),
            "stats": self.stats,
        }


def plan(
    task: Task,
    goal: Formula | None = None,
    *,
    algorithm: str = "obtea",
    compaction_depth: int | None = None,
    use_mutexes: bool = True,
    step_limit: int | None = None,
    limits: SearchLimits | None = None,
    assembly: str = "cost",
    search: str = "dijkstra",
    extra_conditions: ExtraBudget | int = DEFAULT_EXTRA_BUDGET,
) -> PlanResult:
    """Plan ``goal`` (default: the task's goal) from ``task.init``.

    ``compaction_depth=None`` is :data:`DEFAULT_COMPACTION_DEPTH`; ``0`` disables compaction.
    Raises :class:`UnreachableGoalError` when no term is reachable, and
    :class:`~obtea.errors.LimitExceededError` when ``limits`` (default: the process-wide
    :func:`~obtea.planning.limits.default_limits`) stop the search.

    The tree is executed once from the initial state to check it; that run is allowed
    ``step_limit`` ticks, by default one per action node of the tree and sub-goal (a correct
    tree never needs more: each action leads to a condition planned before it), takes time
    linear in the plan (:func:`~obtea.bt.incremental.execute_to_end`) and counts against the
    time limit. ``assembly``
    is one of :data:`ASSEMBLIES` (module docstring), ``search`` one of :data:`SEARCHES` (A*
    also drops conditions that h_max rates unreachable from the initial state; the h_max table
    is computed within the timing on a task's first A* call and kept with the task).

    ``search="guided"`` first finds an optimal forward plan (:mod:`.forward`: Fast Downward, or
    obtea's forward A*), then grows the tree of the DNF term that plan reaches along it, with
    the conditions around it that ``extra_conditions`` allows (:class:`.guided.ExtraBudget`; an
    int N: at most N, with no time bound) (:mod:`.guided`); the other terms are not
    planned (the plan is the cheapest over all of them). BT Expansion takes no search order.
    """
    if algorithm not in ALGORITHMS:
        raise ValueError(f"unknown algorithm {algorithm!r}; expected one of {', '.join(ALGORITHMS)}")
    if assembly not in ASSEMBLIES:
        raise ValueError(f"unknown assembly {assembly!r}; expected one of {', '.join(ASSEMBLIES)}")
    if search not in SEARCHES:
        raise ValueError(f"unknown search {search!r}; expected one of {', '.join(SEARCHES)}")
    if algorithm == "bt-expansion" and search != "dijkstra":
        raise ObteaError(f"--search {search} applies to OBTEA only: BT Expansion grows its tree breadth-first "
                         "and takes no search order")
    if not isinstance(extra_conditions, ExtraBudget):
        if extra_conditions < 0:
            raise ObteaError(f"the extra conditions of a guided search must be 0 or more, not {extra_conditions}")
        extra_conditions = ExtraBudget(conditions=extra_conditions)
    formula = task.goal if goal is None else goal
    if formula is None:
        raise ObteaError(f"{task.name}: there is no goal to plan for; give one (--goal FORMULA)")
    terms = dnf(formula)
    if assembly == "reference":
        terms = _reference_order(task, terms, algorithm)
    dnf_text = [term_text(term) for term in terms]
    if not terms:
        raise UnreachableGoalError("the goal is contradictory: every DNF term holds a literal and its negation")
    conditions = task.conditions(terms)
    depth = DEFAULT_COMPACTION_DEPTH if compaction_depth is None else compaction_depth
    mutex = MutexIndex(task.mutex_groups) if use_mutexes and task.mutex_groups else None

    _index(task, algorithm, search)
    budget = (limits or default_limits()).start()
    started = time.perf_counter()
    searches = []
    stats: dict[str, Any] = {}
    with _gc_paused():
        if search == "guided":
            searches = _guided(task, conditions, mutex, budget, extra_conditions, stats)
        elif algorithm == "obtea" and search != "dijkstra":
            heuristic = hmax_of(task) if search == "astar" else h2_of(task, budget)
            subgoal = partial(obtea.plan_subgoal, heuristic=heuristic)
        elif algorithm == "obtea":
            subgoal = obtea.plan_subgoal
        else:
            subgoal = bt_expansion.plan_subgoal
        if search != "guided":
            for number, condition in enumerate(conditions, 1):
                budget.where = f" for sub-goal {number} of {len(conditions)}" if len(conditions) > 1 else ""
                searches.append(subgoal(task, condition, mutex, budget))
    reachable = [s for s in searches if s.cost is not None]
    _warn_unreachable([text for s, text in zip(searches, dnf_text) if s.cost is None], len(searches))
    if not reachable:
        raise UnreachableGoalError(f"the goal is unreachable from the initial state ({_none_reachable(dnf_text)})")
    if algorithm == "obtea" and assembly == "cost":
        reachable.sort(key=lambda s: s.cost)
    # two pauses, not one: a single pause from the searches through the compaction measured
    # 2-4x slower on random case 9 (benchmarks/planning_speed.py; the cause was not traced)
    with _gc_paused():
        tree = _assemble(_compacted(reachable, depth, mutex, algorithm))
        uncompacted = _assemble([s.tree for s in reachable])
    seconds = time.perf_counter() - started

    if step_limit is None:
        step_limit = sum(isinstance(node, ActionNode) for node in walk(tree)) + len(reachable) + 1
    run = execute_to_end(tree, task.init, step_limit, lambda: budget.check_time("while checking the planned tree"))
    if not run.reached:
        raise UnreachableGoalError(
            f"the planned tree did not reach the goal within {step_limit} ticks ({algorithm})"
        )
    if algorithm == "obtea" and assembly == "cost" and abs(run.metrics.cost - reachable[0].cost) > 1e-9 * max(1.0, abs(run.metrics.cost)):
        raise ObteaError(
            f"the tree's executed cost {run.metrics.cost:g} differs from the planned optimum "
            f"{reachable[0].cost:g}: the task's mutex groups do not hold in every reachable state "
            "(an action makes two atoms of a group true); fix them or plan with --no-mutex"
        )
    stats = {
        "seconds": seconds,
        "expanded": sum(s.expanded for s in searches),
        "explored": sum(s.explored for s in searches),
        "assembly": assembly,
        "search": search if algorithm == "obtea" else "breadth-first",
        **stats,
    }
    return PlanResult(
        task=task,
        dnf=dnf_text,
        tree=tree,
        uncompacted=uncompacted,
        cost=run.metrics.cost,
        plan=run.metrics.actions,
        subgoals=searches,
        algorithm=algorithm,
        seconds=seconds,
        compaction_depth=depth,
        stats=stats,
        mutex=mutex,
    )


def _guided(task: Task, conditions: list, mutex: MutexIndex | None, budget, extra: ExtraBudget,
            stats: dict[str, Any]) -> list[SubgoalSearch]:
    """The guided search's one sub-goal search: the term the optimal forward plan reaches,
    grown along that plan (no term is reachable: an empty list). ``stats`` gets the forward
    plan's engine, cost and seconds."""
    # the groups the search trusts (none with use_mutexes off) are the forward plan's too
    forward = optimal_plan(task, conditions, budget, mutex_groups=task.mutex_groups if mutex is not None else ())
    if forward is None:
        return []
    state = task.init
    for action in forward.actions:
        if not action.applicable(state):
            raise ObteaError(f"the forward plan's step {action.name} is not applicable where the plan "
                             "reaches it: the plan is not valid for this task")
        state = action.apply(state)
    reached = [c for c in conditions if condition_holds(c, state)]
    if not reached:
        raise ObteaError("the forward plan does not reach the goal")
    stats.update(forward_planner=forward.engine, forward_cost=forward.cost, forward_seconds=forward.seconds,
                 forward_length=len(forward.actions), extra_budget=extra.describe())
    if len(conditions) > 1:
        log.info("guided search: the optimal plan reaches %d of %d DNF terms; the tree is grown for the first",
                 len(reached), len(conditions))
    return [guided.plan_subgoal(task, reached[0], forward.actions, hmax_of(task), mutex, budget, extra,
                                forward.seconds)]


def _index(task: Task, algorithm: str, search: str) -> None:
    """Build the action indexes the planner needs: part of the task, built once, outside the
    timing.

    The first time, on a task of :data:`COLLECT_AFTER_INDEXING` actions or more, the cyclic
    garbage collector then runs once. The task's objects and its indexes (millions, the indexes
    allocated with the collector paused) are still young to it, so its first full collection
    after them walks them all: 0.3 s on a 100,000-action task. Run here, that collection
    belongs to building the task; left alone, it lands inside the first search or compaction
    that allocates enough to trigger it. On smaller tasks it would cost more than it saves
    (a collection walks every object of the process, not only the task's).
    """
    with _gc_paused():
        if algorithm == "obtea":
            task.achievers_by_cost()
            if search in ("astar", "guided"):
                relaxation_of(task)
        else:
            task.achievers()
    if len(task.actions) >= COLLECT_AFTER_INDEXING and not task.derived.get("collected"):
        gc.collect()
        task.derived["collected"] = True


@contextmanager
def _gc_paused() -> Iterator[None]:
    """The cyclic garbage collector off while the index, the searches and the compaction
    allocate: hundreds of thousands of lists and frozensets that form no cycles, whose
    collections only cost time, each walking the whole task (a tenth of a second on
    100,000-action tasks, up to 2 s to index one 12,000-action random task)."""
    enabled = gc.isenabled()
    gc.disable()
    try:
        yield
    finally:
        if enabled:
            gc.enable()


def _reference_order(task: Task, terms: DNF, algorithm: str) -> DNF:
    """The paper's code's term order: sympy's, except that its OBTEA returns at once when some
    term already holds (a goal that holds costs nothing), so for OBTEA those terms come first."""
    ordered = sympy_term_order(terms)
    if algorithm != "obtea":
        return ordered
    holds = [condition_holds(c, task.init) for c in task.conditions(ordered)]
    return tuple(t for t, h in zip(ordered, holds) if h) + tuple(t for t, h in zip(ordered, holds) if not h)


def _compacted(searches: list[SubgoalSearch], depth: int, mutex: MutexIndex | None, algorithm: str) -> list[Node]:
    """Each sub-goal's tree, OBTEA's compacted (the baseline's stays as it grew)."""
    if algorithm != "obtea":
        return [s.tree for s in searches]
    return [compact(s.term, s.pairs, depth, mutex) if s.pairs else s.tree for s in searches]


def _assemble(subtrees: list[Node]) -> Node:
    """One root fallback over the sub-trees (a lone sub-tree is the root itself)."""
    if len(subtrees) == 1:
        return _simplify(subtrees[0])
    return Fallback([_simplify(subtree) for subtree in subtrees])


def _simplify(node: Node) -> Node:
    """A fallback holding only the goal condition is that condition."""
    if isinstance(node, Fallback) and len(node.children) == 1 and isinstance(node.children[0], ConditionNode):
        return node.children[0]
    return node


def _warn_unreachable(terms: list[list[str]], total: int) -> None:
    """One warning for the unreachable sub-goals, naming a few of them (none when every
    sub-goal is unreachable: the error says so)."""
    if not terms or len(terms) == total:
        return
    shown = "; ".join(abbreviate(" & ".join(term)) for term in terms[:3])
    more = f" and {len(terms) - 3:,} more" if len(terms) > 3 else ""
    log.warning("%d of %d sub-goals are unreachable from the initial state and dropped: %s%s",
                len(terms), total, shown, more)


def _none_reachable(terms: list[list[str]]) -> str:
    text = " | ".join(" & ".join(term) for term in terms)
    if len(terms) == 1 and len(text) > 200:
        return f"its only term cannot be reached: {abbreviate(text, 120)}"
    if len(text) <= 200:
        return f"no term of {text} can be reached"
    return f"none of its {len(terms):,} DNF terms can be reached, e.g. {abbreviate(' & '.join(terms[0]), 120)}"
