"""Exports of planned café trees: BehaviorTree.CPP and py_trees run them exactly like obtea."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from conftest import cafe_goal_texts
from export_helpers import btcpp_problems, run_flat_btcpp
from obtea.bt import ActionNode, Sequence, execute
from obtea.bt.export.btcpp import to_btcpp_xml
from obtea.bt.export.pytrees import build_tree, run
from obtea.domain.cafe import cafe_task, load_cafe_domain
from obtea.domain.model import ActionSchema, Domain, Parameter
from obtea.planning import plan
from obtea.strips import Action, AtomTable, Task
from optional import needs_behaviortreepy

# Every fifth goal of the dataset: easy, medium and hard ones, with disjunctions and negations.
GOALS = cafe_goal_texts()[::5]


@pytest.fixture(scope="module")
def domain() -> Domain:
    return load_cafe_domain()


@needs_behaviortreepy
@pytest.mark.slow
@pytest.mark.parametrize("goal", GOALS)
def test_cafe_trees_run_the_same_in_btcpp_and_py_trees(goal, domain):
    task = cafe_task(goal=goal)
    result = plan(task)
    expected = execute(result.tree, task.init)
    assert expected.reached and expected.metrics.actions == result.plan

    xml_text = to_btcpp_xml(result.tree, task, domain)
    assert btcpp_problems(xml_text) == []
    for plain in (False, True):
        flat = to_btcpp_xml(result.tree, task, domain, flat=True, plain=plain)
        got = run_flat_btcpp(flat, task, halt=plain)
        assert (got.status, got.actions, got.cost) == ("SUCCESS", result.plan, result.cost)
        if plain:  # the contract's goal guard checks the goal once more per tick
            assert got.condition_leaf_ticks == expected.metrics.literal_checks

    tree, world = build_tree(result.tree, task)
    assert run(tree, world).metrics == expected.metrics  # actions, cost, condition ticks, checks


def test_cafe_ports_are_named_after_the_domain_parameters(domain):
    task = cafe_task(goal="On(Coffee,Table1)")
    xml_text = to_btcpp_xml(plan(task).tree, task, domain)
    model = {e.get("ID"): [p.get("name") for p in e] for e in ET.fromstring(xml_text).find("TreeNodesModel")}
    on = domain.predicates["On"]
    assert model["On"] == [p.name.lstrip("?") for p in on.parameters]
    assert model["PutDown"] == ["o", "p"]  # PutDown(?o,?p); PutDown(Anything,Anywhere) has constants there


@needs_behaviortreepy
def test_paper_protocol_copy_indices(domain):
    """Ground actions named ``MoveTo(Bar)0`` keep the index in ``name``, not in the node type."""
    task = cafe_task(costs="paper", multiple_num=2, seed=3, goal="On(Coffee,Table1)")
    result = plan(task)
    xml_text = to_btcpp_xml(result.tree, task, domain, plain=True, subtrees=False)
    assert btcpp_problems(xml_text) == []
    actions = list(ET.fromstring(xml_text).find("BehaviorTree").iter("Action"))
    assert actions and all(e.get("name")[-1].isdigit() for e in actions)
    assert all("(" not in e.get("ID") and e.get("ID")[-1] != ")" for e in actions)
    flat = to_btcpp_xml(result.tree, task, domain, flat=True)
    assert run_flat_btcpp(flat, task, halt=False).actions == result.plan


def test_labels_give_port_names_only_where_the_family_agrees():
    labelled = Domain(
        "labels",
        actions=[
            ActionSchema("TurnOn", (Parameter("?a", "appliance"),), label="Turn(?a,On)"),
            ActionSchema("TurnUp", (Parameter("?c", "control"),), label="Turn(?c,Up)"),
            ActionSchema("PutDown", (Parameter("?o"), Parameter("?p"))),
            ActionSchema("PutDownAnything", (), label="PutDown(Anything,Anywhere)"),
            ActionSchema("MoveToItem", (Parameter("?x", "item"),), label="MoveTo(?x)"),
        ],
    )
    names = ["Turn(AC,On)", "PutDown(Anything,Anywhere)0", "MoveTo(Bar)"]
    task = Task(AtomTable(["A"]), [Action(n, [], [0], []) for n in names], frozenset())
    xml_text = to_btcpp_xml(Sequence([ActionNode(a) for a in task.actions]), task, labelled, plain=True)
    leaves = [e.attrib for e in ET.fromstring(xml_text).find("BehaviorTree").iter("Action")]
    assert leaves == [
        {"ID": "Turn", "arg0": "AC", "arg1": "On", "name": "Turn(AC,On)"},
        {"ID": "PutDown", "o": "Anything", "p": "Anywhere", "name": "PutDown(Anything,Anywhere)0"},
        {"ID": "MoveTo", "x": "Bar", "name": "MoveTo(Bar)"},
    ]


@pytest.mark.slow
def test_cafe_hard_goals_export_one_subtree_per_alternative(domain):
    """Every hard goal of the dataset: one SubTree per reachable DNF term, valid TreeNodesModel."""
    hard = [g for g in cafe_goal_texts()[-30:] if "|" in g]
    assert len(hard) >= 5
    for goal in hard:
        task = cafe_task(goal=goal)
        result = plan(task)
        reachable = sorted((s for s in result.subgoals if s.cost is not None), key=lambda s: s.cost)
        xml_text = to_btcpp_xml(result.tree, task, domain)
        assert btcpp_problems(xml_text) == []
        root = ET.fromstring(xml_text)
        references = [e for e in root.find("BehaviorTree").iter("SubTree") if e.get("ID").startswith("Alternative")]
        if reachable[0].cost == 0:  # the goal holds initially: the tree is that condition
            continue
        assert len(references) == len(reachable), goal
        assert [e.get("name") for e in references] == [" & ".join(task.condition_text(s.term)) for s in reachable]


@needs_behaviortreepy
def test_large_sub_goal_branches_get_their_own_subtrees(domain):
    """A 1000-node café tree: every large sub-goal branch is a sub-tree named after its condition,
    no level stays large, and BehaviorTree.CPP still runs it like obtea."""
    from obtea.bt import tree_size
    from obtea.bt.export.btcpp import SUBGOAL_NODES

    task = cafe_task(goal="(On(Coffee,Bar) | On(Coffee,Bar2)) & ~RobotNear(Bar)")
    result = plan(task)
    assert tree_size(result.tree).nodes > 10 * SUBGOAL_NODES
    xml_text = to_btcpp_xml(result.tree, task, domain)
    assert btcpp_problems(xml_text) == []
    root = ET.fromstring(xml_text)
    trees = {t.get("ID"): t for t in root.findall("BehaviorTree")}
    sub_goals = [i for i in trees if i.count("_") >= 1 and i.startswith("Alternative")]
    assert len(sub_goals) >= 4
    names = {e.get("ID"): e.get("name") for t in trees.values() for e in t.iter("SubTree")}
    texts = {text for atom in task.atoms.names() for text in (atom, f"~{atom}")}
    assert all(set(names[i].split(" & ")) <= texts for i in sub_goals)  # named after a condition
    inlined = len(list(ET.fromstring(to_btcpp_xml(result.tree, task, domain, subtrees=False)).iter()))
    assert max(len(list(t.iter())) for t in trees.values()) < inlined / 3
    flat = to_btcpp_xml(result.tree, task, domain, flat=True)
    got = run_flat_btcpp(flat, task, halt=False)
    assert (got.status, got.actions, got.cost) == ("SUCCESS", result.plan, result.cost)
