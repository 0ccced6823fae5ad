"""``obtea ground``: ground a domain and goal into the problem file of DESIGN §4 (or PDDL)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from ..errors import ObteaError
from ..strips import task_to_json, write_problem
from .commands import COMMANDS
from .common import add_command, add_problem_arguments, load_task, output_path


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers,
        "ground",
        handle,
        help=COMMANDS["ground"],
        description=(
            "Ground a domain (and goal) into the ground problem file of DESIGN §4, or write it as\n"
            "a PDDL domain + problem (for Fast Downward and other planners).\n\n"
            "examples:\n"
            '  obtea ground --domain cafe --goal "On_Coffee_Table1" --out problem.json\n'
            '  obtea ground --domain cafe --costs paper --copies 5 --goal "Active_AC" --out p.json\n'
            '  obtea ground --domain cafe --goal "On(Water,Table1)" --pddl out/'
        ),
    )
    add_problem_arguments(parser)
    parser.add_argument("--out", metavar="FILE", type=output_path, help="write the problem file here (default: stdout)")
    parser.add_argument("--pddl", metavar="DIR", type=output_path,
                        help="write DIR/domain.pddl and DIR/problem.pddl instead (integer costs)")


def handle(args: argparse.Namespace) -> int:
    task = load_task(args).task
    if args.pddl:
        if args.out:
            raise ObteaError("give --out (a JSON problem file) or --pddl DIR, not both")
        from ..domain.pddl import write_pddl

        folder = Path(args.pddl)
        write_pddl(task, folder / "domain.pddl", folder / "problem.pddl")
        print(f"wrote {folder / 'domain.pddl'} and {folder / 'problem.pddl'}: {len(task.atoms)} atoms, "
              f"{len(task.actions)} actions", file=sys.stderr)
        return 0
    if args.out:
        write_problem(task, args.out)
        print(f"wrote {args.out}: {len(task.atoms)} atoms, {len(task.actions)} actions, "
              f"{len(task.mutex_groups)} mutex groups", file=sys.stderr)
    else:
        json.dump(task_to_json(task), sys.stdout, indent=1)
        sys.stdout.write("\n")
    return 0
