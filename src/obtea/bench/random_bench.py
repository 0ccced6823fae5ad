"""``bench random``: OBTEA against BT Expansion on the paper's random test sets (cases 0-9).

Per problem, both planners plan the goal (compaction depth 500, the paper's setting for
random sets) and the tree is ticked from the start state; OBTEA's uncompacted tree is ticked
too. Rows are averaged over the problems of a case.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from ..planning import ALGORITHMS
from .measure import measure
from .random_problems import CASES, RandomCase, RandomProblem, generate
from .report import format_seconds, group, markdown_table, mean_of

RANDOM_COMPACTION_DEPTH = 500

# Averaged per (case, algorithm) in the summary rows.
_MEAN_FIELDS = (
    "literals", "states", "actions", "cost", "condition_ticks", "literal_checks",
    "reference_condition_ticks", "uncompacted_condition_ticks", "uncompacted_literal_checks",
    "uncompacted_reference_condition_ticks", "planning_seconds", "expanded", "explored",
    "tree_nodes", "uncompacted_tree_nodes", "steps",
)


@dataclass(frozen=True)
class RandomJob:
    """Both planners on one generated problem."""

    problem: RandomProblem
    case: int | str  # a paper case number, or a label for other parameters
    compaction_depth: int = RANDOM_COMPACTION_DEPTH
    algorithms: tuple[str, ...] = ALGORITHMS
    search: str = "dijkstra"  # OBTEA's search order

    @property
    def key(self) -> tuple:
        c = self.problem.case
        return ("random", c.objects, c.cond_predicates, c.extra_action_predicates, c.max_copies,
                self.problem.seed, self.problem.index, self.compaction_depth, *self.algorithms,
                *search_key(self.search))

    def run(self) -> list[dict[str, Any]]:
        goal = self.problem.goal_formula()
        figures = self.problem.figures()
        rows = []
        for algorithm in self.algorithms:
            # a task of its own for each planner: the first to touch a task's literal sets
            # pays for hashing them, which would count against whichever planner ran first
            task = self.problem.to_task()
            measured = measure(task, goal, algorithm, compaction_depth=self.compaction_depth,
                               with_uncompacted=algorithm == "obtea", search=self.search)
            rows.append({"case": self.case, "seed": self.problem.seed,
                         "problem": self.problem.index, "algorithm": algorithm,
                         **figures, **measured})
        return rows


def search_key(search: str) -> tuple[str, ...]:
    """What a job's key adds for OBTEA's search order (nothing for the default, so results
    files written before the option existed still resume)."""
    return () if search == "dijkstra" else (search,)


def random_jobs(case: int | str, runs: int, seed: int = 1, parameters: RandomCase | None = None,
                algorithms: tuple[str, ...] = ALGORITHMS, search: str = "dijkstra") -> Iterator[RandomJob]:
    """Jobs for the first ``runs`` problems of a paper case (or of ``parameters``, labelled
    ``case``), generated lazily and in sequence."""
    if parameters is None:
        parameters = CASES[case]
    for problem in generate(parameters, runs, seed):
        yield RandomJob(problem, case, algorithms=algorithms, search=search)


def summarize(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (case, algorithm): means over its problems, and how many were solved."""
    summary = []
    for (case, algorithm), members in group(rows, lambda r: (r["case"], r["algorithm"])).items():
        solved = [r for r in members if r["reached"]]
        entry: dict[str, Any] = {"case": case, "algorithm": algorithm, "problems": len(members),
                                 "reached": len(solved)}
        for field in _MEAN_FIELDS:
            source = solved if field not in ("literals", "states", "actions") else members
            value = mean_of(source, field)
            if value is not None:
                entry[field] = value
        summary.append(entry)
    return summary


def table(summary: Sequence[dict[str, Any]]) -> str:
    """The paper's table layout: one line per case, baseline (B) and OBTEA (O) side by side.

    ``ticks`` are the paper-compatible counts (literals of every visited condition);
    ``nodes`` count condition-node visits (DESIGN §6); ``NC`` is OBTEA without compaction.
    """
    by_case = group(summary, lambda r: r["case"])
    lines = []
    for case, entries in by_case.items():
        algo = {e["algorithm"]: e for e in entries}
        b, o = algo.get("bt-expansion", {}), algo.get("obtea", {})
        any_entry = o or b
        params = CASES.get(case) if isinstance(case, int) else None
        lines.append([
            str(case),
            (f"{params.objects} {params.cond_predicates} {params.action_predicates} {params.max_copies}"
             if params else "–"),
            str(any_entry.get("problems", 0)),
            any_entry.get("literals"), any_entry.get("states"), any_entry.get("actions"),
            b.get("cost"), o.get("cost"),
            b.get("reference_condition_ticks"), o.get("reference_condition_ticks"),
            o.get("uncompacted_reference_condition_ticks"),
            b.get("condition_ticks"), o.get("condition_ticks"), o.get("uncompacted_condition_ticks"),
            format_seconds(b.get("planning_seconds")), format_seconds(o.get("planning_seconds")),
        ])
    headers = ["case", "O Pc Pa MAC", "runs", "Literals", "States", "Actions", "cost B", "cost O",
               "ticks B", "ticks O", "ticks NC", "nodes B", "nodes O", "nodes NC", "plan B", "plan O"]
    return markdown_table(headers, lines)
