"""``obtea interpret``, ``obtea solve`` (and plain ``obtea "..."``) and ``obtea bench intent``:
the --json contracts and exit codes, on recorded transcripts."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from obtea.cli.main import main
from obtea.domain import validate_goal
from obtea.domain.cafe import load_cafe_domain
from obtea.logic import equivalent, parse_goal
from optional import needs_embedded_model

DATA = Path(__file__).parent / "data" / "intent"
COFFEE = "Could you please bring me a coffee at table one?"
# the recorded transcripts hold the model's answers: replay them through the model-only pipeline
REPLAY = ["--pipeline", "legacy", "--backend", "replay", "--transcript"]


def run(capsys, *argv):
    code = main(list(argv))
    captured = capsys.readouterr()
    return code, captured.out, captured.err


def test_interpret_json_contract(capsys):
    code, out, _ = run(capsys, "interpret", COFFEE, *REPLAY, str(DATA / "embedded-coffee.jsonl"), "--json")
    assert code == 0
    data = json.loads(out)
    assert {"goal", "dnf", "valid", "attempts"} <= set(data)
    assert data["valid"] is True
    assert equivalent(parse_goal(data["goal"]), parse_goal("On(Coffee,Table1)"))
    assert data["dnf"] == [["On(Coffee,Table1)"]]
    assert all({"answer", "errors"} <= set(a) for a in data["attempts"])


def test_interpret_prints_goal_and_dnf(capsys):
    code, out, _ = run(capsys, "interpret", COFFEE, *REPLAY, str(DATA / "embedded-coffee.jsonl"))
    assert code == 0
    assert "goal (DNF): On(Coffee,Table1)\n" in out


def test_interpret_shows_the_repaired_attempts(capsys):
    code, out, _ = run(capsys, "interpret", "Could you bring me a coffee at table one?", "--no-grammar",
                       *REPLAY, str(DATA / "repair-unknown-object.jsonl"), "--json")
    assert code == 0
    data = json.loads(out)
    first, second = data["attempts"]
    assert first["answer"] == "On_Cofee_Table1" and first["errors"][0]["kind"] == "object"
    assert first["errors"][0]["suggestions"][0] == "Coffee"
    assert second["errors"] == [] and data["goal"] == "On(Coffee,Table1)"


def test_no_valid_goal_is_exit_1_listing_the_attempts(capsys):
    code, out, err = run(capsys, "interpret", "Please do the thing.", "--no-grammar", "--feedback", "1",
                         *REPLAY, str(DATA / "never-valid.jsonl"))
    assert code == 1 and out == ""
    assert err.startswith("error: no valid goal for 'Please do the thing.' after 2 attempt(s)")
    assert "0: 'Do_Thing': unknown predicate 'Do'" in err
    assert "1: 'Coffee': Coffee is an object, not a condition" in err


def test_no_valid_goal_with_json_still_prints_the_attempts(capsys):
    code, out, _ = run(capsys, "interpret", "Please do the thing.", "--no-grammar", "--feedback", "1",
                       *REPLAY, str(DATA / "never-valid.jsonl"), "--json")
    assert code == 1
    data = json.loads(out)
    assert data["valid"] is False and data["goal"] is None and len(data["attempts"]) == 2


def test_plain_instruction_runs_the_whole_pipeline(capsys, tmp_path):
    tree = tmp_path / "tree.json"
    code, out, _ = run(capsys, COFFEE, *REPLAY, str(DATA / "embedded-coffee.jsonl"), "--out", str(tree))
    assert code == 0
    assert "goal (DNF): On(Coffee,Table1)" in out
    assert "plan: Make(Coffee), MoveTo(Coffee), PickUp(Coffee), MoveTo(Table1), PutDown(Coffee,Table1)" in out
    assert "cost: 124" in out and "behavior tree:" in out
    assert json.loads(tree.read_text())["type"] == "fallback"


def test_solve_json_has_the_interpretation_and_the_plan(capsys):
    code, out, _ = run(capsys, "solve", COFFEE, *REPLAY, str(DATA / "embedded-coffee.jsonl"), "--json")
    assert code == 0
    data = json.loads(out)
    assert data["valid"] is True and data["dnf"] == data["goal_dnf"] == [["On(Coffee,Table1)"]]
    assert data["cost"] == 124 and data["plan"][-1] == "PutDown(Coffee,Table1)"
    assert data["bt"]["type"] == "fallback" and "seconds" in data["stats"]


def test_unreachable_goal_is_exit_2(capsys):
    code, out, err = run(capsys, "Put the coffee on table one and on table two.", "--no-grammar",
                         *REPLAY, str(DATA / "unreachable.jsonl"), "--json")
    assert code == 2
    data = json.loads(out)
    assert data["valid"] is True and data["cost"] is None and data["bt"] is None
    assert "unreachable" in err


def test_replay_without_transcript_is_a_clear_error(capsys):
    code, _, err = run(capsys, "interpret", COFFEE, "--backend", "replay")
    assert code == 1 and "--transcript" in err


def test_negative_counts_are_rejected(capsys):
    code, _, err = run(capsys, "interpret", COFFEE, "--shots", "-1", *REPLAY, str(DATA / "embedded-coffee.jsonl"))
    assert code == 1 and "--shots must be 0 or more" in err


def test_bench_intent_json_rows_from_a_replayed_run(capsys, tmp_path):
    transcript = DATA / "bench-easy-2.jsonl"
    jsonl = tmp_path / "results.jsonl"
    code, out, _ = run(capsys, "bench", "intent", *REPLAY, str(transcript), "--shots", "1",
                       "--difficulty", "easy", "--limit", "2", "--jsonl", str(jsonl), "--json", "--no-progress")
    assert code == 0
    rows = json.loads(out)["rows"]
    assert [row["difficulty"] for row in rows] == ["easy", "all"]
    assert rows[0]["items"] == 2 and rows[0]["shots"] == 1
    for key in ("GA-0F", "GA-1F", "GA-5F", "IA-5F", "IA-lenient-5F"):
        assert 0.0 <= rows[0][key] <= 100.0
    lines = [json.loads(line) for line in jsonl.read_text().splitlines()]
    assert [line["id"] for line in lines] == ["easy-1", "easy-2"]
    expected = {line["id"]: line["equivalent"] for line in lines}
    assert rows[0]["IA-5F"] == 50.0 * sum(expected.values())
    # the markdown table without --json
    code, out, _ = run(capsys, "bench", "intent", *REPLAY, str(transcript), "--shots", "1",
                       "--difficulty", "easy", "--limit", "2", "--jsonl", str(jsonl), "--no-progress")
    assert code == 0 and out.startswith("| setting | difficulty | items | GA-0F |")


@pytest.mark.parametrize("argv, message", [
    (["--shots", "a"], "--shots takes comma-separated whole numbers"),
    (["--difficulty", "tricky"], "--difficulty takes easy, medium, hard"),
    (["--runs", "0"], "--runs must be at least 1"),
])
def test_bench_intent_bad_options(capsys, argv, message):
    code, _, err = run(capsys, "bench", "intent", *REPLAY, str(DATA / "bench-easy-2.jsonl"), *argv)
    assert code == 1 and message in err


@pytest.mark.slow
@needs_embedded_model
def test_the_embedded_model_gives_a_valid_goal(capsys):
    """The real model writing the goal (model-only pipeline): a valid goal over the café domain.

    Structure only: the exact answer of a 270M model may differ between CPUs and builds."""
    code, out, _ = run(capsys, "interpret", COFFEE, "--pipeline", "legacy", "--json")
    assert code == 0
    data = json.loads(out)
    assert data["valid"] and data["attempts"] and data["dnf"]
    assert validate_goal(load_cafe_domain(), parse_goal(data["goal"])) == []  # every name the café's


@pytest.mark.slow
def test_the_embedded_model_ranks_an_ambiguous_reading(capsys):
    """The default pipeline asks the real model to choose between the two stations; "the light"
    to switch on needs no model, since the tube light is on already in the café's initial state."""
    code, out, _ = run(capsys, "interpret", "Please put the chips at the station", "--json")
    data = json.loads(out)
    assert code == 0 and data["source"] == "ranked"
    assert data["goal"] in ("On(Chips,WaterStation)", "On(Chips,CoffeeStation)")
    assert 0.0 < data["confidence"] <= 0.9 and data["warnings"][0].startswith("2 readings")
    code, out, _ = run(capsys, "interpret", "Please switch on the light", "--json")
    data = json.loads(out)
    assert code == 0 and data["source"] == "structure" and data["goal"] == "Active(HallLight)"


def test_bench_intent_ablation_runs_one_setting_per_pipeline():
    import argparse

    from obtea.cli import bench
    from obtea.cli.bench_intent import ABLATION, settings_from_args
    from obtea.intent.interpreter import DEFAULT_SHOTS

    parser = argparse.ArgumentParser(prog="obtea")
    bench.register(parser.add_subparsers(dest="command"))
    settings, levels = settings_from_args(parser.parse_args(["bench", "intent", "--ablation"]))
    assert [s.pipeline for s in settings] == list(ABLATION) == ["structure", "ranked", "full", "legacy"]
    assert {(s.shots, s.mixed, s.retrieve) for s in settings} == {(DEFAULT_SHOTS, True, False)}
    assert levels == [0, 1, 5]
    settings, _ = settings_from_args(parser.parse_args(["bench", "intent", "--ablation", "--shots", "5",
                                                        "--retrieve"]))
    assert {(s.shots, s.mixed, s.retrieve) for s in settings} == {(5, False, True)}
    settings, _ = settings_from_args(parser.parse_args(["bench", "intent", "--pipeline", "structure"]))
    assert [(s.pipeline, s.shots) for s in settings] == [("structure", 0), ("structure", 1), ("structure", 5)]


def test_bench_intent_on_the_kitchen_set_without_a_model(capsys, tmp_path):
    code, out, _ = run(capsys, "bench", "intent", "--set", "pddl-dev", "--pipeline", "structure", "--shots", "0",
                       "--json", "--failures", "--no-progress", "--jsonl", str(tmp_path / "k.jsonl"))
    assert code == 0
    data = json.loads(out)
    overall = data["rows"][-1]
    assert overall["difficulty"] == "all" and overall["items"] == 20
    wrong = {failure["id"] for failure in data["failures"]}
    assert len(wrong) == round(20 * (100 - overall["IA-5F"]) / 100)
    assert all(failure["id"].startswith("kitchen-") for failure in data["failures"])
