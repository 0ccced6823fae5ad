"""GA/IA metrics on hand-made results, strict vs lenient IA, the resumable results file.

Scripted backends answer for the model, so evaluations run the model-only ``legacy`` pipeline."""

from __future__ import annotations

import json

import pytest

from intent_support import ScriptedBackend
from obtea.domain.cafe import load_cafe_domain
from obtea.errors import ObteaError
from obtea.intent.dataset import Example
from obtea.intent.evaluation import (
    ItemResult,
    ResultsFile,
    Setting,
    evaluate,
    failures_table,
    literal_inclusion,
    markdown_table,
    summarize,
)
from obtea.logic import parse_goal

CAFE = load_cafe_domain()
SETTING = Setting(5)
MODEL = "legacy"  # the pipeline in which the (scripted) model writes every goal
PREDICATES = CAFE.predicate_names()


def result(first_valid, equivalent=False, lenient=False, difficulty="easy", run=0, id="easy-1", setting=SETTING):
    answers = ("x",) * (6 if first_valid is None else first_valid + 1)
    return ItemResult(
        setting=setting.key, run=run, id=id, difficulty=difficulty, instruction="i", truth="t",
        answers=answers, errors=((),) * len(answers), first_valid=first_valid, goal=None,
        equivalent=equivalent, literal_inclusion=lenient,
    )


def test_ga_counts_the_first_grammatical_attempt():
    r = result(1, equivalent=True)
    assert [r.grammatical_at(f) for f in (0, 1, 5)] == [False, True, True]
    assert [r.correct_at(f) for f in (0, 1, 5)] == [False, True, True]
    never = result(None)
    assert not any(never.grammatical_at(f) or never.correct_at(f, lenient=True) for f in range(6))


def test_summary_rows_per_difficulty_and_overall():
    results = [
        result(0, True, True, "easy", id="easy-1"),
        result(2, False, True, "easy", id="easy-2"),
        result(None, False, False, "easy", id="easy-3"),
        result(0, False, False, "easy", id="easy-4"),
        result(1, True, True, "hard", id="hard-1"),
    ]
    rows = summarize(results, [SETTING])
    easy, hard, overall = rows
    assert (easy["difficulty"], hard["difficulty"], overall["difficulty"]) == ("easy", "hard", "all")
    assert easy["items"] == 4 and overall["items"] == 5
    assert (easy["GA-0F"], easy["GA-1F"], easy["GA-5F"]) == (50.0, 50.0, 75.0)
    assert (easy["IA-0F"], easy["IA-5F"], easy["IA-lenient-5F"]) == (25.0, 25.0, 50.0)
    assert (hard["GA-0F"], hard["GA-1F"], hard["IA-5F"]) == (0.0, 100.0, 100.0)
    assert overall["GA-5F"] == 80.0 and overall["IA-5F"] == 40.0


def test_runs_are_averaged_as_the_mean_of_run_means():
    results = [result(0, True, id="easy-1", run=0), result(0, False, id="easy-2", run=0),
               result(0, True, id="easy-1", run=1), result(None, id="easy-2", run=1)]
    (row, _overall) = summarize(results, [SETTING])
    assert row["runs"] == 2 and row["items"] == 2
    assert row["GA-0F"] == 75.0 and row["IA-0F"] == 50.0


def test_strict_and_lenient_ia_differ_as_in_the_reference():
    truth = parse_goal("(On_Dessert_Table1 | On_Water_Table2) & Active_HallLight", PREDICATES)
    answer = parse_goal("(Active_HallLight | On_Dessert_Table1) & Exists_Water & On_Water_Table2", PREDICATES)
    assert literal_inclusion(truth, answer)
    from obtea.logic import equivalent

    assert not equivalent(truth, answer)
    same = parse_goal("Active_HallLight & On_Dessert_Table1 | Active_HallLight & On_Water_Table2", PREDICATES)
    assert equivalent(truth, same) and literal_inclusion(truth, same)
    assert not literal_inclusion(truth, parse_goal("Active_HallLight", PREDICATES))


def test_markdown_table_has_the_paper_columns():
    table = markdown_table(summarize([result(0, True, True)], [SETTING]))
    header = table.splitlines()[0]
    for column in ("GA-0F", "GA-1F", "GA-5F", "IA-5F (equivalent)", "IA-5F (literal inclusion)"):
        assert column in header
    assert "| 5-shot, grammar, narrowed | easy | 1 | 100.0 |" in table


def items():
    return [
        Example("easy-1", "easy", "Please prepare some coffee.", "Exists_Coffee"),
        Example("easy-2", "easy", "Could you turn on the tube light?", "Active_TubeLight"),
        Example("hard-1", "hard", "Bring water to table one and keep the AC off.", "On_Water_Table1 & ~Active_AC"),
    ]


def test_evaluate_scores_and_records_each_item(tmp_path):
    backend = ScriptedBackend([
        "Exists_Coffee",  # easy-1: right at once
        "Active_Tubelight", "Active_TubeLight",  # easy-2: right after one feedback round
        "~Active_AC & On_Water_Table1 | On_Water_Table1 & ~Active_AC",  # hard-1: equivalent
    ])
    results_file = ResultsFile(tmp_path / "r.jsonl")
    setting = Setting(0, grammar=False, pipeline=MODEL)
    seen = []
    results = evaluate(items(), CAFE, backend, [setting], results_file=results_file, on_result=seen.append)
    assert [r.first_valid for r in results] == [0, 1, 0]
    assert [r.equivalent for r in results] == [True, True, True]
    assert results[1].errors[0] and "Tubelight" in results[1].errors[0][0]
    assert seen == results
    lines = (tmp_path / "r.jsonl").read_text().splitlines()
    assert [json.loads(line)["id"] for line in lines] == ["easy-1", "easy-2", "hard-1"]
    assert json.loads(lines[0])["backend"] == "scripted"


def test_evaluate_resumes_from_the_results_file(tmp_path):
    path = tmp_path / "r.jsonl"
    setting = Setting(0, grammar=False, pipeline=MODEL)
    evaluate(items()[:2], CAFE, ScriptedBackend(["Exists_Coffee", "Active_TubeLight"]), [setting],
             results_file=ResultsFile(path))
    with path.open("a") as handle:
        handle.write('{"setting": "shots=0')  # a torn last line, as a killed run leaves
    backend = ScriptedBackend(["On_Water_Table1"])  # only hard-1 is still to do
    results = evaluate(items(), CAFE, backend, [setting], results_file=ResultsFile(path))
    assert [r.id for r in results] == ["easy-1", "easy-2", "hard-1"]
    assert backend.answers == [] and len(backend.calls) == 1
    assert not results[2].equivalent  # On_Water_Table1 alone is not the goal
    assert len(path.read_text().splitlines()) == 3


def test_results_of_another_backend_are_not_mixed(tmp_path):
    path = tmp_path / "r.jsonl"
    evaluate(items()[:1], CAFE, ScriptedBackend(["Exists_Coffee"]), [Setting(0, grammar=False, pipeline=MODEL)],
             results_file=ResultsFile(path))
    other = ScriptedBackend(["Exists_Coffee"])
    other.name = "replay"
    with pytest.raises(ObteaError, match="holds results of backend scripted"):
        evaluate(items()[:1], CAFE, other, [Setting(0, grammar=False, pipeline=MODEL)], results_file=ResultsFile(path))


def test_a_lazy_backend_resumes_the_results_of_its_loaded_self(tmp_path):
    """Before its model is loaded a lazy backend is named by its kind only."""
    path = tmp_path / "r.jsonl"
    loaded = ScriptedBackend(["Exists_Coffee"])
    loaded.name = "embedded:gemma"
    evaluate(items()[:1], CAFE, loaded, [Setting(0, grammar=False, pipeline=MODEL)], results_file=ResultsFile(path))
    lazy = ScriptedBackend(["Active_TubeLight"])
    lazy.name = "embedded"
    results = evaluate(items()[:2], CAFE, lazy, [Setting(0, grammar=False, pipeline=MODEL)], results_file=ResultsFile(path))
    assert [r.backend for r in results] == ["embedded:gemma", "embedded"]
    other = ScriptedBackend([])
    other.name = "openai:gpt"
    with pytest.raises(ObteaError, match="holds results of backend embedded, embedded:gemma, not openai:gpt"):
        evaluate(items()[:1], CAFE, other, [Setting(0, grammar=False, pipeline=MODEL)], results_file=ResultsFile(path))


def test_a_corrupt_results_file_is_an_error(tmp_path):
    path = tmp_path / "r.jsonl"
    path.write_text("not json\n{}\n")
    with pytest.raises(ObteaError, match=r"r.jsonl:1: not an evaluation result"):
        ResultsFile(path)


def test_setting_keys_and_labels():
    assert Setting(5, retrieve=True).key == "shots=5,retrieve=1,grammar=1,narrow=1,feedback=5"
    assert Setting(5, retrieve=True).label == "5-shot retrieved, grammar, narrowed"
    assert Setting(0, grammar=False).label == "0-shot, no grammar"
    assert Setting(1, pipeline="structure").key.endswith(",feedback=5,pipeline=structure")
    assert Setting(1, pipeline="structure").label == "structure, 1-shot, grammar, narrowed"
    assert Setting(1, narrow=False).label == "1-shot, grammar, all objects"


def test_mixed_fixed_demonstrations_ignore_the_item_difficulty():
    assert Setting(5, mixed=True).key.endswith(",mixed=1") and Setting(5).key.endswith("feedback=5")
    assert Setting(5, mixed=True).label == "5-shot mixed, grammar, narrowed"
    hard = items()[2]
    backend = ScriptedBackend(["On_Water_Table1 & ~Active_AC", "On_Water_Table1 & ~Active_AC"])
    evaluate([hard], CAFE, backend,
             [Setting(1, grammar=False, pipeline=MODEL), Setting(1, grammar=False, mixed=True, pipeline=MODEL)])
    per_difficulty, mixed = (messages[0]["content"] for messages, _ in backend.calls)
    assert "Instruction: Please bring a sandwich or some bread to table three" in per_difficulty
    assert "Instruction: Could you bring a banana over to the reading nook?" in mixed


def test_rows_report_median_and_mean_seconds_per_difficulty():
    timed = [
        ItemResult(**{**result(0, id=f"easy-{i}").__dict__, "seconds": s}) for i, s in enumerate([0.5, 1.0, 4.5])
    ] + [ItemResult(**{**result(0, difficulty="hard", id="hard-1").__dict__, "seconds": 2.0})]
    easy, hard, overall = summarize(timed, [SETTING])
    assert (easy["seconds-median"], easy["seconds-mean"]) == (1.0, 2.0)
    assert (hard["seconds-median"], overall["seconds-median"], overall["seconds-mean"]) == (2.0, 1.5, 2.0)
    table = markdown_table([easy])
    assert table.splitlines()[0].endswith("| s/item median | s/item mean |")
    assert table.splitlines()[2].endswith("| 1.00 | 2.00 |")


def test_results_record_their_demonstrations_and_old_lines_still_load():
    line = result(0).to_json()
    assert line["demonstrations"] == []
    del line["demonstrations"]
    assert ItemResult.from_json(line).demonstrations == ()
    backend = ScriptedBackend(["Exists_Coffee"])
    (scored,) = evaluate(items()[:1], CAFE, backend, [Setting(1, grammar=False, pipeline=MODEL)])
    assert scored.demonstrations == ("demo-easy-1",)


def test_a_recorded_result_for_other_words_is_redone(tmp_path):
    path = tmp_path / "r.jsonl"
    setting = Setting(0, grammar=False, pipeline=MODEL)
    evaluate(items()[:1], CAFE, ScriptedBackend(["Active_AC"]), [setting], results_file=ResultsFile(path))
    edited = [Example("easy-1", "easy", "Please brew some coffee.", "Exists_Coffee")]
    backend = ScriptedBackend(["Exists_Coffee"])
    (redone,) = evaluate(edited, CAFE, backend, [setting], results_file=ResultsFile(path))
    assert redone.equivalent and redone.instruction == "Please brew some coffee." and not backend.answers


def test_the_failures_table_lists_what_was_wrong():
    backend = ScriptedBackend(["Exists_Coffee", "Active_TubeLight", "On_Water_Table1 | Active_AC"])
    results = evaluate(items(), CAFE, backend, [Setting(0, grammar=False, pipeline=MODEL)])
    table = failures_table(results, [Setting(0, grammar=False, pipeline=MODEL)], 5)
    assert table.splitlines()[2:] == [
        "| legacy, 0-shot, no grammar | hard-1 | Bring water to table one and keep the AC off. | "
        "On(Water,Table1) & ~Active(AC) | On(Water,Table1) \\| Active(AC) |"]


def test_asks_and_silent_errors_are_counted():
    right = result(0, equivalent=True, id="easy-1")
    asked = ItemResult(**{**result(0, id="easy-2").__dict__, "goal": "Active(AC)", "asks": True})
    silent = ItemResult(**{**result(0, id="easy-3").__dict__, "goal": "Active(AC)"})
    no_goal = result(None, id="easy-4")
    assert [r.silent_error for r in (right, asked, silent, no_goal)] == [False, False, True, False]
    (row, _overall) = summarize([right, asked, silent, no_goal], [SETTING])
    assert (row["asks"], row["silent-errors"]) == (25.0, 25.0)
    assert "| asks | silent errors |" in markdown_table([row]).splitlines()[0]


def test_the_structure_pipeline_is_scored_without_a_model():
    backend = ScriptedBackend([])  # never asked
    (scored,) = evaluate(items()[:1], CAFE, backend, [Setting(1, pipeline="structure")])
    assert scored.equivalent and scored.first_valid == 0 and backend.calls == []
    assert scored.source == "structure" and scored.confidence is not None and not scored.asks
    again = ItemResult.from_json(json.loads(json.dumps(scored.to_json())))
    assert (again.source, again.confidence, again.asks) == (scored.source, scored.confidence, scored.asks)
