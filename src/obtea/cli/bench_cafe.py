"""``obtea bench cafe`` and ``obtea bench compaction``: the café goals (the paper's Table 3 and
its compaction ablation). Declared by :mod:`obtea.cli.bench` when one of them runs."""

from __future__ import annotations

import argparse

from ..bench import cafe_bench, compaction_bench, plots
from ..domain.cafe import CAFE_DOMAINS
from ..errors import ObteaError
from ..intent.dataset import DIFFICULTIES
from ..planning import ASSEMBLIES
from .bench import Bench, add_run_options, bench_handler
from .commands import BENCHES
from .common import add_command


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


def register_cafe(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "cafe", bench_handler(_cafe),
        help=BENCHES["cafe"],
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
    add_run_options(parser, plot=False)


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


def register_compaction(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "compaction", bench_handler(_compaction),
        help=BENCHES["compaction"],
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
    add_run_options(parser, plot=True)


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
