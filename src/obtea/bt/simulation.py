"""A simulated robot for trees ticked by BehaviorTree.CPP or py_trees (DESIGN §8).

obtea's own runtime (:mod:`obtea.bt.runtime`) executes an action within one tick. A robot's
actions take time: they are started, report RUNNING for a while, and end in SUCCESS (their
effects hold) or FAILURE; a tree may halt them in between. :class:`SimulatedWorld` plays
that robot over a :class:`~obtea.strips.Task`'s closed-world state:

* conditions read the state (:meth:`SimulatedWorld.holds`);
* :meth:`SimulatedWorld.job` gives the node of one ground action an :class:`ActionJob`:
  ``start()`` fails when the preconditions do not hold, else the action runs for
  ``duration(action)`` ticks (the start counts as the first) and then applies its effects and
  pays its cost; ``halt()`` stops it without effects;
* ``failures`` makes chosen actions fail: ``{"MoveTo(Table1)": 2}`` fails that action on its
  second tick, and every later start of it fails at once (it is broken for good, as a robot
  that found its path blocked). A tick count of 1 fails it at the start.
* ``flaky(action)`` makes failures transient: asked at every start, ``True`` makes that one
  attempt end in FAILURE on its last tick, without effects or cost (a door that sticks
  once), and the action stays usable;
* a start while the action's precondition is false fails too, and is recorded in
  :attr:`SimulatedWorld.unready` with the false literals: a real robot would not know the
  precondition and would run the action anyway (``obtea check`` reports it).

The state may be changed from outside between ticks (``world.state = ...``) to perturb the
run. :attr:`SimulatedWorld.metrics` counts like :func:`obtea.bt.execute` (cost, completed
actions, condition and literal checks), and :attr:`SimulatedWorld.events` records
``(event, action)`` pairs: ``start``, ``done``, ``fail``, ``halt``.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

from ..strips import Action, State, Task, condition_holds
from .runtime import Metrics, Status


class SimulatedWorld:
    """The closed-world state that leaves read and actions change over several ticks."""

    def __init__(
        self,
        task: Task,
        state: State | None = None,
        *,
        duration: Callable[[Action], int] | None = None,
        failures: Mapping[str, int] | None = None,
        flaky: Callable[[Action], bool] | None = None,
    ):
        self.task = task
        self.state: State = task.init if state is None else state
        self.duration = duration or (lambda _action: 1)
        self.failures = dict(failures or {})
        self.flaky = flaky
        self.broken: set[str] = set()
        self.metrics = Metrics()
        self.events: list[tuple[str, str]] = []
        #: the state at each ``start`` event, in order
        self.start_states: list[State] = []
        self.running: ActionJob | None = None
        #: starts refused because the precondition was false: (action, its false literals)
        self.unready: list[tuple[Action, tuple[int, ...]]] = []
        self._goal = task.goal_terms() if task.goal is not None else None

    def goal_holds(self) -> bool:
        """Whether the task's goal holds now (not counted as a check; False without a goal)."""
        return self._goal is not None and any(condition_holds(term, self.state) for term in self._goal)

    def holds(self, literal: int) -> bool:
        """Whether the signed literal holds now (one literal check)."""
        self.metrics.literal_checks += 1
        return ((literal >> 1) in self.state) != bool(literal & 1)

    def job(self, action: Action) -> ActionJob:
        """A fresh execution of ``action`` for one action node."""
        return ActionJob(self, action)


class ActionJob:
    """One action node's execution: ``start``, then ``running`` each tick, or ``halt``."""

    def __init__(self, world: SimulatedWorld, action: Action):
        self.world = world
        self.action = action
        self.elapsed = 0
        self.fails = False  # this attempt fails at its end (``flaky``)
        self.active = False  # started and not ended yet

    def start(self) -> Status:
        world, name = self.world, self.action.name
        if name in world.broken:
            return Status.FAILURE
        if not self.action.applicable(world.state):
            false = tuple(sorted(lit for lit in self.action.pre if ((lit >> 1) in world.state) == bool(lit & 1)))
            world.unready.append((self.action, false))
            return Status.FAILURE
        world.events.append(("start", name))
        world.start_states.append(world.state)
        world.running = self
        self.active = True
        self.elapsed = 0
        self.fails = world.flaky is not None and world.flaky(self.action)
        return self.running()

    def running(self) -> Status:
        world, name = self.world, self.action.name
        self.elapsed += 1
        if world.failures.get(name) == self.elapsed:
            world.broken.add(name)
            return self._end("fail", Status.FAILURE)
        if self.elapsed < max(1, world.duration(self.action)):
            return Status.RUNNING
        if self.fails:
            return self._end("fail", Status.FAILURE)
        world.state = self.action.apply(world.state)
        world.metrics.cost += self.action.cost
        world.metrics.actions.append(name)
        return self._end("done", Status.SUCCESS)

    def halt(self) -> None:
        """Stop the action without its effects (nothing happens when it is not running)."""
        if self.active:
            self._end("halt", Status.FAILURE)

    def _end(self, event: str, status: Status) -> Status:
        self.world.events.append((event, self.action.name))
        self.active = False
        if self.world.running is self:
            self.world.running = None
        return status


@dataclass
class TickRun:
    """How a run went: final status, each tick's root status and whether the goal held when
    that tick began (the goal guard checks it first, so the two agree under the contract)."""

    status: Status
    world: SimulatedWorld
    statuses: list[Status] = field(default_factory=list)
    goal_at_start: list[bool] = field(default_factory=list)

    @property
    def ticks(self) -> int:
        return len(self.statuses)


def tick_loop(
    tick_once: Callable[[], Status],
    world: SimulatedWorld,
    tick_limit: int = 500,
    between_ticks: Callable[[int, SimulatedWorld], None] | None = None,
) -> TickRun:
    """Tick a tree the ordinary way, never halting it, until SUCCESS, FAILURE or ``tick_limit``.

    ``between_ticks(ticks_so_far, world)`` runs before every tick but the first, to perturb
    the world.
    """
    run = TickRun(Status.RUNNING, world)
    while run.ticks < tick_limit:
        if between_ticks is not None and run.ticks:
            between_ticks(run.ticks, world)
        world.metrics.steps += 1
        run.goal_at_start.append(world.goal_holds())
        run.status = tick_once()
        run.statuses.append(run.status)
        if run.status is not Status.RUNNING:
            break
    return run
