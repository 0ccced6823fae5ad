"""What the viewer page shows, as one JSON-able dict, from an execution log of either format.

The page gets the tree as columns over its nodes in depth-first order (``kind``, ``label``,
a ``hint`` for composites, ``parent`` index, -1 for the root), the nodes folded at first, and one entry per tick: the
statuses the tick gave (``s``: flat ``[node, status, node, status, ...]`` with BehaviorTree.CPP's
codes 1 RUNNING, 2 SUCCESS, 3 FAILURE), the root status, the action executed, its cost, the
cost so far and the atoms it made true and false. A ``.btlog`` has no world state and no
costs, so those stay ``null``.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from typing import Any

from ..bt.export.btcpp_failures import INIT_NAME
from ..bt.runlog import BtLog, BtStatus, RunLog, tree_nodes
from ..errors import ObteaError

_CODES = {"running": 1, "success": 2, "failure": 3}


def view_from_runlog(log: RunLog, title: str | None = None) -> dict[str, Any]:
    """The view of a JSON-lines log (or of a run recorded in memory, through
    :func:`obtea.bt.runlog.run_log`). Composite nodes below the root start folded."""
    header = log.header
    nodes = tree_nodes(header["tree"])
    index = {path: i for i, (path, _label, _kind) in enumerate(nodes)}
    parent = [index[path.rpartition(".")[0]] if "." in path else -1 for path, _label, _kind in nodes]
    composite = {"fallback", "sequence", "inverter"}
    ticks = []
    for record in log.ticks:
        flat: list[int] = []
        for path, status in record.visits:
            if path not in index:
                raise ObteaError(f"tick {record.tick}: node {path} is not in the log's tree")
            flat += (index[path], _CODES[status.value])
        ticks.append({
            "s": flat, "st": _CODES[record.status.value], "act": record.action,
            "ac": record.action_cost if record.action else None, "tc": record.total_cost,
            "add": record.added, "del": record.removed,
        })
    kinds = [kind for _path, _label, kind in nodes]
    labels = [label for _path, label, _kind in nodes]
    return {
        "title": title or header.get("task") or "obtea run",
        "instruction": header.get("instruction"), "goal": header.get("goal"), "dnf": header.get("dnf") or [],
        "kind": kinds, "label": labels, "hint": _hints(kinds, labels, parent), "parent": parent,
        "fold": [i for i, (path, _label, kind) in enumerate(nodes) if kind in composite and "." in path],
        "init": header.get("init"), "ticks": ticks, "end": log.end or None,
    }


def view_from_btlog(log: BtLog, title: str | None = None) -> dict[str, Any]:
    """The view of a ``.btlog`` (obtea's or BehaviorTree.CPP's own): the logged XML tree with
    its sub-trees folded, and its ticks, each showing every node's last status in it. A tick
    starts where the root starts (IDLE → anything else), which is how obtea writes ticks and
    how a tree halted between ticks logs them; a tree ticked without halts keeps its root
    RUNNING, and there a tick starts where the root's first child starts again (a reactive
    root, like the execution contract's goal guard, re-ticks it every tick)."""
    try:
        root = ET.fromstring(log.xml)
    except ET.ParseError as err:
        raise ObteaError(f"the log's tree XML does not parse: {err}") from None
    model = root.find("TreeNodesModel")
    declared = {el.get("ID"): el.tag for el in model} if model is not None else {}
    instances = {tree.get("_fullpath", ""): tree for tree in root.findall("BehaviorTree")}
    main = instances.get("")
    if main is None or len(main) != 1:
        raise ObteaError("the log's tree XML has no main tree (a <BehaviorTree _fullpath=\"\">)")
    kinds, labels, parents, fold = [], [], [], []
    subtree_paths: dict[int, str] = {}
    expanded = {""}  # the tree instances shown, by path ("" is the main tree)
    by_uid: dict[int, int] = {}
    stack: list[tuple[ET.Element, int]] = [(main[0], -1)]
    while stack:
        element, parent = stack.pop()
        i = len(kinds)
        uid = element.get("_uid")
        if uid is None or not uid.isdigit():
            raise ObteaError(f"the log's tree XML has a <{element.tag}> without a numeric _uid")
        by_uid[int(uid)] = i
        kind = _btcpp_kind(element.tag, declared)
        kinds.append(kind)
        labels.append(element.get("name") or element.get("ID") or element.tag)
        parents.append(parent)
        children = list(element)
        if element.tag == "SubTree":
            fold.append(i)
            path = subtree_paths[i] = element.get("_fullpath", "")
            if path in expanded:  # each instance is shown once; one that includes itself never ends
                raise ObteaError(f"the log's tree XML shows the tree instance {path!r} twice (a <SubTree> includes it again)")
            expanded.add(path)
            instance = instances.get(path)
            children = list(instance) if instance is not None else []
        stack.extend((child, i) for child in reversed(children))
    ticks: list[dict[str, Any]] = []
    statuses: dict[int, int] = {}
    action: str | None = None
    root_status = BtStatus.IDLE
    # a tick starts where the root starts (IDLE -> anything), or, in a tree ticked without
    # halts, where the root's first child starts again while the root stays RUNNING (the
    # failure policy's Script runs once, then the goal guard runs under the root: there the
    # guard's first child)
    first = _first_child(parents, 0)
    if first is not None and labels[first] == INIT_NAME:
        guard = _first_child(parents, 0, after=first)
        first = _first_child(parents, guard) if guard is not None else None
    last = {0: BtStatus.IDLE, first: BtStatus.IDLE}
    first_started = False

    def close() -> None:
        flat = [x for node, code in statuses.items() for x in (node, code)]
        ticks.append({"s": flat, "st": int(root_status), "act": action, "ac": None, "tc": None, "add": [], "del": []})

    for transition in log.transitions:
        node = by_uid.get(transition.uid)
        if node is None:
            raise ObteaError(f"a transition at {transition.usec} µs names uid {transition.uid}, not in the tree")
        starts = transition.status is not BtStatus.IDLE and last.get(node) is BtStatus.IDLE
        if (node == 0 and starts) or (node == first and starts and first_started):
            if statuses:
                close()
            statuses, action, first_started = {}, None, False
        if node in last:
            last[node] = transition.status
        if node == 0 and transition.status is not BtStatus.IDLE:
            root_status = transition.status
        if node == first and starts:
            first_started = True
        if transition.status is not BtStatus.IDLE:
            statuses[node] = int(transition.status)
            # an action that finishes within the tick it starts in never shows RUNNING
            if kinds[node] == "action" and transition.status in (BtStatus.RUNNING, BtStatus.SUCCESS) and action is None:
                action = labels[node]
    if statuses:
        close()
    hints = _hints(kinds, labels, parents)
    for i, path in subtree_paths.items():  # a sub-tree's own name is the last part of its path
        name = path.rpartition("/")[2]
        hints[i] = "" if name.startswith(f"{labels[i]}::") else name
    return {
        "title": title or "BehaviorTree.CPP log", "instruction": None, "goal": None, "dnf": [],
        "kind": kinds, "label": labels, "hint": hints, "parent": parents, "fold": fold,
        "init": None, "ticks": ticks,
        "end": None,
    }


def _hints(kinds: list[str], labels: list[str], parents: list[int]) -> list[str]:
    """What a folded composite is about: a fallback's first condition (what it makes hold), a
    sequence's last action (what it ends with), looking through one-child decorators such as
    ``KeepRunningUntilFailure``; empty for other nodes."""
    children: dict[int, list[int]] = {}
    for i, parent in enumerate(parents):
        if parent >= 0:
            children.setdefault(parent, []).append(i)

    def through(i: int) -> int:
        while kinds[i] in ("decorator", "inverter") and len(children.get(i, ())) == 1:
            i = children[i][0]
        return i

    hints = []
    for i, kind in enumerate(kinds):
        hint = ""
        if kind in ("fallback", "sequence") and i in children:
            child = through(children[i][0] if kind == "fallback" else children[i][-1])
            if kinds[child] == ("condition" if kind == "fallback" else "action"):
                hint = labels[child]
        hints.append(hint)
    return hints


def _btcpp_kind(tag: str, declared: dict[str, str]) -> str:
    if tag == "SubTree":
        return "subtree"
    if "Fallback" in tag:
        return "fallback"
    if "Sequence" in tag:
        return "sequence"
    if tag in ("Script", "ScriptCondition"):  # the failure policy's: no robot action (a log may declare them)
        return "condition"
    if declared.get(tag) in ("Condition", "Action"):
        return declared[tag].lower()
    if tag in ("AlwaysSuccess", "AlwaysFailure"):
        return "condition"
    return "decorator"


def _first_child(parents: list[int], node: int, after: int = 0) -> int | None:
    """The first node (in depth-first order, past ``after``) whose parent is ``node``."""
    return next((i for i in range(max(node, after) + 1, len(parents)) if parents[i] == node), None)
