"""The evaluation protocol: demonstrations are chosen leave-one-goal-out, the rule is enforced on
what the interpreter actually used, and every shipped set is free of leaks (no real model)."""

from __future__ import annotations

import pytest

from intent_support import ScriptedBackend
from obtea.cli.bench_intent import evaluation_set
from obtea.domain.cafe import load_cafe_domain
from obtea.errors import ObteaError
from obtea.intent.dataset import Example
from obtea.intent.evaluation import (
    GoalOracle,
    ProtocolError,
    Setting,
    demonstrations_for,
    evaluate,
    evaluate_item,
    leave_goal_out,
)

CAFE = load_cafe_domain()


def items():
    """Four items, two pairs of which ask for the same goal in other words (and other syntax)."""
    return [
        Example("easy-1", "easy", "Switch both lights off.", "~Active(TubeLight) & ~Active(HallLight)"),
        Example("easy-2", "easy", "Neither light should be on, please switch them off.",
                "~(Active_TubeLight | Active_HallLight)"),
        Example("easy-3", "easy", "Please bring some crisps to table two.", "On(Chips,Table2)"),
        Example("easy-4", "easy", "Please bring some crisps to table three.", "On(Chips,Table3)"),
    ]


def test_leave_goal_out_drops_the_item_its_words_and_every_equivalent_goal():
    oracle = GoalOracle(CAFE)
    first, second, third, fourth = items()
    copy = Example("demo-easy-9", "easy", "  switch BOTH lights off. ", "Active(AC)")  # same words, other goal
    kept = leave_goal_out(first, [first, second, third, fourth, copy], oracle)
    assert kept == [third, fourth]  # easy-2 has the same goal in other words, syntax and shape
    assert leave_goal_out(third, items(), oracle) == [first, second, fourth]


def test_retrieved_demonstrations_never_share_the_items_goal():
    """The nearest sentence by TF-IDF is the one with the same goal; it must not be shown."""
    backend = ScriptedBackend(["~Active_TubeLight & ~Active_HallLight", "~Active_TubeLight",
                               "On_Chips_Table2", "On_Chips_Table3"])
    results = evaluate(items(), CAFE, backend, [Setting(3, retrieve=True, grammar=False, pipeline="legacy")])
    goals = {item.id: item.goal for item in items()}
    oracle = GoalOracle(CAFE)
    pool_goals = {example.id: example.goal for example in demonstrations_for(
        items()[0], items(), CAFE, Setting(3, retrieve=True))}
    for result in results:
        assert len(result.demonstrations) == 3
        for shown in result.demonstrations:
            shown_goal = goals.get(shown) or pool_goals.get(shown)
            assert shown_goal is not None
            assert not oracle.same_goal(shown_goal, goals[result.id]), (result.id, shown)
    assert "easy-2" not in results[0].demonstrations and "easy-1" not in results[1].demonstrations
    assert "easy-4" in results[2].demonstrations  # a similar sentence with another goal is fine
    system = backend.calls[0][0][0]["content"]
    assert "Neither light should be on" not in system


def test_a_demonstration_with_the_items_goal_is_refused():
    """Enforced on what the interpreter used, not only on the pool it was given."""
    item, same_goal = items()[0], items()[1]
    with pytest.raises(ProtocolError, match="leave-one-goal-out broken: item easy-1 .* demonstration easy-2"):
        evaluate_item(item, CAFE, ScriptedBackend(["Active_AC"]),
                      Setting(1, retrieve=True, grammar=False, pipeline="legacy"), pool=[same_goal])
    assert issubclass(ProtocolError, ObteaError)  # a one-line error on the command line


def test_fixed_demonstrations_are_filtered_too():
    oracle = GoalOracle(CAFE)
    fixed = demonstrations_for(items()[0], items(), CAFE, Setting(5))
    demo = fixed[0]
    twin = Example("easy-7", "easy", "Something else entirely.", demo.goal)
    assert demo not in demonstrations_for(twin, [twin], CAFE, Setting(5), oracle)
    assert len(demonstrations_for(twin, [twin], CAFE, Setting(5), oracle)) == len(fixed) - sum(
        oracle.same_goal(d.goal, twin.goal) for d in fixed)


@pytest.mark.slow
@pytest.mark.parametrize("name", ["test", "dev", "pddl-dev"])
def test_no_item_of_a_shipped_set_can_see_its_goal(name):
    domain, evaluated = evaluation_set(name)
    oracle = GoalOracle(domain)
    removed = 0
    for setting in (Setting(5, retrieve=True), Setting(5)):
        for item in evaluated:
            pool = demonstrations_for(item, evaluated, domain, setting, oracle)
            assert all(not oracle.same_goal(other.goal, item.goal) and other.id != item.id for other in pool)
            removed += sum(1 for other in evaluated if other.id != item.id) - sum(
                1 for other in pool if other.id in {e.id for e in evaluated})
    if name == "test":
        assert removed > 0  # the paper's set repeats goals ("I'd like a dessert at the bar" twice)


def test_named_sets_bring_their_domain_and_folders_need_one(tmp_path):
    domain, kitchen = evaluation_set("pddl-dev")
    assert domain.name == "kitchen" and len(kitchen) >= 15
    with pytest.raises(ObteaError, match="brings its own domain"):
        evaluation_set("dev", "examples/pddl/kitchen/domain.pddl")
    with pytest.raises(ObteaError, match="--set takes test, dev, pddl-dev or a folder"):
        evaluation_set("training")
    (tmp_path / "easy_instr_goal.txt").write_text("Instruction: Turn the AC on.\nGoal: Active(AC)\n")
    domain, custom = evaluation_set(str(tmp_path))
    assert domain.name == "cafe" and [item.id for item in custom] == ["custom-easy-1"]
