"""The failure policy of ``run_on_robot`` (issue 20, Deliver 2): transient failures retried by
the tree, no action started whose effect holds, FAILURE only when the goal is unreachable, with
the reason; and what the BehaviorTree.CPP export does today under the same failures."""

from __future__ import annotations

from pathlib import Path

import pytest

from obtea.bt import Status
from obtea.bt.robot_runtime import (
    RETRY_ATTEMPTS,
    changes_nothing,
    effect_literals,
    run_on_robot,
    spurious_starts,
)
from obtea.bt.simulation import SimulatedWorld
from obtea.domain import ground, load_domain
from obtea.planning import plan

ROOT = Path(__file__).resolve().parent.parent
HOSPITAL = ROOT / "examples" / "pddl" / "hospital"
OPEN_PHARMACY = "open-door(pharmacy-door,corridor,pharmacy)"


@pytest.fixture(scope="module")
def cafe():
    domain = load_domain("cafe")
    return domain, ground(domain, goal="On(Coffee,Table2)")


@pytest.fixture(scope="module")
def hospital():
    domain = load_domain(str(HOSPITAL / "domain.pddl"), str(HOSPITAL / "p01.pddl"))
    return domain, ground(domain)


def fails_once(name: str):
    """A flaky world: the first attempt of ``name`` fails, every other attempt works."""
    seen: list[str] = []

    def flaky(action) -> bool:
        if action.name == name and name not in seen:
            seen.append(name)
            return True
        return False
    return flaky


def replanner(task):
    return plan(task).tree


@pytest.mark.parametrize("ticks", [1, 2, 3])
def test_a_pick_up_that_fails_once_is_retried_without_a_spurious_put_down(cafe, ticks):
    _, task = cafe
    result = plan(task)
    world = SimulatedWorld(task, duration=lambda _a: ticks, flaky=fails_once("PickUp(Coffee)"))
    run = run_on_robot(result.tree, world, replan=replanner)
    assert run.reached and world.goal_holds() and run.reason is None
    assert world.metrics.cost == result.cost and world.metrics.actions == result.plan
    assert run.failed_attempts == 1 and run.halts == 0 and run.spurious_starts == 0 and run.replans == 0
    assert "PutDown(Anything,Anywhere)" not in [name for kind, name in world.events if kind == "start"]


def test_a_door_that_sticks_once_does_not_end_the_run(hospital):
    _, task = hospital
    result = plan(task)
    world = SimulatedWorld(task, duration=lambda _a: 2, flaky=fails_once(OPEN_PHARMACY))
    run = run_on_robot(result.tree, world)
    assert run.reached and world.metrics.cost == result.cost == 10
    assert [e for e in world.events if e[1] == OPEN_PHARMACY] == [
        ("start", OPEN_PHARMACY), ("fail", OPEN_PHARMACY), ("start", OPEN_PHARMACY), ("done", OPEN_PHARMACY)]


def test_an_action_that_always_fails_is_given_up_after_the_retries_with_the_reason(cafe):
    """Not RUNNING forever: RETRY_ATTEMPTS attempts, then the goal is planned without it, and is
    unreachable (nothing else picks the coffee up)."""
    _, task = cafe
    world = SimulatedWorld(task, duration=lambda _a: 2, flaky=lambda a: a.name == "PickUp(Coffee)")
    run = run_on_robot(plan(task).tree, world, replan=replanner)
    assert run.status is Status.FAILURE and run.ticks < 30
    assert run.failed_attempts == RETRY_ATTEMPTS and run.given_up == ["PickUp(Coffee)"]
    assert run.reason.startswith(f"PickUp(Coffee) failed {RETRY_ATTEMPTS} times in a row; the goal is "
                                 "unreachable from the state reached (")
    assert run.halts == 0 and run.spurious_starts == 0


@pytest.mark.parametrize("failing", ["PutDown(Coffee,Table2)", "MoveTo(Table2)"])
def test_the_bound_holds_when_the_cafe_tree_leaves_the_branch_and_comes_back(cafe, failing):
    """The café tree leaves a failing action's branch (``MoveTo(Coffee)``) and comes back: the
    count goes on across the re-entries, so the run ends in FAILURE with the reason after
    RETRY_ATTEMPTS attempts instead of cycling RUNNING to the tick limit; without a planner,
    the tree alone ends it when it comes back to a state it left."""
    _, task = cafe
    world = SimulatedWorld(task, duration=lambda _a: 2, flaky=lambda a: a.name == failing)
    run = run_on_robot(plan(task).tree, world, replan=replanner, tick_limit=300)
    assert run.status is Status.FAILURE and run.given_up == [failing]
    assert run.failed_attempts == RETRY_ATTEMPTS and run.halts == 0 and run.spurious_starts == 0
    assert run.reason.startswith(f"{failing} failed {RETRY_ATTEMPTS} times in a row; the goal is unreachable "
                                 "from the state reached (")
    world = SimulatedWorld(task, duration=lambda _a: 2, flaky=lambda a: a.name == failing)
    run = run_on_robot(plan(task).tree, world, tick_limit=300)
    assert run.status is Status.FAILURE and run.failed_attempts == RETRY_ATTEMPTS and run.halts == 0
    assert run.reason == (f"{failing} failed {RETRY_ATTEMPTS} times in a row; the tree comes back to a "
                          "state it left without reaching the goal")


def test_failures_of_an_action_that_then_succeeds_do_not_add_up(cafe):
    """The count is of failures since the action's last success: an action failing 4 times
    before each of its successes is never given up on, and the goal is reached."""
    _, task = cafe
    attempts: dict[str, int] = {}

    def four_then_one(action) -> bool:
        attempts[action.name] = attempts.get(action.name, 0) + 1
        return attempts[action.name] % RETRY_ATTEMPTS != 0
    result = plan(task)
    run = run_on_robot(result.tree, SimulatedWorld(task, flaky=four_then_one), replan=replanner)
    assert run.reached and run.given_up == [] and run.replans == 0
    assert run.failed_attempts == (RETRY_ATTEMPTS - 1) * len(result.plan)


def test_a_locked_door_makes_the_robot_take_another_way_or_say_why(hospital):
    _, task = hospital
    world = SimulatedWorld(task, flaky=lambda a: a.name == OPEN_PHARMACY)
    run = run_on_robot(plan(task).tree, world, replan=replanner)
    assert run.status is Status.FAILURE and run.given_up == [OPEN_PHARMACY]
    assert "the goal is unreachable from the state reached" in run.reason  # the medicine is behind it
    world = SimulatedWorld(task, flaky=lambda a: a.name == OPEN_PHARMACY)
    run = run_on_robot(plan(task).tree, world)  # no replanning: the tree alone says what it knows
    assert run.status is Status.FAILURE
    assert run.reason == f"{OPEN_PHARMACY} failed {RETRY_ATTEMPTS} times in a row; no branch of the tree applies " \
                         "in the state reached"


def test_a_state_the_tree_does_not_cover_is_planned_from_not_failed(cafe):
    """The robot holds the soft drink: no branch of the tree planned from the initial state
    applies, the goal is reachable, so the run goes on with a tree planned from there."""
    _, task = cafe
    atoms = task.atoms
    state = (task.init - {atoms.id("Holding(Nothing)"), atoms.id("On(Softdrink,Table1)")}) | {
        atoms.id("Holding(Softdrink)")}
    tree = plan(task).tree
    world = SimulatedWorld(task, state)
    assert run_on_robot(tree, world).reason == "no branch of the tree applies in the state reached"
    world = SimulatedWorld(task, state)
    run = run_on_robot(tree, world, replan=replanner)
    assert run.reached and run.replans == 1 and run.spurious_starts == 0
    assert world.metrics.actions[0] == "PutDown(Anything,Anywhere)"  # the free way to empty the hand


def test_an_action_whose_effect_holds_is_recognised():
    """The effect is what an action adds and deletes; a deletion a mutex group implies from
    an add is not checked separately."""
    from obtea.strips import Action

    put_down_anything = Action("PutDown(Anything,Anywhere)", [], [0], [1, 2], 0)
    assert changes_nothing(put_down_anything, frozenset({0}))
    assert not changes_nothing(put_down_anything, frozenset({1}))
    assert not changes_nothing(put_down_anything, frozenset({0, 1}))  # it would still delete atom 1
    assert effect_literals(put_down_anything) == (0, 3, 5)
    assert effect_literals(put_down_anything, [frozenset({0, 1, 2})]) == (0,)
    useful_delete = Action("Release(Brake)", [], [4], [5], 1)  # its add may hold; the deletion matters
    assert not changes_nothing(useful_delete, frozenset({4, 5})) and changes_nothing(useful_delete, frozenset({4}))
    switch_off = Action("SwitchOff(Light)", [], [], [3], 1)
    assert changes_nothing(switch_off, frozenset({0})) and not changes_nothing(switch_off, frozenset({3}))
    assert not changes_nothing(Action("Wait", [], [], [], 1), frozenset())


def test_the_bare_contract_export_starts_a_spurious_put_down_and_fails_on_a_sticking_door(cafe, hospital):
    """The same failures ticked in BehaviorTree.CPP (4.8, behaviortreepy) through the contract
    export without the policy (``--retries 0``): what the policy is measured against
    (docs/EXPORTS.md, "Failures")."""
    pytest.importorskip("behaviortreepy")
    from obtea.bt.btcpp_sim import simulate
    from obtea.bt.btcpp_xml import read_btcpp
    from obtea.bt.export import export_tree

    domain, task = cafe
    result = plan(task)
    world = SimulatedWorld(task, duration=lambda _a: 2, flaky=fails_once("PickUp(Coffee)"))
    run = simulate(read_btcpp(export_tree(result.tree, task, "btcpp", domain, retries=0)), world, domain=domain)
    assert run.status is Status.SUCCESS and spurious_starts(world) == 1
    assert ("halt", "PutDown(Anything,Anywhere)") in world.events
    domain, task = hospital
    world = SimulatedWorld(task, duration=lambda _a: 2, flaky=fails_once(OPEN_PHARMACY))
    run = simulate(read_btcpp(export_tree(plan(task).tree, task, "btcpp", domain, retries=0)), world, domain=domain)
    assert run.status is Status.FAILURE and run.ticks == 2


@pytest.mark.parametrize("fmt", ["btcpp", "btcpp-flat"])
def test_obtea_export_writes_the_policy_by_default_and_it_survives_those_failures(cafe, hospital, tmp_path, fmt):
    """``obtea export`` (no ``--retries``) writes the XML that retries the failed PickUp without
    the spurious PutDown and gets through the sticking door, in BehaviorTree.CPP 4.8."""
    pytest.importorskip("behaviortreepy")
    from obtea.bt.btcpp_sim import simulate
    from obtea.bt.btcpp_xml import read_btcpp
    from obtea.cli.main import main

    for (domain, task), spec, failing in ((cafe, ["--domain", "cafe", "--goal", "On(Coffee,Table2)"], "PickUp(Coffee)"),
                                          (hospital, ["--domain", str(HOSPITAL / "domain.pddl"),
                                                      "--problem", str(HOSPITAL / "p01.pddl")], OPEN_PHARMACY)):
        out = tmp_path / f"{fmt}.xml"
        assert main(["export", *spec, "--format", fmt, "--out", str(out)]) == 0
        xml_text = out.read_text(encoding="utf-8")
        assert f'num_attempts="{RETRY_ATTEMPTS}"' in xml_text and "obtea_failure :=" in xml_text
        world = SimulatedWorld(task, duration=lambda _a: 2, flaky=fails_once(failing))
        run = simulate(read_btcpp(xml_text), world, domain=domain)
        assert run.status is Status.SUCCESS and world.goal_holds()
        assert spurious_starts(world) == 0 and not any(kind == "halt" for kind, _ in world.events)
        assert world.metrics.cost == plan(task).cost


def policy_tree(domain, task, world):
    """The contract export with the failure policy, bound to ``world`` in BehaviorTree.CPP."""
    from obtea.bt.btcpp_sim import bind, ground_leaves
    from obtea.bt.btcpp_xml import read_btcpp
    from obtea.bt.export.btcpp import to_btcpp_xml

    document = read_btcpp(to_btcpp_xml(plan(task).tree, task, domain, retries=RETRY_ATTEMPTS))
    return bind(document, world, ground_leaves(document, task, domain))


def tick_until_done(tree, world: SimulatedWorld, limit: int = 200):
    import behaviortreepy as bt

    from obtea.bt.simulation import tick_loop

    statuses = {bt.NodeStatus.SUCCESS: Status.SUCCESS, bt.NodeStatus.FAILURE: Status.FAILURE,
                bt.NodeStatus.RUNNING: Status.RUNNING}
    return tick_loop(lambda: statuses[tree.tick_once()], world, limit)


@pytest.mark.parametrize("ticks", [1, 2, 3])
def test_the_export_with_the_policy_retries_in_behaviortree_cpp(cafe, hospital, ticks):
    pytest.importorskip("behaviortreepy")
    for (domain, task), name in ((cafe, "PickUp(Coffee)"), (hospital, OPEN_PHARMACY)):
        world = SimulatedWorld(task, duration=lambda _a, ticks=ticks: ticks, flaky=fails_once(name))
        run = tick_until_done(policy_tree(domain, task, world), world)
        assert run.status is Status.SUCCESS and world.goal_holds()
        assert world.metrics.cost == plan(task).cost and spurious_starts(world) == 0
        assert sum(kind == "fail" for kind, _ in world.events) == 1
        assert not any(kind == "halt" for kind, _ in world.events)


def test_the_export_with_the_policy_gives_up_with_the_reason_on_the_blackboard(cafe):
    pytest.importorskip("behaviortreepy")
    from obtea.bt.export.btcpp_failures import FAILURE_KEY, given_up_reason

    domain, task = cafe
    world = SimulatedWorld(task, duration=lambda _a: 2, flaky=lambda a: a.name == "PickUp(Coffee)")
    tree = policy_tree(domain, task, world)
    run = tick_until_done(tree, world)
    assert run.status is Status.FAILURE and run.ticks < 30
    assert sum(kind == "fail" for kind, _ in world.events) == RETRY_ATTEMPTS and spurious_starts(world) == 0
    assert tree.root_blackboard().get_string(FAILURE_KEY) == given_up_reason("PickUp(Coffee)", RETRY_ATTEMPTS)


def test_obtea_run_on_the_simulated_robot(capsys):
    import json

    from obtea.cli.main import main

    hospital = ["--domain", str(HOSPITAL / "domain.pddl"), "--problem", str(HOSPITAL / "p01.pddl")]
    assert main(["run", *hospital, "--robot", "0.3", "--run-seed", "5", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["reached"] and report["cost"] == 10 and report["failed_attempts"] >= 1
    assert report["spurious_starts"] == 0 and report["reason"] is None
    assert main(["run", *hospital, "--robot", "1"]) == 1
    assert capsys.readouterr().err == "error: --robot is a failure probability in [0, 1), not 1\n"
    assert main(["run", *hospital, "--robot", "0.1", "--runs", "3"]) == 1
    assert "--robot is one run of its own" in capsys.readouterr().err


def test_the_export_with_the_policy_checks_optimal(cafe):
    """``obtea check`` (actions of 1-3 ticks, sampled start states) grades the policy form as it
    grades the contract form."""
    pytest.importorskip("behaviortreepy")
    from obtea.bt.btcpp_xml import read_btcpp
    from obtea.bt.export.btcpp import to_btcpp_xml
    from obtea.check import check_tree

    domain, task = cafe
    report = check_tree(read_btcpp(to_btcpp_xml(plan(task).tree, task, domain, retries=RETRY_ATTEMPTS)), task,
                        domain, samples=4)
    assert report.verdict == "optimal" and not report.unsafe
    coverage = report.coverage()
    assert coverage["reached_where_obtea_covers"] == coverage["same_cost_as_obtea_tree"] == coverage["obtea_covers"]
