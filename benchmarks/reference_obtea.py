"""OBTEA as the paper's code runs it, re-created from its description, beside obtea's.

The paper's code (REFERENCE §3.2, §3.3) searches by cost like obtea's OBTEA, but keeps no cost
map: every regressed condition is queued (ties broken by the heap's own order), a popped
condition joins the tree whether or not it was expanded before, and a regressed condition is
dropped when an expanded one is a subset of it or when it puts the robot in two places or
two things in its hand. Its compaction walks the branches left to right and merges each one
into the branch before when their conditions share literals (up to depth 3 for a one-term
goal, 500 otherwise); consecutive branches of the same action merge into the literals they
share. The DNF terms share the queue and the expanded conditions; their sub-trees keep the
DNF order, except that a term holding initially comes first (its cost is the only one
recorded).

This script plans each café goal both ways on ``cafe-reference`` with the paper's costs and
its term order (``obtea bench cafe --domain cafe-reference --assembly reference --costs
paper``; one list without copies by default), ticks both trees with the paper's counter and
prints the goals where obtea ticks more or the costs differ, then the means per difficulty
(the paper's code gives 11.5 / 40.5 / 143.7 on one list, REFERENCE §6.2)::

    .venv/bin/python benchmarks/reference_obtea.py
    .venv/bin/python benchmarks/reference_obtea.py --goal easy-3
    .venv/bin/python benchmarks/reference_obtea.py --lists 10     # slow: the paper's code's search
"""

from __future__ import annotations

import argparse
import heapq
import math
import statistics
import sys
from dataclasses import dataclass, field

from obtea.bench.cafe_bench import (
    PAPER_COPIES,
    CafeSetting,
    cafe_goals,
    cafe_task_for,
    goal_formula,
)
from obtea.bench.report import markdown_table
from obtea.bt import ActionNode, Condition, Fallback, Node, Sequence, execute
from obtea.intent.dataset import DIFFICULTIES
from obtea.logic import dnf
from obtea.logic.sympy_order import sympy_term_order
from obtea.planning import plan
from obtea.planning.mutex import MutexIndex
from obtea.strips import Action, Task, condition_holds
from obtea.subset_index import SubsetIndex

STEP_LIMIT = 500
ONE_TERM_DEPTH, MANY_TERMS_DEPTH = 3, 500


@dataclass(eq=False)
class _Queued:
    """A queued (condition, action) pair, compared by cost alone, as the paper's code compares."""

    condition: frozenset[int]
    action: Action | None
    cost: float

    def __lt__(self, other: _Queued) -> bool:
        return self.cost < other.cost


@dataclass
class _Shared:
    """The queue and the expanded conditions (indexed for the subset test), shared by the
    terms of one goal."""

    queue: list[_Queued] = field(default_factory=list)
    expanded: SubsetIndex = field(default_factory=SubsetIndex)


def _relevant_actions(task: Task) -> dict[int, list[int]]:
    """For each literal, the indices of the actions that add or require it: the only ones the
    paper's code's scan of every action can keep (built once per task)."""
    if "reference_relevant" not in task.derived:
        index: dict[int, list[int]] = {}
        for number, action in enumerate(task.actions):
            for literal in action.pre | {atom << 1 for atom in action.add - action.delete}:
                index.setdefault(literal, []).append(number)
        task.derived["reference_relevant"] = index
    return task.derived["reference_relevant"]


# The compaction works on small mutable trees: ("cond", literals), ("act", action),
# ("seq", [children]), ("sel", [children]).
_Tree = tuple


def _plain(node: _Tree) -> bool:
    return node[0] == "seq" and len(node[1]) == 2 and node[1][1][0] == "act"


def _merged(previous: _Tree, branch: _Tree, shared: frozenset[int]) -> _Tree:
    """The branch before and this one as one node guarded by the literals they share."""
    first, second = previous[1][0][1], branch[1][0][1]
    only_first, only_second = first - second, second - first
    act1, act2 = previous[1][1], branch[1][1]
    if _plain(previous) and act2[0] == "act" and act1[1].name == act2[1].name:
        if not only_second:
            return ("seq", [("cond", shared), act1])
        return ("seq", [("cond", shared), ("sel", [("cond", only_first), ("cond", only_second)]), act1])
    left = act1 if not only_first else ("seq", [("cond", only_first), act1])
    right = act2 if not only_second else ("seq", [("cond", only_second), act2])
    return ("seq", [("cond", shared), ("sel", [left, right])])


def compact(children: list[_Tree], depth: int) -> _Tree:
    """The paper's code's compaction of a sub-goal fallback's children, left to right."""
    stack: list[_Tree] = []
    depths: list[int] = []
    for branch in children:
        previous = stack[-1] if stack else None
        if branch[0] != "seq" or previous is None or previous[0] != "seq" or depths[-1] >= min(depth, 500):
            stack.append(branch)
            depths.append(0)
            continue
        first, second = previous[1][0][1], branch[1][0][1]
        shared = first & second
        if not shared:
            stack.append(branch)
            depths.append(0)
        elif not first - second and _plain(previous):
            continue  # this branch never fires: the one before holds wherever it holds
        elif len(previous[1]) == 3:
            action = previous[1][2]
            if (action[0] == "act" and branch[1][1][0] == "act" and action[1].name == branch[1][1][1].name
                    and not first - second and second - first):
                previous[1][1][1].append(("cond", second - first))
            else:
                stack.append(branch)
                depths.append(0)
        else:
            stack[-1] = _merged(previous, branch, shared)
            depths[-1] += 1
    return ("sel", stack)


def _node(tree: _Tree) -> Node:
    """The behavior tree of a compaction tree (iteratively: merges nest up to 500 levels)."""
    built: dict[int, Node] = {}
    stack: list[tuple[_Tree, bool]] = [(tree, False)]
    while stack:
        item, children_done = stack.pop()
        kind, value = item
        if kind == "cond":
            built[id(item)] = Condition(value)
        elif kind == "act":
            built[id(item)] = ActionNode(value)
        elif children_done:
            built[id(item)] = (Sequence if kind == "seq" else Fallback)([built.pop(id(c)) for c in value])
        else:
            stack.append((item, True))
            stack.extend((child, False) for child in value)
    return built[id(tree)]


def _regressed(action: Action, condition: frozenset[int]) -> frozenset[int] | None:
    """``(pre ∪ c) − add`` when ``action`` achieves or requires a literal of ``c`` and deletes
    none (the café of the paper's code has positive literals only)."""
    added = frozenset(atom << 1 for atom in action.add)
    if condition & frozenset(atom << 1 for atom in action.delete) or not condition & (action.pre | added):
        return None
    return (action.pre | condition) - added


def plan_term(task: Task, goal: frozenset[int], shared: _Shared, mutex: MutexIndex, depth: int) -> tuple[_Tree, float]:
    """One term's compacted sub-tree and the cost the paper's code records for it (0 when the
    term holds initially, infinite otherwise: it never records another)."""
    children: list[_Tree] = [("cond", goal)]
    heapq.heappush(shared.queue, _Queued(goal, None, 0.0))
    shared.expanded.add(goal)
    relevant = _relevant_actions(task)
    if condition_holds(goal, task.init):
        return ("sel", children), 0.0
    while shared.queue:
        popped = heapq.heappop(shared.queue)
        condition = popped.condition
        if condition != goal:
            children.append(("seq", [("cond", condition), ("act", popped.action)]) if condition
                            else ("act", popped.action))
            shared.expanded.add(condition)
            if condition_holds(condition, task.init):
                break
        candidates = sorted({number for literal in condition for number in relevant.get(literal, ())})
        for action in (task.actions[number] for number in candidates):  # in the list's order
            regressed = _regressed(action, condition)
            if regressed is None or mutex.violated(regressed) or shared.expanded.has_subset_of(regressed):
                continue
            heapq.heappush(shared.queue, _Queued(regressed, action, popped.cost + action.cost))
    return compact(children, depth), math.inf


def reference_tree(task: Task, terms: list[frozenset[int]]) -> Node:
    """The paper's code's OBTEA tree for a goal's terms (in its order)."""
    mutex = MutexIndex(task.mutex_groups)
    shared = _Shared()
    depth = ONE_TERM_DEPTH if len(terms) == 1 else MANY_TERMS_DEPTH
    planned = [plan_term(task, term, shared, mutex, depth) for term in terms]
    planned.sort(key=lambda pair: pair[1])  # stable: only a term holding initially moves
    subtrees = [_node(tree) for tree, _ in planned]
    return subtrees[0] if len(subtrees) == 1 else Fallback(subtrees)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--lists", type=int, default=1, help="action lists: 1 without copies (default), or more "
                                                            "with the paper's copies")
    parser.add_argument("--goal", action="append", metavar="ID", help="only this goal (e.g. easy-3; repeatable)")
    args = parser.parse_args(argv)
    sys.setrecursionlimit(max(sys.getrecursionlimit(), 20_000))  # ticking trees merged 500 levels deep
    setting = CafeSetting(costs="paper", lists=args.lists, copies=0 if args.lists == 1 else PAPER_COPIES,
                          domain="cafe-reference", assembly="reference")
    examples = [e for e in cafe_goals() if not args.goal or e.id in args.goal]
    if not examples:
        parser.error(f"no café goal {' '.join(args.goal)}")
    rows = []
    for action_list in range(args.lists):
        task = cafe_task_for(setting, action_list)
        for example in examples:
            formula = goal_formula(example)
            terms = task.conditions(sympy_term_order(dnf(formula)))
            paper = execute(reference_tree(task, terms), task.init, STEP_LIMIT).metrics
            ours = execute(plan(task, formula, assembly="reference").tree, task.init, STEP_LIMIT).metrics
            rows.append((action_list, example, paper, ours))
    lines = [[k, e.id, e.goal, p.cost, o.cost, p.reference_condition_ticks, o.reference_condition_ticks]
             for k, e, p, o in rows
             if p.cost != o.cost or p.reference_condition_ticks < o.reference_condition_ticks]
    print(f"{setting.describe()}: goals where obtea's OBTEA ticks more than the paper's code's, "
          "or pays another cost\n")
    print(markdown_table(["list", "goal", "formula", "cost, paper's code", "cost, obtea", "ticks, paper's code",
                          "ticks, obtea"], lines), end="")
    means = []
    for difficulty in DIFFICULTIES:
        chosen = [(p, o) for _, e, p, o in rows if e.difficulty == difficulty]
        if chosen:
            means.append([difficulty, len(chosen),
                          statistics.fmean(p.cost for p, _ in chosen), statistics.fmean(o.cost for _, o in chosen),
                          statistics.fmean(p.reference_condition_ticks for p, _ in chosen),
                          statistics.fmean(o.reference_condition_ticks for _, o in chosen),
                          sum(p.reference_condition_ticks < o.reference_condition_ticks for p, o in chosen)])
    print("\nmeans over goals and lists, OBTEA\n")
    print(markdown_table(["difficulty", "runs", "cost, paper's code", "cost, obtea", "ticks, paper's code",
                          "ticks, obtea", "runs where obtea ticks more"], means), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
