"""Live py_trees trees: same actions, cost and checks as obtea's runtime; the exported script runs."""

from __future__ import annotations

import subprocess
import sys

import py_trees
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from export_helpers import coffee_task, coffee_tree, planned_trees, random_tasks, random_trees
from obtea.bt import execute
from obtea.bt.export.pytrees import ActionLeaf, ConditionLeaf, build_tree, run, to_pytrees_script


def test_tree_is_built_from_memoryless_composites_and_world_leaves():
    task = coffee_task()
    tree, world = build_tree(coffee_tree(task), task)
    kinds = {type(node) for node in tree.root.iterate()}
    assert kinds == {py_trees.composites.Selector, py_trees.composites.Sequence, ConditionLeaf, ActionLeaf}
    assert all(not node.memory for node in tree.root.iterate() if isinstance(node, py_trees.composites.Composite))
    assert world.state == task.init


def test_coffee_tree_runs_like_obtea():
    task = coffee_task()
    expected = execute(coffee_tree(task), task.init)
    tree, world = build_tree(coffee_tree(task), task)
    got = run(tree, world)
    assert got.status is expected.status
    assert got.state == expected.state
    assert got.metrics == expected.metrics  # actions, cost, condition ticks, literal checks, steps


@pytest.mark.slow
@settings(max_examples=80, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(data=st.data())
def test_py_trees_agrees_with_obtea_on_random_trees(data):
    task = data.draw(random_tasks())
    node = data.draw(random_trees(task))
    expected = execute(node, task.init, step_limit=30)
    tree, world = build_tree(node, task)
    got = run(tree, world, step_limit=30)
    assert (got.status, got.state) == (expected.status, expected.state)
    assert got.metrics == expected.metrics


def test_exported_script_runs_and_executes_the_plan(tmp_path):
    task = coffee_task()
    script = tmp_path / "coffee_tree.py"
    script.write_text(to_pytrees_script(coffee_tree(task), task), encoding="utf-8")
    done = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    expected = execute(coffee_tree(task), task.init).metrics
    lines = done.stdout.splitlines()
    assert f"success after {expected.steps} ticks, cost {expected.cost:g}" in lines
    assert [line.strip() for line in lines[-len(expected.actions):]] == expected.actions
    assert "[o] Fallback" in done.stdout  # py_trees' own rendering of the tree


def test_py_trees_runs_planned_trees_like_obtea():
    cases = 0
    for task, node, state in planned_trees(range(40)):
        expected = execute(node, state, step_limit=50)
        tree, world = build_tree(node, task, state)
        got = run(tree, world, step_limit=50)
        assert (got.status, got.state, got.metrics) == (expected.status, expected.state, expected.metrics)
        cases += 1
    assert cases >= 60
