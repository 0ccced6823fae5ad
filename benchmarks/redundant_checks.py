"""Literals obtea's OBTEA trees tick on checks that decide nothing, café goal by café goal.

In a fallback, a branch ``Seq(c1, a)`` followed at once by a branch running the same action
``a`` under a condition ``c2 ⊆ c1`` decides nothing: wherever ``c1`` holds ``c2`` holds too, and
the next branch runs ``a`` anyway. Compaction can leave such pairs (``Fallback(Seq(Holding(
Nothing), MoveTo(Water)), MoveTo(Water))``); the paper's compaction merges consecutive branches
of one action instead. The script plans every café goal with OBTEA on ``cafe-reference`` in the
paper's term order (the like-for-like setting of docs/BENCHMARKS.md), drops those branches,
checks that the tree still executes the same actions, and prints the goals whose paper's
counter falls, with both counts::

    .venv/bin/python benchmarks/redundant_checks.py              # one list, no copies
    .venv/bin/python benchmarks/redundant_checks.py --lists 10   # the paper's 10 lists with copies
"""

from __future__ import annotations

import argparse
import sys

from obtea.bench.cafe_bench import (
    PAPER_COPIES,
    CafeSetting,
    cafe_goals,
    cafe_task_for,
    goal_formula,
)
from obtea.bench.report import markdown_table
from obtea.bt import ActionNode, Condition, Fallback, Node, Sequence, execute
from obtea.planning import plan
from obtea.strips import Action

STEP_LIMIT = 500


def _branch(node: Node) -> tuple[frozenset[int], Action] | None:
    """``(condition, action)`` of a ``Seq(condition, action)`` or bare action branch."""
    if isinstance(node, ActionNode):
        return frozenset(), node.action
    if (isinstance(node, Sequence) and len(node.children) == 2 and isinstance(node.children[0], Condition)
            and isinstance(node.children[1], ActionNode)):
        return frozenset(node.children[0].literals), node.children[1].action
    return None


def without_redundant_branches(node: Node) -> Node:
    """A copy of the tree without the branches whose next sibling runs the same action on a
    subset of their condition."""
    if not isinstance(node, (Fallback, Sequence)):
        return node
    children = [without_redundant_branches(child) for child in node.children]
    if isinstance(node, Fallback):
        branches = [_branch(child) for child in children]
        children = [child for i, child in enumerate(children)
                    if not (i + 1 < len(children) and branches[i] and branches[i + 1]
                            and branches[i][1] is branches[i + 1][1] and branches[i + 1][0] <= branches[i][0])]
    return type(node)(children)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lists", type=int, default=1, help="action lists: 1 without copies (default), or more "
                                                            "with the paper's copies")
    args = parser.parse_args(argv)
    setting = CafeSetting(costs="paper", lists=args.lists, copies=0 if args.lists == 1 else PAPER_COPIES,
                          domain="cafe-reference", assembly="reference")
    lines, runs = [], 0
    for action_list in range(args.lists):
        task = cafe_task_for(setting, action_list)
        for example in cafe_goals():
            tree = plan(task, goal_formula(example), assembly="reference").tree
            before = execute(tree, task.init, STEP_LIMIT)
            after = execute(without_redundant_branches(tree), task.init, STEP_LIMIT)
            if after.metrics.actions != before.metrics.actions:
                raise AssertionError(f"{example.id}, list {action_list}: dropping the branches changed the plan")
            runs += 1
            saved = before.metrics.reference_condition_ticks - after.metrics.reference_condition_ticks
            if saved:
                lines.append([action_list, example.id, example.goal, before.metrics.reference_condition_ticks,
                              after.metrics.reference_condition_ticks])
    print(f"{setting.describe()}: {len(lines)} of {runs} trees tick checks that decide nothing\n")
    print(markdown_table(["list", "goal", "formula", "ticks", "ticks without them"], lines), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
