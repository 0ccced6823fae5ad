"""Finding the line of a construct in a domain file's text, for error messages.

Parsers that do not keep positions (``tomllib``, ``json``, the ``pddl`` package's semantic
checks) report *what* is wrong; this finds *where* by searching the source text.
"""

from __future__ import annotations

import re

_ATOM = re.compile(r"^([\w\-]+)\((.*)\)$")


def _patterns(needle: str) -> list[re.Pattern]:
    """The needle as a whole word; an atom ``P(a,b)`` also in PDDL form ``(P a b)``."""
    patterns = [re.compile(rf"(?<![\w?\-]){re.escape(needle)}(?![\w\-])", re.IGNORECASE)]
    atom = _ATOM.match(needle)
    if atom:
        parts = [atom.group(1)] + [a.strip() for a in atom.group(2).split(",") if a.strip()]
        body = r"\s+".join(re.escape(p) for p in parts)
        patterns.append(re.compile(rf"\(\s*{body}\s*\)", re.IGNORECASE))
    return patterns


class SourceLocator:
    """Line lookup in one source text; ``where(*needles)`` gives ``"file:line"`` or ``"file"``."""

    def __init__(self, source: str, text: str | None):
        self.source = source
        self._text = text or ""
        self._line_starts = [0] + [m.end() for m in re.finditer("\n", self._text)]

    def line_of(self, *needles: str, after: int = 0) -> int | None:
        """The 1-based line of the first needle found (as a whole word), the first needle
        tried first; ``after`` skips the text before that offset."""
        for needle in needles:
            if not needle:
                continue
            for pattern in _patterns(needle):
                match = pattern.search(self._text, after)
                if match:
                    return self.line_at(match.start())
        return None

    def offset_of_line(self, line: int) -> int:
        return self._line_starts[min(max(line, 1), len(self._line_starts)) - 1]

    def line_at(self, offset: int) -> int:
        low, high = 0, len(self._line_starts) - 1
        while low < high:
            mid = (low + high + 1) // 2
            if self._line_starts[mid] <= offset:
                low = mid
            else:
                high = mid - 1
        return low + 1

    def where(self, *needles: str, after_line: int | None = None) -> str:
        after = self.offset_of_line(after_line) if after_line else 0
        line = self.line_of(*needles, after=after)
        if line is None and after:
            line = self.line_of(*needles)
        return f"{self.source}:{line}" if line is not None else self.source
