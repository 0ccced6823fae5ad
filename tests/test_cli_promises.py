"""What the command line promises whatever the input (docs/ERRORS.md): error lines of at most
300 characters, options before the instruction, no empty output names, arguments that are
not UTF-8, a terminal that cannot show every character, Ctrl-C while starting."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from obtea.cli.main import MAX_ERROR_LINE, main, with_command

ROOT = Path(__file__).resolve().parent.parent
COFFEE = str(ROOT / "examples" / "coffee.json")
SRC = str(ROOT / "src")


def run(capsys, *argv: str) -> tuple[int, str, str]:
    code = main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def obtea(*argv: str, env: dict[str, str] | None = None, **options) -> subprocess.CompletedProcess:
    """``python -m obtea ARGV`` with these sources first on the path."""
    environment = {**os.environ, "PYTHONPATH": SRC, **(env or {})}
    return subprocess.run([sys.executable, "-m", "obtea", *argv], capture_output=True, text=True,
                          env=environment, timeout=120, **options)


@pytest.mark.parametrize("goal", [
    "Holding(" + "Coffee" * 400 + ")",  # an unknown object, quoted in the message
    "On(Coffee,Table1) & " * 100 + "(",  # a syntax error far into a long goal
])
def test_every_error_line_fits_300_characters_with_its_prefix_and_length(capsys, goal) -> None:
    code, _, err = run(capsys, "plan", "--domain", "cafe", "--goal", goal)
    assert code == 1 and err.startswith("error: ")
    assert max(len(line) for line in err.splitlines()) <= MAX_ERROR_LINE


def test_a_long_unknown_name_is_abbreviated_with_its_length(capsys) -> None:
    name = "Tea" * 1000
    code, _, err = run(capsys, "plan", "--domain", "cafe", "--goal", f"Holding({name})")
    first = err.splitlines()[0]
    assert code == 1 and len(first) <= MAX_ERROR_LINE and "characters)" in first


def test_options_may_come_before_the_instruction(capsys) -> None:
    code, out, err = run(capsys, "--domain", "cafe", "Bring me a coffee at table one", "--pipeline", "structure",
                         "--json", "--yes")
    assert code == 0, err
    assert '"goal":"On(Coffee,Table1)"' in out


def test_solve_is_put_before_the_first_token_that_is_not_a_global_option() -> None:
    assert with_command(["-v", "--domain", "cafe", "Bring it"]) == ["-v", "solve", "--domain", "cafe", "Bring it"]
    assert with_command(["--debug", "plan", "--problem", "x"]) == ["--debug", "plan", "--problem", "x"]
    assert with_command(["Bring me a tea"]) == ["solve", "Bring me a tea"]
    assert with_command(["-vv"]) == ["-vv"]


@pytest.mark.parametrize("option", ["--out", "--plan-out"])
def test_an_empty_output_name_is_a_usage_error(capsys, option) -> None:
    with pytest.raises(SystemExit) as stop:
        main(["plan", "--problem", COFFEE, option, ""])
    assert stop.value.code == 2
    assert "expected a file name, got an empty string" in capsys.readouterr().err


@pytest.mark.parametrize("argv", [
    ["view", "--problem", COFFEE, "--instruction", "Bring me a coff\udce9e", "--out", "PAGE"],
    ["solve", "Bring me a coff\udce9e", "--pipeline", "structure", "--view", "PAGE"],
])
def test_an_argument_that_is_not_utf8_is_one_error_line(capsys, tmp_path, argv) -> None:
    page = tmp_path / "page.html"
    code, _, err = run(capsys, *[str(page) if a == "PAGE" else a for a in argv])
    assert code == 1 and len(err.splitlines()) == 1
    assert "is not valid UTF-8 text" in err and not page.exists()


@pytest.mark.parametrize("argv", [["--help"], ["plan", "--help"], ["domain", "show", "cafe"]])
def test_a_terminal_without_unicode_gets_escapes_not_a_traceback(argv) -> None:
    done = obtea(*argv, env={"PYTHONIOENCODING": "ascii"})
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr and done.stdout


#: A child that says when it is about to call the command's ``main`` (which imports the
#: subcommands, reads the domain and plans), then calls it as the ``obtea`` script does.
_STARTER = ("import sys; from obtea.cli.main import main; sys.stdout.write('ready\\n'); sys.stdout.flush(); "
            "sys.exit(main(sys.argv[1:]))")


def test_ctrl_c_while_the_command_starts_is_one_line() -> None:
    """SIGINT at several moments of start-up (imports, parsing, grounding): either the command
    finished first or it says "interrupted" with exit 130; never a traceback."""
    interrupted = 0
    for delay in (0.01, 0.03, 0.1, 0.3, 0.6):
        environment = {**os.environ, "PYTHONPATH": SRC}
        process = subprocess.Popen([sys.executable, "-c", _STARTER, "plan", "--domain", "cafe", "--goal",
                                    "On(Coffee,Table1)"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                   text=True, env=environment)
        assert process.stdout.readline() == "ready\n"
        time.sleep(delay)
        process.send_signal(signal.SIGINT)
        _, err = process.communicate(timeout=120)
        assert "Traceback" not in err
        assert process.returncode in (0, 130), err
        if process.returncode == 130:
            interrupted += 1
            assert err.strip().splitlines()[-1] == "interrupted"
    assert interrupted
