"""``obtea bench``: the benchmarks that reproduce the paper's tables and figures.

Subcommands: ``cafe`` (the café goals, Table 3), ``random`` (random test sets, cases 0-9),
``compaction`` (condition ticks against compaction depth), ``scaling`` (planning time
against problem size), ``pddl`` (PDDL benchmark folders, optionally against Fast Downward),
``intent`` (goal interpretation) when that module is installed, and ``eai`` (EAI's goal
interpretation sets, :mod:`obtea.cli.bench_eai`).
Every run uses a process pool (or a dask cluster), shows a progress bar on stderr, can resume
from a results file, and prints a markdown table, or with ``--json`` one object ``{"rows": [...]}``.

A benchmark is a parser (``add_command(benches, NAME, bench_handler(prepare), ...)`` with
:func:`_add_run_options`) and a ``prepare(args) -> Bench`` that checks the options and names
the jobs, the summary, the table and the title; :func:`bench_handler` runs the jobs under the
options' limits, summarises the rows and prints them (and writes ``--plot``).
"""

from __future__ import annotations

import argparse
import importlib.util
import logging
import sys
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

from ..bench import cafe_bench, compaction_bench, pddl_bench, plots, random_bench, scaling_bench
from ..bench.pddl_pairs import find_pairs
from ..bench.random_problems import CASES
from ..bench.runner import EXECUTORS, Job, ResultsLog, Row, default_jobs, run_jobs
from ..domain.cafe import CAFE_DOMAINS
from ..errors import ObteaError
from ..intent.dataset import DIFFICULTIES
from ..planning import ASSEMBLIES, SEARCHES
from ..planning.guided import DEFAULT_EXTRA_PER_STEP, DEFAULT_EXTRA_TIME_SHARE, ExtraBudget
from ..planning.limits import limits_as_default
from .bench_eai import register as register_eai
from .common import add_command, add_limit_arguments, apply_limits, check_memory_limit, output_path, print_json
from .plan import add_extra_arguments

log = logging.getLogger(__name__)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers, "bench", _handle_help,
        help="run the benchmarks of the paper (café, random sets, compaction, scaling)",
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
    benches = parser.add_subparsers(dest="bench", metavar="BENCH")
    _register_cafe(benches)
    _register_random(benches)
    _register_compaction(benches)
    _register_scaling(benches)
    _register_pddl(benches)
    register_eai(benches)
    if importlib.util.find_spec(f"{__package__}.bench_intent") is not None:
        from .bench_intent import register as register_intent

        register_intent(benches)


def _handle_help(args: argparse.Namespace) -> int:
    args.bench_parser.print_help()
    return 0


def _add_run_options(parser: argparse.ArgumentParser, *, plot: bool, time_limit: float | None = None) -> None:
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


def _add_cafe_options(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--costs", choices=cafe_bench.COST_SETTINGS, default="paper",
                        help="paper: random costs 1-100 and 1-6 copies per action class, --lists lists "
                             "(default); human: the fixed human-experience costs, one list")
    parser.add_argument("--lists", type=int, default=10, metavar="N",
                        help="action lists of the paper setting (default 10)")
    parser.add_argument("--seed", type=int, default=cafe_bench.PAPER_SEED,
                        help="seed of the paper setting's costs and copies (default 1)")
    parser.add_argument("--copies", type=int, default=cafe_bench.PAPER_COPIES, metavar="N",
                        help="paper setting: up to N extra copies of each action class "
                             "(default 5; 0 = one copy of each action)")
    parser.add_argument("--domain", choices=CAFE_DOMAINS, default="cafe",
                        help="cafe: the café with the reference's bugs fixed (default); cafe-reference: "
                             "the paper's code's café exactly (open-world literals, its quirks)")
    parser.add_argument("--assembly", choices=ASSEMBLIES, default="cost",
                        help="cost: sub-trees of a multi-term goal by ascending cost (default); "
                             "reference: in the paper's code's order (sympy's DNF order, first "
                             "reachable term runs)")
    parser.add_argument("--difficulty", choices=DIFFICULTIES, action="append",
                        help="only these difficulties (repeatable; default all)")
    parser.add_argument("--goals", type=int, metavar="N",
                        help="only the first N goals of each difficulty (default all 100)")


def _register_cafe(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "cafe", bench_handler(_cafe),
        help="OBTEA vs BT Expansion on the 100 café goals (the paper's Table 3)",
        description=(
            "Plan each café goal from the café initial state with OBTEA and with BT Expansion,\n"
            "tick the tree to the goal, and average cost, condition ticks, literal checks,\n"
            "planning time and tree size per difficulty (per list over goals, then over lists).\n"
            "'ticks' count the literals of every visited condition (the paper's counter), 'nodes'\n"
            "condition-node visits, 'checks' literals evaluated with short-circuit.\n\n"
            "examples:\n"
            "  obtea bench cafe                        # paper protocol, 10 lists, all goals\n"
            "  obtea bench cafe --costs human --json\n"
            "  obtea bench cafe --lists 1 --goals 5 --difficulty easy"
        ),
    )
    _add_cafe_options(parser)
    _add_run_options(parser, plot=False)


def _cafe_setting(args: argparse.Namespace) -> cafe_bench.CafeSetting:
    return cafe_bench.CafeSetting(costs=args.costs, lists=args.lists, seed=args.seed, copies=args.copies,
                                  domain=args.domain, assembly=args.assembly)


def _cafe_examples(args: argparse.Namespace):
    if args.goals is not None and args.goals < 1:
        raise ObteaError("--goals must be at least 1")
    return cafe_bench.cafe_goals(tuple(args.difficulty or DIFFICULTIES), args.goals)


def _cafe(args: argparse.Namespace) -> Bench:
    setting = _cafe_setting(args)
    examples = _cafe_examples(args)
    return Bench(cafe_bench.cafe_jobs(setting, examples, args.search), len(examples) * setting.list_count,
                 "café", cafe_bench.summarize, cafe_bench.table, f"café, {setting.describe()}")


def _register_random(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "random", bench_handler(_random),
        help="OBTEA vs BT Expansion on the paper's random test sets (cases 0-9)",
        description=(
            "Generate the paper's random problems (the first --runs of a case from --seed) and plan\n"
            "each with OBTEA and BT Expansion (compaction depth 500), ticking the trees from the\n"
            "start state. Cases (|O|, |Pc|, |Pa|, MAC):\n"
            + "".join(f"  {n}: ({c.objects}, {c.cond_predicates}, {c.action_predicates}, {c.max_copies})\n"
                      for n, c in CASES.items())
            + "\nexamples:\n"
            "  obtea bench random --case 0 --runs 100\n"
            "  obtea bench random --case 3 4 5 --results random.jsonl --json"
        ),
    )
    parser.add_argument("--case", type=int, nargs="+", required=True, choices=sorted(CASES), metavar="N",
                        help="case number(s) 0-9")
    parser.add_argument("--runs", type=int, default=1000, metavar="N", help="problems per case (default 1000)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the problem sequence (default 1)")
    _add_run_options(parser, plot=False)


def _random(args: argparse.Namespace) -> Bench:
    _check_runs(args.runs)
    cases = list(dict.fromkeys(args.case))

    def jobs():
        for case in cases:
            yield from random_bench.random_jobs(case, args.runs, args.seed, search=args.search)

    return Bench(jobs(), args.runs * len(cases), "random", random_bench.summarize, random_bench.table,
                 f"random sets, {args.runs} problems per case, seed {args.seed}")


def _register_compaction(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "compaction", bench_handler(_compaction),
        help="condition ticks against the maximum compaction depth on the café goals",
        description=(
            "Plan every café goal with OBTEA once, compact its sub-trees with each maximum depth\n"
            "0..--max-depth (0 = none), and tick each tree from the initial state.\n\n"
            "examples:\n"
            "  obtea bench compaction --plot compaction.png\n"
            "  obtea bench compaction --lists 1 --goals 5"
        ),
    )
    _add_cafe_options(parser)
    parser.add_argument("--max-depth", type=int, default=compaction_bench.DEFAULT_MAX_DEPTH, metavar="N",
                        help="largest depth (default 19)")
    _add_run_options(parser, plot=True)


def _compaction(args: argparse.Namespace) -> Bench:
    if args.max_depth < 0:
        raise ObteaError("--max-depth must be 0 or more")
    setting = _cafe_setting(args)
    examples = _cafe_examples(args)
    jobs = compaction_bench.compaction_jobs(setting, examples, args.max_depth, args.search)
    title = f"café, {setting.describe()}"
    return Bench(jobs, len(examples) * setting.list_count, "compaction", compaction_bench.summarize,
                 compaction_bench.table, title,
                 plot=lambda summary, path: plots.compaction_plot(summary, path, f"Compaction depth: {title}"))


def _register_scaling(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "scaling", bench_handler(_scaling),
        help="planning time and explored conditions against the number of ground actions",
        description=(
            "Random problems of growing size, planned by OBTEA and BT Expansion. Series:\n"
            "  objects: more objects with the schemas of cases 7-9 (the added actions are\n"
            "           groundings on other objects, irrelevant to the goal);\n"
            "  schemas: more action schemas on 2 objects (the added actions are relevant).\n\n"
            "examples:\n"
            "  obtea bench scaling --runs 5 --plot scaling.png\n"
            "  obtea bench scaling --series schemas --sizes 100 1000 10000"
        ),
    )
    parser.add_argument("--series", choices=scaling_bench.SERIES, default="objects",
                        help="what grows (default objects)")
    parser.add_argument("--sizes", type=int, nargs="+", default=list(scaling_bench.DEFAULT_SIZES), metavar="N",
                        help="target numbers of ground actions (default 100 300 ... 100000)")
    parser.add_argument("--runs", type=int, default=10, metavar="N", help="problems per size (default 10)")
    parser.add_argument("--seed", type=int, default=1, help="seed of each size's sequence (default 1)")
    _add_run_options(parser, plot=True)


def _scaling(args: argparse.Namespace) -> Bench:
    _check_runs(args.runs)
    sizes = list(dict.fromkeys(args.sizes))
    for size in sizes:
        scaling_bench.case_for(args.series, size)  # reject bad sizes before any work
    jobs = scaling_bench.scaling_jobs(args.series, sizes, args.runs, args.seed, args.search)
    title = f"scaling ({args.series}), {args.runs} problems per size"
    return Bench(jobs, args.runs * len(sizes), "scaling", scaling_bench.summarize, scaling_bench.table, title,
                 plot=lambda summary, path: plots.scaling_plot(summary, path, title))


def _register_pddl(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "pddl", bench_handler(_pddl),
        help="obtea on PDDL benchmark folders, optionally against Fast Downward's optimum",
        description=(
            "Plan every domain/problem pair of the given folders (searched recursively) and files.\n"
            "A problem goes with the domain file named after it (p01-domain.pddl, domain_p01.pddl,\n"
            "d01.pddl), else domain.pddl beside it, else the domain file beside it or above it\n"
            "that declares the domain the problem names. Each problem runs in its own process,\n"
            "killed once it has used --time-limit seconds of CPU time (here a per-problem limit\n"
            "on CPU time) or passes --memory-limit; --max-conditions bounds obtea's search inside\n"
            "it. obtea's plan is replayed on the PDDL files (VAL-style) and counts only when\n"
            "valid. --check fd also runs Fast Downward (A* with LM-cut, optimal; blind A* where\n"
            "LM-cut refuses the task) under the same limits. With --search guided, the rows of\n"
            "each --extra-conditions / --extra-time budget are kept apart in --results.\n\n"
            "examples:\n"
            "  obtea bench pddl suite/ --check fd --jobs 2 --results suite.jsonl\n"
            "  obtea bench pddl gripper/domain.pddl gripper/prob01.pddl --time-limit 10 --json"
        ),
    )
    parser.add_argument("paths", nargs="+", metavar="DIR|FILE", help="benchmark folders or PDDL files")
    parser.add_argument("--check", choices=("fd",), help="fd: also solve every problem with Fast Downward")
    parser.add_argument("--check-only", action="store_true",
                        help="run only the --check solver (fills a results file that a later run reuses)")
    parser.add_argument("--report", action="store_true",
                        help="run nothing: print what the --results file holds for these problems "
                             "(a sweep still running, or one stopped early)")
    parser.add_argument("--by-domain", action="store_true",
                        help="print one line per domain folder instead of one per problem")
    _add_run_options(parser, plot=False, time_limit=pddl_bench.DEFAULT_TIME_LIMIT)
    add_extra_arguments(parser, defaults=False)


def _pddl(args: argparse.Namespace) -> Bench:
    if args.time_limit is not None and args.time_limit < 0:
        raise ObteaError(f"--time-limit must be 0 or more seconds, not {args.time_limit:g}")
    if args.memory_limit is not None:
        check_memory_limit(args.memory_limit, least=64)  # per problem: a Python process needs 64 MB
    if args.max_conditions < 0:
        raise ObteaError(f"--max-conditions must be 0 or more, not {args.max_conditions}")
    if args.check_only and not args.check:
        raise ObteaError("--check-only needs --check fd")
    if args.report and not args.results:
        raise ObteaError("--report needs --results FILE")
    if args.check == "fd":
        from ..domain.pddl.fast_downward import fast_downward_available

        if not fast_downward_available():
            raise ObteaError("--check fd needs the up-fast-downward package")
    pairs = find_pairs(args.paths)
    solvers = (["obtea"] if not args.check_only else []) + ([args.check] if args.check else [])
    seconds = args.time_limit or None
    memory = None if args.memory_limit is None else int(args.memory_limit)
    extra = None
    if args.extra_conditions is not None or args.extra_time is not None:
        if args.search != "guided":
            raise ObteaError("--extra-conditions and --extra-time apply to --search guided only")
        extra = (args.extra_conditions or f"{DEFAULT_EXTRA_PER_STEP}/step",
                 args.extra_time or f"{DEFAULT_EXTRA_TIME_SHARE:g}")
        ExtraBudget.parse(*extra)  # refused here, not once per problem
    jobs = pddl_bench.pddl_jobs(pairs, solvers, seconds, memory, args.max_conditions or None, args.search, extra)
    root = _common_folder(args.paths)
    table = pddl_bench.domain_table if args.by_domain else pddl_bench.table

    def title(rows: list[Row]) -> str:
        limits = {(r.get("time_limit"), r.get("memory_mb")) for r in rows} if args.report else {(seconds, memory)}
        if len(limits) != 1:
            return "PDDL problems (rows run under different limits)"
        time_limit, memory_mb = limits.pop()
        shown = [f"{time_limit:g} s CPU time" if time_limit else "no time limit",
                 f"{memory_mb} MB" if memory_mb else "no memory limit"]
        return f"PDDL problems, {' and '.join(shown)} per problem and solver"

    def report(_args: argparse.Namespace, bench: Bench) -> list[Row]:
        held = ResultsLog(args.results).load(repair=False)
        return [row for job in bench.jobs for row in held.get(job.key, [])]

    return Bench(jobs, len(pairs) * len(solvers), "pddl", pddl_bench.merge, lambda merged: table(merged, root),
                 title, json_extra=lambda merged: {"totals": pddl_bench.totals(merged)},
                 run=report if args.report else _run_in_workers)


def _common_folder(paths: list[str]) -> str | None:
    """The folder the table's problem names are shown relative to (the one folder given)."""
    import os

    folders = [p if os.path.isdir(p) else os.path.dirname(p) for p in paths]
    common = os.path.commonpath([os.path.abspath(f) for f in folders]) if folders else None
    return common if common and all(os.path.abspath(p).startswith(common) for p in paths) else None


def _check_plot(args: argparse.Namespace) -> None:
    """Refuse a figure name that cannot be written, before any work is done."""
    plot = getattr(args, "plot", None)
    if plot and not plot.lower().endswith(".png"):
        raise ObteaError(f"--plot {plot}: the figure is written as PNG; use a .png file name")


def _check_runs(runs: int) -> None:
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


def _run_in_workers(args: argparse.Namespace, bench: Bench) -> list[Row]:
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
        return _run_in_workers(args, bench)
