"""IPC and EAI PDDL files as published: they parse, cost what the IPC says, and obtea's own
grounder and Fast Downward's translator agree on them (same atoms, actions and costs on the
part of the task that relaxed reachability keeps)."""

from __future__ import annotations

from pathlib import Path

import pytest

from obtea.domain import ground, load_domain
from obtea.domain.pddl.fd_translator import translator_available
from obtea.planning import plan
from obtea.strips import Task

DATA = Path(__file__).resolve().parent / "data" / "pddl"
EXAMPLES = Path(__file__).resolve().parent.parent / "examples" / "pddl"
needs_translator = pytest.mark.skipif(not translator_available(), reason="needs up-fast-downward")

PAIRS = {
    "sokoban": (DATA / "sokoban-opt08" / "domain.pddl", DATA / "sokoban-opt08" / "p01.pddl"),
    "elevators": (DATA / "elevators-opt08" / "p01-domain.pddl", DATA / "elevators-opt08" / "p01.pddl"),
    "transport": (DATA / "transport-opt08" / "p01-domain.pddl", DATA / "transport-opt08" / "p01.pddl"),
    "tyreworld": (DATA / "tyreworld" / "domain.pddl", DATA / "tyreworld" / "pfile1.pddl"),
    "blocks": (DATA / "blocks" / "domain.pddl", DATA / "blocks" / "probBLOCKS-4-0.pddl"),
    "gripper-example": (EXAMPLES / "gripper" / "domain.pddl", EXAMPLES / "gripper" / "p02.pddl"),
}


def signature(task: Task, action) -> tuple:
    return (frozenset(task.atoms.literal_text(lit) for lit in action.pre),
            frozenset(task.atoms.name(a) for a in action.add),
            frozenset(task.atoms.name(a) for a in action.delete), action.cost)


def relaxed_reachable(task: Task) -> list:
    """The actions whose positive preconditions some relaxed plan reaches (negative ones are
    ignored, as in Fast Downward's exploration)."""
    reached = set(task.init)
    actions = []
    changed = True
    while changed:
        changed = False
        for action in task.actions:
            if action in actions:
                continue
            if all(lit & 1 or (lit >> 1) in reached for lit in action.pre):
                actions.append(action)
                reached |= action.add
                changed = True
    return actions


@pytest.mark.slow
@needs_translator
@pytest.mark.parametrize("name", sorted(PAIRS))
def test_both_grounders_agree_on_the_reachable_task(name):
    domain = load_domain(*PAIRS[name])
    own = ground(domain, grounder="obtea", mutexes=False)
    translated = ground(domain, grounder="translator", mutexes=False)
    every = {(a.name, signature(own, a)) for a in own.actions}
    reachable = {(a.name, signature(own, a)) for a in relaxed_reachable(own)}
    got = {(a.name, signature(translated, a)) for a in translated.actions}
    # the translator's exploration ignores negative preconditions, static ones included, so it
    # may keep a few actions more than relaxed reachability on obtea's task, never fewer
    assert reachable <= got <= every
    assert set(translated.atoms.names()) <= set(own.atoms.names())
    assert len(translated.actions) <= len(own.actions)
    assert translated.state_text(translated.init) == [t for t in own.state_text(own.init)
                                                      if t in set(translated.atoms.names())]


def test_ipc_costs_function_terms_and_unit_cost_without_a_metric():
    elevators = load_domain(*PAIRS["elevators"])
    move = next(s for s in elevators.actions if s.name == "move-up-slow")
    assert str(move.cost_function) == "travel-slow(?f1,?f2)"
    task = ground(elevators, grounder="obtea", mutexes=False)
    costs = {a.name: a.cost for a in task.actions}
    assert costs["move-up-slow(slow0-0,n0,n1)"] == elevators.functions["travel-slow(n0,n1)"] == 6
    assert costs["board(p0,slow0-0,n0,n0,n1)"] == 0  # no increase under the total-cost metric
    text = PAIRS["elevators"][1].read_text().replace("(:metric minimize (total-cost))", "")
    unit = load_domain_text(PAIRS["elevators"][0], text)
    assert {a.cost for a in ground(unit, grounder="obtea", mutexes=False).actions} == {1}


def load_domain_text(domain_path: Path, problem_text: str):
    from obtea.domain.pddl import parse_pddl

    return parse_pddl(domain_path.read_text(), problem_text, str(domain_path), "problem.pddl")


@pytest.mark.slow
@pytest.mark.parametrize("problem, cost", [("p01", 11), ("p02", 9), ("p03", 10)])
def test_sokoban_moves_are_free_and_pushes_cost_one(problem, cost):
    domain = load_domain(DATA / "sokoban-opt08" / "domain.pddl", DATA / "sokoban-opt08" / f"{problem}.pddl")
    result = plan(ground(domain))
    assert result.cost == cost  # Fast Downward's optimum (IPC 2008 sokoban, optimal track)


def test_suite_quirks_parse():
    tidybot = load_domain(DATA / "tidybot-opt11" / "domain.pddl", DATA / "tidybot-opt11" / "p01.pddl")
    assert "object" in tidybot.types and tidybot.types["object"] is None  # declared as a type
    tyreworld = load_domain(*PAIRS["tyreworld"])  # the domain uses the problem's wrench as a constant
    assert tyreworld.pddl.late_constants == {"wrench": "tool", "jack": "tool", "pump": "tool"}
    blocks = load_domain(*PAIRS["blocks"])  # upper-case keywords, names in the declarations' spelling
    assert blocks.name == "BLOCKS" and "clear(C)" in blocks.init
    assert str(blocks.goal) == str(load_domain(*PAIRS["blocks"]).goal)
    pddl_goal = ground(blocks, goal="(AND (on d c) (ONTABLE a))", mutexes=False, grounder="obtea").goal
    paper_goal = ground(blocks, goal="ON(D,C) & OnTable(A)", mutexes=False, grounder="obtea").goal
    assert pddl_goal == paper_goal and str(paper_goal.operands[0]) == "on(D,C)"


def test_the_virtualhome_domain_and_problems_parse_as_published():
    domain_file = DATA / "virtualhome" / "virtualhome.pddl"
    light = load_domain(domain_file, DATA / "virtualhome" / "turn_on_light_616_1.pddl")
    walk = next(s for s in light.actions if s.name == "walk_towards")
    assert walk.needs_translator.startswith("a conditional effect on the fluent")
    assert [str(part) for part in light.goal.operands] == ["on(light)", "plugged_in(light)"]
    # an initial atom and a goal atom outside the predicates' types are accepted, as planners do
    hands = load_domain(domain_file, DATA / "virtualhome" / "wash_hands_562_1.pddl")
    assert "next_to(faucet,water)" in hands.init


@needs_translator
def test_a_virtualhome_problem_is_planned_through_the_translator():
    domain = load_domain(DATA / "virtualhome" / "virtualhome.pddl", DATA / "virtualhome" / "turn_on_light_616_1.pddl")
    result = plan(ground(domain))
    assert result.cost == 2  # walk to the light, switch it on: Fast Downward's optimum too


@needs_translator
def test_function_costs_give_fast_downwards_optimum():
    from obtea.domain.pddl.fast_downward import solve_with_fast_downward

    task = ground(load_domain(*PAIRS["transport"]))  # (increase (total-cost) (road-length ?l1 ?l2))
    # 54: Fast Downward's optimum on the original files (the suite's record); the same on
    # obtea's ground task, and obtea's own plan
    assert solve_with_fast_downward(task).cost == plan(task).cost == 54
