"""Closest-name suggestions for error messages ("did you mean ...?")."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def closest_names(name: str, candidates: Iterable[str], limit: int = 3) -> tuple[str, ...]:
    """The up to ``limit`` candidates most similar to ``name``, best first.

    Matching is case-insensitive so that ``table1`` suggests ``Table1``.
    """
    by_lower: dict[str, str] = {}
    for candidate in candidates:
        by_lower.setdefault(candidate.lower(), candidate)
    hits = difflib.get_close_matches(name.lower(), list(by_lower), n=limit, cutoff=0.5)
    return tuple(by_lower[h] for h in hits)
