"""Robustness of guided trees against full OBTEA: from how many random reachable states each tree
reaches the goal.

For every problem the searches plan from the initial state: Dijkstra (full OBTEA: every
condition cheaper than the optimum; left out with ``--no-dijkstra``) and ``guided`` under each
budget of ``--budgets`` (the optimal plan's conditions and those the budget allows around them;
``N`` or ``K/step``, as ``--extra-conditions`` takes them, with ``@S`` for ``--extra-time S``;
without ``@`` no time bound, so that the trees do not depend on the machine's speed); then
``--states`` random reachable states (ends of random walks of 1-12 actions from the initial
state, :func:`obtea.check.sampling.reachable_states`) are drawn once per problem, and each tree
is ticked from each of them. The table gives, per search, the cost from the initial state, the
expanded conditions, the planning time, the tree's nodes and the share of the states from
which the tree reaches the goal.

Problems: café goals (the paper's costs, first action list), random problems of the paper's
cases 0 and 3, small suite instances that both searches solve (``--suite DIR``), or the PDDL
problem files given with ``--pddl`` (alone: the other problems are then left out).

    .venv/bin/python benchmarks/guided_robustness.py --suite path/to/pddl-suite
    .venv/bin/python benchmarks/guided_robustness.py --no-dijkstra --budgets 0 10/step 1000 --pddl $(cat sample.txt)
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Iterator
from pathlib import Path

import numpy  # noqa: F401 -- h_max's arrays need it; imported here so no planning time includes the import

from obtea.bench.report import format_seconds, markdown_table
from obtea.bt import execute, walk
from obtea.check.sampling import reachable_states
from obtea.logic import Formula
from obtea.planning import plan
from obtea.planning.guided import DEFAULT_EXTRA_BUDGET, ExtraBudget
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


def _pddl(files: list[str]) -> Iterator[tuple[str, Task, Formula]]:
    from obtea.bench.pddl_pairs import find_pairs
    from obtea.domain import ground, load_domain

    for pair in find_pairs(files):
        task = ground(load_domain(pair.domain, pair.problem))
        yield f"{pair.problem.parent.name}/{pair.problem.name}", task, task.goal


def _budget(spec: str) -> ExtraBudget:
    conditions, _, share = spec.partition("@")
    return ExtraBudget.parse(conditions, share or "none")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--states", type=int, default=200, help="random reachable states per problem (default 200)")
    parser.add_argument("--budgets", nargs="+", metavar="SPEC", default=None,
                        help="the guided search's budgets: N or K/step, @S for a time share "
                             "(default: the planner's default budget)")
    parser.add_argument("--no-dijkstra", action="store_true", help="leave full OBTEA out (it does not "
                        "finish on most suite instances)")
    parser.add_argument("--cafe-goals", type=int, default=2, help="café goals per difficulty (default 2)")
    parser.add_argument("--random-runs", type=int, default=3, help="random problems per case (default 3)")
    parser.add_argument("--suite", type=Path, help="the curated PDDL suite's folder (its instances are skipped without it)")
    parser.add_argument("--pddl", nargs="+", metavar="FILE", help="PDDL problem files: these problems alone")
    args = parser.parse_args(argv)
    budgets = {spec: _budget(spec) for spec in args.budgets} if args.budgets else {"default": DEFAULT_EXTRA_BUDGET}
    searches: dict[str, dict] = {} if args.no_dijkstra else {"Dijkstra (full OBTEA)": {"search": "dijkstra"}}
    for spec, budget in budgets.items():
        searches[f"guided {spec}"] = {"search": "guided", "extra_conditions": budget}
    if args.pddl:
        problems = _pddl(args.pddl)
    else:
        problems = iter([*_cafe(args.cafe_goals), *_random(args.random_runs),
                         *(_suite(args.suite) if args.suite else ())])
    rows = []
    totals = {name: [0, 0] for name in searches}
    for name, task, goal in problems:
        states = reachable_states(task, args.states, seed=0)
        cells = [f"{name} ({len(states)})"]
        for search, options in searches.items():
            result = plan(task, goal, **options)
            reached = sum(execute(result.tree, state, STEP_LIMIT).reached for state in states)
            totals[search][0] += reached
            totals[search][1] += len(states)
            nodes = sum(1 for _ in walk(result.tree))
            share = 100 * reached / len(states) if states else 100.0
            cells.append(f"{result.cost:g}, {result.stats['expanded']}, {format_seconds(result.seconds)}, "
                         f"{nodes}, {share:.0f} %")
        rows.append(cells)
        print(f"done: {name}", file=sys.stderr, flush=True)
    print("cost, expanded conditions, planning time, tree nodes, share of the random states reached\n")
    print(markdown_table(["problem (states drawn)", *searches], rows), end="")
    for search, (reached, drawn) in totals.items():
        print(f"- {search}: the goal reached from {reached} of {drawn} states ({100 * reached / max(1, drawn):.1f} %)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
