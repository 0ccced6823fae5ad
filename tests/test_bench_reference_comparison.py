"""``benchmarks/reference_bt_expansion.py`` and ``benchmarks/redundant_checks.py``: the per-goal
comparisons with the paper's code that docs/BENCHMARKS.md states."""

from __future__ import annotations

import importlib.util
import sys

import pytest

from conftest import ROOT
from obtea.bt import execute
from obtea.logic import dnf
from obtea.logic.sympy_order import sympy_term_order
from obtea.planning import plan


def _script(name: str):
    spec = importlib.util.spec_from_file_location(name, ROOT / "benchmarks" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # dataclasses look their module up while it loads
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def reference():
    yield _script("reference_bt_expansion")
    sys.modules.pop("reference_bt_expansion", None)


@pytest.fixture(scope="module")
def reference_obtea():
    yield _script("reference_obtea")
    sys.modules.pop("reference_obtea", None)


@pytest.fixture(scope="module")
def redundant():
    yield _script("redundant_checks")
    sys.modules.pop("redundant_checks", None)


def _goal(cafe_goals, goal_id):
    return next(e for e in cafe_goals() if e.id == goal_id)


def _reference_run(reference, goal_id, fresh_terms=False):
    task = reference.cafe_task_for(reference.SETTING, 0)
    formula = reference.goal_formula(_goal(reference.cafe_goals, goal_id))
    terms = task.conditions(sympy_term_order(dnf(formula)))
    return execute(reference.reference_tree(task, terms, fresh_terms), task.init, 500).metrics


@pytest.mark.parametrize(("goal_id", "cost", "ticks"), [
    ("easy-1", 27, 4), ("easy-3", 316, 108), ("medium-1", 61, 4), ("medium-5", 328, 33), ("hard-4", 0, 1),
])
def test_the_re_created_bt_expansion_gives_the_paper_codes_figures(reference, goal_id, cost, ticks):
    # REFERENCE §6.2: the paper's code's BT Expansion on these goals, one list without copies
    metrics = _reference_run(reference, goal_id)
    assert (metrics.cost, metrics.reference_condition_ticks) == (cost, ticks)


@pytest.mark.slow
def test_the_outlier_comes_from_the_state_shared_across_terms(reference):
    shared, fresh = _reference_run(reference, "hard-38"), _reference_run(reference, "hard-38", fresh_terms=True)
    assert (shared.reference_condition_ticks, fresh.reference_condition_ticks) == (60, 770)
    assert shared.actions == fresh.actions == ["MoveTo(Milk)0", "PickUp(Milk)0", "MoveTo(Bar2)0", "PutDown(Milk,Bar2)0"]


def test_dropping_a_branch_before_one_of_the_same_action_keeps_the_plan_and_saves_a_check(redundant):
    task = redundant.cafe_task_for(redundant.CafeSetting(costs="paper", lists=1, copies=0, domain="cafe-reference",
                                                         assembly="reference"), 0)
    tree = plan(task, redundant.goal_formula(_goal(redundant.cafe_goals, "easy-3")), assembly="reference").tree
    before = execute(tree, task.init, 500).metrics
    after = execute(redundant.without_redundant_branches(tree), task.init, 500).metrics
    assert after.actions == before.actions
    assert (before.reference_condition_ticks, after.reference_condition_ticks) == (28, 27)


@pytest.mark.parametrize(("goal_id", "cost", "ticks"), [
    ("easy-1", 27, 4), ("easy-3", 316, 26), ("medium-1", 61, 4), ("hard-4", 0, 1),
])
def test_the_re_created_obtea_gives_the_paper_codes_figures(reference_obtea, goal_id, cost, ticks):
    # REFERENCE §6.2: the paper's code's OBTEA on these goals, one list without copies
    setting = reference_obtea.CafeSetting(costs="paper", lists=1, copies=0, domain="cafe-reference",
                                          assembly="reference")
    task = reference_obtea.cafe_task_for(setting, 0)
    formula = reference_obtea.goal_formula(_goal(reference_obtea.cafe_goals, goal_id))
    terms = task.conditions(sympy_term_order(dnf(formula)))
    metrics = execute(reference_obtea.reference_tree(task, terms), task.init, 500).metrics
    assert (metrics.cost, metrics.reference_condition_ticks) == (cost, ticks)
