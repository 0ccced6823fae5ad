"""Running a planned tree on a robot whose actions take time and sometimes fail.

:func:`obtea.bt.execute` is the paper's semantics: every action is done in the tick that
starts it and never fails. A robot is not like that (docs/EXPORTS.md, "Failures"):
:func:`run_on_robot` ticks the same tree over a :class:`~obtea.bt.simulation.SimulatedWorld`
with the failure policy a robot can live with:

* **the execution contract**: every tick starts at the root, under the goal guard (SUCCESS
  exactly when the goal holds); the branch that applies chooses the action; an action still
  running is ticked on when it is chosen again, and halted when another one is;
* **no action is started whose effect already holds**: an action whose effect already holds
  (every atom it adds is true already, or, for an action that only deletes, every atom it
  deletes is false: ``PutDown(Anything,Anywhere)`` with an empty hand, a ``MoveTo`` where the
  robot stands) fails in the walk like one whose precondition is false, and the walk goes on
  to the next branch;
* **bounded retry**: an action that fails is retried by the tree itself: the tick returns
  RUNNING and the next tick decides again from the root, where the same branch applies while
  the state is the same. Its failures are counted from its last success, across every
  branch and state that chooses it, so a tree that leaves the branch and comes back (the
  café's ``MoveTo(Coffee)`` one) does not restart the count; a change of the world by itself
  (``between_ticks``) does, for the actions not given up on. After :data:`RETRY_ATTEMPTS`
  failures the action is given up on for the rest of the run: the walk skips it;
* **FAILURE only when the goal is unreachable**: when an action is given up on, or no branch
  applies, the goal is planned from the state reached, without the actions given up on.
  Reachable, the run goes on with that tree (at most :data:`MAX_REPLANS` times a run);
  unreachable, the root fails and :attr:`RobotRun.reason` says why. Without a planner, the
  tree alone decides: the run fails when no branch applies, or when, once an action is given
  up on, an action's completion brings the world back to a state it was in since (the
  walk depends only on the state and the actions given up on, so the tree would cycle).

:class:`RobotRun` counts what a robot team measures: halts, spurious starts (an action
started whose effect already held: zero under this policy), failed attempts, replans.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field

from ..errors import LimitExceededError, UnreachableGoalError
from ..strips import Action, State, Task
from .nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence
from .runtime import Status
from .simulation import ActionJob, SimulatedWorld

#: Attempts of one action in one state before the tree gives up on it there.
RETRY_ATTEMPTS = 5
#: Trees planned again from the state reached in one run.
MAX_REPLANS = 5

#: Plans a tree for a task (from its initial state), or raises UnreachableGoalError.
Planner = Callable[[Task], Node]


def effect_literals(action: Action, mutex_groups: Iterable[frozenset[int]] = ()) -> tuple[int, ...]:
    """The signed literals of an action's effect: the atoms it adds and the negations of the
    atoms it deletes (and does not add).

    A deleted atom that shares a mutex group with an added one is left out: wherever the
    added atom holds, the deleted one is false (``MoveTo(Table2)`` deletes the robot's other
    places), so the short form checks the same in every state the invariants allow. Leaving
    out a deletion that is not implied would call an action that only deletes something
    useful "done" while its adds hold.
    """
    groups = list(mutex_groups)
    added = set(action.add)
    implied = {atom for atom in action.delete
               if any(atom in group and not group.isdisjoint(added) for group in groups)}
    deleted = set(action.delete) - added - implied
    return tuple(sorted([atom << 1 for atom in added] + [(atom << 1) | 1 for atom in deleted]))


def changes_nothing(action: Action, state: State) -> bool:
    """Whether ``action``'s effect already holds in ``state``: every atom it adds is true and
    every atom it deletes (and does not add) is false (:func:`effect_literals`; an action with
    no effect at all is never one)."""
    literals = effect_literals(action)
    return bool(literals) and all(((lit >> 1) in state) != bool(lit & 1) for lit in literals)


@dataclass
class RobotRun:
    """How a run on the simulated robot ended, and what happened on the way."""

    status: Status
    world: SimulatedWorld
    ticks: int = 0
    reason: str | None = None
    replans: int = 0
    given_up: list[str] = field(default_factory=list)

    def count(self, event: str) -> int:
        """``start``, ``done``, ``fail`` or ``halt`` events of the run."""
        return sum(kind == event for kind, _ in self.world.events)

    @property
    def halts(self) -> int:
        return self.count("halt")

    @property
    def failed_attempts(self) -> int:
        return self.count("fail")

    @property
    def reached(self) -> bool:
        return self.status is Status.SUCCESS

    @property
    def spurious_starts(self) -> int:
        return spurious_starts(self.world)


def spurious_starts(world: SimulatedWorld) -> int:
    """Starts of an action whose effect already held, in any run on ``world`` (obtea's or
    BehaviorTree.CPP's)."""
    actions = {a.name: a for a in world.task.actions}
    starts = [name for kind, name in world.events if kind == "start"]
    return sum(changes_nothing(actions[name], state) for name, state in zip(starts, world.start_states))


class _Walker:
    """The memory-less walk of obtea's runtime, skipping actions that cannot be chosen."""

    def __init__(self, usable: Callable[[Action], bool]):
        self.usable = usable

    def walk(self, node: Node, state: State) -> tuple[Status, Action | None]:
        if isinstance(node, Condition):
            holds = all(((lit >> 1) in state) != bool(lit & 1) for lit in node.literals)
            return (Status.SUCCESS if holds else Status.FAILURE), None
        if isinstance(node, ActionNode):
            action = node.action
            if action.applicable(state) and not changes_nothing(action, state) and self.usable(action):
                return Status.RUNNING, action
            return Status.FAILURE, None
        if isinstance(node, (Fallback, Sequence)):
            going_on = Status.FAILURE if isinstance(node, Fallback) else Status.SUCCESS
            for child in node.children:
                status, action = self.walk(child, state)
                if status is not going_on:
                    return status, action
            return going_on, None
        if isinstance(node, Inverter):
            status, action = self.walk(node.child, state)
            if status is Status.RUNNING:
                return status, action
            return (Status.FAILURE if status is Status.SUCCESS else Status.SUCCESS), None
        raise TypeError(f"not a behavior-tree node of a planned tree: {node!r}")


def run_on_robot(
    tree: Node,
    world: SimulatedWorld,
    *,
    tick_limit: int = 500,
    between_ticks: Callable[[int, SimulatedWorld], None] | None = None,
    replan: Planner | None = None,
    attempts: int = RETRY_ATTEMPTS,
) -> RobotRun:
    """Tick ``tree`` on ``world`` under the failure policy of the module docstring until the
    goal holds, the goal is unreachable, or ``tick_limit`` ticks.

    ``between_ticks(ticks_so_far, world)`` may perturb the world before every tick but the
    first. ``replan`` plans a tree from a task (default: no replanning, so a state no branch
    covers ends the run with the reason).
    """
    run = RobotRun(Status.RUNNING, world)
    failures: dict[str, int] = {}  # failed attempts of each action since its last success
    since_given_up: set[State] = set()  # states completions reached since the last give-up
    job: ActionJob | None = None
    walker = _Walker(lambda action: failures.get(action.name, 0) < attempts)
    while run.ticks < tick_limit:
        if between_ticks is not None and run.ticks:
            before = world.state
            between_ticks(run.ticks, world)
            if world.state != before:  # the world changed by itself: a new chance for every action not given up on
                for name in [name for name, count in failures.items() if count < attempts]:
                    del failures[name]
        run.ticks += 1
        world.metrics.steps += 1
        if world.goal_holds():
            if job is not None:
                job.halt()
            run.status = Status.SUCCESS
            return run
        _, action = walker.walk(tree, world.state)
        if action is None:
            if job is not None:
                job.halt()
                job = None
            tree = _recover(run, world, failures, attempts, replan)
            if tree is None:
                run.status = Status.FAILURE
                return run
            run.ticks -= 1  # deciding again with the new tree is the same tick
            world.metrics.steps -= 1
            continue
        if job is None or job.action is not action or world.running is not job:
            if job is not None:
                job.halt()
            job = world.job(action)
            result = job.start()
        else:
            result = job.running()
        if result is Status.FAILURE:
            failures[action.name] = failures.get(action.name, 0) + 1
            job = None
            if failures[action.name] == attempts:  # given up on: is the goal reachable without it?
                since_given_up.clear()
                if replan is not None:
                    tree = _recover(run, world, failures, attempts, replan)
                    if tree is None:
                        run.status = Status.FAILURE
                        return run
        elif result is Status.SUCCESS:
            failures.pop(action.name, None)
            job = None
            given_up = _given_up(failures, attempts)
            if given_up and replan is None:
                if world.state in since_given_up:
                    run.given_up = given_up
                    run.reason = (f"{', '.join(given_up)} failed {attempts} times in a row; the tree "
                                  "comes back to a state it left without reaching the goal")
                    run.status = Status.FAILURE
                    return run
                since_given_up.add(world.state)
    run.status = Status.RUNNING
    run.reason = f"the tick limit of {tick_limit} was reached"
    if job is not None:
        job.halt()
    return run


def _given_up(failures: dict[str, int], attempts: int) -> list[str]:
    """The actions given up on: those that failed ``attempts`` times since their last success."""
    return sorted(name for name, count in failures.items() if count >= attempts)


def _recover(run: RobotRun, world: SimulatedWorld, failures: dict[str, int], attempts: int,
             replan: Planner | None) -> Node | None:
    """No branch applies: a tree planned from the state reached without the actions given up
    on, or ``None`` with ``run.reason`` set when the goal is unreachable (or no replanning)."""
    given_up = _given_up(failures, attempts)
    run.given_up = given_up
    failing = f"{', '.join(given_up)} failed {attempts} times in a row; " if given_up else ""
    task = world.task
    usable = [a for a in task.actions if a.name not in given_up]
    here = Task(task.atoms, usable, world.state, task.goal, task.mutex_groups, name=task.name)
    if replan is None:
        run.reason = f"{failing}no branch of the tree applies in the state reached"
        return None
    if run.replans >= MAX_REPLANS:
        run.reason = f"{failing}no branch applies after {MAX_REPLANS} replans"
        return None
    try:
        tree = replan(here)
    except UnreachableGoalError as err:
        run.reason = f"{failing}the goal is unreachable from the state reached ({err})"
        return None
    except LimitExceededError as err:
        run.reason = f"{failing}planning from the state reached stopped: {err}"
        return None
    run.replans += 1
    return tree
