"""``bench pddl``: obtea (and optionally Fast Downward) on PDDL benchmark problems.

Each problem is one job per solver. obtea's job runs :mod:`obtea.bench.pddl_worker` in its own
process under a CPU-time and a memory limit (:func:`~obtea.processes.run_limited`), killed at
the limit; its plan is then replayed on the PDDL files (:mod:`obtea.domain.pddl.replay`), so a
plan counts as solved only when it is valid; ``cost`` is the cost obtea reports, ``plan_cost``
the plan's cost under the IPC semantics, and both must equal Fast Downward's optimum for
``same_cost``. Fast Downward's job (``--check fd``) runs its optimal configuration on the same
files under the same limits. Rows of the two solvers are merged per problem for the table.
"""

from __future__ import annotations

import json
import os
import re
import sys
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ..processes import run_limited
from .pddl_pairs import PddlPair
from .report import format_seconds, group, markdown_table

Row = dict[str, Any]
DEFAULT_TIME_LIMIT = 60.0
# The limit is on CPU time; the wall-clock deadline only catches a worker that hangs, and is
# generous because a shared machine gives a worker a fraction of a core.
WALL_FACTOR = 10.0


@dataclass(frozen=True)
class PddlJob:
    """One solver on one problem, under the limits."""

    solver: str
    domain: str | None
    problem: str
    time_limit: float | None = DEFAULT_TIME_LIMIT
    memory_mb: int | None = None
    max_conditions: int | None = None
    search: str = "dijkstra"  # obtea's search (planning.SEARCHES)
    # the guided search's budget, as --extra-conditions and --extra-time spell it (None: the default)
    extra: tuple[str, str] | None = None

    @property
    def key(self) -> tuple:
        """Rows of obtea's other searches, and of a guided search's other budgets, are kept
        apart from the default's in a results file."""
        other = (self.search,) if self.solver == "obtea" and self.search != "dijkstra" else ()
        if other and self.extra is not None:
            other += self.extra
        return ("pddl", self.solver, self.problem, *other)

    def run(self) -> list[Row]:
        row: Row = {"solver": self.solver, "domain": self.domain, "problem": self.problem,
                    "time_limit": self.time_limit, "memory_mb": self.memory_mb}
        if self.domain is None:
            row.update(parsed=False, solved=False, cost=None, error="no domain file found for this problem")
            return [row]
        if self.solver == "fd":
            row.update(self._run_fast_downward())
        else:
            row.update(self._run_obtea())
        return [row]

    def _run_obtea(self) -> Row:
        command = [sys.executable, "-m", "obtea.bench.pddl_worker", self.domain, self.problem,
                   str(self.max_conditions or 0), self.search, *(self.extra or ())]
        done = run_limited(command, time_limit=self.time_limit, memory_mb=self.memory_mb, wall_factor=WALL_FACTOR)
        events = {}
        for line in done.stdout.splitlines():
            try:
                event = json.loads(line)
                events[event["stage"]] = event
            except (json.JSONDecodeError, KeyError, TypeError):
                continue
        grounded, planned, failed = events.get("grounded"), events.get("planned"), events.get("error")
        row: Row = {"parsed": grounded is not None, "solved": False, "cost": None, "seconds": done.cpu_seconds,
                    "wall_seconds": done.wall_seconds, "search": self.search}
        if grounded:
            row.update(atoms=grounded["atoms"], actions=grounded["actions"],
                       ground_seconds=grounded["ground_seconds"])
        if planned and not done.timed_out:
            row.update(plan_seconds=planned["plan_seconds"], expanded=planned["expanded"],
                       explored=planned["explored"], tree_nodes=planned["tree_nodes"],
                       plan_length=len(planned["plan"]), cost=planned["cost"],
                       **{key: planned[key] for key in ("forward_planner", "forward_seconds", "extra_budget")
                          if key in planned})
            row.update(self._replay(planned["plan"]))
        elif failed:
            row["error"] = failed["error"]
            row["unreachable"] = failed["unreachable"]
        elif done.timed_out:
            # the CPU time counted is the worker's and its children's: with the guided search a
            # plan can come back inside the worker's own limit and still be past the problem's
            by = ", with Fast Downward's search" if planned and planned.get("forward_planner") == "fast-downward" else ""
            row["error"] = f"time limit ({self.time_limit or 0:g} s{by})"
        elif done.returncode < 0:
            row["error"] = f"killed by signal {-done.returncode}"
        else:
            tail = done.stderr.strip().splitlines()[-1:] or [f"exit code {done.returncode}"]
            row["error"] = "memory limit" if "MemoryError" in done.stderr else tail[0]
        return row

    def _replay(self, steps: list[str]) -> Row:
        """Check the plan on the PDDL files: a plan that does not replay is not a solution;
        ``plan_cost`` is its cost under the IPC semantics (``valid`` is None when the checker
        cannot replay the files)."""
        from ..domain.pddl.plan_file import parse_ipc_plan
        from ..domain.pddl.replay import ReplayError, replay_files

        try:
            result = replay_files(self.domain, self.problem, parse_ipc_plan("\n".join(steps)))
        except ReplayError as err:
            return {"solved": True, "valid": None, "plan_cost": None, "replay_error": str(err)}
        if not result.valid:
            return {"solved": False, "valid": False, "plan_cost": None, "error": f"invalid plan: {result.error}"}
        return {"solved": True, "valid": True, "plan_cost": result.cost}

    def _run_fast_downward(self) -> Row:
        from ..domain.pddl.fast_downward import solve_pddl_files

        result = solve_pddl_files(self.domain, self.problem, time_limit=self.time_limit, memory_mb=self.memory_mb)
        solved = result.status == "SOLVED_OPTIMALLY"
        if solved and self.time_limit and result.seconds is not None and result.seconds > self.time_limit:
            solved, result.status = False, "TIMEOUT"  # Fast Downward counts whole seconds
        row: Row = {"parsed": result.status != "ERROR", "solved": solved, "cost": result.cost, "status": result.status,
                    "search": result.search, "seconds": result.seconds}
        if solved:
            row["plan_length"] = len(result.plan)
        if result.error:
            row["error"] = result.error
        elif not solved:
            row["error"] = {"TIMEOUT": f"time limit ({self.time_limit or 0:g} s)", "OUT_OF_MEMORY": "memory limit",
                            "UNSOLVABLE_PROVEN": "unsolvable"}.get(result.status, result.status)
        return row


def pddl_jobs(pairs: Sequence[PddlPair], solvers: Sequence[str], time_limit: float | None,
              memory_mb: int | None, max_conditions: int | None = None,
              search: str = "dijkstra", extra: tuple[str, str] | None = None) -> Iterator[PddlJob]:
    """The jobs of every pair and solver, problem by problem (``None``: no such limit)."""
    for pair in pairs:
        for solver in solvers:
            yield PddlJob(solver, None if pair.domain is None else str(pair.domain), str(pair.problem),
                          time_limit, memory_mb, max_conditions, search, extra)


def merge(rows: Iterable[Row]) -> list[Row]:
    """One row per problem: obtea's fields, Fast Downward's under ``fd_``, and the comparison."""
    merged: dict[str, Row] = {}
    for row in rows:
        target = merged.setdefault(row["problem"], {"problem": row["problem"], "domain": row["domain"]})
        fields = {k: v for k, v in row.items() if k not in ("problem", "domain", "solver", "job")}
        if row["solver"] == "fd":
            target.update({f"fd_{k}": v for k, v in fields.items() if k not in ("time_limit", "memory_mb")})
        else:
            target.update(fields)
    for row in merged.values():
        if row.get("solved") and row.get("fd_solved"):
            costs = [c for c in (row.get("cost"), row.get("plan_cost")) if c is not None]
            row["same_cost"] = all(abs(c - row["fd_cost"]) < 1e-6 for c in costs)
    return list(merged.values())


def totals(rows: Sequence[Row]) -> Row:
    """The counts of the summary: instances, parsed, solved, same/different cost, refused, timeouts."""
    obtea = [r for r in rows if "parsed" in r]
    fd = [r for r in rows if "fd_parsed" in r]
    result: Row = {"instances": len(rows)}
    if obtea:
        result.update(
            obtea_run=len(obtea),
            obtea_parsed=sum(bool(r["parsed"]) for r in obtea),
            obtea_solved=sum(bool(r["solved"]) for r in obtea),
            obtea_refused=sum(not r["parsed"] and not str(r.get("error", "")).startswith("time limit")
                              for r in obtea),
            obtea_timeouts=sum(str(r.get("error", "")).startswith("time limit") for r in obtea),
            obtea_invalid_plans=sum(r.get("valid") is False for r in obtea),
        )
    if fd:
        result["fd_run"] = len(fd)
        result["fd_solved"] = sum(bool(r["fd_solved"]) for r in fd)
    if obtea and fd:
        result["both_solved"] = sum(bool(r.get("solved") and r.get("fd_solved")) for r in rows)
        result["same_cost"] = sum(r.get("same_cost") is True for r in rows)
        result["different_cost"] = sum(r.get("same_cost") is False for r in rows)
    return result


def table(rows: Sequence[Row], root: str | None = None) -> str:
    """The per-problem markdown table and the totals below it."""
    with_fd = any("fd_parsed" in r for r in rows)
    with_obtea = any("parsed" in r for r in rows)
    headers = ["problem"]
    if with_obtea:
        headers += ["parsed", "solved", "cost", "time", "expanded", "tree"]
    if with_fd:
        headers += ["FD cost", "FD", "FD time"]
    headers.append("note")
    body = []
    for row in rows:
        cells: list[Any] = [_short(row["problem"], root)]
        if with_obtea:
            cells += [_yes(row.get("parsed")), _yes(row.get("solved")), _cost(row.get("cost")),
                      format_seconds(row.get("seconds")), row.get("expanded"), row.get("tree_nodes")]
        if with_fd:
            cells += [_cost(row.get("fd_cost")), _yes(row.get("fd_solved")), format_seconds(row.get("fd_seconds"))]
        note = row.get("error") or ""
        if row.get("plan_cost") is not None and abs(row["plan_cost"] - row["cost"]) > 1e-6:
            note = f"the plan's IPC cost is {_cost(row['plan_cost'])}"
        if row.get("same_cost") is False:
            note = f"{note + '; ' if note else ''}Fast Downward's optimum is {_cost(row['fd_cost'])}"
        elif not note and with_fd and row.get("fd_error"):
            note = f"FD: {row['fd_error']}"
        cells.append(_strip_root(note, root)[:90])
        body.append(cells)
    summary = totals(rows)
    lines = [f"- {name.replace('_', ' ')}: {value}" for name, value in summary.items()]
    return markdown_table(headers, body) + "\n" + "\n".join(lines) + "\n"


def domain_table(rows: Sequence[Row], root: str | None = None) -> str:
    """One line per domain folder (the totals of its problems, and the first reason obtea
    gave for a problem it did not solve), then the totals of all."""
    def folder(row: Row) -> str:
        if not row.get("domain"):
            return "(none)"
        parent = Path(row["domain"]).parent
        shown = _short(str(parent), root)
        return parent.absolute().name if shown == "." else shown

    groups = group(rows, folder)
    headers = ["domain", "instances", "obtea run", "obtea solved", "FD run", "FD solved", "same cost",
               "different cost", "refused", "timeouts", "first reason obtea did not solve"]
    body = []
    for name, members in groups.items():
        counts = totals(members)
        reasons = [r.get("error") for r in members if "parsed" in r and not r.get("solved") and r.get("error")]
        reason = _FILE_PREFIX.sub("", _strip_root(reasons[0] if reasons else "", root))
        body.append([name, counts["instances"], counts.get("obtea_run", 0), counts.get("obtea_solved", "–"),
                     counts.get("fd_run", 0), counts.get("fd_solved", "–"),
                     counts.get("same_cost", "–"), counts.get("different_cost", "–"),
                     counts.get("obtea_refused", "–"), counts.get("obtea_timeouts", "–"), reason[:80]])
    lines = [f"- {name.replace('_', ' ')}: {value}" for name, value in totals(rows).items()]
    return markdown_table(headers, body) + "\n" + "\n".join(lines) + "\n"


# "domain.pddl + p01.pddl: " or "p01.pddl:4:2: " at the start of a message
_FILE_PREFIX = re.compile(r"^\S+\.pddl(:\d+)*( \+ \S+\.pddl(:\d+)*)?:\s*")


def _strip_root(text: str, root: str | None) -> str:
    """A message with the common folder left out of its paths (absolute or relative)."""
    if not root:
        return text
    for prefix in (root, os.path.relpath(root)):
        text = text.replace(f"{prefix}/", "")
    return text


def _short(path: str, root: str | None) -> str:
    if root:
        try:
            return str(Path(path).absolute().relative_to(root))
        except ValueError:
            pass
    return path


def _yes(value: Any) -> str:
    return "–" if value is None else ("yes" if value else "no")


def _cost(value: Any) -> str:
    if value is None:
        return "–"
    return str(int(value)) if float(value).is_integer() else f"{value:g}"
