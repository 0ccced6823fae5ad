"""Graphviz export: the DOT drawing, SVG/PNG through `dot`, and a clear error without it."""

from __future__ import annotations

import re
import shutil
import xml.etree.ElementTree as ET

import pytest

from export_helpers import coffee_task, coffee_tree
from obtea.bt import Condition, Inverter, Sequence, tree_size, walk
from obtea.bt.export import dot
from obtea.errors import ObteaError

NODE = re.compile(r"^  (n\d+) \[(.*)\];$", re.MULTILINE)
EDGE = re.compile(r"^  (n\d+) -> (n\d+);$", re.MULTILINE)


def test_dot_draws_every_node_with_the_usual_shapes():
    task = coffee_task()
    tree = coffee_tree(task)
    text = dot.to_dot(tree, task)
    nodes = dict(NODE.findall(text))
    edges = EDGE.findall(text)
    size = tree_size(tree)
    assert len(nodes) == size.nodes and len(edges) == size.nodes - 1
    assert nodes["n0"].startswith('shape=box, label="?"')  # the root fallback
    conditions = [attrs for attrs in nodes.values() if "shape=ellipse" in attrs]
    actions = [attrs for attrs in nodes.values() if "rounded,filled" in attrs]
    assert len(conditions) == size.conditions and len(actions) == size.actions
    assert any('label="HandEmpty\\n~Exists(Coffee)"' in attrs for attrs in conditions)
    sequences = sum(isinstance(node, Sequence) for node in walk(tree))
    assert sum('label="→"' in attrs for attrs in nodes.values()) == sequences == 3
    # children keep their tick order: the goal condition is the root's first child
    assert edges[0] == ("n0", "n1") and 'label="On(Coffee,Table1)"' in nodes["n1"]


def test_inverters_are_diamonds_and_labels_are_escaped():
    task = coffee_task()
    tree = Sequence([Inverter(Condition([task.parse_literal("HandEmpty")]))])
    text = dot.to_dot(tree, task, graph_name='say "hi" \\')
    assert 'shape=diamond, label="¬"' in text
    assert text.startswith('digraph "say \\"hi\\" \\\\" {')


needs_dot = pytest.mark.skipif(shutil.which("dot") is None, reason="Graphviz dot is not installed")


@needs_dot
def test_svg_and_png_are_drawn_by_graphviz():
    task = coffee_task()
    text = dot.to_dot(coffee_tree(task), task)
    svg = dot.render(text, "svg").decode("utf-8")
    titles = ET.fromstring(svg).iter("{http://www.w3.org/2000/svg}text")
    assert "PutDown(Coffee,Table1)" in {t.text for t in titles}
    png = dot.render(text, "png")
    assert png.startswith(b"\x89PNG\r\n\x1a\n")


@needs_dot
def test_graphviz_failure_is_a_clear_error():
    with pytest.raises(ObteaError, match="Graphviz `dot` failed"):
        dot.render("digraph { n0 -> }", "svg")


def test_missing_dot_says_how_to_install_it(monkeypatch):
    monkeypatch.setattr(dot.shutil, "which", lambda name: None)
    with pytest.raises(ObteaError, match="apt-get install graphviz"):
        dot.render("digraph {}", "png")
