"""Solving a ground task optimally with Fast Downward, to cross-check obtea's costs.

Fast Downward comes from the ``up-fast-downward`` package (a dependency of obtea), and is
run the way its ``fast-downward-opt`` engine runs it: A* with the LM-cut heuristic, optimal for
integer action costs. Two routes lead there:

* ``via="driver"`` (default): write the task as PDDL (:func:`~obtea.domain.pddl.write_pddl`)
  and run the package's Fast Downward driver on the files — seconds even for the café task;
* ``via="unified-planning"``: read the same PDDL with ``unified-planning``'s ``PDDLReader``
  and solve with ``OneshotPlanner(name="fast-downward-opt")``. Same planner, but the reader
  needs minutes for the 1.1 MB café PDDL, so it suits small problems.

:class:`~obtea.errors.BackendError` says when the packages are missing.
"""

from __future__ import annotations

import importlib.resources
import importlib.util
import logging
import re
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from ...errors import BackendError
from ...logic import Formula
from ...strips import Condition, Task
from .writer import PddlNames, write_pddl

log = logging.getLogger(__name__)

SEARCH = "astar(lmcut())"  # what up-fast-downward's fast-downward-opt engine runs
# Optimal too, for the tasks LM-cut refuses (conditional effects, axioms): blind A*.
FALLBACK_SEARCH = "astar(blind())"
_UNSUPPORTED = 34  # SEARCH_UNSUPPORTED: the heuristic does not support a feature of the task
_UNSOLVABLE = {10, 11}  # Fast Downward's TRANSLATE_UNSOLVABLE, SEARCH_UNSOLVABLE
_OUT_OF_MEMORY = {20, 22}  # TRANSLATE_OUT_OF_MEMORY, SEARCH_OUT_OF_MEMORY
_OUT_OF_TIME = {21, 23, 24}  # TRANSLATE_OUT_OF_TIME, SEARCH_OUT_OF_TIME, SEARCH_OUT_OF_MEMORY_AND_TIME
_COST_LINE = re.compile(r"^;\s*cost\s*=\s*([0-9.eE+-]+)", re.MULTILINE)


@dataclass
class FastDownwardResult:
    """``cost`` of an optimal plan (None when the goal is proven unreachable) and the plan
    as task action names."""

    status: str
    cost: float | None
    plan: list[str]
    error: str | None = None
    search: str = SEARCH
    seconds: float | None = None  # CPU seconds (solve_pddl_files)


def fast_downward_available() -> bool:
    """True when ``up-fast-downward``'s Fast Downward driver is installed."""
    return _driver_path() is not None


def _driver_path() -> Path | None:
    """The driver script inside the installed package, found without importing the package
    (its import loads unified-planning: seconds of CPU time that a run of the driver does
    not need)."""
    try:
        spec = importlib.util.find_spec("up_fast_downward")
    except (ImportError, ValueError):
        return None
    for folder in (spec.submodule_search_locations or []) if spec else []:
        script = Path(folder, "downward", "fast-downward.py")
        if script.is_file():
            return script
    return None


def solve_with_fast_downward(task: Task, goal: Formula | Condition | None = None, *,
                             via: str = "driver", timeout: float | None = 300) -> FastDownwardResult:
    """Plan optimally from the task's initial state to ``goal`` (default: the task's goal).

    A disjunctive goal is solved term by term (LM-cut supports no axioms, which is how Fast
    Downward compiles ``or``); the cheapest term's plan is returned.
    """
    if via not in ("driver", "unified-planning"):
        raise ValueError(f"via must be 'driver' or 'unified-planning', not {via!r}")
    if not isinstance(goal, frozenset):
        terms = task.goal_terms(goal)
        if not terms:  # the goal is unsatisfiable
            return FastDownwardResult("UNSOLVABLE_PROVEN", None, [])
        if len(terms) > 1:
            results = [solve_with_fast_downward(task, term, via=via, timeout=timeout) for term in terms]
            solved = [r for r in results if r.cost is not None]
            return min(solved, key=lambda r: r.cost) if solved else results[0]
        goal = terms[0]
    with tempfile.TemporaryDirectory(prefix="obtea-fd-") as folder:
        domain_file, problem_file = Path(folder, "domain.pddl"), Path(folder, "problem.pddl")
        names = write_pddl(task, domain_file, problem_file, goal)
        if via == "driver":
            return _run_driver(task, names, domain_file, problem_file, Path(folder), timeout)
        return _run_unified_planning(task, names, domain_file, problem_file, timeout)


def _result(task: Task, plan: list[str]) -> FastDownwardResult:
    by_name = {action.name: action for action in task.actions}
    return FastDownwardResult("SOLVED_OPTIMALLY", sum(by_name[name].cost for name in plan), plan)


def _driver_script() -> Path:
    script = _driver_path()
    if script is None:
        raise BackendError("Fast Downward cross-checks need the up-fast-downward package")
    return script


def solve_pddl_files(domain_file: str | Path, problem_file: str | Path, *, time_limit: float | None = 300,
                     memory_mb: int | None = None, fallback: str | None = FALLBACK_SEARCH) -> FastDownwardResult:
    """Plan optimally on PDDL files as they are, read by Fast Downward's own translator.

    ``time_limit`` is Fast Downward's overall CPU-time limit (translation and search) and
    ``memory_mb`` its memory limit; ``status`` is ``SOLVED_OPTIMALLY`` (``plan`` holds the
    IPC steps, ``cost`` the plan file's cost), ``UNSOLVABLE_PROVEN``, ``TIMEOUT``,
    ``OUT_OF_MEMORY`` or ``ERROR`` (the message is in ``error``). When LM-cut does not support
    the task (conditional effects, axioms), the ``fallback`` search runs instead (with a fresh
    time limit); ``search`` says which one answered.
    """
    result = _solve_files([domain_file, problem_file], SEARCH, time_limit, memory_mb)
    if result.status == "UNSUPPORTED" and fallback:
        log.info("%s: LM-cut does not support the task; running %s", problem_file, fallback)
        refused = result.seconds or 0.0
        result = _solve_files([domain_file, problem_file], fallback, time_limit, memory_mb)
        result.seconds = (result.seconds or 0.0) + refused
    if result.status == "UNSUPPORTED":
        result.status = "ERROR"
    return result


def solve_sas_file(sas_file: str | Path, *, time_limit: float | None = 300,
                   memory_mb: int | None = None) -> FastDownwardResult:
    """Plan optimally on a task in the translator's output format (``.sas``): the search alone,
    A* with LM-cut; the result is that of :func:`solve_pddl_files`, with the plan's steps naming
    the file's operators.

    The package's search binary is run directly, reading the file on its standard input as the
    driver would give it, under the same limits (:func:`~obtea.processes.run_limited`): the
    driver is a Python process of its own, 0.1 s of CPU time per call on this task's route,
    a third of Fast Downward's whole time on a small suite instance. Without the binary where
    the package keeps it, the driver runs it."""
    binary = _search_binary()
    if binary is None:
        result = _solve_files([sas_file], SEARCH, time_limit, memory_mb)
    else:
        result = _run_search_binary(binary, Path(sas_file), time_limit, memory_mb)
    if result.status == "UNSUPPORTED":
        result.status = "ERROR"
    return result


def _search_binary() -> Path | None:
    """The search binary the driver runs (``builds/release/bin/downward`` beside it)."""
    script = _driver_path()
    binary = None if script is None else script.parent / "builds" / "release" / "bin" / "downward"
    return binary if binary is not None and binary.is_file() else None


def _run_search_binary(binary: Path, sas_file: Path, time_limit: float | None,
                       memory_mb: int | None) -> FastDownwardResult:
    from ...processes import run_limited

    with tempfile.TemporaryDirectory(prefix="obtea-fd-") as folder:
        plan_file = Path(folder, "plan")
        command = [str(binary), "--search", SEARCH, "--internal-plan-file", str(plan_file)]
        done = run_limited(command, time_limit=time_limit, memory_mb=memory_mb, cwd=folder, wall_factor=10,
                           stdin=sas_file)
        return _outcome(done, plan_file, SEARCH)


def _solve_files(inputs: list[str | Path], search: str, time_limit: float | None,
                 memory_mb: int | None) -> FastDownwardResult:
    from ...processes import run_limited

    with tempfile.TemporaryDirectory(prefix="obtea-fd-") as folder, \
            importlib.resources.as_file(_driver_script()) as script:
        plan_file = Path(folder, "plan")
        command = [sys.executable, str(script), "--plan-file", str(plan_file)]
        if time_limit is not None:
            command += ["--overall-time-limit", f"{max(1, int(time_limit))}s"]
        if memory_mb is not None:
            command += ["--overall-memory-limit", f"{int(memory_mb)}M"]
        command += [*(str(Path(name).resolve()) for name in inputs), "--search", search]
        done = run_limited(command, time_limit=None if time_limit is None else time_limit + 10, cwd=folder,
                           wall_factor=10)
        return _outcome(done, plan_file, search)


def _outcome(done: Any, plan_file: Path, search: str) -> FastDownwardResult:
    """The result of a finished run of the driver or the search binary: its plan file and exit code."""
    code = done.returncode
    if code == 0 and plan_file.exists():
        text = plan_file.read_text()
        cost = _COST_LINE.search(text)
        steps = re.findall(r"^\(.+\)\s*$", text, re.MULTILINE)
        return FastDownwardResult("SOLVED_OPTIMALLY", float(cost.group(1)) if cost else float(len(steps)),
                                  [s.strip() for s in steps], search=search, seconds=done.cpu_seconds)
    status = ("UNSOLVABLE_PROVEN" if code in _UNSOLVABLE else "TIMEOUT" if code in _OUT_OF_TIME or done.timed_out
              else "OUT_OF_MEMORY" if code in _OUT_OF_MEMORY else "UNSUPPORTED" if code == _UNSUPPORTED else None)
    if status is not None:
        return FastDownwardResult(status, None, [], search=search, seconds=done.cpu_seconds)
    tail = (done.stdout + done.stderr).strip().splitlines()[-2:]
    return FastDownwardResult("ERROR", None, [], error=f"exit code {code}: {' | '.join(tail)}", search=search,
                              seconds=done.cpu_seconds)


def _run_driver(task: Task, names: PddlNames, domain_file: Path, problem_file: Path, folder: Path,
                timeout: float | None) -> FastDownwardResult:
    plan_file = folder / "plan"
    with importlib.resources.as_file(_driver_script()) as script:
        command = [sys.executable, str(script), "--plan-file", str(plan_file), str(domain_file),
                   str(problem_file), "--search", SEARCH]
        try:
            done = subprocess.run(command, cwd=folder, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            raise BackendError(f"Fast Downward did not finish within {timeout} s") from None
    if done.returncode in _UNSOLVABLE:
        return FastDownwardResult("UNSOLVABLE_PROVEN", None, [])
    if done.returncode != 0 or not plan_file.exists():
        tail = (done.stdout + done.stderr).strip().splitlines()[-3:]
        raise BackendError(f"Fast Downward failed (exit code {done.returncode}): {' | '.join(tail)}")
    steps = re.findall(r"^\((.+)\)\s*$", plan_file.read_text(), re.MULTILINE)
    return _result(task, [names.task_action(step.split()[0]) for step in steps])


def _run_unified_planning(task: Task, names: PddlNames, domain_file: Path, problem_file: Path,
                          timeout: float | None) -> FastDownwardResult:
    try:
        from unified_planning.engines import PlanGenerationResultStatus
        from unified_planning.io import PDDLReader
        from unified_planning.shortcuts import OneshotPlanner, get_environment
    except ImportError as err:
        raise BackendError(f"this cross-check needs unified-planning and up-fast-downward ({err})") from None
    problem = PDDLReader().parse_problem(str(domain_file), str(problem_file))
    get_environment().credits_stream = None
    try:
        planner = OneshotPlanner(name="fast-downward-opt")
    except Exception as err:  # the engine is not installed or cannot start
        raise BackendError(f"cannot start Fast Downward through unified-planning: {err}") from None
    with planner:
        result = planner.solve(problem, timeout=timeout)
    if result.status == PlanGenerationResultStatus.SOLVED_OPTIMALLY:
        return _result(task, [names.task_action(step.action.name) for step in result.plan.actions])
    if result.status == PlanGenerationResultStatus.UNSOLVABLE_PROVEN:
        return FastDownwardResult("UNSOLVABLE_PROVEN", None, [])
    raise BackendError(f"Fast Downward did not solve the task optimally: {result.status.name}")
