"""Planning speed of OBTEA and BT Expansion on large random problems.

By default the problems are the paper's random case 9 (500 objects, 50 condition predicates,
50 action predicates, up to 5 copies): about 25 000 literals and 12 500 ground actions each.
Both planners plan every problem in this one process, one after the other, and the script
prints the planning time per problem and the conditions explored and expanded per second
(totals over total planning time). Building the ground task is not timed.

    .venv/bin/python benchmarks/planning_speed.py --runs 10
    .venv/bin/python benchmarks/planning_speed.py --case 2 --runs 5 --seed 3
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

from obtea.bench.random_problems import CASES, generate
from obtea.bench.report import format_seconds, markdown_table
from obtea.planning import ALGORITHMS, plan

COMPACTION_DEPTH = 500  # the paper's setting for random sets


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=5, help="problems (default 5)")
    parser.add_argument("--case", type=int, default=9, choices=sorted(CASES), help="random case (default 9)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the problem sequence (default 1)")
    args = parser.parse_args(argv)
    if args.runs < 1:
        parser.error("--runs must be at least 1")

    seconds: dict[str, list[float]] = {a: [] for a in ALGORITHMS}
    explored: dict[str, int] = dict.fromkeys(ALGORITHMS, 0)
    expanded: dict[str, int] = dict.fromkeys(ALGORITHMS, 0)
    literals, actions = [], []
    for problem in generate(CASES[args.case], args.runs, args.seed):
        goal = problem.goal_formula()
        if goal is None:
            continue  # an empty goal holds at once: nothing to plan
        started = time.perf_counter()
        task = problem.to_task()
        built = time.perf_counter() - started
        figures = problem.figures()
        literals.append(figures["literals"])
        actions.append(figures["actions"])
        line = [f"problem {problem.index}: {figures['literals']} literals, {figures['actions']} actions "
                f"(built in {built:.2f} s)"]
        for algorithm in ALGORITHMS:
            result = plan(task, goal, algorithm=algorithm, compaction_depth=COMPACTION_DEPTH)
            seconds[algorithm].append(result.seconds)
            explored[algorithm] += result.stats["explored"]
            expanded[algorithm] += result.stats["expanded"]
            line.append(f"{algorithm} {format_seconds(result.seconds)}")
        print("; ".join(line), file=sys.stderr)

    if not literals:
        print("no problem with a non-empty goal", file=sys.stderr)
        return 1
    rows = []
    for algorithm in ALGORITHMS:
        total = sum(seconds[algorithm])
        rows.append([
            algorithm, len(seconds[algorithm]),
            format_seconds(statistics.fmean(seconds[algorithm])),
            format_seconds(statistics.median(seconds[algorithm])),
            format_seconds(max(seconds[algorithm])),
            f"{explored[algorithm] / total:,.0f}" if total else "–",
            f"{expanded[algorithm] / total:,.0f}" if total else "–",
            explored[algorithm] / len(seconds[algorithm]),
            expanded[algorithm] / len(seconds[algorithm]),
        ])
    print(f"random case {args.case} ({CASES[args.case].label()}), seed {args.seed}: "
          f"{statistics.fmean(literals):,.0f} literals, {statistics.fmean(actions):,.0f} actions on average\n")
    print(markdown_table(["algorithm", "problems", "mean time", "median time", "max time",
                          "explored/s", "expanded/s", "explored", "expanded"], rows), end="")
    obtea, baseline = statistics.fmean(seconds["obtea"]), statistics.fmean(seconds["bt-expansion"])
    if baseline > 0:
        print(f"\nOBTEA / BT Expansion mean planning time: {obtea / baseline:.2f}×")
    return 0


if __name__ == "__main__":
    sys.exit(main())
