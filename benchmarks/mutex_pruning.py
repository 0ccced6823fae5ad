"""How much the inferred mutex groups shrink OBTEA's search on the café dataset goals.

Every goal of the café dataset is planned from the café initial state with the task's mutex
groups (``plan(..., use_mutexes=True)``, the default) and without them
(``use_mutexes=False``). Without the groups the search can grow by orders of magnitude, so
each planning run gets a time budget (``--budget`` seconds, in a child process that is
stopped when the budget is spent). The script prints, per difficulty, the mean conditions
explored (generated) and expanded and the total planning time on the goals both runs
finished, and how many goals ran out of budget without the groups. Both runs must find the
same optimal cost (pruning with invariants never loses a solution). Grounding is not timed.

    .venv/bin/python benchmarks/mutex_pruning.py
    .venv/bin/python benchmarks/mutex_pruning.py --difficulty easy medium --budget 120
    .venv/bin/python benchmarks/mutex_pruning.py --costs paper --copies 5
"""

from __future__ import annotations

import argparse
import multiprocessing
import re
import statistics
import sys
from importlib import resources

from obtea.bench.report import format_seconds, markdown_table
from obtea.domain.cafe import cafe_task
from obtea.planning import plan

DIFFICULTIES = ("easy", "medium", "hard")


def dataset_goals(difficulty: str) -> list[str]:
    """The dataset goals of one difficulty, in file order."""
    text = resources.files("obtea").joinpath("data", "cafe", "instructions",
                                             f"{difficulty}_instr_goal.txt").read_text(encoding="utf-8")
    return [m.group(1).strip() for m in re.finditer(r"^Goal:\s*(.+)$", text, re.MULTILINE)]


def _plan_into(queue, costs: str, seed: int, copies: int, goal: str, use_mutexes: bool) -> None:
    task = cafe_task(costs, goal=goal, seed=seed, multiple_num=copies)
    result = plan(task, use_mutexes=use_mutexes)
    queue.put((result.cost, result.stats["explored"], result.stats["expanded"], result.stats["seconds"]))


def plan_within(budget: float, *args) -> tuple | None:
    """(cost, explored, expanded, seconds) of one planning run, or None past the budget."""
    context = multiprocessing.get_context("fork")
    queue = context.Queue()
    child = context.Process(target=_plan_into, args=(queue, *args))
    child.start()
    child.join(budget)
    if child.is_alive():
        child.terminate()
        child.join()
        return None
    return queue.get() if not queue.empty() else None


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--difficulty", nargs="+", choices=DIFFICULTIES, default=list(DIFFICULTIES),
                        help="which dataset goals (default: all)")
    parser.add_argument("--budget", type=float, default=30.0,
                        help="seconds per planning run without the groups (default 30)")
    parser.add_argument("--costs", choices=("human", "paper"), default="human",
                        help="human-experience costs (default) or the paper's random costs")
    parser.add_argument("--seed", type=int, default=1, help="seed of the paper costs (default 1)")
    parser.add_argument("--copies", type=int, default=0, help="paper costs: extra copies per family (default 0)")
    args = parser.parse_args(argv)

    base = cafe_task(args.costs, seed=args.seed, multiple_num=args.copies)
    print(f"café: {len(base.atoms)} literals, {len(base.actions)} actions, {len(base.mutex_groups)} mutex "
          f"groups; costs {args.costs}" + (f" (seed {args.seed}, copies {args.copies})" if args.costs == "paper"
                                           else "") + f"; budget {args.budget:g} s", flush=True)
    rows = []
    for difficulty in args.difficulty:
        finished: list[tuple[tuple, tuple]] = []
        out_of_budget = 0
        for goal in dataset_goals(difficulty):
            config = (args.costs, args.seed, args.copies, goal)
            with_groups = plan_within(10 * args.budget, *config, True)
            without = plan_within(args.budget, *config, False)
            if with_groups is None:
                print(f"error: {goal}: no plan within {10 * args.budget:g} s even with the groups", file=sys.stderr)
                return 1
            if without is None:
                out_of_budget += 1
                print(f"  {difficulty} {goal}: with the groups {with_groups[1]} explored in "
                      f"{format_seconds(with_groups[3])}; without: over {args.budget:g} s", flush=True)
                continue
            if with_groups[0] != without[0]:
                print(f"error: {goal}: cost {with_groups[0]} with the groups, {without[0]} without", file=sys.stderr)
                return 1
            finished.append((with_groups, without))
        if not finished:
            rows.append([difficulty, 0, "", "", "", "", "", "", out_of_budget])
            continue
        mean = lambda index, which: statistics.mean(pair[which][index] for pair in finished)  # noqa: E731, B023
        total = lambda which: sum(pair[which][3] for pair in finished)  # noqa: E731, B023
        rows.append([
            difficulty, len(finished),
            f"{mean(1, 1):.0f}", f"{mean(1, 0):.0f}",
            f"{mean(2, 1):.1f}", f"{mean(2, 0):.1f}",
            format_seconds(total(1)), format_seconds(total(0)),
            out_of_budget,
        ])
    print(markdown_table(
        ["goals", "finished", "explored without", "explored with", "expanded without", "expanded with",
         "time without", "time with", f"without: over {args.budget:g} s"],
        rows,
    ))
    return 0


if __name__ == "__main__":
    sys.exit(main())
