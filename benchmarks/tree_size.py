"""Tree size, cost and robustness of OBTEA's three searches: the table of docs/BENCHMARKS.md,
"Tree size by search".

For the café goals below, the example PDDL problems (blocksworld, gripper, kitchen) and the
hospital door domain, each search (``dijkstra``, the paper's; ``astar``, by cost + h_max;
``astar-h2``, by cost + h^2) plans the goal once. The script prints the tree's node count
(obtea's nodes, as ``obtea plan`` counts them), its cost, the planning time, and two
robustness figures: the share of ``--states`` random reachable start states (random walks
from the initial state, as ``obtea check`` samples them) from which the tree, under the
contract's goal guard, reaches the goal, and the share of ``--runs`` runs on the simulated
robot (actions of 1-3 ticks failing with p = 0.2, :func:`~obtea.bt.robot_runtime.run_on_robot`
without replanning) that reach it: a smaller tree covers fewer states, which these measure.

    .venv/bin/python benchmarks/tree_size.py
    .venv/bin/python benchmarks/tree_size.py --states 50 --runs 50
"""

from __future__ import annotations

import argparse
import random
import sys
from pathlib import Path

from obtea.bt import tree_size
from obtea.bt.export.btcpp import guarded_tree
from obtea.bt.incremental import execute_to_end
from obtea.bt.robot_runtime import run_on_robot
from obtea.bt.simulation import SimulatedWorld
from obtea.check.sampling import reachable_states
from obtea.domain import ground, load_domain
from obtea.errors import ObteaError
from obtea.planning import plan
from obtea.planning.planner import SEARCHES

ROOT = Path(__file__).resolve().parent.parent
PDDL = ROOT / "examples" / "pddl"
PROBLEMS: list[tuple[str, str, str | None, str | None]] = [
    ("cafe On(Coffee,Table2)", "cafe", None, "On(Coffee,Table2)"),
    ("cafe On(Water,Table1) & Active(AC)", "cafe", None, "On(Water,Table1) & Active(AC)"),
    ("cafe IsClean(Floor) & On(Dessert,Table3)", "cafe", None, "IsClean(Floor) & On(Dessert,Table3)"),
    *[(f"blocksworld p0{n}", str(PDDL / "blocksworld" / "domain.pddl"), str(PDDL / "blocksworld" / f"p0{n}.pddl"), None)
      for n in (1, 2, 3)],
    *[(f"gripper p0{n}", str(PDDL / "gripper" / "domain.pddl"), str(PDDL / "gripper" / f"p0{n}.pddl"), None)
      for n in (1, 2)],
    ("kitchen p01", str(PDDL / "kitchen" / "domain.pddl"), str(PDDL / "kitchen" / "p01.pddl"), None),
    *[(f"hospital p0{n}", str(PDDL / "hospital" / "domain.pddl"), str(PDDL / "hospital" / f"p0{n}.pddl"), None)
      for n in (1, 2, 3)],
]


def robot_share(tree, task, runs: int, seed: int) -> float:
    """Runs on the flaky robot (p = 0.2, 1-3 ticks, no replanning) that reach the goal."""
    reached = 0
    for number in range(runs):
        rng = random.Random(seed + number)
        durations: dict[str, int] = {}
        world = SimulatedWorld(task, duration=lambda a, d=durations, r=rng: d.setdefault(a.name, r.randint(1, 3)),
                               flaky=lambda _a, r=rng: r.random() < 0.2)
        reached += run_on_robot(tree, world).reached
    return reached / runs


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--states", type=int, default=50, help="sampled start states per tree (default 50)")
    parser.add_argument("--runs", type=int, default=50, help="flaky-robot runs per tree (default 50)")
    parser.add_argument("--seed", type=int, default=1)
    args = parser.parse_args(argv)
    print(f"{args.states} sampled start states and {args.runs} flaky-robot runs per tree")
    print("| problem | search | nodes | cost | planning ms | start states covered | flaky runs reached |")
    print("|---|---|---:|---:|---:|---:|---:|")
    for label, domain_spec, problem, goal in PROBLEMS:
        task = ground(load_domain(domain_spec, problem), goal=goal)
        states = reachable_states(task, args.states, args.seed)
        for search in SEARCHES:
            try:
                result = plan(task, search=search)
            except ObteaError as err:
                print(f"| {label} | {search} | - | - | - | - | - ({err}) |")
                continue
            guarded = guarded_tree(result.tree, task)
            covered = sum(execute_to_end(guarded, state, 1000).reached for state in states)
            share = f"{covered / len(states):.0%}" if states else "-"
            robot = robot_share(result.tree, task, args.runs, args.seed)
            print(f"| {label} | {search} | {tree_size(result.tree).nodes:,} | {result.cost:g} "
                  f"| {result.seconds * 1000:.0f} | {share} | {robot:.0%} |")
            sys.stdout.flush()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
