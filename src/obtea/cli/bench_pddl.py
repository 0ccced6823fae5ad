"""``obtea bench pddl``: obtea on PDDL benchmark folders, optionally against Fast Downward.
Declared by :mod:`obtea.cli.bench` when it runs."""

from __future__ import annotations

import argparse

from ..bench import pddl_bench
from ..bench.pddl_pairs import find_pairs
from ..bench.runner import ResultsLog, Row
from ..errors import ObteaError
from ..planning.guided import DEFAULT_EXTRA_PER_STEP, DEFAULT_EXTRA_TIME_SHARE, ExtraBudget
from .bench import Bench, add_run_options, bench_handler, run_in_workers
from .commands import BENCHES
from .common import add_command, check_memory_limit
from .plan import add_extra_arguments


def register(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "pddl", bench_handler(_pddl),
        help=BENCHES["pddl"],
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
    add_run_options(parser, plot=False, time_limit=pddl_bench.DEFAULT_TIME_LIMIT)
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
                 run=report if args.report else run_in_workers)


def _common_folder(paths: list[str]) -> str | None:
    """The folder the table's problem names are shown relative to (the one folder given)."""
    import os

    folders = [p if os.path.isdir(p) else os.path.dirname(p) for p in paths]
    common = os.path.commonpath([os.path.abspath(f) for f in folders]) if folders else None
    return common if common and all(os.path.abspath(p).startswith(common) for p in paths) else None
