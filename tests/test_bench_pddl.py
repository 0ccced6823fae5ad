"""``obtea bench pddl``: pairing IPC folders, limits, replayed plans, Fast Downward, resuming,
and the same results through a dask cluster."""

from __future__ import annotations

import json
import signal
import sys
from pathlib import Path

import pytest

from obtea.bench.pddl_pairs import find_pairs
from obtea.cli.main import main
from obtea.domain.pddl.fast_downward import fast_downward_available
from obtea.processes import run_limited

DATA = Path(__file__).parent / "data" / "pddl"
GRIPPER = DATA / "ipc" / "gripper"
needs_fd = pytest.mark.skipif(not fast_downward_available(), reason="up-fast-downward is not installed")
# Fields that depend on the machine, not on the problem.
TIMINGS = {"seconds", "wall_seconds", "ground_seconds", "plan_seconds", "job"}


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def _domain(name: str) -> str:
    return f"; a domain\n(define (domain {name}) (:predicates (p)))\n"


def _problem(domain: str) -> str:
    return f"(define (problem x) (:domain {domain}) (:init) (:goal (p)))\n"


def test_pairs_follow_the_ipc_layouts(tmp_path) -> None:
    _write(tmp_path / "a" / "domain.pddl", _domain("a"))
    for n in (10, 2, 1):
        _write(tmp_path / "a" / f"p{n}.pddl", _problem("a"))
    for stem in ("p01", "p02"):
        _write(tmp_path / "b" / f"{stem}-domain.pddl", _domain("b"))
        _write(tmp_path / "b" / f"{stem}.pddl", _problem("b"))
    _write(tmp_path / "c" / "domain_p01.pddl", _domain("c"))
    _write(tmp_path / "c" / "domain_p02.pddl", _domain("c"))
    _write(tmp_path / "c" / "p01.pddl", _problem("c"))
    _write(tmp_path / "d" / "world.pddl", _domain("World"))
    _write(tmp_path / "d" / "problem_pddl" / "task" / "7_1.pddl", _problem("world"))
    _write(tmp_path / "e" / "lonely.pddl", _problem("nowhere"))
    _write(tmp_path / "e" / "notes.pddl", "; nothing defined here\n")
    pairs = {str(p.problem.relative_to(tmp_path)): p.domain and str(p.domain.relative_to(tmp_path))
             for p in find_pairs([tmp_path])}
    assert pairs == {
        "a/p1.pddl": "a/domain.pddl", "a/p2.pddl": "a/domain.pddl", "a/p10.pddl": "a/domain.pddl",
        "b/p01.pddl": "b/p01-domain.pddl", "b/p02.pddl": "b/p02-domain.pddl",
        "c/p01.pddl": "c/domain_p01.pddl",
        "d/problem_pddl/task/7_1.pddl": "d/world.pddl",
        "e/lonely.pddl": None,
    }
    assert [p.problem.name for p in find_pairs([tmp_path / "a"])] == ["p1.pddl", "p2.pddl", "p10.pddl"]
    given = [tmp_path / "a" / "p10.pddl", tmp_path / "b", tmp_path / "a" / "p1.pddl"]
    assert [str(p.problem.relative_to(tmp_path)) for p in find_pairs(given)] == [
        "a/p10.pddl", "b/p01.pddl", "b/p02.pddl", "a/p1.pddl"]
    # a problem file given alone finds its domain beside it
    assert find_pairs([tmp_path / "b" / "p02.pddl"])[0].domain == tmp_path / "b" / "p02-domain.pddl"


@pytest.mark.slow
def test_cpu_time_memory_and_wall_clock_limits() -> None:
    spin = run_limited([sys.executable, "-c", "while True: pass"], time_limit=1)
    assert spin.timed_out and spin.returncode == -signal.SIGXCPU
    sleeper = run_limited([sys.executable, "-c", "import time; time.sleep(60)"], time_limit=1, wall_factor=1,
                          grace=0.5)
    assert sleeper.timed_out and sleeper.returncode == -signal.SIGKILL
    hog = run_limited([sys.executable, "-c", "x = bytearray(4 * 10**9)"], time_limit=10, memory_mb=300)
    assert not hog.timed_out and hog.returncode == 1 and "MemoryError" in hog.stderr


def test_a_limited_process_starts_limited_children_within_its_own_hard_limits() -> None:
    # a benchmark's worker (limited) starting Fast Downward with a limit of its own
    script = ("import resource, sys; from obtea.processes import run_limited; "
              "resource.setrlimit(resource.RLIMIT_CPU, (30, 35)); "
              "done = run_limited([sys.executable, '-c', 'import resource; "
              "print(resource.getrlimit(resource.RLIMIT_CPU))'], time_limit=100); "
              "print(done.returncode, done.stdout.strip())")
    nested = run_limited([sys.executable, "-c", script], time_limit=60)
    assert nested.returncode == 0 and nested.stdout.strip() == "0 (35, 35)"


@needs_fd
@pytest.mark.slow
def test_bench_plans_guided_at_fast_downwards_cost_under_the_limits(capsys, tmp_path) -> None:
    problem = str(GRIPPER / "prob01.pddl")
    code, out, _ = run(capsys, "bench", "pddl", problem, "--search", "guided", "--check", "fd",
                       "--memory-limit", "4096", "--no-progress", "--json")
    assert code == 0
    (row,) = json.loads(out)["rows"]
    assert row["solved"] and row["valid"] and row["same_cost"] and row["search"] == "guided"
    assert row["forward_planner"] == "fast-downward" and row["cost"] == row["fd_cost"] == 11


@pytest.mark.slow
def test_bench_solves_replays_and_reports_refusals(capsys, tmp_path) -> None:
    code, out, _ = run(capsys, "bench", "pddl", str(GRIPPER), str(tmp_path / "missing"))
    assert code == 1
    _write(tmp_path / "lonely.pddl", _problem("nowhere"))
    code, out, _ = run(capsys, "bench", "pddl", str(GRIPPER), str(tmp_path / "lonely.pddl"), "--jobs", "2",
                       "--no-progress", "--json")
    assert code == 0
    data = json.loads(out)
    rows = {Path(r["problem"]).name: r for r in data["rows"]}
    for name, cost in (("prob01.pddl", 11), ("prob02.pddl", 17)):
        row = rows[name]
        assert row["parsed"] and row["solved"] and row["valid"], row
        assert row["cost"] == row["plan_cost"] == cost and row["plan_length"] == cost
        assert row["expanded"] > 0 and row["tree_nodes"] > 0 and row["atoms"] > 0
    assert rows["lonely.pddl"]["parsed"] is False and "no domain file" in rows["lonely.pddl"]["error"]
    assert data["totals"] == {"instances": 3, "obtea_run": 3, "obtea_parsed": 2, "obtea_solved": 2, "obtea_refused": 1,
                              "obtea_timeouts": 0, "obtea_invalid_plans": 0}


@pytest.mark.slow
@needs_fd
def test_check_fd_compares_with_the_optimum_and_resumes(capsys, tmp_path) -> None:
    results = tmp_path / "gripper.jsonl"
    argv = ["bench", "pddl", str(GRIPPER), "--check", "fd", "--results", str(results), "--no-progress"]
    code, out, _ = run(capsys, *argv, "--check-only", "--json")
    assert code == 0
    assert [r["fd_cost"] for r in json.loads(out)["rows"]] == [11, 17]
    assert all("parsed" not in r for r in json.loads(out)["rows"])  # obtea did not run
    code, out, _ = run(capsys, *argv)
    assert code == 0
    assert "| prob01.pddl | yes    | yes    |   11 |" in out and "FD time" in out
    assert "- same cost: 2\n- different cost: 0\n" in out
    code, out, _ = run(capsys, *argv, "--by-domain")
    assert code == 0
    assert "| gripper |         2 |         2 |            2 |      2 |         2 |         2 |              0 |" in out
    # a rerun takes every row from the results file: change one and see it come back
    lines = [json.loads(line) for line in results.read_text().splitlines()]
    assert len(lines) == 4
    for row in lines:
        if row["solver"] == "obtea" and row["problem"].endswith("prob02.pddl"):
            row["cost"] = 18
    results.write_text("".join(json.dumps(row) + "\n" for row in lines))
    code, out, _ = run(capsys, *argv, "--json")
    data = json.loads(out)
    assert [r["cost"] for r in data["rows"]] == [11, 18]
    assert data["totals"]["different_cost"] == 1
    # --report prints what the file holds and runs nothing: without prob01's rows, prob01 is absent
    results.write_text("".join(json.dumps(row) + "\n" for row in lines if "prob02" in row["problem"]))
    code, out, _ = run(capsys, *argv, "--report", "--json")
    data = json.loads(out)
    assert [Path(r["problem"]).name for r in data["rows"]] == ["prob02.pddl"]
    assert data["totals"]["obtea_run"] == data["totals"]["fd_run"] == 1
    assert len(results.read_text().splitlines()) == 2


@pytest.mark.slow
def test_dask_executor_gives_the_local_rows_and_resumes_with_the_same_file(capsys, tmp_path) -> None:
    distributed = pytest.importorskip("distributed")
    argv = ["bench", "pddl", str(GRIPPER / "prob01.pddl"), str(GRIPPER / "prob02.pddl"), "--no-progress", "--json"]
    code, out, _ = run(capsys, *argv, "--jobs", "1", "--results", str(tmp_path / "local.jsonl"))
    assert code == 0
    local = [{k: v for k, v in r.items() if k not in TIMINGS} for r in json.loads(out)["rows"]]
    results = tmp_path / "dask.jsonl"
    with distributed.LocalCluster(n_workers=1, threads_per_worker=2, processes=True, host="127.0.0.1",
                                  dashboard_address=None) as cluster:
        code, out, _ = run(capsys, *argv, "--executor", "dask", "--scheduler", cluster.scheduler_address,
                           "--results", str(results))
    assert code == 0
    remote = [{k: v for k, v in r.items() if k not in TIMINGS} for r in json.loads(out)["rows"]]
    assert remote == local
    assert len(results.read_text().splitlines()) == 2
    # the cluster is gone: a local rerun on the same file finds every job done
    code, out, _ = run(capsys, *argv, "--results", str(results))
    assert code == 0 and [r["cost"] for r in json.loads(out)["rows"]] == [11, 17]
    assert len(results.read_text().splitlines()) == 2


@pytest.mark.slow
def test_rows_of_the_four_searches_are_kept_apart(capsys, tmp_path) -> None:
    argv = ["bench", "pddl", str(GRIPPER / "prob01.pddl"), "--results", str(tmp_path / "r.jsonl"), "--no-progress",
            "--json"]
    costs = {}
    for search in ("dijkstra", "astar", "astar-h2", "guided"):
        code, out, _ = run(capsys, *argv, "--search", search)
        row = json.loads(out)["rows"][0]
        assert code == 0 and row["search"] == search and row["valid"]
        costs[search] = row["cost"]
    assert costs == {"dijkstra": 11, "astar": 11, "astar-h2": 11, "guided": 11}
    assert len((tmp_path / "r.jsonl").read_text().splitlines()) == 4


def test_search_limit_inside_the_worker_stops_a_problem(capsys) -> None:
    code, out, _ = run(capsys, "bench", "pddl", str(GRIPPER / "prob02.pddl"), "--max-conditions", "50",
                       "--memory-limit", "2000", "--no-progress", "--json")
    assert code == 0
    row = json.loads(out)["rows"][0]
    assert row["parsed"] and not row["solved"] and row["memory_mb"] == 2000
    assert row["error"].startswith("planning stopped:") and "more than the limit of 50" in row["error"]


def test_bench_option_errors(capsys) -> None:
    code, _, err = run(capsys, "bench", "pddl", str(GRIPPER), "--check-only")
    assert code == 1 and err == "error: --check-only needs --check fd\n"
    code, _, err = run(capsys, "bench", "pddl", str(GRIPPER), "--executor", "dask")
    assert code == 1 and err.startswith("error: --executor dask needs --scheduler ADDRESS")
    code, _, err = run(capsys, "bench", "pddl", str(GRIPPER / "nothing.pddl"))
    assert code == 1 and err == f"error: {GRIPPER / 'nothing.pddl'}: no such file or folder\n"


@pytest.mark.slow
def test_a_guided_budget_reaches_the_worker_and_its_rows_are_kept_apart(capsys, tmp_path) -> None:
    argv = ["bench", "pddl", str(GRIPPER / "prob01.pddl"), "--search", "guided", "--results",
            str(tmp_path / "r.jsonl"), "--no-progress", "--json"]
    rows = {}
    for budget in (["--extra-conditions", "0", "--extra-time", "none"], ["--extra-conditions", "2/step", "--extra-time", "none"]):
        code, out, _ = run(capsys, *argv, *budget)
        (row,) = json.loads(out)["rows"]
        assert code == 0 and row["valid"] and row["cost"] == 11
        rows[budget[1]] = row
    assert rows["0"]["extra_budget"] == "0" and rows["2/step"]["extra_budget"] == "2/step"
    assert rows["0"]["expanded"] < rows["2/step"]["expanded"]
    assert len((tmp_path / "r.jsonl").read_text().splitlines()) == 2


def test_a_guided_budget_with_another_search_is_refused(capsys) -> None:
    code, _, err = run(capsys, "bench", "pddl", str(GRIPPER / "prob01.pddl"), "--extra-conditions", "5")
    assert code != 0 and "--search guided" in err and len(err.strip().splitlines()) == 1
