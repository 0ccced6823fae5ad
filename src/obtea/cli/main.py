"""The ``obtea`` command: argument parsing, logging, and one-line errors for people.

Each subcommand lives in its own module with ``register(subparsers)``, which adds a parser
whose ``handler(args) -> int`` does the work. Errors derived from
:class:`~obtea.errors.ObteaError` print one short ``error: ...`` and exit with the error's
code (docs/ERRORS.md: 1 bad input, 2 unreachable goal, 4 a limit reached); so do input nested
too deeply for Python's recursion and running out of memory. SIGTERM ends the command like
Ctrl-C does, so output files being written are cleaned up. ``--debug`` shows the traceback
instead.
"""

from __future__ import annotations

import argparse
import importlib
import logging
import os
import signal
import sys
from types import FrameType

from .. import __version__
from ..errors import EXIT_INTERRUPTED, EXIT_LIMIT, EXIT_TERMINATED, ObteaError, abbreviate

# Subcommand modules, in the order ``obtea --help`` lists them.
COMMANDS = ("solve", "plan", "run", "view", "interpret", "ground", "export", "check", "domain", "bench")


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="obtea",
        description=(
            "Turn an instruction into a behavior tree that reaches the goal at minimal cost.\n"
            'Run `obtea "Bring me a coffee at table one"` for the whole pipeline on the café domain.'
        ),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    parser.add_argument("--version", action="version", version=f"obtea {__version__}")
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
    previous = _terminate_on_sigterm()
    try:
        return int(args.handler(args) or 0)
    except ObteaError as err:
        if args.debug:
            raise
        return _fail(str(err), err.exit_code)
    except RecursionError:
        if args.debug:
            raise
        return _fail("the input is nested too deeply to process", 1)
    except MemoryError:
        if args.debug:
            raise
        return _fail("out of memory (see --memory-limit and --max-conditions)", EXIT_LIMIT)
    except KeyboardInterrupt:
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except _Terminated:
        print("terminated", file=sys.stderr)
        return EXIT_TERMINATED
    except BrokenPipeError:  # e.g. `obtea plan ... | head`: the reader is gone, stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return 0
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


#: Longest line, and most lines, of an error message on stderr.
MAX_ERROR_LINE, MAX_ERROR_LINES = 300, 12


def _fail(message: str, code: int) -> int:
    """Print ``error: message`` (each line shortened, a long list of lines cut) and return ``code``."""
    lines = [abbreviate(line, MAX_ERROR_LINE) for line in message.splitlines() or [""]]
    if len(lines) > MAX_ERROR_LINES:
        lines = lines[:MAX_ERROR_LINES - 1] + [f"  ... ({len(lines) - MAX_ERROR_LINES + 1} more lines)"]
    print("error: " + "\n".join(lines), file=sys.stderr)
    return code


class _Terminated(BaseException):
    """Raised by the SIGTERM handler, so ``finally`` blocks (temporary files) run."""


def _terminate_on_sigterm():
    """Turn SIGTERM into :class:`_Terminated` (main thread only); returns the old handler."""
    def handler(signum: int, frame: FrameType | None) -> None:
        raise _Terminated()

    try:
        return signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread of the interpreter
        return None


if __name__ == "__main__":
    sys.exit(main())
