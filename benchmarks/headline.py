"""The README's headline benchmark figures, re-run and printed beside the documented ones.

``DOCUMENTED`` below is the one place that holds the documented values; each names the
file that states it, and ``tests/test_bench_headline.py`` checks that the file still does, so
the docs and this table cannot drift apart unnoticed. Re-running shows the drift:

* costs and condition ticks are deterministic: ``ok`` or ``DIFFERS`` (a difference means
  the planner changed, and the docs need the new figure);
* planning times depend on the machine and on its load: each is printed as the median and
  the range over ``--repeat`` runs, beside the documented median and range, with the ratio of
  the medians and ``inside`` or ``OUTSIDE`` the documented range. The load average
  (``os.getloadavg``) is printed before and after each run; documented times come from runs
  on an idle machine.

Each setting runs in this one process, one goal after the other, as ``obtea bench`` does with
``--jobs 1``. Run it under ``nice`` on a shared machine::

    nice -n 10 .venv/bin/python benchmarks/headline.py                    # about 5 min per repeat
    nice -n 10 .venv/bin/python benchmarks/headline.py --repeat 3         # idle re-run of the times
    nice -n 10 .venv/bin/python benchmarks/headline.py --only cafe-10     # 10 lists, fixed café: ~12 min
    nice -n 10 .venv/bin/python benchmarks/headline.py --only cafe-human --only cafe-1-astar  # 1-3 min each
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import time
from collections.abc import Callable, Iterable
from dataclasses import dataclass
from typing import Any

from obtea.bench import cafe_bench, random_bench, scaling_bench
from obtea.bench.cafe_bench import CafeSetting, cafe_goals, cafe_jobs
from obtea.bench.random_bench import random_jobs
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
    value: float  # as documented (seconds for planning_seconds; a time's median)
    doc: str  # the file that states it
    text: str  # how that file writes it
    low: float | None = None  # a time's documented range over the idle runs, in seconds
    high: float | None = None

    @property
    def timed(self) -> bool:
        return self.field == "planning_seconds"


def _figures(setting: str, doc: str, field: str, algorithm: str,
             values: dict[str, tuple[float, str]]) -> list[Figure]:
    return [Figure(setting, row, algorithm, field, value, doc, text) for row, (value, text) in values.items()]


def _times(setting: str, doc: str, algorithm: str,
           values: dict[str, tuple[float, float, float, str]]) -> list[Figure]:
    """Planning times documented as median and range, in milliseconds: (median, low, high, text)."""
    return [Figure(setting, row, algorithm, _PLAN, median / 1e3, doc, text, low / 1e3, high / 1e3)
            for row, (median, low, high, text) in values.items()]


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
    *_times("cafe-reference-10", _BENCH, "obtea",
            {"easy": (0.58, 0.49, 0.84, "0.58 ms (0.49–0.84)"), "medium": (1.76, 1.59, 2.60, "1.76 ms (1.59–2.60)"),
             "hard": (7.28, 6.32, 10.0, "7.28 ms (6.32–10.0)")}),
    # the same, one list without copies
    *_figures("cafe-reference-1", _BENCH, _COST, "obtea",
              {"easy": (113.1, "113.1"), "medium": (157.4, "157.4"), "hard": (192.8, "192.8")}),
    *_figures("cafe-reference-1", _BENCH, _TICKS, "obtea",
              {"easy": (11.1, "11.1"), "medium": (34.5, "34.5"), "hard": (79.2, "79.2")}),
    *_times("cafe-reference-1", _BENCH, "obtea",
            {"easy": (0.33, 0.29, 0.50, "0.33 ms (0.29–0.50)"), "medium": (0.92, 0.86, 1.49, "0.92 ms (0.86–1.49)"),
             "hard": (2.85, 2.73, 7.36, "2.85 ms (2.73–7.36)")}),
    # the fixed café, one list without copies
    *_figures("cafe-1", _README, _TICKS, "obtea",
              {"easy": (12.5, "12.5"), "medium": (34.3, "34.3"), "hard": (83.5, "83.5")}),
    *_figures("cafe-1", _BENCH, _COST, "obtea",
              {"easy": (113.1, "113.1"), "medium": (140.8, "140.8"), "hard": (167.5, "167.5")}),
    *_times("cafe-1", _BENCH, "obtea",
            {"easy": (8.12, 5.97, 10.1, "8.12 ms (5.97–10.1)"), "medium": (97.6, 93.0, 113, "97.6 ms (93.0–113)"),
             "hard": (299, 246, 331, "299 ms (246–331)")}),
    *_times("cafe-1", _BENCH, "bt-expansion",
            {"easy": (4.77, 3.37, 5.93, "4.77 ms (3.37–5.93)"), "medium": (122, 115, 144, "122 ms (115–144)"),
             "hard": (453, 342, 502, "453 ms (342–502)")}),
    # the fixed café, the paper's 10 lists with copies
    *_figures("cafe-10", _README, _TICKS, "obtea",
              {"easy": (11.3, "11.3"), "medium": (31.5, "31.5"), "hard": (78.1, "78.1")}),
    *_figures("cafe-10", _BENCH, _COST, "obtea",
              {"easy": (67.4, "67.4"), "medium": (81.4, "81.4"), "hard": (92.6, "92.6")}),
    # the fixed café, one list without copies, A* with h_max
    *_figures("cafe-1-astar", _BENCH, _COST, "obtea",
              {"easy": (113.1, "113.1"), "medium": (140.8, "140.8"), "hard": (167.5, "167.5")}),
    *_figures("cafe-1-astar", _BENCH, _TICKS, "obtea",
              {"easy": (10.6, "10.6"), "medium": (23.3, "23.3"), "hard": (77.2, "77.2")}),
    # the fixed café, the human-experience costs
    *_figures("cafe-human", _BENCH, _COST, "obtea",
              {"easy": (53.7, "53.7"), "medium": (63.2, "63.2"), "hard": (78.9, "78.9")}),
    *_figures("cafe-human", _BENCH, _TICKS, "obtea",
              {"easy": (11.6, "11.6"), "medium": (24.9, "24.9"), "hard": (50.8, "50.8")}),
    # the reduced random run: case 3, 20 problems
    *_figures("random-3-20", _BENCH, _COST, "obtea", {"3": (26.0, "26.0")}),
    *_figures("random-3-20", _BENCH, _TICKS, "obtea", {"3": (27.4, "27.4")}),
    *_figures("random-3-20", _BENCH, _TICKS, "bt-expansion", {"3": (44.9, "44.9")}),
    *_times("random-3-20", _BENCH, "obtea", {"3": (0.29, 0.29, 0.30, "0.29 ms (0.29–0.30)")}),
    *_times("random-3-20", _BENCH, "bt-expansion", {"3": (0.37, 0.34, 0.41, "0.37 ms (0.34–0.41)")}),
    # scaling, schemas series: 30,000 relevant ground actions
    *_times("scaling-30000", _README, "obtea", {"30000": (16, 11, 18, "16 ms (11–18 ms over three runs")}),
    *_times("scaling-30000", _README, "bt-expansion", {"30000": (72, 49, 79, "72 ms (49–79 ms)")}),
)


def _cafe(setting: CafeSetting, search: str = "dijkstra") -> Callable[[], Summary]:
    def run() -> Summary:
        rows = [row for job in cafe_jobs(setting, cafe_goals(), search=search) for row in job.run()]
        return {(e["difficulty"], e["algorithm"]): e for e in cafe_bench.summarize(rows)}
    return run


def _random(case: int, runs: int) -> Callable[[], Summary]:
    def run() -> Summary:
        rows = [row for job in random_jobs(case, runs) for row in job.run()]
        return {(str(e["case"]), e["algorithm"]): e for e in random_bench.summarize(rows)}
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
    "cafe-1-astar": Setting(_cafe(CafeSetting(costs="paper", lists=1, copies=0), search="astar"),
                            "obtea bench cafe --costs paper --lists 1 --copies 0 --search astar", default=False),
    "cafe-human": Setting(_cafe(CafeSetting(costs="human")), "obtea bench cafe --costs human", default=False),
    "random-3-20": Setting(_random(3, 20), "obtea bench random --case 3 --runs 20"),
    "scaling-30000": Setting(_scaling(30000, 20), "obtea bench scaling --series schemas --sizes 30000 --runs 20"),
}


def _load(averages: tuple[float, float, float]) -> str:
    return "load {:.2f} {:.2f} {:.2f}".format(*averages)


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
            median = statistics.median(measured)
            verdict = f"{median / figure.value:.2f}×"
            documented = format_seconds(figure.value)
            if figure.low is not None and figure.high is not None:
                documented = _time_cell([figure.low, figure.value, figure.high])
                verdict += " inside" if figure.low <= median <= figure.high else " OUTSIDE"
            lines.append([figure.setting, figure.row, figure.algorithm, "plan (mean)",
                          documented, _time_cell(measured), verdict])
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
                             "default: all but cafe-10, cafe-1-astar and cafe-human")
    parser.add_argument("--json", metavar="FILE",
                        help="also write every run's summary, duration and load average to FILE")
    args = parser.parse_args(argv)
    if args.repeat < 1:
        parser.error("--repeat must be at least 1")
    chosen = args.only or [name for name, setting in SETTINGS.items() if setting.default]

    lines = []
    record: dict[str, Any] = {}
    for name in chosen:
        setting = SETTINGS[name]
        runs = []
        record[name] = {"command": setting.command, "runs": []}
        for number in range(1, args.repeat + 1):
            before = os.getloadavg()
            started = time.perf_counter()
            runs.append(setting.run())
            seconds = time.perf_counter() - started
            after = os.getloadavg()
            print(f"{name} run {number}/{args.repeat}: {seconds:.1f} s "
                  f"({_load(before)}; after: {_load(after)})  [{setting.command}]", file=sys.stderr)
            record[name]["runs"].append({
                "seconds": seconds, "load_before": before, "load_after": after,
                "summary": [{"row": row, "algorithm": algorithm, **entry}
                            for (row, algorithm), entry in runs[-1].items()]})
        lines.extend(compare([f for f in DOCUMENTED if f.setting == name], runs))
        if args.json:  # rewritten after every setting, so a long run keeps what it measured
            with open(args.json, "w", encoding="utf-8") as handle:
                json.dump(record, handle, indent=1, default=str)
    print(markdown_table(["setting", "row", "algorithm", "figure", "documented", "measured", "check"], lines),
          end="")
    differs = sum(line[-1] in ("DIFFERS", "MISSING") for line in lines)
    if differs:
        print(f"\n{differs} deterministic figure(s) differ from the docs", file=sys.stderr)
    return 1 if differs else 0


if __name__ == "__main__":
    sys.exit(main())
