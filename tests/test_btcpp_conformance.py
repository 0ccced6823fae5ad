"""Conformance in the BehaviorTree.CPP robots run today: every export form of café, PDDL and
random goals loads in a real BehaviorTree.CPP 4.10 (``scripts/build-btcpp.sh``) and ticks there like in
the 4.8.2 that ``behaviortreepy`` bundles, with multi-tick, failing and perturbed actions; and
``obtea view`` opens the ``.btlog`` that 4.10's own FileLogger2 writes of each run."""

from __future__ import annotations

import argparse
import random
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import pytest

from btcpp_build import requires_btcpp
from conftest import cafe_goal_texts
from obtea.bt import execute
from obtea.bt.btcpp_driver import DriverRun, Perturbation, PlannedFailure, run_task
from obtea.bt.btcpp_xml import read_btcpp
from obtea.bt.export import export_tree
from obtea.bt.export.btcpp_failures import FAILURE_REASON, given_up_reason
from obtea.bt.robot_runtime import RETRY_ATTEMPTS
from obtea.bt.runlog import read_btlog, runtime_xml
from obtea.bt.simulation import SimulatedWorld, TickRun
from obtea.domain import ground, load_domain
from obtea.domain.cafe import cafe_task, load_cafe_domain
from obtea.planning import plan
from obtea.strips import Action, Task
from obtea.viewer import view_from_btlog
from random_tasks import random_task

pytestmark = [pytest.mark.slow, requires_btcpp]
pytest.importorskip("behaviortreepy")
from obtea.bt.btcpp_sim import simulate  # noqa: E402

PDDL = Path(__file__).resolve().parent.parent / "examples" / "pddl"


@dataclass(frozen=True)
class Form:
    """One BehaviorTree.CPP form ``obtea export`` writes."""

    format: str  # btcpp (ports) or btcpp-flat (one node type per ground name)
    plain: bool  # obtea's one-action-per-tick semantics instead of the execution contract
    subtrees: bool  # one sub-tree per DNF alternative (not --flat)
    retries: int = 0  # the contract form's failure policy (--retries; the export's default is 5)

    def __str__(self) -> str:
        return (f"{self.format}{'-plain' if self.plain else ''}{'' if self.subtrees else '-inlined'}"
                f"{f'-retries{self.retries}' if self.retries else ''}")


FORMS = [Form(fmt, plain, subtrees, retries) for fmt in ("btcpp", "btcpp-flat") for plain in (False, True)
         for subtrees in (True, False) for retries in ((0,) if plain else (0, RETRY_ATTEMPTS))]


def cafe_case(goal: str):
    return f"cafe {goal}", cafe_task(goal=goal), load_cafe_domain()


def pddl_case(name: str, problem: str):
    domain = load_domain(PDDL / name / "domain.pddl", PDDL / name / f"{problem}.pddl")
    return f"{name} {problem}", ground(domain), domain


#: One-term, disjunctive and conjunctive café goals (with negations), two PDDL domains, and
#: random tasks without a domain (ports ``arg0``...; action copies, zero costs).
CASES = [("cafe", goal) for goal in ["On(Coffee,Table2)", "On(Coffee,Table1) | On(Water,Table2)",
                                     *cafe_goal_texts()[10::45]]] \
    + [("blocksworld", "p01"), ("blocksworld", "p03"), ("gripper", "p01"), ("random", "4"), ("random", "7")]


def load_case(kind: str, arg: str):
    if kind == "random":
        return f"random {arg}", random_task(int(arg)), None
    return cafe_case(arg) if kind == "cafe" else pddl_case(kind, arg)


def durations(task: Task, seed: int) -> dict[str, int]:
    """Each action takes a fixed random 1-3 ticks."""
    rng = random.Random(seed)
    return {action.name: rng.randint(1, 3) for action in task.actions}


def assert_contract(run: DriverRun) -> None:
    """Root SUCCESS exactly when the goal holds (as the tick begins), RUNNING before the last tick."""
    assert run.status in ("SUCCESS", "FAILURE", "RUNNING"), run.error
    assert all(status == "RUNNING" for status in run.statuses[:-1])
    assert [status == "SUCCESS" for status in run.statuses] == run.goal_at_start
    assert run.status != "SUCCESS" or run.goal_reached


def assert_same_run(run: DriverRun, python: TickRun) -> None:
    """4.10 (the driver) and 4.8.2 (behaviortreepy) tick the XML alike."""
    events = python.world.events
    assert run.statuses == [status.name for status in python.statuses]
    assert run.started == [a for e, a in events if e == "start"]
    assert run.completed == [a for e, a in events if e == "done"]
    assert run.failed == [a for e, a in events if e == "fail"]
    assert isinstance(python.world, Robot) and run.halted == python.world.halts


def assert_view_opens(btlog: Path, run: DriverRun, tmp_path: Path) -> None:
    """``obtea view --log`` writes the page of 4.10's log, with one tick per tick of the run."""
    from obtea.cli import view

    parser = argparse.ArgumentParser(prog="obtea")
    view.register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["view", "--log", str(btlog), "--out", str(tmp_path / "view.html")])
    assert args.handler(args) == 0
    shown = view_from_btlog(read_btlog(btlog))
    assert len(shown["ticks"]) == run.ticks
    assert shown["ticks"][-1]["st"] == {"SUCCESS": 2, "FAILURE": 3, "RUNNING": 1}[run.status]
    acts = [tick["act"] for tick in shown["ticks"] if tick["act"]]
    assert [a for i, a in enumerate(acts) if i == 0 or a != acts[i - 1]] == run.started


def instances(root: ET.Element) -> list[tuple]:
    """Every tree instance of a log's XML with its path, and its nodes with their uids and names."""
    return [(tree.get("ID"), tree.get("_fullpath"),
             [(e.tag, e.get("_uid"), e.get("name"), e.get("_fullpath")) for e in tree.iter() if e is not tree])
            for tree in root.findall("BehaviorTree")]


class Robot(SimulatedWorld):
    """behaviortreepy's simulated world, counting every halt BehaviorTree.CPP sends a running
    action (the world itself only notes the halt of the action it thinks runs), and with an
    optional transient failure: the first start of ``fails_once`` fails at once, later ones
    work (the world's own failures break an action for good)."""

    def __init__(self, task: Task, duration, fails_once: str | None = None):
        super().__init__(task, duration=duration, failures={fails_once: 1} if fails_once else None)
        self.fails_once = fails_once
        self.halts: list[str] = []

    def job(self, action: Action):
        if action.name == self.fails_once and ("fail", action.name) in self.events:
            self.failures.pop(action.name, None)
            self.broken.discard(action.name)
        job = super().job(action)
        halt = job.halt

        def counted() -> None:
            self.halts.append(action.name)
            halt()
        job.halt = counted
        return job


def undo(action: Action, task: Task, tick: int) -> Perturbation:
    """Someone undoes ``action`` just before ``tick``: its additions vanish, its deletions return."""
    atoms = task.atoms
    return Perturbation(tick, add=tuple(sorted(atoms.name(a) for a in action.delete)),
                        delete=tuple(sorted(atoms.name(a) for a in action.add)))


@pytest.mark.parametrize("form", FORMS, ids=str)
@pytest.mark.parametrize(("kind", "arg"), CASES, ids=lambda value: str(value))
def test_every_form_runs_in_btcpp_4_10(kind, arg, form, tmp_path):
    _name, task, domain = load_case(kind, arg)
    result = plan(task)
    xml_text = export_tree(result.tree, task, form.format, domain, plain=form.plain, subtrees=form.subtrees,
                           retries=form.retries)
    actions = {action.name: action for action in task.actions}
    btlog = tmp_path / "run.btlog"

    if form.plain:  # obtea's reference semantics: one action per tick, the tree halted after each
        run = run_task(xml_text, task, domain=domain, btlog=btlog, one_action_per_tick=True)
        expected = execute(result.tree, task.init)
        assert run.error is None and run.status == expected.status.name == "SUCCESS"
        assert run.started == run.completed == expected.metrics.actions == result.plan
        assert run.ticks == expected.metrics.steps and run.halted == []
        assert run.goal_reached and run.cost == result.cost
        assert_view_opens(btlog, run, tmp_path)
        return

    ticks = durations(task, len(arg))

    def duration(action: Action) -> int:
        return ticks[action.name]

    # multi-tick actions: the goal at the optimal cost, each action started once, never halted
    run = run_task(xml_text, task, domain=domain, ticks=duration, btlog=btlog)
    assert run.error is None and run.status == "SUCCESS", run.error
    assert_contract(run)
    assert run.started == run.completed == result.plan and run.halted == [] and run.spurious == []
    assert run.cost == result.cost and run.ticks == sum(ticks[a] for a in result.plan) + 1
    assert_same_run(run, simulate(read_btcpp(xml_text), Robot(task, duration), domain=domain))
    assert_view_opens(btlog, run, tmp_path)
    # the tree obtea's own .btlog embeds is the one 4.10 logs: same instances, paths, uids, names
    assert instances(ET.fromstring(read_btlog(btlog).xml)) == instances(runtime_xml(xml_text)[0])

    # a transient failure of the second action of the plan (how the tree recovers, and whether
    # it halts an action on the way, is the failure semantics' business: here both versions agree)
    second = result.plan[min(1, len(result.plan) - 1)]
    run = run_task(xml_text, task, domain=domain, ticks=duration, failures=[PlannedFailure(second)])
    assert_contract(run)
    assert run.failed == [second]
    if form.retries:  # the policy retries it (4.10 starts it again on the next tick; 4.8.2 may differ in timing)
        assert run.status == "SUCCESS" and run.completed == result.plan and run.halted == run.spurious == []
        assert run.cost == result.cost
    else:
        assert_same_run(run, simulate(read_btcpp(xml_text), Robot(task, duration, second), domain=domain))

    # the first action undone while the second runs
    first = actions[result.plan[0]]
    change = undo(first, task, ticks[first.name] + 2)
    run = run_task(xml_text, task, domain=domain, ticks=duration, perturbations=[change])
    assert_contract(run)

    def perturb(done: int, world: SimulatedWorld) -> None:
        if done + 1 == change.tick:
            ids = task.atoms.id
            world.state = (world.state - {ids(a) for a in change.delete}) | {ids(a) for a in change.add}

    python = simulate(read_btcpp(xml_text), Robot(task, duration), domain=domain, between_ticks=perturb)
    assert_same_run(run, python)


@pytest.mark.parametrize("goal", ["On(Coffee,Table2)", "On(Coffee,Table1) & ~Holding(Nothing)"])
def test_a_load_error_is_reported_not_raised(goal):
    """What 4.10 refuses comes back as a LOAD_ERROR run with BehaviorTree.CPP's message."""
    task = cafe_task(goal=goal)
    xml_text = export_tree(plan(task).tree, task, "btcpp", load_cafe_domain())
    broken = xml_text.replace('name="goal: ', 'name="', 1)  # the duplicate path 4.8.4+ refuses
    run = run_task(broken, task, domain=load_cafe_domain())
    assert run.status == "LOAD_ERROR" and "Duplicate SubTree path" in (run.error or "")
    assert run.ticks == 0 and run.started == []


#: Goals for the failure policy: café (one term, a disjunction), blocksworld, the door domain.
POLICY_CASES = [("cafe", "On(Coffee,Table2)"), ("cafe", "On(Coffee,Table1) | On(Water,Table2)"),
                ("blocksworld", "p01"), ("hospital", "p01")]


def policy_run(xml_text: str, task: Task, domain, ticks: dict[str, int], **world) -> DriverRun:
    """A 4.10 run of the policy export that keeps the contract and never starts a spurious action."""
    run = run_task(xml_text, task, domain=domain, ticks=lambda action: ticks[action.name], **world)
    assert run.error is None
    assert_contract(run)
    assert run.spurious == []
    reasons = {FAILURE_REASON, *(given_up_reason(action.name, RETRY_ATTEMPTS) for action in task.actions)}
    assert run.status != "FAILURE" or run.failure_reason in reasons
    assert run.status == "FAILURE" or run.failure_reason is None
    return run


def longest_failure_streak(run: DriverRun) -> int:
    """The most failed attempts in a row of one action (starts in order, failures in order)."""
    failed, streak, longest, last = list(run.failed), 0, 0, None
    for name in run.started:
        if failed and failed[0] == name:
            failed.pop(0)
            streak = streak + 1 if name == last else 1
        else:
            streak = 0
        last = name
        longest = max(longest, streak)
    return longest


@pytest.mark.parametrize("fmt", ["btcpp", "btcpp-flat"])
@pytest.mark.parametrize(("kind", "arg"), POLICY_CASES, ids=lambda value: str(value))
def test_the_failure_policy_in_btcpp_4_10(kind, arg, fmt):
    """``obtea export`` (the policy, 5 retries) in 4.10: transient failures are retried to the
    goal at the optimal cost with no spurious start and no halt; an action that fails for good
    ends in root FAILURE with the reason on the blackboard when no other way is left."""
    _name, task, domain = load_case(kind, arg)
    result = plan(task)
    xml_text = export_tree(result.tree, task, fmt, domain)
    ticks = durations(task, len(arg))

    # every action's first attempt fails, on its last tick: each is started twice, in plan order
    failures = [PlannedFailure(name, at_tick=ticks[name]) for name in result.plan]
    run = policy_run(xml_text, task, domain, ticks, failures=failures)
    assert run.status == "SUCCESS" and run.goal_reached and run.cost == result.cost
    assert run.started == [name for name in result.plan for _ in (1, 2)]
    assert run.failed == result.plan == run.completed and run.halted == []

    # random transient failures: the goal at the optimal cost unless an action failed 5 times in a row
    failed_attempts = 0
    for seed in range(1, 11):
        run = policy_run(xml_text, task, domain, ticks, random_failures=(0.3, seed))
        failed_attempts += len(run.failed)
        if longest_failure_streak(run) < RETRY_ATTEMPTS:
            assert run.status == "SUCCESS" and run.goal_reached and run.cost == result.cost, seed
            assert run.completed == result.plan and run.halted == [], seed
    assert failed_attempts > 0



@pytest.mark.parametrize(("kind", "arg"), [("blocksworld", "p01"), ("hospital", "p01")], ids=lambda value: str(value))
def test_an_action_that_fails_for_good_ends_in_failure_with_the_reason_in_btcpp_4_10(kind, arg):
    """Each action of the plan in turn fails for good: the policy export tries it 5 times,
    halts nothing, and the root fails with ``obtea_failure`` on the blackboard (the goal is
    unreachable without that action: these domains have one way to it)."""
    _name, task, domain = load_case(kind, arg)
    result = plan(task)
    xml_text = export_tree(result.tree, task, "btcpp", domain)
    ticks = durations(task, len(arg))
    for name in result.plan:
        run = policy_run(xml_text, task, domain, ticks, failures=[PlannedFailure(name, permanent=True)])
        assert run.status == "FAILURE" and not run.goal_reached, name
        assert run.failure_reason == given_up_reason(name, RETRY_ATTEMPTS) and run.halted == []
        assert (run.failed + run.refused).count(name) == RETRY_ATTEMPTS and name not in run.completed


@pytest.mark.parametrize("failing", ["PutDown(Coffee,Table2)", "MoveTo(Table2)"])
def test_an_action_that_fails_for_good_in_the_cafe_ends_in_failure_naming_it_in_btcpp_4_10(failing):
    """The café tree leaves the failing action's branch (``MoveTo(Coffee)``) and comes back;
    the count on the blackboard goes on across the re-entries, so after 5 failures nothing
    more starts, nothing is halted, and the root fails with the reason naming the action."""
    _name, task, domain = load_case("cafe", "On(Coffee,Table2)")
    xml_text = export_tree(plan(task).tree, task, "btcpp", domain)
    run = run_task(xml_text, task, domain=domain, max_ticks=300, ticks=lambda _action: 2,
                   failures=[PlannedFailure(failing, permanent=True)])
    assert run.error is None and run.status == "FAILURE" and not run.goal_reached
    assert run.failure_reason == given_up_reason(failing, RETRY_ATTEMPTS) and run.halted == []
    assert (run.failed + run.refused).count(failing) == RETRY_ATTEMPTS and run.spurious == []


@pytest.mark.parametrize("failing", ["PutDown(Coffee,Table2)", "MoveTo(Table2)"])
def test_an_action_that_fails_for_good_in_the_cafe_ends_in_failure_in_btcpp_4_8(failing):
    """The same in the 4.8.2 that ``behaviortreepy`` bundles, ticking the exported XML."""
    _name, task, domain = load_case("cafe", "On(Coffee,Table2)")
    xml_text = export_tree(plan(task).tree, task, "btcpp", domain)
    world = SimulatedWorld(task, duration=lambda _action: 2, flaky=lambda action: action.name == failing)
    run = simulate(read_btcpp(xml_text), world, domain=domain, tick_limit=300)
    assert run.status.name == "FAILURE" and not world.goal_holds()
    assert sum(event == ("fail", failing) for event in world.events) == RETRY_ATTEMPTS
    assert not any(kind == "halt" for kind, _ in world.events)
