"""The project's exception hierarchy.

Every error a user can cause derives from :class:`ObteaError`; the command line catches
exactly these and prints one line, so a traceback always means a bug in obtea itself.
"""

from __future__ import annotations


class ObteaError(Exception):
    """Base class of every error caused by the user's input or environment."""


class GoalSyntaxError(ObteaError):
    """A goal formula that does not parse.

    ``column`` is 1-based; ``expected`` lists what would have been accepted there.
    """

    def __init__(self, text: str, column: int, message: str, expected: tuple[str, ...] = ()):
        self.text = text
        self.column = column
        self.expected = expected
        pointer = f"\n  {text}\n  {' ' * (column - 1)}^"
        super().__init__(f"goal syntax error at column {column}: {message}{pointer}")


class UnknownNameError(ObteaError):
    """A predicate, object or atom that the domain or task does not know."""

    def __init__(self, kind: str, name: str, suggestions: tuple[str, ...] = ()):
        self.kind = kind
        self.name = name
        self.suggestions = suggestions
        hint = f"; did you mean {', '.join(suggestions)}?" if suggestions else ""
        super().__init__(f"unknown {kind} {name!r}{hint}")


class ProblemFileError(ObteaError):
    """A malformed problem file (DESIGN §4); the message names the file and the field."""


class DomainError(ObteaError):
    """A malformed domain (native or PDDL); the message names the file and line where known."""


class UnreachableGoalError(ObteaError):
    """No sub-goal of the goal can be reached from the initial state."""


class BackendError(ObteaError):
    """A language-model backend that cannot be used (missing, unreachable, failing)."""
