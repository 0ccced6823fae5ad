"""How robust is a planned tree? Runs from other start states, under perturbation, with replanning.

The tree OBTEA plans reaches the goal optimally from every state that satisfies one of its
expanded conditions, not only from the initial state; from a state none of them covers, it
returns FAILURE. :func:`measure_robustness` measures that over many runs:

* each run starts from the task's initial state, a given state, or (``start="random"``) a
  random reachable state: the end of a random walk of 0 to :data:`RANDOM_WALK` applicable
  actions from the initial state;
* with probability ``p`` per executed action, the action fails (its cost is paid, its effects
  do not happen); with probability ``p`` per tick, an atom the tree's conditions mention is
  flipped (an atom made true makes the other atoms of its mutex groups false, so the state
  stays one the world can be in);
* with ``replan``, a tree that returns FAILURE is replaced by a tree planned from the current
  state (at most :data:`MAX_REPLANS` times a run), and the run goes on.

Everything random comes from one ``random.Random(seed)``, so a measurement repeats exactly.
"""

from __future__ import annotations

import random
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from ..bt import Condition, Metrics, Node, Status, tick, walk
from ..check.sampling import random_walk
from ..errors import LimitExceededError, UnreachableGoalError
from ..strips import State, Task
from ..strips.task import condition_holds

#: Longest random walk that makes a random start state.
RANDOM_WALK = 20
#: Replans allowed in one run.
MAX_REPLANS = 10

Planner = Callable[[Task], Node]


@dataclass
class RunOutcome:
    """One run: how it ended (``success``, ``failure`` or ``step-limit``) and what it cost."""

    status: str
    metrics: Metrics
    flips: int = 0
    action_failures: int = 0
    replans: int = 0


@dataclass
class Robustness:
    """The summary of :func:`measure_robustness` (means over the runs that reached the goal)."""

    runs: int
    perturbation: float
    seed: int
    start: str
    replan: bool
    outcomes: list[RunOutcome] = field(default_factory=list, repr=False)

    @property
    def reached(self) -> int:
        return sum(o.status == "success" for o in self.outcomes)

    def to_json(self) -> dict[str, Any]:
        done = [o for o in self.outcomes if o.status == "success"]

        def mean(values: list[float]) -> float | None:
            return sum(values) / len(values) if values else None

        return {
            "runs": self.runs,
            "perturbation": self.perturbation,
            "seed": self.seed,
            "start": self.start,
            "replan": self.replan,
            "reached": self.reached,
            "success_rate": self.reached / self.runs if self.runs else None,
            "failures": sum(o.status == "failure" for o in self.outcomes),
            "step_limit_hit": sum(o.status == "step-limit" for o in self.outcomes),
            "mean_cost": mean([o.metrics.cost for o in done]),
            "mean_steps": mean([o.metrics.steps for o in done]),
            "mean_condition_ticks": mean([o.metrics.condition_ticks for o in done]),
            "mean_flips": mean([o.flips for o in self.outcomes]),
            "mean_action_failures": mean([o.action_failures for o in self.outcomes]),
            "replans": sum(o.replans for o in self.outcomes),
        }


def measure_robustness(
    task: Task,
    tree: Node,
    *,
    runs: int = 100,
    perturbation: float = 0.0,
    seed: int = 1,
    start: State | str = "init",
    replan: Planner | None = None,
    step_limit: int = 500,
) -> Robustness:
    """Run ``tree`` ``runs`` times (see the module text). ``start`` is a state, ``"init"`` or
    ``"random"``; ``replan(task_at_current_state)`` returns a new tree when given."""
    if runs < 1:
        raise ValueError("runs must be at least 1")
    if not 0.0 <= perturbation <= 1.0:
        raise ValueError("the perturbation is a probability between 0 and 1")
    rng = random.Random(seed)
    flippable = sorted({lit >> 1 for node in walk(tree) if isinstance(node, Condition) for lit in node.literals})
    groups_of: dict[int, list[frozenset[int]]] = {}
    for group in task.mutex_groups:
        for atom in group:
            groups_of.setdefault(atom, []).append(group)
    label = start if isinstance(start, str) else "given state"
    summary = Robustness(runs, perturbation, seed, label, replan is not None)
    goal = task.goal_terms()
    for _ in range(runs):
        if start == "random":
            state = random_reachable_state(task, rng)
        elif start == "init":
            state = task.init
        else:
            state = frozenset(start)
        summary.outcomes.append(
            _run(task, goal, tree, state, rng, perturbation, flippable, groups_of, replan, step_limit)
        )
    return summary


def random_reachable_state(task: Task, rng: random.Random, length: int = RANDOM_WALK) -> State:
    """The end of a random walk of 0 to ``length`` applicable actions from the initial state."""
    return random_walk(task, rng, rng.randint(0, length))


def _run(task: Task, goal: list[frozenset[int]], tree: Node, state: State, rng: random.Random, p: float, flippable: list[int],
         groups_of: dict[int, list[frozenset[int]]], replan: Planner | None, step_limit: int) -> RunOutcome:
    outcome = RunOutcome("step-limit", Metrics())
    metrics = outcome.metrics
    while metrics.steps < step_limit:
        metrics.steps += 1
        status, action = tick(tree, state, metrics)
        if status is Status.SUCCESS:  # a success without the goal is a failure
            outcome.status = "success" if any(condition_holds(term, state) for term in goal) else "failure"
            return outcome
        if status is Status.FAILURE:
            if replan is None or outcome.replans >= MAX_REPLANS:
                outcome.status = "failure"
                return outcome
            try:
                tree = replan(task.with_init(state))
            except (UnreachableGoalError, LimitExceededError):
                outcome.status = "failure"
                return outcome
            outcome.replans += 1
            continue
        assert action is not None
        metrics.cost += action.cost
        metrics.actions.append(action.name)
        if p and rng.random() < p:
            outcome.action_failures += 1
        else:
            state = action.apply(state)
        if p and flippable and rng.random() < p:
            state = _flip(state, rng.choice(flippable), groups_of)
            outcome.flips += 1
    return outcome


def _flip(state: State, atom: int, groups_of: dict[int, list[frozenset[int]]]) -> State:
    """``state`` with ``atom`` flipped; made true, it pushes the rest of its mutex groups out."""
    if atom in state:
        return state - {atom}
    others = frozenset().union(*groups_of.get(atom, ()))
    return (state - others) | {atom}

