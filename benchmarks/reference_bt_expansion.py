"""BT Expansion as the paper's code runs it, re-created from its description, beside obtea's.

The paper's code (docs/BENCHMARKS.md, "Per goal") expands breadth first like obtea's
``bt-expansion``, with three differences:

* an action leads into a condition ``c`` when it achieves *or requires* a literal of ``c``
  (``c ∩ (pre ∪ add − del) ≠ ∅``) and deletes none, so actions that only require one add
  branches ``c_a ⊇ c`` that can never fire first;
* ``c`` joins the expanded conditions after its actions are scanned, so those branches are
  not pruned by ``c`` itself;
* the DNF terms share the list of condition leaves and the expanded conditions: planning the
  second term first resumes the first term's breadth-first expansion, *inside the first
  term's tree*, leaf after leaf, until it picks a leaf that holds initially; the second
  term's sub-tree is then its bare goal condition.

This script plans each café goal both ways on ``cafe-reference`` with the paper's costs (one
action list, no copies: the setting of ``obtea bench cafe --domain cafe-reference --assembly
reference --costs paper --lists 1 --copies 0``), terms in the paper's order, ticks both trees
from the initial state with the paper's counter and prints the goals where obtea's ticks are
higher or the costs differ, then the means per difficulty (the paper's code gives 29.8 / 113.3 / 523.6).
``--fresh-terms`` plans each term with fresh state instead, to show what the sharing does::

    .venv/bin/python benchmarks/reference_bt_expansion.py
    .venv/bin/python benchmarks/reference_bt_expansion.py --goal hard-38 --fresh-terms
"""

from __future__ import annotations

import argparse
import statistics
import sys
from dataclasses import dataclass, field

from obtea.bench.cafe_bench import CafeSetting, cafe_goals, cafe_task_for, goal_formula
from obtea.bench.report import markdown_table
from obtea.bt import ActionNode, Fallback, Node, Sequence, execute
from obtea.bt import Condition as ConditionNode
from obtea.intent.dataset import DIFFICULTIES
from obtea.logic import dnf
from obtea.logic.sympy_order import sympy_term_order
from obtea.planning import plan
from obtea.planning.mutex import MutexIndex
from obtea.strips import Action, Condition, Task, condition_holds
from obtea.subset_index import SubsetIndex

SETTING = CafeSetting(costs="paper", lists=1, copies=0, domain="cafe-reference", assembly="reference")
STEP_LIMIT = 500


@dataclass(eq=False)
class _Leaf:
    """A condition leaf of the growing tree, the term whose tree holds it, its branches once expanded."""

    condition: Condition
    term: int
    branches: list[tuple[_Leaf, Action]] = field(default_factory=list)


@dataclass
class _SharedState:
    """What the paper's code keeps across the terms of one goal: every leaf made, in order,
    and the expanded conditions (as a set, and indexed for the subset test; ``first`` is where
    the scan for the first unexpanded leaf resumes: the leaves before it are all expanded)."""

    leaves: list[_Leaf] = field(default_factory=list)
    expanded: set[Condition] = field(default_factory=set)
    index: SubsetIndex = field(default_factory=SubsetIndex)
    first: int = 0

    def next_unexpanded(self) -> _Leaf | None:
        while self.first < len(self.leaves) and self.leaves[self.first].condition in self.expanded:
            self.first += 1
        return self.leaves[self.first] if self.first < len(self.leaves) else None


def _relevant(action: Action, condition: Condition) -> Condition | None:
    """``(pre ∪ c) − add`` when ``action`` achieves or requires a literal of ``c`` and deletes
    none (the café of the paper's code has positive literals only)."""
    added = frozenset(atom << 1 for atom in action.add)
    deleted = frozenset(atom << 1 for atom in action.delete)
    if condition & deleted or not condition & (action.pre | added):
        return None
    return (action.pre | condition) - added


def expand_term(task: Task, goal: Condition, term: int, state: _SharedState, mutex: MutexIndex) -> _Leaf:
    """One term's tree, grown as the paper's code grows it (from ``state`` left by earlier terms)."""
    root = _Leaf(goal, term)
    state.leaves.append(root)
    if condition_holds(goal, task.init):
        return root
    while True:
        leaf = state.next_unexpanded()
        if leaf is None:
            return root  # nothing left to expand: the term is unreachable
        if leaf.condition != goal and condition_holds(leaf.condition, task.init):
            return root
        runs = False
        for action in task.actions:
            regressed = _relevant(action, leaf.condition)
            if regressed is None or mutex.violated(regressed) or state.index.has_subset_of(regressed):
                continue
            child = _Leaf(regressed, leaf.term)
            leaf.branches.append((child, action))
            state.leaves.append(child)
            runs = runs or (leaf.term == term and condition_holds(regressed, task.init))
        state.expanded.add(leaf.condition)
        state.index.add(leaf.condition)
        if runs:  # the term's tree now runs from the initial state
            return root


def _node(leaf: _Leaf) -> Node:
    if not leaf.branches:
        return ConditionNode(leaf.condition)
    return Fallback([ConditionNode(leaf.condition),
                     *(Sequence([_node(child), ActionNode(action)]) for child, action in leaf.branches)])


def reference_tree(task: Task, terms: list[Condition], fresh_terms: bool = False) -> Node:
    """The paper's code's BT Expansion tree for a goal's terms (in its order)."""
    mutex = MutexIndex(task.mutex_groups)
    state = _SharedState()
    roots = []
    for number, term in enumerate(terms):
        roots.append(expand_term(task, term, number, _SharedState() if fresh_terms else state, mutex))
    subtrees = [_node(root) for root in roots]
    return subtrees[0] if len(subtrees) == 1 else Fallback(subtrees)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--goal", action="append", metavar="ID", help="only this goal (e.g. hard-38; repeatable)")
    parser.add_argument("--fresh-terms", action="store_true", help="plan each DNF term with fresh state")
    args = parser.parse_args(argv)
    task = cafe_task_for(SETTING, 0)
    examples = [e for e in cafe_goals() if not args.goal or e.id in args.goal]
    if not examples:
        parser.error(f"no café goal {' '.join(args.goal)}")
    rows = []
    for example in examples:
        formula = goal_formula(example)
        terms = task.conditions(sympy_term_order(dnf(formula)))
        paper = execute(reference_tree(task, terms, args.fresh_terms), task.init, STEP_LIMIT)
        ours = plan(task, formula, algorithm="bt-expansion", assembly="reference", step_limit=STEP_LIMIT)
        run = execute(ours.tree, task.init, STEP_LIMIT)
        rows.append((example, paper.metrics, run.metrics))
    lines = [[e.id, e.goal, p.cost, o.cost, p.reference_condition_ticks, o.reference_condition_ticks]
             for e, p, o in rows
             if p.cost != o.cost or p.reference_condition_ticks < o.reference_condition_ticks]
    print("goals where obtea's BT Expansion ticks more than the paper's code's, or pays another cost\n")
    print(markdown_table(["goal", "formula", "cost, paper's code", "cost, obtea", "ticks, paper's code",
                          "ticks, obtea"], lines), end="")
    means = []
    for difficulty in DIFFICULTIES:
        chosen = [(p, o) for e, p, o in rows if e.difficulty == difficulty]
        if chosen:
            means.append([difficulty, len(chosen),
                          statistics.fmean(p.reference_condition_ticks for p, _ in chosen),
                          statistics.fmean(o.reference_condition_ticks for _, o in chosen),
                          sum(p.reference_condition_ticks < o.reference_condition_ticks for p, o in chosen)])
    print("\nmean ticks, BT Expansion\n")
    print(markdown_table(["difficulty", "goals", "paper's code", "obtea", "goals where obtea ticks more"], means),
          end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
