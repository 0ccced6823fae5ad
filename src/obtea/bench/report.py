"""Averaging result rows and printing them as markdown tables."""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from statistics import fmean
from typing import Any

Row = dict[str, Any]


def mean_of(rows: Iterable[Row], field: str) -> float | None:
    """Mean of a field over the rows that have a value for it (``None`` when none has)."""
    values = [row[field] for row in rows if row.get(field) is not None]
    return fmean(values) if values else None


def group(rows: Iterable[Row], key: Callable[[Row], Any]) -> dict[Any, list[Row]]:
    """Rows by ``key(row)``, groups in order of first appearance."""
    groups: dict[Any, list[Row]] = {}
    for row in rows:
        groups.setdefault(key(row), []).append(row)
    return groups


def mean_of_means(rows: Iterable[Row], field: str, by: str) -> float | None:
    """The mean over the groups of ``by`` of each group's mean (the paper's averaging over
    action lists: per list the mean over goals, then the mean over lists)."""
    means = [m for m in (mean_of(g, field) for g in group(rows, lambda r: r[by]).values()) if m is not None]
    return fmean(means) if means else None


def format_number(value: Any, digits: int = 1) -> str:
    if value is None:
        return "–"
    if isinstance(value, bool) or isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def format_seconds(value: float | None) -> str:
    """``0.8 ms``, ``12 ms``, ``1.53 s``: readable over six orders of magnitude."""
    if value is None:
        return "–"
    if value < 0.01:
        return f"{value * 1000:.2f} ms"
    if value < 1:
        return f"{value * 1000:.0f} ms"
    return f"{value:.2f} s"


def markdown_table(headers: Sequence[str], rows: Iterable[Sequence[Any]]) -> str:
    """A GitHub-flavoured markdown table; numbers right-aligned."""
    body = [[cell if isinstance(cell, str) else format_number(cell) for cell in row] for row in rows]
    widths = [max([len(h)] + [len(r[i]) for r in body]) for i, h in enumerate(headers)]
    numeric = [all(_looks_numeric(r[i]) for r in body) and bool(body) for i in range(len(headers))]

    def line(cells: Sequence[str]) -> str:
        padded = [c.rjust(w) if n else c.ljust(w) for c, w, n in zip(cells, widths, numeric)]
        return "| " + " | ".join(padded) + " |"

    rule = "|" + "|".join(("-" * (w + 1) + ":") if n else ("-" * (w + 2)) for w, n in zip(widths, numeric)) + "|"
    return "\n".join([line(list(headers)), rule, *(line(r) for r in body)]) + "\n"


def _looks_numeric(text: str) -> bool:
    head = text.split(" ")[0].replace(",", "").replace(".", "", 1).replace("–", "0").replace("×", "")
    return head.lstrip("-").isdigit()
