"""``bench compaction``: condition ticks against the maximum compaction depth (the paper's figure).

For each café goal and action list OBTEA plans once; the sub-goal trees are then compacted
again with every depth 0..max (0 = no compaction) and assembled as the planner assembles
them (as the setting's assembly orders them), and each tree is ticked from the initial state.
Compaction never changes which action fires, so cost and plan are the same at every depth;
only the checking work changes.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from typing import Any

from ..bt import Node, execute, tree_size
from ..errors import LimitExceededError, UnreachableGoalError
from ..intent.dataset import DIFFICULTIES, Example
from ..planning import PlanResult, plan
from .cafe_bench import CafeSetting, cafe_task_for, goal_formula
from .measure import STEP_LIMIT, stopped_by
from .random_bench import search_key
from .report import group, markdown_table, mean_of_means

DEFAULT_MAX_DEPTH = 19


def recompacted(result: PlanResult, depth: int) -> Node:
    """OBTEA's tree for ``result`` with compaction depth ``depth``, assembled as :func:`plan` does."""
    return result.recompacted(depth)


@dataclass(frozen=True)
class CompactionJob:
    """OBTEA on one café goal and action list, ticked at every compaction depth."""

    setting: CafeSetting
    action_list: int
    example: Example
    max_depth: int = DEFAULT_MAX_DEPTH
    search: str = "dijkstra"  # OBTEA's search order

    @property
    def key(self) -> tuple:
        return ("compaction", *self.setting.key(), self.action_list, self.example.id, self.max_depth,
                *search_key(self.search))

    def run(self) -> list[dict[str, Any]]:
        task = cafe_task_for(self.setting, self.action_list)
        try:
            result = plan(task, goal_formula(self.example), algorithm="obtea", compaction_depth=0,
                          assembly=self.setting.assembly, search=self.search)
        except (UnreachableGoalError, LimitExceededError, MemoryError) as err:
            return [{"costs": self.setting.costs, "list": self.action_list, "difficulty": self.example.difficulty,
                     "goal_id": self.example.id, "depth": None, "reached": False, **stopped_by(err)}]
        rows = []
        for depth in range(self.max_depth + 1):
            tree = recompacted(result, depth)
            run = execute(tree, task.init, STEP_LIMIT)
            rows.append({
                "costs": self.setting.costs, "list": self.action_list,
                "difficulty": self.example.difficulty, "goal_id": self.example.id, "depth": depth,
                "reached": run.reached, "cost": run.metrics.cost,
                "condition_ticks": run.metrics.condition_ticks,
                "literal_checks": run.metrics.literal_checks,
                "reference_condition_ticks": run.metrics.reference_condition_ticks,
                "tree_nodes": tree_size(tree).nodes,
            })
        return rows


def compaction_jobs(setting: CafeSetting, examples: Sequence[Example],
                    max_depth: int = DEFAULT_MAX_DEPTH, search: str = "dijkstra") -> Iterator[CompactionJob]:
    for action_list in range(setting.list_count):
        for example in examples:
            yield CompactionJob(setting, action_list, example, max_depth, search)


def summarize(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (difficulty, depth), plus ``all`` over every goal: means as in ``bench cafe``."""
    measured = [r for r in rows if r.get("depth") is not None and r["reached"]]
    summary = []
    sets = [(d, [r for r in measured if r["difficulty"] == d]) for d in DIFFICULTIES]
    sets.append(("all", measured))
    for difficulty, members in sets:
        for depth, at_depth in sorted(group(members, lambda r: r["depth"]).items()):
            entry: dict[str, Any] = {"difficulty": difficulty, "depth": depth,
                                     "goals": len({r["goal_id"] for r in at_depth})}
            for field in ("reference_condition_ticks", "condition_ticks", "literal_checks", "tree_nodes", "cost"):
                entry[field] = mean_of_means(at_depth, field, by="list")
            summary.append(entry)
    return summary


def table(summary: Sequence[dict[str, Any]]) -> str:
    """Depth by depth: paper-compatible ticks per difficulty, and our node ticks over all goals."""
    by_depth = group(summary, lambda r: r["depth"])
    lines = []
    for depth, entries in by_depth.items():
        cells = {e["difficulty"]: e for e in entries}
        line: list[Any] = [depth]
        for difficulty in (*DIFFICULTIES, "all"):
            line.append(cells.get(difficulty, {}).get("reference_condition_ticks"))
        everything = cells.get("all", {})
        line += [everything.get("condition_ticks"), everything.get("literal_checks"), everything.get("tree_nodes")]
        lines.append(line)
    headers = ["depth", "ticks easy", "ticks medium", "ticks hard", "ticks all", "nodes all", "checks all",
               "tree nodes all"]
    return markdown_table(headers, lines)
