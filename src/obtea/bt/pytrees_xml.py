"""py_trees' XML, built by py_trees 2.6's own parser and ticked in py_trees over a simulated world.

``py_trees.parsers.behaviour_tree_xml`` builds the composites, decorators and sub-trees; every
leaf tag is bound to a leaf of this module, grounded in the world's task by its tag and
attributes (:class:`~obtea.bt.leaf_grounding.LeafGrounder`): a condition reads the world's
state, an action runs a multi-tick job (:class:`~obtea.bt.export.pytrees.RobotActionLeaf`),
a leaf that grounds to nothing fails. The tree is ticked like
:func:`~obtea.bt.btcpp_sim.simulate` ticks BehaviorTree.CPP.
"""

from __future__ import annotations

import functools
from pathlib import Path

import py_trees
from py_trees.parsers.behaviour_tree_xml import parse_behaviour_tree_xml
from py_trees.ports import PortsMixin

from ..errors import ObteaError
from .btcpp_xml import BtcppDocument, Leaf
from .export.pytrees import RobotActionLeaf, tick_contract
from .leaf_grounding import Grounded, LeafGrounder
from .simulation import SimulatedWorld, TickRun


class _ConditionLeaf(PortsMixin, py_trees.behaviour.Behaviour, register=False):
    INPUT_PORTS: dict = {}
    OUTPUT_PORTS: dict = {}

    def __init__(self, name: str, world: SimulatedWorld, atom: int | None):
        super().__init__(name=name)
        self.world = world
        self.atom = atom

    def update(self) -> py_trees.common.Status:
        if self.atom is None:  # grounds to nothing
            return py_trees.common.Status.FAILURE
        self.world.metrics.condition_ticks += 1
        holds = self.world.holds(self.atom << 1)
        return py_trees.common.Status.SUCCESS if holds else py_trees.common.Status.FAILURE


class _ActionLeaf(PortsMixin, RobotActionLeaf, register=False):
    INPUT_PORTS: dict = {}
    OUTPUT_PORTS: dict = {}

    def __init__(self, name: str, world: SimulatedWorld, grounded: Grounded):
        RobotActionLeaf.__init__(self, world, grounded.action)
        self.name = name  # the parser's unique instance name, not the action's


def _make_leaf(world: SimulatedWorld, grounder: LeafGrounder, *, name: str, behaviour_class_name: str, **ports: str):
    leaf = Leaf(None, "?", behaviour_class_name, dict(ports), None, "", 0)  # type: ignore[arg-type]
    grounded = grounder.ground(leaf)
    if isinstance(grounded, Grounded) and grounded.kind == "Action":
        return _ActionLeaf(name, world, grounded)
    return _ConditionLeaf(name, world, grounded.atom if isinstance(grounded, Grounded) else None)


class _GroundedLeaf(PortsMixin, py_trees.behaviour.Behaviour, register=False):
    """What the parser's registry names for every leaf tag: constructing it returns the
    grounded leaf made by ``maker`` (the parser insists on a PortsMixin class)."""

    INPUT_PORTS: dict = {}
    OUTPUT_PORTS: dict = {}

    def __new__(cls, *, maker, **kwargs):  # type: ignore[misc]
        return maker(**kwargs)


def simulate_pytrees_xml(
    path: str | Path,
    document: BtcppDocument,
    world: SimulatedWorld,
    grounder: LeafGrounder,
    *,
    tick_limit: int = 500,
) -> TickRun:
    """Build the file with py_trees' parser and tick it without stopping until it ends.

    py_trees' refusal to build the tree, and an error of one of its nodes while ticking (a
    ``Timeout`` whose ``duration`` is no number), are an :class:`ObteaError`.
    """
    maker = functools.partial(_make_leaf, world, grounder)
    registry = {leaf.id: functools.partial(_GroundedLeaf, maker=maker) for leaf in document.leaves}
    try:
        root = parse_behaviour_tree_xml(str(path), main_tree_id=document.main, node_registry=registry)
    except Exception as err:  # py_trees raises ValueError, TypeError, XMLParserError, ...
        raise ObteaError(f"py_trees refuses the tree: {err}") from None
    tree = py_trees.trees.BehaviourTree(root)
    try:
        run = tick_contract(tree, world, tick_limit)
    except Exception as err:  # py_trees' nodes use the file's parameters as given: TypeError, ...
        raise ObteaError(f"py_trees fails at tick {world.metrics.steps}: {err}") from None
    tree.interrupt()  # a run cut short by the limit stops its action
    return run

