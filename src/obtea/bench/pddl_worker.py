"""The process that reads, grounds and plans one PDDL problem for ``obtea bench pddl``.

``python -m obtea.bench.pddl_worker DOMAIN PROBLEM [MAX_CONDITIONS [SEARCH [EXTRA_CONDITIONS EXTRA_TIME]]]``
(the last two: the guided search's budget, as ``obtea plan`` takes them) prints one JSON object
per stage it finishes, so that the parent knows how far a problem got when it kills the worker
at its limit (time is limited from outside, on CPU time; ``MAX_CONDITIONS`` bounds each
sub-goal's search from inside, :mod:`obtea.planning.limits`, so that it stops with a message
before the memory limit kills it):

* ``{"stage": "grounded", "atoms": ..., "actions": ..., "ground_seconds": ...}``
* ``{"stage": "planned", "cost": ..., "plan": ["(pick ball1 rooma left)", ...], "expanded": ...,
  "explored": ..., "plan_seconds": ..., "tree_nodes": ...}`` (the guided search adds
  ``forward_planner``, ``forward_seconds`` and ``extra_budget``, its forward plan's engine and
  time and the budget of extra conditions)
* ``{"stage": "error", "during": "reading"|"planning", "error": "...", "unreachable": bool}``
"""

from __future__ import annotations

import json
import sys
import time
from typing import Any


def _emit(event: dict[str, Any]) -> None:
    sys.stdout.write(json.dumps(event) + "\n")
    sys.stdout.flush()


def solve(domain_file: str, problem_file: str, max_conditions: int | None = None,
          search: str = "dijkstra", extra: tuple[str, str] | None = None) -> int:
    """Run the stages, emitting their events; the exit code is 0 when a plan was found."""
    from ..bt import tree_size
    from ..domain import ground, load_domain
    from ..domain.pddl.plan_file import ipc_step
    from ..errors import ObteaError, UnreachableGoalError
    from ..planning import plan
    from ..planning.guided import DEFAULT_EXTRA_BUDGET, ExtraBudget
    from ..planning.limits import SearchLimits

    started = time.perf_counter()
    try:
        domain = load_domain(domain_file, problem_file)
        task = ground(domain)
    except ObteaError as err:
        _emit({"stage": "error", "during": "reading", "error": str(err).splitlines()[0], "unreachable": False})
        return 1
    except MemoryError:
        _emit({"stage": "error", "during": "reading", "error": "memory limit", "unreachable": False})
        return 1
    try:
        budget = DEFAULT_EXTRA_BUDGET if extra is None else ExtraBudget.parse(*extra)
    except ObteaError as err:
        _emit({"stage": "error", "during": "planning", "error": str(err), "unreachable": False})
        return 1
    _emit({"stage": "grounded", "atoms": len(task.atoms), "actions": len(task.actions),
           "ground_seconds": time.perf_counter() - started})
    try:
        result = plan(task, limits=SearchLimits(None, max_conditions), search=search, extra_conditions=budget)
    except UnreachableGoalError as err:
        _emit({"stage": "error", "during": "planning", "error": str(err).splitlines()[0], "unreachable": True})
        return 2
    except ObteaError as err:
        _emit({"stage": "error", "during": "planning", "error": str(err).splitlines()[0], "unreachable": False})
        return 1
    except MemoryError:
        _emit({"stage": "error", "during": "planning", "error": "memory limit", "unreachable": False})
        return 1
    _emit({"stage": "planned", "cost": result.cost, "plan": [ipc_step(name) for name in result.plan],
           "expanded": result.stats["expanded"], "explored": result.stats["explored"],
           "plan_seconds": result.stats["seconds"], "tree_nodes": tree_size(result.tree).nodes,
           **{key: result.stats[key] for key in ("forward_planner", "forward_seconds", "extra_budget")
              if key in result.stats}})
    return 0


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) not in (2, 3, 4, 6) or (len(args) >= 3 and not args[2].isdigit()):
        sys.stderr.write("usage: python -m obtea.bench.pddl_worker DOMAIN PROBLEM "
                         "[MAX_CONDITIONS [SEARCH [EXTRA_CONDITIONS EXTRA_TIME]]]\n")
        return 64
    max_conditions = int(args[2]) or None if len(args) >= 3 else None
    return solve(args[0], args[1], max_conditions, args[3] if len(args) >= 4 else "dijkstra",
                 (args[4], args[5]) if len(args) == 6 else None)


if __name__ == "__main__":
    sys.exit(main())
