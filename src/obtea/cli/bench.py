"""``obtea bench``: the benchmarks that reproduce the paper's tables and figures.

Subcommands: ``cafe`` (the café goals, Table 3), ``random`` (random test sets, cases 0-9),
``compaction`` (condition ticks against compaction depth), ``scaling`` (planning time
against problem size), ``pddl`` (PDDL benchmark folders, optionally against Fast Downward),
``intent`` (goal interpretation) when that module is installed, and ``eai`` (EAI's goal
interpretation sets). Each is declared by a module of its own (:data:`DECLARED_BY`), imported
only when it runs.
Every run uses a process pool (or a dask cluster), shows a progress bar on stderr, can resume
from a results file, and prints a markdown table, or with ``--json`` one object ``{"rows": [...]}``.

A benchmark is a parser (``add_command(benches, NAME, bench_handler(prepare), ...)`` with
:func:`add_run_options`) and a ``prepare(args) -> Bench`` that checks the options and names
the jobs, the summary, the table and the title; :func:`bench_handler` runs the jobs under the
options' limits, summarises the rows and prints them (and writes ``--plot``).
"""

from __future__ import annotations

import argparse
import importlib
import importlib.util
import logging
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

from ..bench.runner import EXECUTORS, Job, Row, default_jobs, run_jobs
from ..errors import ObteaError
from ..planning import SEARCHES
from ..planning.limits import limits_as_default
from .commands import BENCHES, COMMANDS, LazySubParsers
from .common import add_command, add_limit_arguments, apply_limits, output_path, print_json

#: The module of this package that declares each benchmark, and its function that does.
DECLARED_BY: dict[str, tuple[str, str]] = {
    "cafe": ("bench_cafe", "register_cafe"),
    "random": ("bench_random", "register_random"),
    "compaction": ("bench_cafe", "register_compaction"),
    "scaling": ("bench_random", "register_scaling"),
    "pddl": ("bench_pddl", "register"),
    "eai": ("bench_eai", "register"),
    "intent": ("bench_intent", "register"),
}

log = logging.getLogger(__name__)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers, "bench", _handle_help,
        help=COMMANDS["bench"],
        description=(
            "Benchmarks that reproduce the paper's tables and figures.\n\n"
            "examples:\n"
            "  obtea bench cafe --lists 2\n"
            "  obtea bench random --case 0 --runs 100 --results case0.jsonl\n"
            "  obtea bench compaction --plot compaction.png\n"
            "  obtea bench scaling --runs 5 --plot scaling.png\n"
            "  obtea bench pddl benchmarks/gripper --check fd --results gripper.jsonl"
        ),
    )
    parser.set_defaults(bench_parser=parser)
    benches = parser.add_subparsers(dest="bench", metavar="BENCH", action=LazySubParsers)
    for name, help in BENCHES.items():
        module, function = DECLARED_BY[name]
        if importlib.util.find_spec(f"{__package__}.{module}") is not None:  # bench_intent may be left out
            benches.add_lazy(name, help, _declared_by(module, function))


def _declared_by(module: str, function: str) -> Callable[[LazySubParsers], None]:
    """The declaration ``function`` of the module ``module`` of this package, imported when called."""

    def declare(benches: LazySubParsers) -> None:
        getattr(importlib.import_module(f"{__package__}.{module}"), function)(benches)

    return declare


def _handle_help(args: argparse.Namespace) -> int:
    args.bench_parser.print_help()
    return 0


def add_run_options(parser: argparse.ArgumentParser, *, plot: bool, time_limit: float | None = None) -> None:
    """The options of every planning benchmark: workers, results file, output, search, limits,
    executor, and ``--plot`` when it draws a figure."""
    parser.add_argument("--jobs", type=int, default=default_jobs(), metavar="N",
                        help="worker processes (default: all cores, here %(default)s)")
    parser.add_argument("--results", metavar="FILE", type=output_path,
                        help="JSON-lines file of per-problem rows, written as they finish; "
                             "a rerun skips the problems already in it")
    parser.add_argument("--json", action="store_true", help='print one JSON object {"rows": [...]}')
    parser.add_argument("--search", choices=SEARCHES, default="dijkstra",
                        help="OBTEA's search order: dijkstra (by cost, default), astar (cost + "
                             "h_max from the initial state) or astar-h2 (cost + h^2); same costs, "
                             "fewer conditions")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")
    add_limit_arguments(parser, time_limit=time_limit)
    parser.add_argument("--executor", choices=EXECUTORS, default="local",
                        help="local: worker processes here (default); dask: the workers of a "
                             "dask.distributed cluster (with --scheduler), same results file and resume")
    parser.add_argument("--scheduler", metavar="ADDRESS", help="the dask scheduler, e.g. tcp://10.0.0.5:8786")
    if plot:
        parser.add_argument("--plot", metavar="PATH", type=output_path, help="also write the figure as PNG")


def _check_plot(args: argparse.Namespace) -> None:
    """Refuse a figure name that cannot be written, before any work is done."""
    plot = getattr(args, "plot", None)
    if plot and not plot.lower().endswith(".png"):
        raise ObteaError(f"--plot {plot}: the figure is written as PNG; use a .png file name")


def check_runs(runs: int) -> None:
    """``--runs`` counts problems: at least one."""
    if runs < 1:
        raise ObteaError(f"--runs must be at least 1 (got {runs})")


@dataclass
class Bench:
    """What one benchmark runs and how its rows are shown: a ``prepare(args) -> Bench``
    function checks the options and describes the run, :func:`bench_handler` does the rest
    (run the jobs, summarise the rows, write the figure, print the table or JSON)."""

    jobs: Iterable[Job]
    total: int  # jobs, for the progress bar
    description: str  # the progress bar's label
    summarize: Callable[[list[Row]], list[Row]]
    table: Callable[[list[Row]], str]  # the markdown table of the summary
    title: str | Callable[[list[Row]], str]  # the line above the table (or made from the rows)
    plot: Callable[[list[Row], str], None] | None = None  # writes the --plot figure
    json_extra: Callable[[list[Row]], dict[str, Any]] | None = None  # more keys beside "rows"
    run: Callable[[argparse.Namespace, Bench], list[Row]] | None = None  # default: _run_with_limits


def bench_handler(prepare: Callable[[argparse.Namespace], Bench]) -> Callable[[argparse.Namespace], int]:
    """The ``handler(args)`` of a benchmark subcommand: run → summarise → emit."""

    def handle(args: argparse.Namespace) -> int:
        _check_plot(args)
        bench = prepare(args)
        rows = (bench.run or _run_with_limits)(args, bench)
        summary = bench.summarize(rows)
        if bench.plot is not None and getattr(args, "plot", None):
            bench.plot(summary, args.plot)
        if args.json:
            print_json({"rows": summary, **(bench.json_extra(summary) if bench.json_extra else {})})
            return 0
        title = bench.title(rows) if callable(bench.title) else bench.title
        sys.stdout.write(f"{title}\n\n")
        sys.stdout.write(bench.table(summary) if summary else "(no results)\n")
        return 0

    handle.__doc__ = prepare.__doc__
    return handle


def run_in_workers(args: argparse.Namespace, bench: Bench) -> list[Row]:
    """Run the jobs with the options' executor, workers, results file and progress bar."""
    rows = run_jobs(bench.jobs, workers=args.jobs, results=args.results, progress=not args.no_progress,
                    description=bench.description, total=bench.total, executor=args.executor,
                    scheduler=args.scheduler)
    stopped = [row for row in rows if row.get("stopped")]
    if stopped:
        log.warning("%d problem(s) stopped by a limit, counted as not reached; the first: %s",
                    len(stopped), stopped[0]["stopped"])
    return rows


def _run_with_limits(args: argparse.Namespace, bench: Bench) -> list[Row]:
    """Run the jobs with the limits of the options as each problem's default."""
    with limits_as_default(apply_limits(args)):
        return run_in_workers(args, bench)
