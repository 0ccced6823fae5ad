"""The command line declares only the chosen command: the help is whole, the start is light."""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

import pytest

from obtea.cli.commands import BENCHES, COMMANDS, LazySubParsers
from obtea.cli.main import build_parser

ROOT = Path(__file__).resolve().parent.parent


def _subparsers(parser: argparse.ArgumentParser) -> LazySubParsers:
    (action,) = [a for a in parser._actions if isinstance(a, LazySubParsers)]
    return action


def test_the_listing_is_the_same_once_every_command_is_declared() -> None:
    parser = build_parser()
    listed = parser.format_help()
    subparsers = _subparsers(parser)
    subparsers.declare_all()
    assert parser.format_help() == listed
    assert list(subparsers.choices) == list(COMMANDS)
    for name, help in COMMANDS.items():
        assert f"{name} {help}" in " ".join(listed.split())
        assert subparsers.choices[name].description  # the command's own parser, not the listing's


def test_every_benchmark_is_listed_and_declared_with_its_help() -> None:
    commands = _subparsers(build_parser())
    commands.declare("bench")
    bench = commands.choices["bench"]
    benches = _subparsers(bench)
    listed = bench.format_help()
    benches.declare_all()
    assert bench.format_help() == listed
    assert all(f"{name} {help}" in " ".join(listed.split()) for name, help in BENCHES.items())
    assert list(benches.choices) == list(BENCHES)
    assert all(benches.choices[name].get_default("handler") is not None for name in BENCHES)


def test_a_parsed_command_has_its_options_and_handler() -> None:
    args = build_parser().parse_args(["bench", "random", "--case", "0", "--runs", "3"])
    assert (args.command, args.bench, args.case, args.runs) == ("bench", "random", [0], 3)
    assert callable(args.handler)


def test_a_declaration_that_adds_no_parser_is_an_error() -> None:
    parser = argparse.ArgumentParser(prog="obtea")
    subparsers = parser.add_subparsers(dest="command", action=LazySubParsers)
    subparsers.add_lazy("plan", "plan a goal", lambda _subparsers: None)
    with pytest.raises(RuntimeError, match="'plan'"):
        parser.parse_args(["plan"])


def _modules_after(*code: str) -> set[str]:
    """The ``obtea`` modules a fresh interpreter has loaded after running ``code``."""
    script = "\n".join([*code, "import sys", "print(' '.join(m for m in sys.modules if m.startswith('obtea')))"])
    out = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, check=True, cwd=ROOT,
                         env={**os.environ, "PYTHONPATH": str(ROOT / "src")})
    return set(out.stdout.split())


def test_the_listing_imports_no_command() -> None:
    loaded = _modules_after("from obtea.cli.main import build_parser", "build_parser().format_help()")
    assert not {f"obtea.cli.{name}" for name in COMMANDS} & loaded
    assert not any(m.startswith(("obtea.planning", "obtea.intent", "obtea.bt")) for m in loaded)


def test_planning_loads_neither_the_intent_stage_nor_the_other_commands() -> None:
    loaded = _modules_after("from obtea.cli.main import main",
                            "assert main(['plan', '--problem', 'examples/coffee.json']) == 0")
    assert "obtea.planning.obtea" in loaded
    assert not any(m.startswith(("obtea.intent", "obtea.bench", "obtea.check", "obtea.viewer")) for m in loaded)
    assert not {"obtea.cli.solve", "obtea.cli.interpret", "obtea.cli.bench", "obtea.cli.export"} & loaded


def test_a_random_benchmark_loads_no_intent_stage() -> None:
    loaded = _modules_after("from obtea.cli.main import build_parser",
                            "build_parser().parse_args(['bench', 'random', '--case', '0'])")
    assert "obtea.cli.bench_random" in loaded
    assert not any(m.startswith(("obtea.intent", "obtea.cli.bench_cafe", "obtea.cli.bench_intent")) for m in loaded)
