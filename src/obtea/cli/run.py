"""``obtea run``: execute a planned (or saved) behavior tree and print the metrics (DESIGN §6)."""

from __future__ import annotations

import argparse
import sys

from ..bt import Execution, Node, execute, from_json
from ..errors import ObteaError
from ..fileio import parse_json, read_text_file
from ..strips import Task
from .common import add_command, add_problem_arguments, load_task, print_json
from .plan import add_planner_arguments, run_planner


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers,
        "run",
        handle,
        help="execute the behavior tree in simulation and print the metrics",
        description=(
            "Tick the planned behavior tree (or a saved one, --tree) against a simulated world\n"
            "from the initial state and report cost, condition ticks, literal checks and steps.\n"
            "Exit code 3 when the tree does not reach the goal.\n"
            "--log FILE.btlog writes BehaviorTree.CPP's FileLogger2 log of the run (Groot2 replays it);\n"
            "--log FILE.jsonl writes JSON lines: every node status, action and state change per tick.\n\n"
            "examples:\n"
            "  obtea run --problem examples/coffee.json --json\n"
            "  obtea run --problem examples/coffee.json --log run.btlog"
        ),
    )
    add_problem_arguments(parser)
    add_planner_arguments(parser)
    parser.add_argument("--tree", metavar="FILE", help="run this behavior tree (JSON, DESIGN §5) instead of planning")
    parser.add_argument("--step-limit", type=int, default=500, metavar="N", help="stop after N ticks (default 500)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--log", metavar="FILE", action="append", default=[],
                        help="write the execution log: FILE.btlog (BehaviorTree.CPP, Groot2) or FILE.jsonl "
                             "(JSON lines); may be given twice")


def handle(args: argparse.Namespace) -> int:
    if args.step_limit < 1:
        raise ObteaError(f"--step-limit must be at least 1, not {args.step_limit}")
    task = load_task(args)
    tree = tree_to_run(args, task)
    if args.log:
        run = _run_logged(tree, task, args)
    else:
        run = execute(tree, task.init, args.step_limit)
    report = {"status": run.status.value, "reached": run.reached, **run.metrics.as_dict()}
    if args.json:
        print_json(report)
    else:
        for key, value in report.items():
            shown = ", ".join(value) if isinstance(value, list) else value
            sys.stdout.write(f"{key}: {shown}\n")
    return 0 if run.reached else 3


def tree_to_run(args: argparse.Namespace, task: Task) -> Node:
    """The saved tree of ``--tree``, else the planned one."""
    return from_json(_read_json(args.tree), task) if args.tree else run_planner(task, args).tree


def _run_logged(tree, task, args: argparse.Namespace) -> Execution:
    """Execute while recording every tick, and write each ``--log`` file."""
    from ..bt.runlog import LOG_EXTENSIONS, record_run, write_log

    for path in args.log:
        if not path.lower().endswith(LOG_EXTENSIONS):
            raise ObteaError(f"{path}: a log file ends in .btlog (BehaviorTree.CPP, Groot2) or .jsonl (JSON lines)")
    trace = record_run(tree, task, step_limit=args.step_limit)
    for path in args.log:
        write_log(path, trace, domain=getattr(args, "domain_model", None), step_limit=args.step_limit)
    return trace.execution


def _read_json(path: str):
    """The tree of a tree file or of a ``plan --json`` output (its ``bt``)."""
    data = parse_json(read_text_file(path, "the tree"), path)
    return data.get("bt", data) if isinstance(data, dict) else data
