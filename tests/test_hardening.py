"""Regression tests of the hardening issue: each bad input, fault or oversized request of the
issue ends in a short one-line ``error:``, a documented exit code, no traceback, in bounded time
and memory (docs/ERRORS.md)."""

from __future__ import annotations

import json
import os
import re
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from obtea.cli.main import main
from obtea.errors import LimitExceededError, ObteaError, ProblemFileError
from obtea.fileio import atomic_write_text
from obtea.logic import absorb, dnf, parse_goal
from obtea.logic.formula import Atom, Literal
from obtea.strips import read_problem

ROOT = Path(__file__).resolve().parent.parent
COFFEE = str(ROOT / "examples" / "coffee.json")
MAX_ERROR_BYTES = 600  # "a few hundred bytes at most"


def run_cli(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def error_line(err: str) -> str:
    """The error of stderr (warnings before it allowed), checked to be short and clean."""
    assert "Traceback" not in err
    assert len(err.encode()) <= 2 * MAX_ERROR_BYTES, err[:300]
    start = err.index("error: ")
    message = err[start:]
    assert len(message.encode()) <= MAX_ERROR_BYTES, message[:300]
    return message


def coffee_with(tmp_path: Path, **changes) -> str:
    data = json.loads(Path(COFFEE).read_text())
    data.update(changes)
    path = tmp_path / "problem.json"
    path.write_text(json.dumps(data))
    return str(path)


# 1. Deep nesting ------------------------------------------------------------------------------

@pytest.mark.parametrize("goal", ["~" * 500 + "HandEmpty", "(HandEmpty & " * 500 + "HandEmpty" + ")" * 500])
def test_deeply_nested_goals_are_refused_with_a_column(capsys, goal: str) -> None:
    code, out, err = run_cli(capsys, "plan", "--problem", COFFEE, "--goal", goal)
    assert code == 1 and out == ""
    message = error_line(err)
    assert "nested more than 100 levels deep" in message and "column" in message


def test_goals_nested_within_the_limit_still_plan(capsys) -> None:
    code, out, _ = run_cli(capsys, "plan", "--problem", COFFEE, "--goal", "~" * 98 + "HandEmpty")
    assert code == 0 and "goal (DNF): HandEmpty" in out


def test_a_problem_file_nested_100k_deep_is_an_error(capsys, tmp_path) -> None:
    path = tmp_path / "deep.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    code, _, err = run_cli(capsys, "plan", "--problem", str(path))
    assert code == 1 and "nested too deeply" in error_line(err) and str(path) in err


def _nested_tree(depth: int) -> str:
    leaf = '{"type": "condition", "literals": ["HandEmpty"]}'
    return '{"type": "fallback", "children": [' * depth + leaf + "]}" * depth


@pytest.mark.parametrize("depth", [3000, 250])
def test_a_tree_file_nested_deeply_is_an_error(capsys, tmp_path, depth: int) -> None:
    path = tmp_path / "tree.json"
    path.write_text(_nested_tree(depth))
    code, _, err = run_cli(capsys, "run", "--problem", COFFEE, "--tree", str(path))
    assert code == 1
    message = error_line(err)
    assert "nested too deeply" in message or "more than 200 levels deep" in message


def test_a_text_tree_nested_deeply_is_an_error(tmp_path) -> None:
    from obtea.bt.export import TreeTextError, read_text

    task = read_problem(COFFEE)
    text = "".join("  " * i + "fallback\n" for i in range(300)) + "  " * 300 + "condition HandEmpty\n"
    with pytest.raises(TreeTextError, match="more than 200 levels deep"):
        read_text(text, task)


# 2. DNF size ----------------------------------------------------------------------------------

def _factors(n: int) -> str:
    return " & ".join(f"(P{i} | Q{i})" for i in range(n))


@pytest.mark.parametrize("n, reached", [(20, "1,048,576"), (30, "1,073,741,824")])
def test_a_dnf_over_the_limit_is_refused_with_the_size_it_would_reach(capsys, n: int, reached: str) -> None:
    code, out, err = run_cli(capsys, "plan", "--problem", COFFEE, "--goal", _factors(n))
    assert code == 4 and out == ""
    message = error_line(err)
    assert f"would have {reached} terms" in message and "limit of 10,000" in message


def test_plan_json_prints_the_null_result_when_a_limit_stops_it(capsys) -> None:
    code, out, _ = run_cli(capsys, "plan", "--problem", COFFEE, "--goal", _factors(20), "--json")
    assert code == 4 and json.loads(out) == {"goal_dnf": None, "cost": None, "plan": None, "bt": None,
                                             "stats": None}


def test_a_huge_dnf_size_is_named_by_its_order_of_magnitude() -> None:
    with pytest.raises(LimitExceededError, match=r"about 10\^60 terms"):
        dnf(parse_goal(_factors(200)))


@pytest.mark.slow
def test_twelve_factors_are_expanded_and_absorbed() -> None:
    terms = dnf(parse_goal(_factors(12)))
    assert len(terms) == 4096 and all(len(term) == 12 for term in terms)


def test_a_flat_conjunction_of_5000_atoms_is_one_term() -> None:
    terms = dnf(parse_goal(" & ".join(f"A{i}" for i in range(5000))))
    assert len(terms) == 1 and len(terms[0]) == 5000


def test_absorb_keeps_first_seen_order_and_drops_supersets_and_repeats() -> None:
    a, b, c = (Literal(Atom(name)) for name in "abc")
    not_a = a.negated()
    terms = [frozenset({a, b}), frozenset({c}), frozenset({a}), frozenset({c, b}), frozenset({a}),
             frozenset({a, not_a}), frozenset({b, not_a})]
    assert absorb(terms) == (frozenset({c}), frozenset({a}), frozenset({b, not_a}))


def test_absorb_agrees_with_the_pairwise_definition() -> None:
    import random

    rng = random.Random(5)
    literals = [Literal(Atom(f"p{i}"), sign) for i in range(5) for sign in (True, False)]
    for _ in range(200):
        terms = [frozenset(rng.sample(literals, rng.randint(0, 4))) for _ in range(rng.randint(0, 12))]
        consistent = [t for t in terms if not any(lit.negated() in t for lit in t)]
        expected = []
        for term in consistent:
            if term not in expected and not any(other < term for other in consistent):
                expected.append(term)
        assert list(absorb(terms)) == expected


@pytest.mark.parametrize("goal", ["On_", "On__", "On_a__b"])
def test_dataset_names_with_an_empty_argument_are_syntax_errors(goal: str) -> None:
    """Found by the fuzz test: they used to parse into atoms that print as ``On()``."""
    from obtea.errors import GoalSyntaxError

    with pytest.raises(GoalSyntaxError, match="splits into On with an empty argument"):
        parse_goal(goal, ["On"])


# 3. Short errors ------------------------------------------------------------------------------

@pytest.mark.slow
def test_a_megabyte_goal_with_a_syntax_error_is_abbreviated(capsys) -> None:
    goal = "HandEmpty & " * 90_000 + "& HandEmpty"
    code, _, err = run_cli(capsys, "plan", "--problem", COFFEE, "--goal", goal)
    assert code == 1
    message = error_line(err)
    assert f"column {len('HandEmpty & ' * 90_000) + 1}" in message and "…" in message


def test_unknown_goal_atoms_give_one_warning(capsys, caplog) -> None:
    goal = " & ".join(f"Unknown{i}" for i in range(5000))
    code, _, err = run_cli(capsys, "plan", "--problem", COFFEE, "--goal", goal)
    assert code == 2
    assert len(caplog.records) == 1 and "5000 goal atoms" in caplog.text and "4,995 more" in caplog.text
    assert len(caplog.text) < MAX_ERROR_BYTES
    assert "its only term cannot be reached" in error_line(err)


@pytest.mark.slow
def test_an_unreachable_goal_with_many_terms_does_not_print_the_dnf(capsys) -> None:
    code, _, err = run_cli(capsys, "plan", "--problem", COFFEE, "--goal", _factors(12))
    assert code == 2
    assert "none of its 4,096 DNF terms can be reached" in error_line(err)


def test_a_goal_atom_nobody_mentions_is_warned_about_once(capsys, caplog) -> None:
    code, _, err = run_cli(capsys, "plan", "--problem", COFFEE, "--goal", "On(Coffee,Bar)")
    assert code == 2 and "On(Coffee,Bar)" in error_line(err)
    assert len(caplog.records) == 1 and "On(Coffee,Bar) is mentioned by no action" in caplog.text


# 4. Problem files that used to give tracebacks ------------------------------------------------

def test_a_cost_with_5000_digits_is_an_error(capsys, tmp_path) -> None:
    path = tmp_path / "p.json"
    path.write_text('{"actions": [{"name": "A", "add": ["X"], "cost": ' + "9" * 5000 + '}], "init": [], "goal": "X"}')
    code, _, err = run_cli(capsys, "plan", "--problem", str(path))
    assert code == 1 and str(path) in error_line(err) and "digits" in err


@pytest.mark.parametrize("encoding", ["utf-16", "latin-1"])
def test_a_problem_file_that_is_not_utf8_names_the_file_and_line(capsys, tmp_path, encoding: str) -> None:
    path = tmp_path / "p.json"
    path.write_bytes('{\n "name": "café",\n "actions": [], "init": []}'.encode(encoding))
    code, _, err = run_cli(capsys, "plan", "--problem", str(path), "--goal", "X")
    assert code == 1
    message = error_line(err)
    assert "is not UTF-8 text" in message and str(path) in message
    if encoding == "utf-16":
        assert "UTF-16" in message
    else:
        assert f"{path}:2:" in message


@pytest.mark.parametrize("which", ["domain", "problem"])
def test_pddl_files_that_are_not_utf8_are_errors(capsys, tmp_path, which: str) -> None:
    source = ROOT / "examples" / "pddl" / "blocksworld"
    domain, problem = tmp_path / "domain.pddl", tmp_path / "p01.pddl"
    domain.write_bytes((source / "domain.pddl").read_bytes())
    problem.write_bytes((source / "p01.pddl").read_bytes())
    target = domain if which == "domain" else problem
    target.write_bytes(target.read_text().encode("utf-16"))
    code, _, err = run_cli(capsys, "plan", "--domain", str(domain), "--problem", str(problem))
    assert code == 1 and f"{target}:" in error_line(err) and "not UTF-8" in err


def test_a_problem_without_a_goal_asks_for_one(capsys, tmp_path) -> None:
    data = json.loads(Path(COFFEE).read_text())
    del data["goal"]
    path = tmp_path / "p.json"
    path.write_text(json.dumps(data))
    code, _, err = run_cli(capsys, "plan", "--problem", str(path))
    assert code == 1 and "has no 'goal'; give --goal FORMULA" in error_line(err)


# 8. and 9. Output files -----------------------------------------------------------------------

def _plan_to(capsys, target: str) -> tuple[int, str]:
    code, _, err = run_cli(capsys, "export", "--problem", COFFEE, "--format", "text", "--out", target)
    return code, err


def test_out_onto_a_directory_a_file_parent_and_a_long_name_are_errors(capsys, tmp_path) -> None:
    (tmp_path / "dir.txt").mkdir()
    (tmp_path / "file").write_text("x")
    for target, reason in [
        (tmp_path / "dir.txt", "it is a directory"),
        (tmp_path / "file" / "tree.txt", "not a directory"),
        (tmp_path / ("n" * 300 + ".txt"), "File name too long"),
    ]:
        code, err = _plan_to(capsys, str(target))
        assert code == 1 and reason in error_line(err)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["dir.txt", "file"]


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into read-only directories")
def test_out_into_a_read_only_directory_is_an_error(capsys, tmp_path) -> None:
    folder = tmp_path / "ro"
    folder.mkdir()
    folder.chmod(0o500)
    try:
        code, err = _plan_to(capsys, str(folder / "tree.txt"))
        assert code == 1 and "Permission denied" in error_line(err)
    finally:
        folder.chmod(0o700)


def test_out_on_a_full_filesystem_is_an_error(capsys) -> None:
    if not os.path.exists("/dev/full"):
        pytest.skip("no /dev/full")
    code, err = _plan_to(capsys, "/dev/full")
    assert code == 1 and "No space left on device" in error_line(err)


def test_out_keeps_the_mode_and_the_hard_links_of_an_existing_file(capsys, tmp_path) -> None:
    target = tmp_path / "tree.txt"
    target.write_text("old")
    target.chmod(0o600)
    code, _ = _plan_to(capsys, str(target))
    assert code == 0 and stat.S_IMODE(target.stat().st_mode) == 0o600
    link = tmp_path / "link.txt"
    os.link(target, link)
    code, _ = _plan_to(capsys, str(target))
    assert code == 0 and link.read_text() == target.read_text() != "old"
    assert os.path.samefile(target, link)


def test_out_writes_through_a_symbolic_link(capsys, tmp_path) -> None:
    real = tmp_path / "real.txt"
    real.write_text("old")
    link = tmp_path / "link.txt"
    link.symlink_to(real)
    code, _ = _plan_to(capsys, str(link))
    assert code == 0 and link.is_symlink() and real.read_text().startswith("fallback")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["link.txt", "real.txt"]


@pytest.mark.slow
def test_out_to_dev_stdout_writes_into_the_pipe() -> None:
    out = subprocess.run(
        [sys.executable, "-m", "obtea.cli.main", "export", "--problem", COFFEE, "--format", "text",
         "--out", "/dev/stdout"],
        capture_output=True, text=True, env={**os.environ, "PYTHONPATH": str(ROOT / "src")}, timeout=120,
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith("fallback\n") and "condition On(Coffee,Table1)" in out.stdout


def test_sigterm_during_a_write_leaves_no_temporary_file(tmp_path) -> None:
    """A child process is stopped by SIGTERM in the middle of writing a large file."""
    script = (
        "import os, signal, sys\n"
        "from obtea.cli.main import _terminate_on_sigterm\n"
        "from obtea.fileio import atomic_write_bytes\n"
        "_terminate_on_sigterm()\n"
        "class Data(bytes):\n"
        "    pass\n"
        "import obtea.fileio as f\n"
        "real_fdopen = os.fdopen\n"
        "def slow_fdopen(fd, mode):\n"
        "    handle = real_fdopen(fd, mode)\n"
        "    os.kill(os.getpid(), signal.SIGTERM)\n"
        "    return handle\n"
        "os.fdopen = slow_fdopen\n"
        "try:\n"
        f"    atomic_write_bytes({str(tmp_path / 'tree.txt')!r}, b'x' * 1000)\n"
        "except BaseException as err:\n"
        "    print(type(err).__name__)\n"
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60,
                         env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    assert out.stdout.strip() == "_Terminated", out.stderr
    assert list(tmp_path.iterdir()) == []


def test_atomic_write_through_a_dangling_link_is_refused(tmp_path) -> None:
    link = tmp_path / "link.txt"
    link.symlink_to(tmp_path / "new.txt")
    with pytest.raises(ObteaError, match="symbolic link"):
        atomic_write_text(link, "hello")
    assert link.is_symlink() and not (tmp_path / "new.txt").exists()


# 11. Execution limits and tree files ----------------------------------------------------------

def test_negative_step_limit_is_refused(capsys) -> None:
    code, _, err = run_cli(capsys, "run", "--problem", COFFEE, "--step-limit", "-1")
    assert code == 1 and "--step-limit must be at least 1" in error_line(err)


def test_a_string_instead_of_a_literal_list_is_named(capsys, tmp_path) -> None:
    path = tmp_path / "tree.json"
    path.write_text(json.dumps({"type": "condition", "literals": "HandEmpty"}))
    code, _, err = run_cli(capsys, "run", "--problem", COFFEE, "--tree", str(path))
    assert code == 1 and "'literals' must be a list of strings" in error_line(err)


@pytest.mark.parametrize("command", ["run", "view"])
def test_a_bad_tree_file_is_named_in_the_error(capsys, tmp_path, command: str) -> None:
    path = tmp_path / "tree.json"
    path.write_text(json.dumps({"type": "weird"}))
    code, _, err = run_cli(capsys, command, "--problem", COFFEE, "--tree", str(path), *(
        ["--out", str(tmp_path / "page.html")] if command == "view" else []))
    assert code == 1 and err == f"error: {path}: behavior tree JSON at $: unknown node type 'weird'\n"


def _chain_problem(tmp_path: Path, length: int) -> str:
    actions = [{"name": f"Step{i}", "pre": [f"At{i}"], "add": [f"At{i + 1}"], "del": [f"At{i}"], "cost": 1}
               for i in range(length)]
    path = tmp_path / "chain.json"
    path.write_text(json.dumps({"actions": actions, "init": ["At0"], "goal": f"At{length}"}))
    return str(path)


@pytest.mark.slow
def test_a_600_step_plan_runs_with_a_large_step_limit(capsys, tmp_path) -> None:
    problem = _chain_problem(tmp_path, 600)
    code, out, err = run_cli(capsys, "run", "--problem", problem, "--step-limit", "5000", "--json")
    assert code == 0, err
    report = json.loads(out)
    assert report["reached"] and report["cost"] == 600 and report["steps"] == 601
    code, out, _ = run_cli(capsys, "run", "--problem", problem, "--json")  # default 500 ticks
    assert code == 3 and json.loads(out)["steps"] == 500


# 5. Mutex groups and cost overflow ------------------------------------------------------------

def test_an_initial_state_violating_a_mutex_group_is_refused(capsys, tmp_path) -> None:
    data = json.loads(Path(COFFEE).read_text())
    group = data["mutex_groups"][0]
    problem = coffee_with(tmp_path, init=sorted(set(data["init"]) | set(group[:2])))
    code, out, err = run_cli(capsys, "plan", "--problem", problem)
    assert code == 1 and out == ""
    assert "'mutex_groups': group #1 is violated by 'init'" in error_line(err)
    with pytest.raises(ProblemFileError):
        read_problem(problem)


def test_costs_whose_sum_overflows_are_an_error_not_unreachable(capsys, tmp_path) -> None:
    actions = [{"name": "A", "add": ["X"], "cost": 1e308}, {"name": "B", "pre": ["X"], "add": ["Y"], "cost": 1e308}]
    path = tmp_path / "p.json"
    path.write_text(json.dumps({"actions": actions, "init": [], "goal": "Y"}))
    code, _, err = run_cli(capsys, "plan", "--problem", str(path))
    assert code == 4 and "overflows" in error_line(err)


# 7. Search limits -----------------------------------------------------------------------------

def _blocksworld(tmp_path: Path, blocks: int) -> list[str]:
    """A tower of ``blocks`` blocks to build from the table (8 blocks take seconds to plan)."""
    names = " ".join(f"b{i}" for i in range(blocks))
    init = " ".join(f"(ontable b{i}) (clear b{i})" for i in range(blocks))
    goal = " ".join(f"(on b{i} b{i + 1})" for i in range(blocks - 1))
    problem = tmp_path / "tower.pddl"
    problem.write_text(f"(define (problem tower) (:domain blocksworld) (:objects {names} - block)"
                       f" (:init (handempty) {init}) (:goal (and {goal})))")
    return ["--domain", str(ROOT / "examples" / "pddl" / "blocksworld" / "domain.pddl"), "--problem", str(problem)]


def test_the_time_limit_stops_planning_with_exit_4(capsys, tmp_path) -> None:
    ground = tmp_path / "tower.json"  # ground first: the limit below is for planning alone
    assert run_cli(capsys, "ground", *_blocksworld(tmp_path, 8), "--out", str(ground))[0] == 0
    code, out, err = run_cli(capsys, "plan", "--problem", str(ground), "--time-limit", "0.2")
    assert code == 4 and out == ""
    assert "time limit of 0.2 s was reached" in error_line(err) and "conditions stored" in err


@pytest.mark.parametrize("command", ["plan", "run"])
def test_the_condition_limit_stops_planning_with_exit_4(capsys, tmp_path, command: str) -> None:
    code, _, err = run_cli(capsys, command, *_blocksworld(tmp_path, 8), "--max-conditions", "500")
    assert code == 4 and re.search(r"stored 50\d conditions, more than the limit of 500", error_line(err))


def test_solve_takes_the_limit_options() -> None:
    from obtea.cli.main import build_parser

    args = build_parser().parse_args(["solve", "Bring me a coffee", "--time-limit", "5", "--max-conditions", "9"])
    assert (args.time_limit, args.max_conditions, args.memory_limit) == (5.0, 9, None)


def test_limit_options_are_checked(capsys) -> None:
    for option, value in [("--time-limit", "-1"), ("--max-conditions", "-5"), ("--memory-limit", "0")]:
        code, _, err = run_cli(capsys, "plan", "--problem", COFFEE, option, value)
        assert code == 1 and option in error_line(err)


@pytest.mark.slow
def test_the_memory_limit_ends_in_exit_4(tmp_path) -> None:
    """In a child process: its address space may grow 40 MB more than at the start, the
    modules of ``plan`` included; searching a tower of 9 blocks needs far more."""
    args = _blocksworld(tmp_path, 9) + ["--max-conditions", "0", "--time-limit", "0"]
    script = (
        "import re, sys\n"
        "from obtea.cli.main import main\n"
        "size = int(re.search(r'VmSize:\\s+(\\d+)', open('/proc/self/status').read()).group(1)) // 1024\n"
        f"sys.exit(main(['plan', *{args!r}, '--memory-limit', str(size + 40)]))\n"
    )
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300,
                         env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    assert out.returncode == 4, out.stderr[-500:]
    assert "error: out of memory" in error_line(out.stderr)


def test_a_benchmark_problem_stopped_by_a_limit_is_a_row_not_a_crash(capsys, caplog) -> None:
    code, out, err = run_cli(capsys, "bench", "random", "--case", "0", "--runs", "2", "--jobs", "1",
                             "--no-progress", "--json", "--max-conditions", "1")
    assert code == 0, err
    rows = {row["algorithm"]: row for row in json.loads(out)["rows"]}
    assert rows["obtea"]["problems"] == 2 and rows["obtea"]["reached"] < 2
    assert "stopped by a limit" in caplog.text


# 12. Robustness: other start states, perturbation, replanning ---------------------------------

def _robustness(capsys, *options: str) -> tuple[int, dict]:
    code, out, err = run_cli(capsys, "run", "--problem", COFFEE, "--json", *options)
    assert "Traceback" not in err
    return code, json.loads(out)


def test_a_run_from_a_given_state_uses_the_part_of_the_tree_that_covers_it(capsys) -> None:
    code, report = _robustness(capsys, "--from-state", "RobotNear(CoffeeStation) HandEmpty;Exists(Coffee)"
                               " On(Coffee,CoffeeStation)")
    assert code == 0 and report["actions"] == ["PickUp(Coffee)", "MoveTo(Table1)", "PutDown(Coffee,Table1)"]


def test_an_unknown_atom_in_the_start_state_is_named(capsys) -> None:
    code, _, err = run_cli(capsys, "run", "--problem", COFFEE, "--from-state", "RobotNear(Bra)")
    assert code == 1 and "unknown atom 'RobotNear(Bra)'; did you mean RobotNear(Bar)" in error_line(err)


def test_perturbed_runs_report_success_rate_cost_and_ticks_and_repeat_with_the_seed(capsys) -> None:
    options = ("--perturb", "0.1", "--runs", "200", "--run-seed", "3")
    code, report = _robustness(capsys, *options)
    assert report["runs"] == 200 and report["perturbation"] == 0.1 and report["seed"] == 3
    assert 0 < report["reached"] <= 200 and report["success_rate"] == report["reached"] / 200
    assert report["reached"] + report["failures"] + report["step_limit_hit"] == 200
    assert report["mean_flips"] > 0 and report["mean_action_failures"] > 0
    assert report["mean_cost"] >= 29 and report["mean_steps"] >= 6  # the unperturbed run: 29, 6
    assert code == (0 if report["reached"] == 200 else 3)
    assert _robustness(capsys, *options)[1] == report


def test_without_perturbation_every_run_from_the_initial_state_is_the_planned_one(capsys) -> None:
    code, report = _robustness(capsys, "--runs", "5")
    assert code == 0 and report["reached"] == 5 and report["mean_cost"] == 29 and report["mean_steps"] == 6


@pytest.mark.slow
def test_replanning_recovers_the_runs_the_tree_does_not_cover(capsys) -> None:
    """From random reachable café states the coffee tree fails in some runs; replanning from
    the state where it failed reaches the goal in all of them."""
    options = ("run", "--domain", "cafe", "--goal", "On_Coffee_Table1", "--from-state", "random",
               "--runs", "60", "--json")
    code, out, _ = run_cli(capsys, *options)
    plain = json.loads(out)
    assert code == 3 and plain["failures"] > 0 and plain["replans"] == 0
    code, out, _ = run_cli(capsys, *options, "--replan")
    replanned = json.loads(out)
    assert code == 0 and replanned["reached"] == 60 and replanned["replans"] == plain["failures"]


def test_robustness_options_are_checked(capsys) -> None:
    for options, message in [(("--runs", "0"), "--runs must be at least 1"),
                             (("--perturb", "1.5"), "--perturb is a probability"),
                             (("--runs", "3", "--log", "x.jsonl"), "--log records one run")]:
        code, _, err = run_cli(capsys, "run", "--problem", COFFEE, *options)
        assert code == 1 and message in error_line(err)
