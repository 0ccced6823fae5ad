"""``bench cafe``: OBTEA against BT Expansion on the 100 café goals (the paper's Table 3).

Every ground-truth goal of the café dataset is planned from the café initial state by both
planners, and the tree is ticked until the goal holds. Two cost settings:

* ``paper``: the paper's protocol, random costs 1-100 and 1-6 copies of each action class,
  giving ``lists`` independent action lists from one seed (``paper_cost_tasks``);
* ``human``: the fixed human-experience costs, one action list.

Averages follow the paper: per action list the mean over the goals of a difficulty, then the
mean over the lists. ``domain="cafe-reference"`` with ``assembly="reference"`` is the paper's
code exactly (its café, its term order), to compare with its numbers like for like.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

from ..domain.cafe import CAFE_DOMAINS
from ..errors import ObteaError
from ..intent.dataset import DIFFICULTIES, Example, cafe_instructions
from ..logic import Formula, parse_goal
from ..planning import ALGORITHMS, ASSEMBLIES
from ..strips import Task
from .measure import measure
from .random_bench import search_key
from .report import format_seconds, group, markdown_table, mean_of_means

COST_SETTINGS = ("paper", "human")
PAPER_SEED, PAPER_COPIES = 1, 5

# Averaged per (difficulty, algorithm) in the summary rows, list by list.
_MEAN_FIELDS = (
    "cost", "condition_ticks", "literal_checks", "reference_condition_ticks",
    "uncompacted_condition_ticks", "uncompacted_reference_condition_ticks",
    "planning_seconds", "expanded", "explored", "tree_nodes", "steps",
)


@dataclass(frozen=True)
class CafeSetting:
    """Which action lists a café run uses: the paper's random costs (``lists`` lists from
    ``seed``) or the human-experience costs (one list)."""

    costs: str = "paper"
    lists: int = 10
    seed: int = PAPER_SEED
    copies: int = PAPER_COPIES
    domain: str = "cafe"
    assembly: str = "cost"

    def __post_init__(self) -> None:
        if self.domain not in CAFE_DOMAINS:
            raise ObteaError(f"unknown café domain {self.domain!r}; expected {' or '.join(CAFE_DOMAINS)}")
        if self.assembly not in ASSEMBLIES:
            raise ObteaError(f"unknown assembly {self.assembly!r}; expected {' or '.join(ASSEMBLIES)}")
        if self.costs not in COST_SETTINGS:
            raise ObteaError(f"unknown cost setting {self.costs!r}; expected {' or '.join(COST_SETTINGS)}")
        if self.lists < 1:
            raise ObteaError(f"--lists must be at least 1 (got {self.lists})")
        if self.copies < 0:
            raise ObteaError(f"--copies must be 0 or more (got {self.copies})")

    @property
    def list_count(self) -> int:
        return self.lists if self.costs == "paper" else 1

    def describe(self) -> str:
        variant = "" if self.domain == "cafe" else f"{self.domain}, "
        variant += "" if self.assembly == "cost" else f"{self.assembly} assembly, "
        if self.costs == "human":
            return f"{variant}human-experience costs, 1 action list"
        lists = f"{self.lists} action list{'s' if self.lists != 1 else ''}"
        copies = f"1-{self.copies + 1} copies per action class" if self.copies else "no copies"
        return f"{variant}paper costs (seed {self.seed}, {lists}, {copies})"

    def key(self) -> tuple:
        variant = () if (self.domain, self.assembly) == ("cafe", "cost") else (self.domain, self.assembly)
        if self.costs == "human":
            return ("human", *variant)
        return ("paper", self.seed, self.lists, self.copies, *variant)


@lru_cache(maxsize=4)
def _tasks(setting: CafeSetting) -> tuple[Task, ...]:
    """The setting's ground café tasks (built once per process)."""
    from ..domain.cafe import cafe_task, paper_cost_tasks

    if setting.costs == "human":
        return (cafe_task(costs="human", domain_name=setting.domain),)
    return tuple(paper_cost_tasks(seed=setting.seed, lists=setting.lists, multiple_num=setting.copies,
                                  domain_name=setting.domain))


@lru_cache(maxsize=1)
def _predicates() -> tuple[str, ...]:
    from ..domain.cafe import load_cafe_domain

    return tuple(load_cafe_domain().predicate_names())


def cafe_task_for(setting: CafeSetting, action_list: int) -> Task:
    return _tasks(setting)[action_list]


def goal_formula(example: Example) -> Formula:
    """The example's goal, read in the dataset syntax against the café predicates."""
    return parse_goal(example.goal, predicates=_predicates())


def cafe_goals(difficulties: Sequence[str] = DIFFICULTIES, limit: int | None = None) -> list[Example]:
    """The café dataset's goals of the given difficulties (the first ``limit`` of each)."""
    examples = []
    for difficulty in difficulties:
        found = cafe_instructions((difficulty,))
        examples.extend(found if limit is None else found[:limit])
    return examples


@dataclass(frozen=True)
class CafeJob:
    """Both planners on one café goal with one action list."""

    setting: CafeSetting
    action_list: int
    example: Example
    algorithms: tuple[str, ...] = ALGORITHMS
    search: str = "dijkstra"  # OBTEA's search order

    @property
    def key(self) -> tuple:
        return ("cafe", *self.setting.key(), self.action_list, self.example.id, *self.algorithms,
                *search_key(self.search))

    def run(self) -> list[dict[str, Any]]:
        task = cafe_task_for(self.setting, self.action_list)
        goal = goal_formula(self.example)
        rows = []
        for algorithm in self.algorithms:
            measured = measure(task, goal, algorithm, with_uncompacted=algorithm == "obtea",
                               assembly=self.setting.assembly, search=self.search)
            rows.append({"costs": self.setting.costs, "list": self.action_list,
                         "difficulty": self.example.difficulty, "goal_id": self.example.id,
                         "goal": self.example.goal, "algorithm": algorithm,
                         "actions": len(task.actions), **measured})
        return rows


def cafe_jobs(setting: CafeSetting, examples: Sequence[Example], search: str = "dijkstra") -> Iterator[CafeJob]:
    for action_list in range(setting.list_count):
        for example in examples:
            yield CafeJob(setting, action_list, example, search=search)


def summarize(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (difficulty, algorithm): per list the mean over goals, then over lists."""
    summary = []
    ordered = sorted(rows, key=lambda r: (DIFFICULTIES.index(r["difficulty"]), r["algorithm"] != "bt-expansion"))
    for (difficulty, algorithm), members in group(ordered, lambda r: (r["difficulty"], r["algorithm"])).items():
        solved = [r for r in members if r["reached"]]
        entry: dict[str, Any] = {
            "costs": members[0]["costs"], "difficulty": difficulty, "algorithm": algorithm,
            "lists": len({r["list"] for r in members}), "goals": len({r["goal_id"] for r in members}),
            "runs": len(members), "reached": len(solved),
        }
        for field in _MEAN_FIELDS:
            value = mean_of_means(solved, field, by="list")
            if value is not None:
                entry[field] = value
        summary.append(entry)
    return summary


def table(summary: Sequence[dict[str, Any]]) -> str:
    """Difficulty by difficulty, baseline (B) and OBTEA (O) side by side.

    ``ticks`` are the paper-compatible counts (literals of every visited condition);
    ``nodes`` count condition-node visits; ``checks`` count literals evaluated with
    short-circuit (DESIGN §6).
    """
    lines = []
    for difficulty, entries in group(summary, lambda r: r["difficulty"]).items():
        algo = {e["algorithm"]: e for e in entries}
        b, o = algo.get("bt-expansion", {}), algo.get("obtea", {})
        any_entry = o or b
        lines.append([
            difficulty, f"{any_entry['goals']}×{any_entry['lists']}",
            b.get("cost"), o.get("cost"),
            b.get("reference_condition_ticks"), o.get("reference_condition_ticks"),
            b.get("condition_ticks"), o.get("condition_ticks"),
            b.get("literal_checks"), o.get("literal_checks"),
            b.get("tree_nodes"), o.get("tree_nodes"),
            format_seconds(b.get("planning_seconds")), format_seconds(o.get("planning_seconds")),
        ])
    headers = ["difficulty", "goals×lists", "cost B", "cost O", "ticks B", "ticks O", "nodes B", "nodes O",
               "checks B", "checks O", "tree B", "tree O", "plan B", "plan O"]
    return markdown_table(headers, lines)
