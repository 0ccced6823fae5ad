"""BehaviorTree.CPP's ``.btlog`` files (``FileLogger2``), which Groot2 replays: write and read.

Layout (all integers little-endian), as BehaviorTree.CPP 4 writes it:

* the 18 bytes ``BTCPP4-FileLogger2`` and one protocol byte, ``1``;
* an ``int32`` length N, then N bytes of XML: the tree with a ``_uid`` on every node
  (:func:`obtea.bt.runlog.btxml.runtime_xml`);
* an ``int64``: the time of the first tick, in microseconds since the Unix epoch;
* one 9-byte record per status change: 6 bytes of microseconds since that time, the
  ``uint16`` uid of the node, one byte of status (0 IDLE, 1 RUNNING, 2 SUCCESS, 3 FAILURE,
  4 SKIPPED).

A simulated run has no clock: tick ``k`` is stamped ``(k - 1) × 100 ms`` after the start and
its status changes follow each other by 1 µs, so a replay shows one tick every 100 ms.
"""

from __future__ import annotations

import struct
import time
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

from ...errors import ObteaError
from ...fileio import atomic_write_bytes
from ..runtime import Status
from .btxml import BtNode, BtStatus, TickSimulator, runtime_xml
from .trace import RunTrace

MAGIC = b"BTCPP4-FileLogger2"
PROTOCOL = 1
TICK_USEC = 100_000
_RECORD = 9


class ReplayMismatch(ObteaError):
    """The exported XML does not do what the tree did at some tick."""


@dataclass(frozen=True)
class Transition:
    """One status change: microseconds since the log's start, the node's uid, its new status."""

    usec: int
    uid: int
    status: BtStatus


@dataclass
class BtLog:
    """A ``.btlog`` read back: the XML, the start time (µs since the epoch), the transitions."""

    xml: str
    start_usec: int
    transitions: list[Transition] = field(default_factory=list)

    def nodes(self) -> dict[int, ET.Element]:
        """Every node element of the XML by its ``_uid``."""
        root = ET.fromstring(self.xml)
        return {int(el.get("_uid")): el for el in root.iter() if el.get("_uid") is not None}


def btlog_from_trace(trace: RunTrace, xml_text: str, start_usec: int | None = None) -> BtLog:
    """The ``.btlog`` of a recorded run of the tree exported as ``xml_text``.

    Each tick is replayed on the exported XML in the state obtea's run saw, with conditions
    read from that state and the action obtea executed starting (RUNNING); the statuses
    BehaviorTree.CPP's nodes take are recorded. The XML must do what the tree did: the same
    root status and the same action each tick, or this is a :class:`ReplayMismatch`.
    """
    document, root = runtime_xml(xml_text)
    task = trace.task
    actions = {action.name: action for action in task.actions}
    states = iter(trace.states)
    state = next(states)
    started: list[str] = []

    def leaf(node: BtNode) -> BtStatus:
        if node.kind == "Condition":
            atom = task.atoms.id(node.name)
            if atom is None:
                raise ObteaError(f"condition {node.name!r} (uid {node.uid}) is not an atom of the task")
            return BtStatus.SUCCESS if atom in state else BtStatus.FAILURE
        action = actions.get(node.name)
        if action is None:
            raise ObteaError(f"action {node.name!r} (uid {node.uid}) is not an action of the task")
        if not action.applicable(state):
            return BtStatus.FAILURE
        started.append(action.name)
        return BtStatus.RUNNING

    simulator = TickSimulator(root, leaf)
    log = BtLog(ET.tostring(document, encoding="unicode"), int(time.time() * 1e6) if start_usec is None else start_usec)
    clock = 0
    expected = {Status.SUCCESS: BtStatus.SUCCESS, Status.FAILURE: BtStatus.FAILURE, Status.RUNNING: BtStatus.RUNNING}
    for record in trace.ticks:
        started.clear()
        status = simulator.tick_once()
        if status is not expected[record.status] or started[:1] != ([record.action] if record.action else []):
            raise ReplayMismatch(
                f"tick {record.tick}: the exported XML returns {status.name} starting {started[:1] or 'nothing'}, "
                f"the tree {record.status.name} with {record.action or 'no action'}"
            )
        clock = max(clock, (record.tick - 1) * TICK_USEC)
        for uid, changed in simulator.changes:
            log.transitions.append(Transition(clock, uid, changed))
            clock += 1
        simulator.changes.clear()
        if record.action is not None:
            state = next(states)
    return log


def encode_btlog(log: BtLog) -> bytes:
    """The bytes of a ``.btlog`` file."""
    xml = log.xml.encode("utf-8")
    parts = [MAGIC, bytes([PROTOCOL]), struct.pack("<i", len(xml)), xml, struct.pack("<q", log.start_usec)]
    for item in log.transitions:
        parts.append(item.usec.to_bytes(6, "little") + struct.pack("<HB", item.uid, int(item.status)))
    return b"".join(parts)


def write_btlog(path: str | Path, log: BtLog) -> None:
    """Write ``log`` to ``path`` (atomically)."""
    atomic_write_bytes(path, encode_btlog(log))


def decode_btlog(data: bytes, source: str = "<bytes>") -> BtLog:
    """Parse the bytes of a ``.btlog`` file; anything malformed is an :class:`ObteaError`."""
    if not data.startswith(MAGIC):
        raise ObteaError(f"{source}: not a BehaviorTree.CPP FileLogger2 log (no {MAGIC.decode()} header)")
    offset = len(MAGIC)
    if len(data) < offset + 5:
        raise ObteaError(f"{source}: truncated header")
    if data[offset] != PROTOCOL:
        raise ObteaError(f"{source}: FileLogger2 protocol {data[offset]} is not supported (expected {PROTOCOL})")
    (size,) = struct.unpack_from("<i", data, offset + 1)
    offset += 5
    if size < 0 or len(data) < offset + size + 8:
        raise ObteaError(f"{source}: truncated: the XML ({size} bytes) or the start time is missing")
    try:
        xml = data[offset:offset + size].decode("utf-8")
    except UnicodeDecodeError as err:
        raise ObteaError(f"{source}: the tree XML is not UTF-8 ({err.reason} at byte {offset + err.start})") from None
    offset += size
    (start,) = struct.unpack_from("<q", data, offset)
    offset += 8
    body = len(data) - offset
    if body % _RECORD:
        raise ObteaError(f"{source}: truncated: {body % _RECORD} stray bytes after the last 9-byte transition")
    log = BtLog(xml, start)
    for at in range(offset, len(data), _RECORD):
        uid, status = struct.unpack_from("<HB", data, at + 6)
        try:
            log.transitions.append(Transition(int.from_bytes(data[at:at + 6], "little"), uid, BtStatus(status)))
        except ValueError:
            raise ObteaError(f"{source}: transition at byte {at}: unknown status {status}") from None
    return log


def read_btlog(path: str | Path) -> BtLog:
    """Read a ``.btlog`` file written by obtea or by BehaviorTree.CPP's ``FileLogger2``."""
    try:
        data = Path(path).read_bytes()
    except OSError as err:
        raise ObteaError(f"{path}: cannot read the log ({err.strerror})") from None
    return decode_btlog(data, str(path))
