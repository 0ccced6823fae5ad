"""BehaviorTree.CPP XML ticked in BehaviorTree.CPP over a :class:`SimulatedWorld`.

:func:`simulate` grounds the leaves of a document in the world's task
(:class:`~obtea.bt.leaf_grounding.LeafGrounder`), binds conditions to the world's state and
actions to its multi-tick jobs (:func:`~obtea.bt.btcpp_binding.load_tree`), and ticks the
tree the ordinary way — one ``tick_once()`` after another, never halting it — until it
returns SUCCESS or FAILURE or a tick limit is hit. A leaf that grounds to nothing fails
whenever it is ticked. ``between_ticks`` may change the world between two ticks (perturbing
the run); every tick's root status and whether the goal held when it began are recorded, which
is what the execution contract (docs/EXPORTS.md) is about (:func:`~obtea.bt.simulation.tick_loop`).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

from ..errors import ObteaError
from ..strips import Task
from .btcpp_binding import Job, LoadedTree, btcpp_message, load_tree
from .btcpp_xml import BtcppDocument, Leaf
from .leaf_grounding import Grounded, LeafGrounder
from .runtime import Status
from .simulation import SimulatedWorld, TickRun, tick_loop

if TYPE_CHECKING:
    from ..domain.model import Domain


def ground_leaves(document: BtcppDocument, task: Task, domain: Domain | None = None) -> dict[int, Grounded | str]:
    """Each leaf's grounding (or the reason it has none), by the leaf's index in the document."""
    grounder = LeafGrounder(task, domain)
    return {number: grounder.ground(leaf) for number, leaf in enumerate(document.leaves)}


def bind(document: BtcppDocument, world: SimulatedWorld, groundings: dict[int, Grounded | str]) -> LoadedTree:
    """A ``behaviortreepy`` tree of the document whose leaves act on ``world``."""
    number = {id(leaf): n for n, leaf in enumerate(document.leaves)}

    def condition_for(leaf: Leaf) -> Callable[[], bool] | None:
        grounded = groundings[number[id(leaf)]]
        if isinstance(grounded, str):
            return lambda: False
        if grounded.kind != "Condition":
            return None
        literal = grounded.atom << 1

        def check() -> bool:
            world.metrics.condition_ticks += 1
            return world.holds(literal)
        return check

    def action_for(leaf: Leaf) -> Callable[[], Job]:
        grounded = groundings[number[id(leaf)]]
        assert not isinstance(grounded, str) and grounded.action is not None
        return lambda: world.job(grounded.action)

    return load_tree(document, condition_for, action_for)


def simulate(
    document: BtcppDocument,
    world: SimulatedWorld,
    *,
    domain: Domain | None = None,
    tick_limit: int = 500,
    between_ticks: Callable[[int, SimulatedWorld], None] | None = None,
    groundings: dict[int, Grounded | str] | None = None,
) -> TickRun:
    """Tick the document's tree in BehaviorTree.CPP until it stops or ``tick_limit`` ticks.

    An error BehaviorTree.CPP raises while ticking (a ``Repeat`` without ``num_cycles``, a
    script naming an unknown variable) is an :class:`ObteaError` with the tick.
    """
    import behaviortreepy as bt

    if groundings is None:
        groundings = ground_leaves(document, world.task, domain)
    tree = bind(document, world, groundings)
    statuses = {bt.NodeStatus.SUCCESS: Status.SUCCESS, bt.NodeStatus.FAILURE: Status.FAILURE,
                bt.NodeStatus.RUNNING: Status.RUNNING}

    def tick_once() -> Status:
        try:
            return statuses.get(tree.tick_once(), Status.FAILURE)
        except RuntimeError as err:
            raise ObteaError(f"BehaviorTree.CPP fails at tick {world.metrics.steps}: {btcpp_message(err)}") from None

    run = tick_loop(tick_once, world, tick_limit, between_ticks)
    tree.halt_tree()  # a run cut short by the limit stops its action
    return run
