"""Executing a tree to its end in time linear in the plan for the usual planned trees.

:func:`obtea.bt.execute` ticks the tree from the root on every tick, as the semantics say.
For a tree as deep as its plan is long (a chain of 5,000 actions gives a tree thousands of
levels deep) that is quadratic: each of the 5,000 ticks walks down most of the tree again.
:func:`execute_to_end` gives the same outcome (status, final state, cost, executed
actions, ticks) without redoing the part of a tick that cannot have changed.

Why that is sound: a tick of a memory-less tree is a walk whose every turn is decided by a
condition (or an action's precondition test) read from the state. The walk is recorded as a
trace of those tests, each with the atoms it reads and the place in the tree where it was
made (a persistent stack of ``(composite, child index)`` frames, shared between entries, so
recording a place costs nothing). After an action, only the tests that read an atom the
action changed can turn out differently; every test before the first of them gives the
same result, so the next tick walks the same way up to there. The next tick therefore
resumes at the first affected test, with the trace cut before it. An index from atoms to
the trace positions that read them finds that test without scanning the trace.

The metrics it keeps are the outcome's (cost, actions, steps); the counts of condition and
literal checks are :func:`~obtea.bt.execute`'s business, which stays the reference for them.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from ..strips import Action, State
from .nodes import ActionNode, Condition, Fallback, Inverter, Node, Sequence
from .runtime import Execution, Metrics, Status

#: Ticks between two calls of ``check_time`` (the caller's clock, e.g. a planning budget).
CLOCK_EVERY = 256


@dataclass(frozen=True, slots=True)
class _Frame:
    """A composite being ticked at its child ``index``, inside ``parent`` (None: the root)."""

    node: Node
    index: int
    parent: _Frame | None


@dataclass(frozen=True, slots=True)
class _Test:
    """One state test of a tick: ``node`` visited inside ``frame``, reading ``atoms``."""

    node: Node
    frame: _Frame | None
    atoms: frozenset[int]


class _Trace:
    """The tests of the current tick, in order, indexed by the atoms they read."""

    def __init__(self) -> None:
        self.tests: list[_Test] = []
        self.readers: dict[int, list[int]] = {}

    def record(self, test: _Test) -> None:
        position = len(self.tests)
        self.tests.append(test)
        for atom in test.atoms:
            self.readers.setdefault(atom, []).append(position)

    def first_reading(self, atoms: frozenset[int]) -> int | None:
        """The position of the first test that reads one of ``atoms``."""
        positions = [self.readers[atom][0] for atom in atoms if self.readers.get(atom)]
        return min(positions) if positions else None

    def cut(self, position: int) -> _Test:
        """Drop the tests from ``position`` on and return the one at ``position``."""
        test = self.tests[position]
        while len(self.tests) > position:
            for atom in self.tests.pop().atoms:
                self.readers[atom].pop()  # positions are appended in order: the last is this test's
        return test


class _Walker:
    """Walks one tick from a given place, recording its tests, without recursion."""

    def __init__(self, trace: _Trace, visits: list[int]):
        self.trace = trace
        self.visits = visits
        self.atoms_of: dict[int, frozenset[int]] = {}

    def _atoms(self, node: Condition | ActionNode) -> frozenset[int]:
        key = id(node)
        atoms = self.atoms_of.get(key)
        if atoms is None:
            literals = node.literals if isinstance(node, Condition) else node.action.pre
            atoms = self.atoms_of[key] = frozenset(lit >> 1 for lit in literals)
        return atoms

    def walk(self, node: Node, frame: _Frame | None, state: State) -> tuple[Status, Action | None]:
        """Tick ``node`` as the child of ``frame`` and finish the tick; the root status and
        the action to execute when it is RUNNING."""
        while True:
            self.visits[0] += 1
            action: Action | None = None
            if isinstance(node, Condition):
                self.trace.record(_Test(node, frame, self._atoms(node)))
                holds = all(((lit >> 1) in state) != bool(lit & 1) for lit in node.literals)
                status = Status.SUCCESS if holds else Status.FAILURE
            elif isinstance(node, ActionNode):
                self.trace.record(_Test(node, frame, self._atoms(node)))
                if node.action.applicable(state):
                    status, action = Status.RUNNING, node.action
                else:
                    status = Status.FAILURE
            elif isinstance(node, (Fallback, Sequence)):
                if node.children:
                    frame = _Frame(node, 0, frame)
                    node = node.children[0]
                    continue
                status = Status.FAILURE if isinstance(node, Fallback) else Status.SUCCESS
            elif isinstance(node, Inverter):
                frame = _Frame(node, 0, frame)
                node = node.child
                continue
            else:
                raise TypeError(f"not a behavior-tree node of a planned tree: {node!r}")
            # return ``status`` up the frames until a composite ticks another child
            while frame is not None:
                parent = frame.node
                if isinstance(parent, Inverter):
                    if status is not Status.RUNNING:
                        status = Status.FAILURE if status is Status.SUCCESS else Status.SUCCESS
                else:
                    assert isinstance(parent, (Fallback, Sequence))
                    going_on = Status.FAILURE if isinstance(parent, Fallback) else Status.SUCCESS
                    if status is going_on and frame.index + 1 < len(parent.children):
                        frame = _Frame(parent, frame.index + 1, frame.parent)
                        node = parent.children[frame.index]
                        break
                frame = frame.parent
            else:
                return status, action


@dataclass
class IncrementalExecution(Execution):
    """:class:`~obtea.bt.Execution` plus ``visits``: the nodes the runs walked through."""

    visits: int = 0


def execute_to_end(
    root: Node,
    state: State,
    step_limit: int = 500,
    check_time: Callable[[], None] | None = None,
) -> IncrementalExecution:
    """Tick ``root`` from ``state`` until SUCCESS, FAILURE or ``step_limit`` ticks, like
    :func:`~obtea.bt.execute` (same status, state, cost, actions and steps), resuming each
    tick at the first test the last action can have changed (module docstring).

    ``check_time()`` is called every :data:`CLOCK_EVERY` ticks; it raises to stop the run.
    The tree holds only conditions, actions, sequences, fallbacks and inverters.
    """
    metrics = Metrics()
    trace = _Trace()
    visits = [0]
    walker = _Walker(trace, visits)
    status, action = walker.walk(root, None, state)
    metrics.steps = 1
    while status is Status.RUNNING:
        assert action is not None
        successor = action.apply(state)
        changed = (state - successor) | (successor - state)
        state = successor
        metrics.cost += action.cost
        metrics.actions.append(action.name)
        if metrics.steps >= step_limit:
            break
        metrics.steps += 1
        if check_time is not None and metrics.steps % CLOCK_EVERY == 0:
            check_time()
        first = trace.first_reading(changed)
        last = len(trace.tests) - 1  # the action's own test: nothing changed, it runs again
        test = trace.cut(last if first is None else min(first, last))
        status, action = walker.walk(test.node, test.frame, state)
    return IncrementalExecution(status, state, metrics, visits[0])
