"""``obtea bench eai``: the data folder, EAI's scoring (state / relation / overall, the best
grounding per condition), per-task rows, resume and errors, on a small data folder of its own."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pytest

from obtea.bench import eai_bench
from obtea.bench.eai_bench import Counts, gold_literals, score_answer
from obtea.cli import bench
from obtea.errors import ObteaError
from obtea.intent import interpreter
from obtea.logic import parse_goal

DOMAIN = """(define (domain shed)
  (:requirements :typing :negative-preconditions)
  (:types thing agent)
  (:predicates (open ?o - thing) (closed ?o - thing) (lit ?o - thing)
               (inside ?o - thing ?c - thing) (holding ?a - agent ?o - thing))
  (:action unlatch :parameters (?a - agent ?o - thing) :precondition (closed ?o)
           :effect (and (open ?o) (not (closed ?o))))
  (:action switch_on :parameters (?a - agent ?o - thing) :precondition (not (lit ?o)) :effect (lit ?o))
  (:action stow :parameters (?a - agent ?o - thing ?c - thing) :precondition (open ?c)
           :effect (inside ?o ?c)))
"""


def problem(name: str, goal: str) -> str:
    return f"""(define (problem {name}) (:domain shed)
  (:objects gardener - agent crate lantern spade - thing)
  (:init (closed crate))
  (:goal {goal}))
"""


@pytest.fixture
def data(tmp_path: Path) -> Path:
    """A data folder laid out as the EAI one: two VirtualHome-style tasks (one with an empty
    goal, not scored) and two BEHAVIOR-style tasks with groundings to choose from."""
    root = tmp_path / "eai"
    for suite in ("virtualhome", "behavior"):
        (root / suite / "problem_pddl").mkdir(parents=True)
        (root / suite / f"{suite}.pddl").write_text(DOMAIN)
    (root / "virtualhome/problem_pddl/p1.pddl").write_text(problem("p1", "(and (open crate) (inside spade crate))"))
    (root / "virtualhome/problem_pddl/p2.pddl").write_text(problem("p2", "(and)"))
    (root / "behavior/problem_pddl/b1.pddl").write_text(problem("b1", "(and (lit lantern))"))
    (root / "goal_interpretation").mkdir()
    vh = [{"id": "1_1", "task": "Tidy shed", "description": "I unlatch the crate and stow the spade.",
           "problem": "virtualhome/problem_pddl/p1.pddl"},
          {"id": "2_1", "task": "Rest", "description": "Nothing to do.", "problem": "virtualhome/problem_pddl/p2.pddl"}]
    bh = [{"id": "lamp", "instruction": "Light the lantern and keep the crate shut.",
           "problem": "behavior/problem_pddl/b1.pddl",
           "goal_conditions": [[["lit lantern"]], [["closed crate"], ["not open crate"]]]}]
    (root / "goal_interpretation/virtualhome_dev.jsonl").write_text("".join(json.dumps(r) + "\n" for r in vh))
    (root / "goal_interpretation/behavior_dev.jsonl").write_text("".join(json.dumps(r) + "\n" for r in bh))
    return root


@pytest.fixture
def answers(monkeypatch):
    """The interpreter's answer per instruction, fixed by the test (the scoring is under test,
    not the interpreter)."""
    chosen: dict[str, str | None] = {}

    def fake(instruction, domain, backend, **options):
        text = chosen.get(instruction)
        goal = None if text is None else parse_goal(text)
        return interpreter.Interpretation(instruction, goal, [], [], source="structure", confidence=0.9)

    monkeypatch.setattr(interpreter, "interpret", fake)
    return chosen


def run(capsys, *argv: str) -> str:
    parser = argparse.ArgumentParser(prog="obtea")
    bench.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["bench", "eai", *argv, "--no-progress", "--jobs", "1"])
    assert args.handler(args) == 0
    return capsys.readouterr().out


def test_the_best_grounding_of_each_condition_is_scored():
    conditions = [(frozenset({"lit lantern"}),),
                  (frozenset({"closed crate"}), frozenset({"not open crate"})),
                  (frozenset({"inside spade crate", "open crate"}), frozenset({"inside spade crate"}))]
    assert gold_literals(conditions, {"not open crate"}) == {"lit lantern", "not open crate", "inside spade crate"}
    assert gold_literals(conditions, {"closed crate", "open crate"}) == {
        "lit lantern", "closed crate", "inside spade crate", "open crate"}


def test_scores_split_state_and_relation_literals():
    counts = score_answer(["open crate", "inside spade lantern", "not lit lantern"],
                          {"open crate", "inside spade crate", "not lit lantern", "holding gardener spade"})
    assert (counts["state"].tp, counts["state"].fp, counts["state"].fn) == (2, 0, 0)
    assert (counts["relation"].tp, counts["relation"].fp, counts["relation"].fn) == (0, 1, 2)
    assert (counts["overall"].tp, counts["overall"].fp, counts["overall"].fn) == (2, 1, 2)
    scores = counts["overall"].scores()
    assert scores["precision"] == pytest.approx(200 / 3) and scores["recall"] == 50.0
    assert scores["f1"] == pytest.approx(2 * (200 / 3) * 50 / (200 / 3 + 50))
    assert Counts().scores() == {"precision": None, "recall": None, "f1": None}


def test_the_first_dnf_term_is_the_answer():
    goal = parse_goal("(open(crate) & inside(spade,crate)) | lit(lantern)")
    assert eai_bench.formula_literals(goal) == ["inside spade crate", "open crate"]
    assert eai_bench.formula_literals(parse_goal("~Open(Crate)")) == ["not open crate"]
    assert eai_bench.formula_literals(None) == []


def test_bench_eai_json_rows_and_micro_scores(capsys, data, answers):
    answers["Tidy shed. I unlatch the crate and stow the spade."] = "open(crate) & inside(spade,lantern)"
    answers["Light the lantern and keep the crate shut."] = "lit(lantern) & ~open(crate)"
    out = json.loads(run(capsys, "--data", str(data), "--json"))
    tasks = {(t["suite"], t["id"]): t for t in out["tasks"]}
    assert tasks["virtualhome", "1_1"]["gold"] == ["inside spade crate", "open crate"]
    assert tasks["virtualhome", "1_1"]["exact"] is False
    assert tasks["virtualhome", "2_1"]["scored"] is False  # an empty gold goal, as EAI
    assert tasks["behavior", "lamp"]["gold"] == ["lit lantern", "not open crate"]
    assert tasks["behavior", "lamp"]["exact"] is True
    rows = {row["suite"]: row for row in out["rows"]}
    vh = rows["virtualhome"]
    assert (vh["tasks"], vh["unscored"], vh["exact"]) == (1, 1, 0)
    assert (vh["state_precision"], vh["state_recall"], vh["relation_precision"], vh["relation_recall"]) == (
        100.0, 100.0, 0.0, 0.0)
    assert vh["overall_f1"] == 50.0
    assert rows["behavior"]["overall_f1"] == 100.0 and rows["behavior"]["exact"] == 1
    assert vh["median_seconds"] is not None


def test_bench_eai_table_counts_tasks_without_a_goal(capsys, data, answers):
    out = run(capsys, "--data", str(data), "--suite", "virtualhome", "--tasks")
    assert "| virtualhome | full | 1 | - / 0.0 / - |" in out
    assert "| virtualhome | 1_1 | 0 | 0 | 2 | no | (no goal) |" in out
    assert "| virtualhome | 2_1 |" in out and "not scored" in out


def test_bench_eai_resumes_from_its_results_file(capsys, data, answers, tmp_path):
    answers["Light the lantern and keep the crate shut."] = "lit(lantern)"
    results = tmp_path / "eai.jsonl"
    first = json.loads(run(capsys, "--data", str(data), "--suite", "behavior", "--results", str(results), "--json"))
    (data / "behavior/problem_pddl/b1.pddl").unlink()  # a rerun must not need the task again
    answers.clear()
    again = json.loads(run(capsys, "--data", str(data), "--suite", "behavior", "--results", str(results), "--json"))
    assert again["rows"] == first["rows"] and again["rows"][0]["overall_recall"] == 50.0
    assert len(results.read_text().splitlines()) == 1


def test_the_structure_pipeline_runs_end_to_end(capsys, data):
    out = json.loads(run(capsys, "--data", str(data), "--suite", "behavior", "--pipeline", "structure", "--json"))
    (task,) = out["tasks"]
    assert task["scored"] and task["pipeline"] == "structure"
    assert task["tp_overall"] + task["fp_overall"] == len(task["answer"])
    assert task["tp_overall"] + task["fn_overall"] == len(task["gold"])


def test_a_missing_data_folder_is_a_clear_error(tmp_path, monkeypatch):
    with pytest.raises(ObteaError, match="no such folder"):
        eai_bench.resolve_data_dir(str(tmp_path / "nowhere"))
    with pytest.raises(ObteaError, match="not an EAI data folder"):
        eai_bench.resolve_data_dir(str(tmp_path))
    monkeypatch.delenv(eai_bench.DATA_ENVIRONMENT, raising=False)
    monkeypatch.setattr(eai_bench, "default_data_dir", lambda: None)
    with pytest.raises(ObteaError, match="--data DIR"):
        eai_bench.resolve_data_dir(None)


def test_the_default_data_folder_is_found_above_the_repository(tmp_path, monkeypatch):
    monkeypatch.delenv(eai_bench.DATA_ENVIRONMENT, raising=False)
    repository = tmp_path / "checkouts" / "obtea"
    repository.mkdir(parents=True)
    assert eai_bench.default_data_dir(repository) is None
    (tmp_path / "shared" / "datasets" / "eai").mkdir(parents=True)
    assert eai_bench.default_data_dir(repository) == tmp_path / "shared" / "datasets" / "eai"
    monkeypatch.setenv(eai_bench.DATA_ENVIRONMENT, str(tmp_path / "elsewhere"))
    assert eai_bench.default_data_dir(repository) == tmp_path / "elsewhere"


def test_a_malformed_task_line_names_the_file_and_line(data):
    path = data / "goal_interpretation/behavior_dev.jsonl"
    path.write_text(path.read_text() + '{"id": "x"}\n')
    with pytest.raises(ObteaError, match=r"behavior_dev.jsonl:2: not an EAI behavior task"):
        eai_bench.read_tasks(data, "behavior")


def test_a_behavior_problem_that_does_not_load_counts_as_no_answer(capsys, data, answers):
    (data / "behavior/problem_pddl/b1.pddl").write_text(problem("b1", "(and (lit lantern))").replace(
        "(closed crate)", "(closed barrel)"))
    out = json.loads(run(capsys, "--data", str(data), "--suite", "behavior", "--json"))
    (task,) = out["tasks"]
    assert task["scored"] and task["answer"] == [] and "cannot load the problem" in task["error"]
    assert task["fn_overall"] == 2 and out["rows"][0]["errors"] == 1


def test_another_task_set_laid_beside_the_dev_sets_is_run_with_set(capsys, data, answers):
    answers["Light the lantern and keep the crate shut."] = "lit(lantern) & ~open(crate)"
    answers["Light the lantern."] = "lit(lantern)"
    held = {"id": "lamp2", "instruction": "Light the lantern.", "problem": "behavior/problem_pddl/b1.pddl",
            "goal_conditions": [[["lit lantern"]]]}
    (data / "goal_interpretation/behavior_test.jsonl").write_text(json.dumps(held) + "\n")
    out = json.loads(run(capsys, "--data", str(data), "--suite", "behavior", "--set", "test", "--json"))
    assert [t["id"] for t in out["tasks"]] == ["lamp2"]
    out = json.loads(run(capsys, "--data", str(data), "--suite", "behavior", "--json"))
    assert [t["id"] for t in out["tasks"]] == ["lamp"]  # the default set is dev
    with pytest.raises(ObteaError, match="behavior_other.jsonl: the behavior task list is missing"):
        run(capsys, "--data", str(data), "--suite", "behavior", "--set", "other")
