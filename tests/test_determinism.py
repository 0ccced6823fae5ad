"""Trees and tick counts do not depend on Python's per-process string hashing."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

SRC = Path(__file__).resolve().parent.parent / "src"

SCRIPT = """
import json
from obtea.bench.measure import measure
from obtea.bench.random_problems import CASES, generate
from obtea.bt import to_json
from obtea.domain.cafe import cafe_task
from obtea.planning import plan

out = []
for goal in ["On_Coffee_Table1 | Active_AC & ~Holding_Nothing"]:
    task = cafe_task("paper", goal=goal)
    for search in ("dijkstra", "astar", "astar-h2"):
        result = plan(task, search=search)
        out.append([goal, search, result.cost, result.plan, to_json(result.tree, task)])
for problem in generate(CASES[3], 5, 1):
    row = measure(problem.to_task(), problem.goal_formula(), "obtea")
    out.append({k: v for k, v in row.items() if "seconds" not in k})
print(json.dumps(out))
"""


def _run(seed: str) -> list:
    env = {**os.environ, "PYTHONHASHSEED": seed, "PYTHONPATH": str(SRC)}
    done = subprocess.run([sys.executable, "-c", SCRIPT], env=env, capture_output=True, text=True, check=True)
    return json.loads(done.stdout)


@pytest.mark.slow
def test_two_processes_with_different_hash_seeds_build_the_same_trees():
    first, second = _run("1"), _run("2")
    assert len(first) == 8
    assert first == second
