"""The ``obtea`` command: argument parsing, logging, and one-line errors for people.

Each subcommand lives in its own module with ``register(subparsers)``, which adds a parser
whose ``handler(args) -> int`` does the work. Errors derived from
:class:`~obtea.errors.ObteaError` print ``error: ...`` and exit 1 (2 when the goal is
unreachable); ``--debug`` shows the traceback instead.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import sys

from ..errors import ObteaError, UnreachableGoalError

# Subcommand modules, in the order ``obtea --help`` lists them.
COMMANDS = ("solve", "plan", "run", "interpret", "ground", "export", "domain", "bench")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="obtea",
        description=(
            "Turn an instruction into a behavior tree that reaches the goal at minimal cost.\n"
            'Run `obtea "Bring me a coffee at table one"` for the whole pipeline on the café domain.'
        ),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)")
    parser.add_argument("--debug", action="store_true", default=False,
                        help="show tracebacks instead of one-line errors")
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name in COMMANDS:
        importlib.import_module(f"{__package__}.{name}").register(subparsers)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser()
    first = next((i for i, a in enumerate(argv) if not a.startswith("-")), None)
    if first is not None and argv[first] not in COMMANDS:
        argv.insert(first, "solve")  # `obtea "instruction"` runs the whole pipeline
    args = parser.parse_args(argv)
    if args.command is None:
        parser.print_help()
        return 0
    level = logging.WARNING - 10 * min(args.verbose, 2)
    logging.basicConfig(level=level, format="%(levelname)s: %(message)s", stream=sys.stderr)
    try:
        return int(args.handler(args) or 0)
    except UnreachableGoalError as err:
        if args.debug:
            raise
        print(f"error: {err}", file=sys.stderr)
        return 2
    except ObteaError as err:
        if args.debug:
            raise
        print(f"error: {err}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # e.g. `obtea plan ... | head`: the reader is gone, stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0


if __name__ == "__main__":
    sys.exit(main())
