"""``obtea bench random`` and ``obtea bench scaling``: the paper's random problems, and
problems of growing size. Declared by :mod:`obtea.cli.bench` when one of them runs."""

from __future__ import annotations

import argparse

from ..bench import random_bench, scaling_bench
from ..bench.random_problems import CASES
from ..bench.runner import Row
from .bench import Bench, add_run_options, bench_handler, check_runs
from .commands import BENCHES
from .common import add_command


def register_random(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "random", bench_handler(_random),
        help=BENCHES["random"],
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
    add_run_options(parser, plot=False)


def _random(args: argparse.Namespace) -> Bench:
    check_runs(args.runs)
    cases = list(dict.fromkeys(args.case))

    def jobs():
        for case in cases:
            yield from random_bench.random_jobs(case, args.runs, args.seed, search=args.search)

    return Bench(jobs(), args.runs * len(cases), "random", random_bench.summarize, random_bench.table,
                 f"random sets, {args.runs} problems per case, seed {args.seed}")


def register_scaling(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "scaling", bench_handler(_scaling),
        help=BENCHES["scaling"],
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
    add_run_options(parser, plot=True)


def _scaling(args: argparse.Namespace) -> Bench:
    check_runs(args.runs)
    sizes = list(dict.fromkeys(args.sizes))
    for size in sizes:
        scaling_bench.case_for(args.series, size)  # reject bad sizes before any work
    jobs = scaling_bench.scaling_jobs(args.series, sizes, args.runs, args.seed, args.search)
    title = f"scaling ({args.series}), {args.runs} problems per size"
    return Bench(jobs, args.runs * len(sizes), "scaling", scaling_bench.summarize, scaling_bench.table, title,
                 plot=lambda summary, path: _scaling_plot(summary, path, title))


def _scaling_plot(summary: list[Row], path: str, title: str) -> None:
    """Write the ``--plot`` figure; the plotting modules load only for a figure."""
    from ..bench import plots

    plots.scaling_plot(summary, path, title)
