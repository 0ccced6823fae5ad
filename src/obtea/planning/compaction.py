"""Compaction: merging adjacent sub-goal branches that share condition literals.

OBTEA's sub-goal fallback is ``[goal, Seq(c1, a1), Seq(c2, a2), ...]``. Two adjacent branches
whose conditions intersect in ``I`` become one branch that checks ``I`` once::

    Seq(I, Fallback(Seq(c1 - I, a1), Seq(c2 - I, a2)))

and the merged branch goes on absorbing its next sibling while the intersection stays
non-empty, up to ``depth`` merges (the paper's "maximum recursion depth"; 0 = no
compaction). Two branches with the same action share it:
``Seq(I, Fallback(c1 - I, c2 - I), a)``. A branch whose condition contains the condition of
a plain branch right before it can never fire and is dropped.

Every rewrite keeps the order of the alternatives, so from any state the compacted tree
ticks to exactly the same status and action as the original; only the number of literal
checks changes.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..bt import ActionNode, Condition as ConditionNode, Fallback, Node, Sequence
from ..strips import Action, Condition


@dataclass(eq=False)
class _Branch:
    """A fallback child ``Seq(condition, body)`` under construction."""

    condition: Condition
    depth: int = 0
    action: Action | None = None  # set while the branch is a plain (condition, action) pair
    shared_action: Action | None = None  # set when the body is Seq(Fallback(conds), action)
    options: list[Node] = field(default_factory=list)  # the alternatives of the body fallback

    def body(self) -> Node:
        if self.action is not None:
            return ActionNode(self.action)
        if self.shared_action is not None:
            return Sequence([Fallback(self.options), ActionNode(self.shared_action)])
        return Fallback(self.options)

    def node(self) -> Node:
        return _guard(self.condition, self.body())


def _guard(condition: Condition, body: Node) -> Node:
    return Sequence([ConditionNode(condition), body]) if condition else body


def compact(goal: Condition, pairs: list[tuple[Condition, Action]], depth: int) -> Node:
    """The compacted sub-goal fallback for OBTEA's expansion-ordered ``pairs``."""
    branches: list[_Branch] = []
    for condition, action in pairs:
        top = branches[-1] if branches else None
        if top is None or top.depth >= depth or not condition or not (top.condition & condition):
            branches.append(_Branch(condition, action=action))
            continue
        shared = top.condition & condition
        rest_top, rest_new = top.condition - shared, condition - shared
        if top.action is not None and not rest_top:
            continue  # dominated: the plain branch before it fires whenever this one could
        if top.action is not None:
            if top.action is action:  # rest_top is non-empty here
                options = [ConditionNode(rest_top)] + ([ConditionNode(rest_new)] if rest_new else [])
                merged = _Branch(shared, top.depth + 1, shared_action=action, options=options)
                if not rest_new:
                    merged = _Branch(shared, top.depth + 1, action=action)
            else:
                merged = _Branch(
                    shared,
                    top.depth + 1,
                    options=[_guard(rest_top, ActionNode(top.action)), _guard(rest_new, ActionNode(action))],
                )
        elif not rest_top and top.shared_action is action and rest_new:
            top.options.append(ConditionNode(rest_new))
            top.depth += 1
            continue
        elif not rest_top and top.shared_action is None:
            top.options.append(_guard(rest_new, ActionNode(action)))
            top.depth += 1
            continue
        else:
            merged = _Branch(
                shared,
                top.depth + 1,
                options=[_guard(rest_top, top.body()), _guard(rest_new, ActionNode(action))],
            )
        branches[-1] = merged
    return Fallback([ConditionNode(goal), *(branch.node() for branch in branches)])
