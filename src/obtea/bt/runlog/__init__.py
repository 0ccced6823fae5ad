"""Execution logs of simulated runs: the recorded trace, JSON lines, BehaviorTree.CPP ``.btlog``.

:func:`record_run` ticks a tree and keeps every node status of every tick; :func:`write_log`
writes it as ``.jsonl`` (obtea's nodes, world-state changes, actions, costs) or ``.btlog``
(BehaviorTree.CPP's ``FileLogger2`` format over the exported XML, for Groot2); the readers
give both back.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import TYPE_CHECKING

from ...errors import ObteaError
from .btlog import (
    BtLog,
    ReplayMismatch,
    Transition,
    btlog_from_trace,
    decode_btlog,
    encode_btlog,
    read_btlog,
    write_btlog,
)
from .btxml import BtStatus, runtime_xml
from .jsonl import RunLog, jsonl_lines, read_jsonl, run_log, tree_nodes, write_jsonl
from .trace import RunTrace, TickRecord, goal_summary, record_run

if TYPE_CHECKING:
    from ...domain.model import Domain

log = logging.getLogger(__name__)

LOG_EXTENSIONS = (".btlog", ".jsonl")


def write_log(
    path: str | Path, trace: RunTrace, *, domain: Domain | None = None, instruction: str | None = None,
    step_limit: int = 500, start_usec: int | None = None,
) -> str:
    """Write ``trace`` to ``path``, as ``.btlog`` or ``.jsonl`` by its extension; returns which.

    The ``.btlog`` embeds the tree as ``obtea export --format btcpp`` writes it (ports named
    after ``domain``'s parameters). A tree whose root succeeds where the goal does not hold
    (a hand-written ``--tree``, say) behaves differently under the execution contract's goal
    guard; its log then embeds the ``--plain`` form, which ticks exactly like obtea's runtime.
    """
    suffix = Path(path).suffix.lower()
    if suffix == ".jsonl":
        write_jsonl(path, trace, instruction, step_limit)
    elif suffix == ".btlog":
        from ..export import export_tree  # the exporters are only needed for this format

        xml = str(export_tree(trace.tree, trace.task, "btcpp", domain))
        try:
            btlog = btlog_from_trace(trace, xml, start_usec)
        except ReplayMismatch as err:
            log.warning("%s: the execution contract's XML differs from the run (%s); logging the "
                        "plain form", path, err)
            plain = str(export_tree(trace.tree, trace.task, "btcpp", domain, plain=True))
            btlog = btlog_from_trace(trace, plain, start_usec)
        write_btlog(path, btlog)
    else:
        raise ObteaError(f"{path}: a log file ends in .btlog (BehaviorTree.CPP, Groot2) or .jsonl (JSON lines)")
    return suffix[1:]


__all__ = [
    "LOG_EXTENSIONS", "BtLog", "BtStatus", "ReplayMismatch", "RunLog", "RunTrace", "TickRecord", "Transition",
    "btlog_from_trace", "decode_btlog", "encode_btlog", "goal_summary", "jsonl_lines", "read_btlog",
    "read_jsonl", "record_run", "run_log", "runtime_xml", "tree_nodes", "write_btlog", "write_jsonl",
    "write_log",
]
