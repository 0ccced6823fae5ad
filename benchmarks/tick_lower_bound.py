"""How few literal checks any tree could make on the café goals: a lower bound on the ticks.

A behavior tree ticked from the root keeps nothing between ticks, so on every tick it must
tell, by testing literals one at a time, which of the episode's states it is in: each state
of the executed plan asks for its own action, and the last one for SUCCESS. With ``n``
different answers (the plan's distinct actions plus SUCCESS), the tests form a binary
decision tree with ``n`` leaves, and the literals tested over the whole episode add up to at
least that tree's external path length, which is smallest when the tree is balanced:
``n*q + 2*(n - 2**q)`` with ``q = floor(log2 n)`` (one test when the goal holds at once, since
a tree that tests nothing answers SUCCESS everywhere). The paper's counter counts every
literal of a visited condition node, at least as many as are tested, so no tree that decides
with condition nodes (as both planners' trees do) can score below this on it for the same plan.

The script plans every café goal of the chosen difficulties with the paper's costs (one
action list, no copies: ``obtea bench cafe --costs paper --lists 1 --copies 0``), executes
OBTEA's tree and prints, per difficulty, the mean of the paper's counter against the mean
bound::

    .venv/bin/python benchmarks/tick_lower_bound.py
    .venv/bin/python benchmarks/tick_lower_bound.py --difficulty easy --goals
"""

from __future__ import annotations

import argparse
from statistics import mean

from obtea.bench.cafe_bench import CafeSetting, cafe_goals, cafe_task_for, goal_formula
from obtea.bt import execute
from obtea.planning import plan


def fewest_tests(answers: int) -> int:
    """The smallest external path length of a binary tree with ``answers`` leaves (at least 1)."""
    if answers <= 1:
        return 1
    q = answers.bit_length() - 1
    return answers * q + 2 * (answers - (1 << q))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--difficulty", action="append", choices=("easy", "medium", "hard"),
                        help="only these difficulties (repeatable; default all)")
    parser.add_argument("--goals", action="store_true", help="print one line per goal too")
    args = parser.parse_args(argv)
    task = cafe_task_for(CafeSetting(costs="paper", lists=1, copies=0), 0)
    by_difficulty: dict[str, list[tuple[int, int]]] = {}
    for example in cafe_goals(tuple(args.difficulty or ("easy", "medium", "hard"))):
        result = plan(task, goal_formula(example))
        run = execute(result.tree, task.init)
        bound = fewest_tests(len(set(run.metrics.actions)) + 1)
        ticks = run.metrics.reference_condition_ticks
        by_difficulty.setdefault(example.difficulty, []).append((ticks, bound))
        if args.goals:
            print(f"{example.id:10} {example.goal:50} steps {run.metrics.steps:2}  ticks {ticks:4}  bound {bound:3}")
    print("| difficulty | goals | ticks O (paper's counter) | lower bound, any tree | ratio |")
    print("|---|---:|---:|---:|---:|")
    for difficulty, pairs in by_difficulty.items():
        ticks, bound = mean(t for t, _ in pairs), mean(b for _, b in pairs)
        print(f"| {difficulty} | {len(pairs)} | {ticks:.1f} | {bound:.1f} | {ticks / bound:.2f}x |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
