"""Live py_trees behaviour trees whose leaves read and change a simulated world.

:func:`build_tree` turns an obtea tree into a ``py_trees.trees.BehaviourTree`` made of
memory-less ``Selector`` / ``Sequence`` composites (``memory=False``), ``decorators.Inverter``
and two leaf classes that call back into a :class:`World`: :class:`ConditionLeaf` checks its
literals in order against the world's state, :class:`ActionLeaf` executes its ground action
at once (effects applied, cost paid) and returns RUNNING, or FAILURE when its preconditions
do not hold. A RUNNING child ends the tick of every memory-less composite above it, so one
py_trees tick is exactly one tick of obtea's runtime, and the leaves count the same metrics
(:class:`~obtea.bt.Metrics`) as :func:`obtea.bt.execute`.

:func:`build_contract_tree` builds the same tree under the execution contract of the
BehaviorTree.CPP export (docs/EXPORTS.md): a goal guard ``Selector(goal, SuccessIsFailure(plan))``
at the root and every action a :class:`RobotActionLeaf` inside ``SuccessIsRunning``, whose
execution takes several ticks in a :class:`~obtea.bt.simulation.SimulatedWorld`, may fail,
and is stopped (``terminate(INVALID)``) when a re-check pre-empts it.

py_trees has no file format: :func:`to_pytrees_script` writes a small runnable Python
script that rebuilds the tree with :class:`TreeBuilder` over the actions it uses, ticks it
and prints what it did — a starting point for wiring the leaves to a real robot.
"""

from __future__ import annotations

import pprint
from collections.abc import Iterable

import py_trees

from ...errors import ObteaError, UnknownNameError
from ...strips import Action, State, Task, literal_holds, task_to_json
from ...suggest import closest_names
from ..nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence, tree_size, walk
from ..runtime import Execution, Metrics, Status
from ..simulation import ActionJob, SimulatedWorld, TickRun, tick_loop

_STATUS = {
    py_trees.common.Status.SUCCESS: Status.SUCCESS,
    py_trees.common.Status.FAILURE: Status.FAILURE,
    py_trees.common.Status.RUNNING: Status.RUNNING,
}


class World:
    """The simulated closed-world state that the leaves read and change, and the run's metrics."""

    def __init__(self, task: Task, state: State | None = None):
        self.task = task
        self.state: State = task.init if state is None else state
        self.metrics = Metrics()


class ConditionLeaf(py_trees.behaviour.Behaviour):
    """SUCCESS when all its signed literals hold in the world, checked in order (short-circuit)."""

    def __init__(self, world: World, literals: Iterable[int]):
        self.world = world
        self.literals = tuple(literals)
        texts = [world.task.atoms.literal_text(lit) for lit in self.literals]
        super().__init__(" & ".join(texts) or "true")

    def update(self) -> py_trees.common.Status:
        metrics = self.world.metrics
        metrics.condition_ticks += 1
        metrics.reference_condition_ticks += len(self.literals)
        for lit in self.literals:
            metrics.literal_checks += 1
            if not literal_holds(lit, self.world.state):
                return py_trees.common.Status.FAILURE
        return py_trees.common.Status.SUCCESS


class ActionLeaf(py_trees.behaviour.Behaviour):
    """Executes its ground action in the world and returns RUNNING; FAILURE when not applicable."""

    def __init__(self, world: World, action: Action):
        super().__init__(action.name)
        self.world = world
        self.action = action

    def update(self) -> py_trees.common.Status:
        world = self.world
        if not self.action.applicable(world.state):
            return py_trees.common.Status.FAILURE
        world.state = self.action.apply(world.state)
        world.metrics.cost += self.action.cost
        world.metrics.actions.append(self.action.name)
        return py_trees.common.Status.RUNNING


class RobotActionLeaf(py_trees.behaviour.Behaviour):
    """An action that takes time: started, RUNNING while its job runs, SUCCESS or FAILURE at the end.

    The job comes from a :class:`~obtea.bt.simulation.SimulatedWorld`; when a composite
    above stops the leaf while it runs (``terminate(INVALID)``), the job is halted.
    """

    def __init__(self, world: SimulatedWorld, action: Action):
        super().__init__(action.name)
        self.world = world
        self.action = action
        self.job: ActionJob | None = None

    def initialise(self) -> None:
        self.job = None

    def update(self) -> py_trees.common.Status:
        if self.job is None:
            self.job = self.world.job(self.action)
            status = self.job.start()
        else:
            status = self.job.running()
        return _PY_TREES[status]

    def terminate(self, new_status: py_trees.common.Status) -> None:
        if new_status == py_trees.common.Status.INVALID and self.job is not None:
            self.job.halt()


_PY_TREES = {status: py for py, status in _STATUS.items()}


class TreeBuilder:
    """Makes py_trees behaviours bound to one :class:`World`, by hand or from an obtea tree."""

    def __init__(self, world: World):
        self.world = world
        self._actions = {action.name: action for action in world.task.actions}

    def fallback(self, *children: py_trees.behaviour.Behaviour) -> py_trees.composites.Selector:
        return py_trees.composites.Selector("Fallback", memory=False, children=list(children))

    def sequence(self, *children: py_trees.behaviour.Behaviour) -> py_trees.composites.Sequence:
        return py_trees.composites.Sequence("Sequence", memory=False, children=list(children))

    def inverter(self, child: py_trees.behaviour.Behaviour) -> py_trees.decorators.Inverter:
        return py_trees.decorators.Inverter("Inverter", child)

    def condition(self, *literals: str) -> ConditionLeaf:
        """A condition on literals written ``P(a)`` or ``~P(a)``, checked in the given order."""
        atoms = self.world.task.atoms
        signed = []
        for text in literals:
            name = text.strip().removeprefix("~").strip()
            signed.append((atoms.intern(name) << 1) | int(text.strip().startswith("~")))
        return ConditionLeaf(self.world, signed)

    def action(self, name: str) -> ActionLeaf:
        if name not in self._actions:
            raise UnknownNameError("action", name, closest_names(name, self._actions))
        return ActionLeaf(self.world, self._actions[name])

    def build(self, node: Node, robot: bool = False) -> py_trees.behaviour.Behaviour:
        """The py_trees behaviour of an obtea tree (its literal order kept).

        With ``robot`` actions are :class:`RobotActionLeaf` inside ``SuccessIsRunning`` (the
        world must then be a :class:`~obtea.bt.simulation.SimulatedWorld`).
        """
        if isinstance(node, Condition):
            return ConditionLeaf(self.world, node.literals)
        if isinstance(node, ActionNode):
            if robot:
                leaf = RobotActionLeaf(self.world, node.action)
                return py_trees.decorators.SuccessIsRunning("SuccessIsRunning", leaf)
            return ActionLeaf(self.world, node.action)
        if isinstance(node, Inverter):
            return self.inverter(self.build(node.child, robot))
        if isinstance(node, Fallback):
            return self.fallback(*(self.build(child, robot) for child in node.children))
        if isinstance(node, Sequence):
            return self.sequence(*(self.build(child, robot) for child in node.children))
        raise TypeError(f"not a behavior-tree node: {node!r}")


def build_tree(tree: Node, task: Task, state: State | None = None) -> tuple[py_trees.trees.BehaviourTree, World]:
    """A live py_trees tree of ``tree`` and the world (from ``state``, default ``task.init``) it acts on."""
    world = World(task, state)
    return py_trees.trees.BehaviourTree(TreeBuilder(world).build(tree)), world


def build_contract_tree(tree: Node, world: SimulatedWorld) -> py_trees.trees.BehaviourTree:
    """``tree`` under the execution contract, acting on ``world`` (guarded when the task has a goal)."""
    builder = TreeBuilder(world)
    plan = builder.build(tree, robot=True)
    task = world.task
    if task.goal is None:
        return py_trees.trees.BehaviourTree(plan)
    goal = builder.fallback(*(ConditionLeaf(world, sorted(term)) for term in task.goal_terms()))
    guard = builder.fallback(goal, py_trees.decorators.SuccessIsFailure("no success without the goal", plan))
    return py_trees.trees.BehaviourTree(guard)


def tick_contract(
    tree: py_trees.trees.BehaviourTree, world: SimulatedWorld, tick_limit: int = 500, between_ticks=None
) -> TickRun:
    """Tick a :func:`build_contract_tree` tree without ever stopping it (see :func:`~obtea.bt.simulation.tick_loop`)."""
    def tick_once() -> Status:
        tree.tick()
        return _STATUS.get(tree.root.status, Status.FAILURE)

    return tick_loop(tick_once, world, tick_limit, between_ticks)


def run(tree: py_trees.trees.BehaviourTree, world: World, step_limit: int = 500) -> Execution:
    """Tick until the root returns SUCCESS or FAILURE, or ``step_limit`` ticks (as :func:`obtea.bt.execute`)."""
    status = Status.RUNNING
    while world.metrics.steps < step_limit:
        world.metrics.steps += 1
        tree.tick()
        status = _STATUS.get(tree.root.status, Status.FAILURE)
        if status is not Status.RUNNING:
            break
    return Execution(status, world.state, world.metrics)


# Python's parser refuses more than 200 nested parentheses; the script nests one per level.
_MAX_SCRIPT_DEPTH = 150

_SCRIPT_HEAD = '''\
#!/usr/bin/env python3
"""A py_trees behaviour tree exported by obtea ({name}).

Run it (with obtea installed) to tick the tree over obtea's simulated world and print the
actions it executes. To drive a robot, give TreeBuilder leaves that talk to it instead.
"""

import py_trees

from obtea.bt.export.pytrees import TreeBuilder, World, run
from obtea.strips.problem_file import problem_from_json

# The initial state and the actions the tree uses, as a problem file (JSON) object.
PROBLEM = {problem}


def create_tree(world: World) -> py_trees.trees.BehaviourTree:
    b = TreeBuilder(world)
    root = {root}
    return py_trees.trees.BehaviourTree(root)


if __name__ == "__main__":
    world = World(problem_from_json(PROBLEM, source="PROBLEM"))
    tree = create_tree(world)
    print(py_trees.display.unicode_tree(tree.root))
    execution = run(tree, world)
    print(f"{{execution.status.value}} after {{execution.metrics.steps}} ticks, cost {{execution.metrics.cost:g}}")
    for name in execution.metrics.actions:
        print("  " + name)
'''


def to_pytrees_script(tree: Node, task: Task) -> str:
    """A runnable Python script that rebuilds ``tree`` as a live py_trees tree and ticks it."""
    depth = tree_size(tree).depth
    if depth > _MAX_SCRIPT_DEPTH:
        raise ObteaError(
            f"the tree is {depth} levels deep, too deep for a py_trees script "
            f"(at most {_MAX_SCRIPT_DEPTH}); export it as json or text instead"
        )
    used = {node.action.name for node in walk(tree) if isinstance(node, ActionNode)}
    data = task_to_json(task)
    problem = {
        "name": task.name,
        "actions": [record for record in data["actions"] if record["name"] in used],
        "init": data["init"],
    }
    text = pprint.pformat(problem, indent=1, width=100, sort_dicts=False)
    return _SCRIPT_HEAD.format(name=task.name, problem=text, root=_expression(tree, task, 1))


def _expression(node: Node, task: Task, depth: int) -> str:
    """Python source building ``node`` with a TreeBuilder ``b``, indented for ``depth``."""
    if isinstance(node, Condition):
        return f"b.condition({', '.join(repr(task.atoms.literal_text(lit)) for lit in node.literals)})"
    if isinstance(node, ActionNode):
        return f"b.action({node.action.name!r})"
    if isinstance(node, Inverter):
        children = [node.child]
        call = "b.inverter"
    else:
        children = node.children
        call = "b.fallback" if isinstance(node, Fallback) else "b.sequence"
    if not children:
        return f"{call}()"
    pad = "    " * (depth + 1)
    inner = "".join(f"{pad}{_expression(child, task, depth + 1)},\n" for child in children)
    return f"{call}(\n{inner}{'    ' * depth})"
