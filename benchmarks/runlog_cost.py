"""What recording a run costs: plain ``execute`` against ``record_run`` (the probed copy of the
tree and the recorder) and writing each log format, on a café goal.

    .venv/bin/python benchmarks/runlog_cost.py
    .venv/bin/python benchmarks/runlog_cost.py --goal "On(Coffee,Table1)" --runs 500
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from obtea.bt import execute, tree_size
from obtea.bt.runlog import record_run, write_log
from obtea.domain.cafe import cafe_task
from obtea.planning import plan

GOAL = "On(Coffee,Table1) & On(Water,Table2) & (Active(AC) | Closed(Curtain))"


def best_of(repeat: int, runs: int, work) -> float:
    """The best, over ``repeat`` rounds, of the mean seconds of ``work()`` in a round of ``runs``."""
    best = float("inf")
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(runs):
            work()
        best = min(best, (time.perf_counter() - start) / runs)
    return best


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--goal", default=GOAL, help=f"café goal (default {GOAL})")
    parser.add_argument("--runs", type=int, default=200, help="runs per round (default 200)")
    parser.add_argument("--repeat", type=int, default=5, help="rounds; the best is kept (default 5)")
    args = parser.parse_args(argv)
    task = cafe_task(goal=args.goal)
    tree = plan(task).tree
    trace = record_run(tree, task)
    print(f"tree: {tree_size(tree).nodes} nodes, run: {trace.execution.metrics.steps} ticks, "
          f"{sum(len(t.visits) for t in trace.ticks)} node visits")
    plain = best_of(args.repeat, args.runs, lambda: execute(tree, task.init))
    recorded = best_of(args.repeat, args.runs, lambda: record_run(tree, task))
    rows = [("execute", plain), ("record_run", recorded)]
    with tempfile.TemporaryDirectory() as tmp:
        for suffix in ("jsonl", "btlog"):
            path = Path(tmp) / f"run.{suffix}"
            rows.append((f"record + write .{suffix}", best_of(args.repeat, max(1, args.runs // 10),
                                                               lambda: write_log(path, record_run(tree, task)))))  # noqa: B023
    print(f"{'':<22} {'ms per run':>10} {'× execute':>10}")
    for name, seconds in rows:
        print(f"{name:<22} {seconds * 1e3:10.3f} {seconds / plain:10.1f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
