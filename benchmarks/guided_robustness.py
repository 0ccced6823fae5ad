"""Robustness of guided trees against full OBTEA: from how many random reachable states each tree
reaches the goal.

For every problem both searches plan from the initial state, Dijkstra (full OBTEA: every
condition cheaper than the optimum) and ``guided`` (the optimal plan's conditions and up to
``--extra`` around them); then ``--states`` random reachable states (ends of random walks of
1-12 actions from the initial state, :func:`obtea.check.sampling.reachable_states`) are drawn
once per problem, and each tree is ticked from each of them. The table gives, per search,
the cost from the initial state, the expanded conditions, the planning time, the tree's nodes
and the share of the states from which the tree reaches the goal.

Problems: café goals (the paper's costs, first action list), random problems of the paper's
cases 0 and 3, and small suite instances that both searches solve (``--suite DIR``).

    .venv/bin/python benchmarks/guided_robustness.py --suite path/to/pddl-suite
"""

from __future__ import annotations

import argparse
from collections.abc import Iterator
from pathlib import Path

import numpy  # noqa: F401 -- h_max's arrays need it; imported here so no planning time includes the import

from obtea.bench.report import format_seconds, markdown_table
from obtea.bt import execute, walk
from obtea.check.sampling import reachable_states
from obtea.logic import Formula
from obtea.planning import plan
from obtea.strips import Task

SUITE_INSTANCES = ("blocks/probBLOCKS-4-0.pddl", "blocks/probBLOCKS-5-0.pddl", "gripper/prob01.pddl",
                   "miconic/s2-0.pddl", "logistics00/problogistics-4-0.pddl")
STEP_LIMIT = 500


def _cafe(goals: int) -> Iterator[tuple[str, Task, Formula]]:
    from obtea.bench.cafe_bench import (
        CafeSetting,
        cafe_goals,
        cafe_task_for,
        goal_formula,
    )

    task = cafe_task_for(CafeSetting(lists=1), 0)
    for example in cafe_goals(limit=goals):
        yield f"café {example.difficulty} {example.id}", task, goal_formula(example)


def _random(runs: int) -> Iterator[tuple[str, Task, Formula]]:
    from obtea.bench.random_problems import CASES, generate

    for case in (0, 3):
        for problem in generate(CASES[case], runs, seed=1):
            if problem.goal_formula() is not None:  # the empty goal holds everywhere
                yield f"random case {case} #{problem.index}", problem.to_task(), problem.goal_formula()


def _suite(folder: Path) -> Iterator[tuple[str, Task, Formula]]:
    from obtea.domain import ground, load_domain

    for name in SUITE_INSTANCES:
        problem = folder / name
        task = ground(load_domain(problem.parent / "domain.pddl", problem))
        yield name, task, task.goal


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--states", type=int, default=200, help="random reachable states per problem (default 200)")
    parser.add_argument("--extra", type=int, default=None, help="the guided search's extra conditions (default its own)")
    parser.add_argument("--cafe-goals", type=int, default=2, help="café goals per difficulty (default 2)")
    parser.add_argument("--random-runs", type=int, default=3, help="random problems per case (default 3)")
    parser.add_argument("--suite", type=Path, help="the curated PDDL suite's folder (its instances are skipped without it)")
    args = parser.parse_args(argv)
    extra = {} if args.extra is None else {"extra_conditions": args.extra}
    problems = [*_cafe(args.cafe_goals), *_random(args.random_runs), *(_suite(args.suite) if args.suite else ())]
    rows = []
    totals = {"dijkstra": [0, 0], "guided": [0, 0]}
    for name, task, goal in problems:
        states = reachable_states(task, args.states, seed=0)
        cells = [f"{name} ({len(states)})"]
        for search in ("dijkstra", "guided"):
            result = plan(task, goal, search=search, **(extra if search == "guided" else {}))
            reached = sum(execute(result.tree, state, STEP_LIMIT).reached for state in states)
            totals[search][0] += reached
            totals[search][1] += len(states)
            nodes = sum(1 for _ in walk(result.tree))
            share = 100 * reached / len(states) if states else 100.0
            cells.append(f"{result.cost:g}, {result.stats['expanded']}, {format_seconds(result.seconds)}, "
                         f"{nodes}, {share:.0f} %")
        rows.append(cells)
    print("cost, expanded conditions, planning time, tree nodes, share of the random states reached\n")
    print(markdown_table(["problem (states drawn)", "Dijkstra (full OBTEA)", "guided"], rows), end="")
    for search, (reached, drawn) in totals.items():
        print(f"- {search}: the goal reached from {reached} of {drawn} states ({100 * reached / max(1, drawn):.1f} %)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
