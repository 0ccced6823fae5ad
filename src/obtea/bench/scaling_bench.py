"""``bench scaling``: planning time and explored conditions against the number of ground actions.

Random problems of the paper's generator at growing sizes, in one of two series:

* ``objects``: more objects, the schemas of cases 7-9 (|Pc| = 50, |Pa| = 50, MAC 5), so
  about 25 ground actions per object — cases 7, 8 and 9 are points of this series. The new
  actions are groundings on other objects, which never lead to the goal;
* ``schemas``: more action schemas on 2 objects (|Pc| = 50, MAC 5), so the added actions
  are mostly *relevant*: each can lead into the task object's conditions.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from typing import Any

from ..errors import ObteaError
from .random_bench import RandomJob, random_jobs
from .random_problems import RandomCase
from .report import format_seconds, group, markdown_table, mean_of

SERIES = ("objects", "schemas")
DEFAULT_SIZES = (100, 300, 1000, 3000, 10000, 30000, 100000)
_PREDICATES, _EXTRA, _COPIES = 50, 40, 5


def case_for(series: str, actions: int) -> RandomCase:
    """Generator parameters whose problems have about ``actions`` ground actions."""
    if actions < 20:
        raise ObteaError(f"scaling sizes start at 20 actions (got {actions})")
    if series == "objects":
        return RandomCase(max(2, round(actions / 25)), _PREDICATES, _EXTRA, _COPIES)
    if series == "schemas":
        # one ground action per extra schema, about 40 for the main path and its copies
        return RandomCase(2, _PREDICATES, max(0, actions - 40), _COPIES)
    raise ObteaError(f"unknown scaling series {series!r}; expected {' or '.join(SERIES)}")


def scaling_jobs(series: str, sizes: Sequence[int], runs: int, seed: int = 1,
                 search: str = "dijkstra") -> Iterator[RandomJob]:
    """``runs`` problems per size, each size its own random sequence from ``seed``."""
    for size in sizes:
        yield from random_jobs(f"{series}-{size}", runs, seed, parameters=case_for(series, size),
                               search=search)


def summarize(rows: Sequence[dict[str, Any]]) -> list[dict[str, Any]]:
    """One row per (size, algorithm): mean actions, planning time, explored and expanded."""
    summary = []
    for (case, algorithm), members in group(rows, lambda r: (r["case"], r["algorithm"])).items():
        solved = [r for r in members if r["reached"]]
        series, _, size = str(case).rpartition("-")
        entry: dict[str, Any] = {"series": series, "size": int(size), "algorithm": algorithm,
                                 "problems": len(members), "reached": len(solved)}
        for field in ("actions", "literals", "planning_seconds", "explored", "expanded", "cost"):
            entry[field] = mean_of(solved if field not in ("actions", "literals") else members, field)
        entry["explored_per_second"] = _rate(solved, "explored")
        entry["expanded_per_second"] = _rate(solved, "expanded")
        summary.append(entry)
    return summary


def _rate(rows: Sequence[dict[str, Any]], field: str) -> float | None:
    """Total ``field`` over total planning time (a per-problem mean of rates would be dominated
    by problems planned in microseconds)."""
    seconds = sum(r["planning_seconds"] for r in rows)
    return sum(r[field] for r in rows) / seconds if seconds > 0 else None


def table(summary: Sequence[dict[str, Any]]) -> str:
    lines = []
    for size, entries in group(summary, lambda r: r["size"]).items():
        algo = {e["algorithm"]: e for e in entries}
        b, o = algo.get("bt-expansion", {}), algo.get("obtea", {})
        ratio = (o["planning_seconds"] / b["planning_seconds"]
                 if o.get("planning_seconds") and b.get("planning_seconds") else None)
        lines.append([
            size, (o or b).get("problems"), (o or b).get("actions"),
            format_seconds(b.get("planning_seconds")), format_seconds(o.get("planning_seconds")),
            f"{ratio:.2f}×" if ratio is not None else "–",
            b.get("explored"), o.get("explored"), b.get("expanded"), o.get("expanded"),
        ])
    headers = ["size", "runs", "actions", "plan B", "plan O", "O/B", "explored B", "explored O",
               "expanded B", "expanded O"]
    return markdown_table(headers, lines)
