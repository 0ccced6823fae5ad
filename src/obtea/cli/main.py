"""The ``obtea`` command: argument parsing, logging, and one-line errors for people.

Each subcommand lives in its own module with ``register(subparsers)``, which adds a parser
whose ``handler(args) -> int`` does the work. Only the chosen command's module is imported
(:mod:`.commands`), so a command starts without loading the others' dependencies. Errors derived from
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
from .commands import COMMANDS as COMMAND_HELP
from .commands import Declaration, LazySubParsers

#: The subcommands (each one a module of this package), in the order ``obtea --help`` lists them.
COMMANDS = tuple(COMMAND_HELP)


def build_parser() -> argparse.ArgumentParser:
    """The parser of ``obtea``: every command is listed, and declared once parsing chooses it."""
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
    subparsers = parser.add_subparsers(dest="command", metavar="COMMAND", action=LazySubParsers)
    for name, help in COMMAND_HELP.items():
        subparsers.add_lazy(name, help, _module_register(name))
    return parser


def _module_register(name: str) -> Declaration:
    """The ``register`` of the command module ``name``, imported when it is called."""

    def register(subparsers: LazySubParsers) -> None:
        importlib.import_module(f"{__package__}.{name}").register(subparsers)

    return register


#: Options of ``obtea`` itself, before any command (they take no value).
GLOBAL_OPTIONS = ("-v", "-vv", "--verbose", "--debug", "--version", "-h", "--help")


def main(argv: list[str] | None = None) -> int:
    """Run one command; returns its exit code (docs/ERRORS.md)."""
    _tolerant_output()
    try:
        return _main(list(sys.argv[1:] if argv is None else argv))
    except KeyboardInterrupt:  # also while the modules are still being imported
        print("interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED


def with_command(argv: list[str]) -> list[str]:
    """``argv`` with ``solve`` put where no command is given: ``obtea "instruction"`` and
    ``obtea --domain cafe "instruction"`` run the whole pipeline."""
    for index, token in enumerate(argv):
        if token in GLOBAL_OPTIONS:
            continue
        if token in COMMANDS:
            return argv
        return [*argv[:index], "solve", *argv[index:]]
    return argv


def _main(argv: list[str]) -> int:
    for position, token in enumerate(argv, 1):
        try:
            token.encode("utf-8")
        except UnicodeEncodeError:  # bytes that are not UTF-8, kept by Python as surrogates
            return _fail(f"argument {position} is not valid UTF-8 text: "
                         f"{abbreviate(token.encode('utf-8', 'backslashreplace').decode('ascii', 'replace'))}", 1)
    parser = build_parser()
    args = parser.parse_args(with_command(argv))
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
_PREFIX = "error: "


def _fail(message: str, code: int) -> int:
    """Print ``error: message`` (each line shortened to :data:`MAX_ERROR_LINE` characters, the
    prefix included; a long list of lines cut) and return ``code``."""
    lines = message.splitlines() or [""]
    if len(lines) > MAX_ERROR_LINES:
        lines = lines[:MAX_ERROR_LINES - 1] + [f"  ... ({len(lines) - MAX_ERROR_LINES + 1} more lines)"]
    lines = [abbreviate(line, MAX_ERROR_LINE - (len(_PREFIX) if i == 0 else 0)) for i, line in enumerate(lines)]
    print(_PREFIX + "\n".join(lines), file=sys.stderr)
    return code


def _tolerant_output() -> None:
    """Characters the terminal's encoding lacks (``PYTHONIOENCODING=ascii``) are written as
    escapes instead of failing the command."""
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.reconfigure(errors="backslashreplace")
        except (AttributeError, ValueError, OSError):  # not a text stream of the interpreter's
            continue


class _Terminated(BaseException):
    """Raised by the SIGTERM handler, so ``finally`` blocks (temporary files) run."""


def _terminate_on_sigterm():
    """Turn SIGTERM into :class:`_Terminated` (main thread only); returns the old handler.

    A process forked from this one (a benchmark worker) that gets SIGTERM before it installs
    its own handler just ends."""
    owner = os.getpid()

    def handler(signum: int, frame: FrameType | None) -> None:
        if os.getpid() != owner:
            os._exit(EXIT_TERMINATED)
        raise _Terminated()

    try:
        return signal.signal(signal.SIGTERM, handler)
    except ValueError:  # not the main thread of the interpreter
        return None


if __name__ == "__main__":
    sys.exit(main())
