"""``obtea plan``: plan a goal and print the behavior tree, its cost and plan (DESIGN §5)."""

from __future__ import annotations

import argparse
import json
import sys

from ..bt import to_text
from ..errors import LimitExceededError, ObteaError, UnreachableGoalError
from ..planning import ALGORITHMS, ASSEMBLIES, SEARCHES, PlanResult, plan
from ..planning.guided import DEFAULT_EXTRA_PER_STEP, DEFAULT_EXTRA_TIME_SHARE, ExtraBudget
from .commands import COMMANDS
from .common import (
    add_command,
    add_limit_arguments,
    add_problem_arguments,
    apply_limits,
    load_task,
    output_path,
    print_json,
)
from .export_options import add_retries_argument, check_out_retries, retries_of


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers,
        "plan",
        handle,
        help=COMMANDS["plan"],
        description=(
            "Plan the goal of a problem (or --goal) into a behavior tree that reaches it at minimal\n"
            "cost from the initial state. Exit code 2 when the goal is unreachable.\n\n"
            "examples:\n"
            "  obtea plan --problem examples/coffee.json\n"
            '  obtea plan --problem examples/coffee.json --goal "On(Tea,Table1)" --json\n'
            '  obtea plan --domain cafe --goal "On_Coffee_Table1" --out tree.xml\n'
            "  obtea plan --domain domain.pddl --problem p01.pddl --plan-out p01.plan\n"
            '  obtea plan --problem examples/coffee.json --init "RobotNear(Table1) Holding(Coffee)"'
        ),
    )
    add_problem_arguments(parser)
    add_planner_arguments(parser)
    parser.add_argument("--json", action="store_true", help="print one JSON object (DESIGN §5)")
    parser.add_argument("--out", metavar="PATH", type=output_path,
                        help="also write the tree; the format follows the extension (.xml .dot .svg .png .txt .json)")
    add_retries_argument(parser)
    parser.add_argument("--plan-out", metavar="FILE", type=output_path,
                        help="also write the executed plan in the IPC format ('(pick ball1 rooma left)' "
                             "lines and '; cost = N (unit cost|general cost)'), as VAL reads it")


def add_planner_arguments(parser: argparse.ArgumentParser) -> None:
    """Options shared by the commands that plan."""
    parser.add_argument("--algorithm", choices=ALGORITHMS, default="obtea",
                        help="obtea (optimal, default) or bt-expansion (the cost-blind baseline)")
    parser.add_argument("--compaction-depth", type=int, metavar="N", default=None,
                        help="maximum nesting of compacted checks; 0 = none (default 500: "
                             "unbounded, deeper was never worse on the café)")
    parser.add_argument("--no-mutex", action="store_true",
                        help="do not prune conditions with the task's mutex groups")
    add_limit_arguments(parser)
    parser.add_argument("--search", choices=SEARCHES, default="dijkstra",
                        help="OBTEA's search order: dijkstra (by cost, default), astar (cost + "
                             "h_max from the initial state: same plan cost, fewer conditions "
                             "expanded, a tree covering fewer other states) or astar-h2 (cost + h^2, "
                             "the dearest pair of literals: fewer still, after a table of every "
                             "literal pair; up to 2,000 atoms) or guided (along an optimal forward "
                             "plan from Fast Downward, or obtea's forward A* without it: same plan "
                             "cost, the plan's conditions plus --extra-conditions around them); "
                             "OBTEA only")
    add_extra_arguments(parser)
    parser.add_argument("--assembly", choices=ASSEMBLIES, default="cost",
                        help="cost: sub-trees of a multi-term goal by ascending cost (default); "
                             "reference: in the paper's code's order (first reachable term runs)")


def add_extra_arguments(parser: argparse.ArgumentParser, *, defaults: bool = True) -> None:
    """The guided search's budget beyond the optimal plan's conditions.

    ``defaults=False`` leaves both options ``None`` when not given (the help still shows the
    default they stand for): ``bench pddl`` tells a run with the default budget apart from one
    that names a budget, and keeps the rows of each budget apart in its results file."""
    parser.add_argument("--extra-conditions", metavar="N|K/step",
                        default=f"{DEFAULT_EXTRA_PER_STEP}/step" if defaults else None,
                        help="guided search: conditions expanded beyond the optimal plan's, each on a "
                             "plan from the initial state as cheap as the optimum: at most N, or K per "
                             f"step of the plan (default {DEFAULT_EXTRA_PER_STEP}/step)")
    parser.add_argument("--extra-time", metavar="S", default=f"{DEFAULT_EXTRA_TIME_SHARE:g}" if defaults else None,
                        help="guided search: the extra conditions stop after S times the forward plan's "
                             f"time ('none': no time bound; default {DEFAULT_EXTRA_TIME_SHARE:g})")


def extra_budget_of(args: argparse.Namespace) -> ExtraBudget:
    """The budget ``--extra-conditions`` and ``--extra-time`` give."""
    return ExtraBudget.parse(args.extra_conditions, args.extra_time)


def run_planner(task, args: argparse.Namespace) -> PlanResult:
    """Plan with the options of :func:`add_planner_arguments`."""
    if args.compaction_depth is not None and args.compaction_depth < 0:
        raise ObteaError("--compaction-depth must be 0 or more")
    return plan(
        task,
        algorithm=args.algorithm,
        compaction_depth=args.compaction_depth,
        use_mutexes=not args.no_mutex,
        limits=apply_limits(args),
        assembly=args.assembly,
        search=args.search,
        extra_conditions=extra_budget_of(args),
    )


def handle(args: argparse.Namespace) -> int:
    check_out_retries(args)
    task, domain = load_task(args)
    try:
        result = run_planner(task, args)
    except (UnreachableGoalError, LimitExceededError):
        if args.json:
            print_json({"goal_dnf": None, "cost": None, "plan": None, "bt": None, "stats": None})
        raise
    if args.out:  # the writers (and the PDDL reader beside the plan writer) load only when asked for
        from ..bt.export import write_tree

        write_tree(result.tree, task, args.out, domain=domain, retries=retries_of(args))
    if args.plan_out:
        from ..domain.pddl.plan_file import write_ipc_plan

        write_ipc_plan(task, result.plan, result.cost, args.plan_out)
    if args.json:
        print_json(result.to_json())
    else:
        print_result(result)
    return 0


def print_result(result: PlanResult) -> None:
    """The human-readable report of a plan."""
    out = sys.stdout
    out.write(f"goal (DNF): {' | '.join(' & '.join(term) for term in result.dnf)}\n")
    out.write(f"cost: {_number(result.cost)}\n")
    out.write(f"plan: {', '.join(result.plan) if result.plan else '(nothing to do: the goal holds)'}\n")
    stats = result.stats
    out.write(
        f"planning: {stats['seconds'] * 1000:.1f} ms, {stats['expanded']} conditions expanded, "
        f"{stats['explored']} explored ({result.algorithm})\n"
    )
    out.write("behavior tree:\n")
    for line in to_text(result.tree, result.task).splitlines():
        out.write(f"  {line}\n")


def _number(value: float) -> str:
    return json.dumps(int(value) if float(value).is_integer() else value)
