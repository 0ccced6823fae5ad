"""The reference-faithful café and the reference assembly reproduce the paper's café tables."""

from __future__ import annotations

import pytest

from obtea.bench.cafe_bench import CafeSetting, cafe_goals, cafe_jobs, summarize
from obtea.bench.runner import run_jobs
from obtea.domain import ground, load_domain
from obtea.domain.cafe import cafe_task
from obtea.logic import dnf, parse_goal
from obtea.logic.sympy_order import sympy_term_order
from obtea.planning import plan

PREDICATES = ["On", "Exists", "Active", "Low", "Closed", "RobotNear", "Holding", "IsClean"]


@pytest.fixture(scope="module")
def task():
    return ground(load_domain("cafe-reference"))


def _names(task, state):
    return {task.atoms.name(a) for a in state}


def test_the_reference_cafe_has_the_papers_counts_and_contradictory_initial_state(task):
    assert len(task.actions) == 1269
    assert len(task.init) == 1318  # REFERENCE §2: get_start() gives 1318 literals
    init = _names(task, task.init)
    assert {"On(Softdrink,Table1)", "NotOn(Softdrink,Table1)", "Holding(Nothing)", "RobotNear(Bar)"} <= init
    assert not {"Low(ACTemperature)", "NotLow(ACTemperature)"} & init
    groups = [_names(task, g) for g in task.mutex_groups]
    assert len(groups) == 2  # exactly the reference's conflict(): no inferred groups
    assert any("Holding(Nothing)" in g and "Holding(Coffee)" in g for g in groups)
    assert any("RobotNear(Bar)" in g and "RobotNear(Coffee)" in g for g in groups)


def test_the_reference_action_quirks_are_kept(task):
    actions = {a.name: a for a in task.actions}
    pick = actions["PickUp(Coffee)"]
    assert "NotExists(Coffee)" in _names(task, pick.add)
    put = actions["PutDown(Coffee,Table1)"]
    assert "Holding(Nothing)" not in _names(task, put.add)  # the hand is not emptied
    assert _names(task, actions["Make(Coffee)"].add) == {"Exists(Coffee)", "On(Coffee,CoffeeTable)"}
    assert _names(task, actions["Turn(AC,On)"].delete) == {"Off(AC)"}


def test_a_negated_goal_literal_means_the_explicit_negation_atom(task):
    [condition] = task.goal_terms(parse_goal("~Closed_Curtain", PREDICATES))
    assert [task.atoms.literal_text(lit) for lit in condition] == ["NotClosed(Curtain)"]
    result = plan(task, parse_goal("~Closed_Curtain", PREDICATES))
    assert result.cost == 0  # NotClosed(Curtain) holds initially


@pytest.mark.parametrize(("goal", "order"), [
    ("Exists_Water | Exists_Dessert", ["Exists_Dessert", "Exists_Water"]),
    ("Active_AC & ~Low_ACTemperature | ~Closed_Curtain", ["~Closed_Curtain", "Active_AC&~Low_ACTemperature"]),
    ("On_Coffee_Bar & Exists_Water & Active_AC | On_Coffee_Bar & ~Active_AC | Low_ACTemperature",
     ["Low_ACTemperature", "On_Coffee_Bar&~Active_AC", "Active_AC&Exists_Water&On_Coffee_Bar"]),
])
def test_terms_come_in_sympys_printing_order(goal, order):
    terms = sympy_term_order(dnf(parse_goal(goal, PREDICATES)))
    printed = ["&".join(("" if lit.positive else "~") + lit.atom.dataset_name()
                        for lit in sorted(term, key=lambda lit: (not lit.positive, lit.atom.dataset_name())))
               for term in terms]
    assert printed == order


def test_reference_assembly_runs_the_first_term_not_the_cheapest():
    task = cafe_task("paper", domain_name="cafe-reference")
    goal = parse_goal("On_Chips_Table1 | On_Dessert_WindowTable6", PREDICATES)
    # REFERENCE §3.2: the reference executes the Chips term (351) though the Dessert term costs 235
    assert plan(task, goal, assembly="reference").cost == 351
    assert plan(task, goal).cost == 235


def _summary(setting: CafeSetting) -> dict:
    rows = run_jobs(cafe_jobs(setting, cafe_goals()), progress=False, workers=1)
    return {(r["difficulty"], r["algorithm"]): r for r in summarize(rows)}


@pytest.mark.slow
def test_one_list_without_copies_gives_the_reference_costs_with_no_more_ticks():
    summary = _summary(CafeSetting(costs="paper", lists=1, copies=0, domain="cafe-reference", assembly="reference"))
    costs = {key: round(row["cost"], 1) for key, row in summary.items()}
    assert costs == {("easy", "bt-expansion"): 113.1, ("easy", "obtea"): 113.1,
                     ("medium", "bt-expansion"): 160.7, ("medium", "obtea"): 157.4,
                     ("hard", "bt-expansion"): 194.5, ("hard", "obtea"): 192.8}  # REFERENCE §6.2
    reference_ticks = {"easy": 11.5, "medium": 40.5, "hard": 143.7}
    for difficulty, ticks in reference_ticks.items():
        assert summary[(difficulty, "obtea")]["reference_condition_ticks"] <= ticks


@pytest.mark.slow
def test_ten_lists_with_copies_give_the_papers_cost_rows():
    summary = _summary(CafeSetting(costs="paper", lists=10, copies=5, domain="cafe-reference", assembly="reference"))
    costs = {key: round(row["cost"], 1) for key, row in summary.items()}
    assert costs == {("easy", "bt-expansion"): 123.7, ("easy", "obtea"): 67.4,
                     ("medium", "bt-expansion"): 171.1, ("medium", "obtea"): 92.9,
                     ("hard", "bt-expansion"): 204.8, ("hard", "obtea"): 111.7}  # the paper's Table 3
