"""Speed of the goal normal form on large goals: ``dnf()`` end to end, and absorption by the
set-trie against the pairwise definition it replaced (every term compared with every other).

Goals: products of 10 and 12 two-way disjunctions (1,024 and 4,096 terms), a flat conjunction
of 5,000 atoms (one term), and a disjunction of 1,000 two-literal terms of which 950 are
absorbed by 50 one-literal terms. The pairwise absorption is quadratic (and tests consistency
in its inner loop), so it runs once, and only up to 1,100 terms (4,096 take minutes); the others are the best of ``--repeat`` runs, all
in this one process.

    .venv/bin/python benchmarks/dnf_speed.py
"""

from __future__ import annotations

import argparse
import sys
import time

from obtea.bench.report import format_seconds, markdown_table
from obtea.logic import absorb, dnf, nnf, parse_goal
from obtea.logic.normal_forms import _dnf, consistent

PAIRWISE_MAX = 1_100

GOALS = {
    "10 factors (Pi ∨ Qi)": " & ".join(f"(P{i} | Q{i})" for i in range(10)),
    "12 factors (Pi ∨ Qi)": " & ".join(f"(P{i} | Q{i})" for i in range(12)),
    "5,000-atom conjunction": " & ".join(f"A{i}" for i in range(5000)),
    "1,000-term disjunction": " | ".join(f"A{i} & B{i % 50}" for i in range(1000))
                              + " | " + " | ".join(f"B{i}" for i in range(50)),
}


def pairwise_absorb(terms):
    """The definition: drop inconsistent and repeated terms and those with a strict subset."""
    kept = []
    for term in terms:
        if not consistent(term) or term in kept:
            continue
        if any(other < term for other in terms if consistent(other)):
            continue
        kept.append(term)
    return tuple(kept)


def best(function, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        started = time.perf_counter()
        function()
        times.append(time.perf_counter() - started)
    return min(times)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=3, help="runs per figure (default 3)")
    args = parser.parse_args(argv)
    rows = []
    for name, text in GOALS.items():
        formula = parse_goal(text)
        terms = _dnf(nnf(formula))
        trie = best(lambda: absorb(terms), args.repeat)  # noqa: B023 (called at once)
        pairwise = best(lambda: pairwise_absorb(terms), 1)  # noqa: B023 if len(terms) <= PAIRWISE_MAX else None
        if pairwise is not None:
            assert absorb(terms) == pairwise_absorb(terms)
        rows.append([name, len(terms), len(dnf(formula)), format_seconds(best(lambda: dnf(formula), args.repeat)),  # noqa: B023
                     format_seconds(trie), format_seconds(pairwise),
                     "–" if pairwise is None else f"{pairwise / trie:.0f}×"])
    headers = ["goal", "expanded terms", "DNF terms", "dnf()", "absorb (trie)", "absorb (pairwise)", "ratio"]
    sys.stdout.write(markdown_table(headers, rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
