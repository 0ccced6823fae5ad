"""Benchmark workers: ``--jobs`` is cut to the cores, a SIGTERM ends every worker and what
they run, and a sub-second CPU limit is not rounded up to a second."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from obtea.bench.runner import default_jobs
from obtea.cli.main import main
from obtea.processes import run_limited

ROOT = Path(__file__).resolve().parent.parent
GRIPPER = ROOT / "tests" / "data" / "pddl" / "ipc" / "gripper"
BLOCKS = ROOT / "examples" / "pddl" / "blocksworld"
SRC = str(ROOT / "src")


@pytest.mark.slow
def test_jobs_beyond_the_cores_are_cut_with_a_message(capsys, caplog, tmp_path) -> None:
    for name in ("prob01.pddl", "prob02.pddl"):
        (tmp_path / name).write_text((GRIPPER / name).read_text())
    (tmp_path / "domain.pddl").write_text((GRIPPER / "domain.pddl").read_text())
    code = main(["bench", "pddl", str(tmp_path), "--jobs", "100000", "--no-progress", "--json"])
    rows = json.loads(capsys.readouterr().out)["rows"]
    assert code == 0 and len(rows) == 2 and all(row["solved"] for row in rows)
    assert f"--jobs 100000 is more than the {default_jobs()} core(s)" in caplog.text


def test_a_sub_second_cpu_limit_counts_a_longer_run_as_out_of_time() -> None:
    done = run_limited([sys.executable, "-c", "sum(range(5 * 10**6))"], time_limit=0.01)
    assert done.returncode == 0 and done.cpu_seconds > 0.01 and done.timed_out


def test_bench_pddl_does_not_count_a_plan_found_past_the_limit(capsys) -> None:
    code = main(["bench", "pddl", str(GRIPPER / "domain.pddl"), str(GRIPPER / "prob01.pddl"),
                 "--time-limit", "0.01", "--no-progress", "--json", "--jobs", "1"])
    row = json.loads(capsys.readouterr().out)["rows"][0]
    assert code == 0 and not row["solved"] and row["error"] == "time limit (0.01 s)"


def _descendants(pid: int) -> set[int]:
    """Every process below ``pid`` (Linux /proc)."""
    found: set[int] = set()
    todo = [pid]
    while todo:
        parent = todo.pop()
        for task in Path(f"/proc/{parent}/task").glob("*"):
            try:
                children = (task / "children").read_text().split()
            except OSError:
                continue
            for child in map(int, children):
                if child not in found:
                    found.add(child)
                    todo.append(child)
    return found


def _command(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return "?"


def _alive(pid: int) -> bool:
    try:
        state = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    except (OSError, IndexError):
        return False
    return state != "Z"


@pytest.mark.slow
@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="needs Linux /proc")
def test_sigterm_ends_every_worker_and_the_commands_they_run(tmp_path) -> None:
    """Two problems whose grounding takes long, two workers, each running a limited command."""
    names = " ".join(f"b{i}" for i in range(20_000))
    for index in (1, 2):
        (tmp_path / f"big{index}.pddl").write_text(
            f"(define (problem big{index}) (:domain blocksworld) (:objects {names} - block)"
            " (:init (handempty) (ontable b0) (clear b0)) (:goal (holding b0)))")
    (tmp_path / "domain.pddl").write_text((BLOCKS / "domain.pddl").read_text())
    process = subprocess.Popen([sys.executable, "-m", "obtea", "bench", "pddl", str(tmp_path), "--jobs", "2",
                                "--no-progress", "--time-limit", "600"], stdout=subprocess.PIPE,
                               stderr=subprocess.PIPE, text=True, env={**os.environ, "PYTHONPATH": SRC})
    below: set[int] = set()
    for _ in range(600):  # the two workers and their two commands
        below = _descendants(process.pid)
        if len(below) >= 4:
            break
        time.sleep(0.1)
    assert len(below) >= 4, "the workers did not start"
    process.send_signal(signal.SIGTERM)
    _, err = process.communicate(timeout=60)
    assert process.returncode == 143 and "terminated" in err and "Traceback" not in err
    for _ in range(100):
        if not any(_alive(pid) for pid in below):
            break
        time.sleep(0.1)
    survivors = {pid: _command(pid) for pid in below if _alive(pid)}
    assert not survivors


def test_a_limited_command_reads_the_file_given_as_its_input(tmp_path):
    from obtea.processes import run_limited

    source = tmp_path / "input.txt"
    source.write_text("begin_version\n3\n")
    done = run_limited(["cat"], time_limit=10, stdin=source)
    assert done.returncode == 0 and done.stdout == "begin_version\n3\n"
    assert run_limited(["cat"], time_limit=10).stdout == ""
