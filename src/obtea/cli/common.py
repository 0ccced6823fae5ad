"""Pieces shared by the subcommands: options every command takes, JSON output, task loading."""

from __future__ import annotations

import argparse
import json
import sys
from typing import Any, Callable

from ..strips import Task, read_problem

_COMMON = argparse.ArgumentParser(add_help=False)
_COMMON.add_argument("-v", "--verbose", action="count", default=argparse.SUPPRESS,
                     help="more log output (-vv for debug)")
_COMMON.add_argument("--debug", action="store_true", default=argparse.SUPPRESS,
                     help="show tracebacks instead of one-line errors")


def add_command(
    subparsers: argparse._SubParsersAction,
    name: str,
    handler: Callable[[argparse.Namespace], int],
    help: str,
    description: str | None = None,
) -> argparse.ArgumentParser:
    """Add a subcommand that also accepts ``-v`` and ``--debug`` after its name."""
    parser = subparsers.add_parser(
        name,
        help=help,
        description=description or help,
        parents=[_COMMON],
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.set_defaults(handler=handler)
    return parser


def print_json(data: Any) -> None:
    """One JSON object on stdout, for tools."""
    json.dump(data, sys.stdout, indent=None, separators=(",", ":"), ensure_ascii=False)
    sys.stdout.write("\n")


def add_problem_arguments(parser: argparse.ArgumentParser) -> None:
    """``--problem FILE`` (a ground problem file) and ``--goal FORMULA``."""
    parser.add_argument("--problem", metavar="FILE", help="ground problem file (JSON, DESIGN §4)")
    parser.add_argument("--goal", metavar="FORMULA", help="goal formula; overrides the file's goal")


def load_task(args: argparse.Namespace) -> Task:
    """The task the arguments describe."""
    return read_problem(args.problem, goal=args.goal)
