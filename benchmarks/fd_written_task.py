"""Fast Downward's search on the task obtea writes for it, against its search on its own translator's task.

``--search guided`` runs Fast Downward's search binary (A* with LM-cut) on the ground task that
:func:`obtea.planning.sas.task_to_sas` writes. For each PDDL problem this script writes that
task (with the grounded task's mutex groups, as the guided search does), has Fast Downward's
translator translate the PDDL files, and runs the search binary on both, one after the
other; the table gives each run's CPU time, expanded states and plan cost. The two searches
should expand about as many states at the same cost: the written task is pruned, encoded
and ordered as the translator's is (docs/PDDL_BENCHMARKS.md, "The task Fast Downward
searches").

    .venv/bin/python benchmarks/fd_written_task.py path/to/rovers/p05.pddl path/to/gripper/prob04.pddl
    .venv/bin/python benchmarks/fd_written_task.py --time-limit 120 $(cat problems.txt)

Needs ``up-fast-downward``; the domain file of each problem is found as ``bench pddl`` finds it.
"""

from __future__ import annotations

import argparse
import re
import sys
import tempfile
from pathlib import Path

from obtea.bench.pddl_pairs import find_pairs
from obtea.bench.report import markdown_table
from obtea.domain import ground, load_domain
from obtea.domain.pddl import fast_downward
from obtea.logic import dnf
from obtea.planning.forward import _single_goal_task
from obtea.planning.sas import task_to_sas
from obtea.processes import run_limited

_EXPANDED = re.compile(r"Expanded (\d+) state")
_COST = re.compile(r"Plan cost: (\d+)")


def search(binary: Path, sas_file: Path, time_limit: float) -> tuple[str, str, str]:
    """CPU seconds, expanded states and plan cost of the search binary on ``sas_file``."""
    with tempfile.TemporaryDirectory(prefix="obtea-fd-bench-") as folder:
        done = run_limited([str(binary), "--search", fast_downward.SEARCH, "--internal-plan-file",
                            str(Path(folder, "plan"))], time_limit=time_limit, cwd=folder, stdin=sas_file)
    expanded, cost = _EXPANDED.search(done.stdout), _COST.search(done.stdout)
    if cost is None:
        return f"{done.cpu_seconds:.2f} s", "–", "out of time" if done.timed_out else f"exit {done.returncode}"
    return f"{done.cpu_seconds:.2f} s", f"{int(expanded.group(1)):,}", cost.group(1)


def translate(domain: Path, problem: Path, sas_file: Path, time_limit: float) -> None:
    """Fast Downward's translator's task for the PDDL files, written to ``sas_file``."""
    driver = fast_downward._driver_path()
    done = run_limited([sys.executable, str(driver), "--sas-file", str(sas_file), "--translate",
                        str(domain.resolve()), str(problem.resolve())], time_limit=time_limit,
                       cwd=str(sas_file.parent))
    if done.returncode != 0 or not sas_file.exists():
        raise SystemExit(f"error: Fast Downward's translator failed on {problem} (exit {done.returncode})")


def written(domain: Path, problem: Path, sas_file: Path) -> None:
    """The task obtea's guided search gives Fast Downward, written to ``sas_file``."""
    task = ground(load_domain(domain, problem))
    task_file, goal = _single_goal_task(task, task.conditions(dnf(task.goal)))
    sas_file.write_text(task_to_sas(task_file, goal, 1, task.mutex_groups))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("problems", nargs="+", help="PDDL problem files (or folders of them)")
    parser.add_argument("--time-limit", type=float, default=60.0, metavar="SECONDS",
                        help="CPU time of each search (default 60)")
    args = parser.parse_args(argv)
    binary = fast_downward._search_binary()
    if binary is None:
        print("error: Fast Downward's search binary is not installed (up-fast-downward)", file=sys.stderr)
        return 1
    rows = []
    for pair in find_pairs(args.problems):
        if pair.domain is None:
            print(f"error: no domain file for {pair.problem}", file=sys.stderr)
            return 1
        with tempfile.TemporaryDirectory(prefix="obtea-fd-bench-") as folder:
            own, ours = Path(folder, "translator.sas"), Path(folder, "obtea.sas")
            translate(Path(pair.domain), Path(pair.problem), own, args.time_limit)
            written(Path(pair.domain), Path(pair.problem), ours)
            rows.append([str(pair.problem), *search(binary, own, args.time_limit),
                         *search(binary, ours, args.time_limit)])
        print(" | ".join(rows[-1]), file=sys.stderr, flush=True)
    print(markdown_table(["problem", "translator's task: CPU", "expanded", "cost",
                          "obtea's task: CPU", "expanded", "cost"], rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
