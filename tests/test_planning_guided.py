"""Plan-guided expansion (``--search guided``): the optimum of an independent brute force, a tree
that reaches the goal, optimal from every state it covers, with either forward engine."""

from __future__ import annotations

import math
import os
import tempfile

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from obtea.bt import execute
from obtea.cli.main import main
from obtea.errors import ObteaError, UnreachableGoalError
from obtea.logic import Atom, Literal, Or, dnf_formula
from obtea.planning import forward, guided, plan
from obtea.planning.guided import DEFAULT_EXTRA_TIME_SHARE, ExtraBudget, spine
from obtea.planning.sas import relevant, task_to_sas
from obtea.strips import Action, AtomTable, Task
from random_tasks import all_states, brute_force_cost, random_grouped_task, random_task

SEEDS = st.integers(min_value=0, max_value=2**32 - 1)
SOME = settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])
FEW = settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])

needs_fast_downward = pytest.mark.skipif(not forward._fast_downward_installed(),
                                         reason="Fast Downward (up-fast-downward) is not installed")


@pytest.fixture
def own_astar(monkeypatch):
    """The forward plan from obtea's A*, as on a machine without Fast Downward."""
    monkeypatch.setenv(forward.ENGINE_VARIABLE, "astar")


def _check_optimal(task: Task, engine: str) -> None:
    optimum = brute_force_cost(task, task.goal)
    if optimum is None:
        with pytest.raises(UnreachableGoalError):
            plan(task, search="guided")
        return
    result = plan(task, search="guided")
    assert result.cost == pytest.approx(optimum)
    run = execute(result.tree, task.init)
    assert run.reached and run.metrics.cost == pytest.approx(optimum)
    assert run.metrics.actions == result.plan
    if optimum > 0:
        assert result.stats["forward_planner"] == engine
        assert result.stats["forward_cost"] == pytest.approx(optimum)


@SOME
@given(SEEDS)
def test_guided_by_obteas_astar_executes_the_brute_force_optimum(own_astar, seed: int) -> None:
    _check_optimal(random_task(seed), "astar")


@pytest.mark.slow
@needs_fast_downward
@FEW
@given(SEEDS)
def test_guided_by_fast_downward_executes_the_brute_force_optimum(seed: int) -> None:
    _check_optimal(random_task(seed), "fast-downward")


@SOME
@given(SEEDS, st.sampled_from([0, 3, 1000, ExtraBudget(per_step=2), ExtraBudget(per_step=10, time_share=1.0)]))
def test_the_guided_tree_reaches_the_goal_from_every_state_it_covers(own_astar, seed: int,
                                                                     extra: int | ExtraBudget) -> None:
    """From every state one of its conditions covers the tree reaches the goal; from every state
    along the plan it pays the optimum (elsewhere the cheapest route may be one it never grew)."""
    task = random_task(seed)
    if brute_force_cost(task, task.goal) in (None, 0.0):
        return
    result = plan(task, search="guided", extra_conditions=extra, compaction_depth=0)
    (search,) = result.subgoals
    term_goal = dnf_formula(([_literal(task, lit) for lit in sorted(search.term)],))
    covered = [search.term, *(c for c, _ in search.pairs)]
    for state in all_states(task):
        if any(all(((lit >> 1) in state) != bool(lit & 1) for lit in c) for c in covered):
            run = execute(search.tree, state)
            assert run.reached
            assert run.metrics.cost >= brute_force_cost(task, term_goal, state) - 1e-9
    state = task.init
    by_name = {action.name: action for action in task.actions}
    for name in result.plan:
        state = by_name[name].apply(state) if by_name[name].applicable(state) else state
        run = execute(result.tree, state)
        assert run.reached and run.metrics.cost == pytest.approx(brute_force_cost(task, task.goal, state))


def _literal(task: Task, lit: int) -> Literal:
    return Literal(Atom.from_text(task.atoms.name(lit >> 1)), not lit & 1)


def _chain(n: int) -> Task:
    """p0 -> p1 -> ... -> pn by one step each, and a detour through q for every step."""
    names = [f"p{i}" for i in range(n + 1)] + [f"q{i}" for i in range(n)]
    table = AtomTable(names)
    actions = []
    for i in range(n):
        actions.append(Action(f"step{i}", [i << 1], [i + 1], [i], 2))
        actions.append(Action(f"away{i}", [i << 1], [n + 1 + i], [i], 1))
        actions.append(Action(f"back{i}", [(n + 1 + i) << 1], [i + 1], [n + 1 + i], 1))
    return Task(table, actions, frozenset({0}), Atom(f"p{n}"))


def test_the_extra_conditions_bound_what_is_expanded_beyond_the_spine(own_astar) -> None:
    task = _chain(6)
    bare = plan(task, search="guided", extra_conditions=0)
    wider = plan(task, search="guided", extra_conditions=3)
    full = plan(task)
    assert bare.cost == wider.cost == full.cost == 12
    spine_length = len(bare.subgoals[0].pairs)
    assert spine_length == bare.stats["forward_length"] == len(bare.plan)
    assert len(wider.subgoals[0].pairs) == spine_length + 3


def test_a_budget_per_step_scales_the_extra_conditions_with_the_plan(own_astar) -> None:
    short, long = _chain(3), _chain(6)
    for task, steps in ((short, 3), (long, 6)):
        result = plan(task, search="guided", extra_conditions=ExtraBudget(per_step=0.5))
        assert result.cost == 2 * steps
        assert len(result.subgoals[0].pairs) == steps + math.ceil(0.5 * steps)
        assert result.stats["extra_budget"] == "0.5/step"


def test_a_time_share_of_zero_keeps_the_spine_alone(own_astar) -> None:
    task = _chain(6)
    result = plan(task, search="guided", extra_conditions=ExtraBudget(per_step=100, time_share=0))
    assert result.cost == 12 and len(result.subgoals[0].pairs) == 6
    assert execute(result.tree, task.init).metrics.cost == 12


def test_a_plan_found_near_the_time_limit_keeps_the_spine_alone(own_astar, monkeypatch) -> None:
    """The extras take at most half of what the limits leave: with nothing left, none."""
    monkeypatch.setattr(guided, "time_left", lambda budget: 0.0)
    task = _chain(6)
    result = plan(task, search="guided", extra_conditions=ExtraBudget(per_step=100, time_share=None))
    assert result.cost == 12 and len(result.subgoals[0].pairs) == 6
    monkeypatch.setattr(guided, "time_left", lambda budget: 1000.0)
    assert len(plan(task, search="guided", extra_conditions=ExtraBudget(per_step=100, time_share=None))
               .subgoals[0].pairs) > 6


def test_the_budget_is_read_as_the_options_spell_it() -> None:
    assert ExtraBudget.parse("1000", "none") == ExtraBudget(conditions=1000)
    assert ExtraBudget.parse("10/step") == ExtraBudget(per_step=10, time_share=DEFAULT_EXTRA_TIME_SHARE)
    assert ExtraBudget.parse("2.5 / step", "0.5") == ExtraBudget(per_step=2.5, time_share=0.5)
    for conditions, share in (("ten", "1"), ("1.5", "1"), ("-3", "1"), ("10/step", "fast"), ("10", "-1"),
                              ("10", "inf")):
        with pytest.raises(ObteaError, match="--extra-"):
            ExtraBudget.parse(conditions, share)


def test_plan_refuses_a_malformed_budget_in_one_line(capsys) -> None:
    code = main(["plan", "--problem", "examples/coffee.json", "--search", "guided", "--extra-conditions", "lots"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code != 0 and len(err) == 1 and "--extra-conditions" in err[0] and "'lots'" in err[0]


def test_the_spine_skips_steps_the_rest_of_the_plan_does_not_need() -> None:
    useful = Action("useful", [], [0], [], 3)
    idle = Action("idle", [], [2], [], 0)
    pairs = spine(frozenset({0 << 1}), [idle, useful, idle], frozenset())
    assert [action.name for _, _, action in pairs] == ["useful"]
    assert pairs[-1][0] == 3


def test_without_fast_downward_the_forward_plan_is_obteas_astar(monkeypatch) -> None:
    monkeypatch.delenv(forward.ENGINE_VARIABLE, raising=False)
    monkeypatch.setattr(forward, "_fast_downward_installed", lambda: False)
    result = plan(_chain(3), search="guided")
    assert result.stats["forward_planner"] == "astar" and result.cost == 6


def test_an_unknown_forward_engine_is_refused(monkeypatch) -> None:
    monkeypatch.setenv(forward.ENGINE_VARIABLE, "lama")
    with pytest.raises(ObteaError, match="unknown forward planner 'lama'"):
        plan(_chain(2), search="guided")


def test_an_unreachable_goal_is_reported_as_such(own_astar) -> None:
    task = Task(AtomTable(["a", "b"]), [Action("make-a", [], [0], [], 1)], frozenset(), Atom("b"))
    with pytest.raises(UnreachableGoalError):
        plan(task, search="guided")


@needs_fast_downward
def test_fast_downwards_steps_map_to_the_ground_action_they_name_and_leave_no_files(monkeypatch, tmp_path) -> None:
    # two ground actions share a name (as conditional-effect variants do) and differ in effect;
    # the goal has two terms, the cheaper one needing the second variant
    table = AtomTable(["at", "x", "y", "z"])
    actions = [Action("go", [0 << 1], [1], [0], 4), Action("go", [0 << 1], [2], [0], 1),
               Action("finish", [2 << 1], [3], [], 1)]
    task = Task(table, actions, frozenset({0}), Or((Atom("x"), Atom("z"))))
    monkeypatch.setenv(forward.ENGINE_VARIABLE, "fast-downward")
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    result = plan(task, search="guided")
    assert result.stats["forward_planner"] == "fast-downward"
    assert result.cost == 2 and result.plan == ["go", "finish"]
    assert os.listdir(tmp_path) == []


@needs_fast_downward
def test_fractional_costs_are_scaled_for_fast_downward(monkeypatch) -> None:
    task = _chain(3).with_actions([Action(a.name, a.pre, a.add, a.delete, a.cost / 4) for a in _chain(3).actions])
    monkeypatch.setenv(forward.ENGINE_VARIABLE, "fast-downward")
    result = plan(task, search="guided")
    assert result.cost == pytest.approx(1.5) == plan(task).cost


def test_bt_expansion_refuses_a_search_order(capsys) -> None:
    code = main(["plan", "--problem", "examples/coffee.json", "--algorithm", "bt-expansion", "--search", "astar"])
    err = capsys.readouterr().err.strip().splitlines()
    assert code != 0
    assert len(err) == 1 and "BT Expansion" in err[0] and "--search astar" in err[0]


def test_fast_downward_is_given_only_the_part_of_the_task_relevant_to_the_goal() -> None:
    table = AtomTable(["key", "door", "lamp", "light"])
    actions = [Action("take-key", [], [0], [], 1), Action("open", [0 << 1], [1], [0], 1),
               Action("switch", [], [3], [], 1), Action("buy-lamp", [], [2], [], 1)]
    task = Task(table, actions, frozenset(), Atom("door"))
    atoms, chosen = relevant(task, frozenset({1 << 1}))
    assert atoms == [0, 1] and chosen == [0, 1]
    text = task_to_sas(task, frozenset({1 << 1}))
    assert "a2" not in text.split() and "a3" not in text.split() and "Atom light" not in text


def test_fast_downward_is_not_given_atoms_the_goal_does_not_depend_on() -> None:
    # "noise" is read by "jingle", a relevant action (it needs the key and gives it again) that
    # changes nothing the door needs; a variable for noise would split every state in two
    # (the translator leaves such atoms out, and the actions that change only them)
    table = AtomTable(["key", "door", "noise", "echo"])
    actions = [Action("take-key", [], [0, 2], [], 1), Action("open", [0 << 1], [1], [0], 1),
               Action("jingle", [0 << 1, 2 << 1], [0, 3], [], 1)]
    task = Task(table, actions, frozenset(), Atom("door"))
    atoms, chosen = relevant(task, frozenset({1 << 1}))
    assert atoms == [0, 1, 2] and chosen == [0, 1, 2]
    words = task_to_sas(task, frozenset({1 << 1})).split()
    assert words.count("begin_variable") == 2 and "noise" not in words and "echo" not in words
    assert "a0" in words and "a1" in words and "a2" not in words


@needs_fast_downward
def test_fast_downward_keeps_the_atoms_an_action_towards_the_goal_reads(monkeypatch) -> None:
    # "noise" only matters through "force", which needs it: the pruned task keeps it, and
    # the plan through it is the full task's optimum
    table = AtomTable(["key", "door", "noise", "echo"])
    actions = [Action("take-key", [], [0, 2, 3], [], 1), Action("open", [0 << 1], [1], [0], 3),
               Action("force", [2 << 1], [1], [2], 1)]
    task = Task(table, actions, frozenset(), Atom("door"))
    assert "echo" not in task_to_sas(task, frozenset({1 << 1}))
    monkeypatch.setenv(forward.ENGINE_VARIABLE, "fast-downward")
    result = plan(task, search="guided")
    assert result.cost == 2 == brute_force_cost(task, task.goal)
    assert result.plan == ["take-key", "force"]


@pytest.mark.slow
@needs_fast_downward
@FEW
@given(SEEDS)
def test_fast_downward_on_mutex_groups_as_variables_plans_the_brute_force_optimum(seed: int) -> None:
    _check_optimal(random_grouped_task(seed), "fast-downward")


def test_a_mutex_group_becomes_one_variable_of_the_task_fast_downward_gets() -> None:
    table = AtomTable(["at-a", "at-b", "at-c", "lit"])
    actions = [Action("go-ab", [0 << 1], [1], [0], 1), Action("go-bc", [1 << 1], [2], [1], 1),
               Action("light", [2 << 1], [3], [], 1)]
    task = Task(table, actions, frozenset({0}), Atom("lit"), (frozenset({0, 1, 2}),))
    text = task_to_sas(task, frozenset({3 << 1}), groups=task.mutex_groups)
    lines = text.splitlines()
    assert lines.count("begin_variable") == 2
    place = lines.index("Atom at-a")
    assert lines[place - 1] == "3" and lines[place:place + 3] == ["Atom at-a", "Atom at-b", "Atom at-c"]
    assert "<none of those>" not in lines  # the robot is always somewhere
    go_ab = lines.index("a0")  # one effect: the place from a to b
    assert lines[go_ab + 1:go_ab + 4] == ["0", "1", "0 0 0 1"]


def test_a_mutex_group_stays_binary_where_a_variable_cannot_say_what_the_actions_do() -> None:
    # "reset" empties the group without knowing which atom held: a conditional effect
    table = AtomTable(["at-a", "at-b", "lit"])
    actions = [Action("go-ab", [0 << 1], [1], [0], 1), Action("light", [1 << 1], [2], [], 1),
               Action("reset", [], [], [0, 1], 1), Action("start", [(0 << 1) | 1, (1 << 1) | 1], [0], [], 1)]
    task = Task(table, actions, frozenset({0}), Atom("lit"), (frozenset({0, 1}),))
    lines = task_to_sas(task, frozenset({2 << 1}), groups=task.mutex_groups).splitlines()
    assert "<none of those>" not in lines and "NegatedAtom at-a" in lines and "NegatedAtom at-b" in lines


@needs_fast_downward
def test_an_action_that_empties_a_mutex_group_leaves_none_of_its_atoms_true(monkeypatch) -> None:
    # after "jump" the robot is nowhere: "collect" needs it back at a, through dear "return"
    table = AtomTable(["at-a", "at-b", "ticket", "coin"])
    actions = [Action("jump", [0 << 1], [2], [0], 1), Action("return", [], [0], [1], 5),
               Action("collect", [0 << 1, 2 << 1], [3], [], 1), Action("walk", [0 << 1], [1], [0], 1),
               Action("collect-at-b", [1 << 1, 2 << 1], [3], [], 10)]
    task = Task(table, actions, frozenset({0}), Atom("coin"), (frozenset({0, 1}),))
    assert "<none of those>" in task_to_sas(task, frozenset({3 << 1}), groups=task.mutex_groups).splitlines()
    monkeypatch.setenv(forward.ENGINE_VARIABLE, "fast-downward")
    result = plan(task, search="guided")
    assert result.cost == 7 == brute_force_cost(task, task.goal)
    assert result.plan == ["jump", "return", "collect"]


def test_an_action_needing_two_atoms_of_a_mutex_group_is_not_given_to_fast_downward() -> None:
    # "teleport" needs the robot at a and at b: no reachable state has both, so it is left out,
    # and so is "charge", which only "teleport" needed ("power" matters to nothing else)
    table = AtomTable(["at-a", "at-b", "lit", "power"])
    actions = [Action("go-ab", [0 << 1], [1], [0], 1), Action("light", [1 << 1], [2], [], 5),
               Action("teleport", [0 << 1, 1 << 1, 3 << 1], [2], [], 1), Action("charge", [], [3], [], 1)]
    task = Task(table, actions, frozenset({0}), Atom("lit"), (frozenset({0, 1}),))
    words = task_to_sas(task, frozenset({2 << 1}), groups=task.mutex_groups).split()
    assert "a0" in words and "a1" in words and "a2" not in words and "a3" not in words
    assert "power" not in words
    # without the group the action may apply as far as the written task knows: it stays
    assert "a2" in task_to_sas(task, frozenset({2 << 1})).split()


def _operator_names(sas_text: str) -> list[str]:
    lines = sas_text.splitlines()
    return [lines[i + 1] for i, line in enumerate(lines) if line == "begin_operator"]


@needs_fast_downward
def test_the_written_hanoi_task_has_the_operators_of_fast_downwards_translator(tmp_path) -> None:
    # hanoi's static facts let a disc go onto itself: the translator's relaxed reachability keeps
    # move(d1,d1,d2), which needs clear(d1) and on(d1,d1), two atoms of one mutex group
    import subprocess
    import sys

    from obtea.domain import ground, load_domain
    from obtea.domain.pddl import fast_downward
    from obtea.logic import dnf

    folder = os.path.join(os.path.dirname(__file__), "data", "pddl", "ipc", "hanoi")
    domain, problem = os.path.join(folder, "domain.pddl"), os.path.join(folder, "pfile3.pddl")
    task = ground(load_domain(domain, problem))
    names = task.atoms.names()
    self_moves = [a for a in task.actions if a.name.startswith("move(d1,d1,")]
    assert self_moves and all({"clear(d1)", "on(d1,d1)"} <= {names[lit >> 1] for lit in a.pre} for a in self_moves)
    written, goal = forward._single_goal_task(task, task.conditions(dnf(task.goal)))
    ours = [written.actions[int(name[1:])].name for name in _operator_names(
        task_to_sas(written, goal, groups=task.mutex_groups))]
    subprocess.run([sys.executable, str(fast_downward._driver_path()), "--sas-file", "output.sas", "--translate",
                    domain, problem], cwd=tmp_path, check=True, capture_output=True)
    theirs = [f"{words[0]}({','.join(words[1:])})" for words in
              (name.split() for name in _operator_names((tmp_path / "output.sas").read_text()))]
    assert ours == theirs  # the same operators, in the same order
    assert not any(name.split("(")[1].split(",")[0] == name.split(",")[1] for name in ours)
