"""BehaviorTree.CPP v4 export: structure, naming rules, and execution in BehaviorTree.CPP itself."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from export_helpers import (
    btcpp_problems,
    coffee_task,
    coffee_tree,
    planned_trees,
    random_tasks,
    random_trees,
    run_flat_btcpp,
)
from obtea.bt import ActionNode, Condition, Fallback, Inverter, Sequence, execute
from obtea.bt.export.btcpp import guarded_tree, to_btcpp_xml
from obtea.domain.model import ActionSchema, Domain, Parameter, Predicate
from obtea.strips import Action, AtomTable, Task
from optional import needs_behaviortreepy


def leaves(xml_text: str) -> list[ET.Element]:
    """The leaves of the plain form, in every tree of the file."""
    return [e for t in ET.fromstring(xml_text).findall("BehaviorTree") for e in t.iter() if e.tag in ("Condition", "Action")]


def plain(tree, task, domain=None, **options) -> str:
    """The plain form inlined into MainTree: the leaf naming without the contract's wrapping."""
    return to_btcpp_xml(tree, task, domain, plain=True, subtrees=False, **options)


def test_ports_form_declares_every_node_type_with_its_ports():
    task = coffee_task()
    xml_text = plain(coffee_tree(task), task)
    assert btcpp_problems(xml_text) == []
    on = next(e for e in leaves(xml_text) if e.get("name") == "On(Coffee,Table1)")
    assert on.attrib == {"ID": "On", "arg0": "Coffee", "arg1": "Table1", "name": "On(Coffee,Table1)"}
    model = {e.get("ID"): (e.tag, [p.get("name") for p in e]) for e in ET.fromstring(xml_text).find("TreeNodesModel")}
    assert model["On"] == ("Condition", ["arg0", "arg1"])
    assert model["PutDown"] == ("Action", ["arg0", "arg1"])
    assert model["MakeCoffee"] == ("Action", [])


def test_conjunctions_become_sequences_and_negations_inverters():
    task = coffee_task()
    cond = Condition([task.parse_literal("HandEmpty"), task.parse_literal("~Exists(Coffee)")])
    root = ET.fromstring(plain(Fallback([cond]), task)).find("BehaviorTree")[0]
    conjunction = root[0]
    assert conjunction.tag == "Sequence" and conjunction.get("name") == "HandEmpty & ~Exists(Coffee)"
    assert [child.tag for child in conjunction] == ["Condition", "Inverter"]
    assert conjunction[1][0].attrib == {"ID": "Exists", "arg0": "Coffee", "name": "Exists(Coffee)"}


def test_port_names_come_from_the_domain():
    task = coffee_task()
    domain = Domain(
        "cafe",
        predicates={
            "On": Predicate("On", (Parameter("?obj", "item"), Parameter("place", "place"))),
            "Holding": Predicate("Holding", (Parameter("?1st"),)),
            "RobotNear": Predicate("RobotNear", (Parameter("?ID"),)),
        },
        actions=[ActionSchema("PutDown", (Parameter("obj"), Parameter("name")))],
    )
    xml_text = plain(coffee_tree(task), task, domain)
    assert btcpp_problems(xml_text) == []
    by_name = {e.get("name"): e.attrib for e in leaves(xml_text)}
    assert by_name["On(Coffee,Table1)"] == {"ID": "On", "obj": "Coffee", "place": "Table1", "name": "On(Coffee,Table1)"}
    # `name` is reserved in BehaviorTree.CPP, so that parameter's port is renamed
    assert by_name["PutDown(Coffee,Table1)"]["obj"] == "Coffee"
    assert by_name["PutDown(Coffee,Table1)"]["name_arg"] == "Table1"
    # a port may not start with a digit nor be a reserved attribute
    assert by_name["Holding(Coffee)"]["arg_1st"] == "Coffee"
    assert by_name["RobotNear(Table1)"]["ID_arg"] == "Table1"
    # predicates the domain does not declare fall back to argN
    assert by_name["Exists(Coffee)"]["arg0"] == "Coffee"


def awkward_task() -> Task:
    """Names that collide with built-ins, with each other, or hold forbidden characters."""
    table = AtomTable(["Sequence(a)", "On(x.1,y-2)", "On(z)", "Open(Door)", "Ready"])
    actions = [
        Action("Open(Door)", [], [3], []),
        Action("MoveTo(Bar)0", [], [4], []),
        Action("MoveTo(Bar)1", [], [4], [], cost=2),
        Action("Sequence", [], [0], []),
        Action("Do it now", [], [1], []),
    ]
    return Task(table, actions, frozenset())


def awkward_tree(task: Task):
    conditions = [Condition([2 * atom]) for atom in range(len(task.atoms))]
    return Fallback([*conditions, Inverter(Condition([1])), Sequence([ActionNode(a) for a in task.actions])])


@pytest.mark.parametrize("flat", [False, True])
def test_awkward_names_are_made_valid_and_distinct(flat):
    task = awkward_task()
    xml_text = plain(awkward_tree(task), task, flat=flat)
    assert btcpp_problems(xml_text) == []
    ids = {e.get("name"): e.get("ID") for e in leaves(xml_text)}
    assert ids["Sequence(a)"] != "Sequence" and ids["Sequence"] != "Sequence"  # built-in IDs
    model = {e.get("ID"): e.tag for e in ET.fromstring(xml_text).find("TreeNodesModel")}
    action_ids = [e.get("ID") for e in leaves(xml_text) if e.tag == "Action"]
    condition_ids = {e.get("ID") for e in leaves(xml_text) if e.tag == "Condition"}
    assert not condition_ids & set(action_ids), "a condition and an action share an ID"
    assert all(model[i] == "Action" for i in action_ids)
    if flat:
        assert len(set(action_ids)) == len(task.actions)  # MoveTo(Bar)0 and MoveTo(Bar)1 differ
        assert ids["On(x.1,y-2)"] == "On_x_1_y_2"
    else:
        moves = [e for e in leaves(xml_text) if e.get("name", "").startswith("MoveTo")]
        assert [e.attrib for e in moves] == [
            {"ID": "MoveTo", "arg0": "Bar", "name": "MoveTo(Bar)0"},
            {"ID": "MoveTo", "arg0": "Bar", "name": "MoveTo(Bar)1"},
        ]
        on_ids = {ids["On(x.1,y-2)"], ids["On(z)"]}
        assert len(on_ids) == 2, "On/2 and On/1 need different node types"


def test_contract_form_guards_the_goal_and_keeps_actions_running():
    task = coffee_task()
    xml_text = to_btcpp_xml(coffee_tree(task), task, subtrees=False)
    assert btcpp_problems(xml_text) == []
    main = ET.fromstring(xml_text).find("BehaviorTree")
    guard = main[0]
    assert guard.tag == "ReactiveFallback" and [c.tag for c in guard] == ["ReactiveFallback", "ForceFailure"]
    assert [c.get("name") for c in guard[0]] == ["On(Coffee,Table1)", "On(Tea,Table1)"]  # the goal's DNF
    tags = [e.tag for e in main.iter()]
    assert {"ReactiveFallback", "ReactiveSequence"} <= set(tags)
    assert not {"Fallback", "Condition", "Action"} & set(tags)
    actions = [e for e in main.iter() if e.get("name") in {a.name for a in task.actions}]
    parents = {child: parent for parent in main.iter() for child in parent}
    assert actions and all(parents[a].tag == "KeepRunningUntilFailure" for a in actions)


def test_one_subtree_per_dnf_alternative():
    from obtea.logic import parse_goal
    from obtea.planning import plan

    task = coffee_task()
    result = plan(task, parse_goal("On(Coffee,Table1) | On(Tea,Table1)"))
    task.goal = parse_goal("On(Coffee,Table1) | On(Tea,Table1)")
    for plain_form in (False, True):
        xml_text = to_btcpp_xml(result.tree, task, plain=plain_form)
        assert btcpp_problems(xml_text) == []
        root = ET.fromstring(xml_text)
        trees = [t.get("ID") for t in root.findall("BehaviorTree")]
        assert trees == ["MainTree", *([] if plain_form else ["Goal"]), "Alternative1", "Alternative2"]
        references = {e.get("ID"): e.get("name") for e in root.find("BehaviorTree").iter("SubTree")}
        assert references["Alternative1"] in {"On(Coffee,Table1)", "On(Tea,Table1)"}
        assert {references["Alternative1"], references["Alternative2"]} == {"On(Coffee,Table1)", "On(Tea,Table1)"}
        model = {e.get("ID") for e in root.find("TreeNodesModel") if e.tag == "SubTree"}
        assert model == set(trees) - {"MainTree"}


#: Every BehaviorTree.CPP form ``obtea export`` writes: (flat, plain, subtrees).
FORMS = [(flat, plain_form, subtrees) for flat in (False, True) for plain_form in (False, True)
         for subtrees in (True, False)]


@pytest.mark.parametrize(("flat", "plain_form", "subtrees"), FORMS)
@pytest.mark.parametrize("goal", ["On(Coffee,Table2)", "On(Coffee,Table1) | On(Water,Table2)"])
def test_every_subtree_instance_has_its_own_path(goal, flat, plain_form, subtrees):
    """BehaviorTree.CPP 4.8.4+ refuses two sub-tree instances with the same path; a one-term
    goal used to name both its ``Goal`` and its ``Alternative1`` instance after that term."""
    from obtea.bt.runlog import runtime_xml
    from obtea.domain.cafe import cafe_task, load_cafe_domain
    from obtea.planning import plan

    task = cafe_task(goal=goal)
    xml_text = to_btcpp_xml(plan(task).tree, task, load_cafe_domain(), flat=flat, plain=plain_form, subtrees=subtrees)
    assert btcpp_problems(xml_text) == []
    document, _root = runtime_xml(xml_text)
    paths = [tree.get("_fullpath") for tree in document.findall("BehaviorTree")]
    assert len(paths) == len(set(paths))
    if subtrees:
        assert len(paths) > 1


def test_subtree_names_stay_readable():
    from obtea.domain.cafe import cafe_task
    from obtea.planning import plan

    task = cafe_task(goal="On(Coffee,Table2)")
    root = ET.fromstring(to_btcpp_xml(plan(task).tree, task))
    names = {e.get("ID"): e.get("name") for e in root.find("BehaviorTree").iter("SubTree")}
    assert names == {"Goal": "goal: On(Coffee,Table2)", "Alternative1": "On(Coffee,Table2)"}


def test_a_repeated_subtree_name_is_numbered():
    """Two large sub-goal branches after the same condition, under one parent, get distinct names."""
    task = coffee_task()
    big = coffee_tree(task)
    branch = Sequence([Condition([task.parse_literal("HandEmpty")]), big, big])
    xml_text = to_btcpp_xml(Fallback([branch, branch]), task, plain=True)
    assert btcpp_problems(xml_text) == []
    names = [e.get("name") for t in ET.fromstring(xml_text).findall("BehaviorTree") for e in t.iter("SubTree")]
    assert names.count("HandEmpty") == 1 and "HandEmpty #2" in names


def test_empty_composites_and_conditions_become_builtin_leaves():
    task = coffee_task()
    xml_text = plain(Sequence([Fallback([]), Sequence([]), Condition([])]), task)
    tags = [e.tag for e in ET.fromstring(xml_text).find("BehaviorTree")[0]]
    assert tags == ["AlwaysFailure", "AlwaysSuccess", "AlwaysSuccess"]


# --- execution in BehaviorTree.CPP -----------------------------------------------------------



@needs_behaviortreepy
@pytest.mark.parametrize("plain_form", [False, True])
def test_btcpp_runs_the_coffee_tree_like_obtea(plain_form):
    task = coffee_task()
    tree = coffee_tree(task)
    expected = execute(tree, task.init)
    assert expected.reached
    run = run_flat_btcpp(to_btcpp_xml(tree, task, flat=True, plain=plain_form), task, halt=plain_form)
    assert run.status == "SUCCESS"
    assert run.actions == expected.metrics.actions
    assert run.cost == expected.metrics.cost
    assert run.steps == expected.metrics.steps
    if plain_form:  # the contract's goal guard checks the goal once more per tick
        assert run.condition_leaf_ticks == expected.metrics.literal_checks


@pytest.mark.slow
@needs_behaviortreepy
@settings(max_examples=60, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data(), plain_form=st.booleans())
def test_btcpp_agrees_with_obtea_on_random_trees(data, plain_form):
    """Without a goal there is no guard: both forms tick exactly as obtea's runtime."""
    task = data.draw(random_tasks())
    tree = data.draw(random_trees(task))
    expected = execute(tree, task.init, step_limit=30)
    xml_text = to_btcpp_xml(tree, task, flat=True, plain=plain_form)
    run = run_flat_btcpp(xml_text, task, halt=plain_form, step_limit=30)
    assert run.actions == expected.metrics.actions
    assert run.condition_leaf_ticks == expected.metrics.literal_checks
    assert run.status == expected.status.name


@needs_behaviortreepy
@pytest.mark.parametrize("plain_form", [False, True])
def test_btcpp_runs_planned_trees_like_obtea(plain_form):
    cases = 0
    for task, tree, state in planned_trees(range(25)):
        start = Task(task.atoms, task.actions, state, task.goal)
        if not plain_form:  # the goal guard, in obtea's terms
            tree = guarded_tree(tree, start)
        expected = execute(tree, state, step_limit=50)
        xml_text = to_btcpp_xml(tree, start, flat=True, plain=plain_form)
        run = run_flat_btcpp(xml_text, start, halt=plain_form, step_limit=50)
        assert (run.status, run.actions, run.cost) == (expected.status.name, expected.metrics.actions, expected.metrics.cost)
        if plain_form:
            assert run.condition_leaf_ticks == expected.metrics.literal_checks
        assert btcpp_problems(to_btcpp_xml(tree, task)) == []
        cases += 1
    assert cases >= 40


@needs_behaviortreepy
def test_the_structural_check_catches_undeclared_ids_and_port_mismatches():
    task = coffee_task()
    good = plain(coffee_tree(task), task)
    root = ET.fromstring(good)
    model = root.find("TreeNodesModel")
    model.remove(next(e for e in model if e.get("ID") == "MakeCoffee"))
    next(e for e in model if e.get("ID") == "On").remove(next(iter(next(e for e in model if e.get("ID") == "On"))))
    problems = btcpp_problems(ET.tostring(root, encoding="unicode"))
    assert "leaf 'MakeCoffee' is not declared in TreeNodesModel" in problems
    assert any(p.startswith("leaf 'On' uses ports ['arg0', 'arg1'], declared ['arg1']") for p in problems)
