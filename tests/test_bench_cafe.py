"""The café benchmark and the compaction benchmark (reduced configurations)."""

from __future__ import annotations

import pytest

from obtea.bench.cafe_bench import CafeJob, CafeSetting, cafe_goals, cafe_jobs, goal_formula, summarize
from obtea.bench.compaction_bench import CompactionJob, recompacted
from obtea.bench.report import mean_of_means
from obtea.bench.runner import run_jobs
from obtea.bt import execute
from obtea.domain.cafe import cafe_task
from obtea.errors import ObteaError
from obtea.planning import plan


def test_the_benchmark_uses_the_hundred_dataset_goals():
    goals = cafe_goals()
    assert [sum(g.difficulty == d for g in goals) for d in ("easy", "medium", "hard")] == [30, 30, 40]
    assert goals[0].goal == "Exists_Coffee"
    assert cafe_goals(("hard",), limit=2)[1].id == "hard-2"


def test_paper_costs_without_copies_give_the_reference_plans():
    # REFERENCE §6.2 (one list, seed 1, no copies): executed cost of both planners
    setting = CafeSetting(costs="paper", lists=1, copies=0)
    expected = {"easy-1": 27.0, "easy-3": 316.0, "easy-5": 7.0}  # Exists_Coffee, On_Water_Table1, Active_AC
    examples = [g for g in cafe_goals(("easy",)) if g.id in expected]
    rows = run_jobs(cafe_jobs(setting, examples), progress=False)
    assert {(r["goal_id"], r["algorithm"]): r["cost"] for r in rows} == {
        (goal, algorithm): cost for goal, cost in expected.items() for algorithm in ("obtea", "bt-expansion")
    }


@pytest.mark.slow
def test_obtea_never_pays_more_than_the_baseline_and_both_reach_every_goal():
    setting = CafeSetting(costs="human")
    examples = cafe_goals(("medium", "hard"), limit=4)
    rows = run_jobs(cafe_jobs(setting, examples), progress=False, workers=2)
    assert len(rows) == 2 * len(examples)
    assert all(r["reached"] for r in rows)
    by_goal = {(r["goal_id"], r["algorithm"]): r for r in rows}
    for example in examples:
        assert by_goal[example.id, "obtea"]["cost"] <= by_goal[example.id, "bt-expansion"]["cost"]
    summary = summarize(rows)
    assert [(s["difficulty"], s["algorithm"]) for s in summary] == [
        ("medium", "bt-expansion"), ("medium", "obtea"), ("hard", "bt-expansion"), ("hard", "obtea")]
    assert all(s["goals"] == 4 and s["lists"] == 1 for s in summary)


def test_averages_are_per_list_means_then_the_mean_over_lists():
    rows = [{"list": 0, "cost": 10.0}, {"list": 0, "cost": 20.0}, {"list": 0, "cost": 30.0},
            {"list": 1, "cost": 100.0}]
    assert mean_of_means(rows, "cost", by="list") == pytest.approx((20.0 + 100.0) / 2)


def test_a_human_cost_run_has_one_list_whatever_lists_says():
    setting = CafeSetting(costs="human", lists=10)
    assert setting.list_count == 1
    assert len(list(cafe_jobs(setting, cafe_goals(("easy",), limit=3)))) == 3


def test_bad_settings_are_refused():
    with pytest.raises(ObteaError, match="cost setting"):
        CafeSetting(costs="cheap")
    with pytest.raises(ObteaError, match="--lists"):
        CafeSetting(lists=0)


def test_job_rows_name_goal_list_and_algorithm():
    example = cafe_goals(("easy",), limit=1)[0]
    rows = CafeJob(CafeSetting(costs="human"), 0, example).run()
    assert [(r["goal_id"], r["list"], r["difficulty"], r["algorithm"]) for r in rows] == [
        ("easy-1", 0, "easy", "obtea"), ("easy-1", 0, "easy", "bt-expansion")]
    assert rows[0]["actions"] == 1269


@pytest.mark.parametrize("goal_id", ["medium-1", "hard-1", "hard-3"])
def test_recompacting_gives_the_tree_the_planner_builds_at_that_depth(goal_id):
    example = next(g for g in cafe_goals() if g.id == goal_id)
    task = cafe_task("human")
    goal = goal_formula(example)
    once = plan(task, goal, compaction_depth=0)
    for depth in (0, 1, 3, 500):
        direct = execute(plan(task, goal, compaction_depth=depth).tree, task.init).metrics
        again = execute(recompacted(once, depth), task.init).metrics
        assert again.as_dict() == direct.as_dict()


def test_compaction_changes_the_checking_work_not_the_plan():
    example = next(g for g in cafe_goals() if g.id == "hard-1")
    rows = CompactionJob(CafeSetting(costs="human"), 0, example, max_depth=5).run()
    assert [r["depth"] for r in rows] == list(range(6))
    assert len({r["cost"] for r in rows}) == 1 and all(r["reached"] for r in rows)
    assert rows[-1]["reference_condition_ticks"] < rows[0]["reference_condition_ticks"]
