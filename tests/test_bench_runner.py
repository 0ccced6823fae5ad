"""The benchmark runner: resumable results file, process pool, results independent of scheduling."""

from __future__ import annotations

import json
from dataclasses import dataclass

import pytest

from obtea.bench.random_bench import random_jobs
from obtea.bench.runner import ResultsLog, run_jobs
from obtea.errors import ObteaError

CALLS: list[int] = []


@dataclass(frozen=True)
class SquareJob:
    number: int

    @property
    def key(self) -> tuple:
        return ("square", self.number)

    def run(self) -> list[dict]:
        CALLS.append(self.number)
        return [{"number": self.number, "square": self.number ** 2}]


def test_rows_come_in_job_order_with_their_key(tmp_path):
    rows = run_jobs([SquareJob(n) for n in (3, 1, 2)], progress=False)
    assert [(r["number"], r["square"], r["job"]) for r in rows] == [(3, 9, ["square", 3]), (1, 1, ["square", 1]),
                                                                     (2, 4, ["square", 2])]


def test_a_rerun_skips_the_jobs_already_in_the_results_file(tmp_path):
    results = tmp_path / "results.jsonl"
    CALLS.clear()
    run_jobs([SquareJob(n) for n in range(3)], results=results, progress=False)
    assert CALLS == [0, 1, 2]
    CALLS.clear()
    rows = run_jobs([SquareJob(n) for n in range(5)], results=results, progress=False)
    assert CALLS == [3, 4]
    assert [r["square"] for r in rows] == [0, 1, 4, 9, 16]
    assert len(results.read_text().splitlines()) == 5


def test_a_cut_off_last_line_is_dropped_and_its_job_run_again(tmp_path):
    results = tmp_path / "results.jsonl"
    run_jobs([SquareJob(n) for n in range(2)], results=results, progress=False)
    with open(results, "a") as handle:
        handle.write('{"number": 2, "squ')  # an interrupted write
    CALLS.clear()
    rows = run_jobs([SquareJob(n) for n in range(3)], results=results, progress=False)
    assert CALLS == [2]
    assert [r["square"] for r in rows] == [0, 1, 4]
    assert all(json.loads(line) for line in results.read_text().splitlines())


def test_a_broken_line_inside_the_file_is_an_error_naming_the_line(tmp_path):
    results = tmp_path / "results.jsonl"
    results.write_text('not json\n{"job": ["square", 1], "square": 1}\n')
    with pytest.raises(ObteaError, match=r"results.jsonl:1:"):
        ResultsLog(results).load()


def test_rows_of_other_runs_in_the_file_are_kept_but_not_reported(tmp_path):
    results = tmp_path / "results.jsonl"
    run_jobs([SquareJob(7)], results=results, progress=False)
    rows = run_jobs([SquareJob(1)], results=results, progress=False)
    assert [r["number"] for r in rows] == [1]
    assert len(results.read_text().splitlines()) == 2


@pytest.mark.slow
def test_results_do_not_depend_on_the_number_of_workers(tmp_path):
    def without_times(rows):
        return [{k: v for k, v in r.items() if k != "planning_seconds"} for r in rows]

    alone = run_jobs(random_jobs(4, 6, seed=3), workers=1, progress=False)
    pooled = run_jobs(random_jobs(4, 6, seed=3), workers=2, progress=False, results=tmp_path / "r.jsonl")
    assert without_times(alone) == without_times(pooled)
    resumed = run_jobs(random_jobs(4, 6, seed=3), workers=2, progress=False, results=tmp_path / "r.jsonl")
    assert without_times(resumed) == without_times(alone)


def test_zero_workers_is_refused():
    with pytest.raises(ObteaError, match="--jobs"):
        run_jobs([SquareJob(1)], workers=0, progress=False)
