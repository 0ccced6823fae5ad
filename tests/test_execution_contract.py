"""The execution contract (docs/EXPORTS.md): exported trees ticked the ordinary way, never halted,
in BehaviorTree.CPP itself (behaviortreepy) and as live py_trees trees, over a simulated robot
whose actions take 1-5 ticks, fail, or have the world changed under them."""

from __future__ import annotations

import random

import pytest

from conftest import cafe_goal_texts
from export_helpers import planned_trees
from obtea.bt import ActionNode, Fallback, Node, Sequence, Status, execute, walk
from obtea.bt.btcpp_xml import read_btcpp
from obtea.bt.export.btcpp import guarded_tree, to_btcpp_xml
from obtea.bt.simulation import SimulatedWorld, TickRun
from obtea.domain.cafe import cafe_task, load_cafe_domain
from obtea.planning import plan
from obtea.strips import Task

pytest.importorskip("behaviortreepy")
from obtea.bt.btcpp_sim import simulate  # noqa: E402
from obtea.bt.export.pytrees import build_contract_tree, tick_contract  # noqa: E402

DOMAIN = load_cafe_domain()
#: Easy, medium and hard café goals, with disjunctions and negations.
GOALS = cafe_goal_texts()[::12]


def durations(seed: int):
    """Each action takes a fixed random 1-5 ticks."""
    table: dict[str, int] = {}
    rng = random.Random(seed)
    return lambda action: table.setdefault(action.name, rng.randint(1, 5))


def run_btcpp(tree: Node, task: Task, world: SimulatedWorld, **options) -> TickRun:
    document = read_btcpp(to_btcpp_xml(tree, task, DOMAIN))
    return simulate(document, world, domain=DOMAIN, **options)


def run_pytrees(tree: Node, task: Task, world: SimulatedWorld, **options) -> TickRun:
    return tick_contract(build_contract_tree(tree, world), world, **options)


RUNNERS = {"btcpp": run_btcpp, "py_trees": run_pytrees}


def assert_contract(run: TickRun) -> None:
    """SUCCESS exactly when the goal holds (as the tick begins), RUNNING before the last tick."""
    assert all(status is Status.RUNNING for status in run.statuses[:-1])
    assert [status is Status.SUCCESS for status in run.statuses] == run.goal_at_start


@pytest.mark.parametrize("runner", RUNNERS)
@pytest.mark.parametrize("goal", GOALS)
def test_multi_tick_actions_reach_the_goal_at_the_obtea_cost(goal, runner):
    task = cafe_task(goal=goal)
    result = plan(task)
    world = SimulatedWorld(task, duration=durations(len(goal)))
    got = RUNNERS[runner](result.tree, task, world)
    assert got.status is Status.SUCCESS
    assert_contract(got)
    assert world.metrics.actions == result.plan and world.metrics.cost == result.cost
    assert ("halt" not in {event for event, _ in world.events}), "a re-tick cancelled an action in progress"
    started = [a for event, a in world.events if event == "start"]
    assert started == result.plan  # every action started once, ticked on until done
    actions = {a.name: a for a in task.actions}
    assert got.ticks == sum(world.duration(actions[a]) for a in result.plan) + 1


def without(tree: Node, name: str) -> Node:
    """The tree with every node of action ``name`` replaced by a node that always fails."""
    if isinstance(tree, ActionNode):
        return Fallback([]) if tree.action.name == name else tree
    if isinstance(tree, (Fallback, Sequence)):
        return type(tree)([without(child, name) for child in tree.children])
    return tree


@pytest.mark.slow
@pytest.mark.parametrize("runner", RUNNERS)
def test_a_failed_action_makes_the_tree_take_the_next_branch(runner):
    """The first action fails for good on its second tick; the tree then does what obtea's tree
    does without that action: another branch, to the goal, or FAILURE when none applies."""
    outcomes = []
    for goal in [g for g in cafe_goal_texts() if "|" in g][:12]:
        task = cafe_task(goal=goal)
        result = plan(task)
        if not result.plan:
            continue
        first = result.plan[0]
        expected = execute(guarded_tree(without(result.tree, first), task), task.init, step_limit=60)
        if expected.status is Status.RUNNING:
            continue  # a loop in obtea's tree too
        world = SimulatedWorld(task, duration=lambda a: 3, failures={first: 2})
        got = RUNNERS[runner](result.tree, task, world, tick_limit=400)
        assert ("fail", first) in world.events and first not in world.metrics.actions
        assert got.status is expected.status and world.metrics.actions == expected.metrics.actions
        assert_contract(got)
        outcomes.append(got.status)
    assert Status.SUCCESS in outcomes and len(outcomes) >= 4


@pytest.mark.parametrize("runner", RUNNERS)
@pytest.mark.parametrize("goal", GOALS[1:6])
def test_a_perturbation_pre_empts_the_running_action(goal, runner):
    """While the second action runs, the world is set back to before the first one finished: the
    re-check halts the running action, the tree redoes the first, and still reaches the goal."""
    task = cafe_task(goal=goal)
    result = plan(task)
    assert len(result.plan) >= 2
    actions = {a.name: a for a in task.actions}
    world = SimulatedWorld(task, duration=lambda a: 3)
    done = {"yes": False}

    def perturb(_tick: int, w: SimulatedWorld) -> None:
        if not done["yes"] and w.running is not None and w.running.action.name == result.plan[1]:
            w.state = task.init
            done["yes"] = True

    got = RUNNERS[runner](result.tree, task, world, between_ticks=perturb)
    assert done["yes"] and ("halt", result.plan[1]) in world.events
    assert got.status is Status.SUCCESS
    assert_contract(got)
    assert world.metrics.actions == [result.plan[0], *result.plan]
    assert world.metrics.cost == result.cost + actions[result.plan[0]].cost


@pytest.mark.parametrize("runner", RUNNERS)
def test_the_goal_made_true_from_outside_ends_the_run(runner):
    task = cafe_task(goal="On(Coffee,Table1)")
    result = plan(task)
    goal_state = execute(result.tree, task.init).state
    world = SimulatedWorld(task, duration=lambda a: 4)
    got = RUNNERS[runner](result.tree, task, world, between_ticks=lambda t, w: setattr(w, "state", goal_state) if t == 2 else None)
    assert got.status is Status.SUCCESS and got.ticks == 3
    assert_contract(got)
    assert world.events[-1][0] == "halt"  # the action under way is stopped: the goal holds


@pytest.mark.parametrize("runner", RUNNERS)
def test_random_tasks_from_other_start_states(runner):
    """Planned trees of random tasks, started from states off the plan (multi-tick actions):
    the same actions and final status as obtea's guarded tree, FAILURE included."""
    statuses = set()
    for task, tree, state in planned_trees(range(12), starts=2):
        start = Task(task.atoms, task.actions, state, task.goal)
        expected = execute(guarded_tree(tree, start), state, step_limit=40)
        world = SimulatedWorld(start, duration=durations(len(statuses)))
        got = RUNNERS[runner](tree, start, world, tick_limit=300)
        if expected.status is Status.RUNNING:
            continue
        assert (got.status, world.metrics.actions) == (expected.status, expected.metrics.actions)
        assert_contract(got)
        statuses.add(got.status)
    assert statuses == {Status.SUCCESS, Status.FAILURE}


def test_every_action_of_a_planned_tree_is_kept_running():
    task = cafe_task(goal=GOALS[-1])
    xml_text = to_btcpp_xml(plan(task).tree, task, DOMAIN)
    document = read_btcpp(xml_text)
    parents = {id(child): parent for tree in document.trees.values() for parent in tree.iter() for child in parent}
    model_actions = {e.get("ID") for e in document.root.find("TreeNodesModel") if e.tag == "Action"}
    leaves = [leaf for leaf in document.leaves if leaf.id in model_actions]
    assert leaves and all(parents[id(leaf.element)].tag == "KeepRunningUntilFailure" for leaf in leaves)
    assert len(leaves) == sum(isinstance(n, ActionNode) for n in walk(plan(task).tree))
