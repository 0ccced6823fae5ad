"""Inputs that used to end in a traceback: each is now one ``error:`` line with exit code 1
(or 4 for a limit), as docs/ERRORS.md says."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from obtea.cli.main import main

ROOT = Path(__file__).resolve().parent.parent
COFFEE = str(ROOT / "examples" / "coffee.json")
GRIPPER = ROOT / "tests" / "data" / "pddl" / "ipc" / "gripper"
INSTRUCTION = "Bring me a coffee at table one"
BINARY = bytes(range(256)) * 4


def one_error(capsys, code: int, *argv: str) -> str:
    """Run the command; it must end with ``code`` and exactly one ``error:`` line, no traceback."""
    assert main(list(argv)) == code
    err = capsys.readouterr().err
    lines = [line for line in err.splitlines() if not line.startswith("WARNING")]
    assert len(lines) == 1 and lines[0].startswith("error: "), err
    assert "Traceback" not in err
    return lines[0]


def test_a_binary_lexicon_file(capsys, tmp_path) -> None:
    lexicon = tmp_path / "words.toml"
    lexicon.write_bytes(BINARY)
    line = one_error(capsys, 1, "interpret", INSTRUCTION, "--pipeline", "structure", "--lexicon", str(lexicon))
    assert "is not UTF-8 text" in line and str(lexicon) in line


def test_a_lexicon_phrase_that_is_empty(capsys, tmp_path) -> None:
    lexicon = tmp_path / "words.toml"
    lexicon.write_text('[lexicon.Holding]\nsays = [""]\n')
    line = one_error(capsys, 1, "interpret", INSTRUCTION, "--pipeline", "structure", "--lexicon", str(lexicon))
    assert "empty phrase" in line


def test_an_init_file_that_is_binary(capsys, tmp_path) -> None:
    state = tmp_path / "state.bin"
    state.write_bytes(BINARY)
    line = one_error(capsys, 1, "plan", "--problem", COFFEE, "--init", f"@{state}")
    assert "is not UTF-8 text" in line


def test_a_results_file_that_is_binary(capsys, tmp_path) -> None:
    results = tmp_path / "results.jsonl"
    results.write_bytes(BINARY)
    line = one_error(capsys, 1, "bench", "pddl", str(GRIPPER / "domain.pddl"), str(GRIPPER / "prob01.pddl"),
                     "--results", str(results), "--no-progress", "--jobs", "1")
    assert "the results file is not UTF-8 text" in line


def test_a_json_cost_of_4000_digits(capsys, tmp_path) -> None:
    problem = json.loads(Path(COFFEE).read_text())
    problem["actions"][0]["cost"] = int("9" * 4000)
    path = tmp_path / "p.json"
    path.write_text(json.dumps(problem))
    line = one_error(capsys, 1, "plan", "--problem", str(path))
    assert "field 'cost' must be a number" in line and "(4,000 characters)" in line


@pytest.mark.parametrize("value", ["99999999999999", "inf", "nan"])
def test_a_memory_limit_too_large_or_not_a_number(capsys, value) -> None:
    line = one_error(capsys, 1, "plan", "--problem", COFFEE, "--memory-limit", value)
    assert "--memory-limit must be" in line


def test_a_memory_limit_too_large_under_bench(capsys) -> None:
    line = one_error(capsys, 1, "bench", "pddl", str(GRIPPER / "domain.pddl"), str(GRIPPER / "prob01.pddl"),
                     "--memory-limit", "99999999999999", "--no-progress")
    assert "--memory-limit must be at least 64 and at most" in line


@pytest.mark.parametrize("value", ["inf", "1e309", "nan", "0"])
def test_a_timeout_that_is_not_a_finite_positive_number(capsys, value) -> None:
    line = one_error(capsys, 1, "interpret", INSTRUCTION, "--backend", "openai", "--base-url",
                     "http://127.0.0.1:9/v1", "--timeout", value, "--pipeline", "llm")
    assert "the timeout must be more than 0 seconds and at most 86,400" in line


@pytest.mark.parametrize("url", ["http://[::1", "ftp://example.org/v1", "http://", "localhost:8080"])
def test_a_base_url_that_is_not_a_url(capsys, url) -> None:
    line = one_error(capsys, 1, "interpret", INSTRUCTION, "--backend", "openai", "--base-url", url,
                     "--pipeline", "llm")
    assert "is not valid" in line


def test_an_instruction_of_100_kb_is_refused_at_once(capsys) -> None:
    line = one_error(capsys, 4, "interpret", "Bring me a coffee and " * 5_000, "--pipeline", "structure")
    assert "the instruction has 110,000 characters; at most 2,000" in line
    line = one_error(capsys, 4, "solve", "Bring me a coffee and " * 5_000, "--pipeline", "structure")
    assert "at most 2,000" in line
