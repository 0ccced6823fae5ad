"""The causal-graph order of the variables written for Fast Downward (the translator's)."""

from __future__ import annotations

from obtea.planning.causal_order import causal_order


def test_the_variables_others_depend_on_come_first() -> None:
    # 2 needs nothing, 1 needs 2, 0 needs 1: numbered backwards, ordered forwards
    operators = [([], [2]), ([2], [1]), ([1], [0])]
    assert causal_order(3, operators, goal=[0]) == [2, 1, 0]


def test_inside_a_cycle_the_goal_variable_comes_last() -> None:
    # 0 and 1 need each other; 1 is the goal's
    operators = [([0], [1]), ([1], [0]), ([0], [1])]
    assert causal_order(2, operators, goal=[1]) == [0, 1]
    assert causal_order(2, operators, goal=[0]) == [1, 0]


def test_inside_a_cycle_the_least_depended_on_comes_first() -> None:
    # arcs 0 -> 1 twice, 1 -> 0 once: 1 depends on 0 more than 0 on 1, so 0 goes first
    operators = [([0], [1]), ([0], [1]), ([1], [0])]
    assert causal_order(2, operators, goal=[]) == [0, 1]
    backwards = [([1], [0]), ([1], [0]), ([0], [1])]
    assert causal_order(2, backwards, goal=[]) == [1, 0]


def test_every_variable_appears_once() -> None:
    operators = [([3], [0, 1]), ([1], [3]), ([4], [2]), ([], [4])]
    order = causal_order(6, operators, goal=[0, 2])
    assert sorted(order) == list(range(6))
    assert order.index(4) < order.index(2) and order.index(3) < order.index(0) and order.index(1) < order.index(0)
