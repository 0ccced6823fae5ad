"""``obtea run``: execute a planned (or saved) behavior tree and print the metrics (DESIGN §6)."""

from __future__ import annotations

import argparse
import json
import sys

from ..bt import execute, from_json
from ..errors import ObteaError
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
            "Exit code 3 when the tree does not reach the goal.\n\n"
            "example:\n"
            "  obtea run --problem examples/coffee.json --json"
        ),
    )
    add_problem_arguments(parser)
    add_planner_arguments(parser)
    parser.add_argument("--tree", metavar="FILE", help="run this behavior tree (JSON, DESIGN §5) instead of planning")
    parser.add_argument("--step-limit", type=int, default=500, metavar="N", help="stop after N ticks (default 500)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")


def handle(args: argparse.Namespace) -> int:
    task = load_task(args)
    if args.tree:
        tree = from_json(_read_json(args.tree), task)
    else:
        tree = run_planner(task, args).tree
    run = execute(tree, task.init, args.step_limit)
    report = {"status": run.status.value, "reached": run.reached, **run.metrics.as_dict()}
    if args.json:
        print_json(report)
    else:
        for key, value in report.items():
            shown = ", ".join(value) if isinstance(value, list) else value
            sys.stdout.write(f"{key}: {shown}\n")
    return 0 if run.reached else 3


def _read_json(path: str):
    try:
        with open(path, encoding="utf-8") as handle:
            data = json.load(handle)
        return data.get("bt", data) if isinstance(data, dict) else data
    except OSError as err:
        raise ObteaError(f"{path}: cannot read the tree ({err.strerror})") from None
    except json.JSONDecodeError as err:
        raise ObteaError(f"{path}:{err.lineno}:{err.colno}: invalid JSON: {err.msg}") from None
