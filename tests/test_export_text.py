"""The indented text form reads back into the same tree; bad text is an error naming its line."""

from __future__ import annotations

import re

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from export_helpers import coffee_task, coffee_tree, random_tasks, random_trees
from obtea.bt import Fallback, Sequence, to_json, to_text
from obtea.bt.export.text import TreeTextError, read_text


def test_coffee_tree_reads_back():
    task = coffee_task()
    tree = coffee_tree(task)
    assert to_json(read_text(to_text(tree, task), task), task) == to_json(tree, task)


@pytest.mark.slow
@settings(max_examples=100, deadline=None)
@given(data=st.data(), indent=st.sampled_from(["  ", "    ", " "]))
def test_any_tree_reads_back(data, indent):
    task = data.draw(random_tasks())
    tree = data.draw(random_trees(task))
    text = to_text(tree, task, indent=indent)
    assert to_json(read_text(text, task), task) == to_json(tree, task)


def test_empty_composites_and_blank_lines():
    task = coffee_task()
    text = "sequence\n\n  fallback\n  sequence\n  condition true\n"
    tree = read_text(text, task)
    assert to_text(tree, task) == "sequence\n  fallback\n  sequence\n  condition true\n"
    assert isinstance(tree.children[0], Fallback) and isinstance(tree.children[1], Sequence)


@pytest.mark.parametrize(
    "text, message",
    [
        ("fallback\n  condition On(Coffee,Table)\n", "tree.txt:2: unknown atom 'On(Coffee,Table)'; did you mean On(Coffee,Table1)"),
        ("fallback\n  action MakeCofee\n", "tree.txt:2: unknown action 'MakeCofee'; did you mean MakeCoffee"),
        ("fallback\n    condition HandEmpty\n  condition HandEmpty\n", "tree.txt:3: indented by 2 spaces, but its siblings by 4"),
        ("inverter\n  condition HandEmpty\n  condition HandEmpty\n", "tree.txt:3: the inverter of line 1 has a second child"),
        ("sequence\n  inverter\n", "tree.txt:2: an inverter needs exactly one child"),
        ("condition HandEmpty\n  action MakeCoffee\n", "tree.txt:2: a condition (line 1) cannot have children"),
        ("fallbak\n", "tree.txt:1: unknown node 'fallbak'; expected one of fallback, sequence, inverter, condition, action (did you mean fallback?)"),
        ("condition HandEmpty\ncondition HandEmpty\n", "tree.txt:2: a second root node"),
        ("sequence now\n", "tree.txt:1: sequence takes no argument"),
        ("fallback\n\tcondition HandEmpty\n", "tree.txt:2: indent with spaces, not tabs"),
        ("condition HandEmpty & \n", "tree.txt:1: empty literal"),
        ("condition\n", "tree.txt:1: condition needs literals"),
        ("\n\n", "tree.txt: no tree"),
    ],
)
def test_errors_name_the_line(text, message):
    with pytest.raises(TreeTextError, match=re.escape(message)):
        read_text(text, coffee_task(), source="tree.txt")
