"""``obtea bench``: the subcommands with reduced configurations, JSON contract, plots, errors."""

from __future__ import annotations

import argparse
import json

import pytest

from obtea.cli import bench
from obtea.errors import ObteaError


def run(capsys, *argv: str) -> str:
    parser = argparse.ArgumentParser(prog="obtea")
    bench.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["bench", *argv, "--no-progress"])
    assert args.handler(args) == 0
    return capsys.readouterr().out


def test_bench_random_json_rows(capsys, tmp_path):
    out = run(capsys, "random", "--case", "0", "3", "--runs", "3", "--jobs", "1", "--json",
              "--results", str(tmp_path / "r.jsonl"))
    rows = json.loads(out)["rows"]
    assert [(r["case"], r["algorithm"]) for r in rows] == [
        (0, "obtea"), (0, "bt-expansion"), (3, "obtea"), (3, "bt-expansion")]
    for row in rows:
        assert {"case", "algorithm", "cost", "condition_ticks", "planning_seconds", "literals", "actions"} <= set(row)
        assert row["problems"] == row["reached"] == 3
    assert "uncompacted_condition_ticks" in rows[0]
    assert len((tmp_path / "r.jsonl").read_text().splitlines()) == 12  # 6 problems × 2 planners


def test_bench_random_markdown_table(capsys):
    out = run(capsys, "random", "--case", "1", "--runs", "2", "--jobs", "1")
    assert "| case |" in out and "\n|    1 | 100 10 50 0 |" in out


def test_bench_cafe_json_rows(capsys):
    out = run(capsys, "cafe", "--costs", "human", "--goals", "2", "--jobs", "2", "--json")
    rows = json.loads(out)["rows"]
    assert {(r["difficulty"], r["algorithm"]) for r in rows} == {
        (d, a) for d in ("easy", "medium", "hard") for a in ("obtea", "bt-expansion")}
    for row in rows:
        assert {"difficulty", "algorithm", "cost", "condition_ticks", "literal_checks",
                "planning_seconds", "reference_condition_ticks", "tree_nodes"} <= set(row)
        assert row["goals"] == 2 and row["costs"] == "human"


def test_bench_cafe_paper_costs_table(capsys):
    out = run(capsys, "cafe", "--lists", "1", "--goals", "1", "--difficulty", "easy", "--jobs", "1")
    assert "café, paper costs (seed 1, 1 action list, 1-6 copies per action class)" in out
    assert "| easy " in out and "1×1" in out


@pytest.mark.slow
def test_bench_compaction_writes_a_png(capsys, tmp_path):
    figure = tmp_path / "img" / "compaction.png"
    out = run(capsys, "compaction", "--costs", "human", "--goals", "1", "--max-depth", "3",
              "--plot", str(figure), "--jobs", "1")
    assert figure.read_bytes().startswith(b"\x89PNG")
    assert out.count("\n|") == 2 + 4  # header, rule, depths 0-3


@pytest.mark.slow
def test_bench_scaling_writes_a_png_and_json(capsys, tmp_path):
    figure = tmp_path / "scaling.png"
    out = run(capsys, "scaling", "--sizes", "100", "300", "--runs", "2", "--plot", str(figure), "--json",
              "--jobs", "1")
    rows = json.loads(out)["rows"]
    assert [(r["size"], r["algorithm"]) for r in rows] == [
        (100, "obtea"), (100, "bt-expansion"), (300, "obtea"), (300, "bt-expansion")]
    assert rows[2]["actions"] > rows[0]["actions"]
    assert figure.read_bytes().startswith(b"\x89PNG")


@pytest.mark.parametrize("argv, message", [
    (["random", "--case", "0", "--runs", "0"], "--runs"),
    (["random", "--case", "0", "--runs", "1", "--jobs", "0"], "--jobs"),
    (["scaling", "--sizes", "5"], "20 actions"),
    (["compaction", "--goals", "1", "--plot", "figure.jpg", "--costs", "human", "--max-depth", "0",
      "--jobs", "1"], "PNG"),
    (["cafe", "--goals", "0"], "--goals"),
])
def test_bad_options_are_one_line_errors(capsys, argv, message):
    parser = argparse.ArgumentParser(prog="obtea")
    bench.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["bench", *argv, "--no-progress"])
    with pytest.raises(ObteaError, match=message):
        args.handler(args)


def test_the_intent_benchmark_is_a_bench_subcommand():
    parser = argparse.ArgumentParser(prog="obtea")
    bench.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["bench", "intent", "--backend", "replay", "--shots", "0"])
    assert args.bench == "intent" and args.handler is not None
