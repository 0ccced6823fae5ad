"""Planning one goal and executing the tree from the initial state: the figures a bench row holds.

Both planners are timed by the planner itself (``PlanResult.seconds``: search, tree building,
compaction, assembly). The tree is then ticked from the task's initial state (DESIGN §6) for
the execution metrics; for OBTEA the uncompacted tree is ticked too, to show what compaction
saves.
"""

from __future__ import annotations

import logging
from typing import Any

from ..bt import Condition, Node, execute, tree_size
from ..errors import LimitExceededError, UnreachableGoalError
from ..logic import Formula
from ..planning import plan
from ..strips import Task

log = logging.getLogger(__name__)

STEP_LIMIT = 500  # root ticks, as in the paper's evaluation loop


def stopped_by(error: BaseException) -> dict[str, str]:
    """``{"stopped": reason}`` for a problem a limit stopped (``--time-limit``,
    ``--max-conditions``, ``--memory-limit``), nothing for an unreachable goal."""
    if isinstance(error, MemoryError):
        return {"stopped": "out of memory"}
    if isinstance(error, LimitExceededError):
        return {"stopped": str(error)}
    return {}


def measure(
    task: Task,
    goal: Formula | None,
    algorithm: str,
    *,
    compaction_depth: int | None = None,
    with_uncompacted: bool = False,
    assembly: str = "cost",
    search: str = "dijkstra",
) -> dict[str, Any]:
    """The figures of planning ``goal`` with ``algorithm`` and running the tree from ``task.init``.

    ``goal=None`` is the empty conjunction (the random generator can produce it): it holds in
    every state, so the tree is one condition without literals and nothing is planned.
    A problem stopped by a limit is not reached and says why under ``stopped``.
    Keys: ``reached``, ``cost``, ``condition_ticks``, ``literal_checks``,
    ``reference_condition_ticks``, ``steps``, ``planning_seconds``, ``expanded``, ``explored``,
    ``tree_nodes``, ``tree_conditions``, ``tree_actions``, and with ``with_uncompacted`` the
    ``uncompacted_`` tick counts and tree size.
    """
    if goal is None:
        tree: Node = Condition(())
        uncompacted: Node = tree
        seconds, expanded, explored = 0.0, 0, 0
    else:
        try:
            result = plan(task, goal, algorithm=algorithm, compaction_depth=compaction_depth,
                          step_limit=STEP_LIMIT, assembly=assembly,
                          search=search if algorithm == "obtea" else "dijkstra")  # the baseline has one order
        except (UnreachableGoalError, LimitExceededError, MemoryError) as err:
            log.warning("%s: %s", task.name, err or "out of memory")
            return {"reached": False, "cost": None, "condition_ticks": None, "literal_checks": None,
                    "reference_condition_ticks": None, "steps": None, "planning_seconds": None,
                    "expanded": None, "explored": None, "tree_nodes": None,
                    "tree_conditions": None, "tree_actions": None, **stopped_by(err)}
        tree, uncompacted = result.tree, result.uncompacted
        seconds = result.seconds
        expanded, explored = result.stats["expanded"], result.stats["explored"]
    run = execute(tree, task.init, STEP_LIMIT)
    size = tree_size(tree)
    row: dict[str, Any] = {
        "reached": run.reached,
        "cost": run.metrics.cost,
        "condition_ticks": run.metrics.condition_ticks,
        "literal_checks": run.metrics.literal_checks,
        "reference_condition_ticks": run.metrics.reference_condition_ticks,
        "steps": run.metrics.steps,
        "planning_seconds": seconds,
        "expanded": expanded,
        "explored": explored,
        "tree_nodes": size.nodes,
        "tree_conditions": size.conditions,
        "tree_actions": size.actions,
    }
    if with_uncompacted:
        plain = execute(uncompacted, task.init, STEP_LIMIT)
        row["uncompacted_condition_ticks"] = plain.metrics.condition_ticks
        row["uncompacted_literal_checks"] = plain.metrics.literal_checks
        row["uncompacted_reference_condition_ticks"] = plain.metrics.reference_condition_ticks
        row["uncompacted_tree_nodes"] = tree_size(uncompacted).nodes
    return row
