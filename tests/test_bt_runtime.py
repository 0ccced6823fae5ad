"""Tick semantics and metrics of DESIGN §6, and the JSON/text forms of DESIGN §5."""

from __future__ import annotations

import pytest

from obtea.bt import (
    ActionNode,
    Condition,
    Fallback,
    Inverter,
    Metrics,
    Sequence,
    Status,
    execute,
    from_json,
    tick,
    to_json,
    to_text,
    tree_size,
)
from obtea.errors import ObteaError
from obtea.strips import Action, AtomTable, Task

TABLE = AtomTable(["p", "q", "r"])
P, Q, R = 0, 1, 2
MAKE_Q = Action("MakeQ", [P << 1], [Q], [], 3)
MAKE_R = Action("MakeR", [Q << 1], [R], [P], 4)
TASK = Task(TABLE, [MAKE_Q, MAKE_R], frozenset({P}))


def test_condition_checks_literals_in_order_and_stops_at_the_first_false() -> None:
    node = Condition([Q << 1, P << 1])  # sorted: p then q
    metrics = Metrics()
    assert tick(node, frozenset(), metrics)[0] is Status.FAILURE
    assert (metrics.condition_ticks, metrics.literal_checks, metrics.reference_condition_ticks) == (1, 1, 2)
    assert tick(node, frozenset({P, Q}), metrics)[0] is Status.SUCCESS
    assert (metrics.condition_ticks, metrics.literal_checks, metrics.reference_condition_ticks) == (2, 3, 4)


def test_negative_literals_hold_when_the_atom_is_absent() -> None:
    assert tick(Condition([(P << 1) | 1]), frozenset(), Metrics())[0] is Status.SUCCESS
    assert tick(Condition([(P << 1) | 1]), frozenset({P}), Metrics())[0] is Status.FAILURE


def test_action_fails_without_its_preconditions_and_runs_with_them() -> None:
    assert tick(ActionNode(MAKE_Q), frozenset(), Metrics()) == (Status.FAILURE, None)
    assert tick(ActionNode(MAKE_Q), frozenset({P}), Metrics()) == (Status.RUNNING, MAKE_Q)


def test_composites_are_reactive_and_inverter_swaps() -> None:
    tree = Fallback([Condition([R << 1]), Sequence([Condition([Q << 1]), ActionNode(MAKE_R)]), ActionNode(MAKE_Q)])
    assert tick(tree, frozenset({P}), Metrics()) == (Status.RUNNING, MAKE_Q)
    assert tick(tree, frozenset({P, Q}), Metrics()) == (Status.RUNNING, MAKE_R)
    assert tick(tree, frozenset({R}), Metrics())[0] is Status.SUCCESS
    assert tick(Inverter(Condition([R << 1])), frozenset(), Metrics())[0] is Status.SUCCESS
    assert tick(Inverter(ActionNode(MAKE_Q)), frozenset({P}), Metrics())[0] is Status.RUNNING


def test_execution_applies_effects_pays_costs_and_counts_ticks() -> None:
    tree = Fallback([Condition([R << 1]), Sequence([Condition([Q << 1]), ActionNode(MAKE_R)]), ActionNode(MAKE_Q)])
    run = execute(tree, frozenset({P}))
    assert run.reached and run.state == frozenset({Q, R})
    m = run.metrics
    assert (m.cost, m.steps, m.actions) == (7, 3, ["MakeQ", "MakeR"])
    # tick 1: r?, q? -> MakeQ; tick 2: r?, q? -> MakeR; tick 3: r? success
    assert (m.condition_ticks, m.literal_checks) == (5, 5)


def test_execution_stops_at_failure_and_at_the_step_limit() -> None:
    assert execute(Condition([R << 1]), frozenset()).status is Status.FAILURE
    loop = Action("Toggle", [], [P], [], 1)
    run = execute(Fallback([Condition([R << 1]), ActionNode(loop)]), frozenset(), step_limit=7)
    assert run.status is Status.RUNNING and run.metrics.steps == 7 and run.metrics.cost == 7


def test_json_form_matches_the_contract_and_reads_back() -> None:
    tree = Fallback([Condition([R << 1, (P << 1) | 1]), Sequence([Inverter(Condition([P << 1])), ActionNode(MAKE_Q)])])
    data = to_json(tree, TASK)
    assert data == {
        "type": "fallback",
        "children": [
            {"type": "condition", "literals": ["~p", "r"]},
            {"type": "sequence", "children": [
                {"type": "inverter", "child": {"type": "condition", "literals": ["p"]}},
                {"type": "action", "name": "MakeQ"},
            ]},
        ],
    }
    assert to_json(from_json(data, TASK), TASK) == data
    with pytest.raises(ObteaError, match="unknown action 'Nope'"):
        from_json({"type": "action", "name": "Nope"}, TASK)


def test_text_rendering_and_size() -> None:
    tree = Fallback([Condition([R << 1]), Sequence([Condition([Q << 1]), ActionNode(MAKE_R)])])
    assert to_text(tree, TASK) == "fallback\n  condition r\n  sequence\n    condition q\n    action MakeR\n"
    size = tree_size(tree)
    assert (size.nodes, size.conditions, size.actions, size.depth) == (5, 2, 1, 3)
