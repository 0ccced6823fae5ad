"""The project's exception hierarchy, exit codes, and the shortening of long texts in messages.

Every error a user can cause derives from :class:`ObteaError`; the command line catches
exactly these and prints one line, so a traceback always means a bug in obtea itself. Each
class carries the exit code the command line returns for it (``docs/ERRORS.md`` lists them).
"""

from __future__ import annotations

#: Exit codes of the ``obtea`` command (docs/ERRORS.md).
EXIT_ERROR = 1  # bad input, unreadable or unwritable file, failing backend
EXIT_UNREACHABLE = 2  # the goal cannot be reached (also argparse's usage errors)
EXIT_NOT_REACHED = 3  # `obtea run`: the tree did not reach the goal
EXIT_LIMIT = 4  # a time, size or memory limit was reached
EXIT_INTERRUPTED = 130  # Ctrl-C
EXIT_TERMINATED = 143  # SIGTERM

#: Longest excerpt of an input that an error message quotes.
EXCERPT = 60


def abbreviate(text: str, limit: int = EXCERPT) -> str:
    """``text`` itself when short, else its head and tail around ``…`` followed by its length,
    all in at most ``limit`` characters (or the length alone when ``limit`` is too small).

    Error messages quote inputs through this, so a megabyte of goal never reaches stderr.
    """
    if len(text) <= limit:
        return text
    suffix = f" ({len(text):,} characters)"
    room = limit - len(suffix) - 1  # the characters of text that fit beside "…" and the suffix
    if room < 2:
        return suffix.strip()
    head = room * 2 // 3
    return f"{text[:head]}…{text[head - room:]}{suffix}"


class ObteaError(Exception):
    """Base class of every error caused by the user's input or environment."""

    exit_code = EXIT_ERROR


class GoalSyntaxError(ObteaError):
    """A goal formula that does not parse.

    ``column`` is 1-based; ``expected`` lists what would have been accepted there. The
    message shows the goal (a window of it around the column when it is long) with a caret.
    """

    def __init__(self, text: str, column: int, message: str, expected: tuple[str, ...] = ()):
        self.text = text
        self.column = column
        self.expected = expected
        shown, caret = _window(text, column)
        pointer = f"\n  {shown}\n  {' ' * caret}^"
        super().__init__(f"goal syntax error at column {column}: {message}{pointer}")


def _window(text: str, column: int, width: int = 2 * EXCERPT) -> tuple[str, int]:
    """The part of one-line ``text`` shown under an error, and the caret's offset in it."""
    line = "".join(char if char.isprintable() else " " for char in text)  # one line, caret aligned
    index = max(0, column - 1)
    if len(line) <= width:
        return line, index
    start = max(0, min(index - width // 2, len(line) - width))
    shown = line[start:start + width]
    caret = index - start
    if start > 0:
        shown, caret = "…" + shown, caret + 1
    if start + width < len(line):
        shown += "…"
    return shown, caret


class UnknownNameError(ObteaError):
    """A predicate, object or atom that the domain or task does not know."""

    def __init__(self, kind: str, name: str, suggestions: tuple[str, ...] = ()):
        self.kind = kind
        self.name = name
        self.suggestions = suggestions
        hint = f"; did you mean {', '.join(suggestions)}?" if suggestions else ""
        super().__init__(f"unknown {kind} {abbreviate(name)!r}{hint}")


class ProblemFileError(ObteaError):
    """A malformed problem file (DESIGN §4); the message names the file and the field."""


class DomainError(ObteaError):
    """A malformed domain (native or PDDL); the message names the file and line where known."""


class StateError(ObteaError):
    """A current state (``--init``) that does not parse or does not fit the domain or task."""


class UnreachableGoalError(ObteaError):
    """No sub-goal of the goal can be reached from the initial state."""

    exit_code = EXIT_UNREACHABLE


class LimitExceededError(ObteaError):
    """A limit on time, search size, goal size or memory was reached (docs/ERRORS.md)."""

    exit_code = EXIT_LIMIT


class BackendError(ObteaError):
    """A language-model backend that cannot be used (missing, unreachable, failing)."""
