"""Compaction: checking what branches share once instead of in every branch.

OBTEA's sub-goal fallback is ``[goal, Seq(c1, a1), Seq(c2, a2), ...]`` and a tick runs down
the list to the first branch whose condition holds. Compaction rewrites the list, left to
right, greedily taking at each position the longest run of consecutive branches that share a
*key*:

* a literal ``l`` all of them hold: ``Seq(l, Fallback(run without l))`` — when ``l`` is false
  the whole run is skipped with one check;
* an atom ``p`` each of them holds positively or negatively: the run splits, order kept, into
  ``Seq(p, Fallback(...))`` and ``Seq(~p, Fallback(...))``; exactly one of ``p`` and ``~p``
  holds, so the branches of the other part could never fire and their relative order is free;
* a mutex group (at most one of its atoms holds in any reachable state) each of them requires
  an atom of: the run splits by that atom (``Holding(Coffee)``, ``Holding(Nothing)``, ...),
  each part ``Seq(atom, Fallback(...))``. The place of the robot or what it holds is then
  tested once per value, not once per branch.

The parts are compacted again inside, up to ``depth`` nested levels (0 = no compaction).
Each rewrite keeps, from every state (every reachable state for mutex groups), the first
branch that holds the same, so the compacted tree ticks to the same status and action as the
uncompacted one; only the number of literal checks changes.
"""

from __future__ import annotations

from collections.abc import Sequence

from ..bt import ActionNode, Fallback, Node
from ..bt import Condition as ConditionNode
from ..bt import Sequence as SequenceNode
from ..strips import Action, Condition
from .mutex import MutexIndex

_Branch = tuple[Condition, Node]  # (condition still to check, what runs when it holds)


def compact(
    goal: Condition,
    pairs: list[tuple[Condition, Action]],
    depth: int,
    mutex: MutexIndex | None = None,
) -> Node:
    """The compacted sub-goal fallback for OBTEA's expansion-ordered ``pairs``."""
    branches: list[_Branch] = [(condition, ActionNode(action)) for condition, action in pairs]
    return Fallback([ConditionNode(goal), *_factor(branches, depth, mutex)])


def _guard(condition: Condition, body: Node) -> Node:
    return SequenceNode([ConditionNode(condition), body]) if condition else body


def _part(key: Condition, branches: Sequence[_Branch], depth: int, mutex: MutexIndex | None) -> Node:
    """``Seq(key, Fallback(branches without key))``, or the branch itself when alone.

    A literal every branch holds would be the key of the next level down (no run is longer),
    then the next such literal, smallest first, one level each: they are taken off here at
    once, which gives the same ``Seq(l1, Seq(l2, ...))`` without recomputing the runs per
    literal.
    """
    if len(branches) == 1:
        condition, body = branches[0]
        return _guard(condition | key, body)
    shared = sorted(frozenset.intersection(*(c for c, _ in branches)) - key)[:max(depth - 1, 0)]
    removed = key.union(shared)
    inner = _factor([(c - removed, body) for c, body in branches], depth - 1 - len(shared), mutex)
    node = inner[0] if len(inner) == 1 else Fallback(inner)
    for lit in reversed(shared):
        node = _guard(frozenset((lit,)), node)
    return _guard(key, node)


# A key is one int: ``value << 2 | kind``, the kind being what the branches share (the order
# of the kinds is the order of preference among equally long runs).
_LITERAL, _ATOM, _GROUP = 0, 1, 2


def _runs(branches: Sequence[_Branch], mutex: MutexIndex | None) -> list[dict[int, int]]:
    """For each position, the keys of its branch and how many consecutive branches from
    there share each key (computed from the right, linear in the literals)."""
    runs: list[dict[int, int]] = [{} for _ in branches]
    following: dict[int, int] = {}
    for i in range(len(branches) - 1, -1, -1):
        condition = branches[i][0]
        keys: set[int] = {lit << 2 for lit in condition}  # _LITERAL
        keys.update((lit >> 1) << 2 | _ATOM for lit in condition)
        if mutex:
            keys.update(g << 2 | _GROUP for lit in condition if not lit & 1 for g in mutex.groups_of(lit >> 1))
        current = {key: following.get(key, 0) + 1 for key in keys}
        runs[i] = current
        following = current
    return runs


def _longest_run(keys: dict[int, int]) -> tuple[int | None, int]:
    """The key of the longest run; a shared literal before an atom split before a group split."""
    return min(keys.items(), key=lambda kv: (-kv[1], kv[0] & 3, kv[0] >> 2), default=(None, 1))


def _factor(branches: list[_Branch], depth: int, mutex: MutexIndex | None) -> list[Node]:
    """The fallback children for ``branches`` (in order), compacted ``depth`` levels deep."""
    if depth <= 0 or len(branches) < 2:
        return [_guard(c, body) for c, body in branches]
    runs = _runs(branches, mutex)
    nodes: list[Node] = []
    i = 0
    while i < len(branches):
        key, length = _longest_run(runs[i])
        if key is None or length < 2:
            nodes.append(_guard(*branches[i]))
            i += 1
            continue
        run = branches[i:i + length]
        kind, value = key & 3, key >> 2
        if kind == _LITERAL:
            nodes.append(_part(frozenset((value,)), run, depth, mutex))
        else:
            parts: dict[int, list[_Branch]] = {}
            for condition, body in run:
                lit = _split_literal(condition, kind, value, mutex)
                parts.setdefault(lit, []).append((condition, body))
            nodes.extend(_part(frozenset((lit,)), part, depth, mutex) for lit, part in parts.items())
        i += length
    return nodes


def _split_literal(condition: Condition, kind: int, value: int, mutex: MutexIndex | None) -> int:
    """The literal of ``condition`` that decides its part of an atom or group split."""
    if kind == _ATOM:
        return value << 1 if (value << 1) in condition else (value << 1) | 1
    assert mutex is not None
    return next(lit for lit in sorted(condition) if not lit & 1 and value in mutex.groups_of(lit >> 1))
