"""The README's headline benchmark figures, re-run and printed beside the documented ones.

``DOCUMENTED`` below is the one place that holds the documented values; each names the
file that states it, and ``tests/test_bench_headline.py`` checks that the file still does, so
the docs and this table cannot drift apart unnoticed. Re-running shows the drift:

* costs and condition ticks are deterministic: ``ok`` or ``DIFFERS`` (a difference means
  the planner changed, and the docs need the new figure);
* planning times depend on the machine and on its load: each is printed as the median and
  the range over ``--repeat`` runs, beside the documented time, with the ratio of the median
  to it. The load average (``os.getloadavg``) is printed before and after each setting;
  documented times are meant to come from three runs on an idle machine.

Each setting runs in this one process, one goal after the other, as ``obtea bench`` does with
``--jobs 1``. Run it under ``nice`` on a shared machine::

    nice -n 10 .venv/bin/python benchmarks/headline.py                    # about 1 min per repeat
    nice -n 10 .venv/bin/python benchmarks/headline.py --repeat 3         # idle re-run of the times
    nice -n 10 .venv/bin/python benchmarks/headline.py --only cafe-10     # 10 lists, fixed café: ~12 min
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

from obtea.bench import cafe_bench, scaling_bench
from obtea.bench.cafe_bench import CafeSetting, cafe_goals, cafe_jobs
from obtea.bench.report import format_seconds, markdown_table
from obtea.bench.scaling_bench import scaling_jobs

Summary = dict[tuple[str, str], dict[str, Any]]  # (difficulty or size, algorithm) -> means


@dataclass(frozen=True)
class Figure:
    """One documented figure: which setting gives it, which mean of which row, its value."""

    setting: str
    row: str  # a difficulty, or a scaling size
    algorithm: str  # "obtea" or "bt-expansion"
    field: str  # a summary field: cost, reference_condition_ticks, planning_seconds
    value: float  # as documented (seconds for planning_seconds)
    doc: str  # the file that states it
    text: str  # how that file writes it

    @property
    def timed(self) -> bool:
        return self.field == "planning_seconds"


def _figures(setting: str, doc: str, field: str, algorithm: str,
             values: dict[str, tuple[float, str]]) -> list[Figure]:
    return [Figure(setting, row, algorithm, field, value, doc, text) for row, (value, text) in values.items()]


_README, _BENCH = "README.md", "docs/BENCHMARKS.md"
_COST, _TICKS, _PLAN = "cost", "reference_condition_ticks", "planning_seconds"

#: Every headline figure, as README.md and docs/BENCHMARKS.md state it.
DOCUMENTED: tuple[Figure, ...] = (
    # like for like with the paper's code: its café, its term order, 10 lists with copies
    *_figures("cafe-reference-10", _README, _COST, "obtea",
              {"easy": (67.4, "67.4"), "medium": (92.9, "92.9"), "hard": (111.7, "111.7")}),
    *_figures("cafe-reference-10", _README, _COST, "bt-expansion",
              {"easy": (123.7, "123.7"), "medium": (171.1, "171.1"), "hard": (204.8, "204.8")}),
    *_figures("cafe-reference-10", _README, _TICKS, "obtea",
              {"easy": (11.1, "11.1"), "medium": (32.1, "32.1"), "hard": (71.9, "71.9")}),
    *_figures("cafe-reference-10", _BENCH, _PLAN, "obtea",
              {"easy": (0.40e-3, "0.40 / 0.13 ms"), "medium": (1.22e-3, "1.22 / 0.74 ms"),
               "hard": (5.22e-3, "5.22 / 2.15 ms")}),
    # the same, one list without copies
    *_figures("cafe-reference-1", _BENCH, _COST, "obtea",
              {"easy": (113.1, "113.1"), "medium": (157.4, "157.4"), "hard": (192.8, "192.8")}),
    *_figures("cafe-reference-1", _BENCH, _TICKS, "obtea",
              {"easy": (11.1, "11.1"), "medium": (34.5, "34.5"), "hard": (79.2, "79.2")}),
    *_figures("cafe-reference-1", _BENCH, _PLAN, "obtea",
              {"easy": (0.25e-3, "0.25 / 0.13 ms"), "medium": (0.66e-3, "0.66 / 0.54 ms"),
               "hard": (1.71e-3, "1.71 / 1.02 ms")}),
    # the fixed café, one list without copies
    *_figures("cafe-1", _README, _TICKS, "obtea",
              {"easy": (12.5, "12.5"), "medium": (34.3, "34.3"), "hard": (83.5, "83.5")}),
    *_figures("cafe-1", _BENCH, _COST, "obtea",
              {"easy": (113.1, "113.1"), "medium": (140.8, "140.8"), "hard": (167.5, "167.5")}),
    *_figures("cafe-1", _BENCH, _PLAN, "obtea",
              {"easy": (3.53e-3, "3.53 ms"), "medium": (50e-3, "50 ms"), "hard": (119e-3, "119 ms")}),
    *_figures("cafe-1", _BENCH, _PLAN, "bt-expansion",
              {"easy": (2.10e-3, "2.10 ms"), "medium": (55e-3, "55 ms"), "hard": (177e-3, "177 ms")}),
    # the fixed café, the paper's 10 lists with copies
    *_figures("cafe-10", _README, _TICKS, "obtea",
              {"easy": (11.3, "11.3"), "medium": (31.5, "31.5"), "hard": (78.1, "78.1")}),
    *_figures("cafe-10", _BENCH, _COST, "obtea",
              {"easy": (67.4, "67.4"), "medium": (81.4, "81.4"), "hard": (92.6, "92.6")}),
    *_figures("cafe-10", _BENCH, _PLAN, "obtea",
              {"easy": (5.79e-3, "5.79 ms"), "medium": (94e-3, "94 ms"), "hard": (262e-3, "262 ms")}),
    # scaling, schemas series: 30,000 relevant ground actions
    *_figures("scaling-30000", _README, _PLAN, "obtea", {"30000": (4e-3, "4 ms")}),
    *_figures("scaling-30000", _README, _PLAN, "bt-expansion", {"30000": (39e-3, "39 ms")}),
)


def _cafe(setting: CafeSetting) -> Callable[[], Summary]:
    def run() -> Summary:
        rows = [row for job in cafe_jobs(setting, cafe_goals()) for row in job.run()]
        return {(e["difficulty"], e["algorithm"]): e for e in cafe_bench.summarize(rows)}
    return run


def _scaling(size: int, runs: int) -> Callable[[], Summary]:
    def run() -> Summary:
        rows = [row for job in scaling_jobs("schemas", [size], runs) for row in job.run()]
        return {(str(e["size"]), e["algorithm"]): e for e in scaling_bench.summarize(rows)}
    return run


@dataclass(frozen=True)
class Setting:
    """How a setting is re-run, the command that documents it, and whether it runs by default."""

    run: Callable[[], Summary]
    command: str
    default: bool = True


SETTINGS: dict[str, Setting] = {
    "cafe-reference-10": Setting(
        _cafe(CafeSetting(costs="paper", lists=10, domain="cafe-reference", assembly="reference")),
        "obtea bench cafe --domain cafe-reference --assembly reference --costs paper --lists 10"),
    "cafe-reference-1": Setting(
        _cafe(CafeSetting(costs="paper", lists=1, copies=0, domain="cafe-reference", assembly="reference")),
        "obtea bench cafe --domain cafe-reference --assembly reference --costs paper --lists 1 --copies 0"),
    "cafe-1": Setting(_cafe(CafeSetting(costs="paper", lists=1, copies=0)),
                      "obtea bench cafe --costs paper --lists 1 --copies 0"),
    "cafe-10": Setting(_cafe(CafeSetting(costs="paper", lists=10)), "obtea bench cafe --costs paper --lists 10",
                       default=False),
    "scaling-30000": Setting(_scaling(30000, 20), "obtea bench scaling --series schemas --sizes 30000 --runs 20"),
}


def _load() -> str:
    return "load {:.2f} {:.2f} {:.2f}".format(*os.getloadavg())


def _time_cell(values: list[float]) -> str:
    median = format_seconds(statistics.median(values))
    if len(values) == 1:
        return median
    return f"{median} ({format_seconds(min(values))}–{format_seconds(max(values))})"


def compare(figures: Iterable[Figure], runs: list[Summary]) -> list[list[str]]:
    """One table line per figure: documented value, measured value(s), verdict or ratio."""
    lines = []
    for figure in figures:
        values = [run.get((figure.row, figure.algorithm), {}).get(figure.field) for run in runs]
        measured = [v for v in values if v is not None]
        if not measured:
            lines.append([figure.setting, figure.row, figure.algorithm, figure.field, figure.text, "–", "MISSING"])
        elif figure.timed:
            ratio = statistics.median(measured) / figure.value
            lines.append([figure.setting, figure.row, figure.algorithm, "plan (mean)",
                          format_seconds(figure.value), _time_cell(measured), f"{ratio:.2f}×"])
        else:
            shown = {round(v, 1) for v in measured}
            verdict = "ok" if shown == {round(figure.value, 1)} else "DIFFERS"
            lines.append([figure.setting, figure.row, figure.algorithm, _short(figure.field), figure.text,
                          " / ".join(f"{v:.1f}" for v in sorted(shown)), verdict])
    return lines


def _short(field: str) -> str:
    return {"reference_condition_ticks": "ticks"}.get(field, field)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeat", type=int, default=1, help="runs of each setting (default 1; 3 for the docs)")
    parser.add_argument("--only", action="append", choices=sorted(SETTINGS), metavar="SETTING",
                        help=f"run only this setting (repeatable): {', '.join(SETTINGS)}; "
                             "default: all but cafe-10")
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    chosen = args.only or [name for name, setting in SETTINGS.items() if setting.default]

    lines = []
    for name in chosen:
        setting = SETTINGS[name]
        runs = []
        for number in range(1, args.repeat + 1):
            before = _load()
            started = time.perf_counter()
            runs.append(setting.run())
            print(f"{name} run {number}/{args.repeat}: {time.perf_counter() - started:.1f} s "
                  f"({before}; after: {_load()})  [{setting.command}]", file=sys.stderr)
        lines.extend(compare([f for f in DOCUMENTED if f.setting == name], runs))
    print(markdown_table(["setting", "row", "algorithm", "figure", "documented", "measured", "check"], lines),
          end="")
    differs = sum(line[-1] in ("DIFFERS", "MISSING") for line in lines)
    if differs:
        print(f"\n{differs} deterministic figure(s) differ from the docs", file=sys.stderr)
    return 1 if differs else 0


if __name__ == "__main__":
    sys.exit(main())
