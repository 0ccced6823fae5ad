"""The random test-set generator reproduces the paper's problems (REFERENCE §4, §6.3)."""

from __future__ import annotations

from statistics import fmean

import pytest

from obtea.bench.measure import measure
from obtea.bench.random_problems import CASES, RandomCase, generate
from obtea.bt import execute
from obtea.planning import plan
from obtea.strips import condition_holds

# Literals / States / Actions means of the first 20 problems of each case, seed 1, as the
# reference generator gives them (REFERENCE §6.3, rounded there to integers).
FIRST_20 = {
    0: (995, 466, 501), 1: (1000, 4208, 2557), 2: (25000, 22446, 12474), 3: (993, 469, 534),
    4: (2981, 469, 499), 5: (4974, 506, 540), 6: (5000, 2494, 1514), 7: (5000, 4332, 2453),
    8: (15000, 13342, 7417), 9: (25000, 22320, 12407),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_first_twenty_problems_have_the_reference_sizes(case):
    figures = [p.figures() for p in generate(CASES[case], 20, seed=1)]
    means = tuple(round(fmean(f[k] for f in figures)) for k in ("literals", "states", "actions"))
    assert means == FIRST_20[case]


def test_thousand_problems_of_case_0_match_the_paper_table_exactly():
    figures = [p.figures() for p in generate(CASES[0], 1000, seed=1)]
    means = tuple(round(fmean(f[k] for f in figures), 3) for k in ("literals", "states", "actions"))
    assert means == (995.443, 475.506, 509.51)


def test_cases_have_the_paper_parameters():
    table = {n: (c.objects, c.cond_predicates, c.action_predicates, c.max_copies) for n, c in CASES.items()}
    assert table == {
        0: (100, 10, 10, 0), 1: (100, 10, 50, 0), 2: (500, 50, 50, 0), 3: (100, 10, 10, 5),
        4: (100, 30, 10, 5), 5: (100, 50, 10, 5), 6: (100, 50, 30, 5), 7: (100, 50, 50, 5),
        8: (300, 50, 50, 5), 9: (500, 50, 50, 5),
    }


def test_a_shorter_run_is_a_prefix_of_a_longer_one():
    short = list(generate(CASES[3], 4, seed=7))
    long = list(generate(CASES[3], 9, seed=7))
    assert short == long[:4]
    assert list(generate(CASES[3], 4, seed=8)) != short


def test_task_has_the_counted_actions_and_the_main_path_reaches_the_goal():
    for problem in generate(CASES[3], 10, seed=1):
        task = problem.to_task()
        assert len(task.actions) == problem.action_count
        assert len({a.name for a in task.actions}) == len(task.actions)
        names = {a.name: a for a in task.actions}
        state = task.init
        visited = [state]
        for number in range(1, 11):
            action = names[f"a{number}(o{problem.task_object})"]
            assert action.applicable(state)
            state = action.apply(state)
            visited.append(state)
        goal = task.goal_terms()[0] if problem.goal else frozenset()
        assert any(condition_holds(goal, s) for s in visited)


def test_copies_are_parallel_actions_on_the_task_object_with_own_costs():
    problem = next(p for p in generate(CASES[3], 20, seed=1) if p.copies)
    task = problem.to_task()
    copy = problem.copies[0]
    original = next(a for a in task.actions if a.name == f"a{copy.number}(o{problem.task_object})")
    duplicate = next(a for a in task.actions if a.name == f"a{copy.number}_copy{copy.copy}(o{problem.task_object})")
    assert (duplicate.pre, duplicate.add, duplicate.delete) == (original.pre, original.add, original.delete)
    assert duplicate.cost == copy.cost and 1 <= copy.cost <= 100


@pytest.mark.slow
def test_obtea_costs_are_the_reference_optimum_and_never_above_the_baseline():
    # REFERENCE §6.3: first 20 problems, OBTEA mean cost 49.2 (case 0) and 26.0 (case 3);
    # BT Expansion 55.7 and 72.3.
    for case, expected in ((0, (49.2, 55.7)), (3, (26.0, 72.3))):
        costs = {"obtea": [], "bt-expansion": []}
        for problem in generate(CASES[case], 20, seed=1):
            task = problem.to_task()
            for algorithm in costs:
                row = measure(task, problem.goal_formula(), algorithm, compaction_depth=500)
                assert row["reached"]
                costs[algorithm].append(row["cost"])
        assert all(o <= b for o, b in zip(costs["obtea"], costs["bt-expansion"]))
        assert (round(fmean(costs["obtea"]), 1), round(fmean(costs["bt-expansion"]), 1)) == expected


def test_an_empty_goal_holds_at_once():
    problem = next(p for p in generate(CASES[0], 200, seed=1) if not p.goal)
    assert problem.goal_formula() is None
    row = measure(problem.to_task(), None, "obtea")
    assert row["reached"] and row["cost"] == 0 and row["reference_condition_ticks"] == 0


def test_compaction_saves_checks_without_changing_the_plan():
    # the NC column compares the same plan executed by the uncompacted tree
    saved = 0
    for problem in generate(CASES[5], 5, seed=1):
        task = problem.to_task()
        result = plan(task, algorithm="obtea", compaction_depth=500)
        compacted, plain = execute(result.tree, task.init), execute(result.uncompacted, task.init)
        assert compacted.metrics.actions == plain.metrics.actions
        assert compacted.metrics.reference_condition_ticks <= plain.metrics.reference_condition_ticks
        saved += plain.metrics.reference_condition_ticks - compacted.metrics.reference_condition_ticks
    assert saved > 0


def test_bad_parameters_are_refused():
    with pytest.raises(ValueError):
        RandomCase(1, 10, 0, 0)
    with pytest.raises(ValueError):
        RandomCase(10, 0, 0, 0)
