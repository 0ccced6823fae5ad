"""The café domain: the paper's counts, the fixes of the reference's bugs, the costs."""

from __future__ import annotations

import pytest

from obtea.domain import ground_with_report
from obtea.domain.cafe import HUMAN_COSTS, cafe_task, load_cafe_domain, paper_cost_tasks
from obtea.errors import DomainError


@pytest.fixture(scope="module")
def grounded():
    return ground_with_report(load_cafe_domain())


@pytest.fixture(scope="module")
def task(grounded):
    return grounded[0]


def action(task, name):
    return next(a for a in task.actions if a.name == name)


def names(task, atoms):
    return sorted(task.atoms.name(a) for a in atoms)


def test_objects_and_predicate_domains_are_the_papers():
    domain = load_cafe_domain()
    assert len(domain.objects_of_type("item")) == 56
    assert len(domain.objects_of_type("place")) == 20
    assert domain.objects_of_type("makable") == ["Coffee", "Water", "Dessert"]
    sizes = {name: [len(d) for d in domain.parameter_domains(name)] for name in domain.fluent_predicates()}
    assert sizes == {"RobotNear": [77], "On": [56, 20], "Holding": [57], "Exists": [56], "IsClean": [3],
                     "Active": [3], "Closed": [1], "Low": [1]}
    assert domain.goal_domains("Exists") == [["Coffee", "Water", "Dessert"]]
    assert domain.goal_domains("IsClean") == [["Table1", "Floor", "Chairs"]]
    assert domain.static_predicates() == ["MadeAt"]


def test_grounding_gives_1318_literals_and_1269_actions(grounded):
    task, report = grounded
    assert (report.literals, report.actions) == (1318, 1269)
    assert report.literals_by_predicate == {"RobotNear": 77, "On": 1120, "Holding": 57, "Exists": 56,
                                            "IsClean": 3, "Active": 3, "Closed": 1, "Low": 1}
    families = {}
    for a in task.actions:
        families[a.name.partition("(")[0]] = families.get(a.name.partition("(")[0], 0) + 1
    assert families == {"Make": 3, "MoveTo": 76, "PickUp": 56, "PutDown": 1121, "Clean": 3, "Turn": 10}


def test_human_costs(task):
    assert HUMAN_COSTS["PutDown"] == 100
    expected = {"Make(Coffee)": 2, "MoveTo(Bar)": 10, "MoveTo(Coffee)": 10, "PickUp(Coffee)": 2,
                "PutDown(Coffee,Table1)": 100, "PutDown(Anything,Anywhere)": 0, "Clean(Floor)": 1,
                "Turn(AC,On)": 1, "Turn(ACTemperature,Down)": 1, "Turn(Curtain,Off)": 1}
    assert {n: action(task, n).cost for n in expected} == expected


def test_fix_turn_on_deletes_nothing_and_makes_the_appliance_active(task):
    on = action(task, "Turn(AC,On)")
    assert names(task, on.add) == ["Active(AC)"] and not on.delete
    assert task.condition_text(on.pre) == ["~Active(AC)", "Holding(Nothing)"]
    assert names(task, action(task, "Turn(AC,Off)").delete) == ["Active(AC)"]


def test_fix_make_puts_coffee_and_water_on_their_stations(task):
    assert "On(Coffee,CoffeeStation)" in names(task, action(task, "Make(Coffee)").add)
    assert "On(Water,WaterStation)" in names(task, action(task, "Make(Water)").add)
    assert "On(Dessert,Bar)" in names(task, action(task, "Make(Dessert)").add)
    assert all("CoffeeTable" not in n and "WaterTable" not in n for n in task.atoms.names())


def test_fix_pick_up_keeps_the_object_existing_and_put_down_empties_the_hand(task):
    pick = action(task, "PickUp(Coffee)")
    assert names(task, pick.add) == ["Holding(Coffee)"]
    assert "Exists(Coffee)" not in names(task, pick.delete)
    assert "Holding(Nothing)" in names(task, pick.delete) and "On(Coffee,Bar)" in names(task, pick.delete)
    put = action(task, "PutDown(Coffee,Table1)")
    assert names(task, put.add) == ["Holding(Nothing)", "On(Coffee,Table1)"]
    assert "Holding(Coffee)" in names(task, put.delete) and "On(Coffee,Bar)" in names(task, put.delete)


def test_fix_the_initial_state_is_consistent(task):
    state = names(task, task.init)
    on = [n for n in state if n.startswith("On(")]
    assert "On(Softdrink,Table1)" in on and "On(VacuumCup,Table2)" in on
    placed = [n[3:].split(",")[0] for n in on]
    assert len(placed) == len(set(placed)) == 53  # every existing item on exactly one place
    assert [n for n in state if n.startswith("RobotNear")] == ["RobotNear(Bar)"]
    assert [n for n in state if n.startswith("Holding")] == ["Holding(Nothing)"]
    assert "Exists(Coffee)" not in state and "Exists(Apple)" in state
    assert [n for n in state if n.startswith("Active")] == ["Active(TubeLight)"]
    assert not [n for n in state if n.startswith(("Low", "Closed", "IsClean"))]


def test_synonyms_name_cafe_objects():
    domain = load_cafe_domain()
    assert domain.synonyms["air conditioner"] == "AC"
    assert domain.synonyms["crisps"] == domain.synonyms["fries"] == "Chips"
    assert domain.synonyms["yoghurt"] == "Yogurt"
    assert domain.synonyms["downlight"] == domain.synonyms["tube light"] == "TubeLight"
    assert domain.synonyms["hall light"] == "HallLight"
    assert domain.synonyms["table one"] == domain.synonyms["first table"] == "Table1"
    assert all(phrase == phrase.lower() for phrase in domain.synonyms)


@pytest.mark.slow
def test_the_paper_protocol_draws_the_papers_action_lists():
    tasks = paper_cost_tasks(seed=1, lists=10, multiple_num=5)
    # the sizes of the paper's ten Table-3 action lists (seed 1, alphabetical families)
    assert [len(t.actions) for t in tasks] == [1426, 1631, 3939, 1679, 4746, 2794, 1713, 5149, 2739, 3991]
    first = tasks[0].actions
    assert [a.name for a in first] == sorted(a.name for a in first)
    assert first[0].name == "Clean(Chairs)0" and all(1 <= a.cost <= 100 for a in first)
    again = paper_cost_tasks(seed=1, lists=1, multiple_num=5)[0]
    assert [(a.name, a.cost) for a in again.actions] == [(a.name, a.cost) for a in first]
    other = paper_cost_tasks(seed=2, lists=1, multiple_num=5)[0]
    assert [(a.name, a.cost) for a in other.actions] != [(a.name, a.cost) for a in first]


def test_without_copies_every_action_appears_once_with_index_zero():
    (task,) = paper_cost_tasks(seed=1, lists=1, multiple_num=0)
    assert len(task.actions) == 1269 and all(a.name.endswith(")0") for a in task.actions)
    assert task.mutex_groups  # copies keep the groups of the grounded task


def test_cafe_task_validates_its_goal_and_cost_set():
    task = cafe_task(goal="On_Coffee_Table1")
    assert str(task.goal) == "On(Coffee,Table1)"
    paper = cafe_task("paper", goal="Active_AC", multiple_num=5)
    assert len(paper.actions) == 1426
    with pytest.raises(DomainError, match="unknown café cost set"):
        cafe_task("random")


def test_a_static_goal_atom_that_holds_is_true_initially():
    task = cafe_task(goal="MadeAt(Coffee,CoffeeStation) & Active_AC")
    assert task.atoms.id("MadeAt(Coffee,CoffeeStation)") in task.init
    assert task.atoms.id("MadeAt(Coffee,Bar)") is None
