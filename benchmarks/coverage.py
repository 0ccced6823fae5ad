"""What each search's tree covers: Dijkstra, A* (h_max), A* (h^2) and BT Expansion side by side.

On the PDDL examples, whose reachable states can be enumerated, every planner plans the
problem from its initial state; the script prints the cost, the expanded conditions, the
planning time, the tree's nodes and its *coverage*: from how many of the reachable states
ticking the tree reaches the goal (at most 500 ticks). A* expands only what can lie on a plan
from the initial state as cheap as the optimum, so its trees are smaller and cover fewer other
states; BT Expansion covers what its breadth-first growth happened to add.

    .venv/bin/python benchmarks/coverage.py
    .venv/bin/python benchmarks/coverage.py --problem gripper/p01 --problem blocksworld/p02
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy  # noqa: F401 -- h^2's table needs it; imported here so no planning time includes the import

from obtea.bench.report import format_seconds, markdown_table
from obtea.bt import execute, walk
from obtea.check.sampling import every_reachable_state
from obtea.domain import ground, load_domain
from obtea.planning import plan

EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "pddl"
PROBLEMS = ("blocksworld/p01", "blocksworld/p02", "blocksworld/p03", "gripper/p01", "gripper/p02")
PLANNERS = (("Dijkstra", "obtea", "dijkstra"), ("A* h_max", "obtea", "astar"), ("A* h^2", "obtea", "astar-h2"),
            ("BT Expansion", "bt-expansion", "dijkstra"))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--problem", action="append", metavar="DOMAIN/PROBLEM",
                        help=f"an example under examples/pddl (repeatable; default {' '.join(PROBLEMS)})")
    args = parser.parse_args(argv)
    rows = []
    for name in args.problem or PROBLEMS:
        domain, problem = name.split("/")
        task = ground(load_domain(EXAMPLES / domain / "domain.pddl", EXAMPLES / domain / f"{problem}.pddl"))
        states = every_reachable_state(task)
        cells = [f"{name} ({len(states)})"]
        for _, algorithm, search in PLANNERS:
            result = plan(task, algorithm=algorithm, search=search)
            covered = sum(execute(result.tree, state).reached for state in states)
            nodes = sum(1 for _ in walk(result.tree))
            cells.append(f"{result.cost:g}, {result.stats['expanded']}, {format_seconds(result.seconds)}, "
                         f"{nodes}, {covered}")
        rows.append(cells)
    print("cost, expanded conditions, planning time, tree nodes, covered states\n")
    print(markdown_table(["problem (reachable states)", *(label for label, _, _ in PLANNERS)], rows), end="")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
