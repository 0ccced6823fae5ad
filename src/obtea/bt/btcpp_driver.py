"""Ticking exported XML in a compiled BehaviorTree.CPP (4.10) through obtea's C++ test driver.

``scripts/build-btcpp.sh`` builds BehaviorTree.CPP from the vendored source and the driver
``obtea-btcpp-driver`` (``scripts/btcpp/obtea_btcpp_driver.cpp``) into
``${XDG_CACHE_HOME:-~/.cache}/obtea/btcpp-4.10.0`` (``OBTEA_BTCPP_PREFIX`` overrides it). The
driver registers the node types a *world file* lists as simulated multi-tick actions and
conditions, ticks the tree the ordinary way (never halting it) and prints a JSON result.

:func:`world_json` writes the world of a task for one document: its node types (from the
``<TreeNodesModel>``), each leaf's key (node type and port values) mapped to the atom or
ground action :class:`~obtea.bt.leaf_grounding.LeafGrounder` finds for it, the state, the
goal's DNF, action durations, failures and perturbations. :func:`run_driver` runs the driver
on an XML text and such a world and returns a :class:`DriverRun`.
"""

from __future__ import annotations

import json
import os
import subprocess
import tempfile
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import ObteaError
from ..strips import Action, State, Task
from .btcpp_xml import BtcppDocument, Leaf, read_btcpp
from .leaf_grounding import LeafGrounder

if TYPE_CHECKING:
    from ..domain.model import Domain

#: The BehaviorTree.CPP version the build script builds.
BTCPP_VERSION = "4.10.0"
DRIVER_NAME = "obtea-btcpp-driver"
#: Seconds one driver run may take before it is stopped (a run is a few milliseconds).
DRIVER_TIMEOUT = 120


def btcpp_prefix() -> Path:
    """Where ``scripts/build-btcpp.sh`` installs BehaviorTree.CPP and the driver."""
    override = os.environ.get("OBTEA_BTCPP_PREFIX")
    if override:
        return Path(override)
    cache = Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache")
    return cache / "obtea" / f"btcpp-{BTCPP_VERSION}"


def driver_path() -> Path | None:
    """The compiled driver, or ``None`` when ``scripts/build-btcpp.sh`` has not built it."""
    path = btcpp_prefix() / "bin" / DRIVER_NAME
    return path if os.access(path, os.X_OK) else None


@dataclass(frozen=True)
class PlannedFailure:
    """The ``attempt``-th start of ``action`` fails at its ``at_tick``-th tick; with
    ``permanent`` every later start fails at once."""

    action: str
    attempt: int = 1
    at_tick: int = 1
    permanent: bool = False


@dataclass(frozen=True)
class Perturbation:
    """Atoms made true and false just before tick ``tick`` (the first tick is 1)."""

    tick: int
    add: tuple[str, ...] = ()
    delete: tuple[str, ...] = ()


def leaf_key(leaf: Leaf, ports: Iterable[str]) -> str:
    """The driver's key of a leaf: ``ID(v1,v2)`` with the port values in the declared order."""
    values = [leaf.ports.get(port, "") for port in ports]
    return f"{leaf.id}({','.join(values)})" if values else leaf.id


def world_json(
    document: BtcppDocument,
    task: Task,
    *,
    domain: Domain | None = None,
    state: State | None = None,
    ticks: Callable[[Action], int] | None = None,
    failures: Iterable[PlannedFailure] = (),
    random_failures: tuple[float, int] | None = None,
    perturbations: Iterable[Perturbation] = (),
) -> dict[str, Any]:
    """The driver's world for ticking ``document`` over ``task``.

    ``ticks(action)`` is an action's duration (default 1); ``random_failures`` is
    ``(probability, seed)``: every started action fails with that probability. A leaf that
    grounds to nothing is left out, so the driver fails it whenever it is ticked; leaves with
    the same node type and port values are one thing to a robot, so the first one's grounding
    stands for all (copies of an action under the paper's costs differ only in ``name``).
    """
    atoms = task.atoms
    nodes: dict[str, dict[str, Any]] = {}
    for models in document.root.findall("TreeNodesModel"):
        for entry in models:
            if entry.tag in ("Condition", "Action"):
                ports = [port.get("name") or "" for port in entry if port.tag.endswith("_port")]
                nodes[entry.get("ID") or ""] = {"id": entry.get("ID"), "kind": entry.tag, "ports": ports}
    grounder = LeafGrounder(task, domain)
    conditions: dict[str, str] = {}
    actions: dict[str, dict[str, Any]] = {}
    for leaf in document.leaves:
        grounded = grounder.ground(leaf)
        kind = leaf.kind if leaf.kind != "?" else grounded.kind if not isinstance(grounded, str) else "Action"
        node = nodes.setdefault(leaf.id, {"id": leaf.id, "kind": kind, "ports": list(leaf.ports)})
        if isinstance(grounded, str):
            continue
        key = leaf_key(leaf, node["ports"])
        if grounded.action is None:
            conditions.setdefault(key, grounded.text)
            continue
        action = grounded.action
        actions.setdefault(key, {
            "name": action.name,
            "pre": [atoms.literal_text(literal) for literal in sorted(action.pre)],
            "add": sorted(atoms.name(atom) for atom in action.add),
            "del": sorted(atoms.name(atom) for atom in action.delete),
            "cost": action.cost,
            "ticks": max(1, ticks(action)) if ticks else 1,
        })
    world: dict[str, Any] = {
        "nodes": list(nodes.values()),
        "conditions": conditions,
        "actions": actions,
        "state": sorted(atoms.name(atom) for atom in (task.init if state is None else state)),
        "goal": [task.condition_text(term) for term in task.goal_terms()] if task.goal is not None else [],
        "failures": [{"action": f.action, "attempt": f.attempt, "at_tick": f.at_tick, "permanent": f.permanent}
                     for f in failures],
        "perturbations": [{"tick": p.tick, "add": list(p.add), "del": list(p.delete)} for p in perturbations],
    }
    if random_failures is not None:
        probability, seed = random_failures
        world["random_failures"] = {"probability": probability, "seed": seed}
    return world


@dataclass
class DriverRun:
    """What the driver reports about one run (the script's header lists the fields)."""

    status: str
    ticks: int = 0
    statuses: list[str] = field(default_factory=list)
    goal_at_start: list[bool] = field(default_factory=list)
    started: list[str] = field(default_factory=list)
    completed: list[str] = field(default_factory=list)
    failed: list[str] = field(default_factory=list)
    halted: list[str] = field(default_factory=list)
    refused: list[str] = field(default_factory=list)
    spurious: list[str] = field(default_factory=list)
    cost: float = 0.0
    condition_ticks: int = 0
    state: list[str] = field(default_factory=list)
    goal_reached: bool = False
    error: str | None = None
    #: The blackboard entry ``obtea_failure`` after the run (the failure policy's reason), if set.
    failure_reason: str | None = None

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> DriverRun:
        known = set(cls.__dataclass_fields__)
        return cls(**{key: value for key, value in data.items() if key in known})


def run_driver(
    xml_text: str,
    world: Mapping[str, Any],
    *,
    max_ticks: int = 500,
    btlog: str | Path | None = None,
    one_action_per_tick: bool = False,
    driver: Path | None = None,
) -> DriverRun:
    """Tick ``xml_text`` in the compiled BehaviorTree.CPP over ``world`` (:func:`world_json`).

    ``btlog`` makes BehaviorTree.CPP's own ``FileLogger2`` log the run there;
    ``one_action_per_tick`` drives the plain form (``--plain``): an action takes its effects
    when started and the tree is halted after every RUNNING tick. A missing
    driver, or a driver that crashes, is an :class:`ObteaError`; a tree BehaviorTree.CPP
    refuses is a run with status ``LOAD_ERROR`` and its message in ``error``.
    """
    binary = driver or driver_path()
    if binary is None:
        raise ObteaError(f"the BehaviorTree.CPP {BTCPP_VERSION} driver is not built; run scripts/build-btcpp.sh")
    with tempfile.TemporaryDirectory(prefix="obtea-btcpp-") as scratch:
        tree_file, world_file = Path(scratch, "tree.xml"), Path(scratch, "world.json")
        tree_file.write_text(xml_text, encoding="utf-8")
        world_file.write_text(json.dumps(world), encoding="utf-8")
        command = [str(binary), "--world", str(world_file), "--tree", str(tree_file), "--max-ticks", str(max_ticks)]
        if btlog is not None:
            command += ["--btlog", str(btlog)]
        if one_action_per_tick:
            command.append("--one-action-per-tick")
        try:
            done = subprocess.run(command, capture_output=True, text=True, timeout=DRIVER_TIMEOUT, check=False)
        except subprocess.TimeoutExpired:
            raise ObteaError(f"{DRIVER_NAME} did not finish within {DRIVER_TIMEOUT} s") from None
    if done.returncode != 0 or not done.stdout.strip():
        message = " ".join(done.stderr.split()) or f"exit status {done.returncode}"
        raise ObteaError(f"{DRIVER_NAME} failed: {message}")
    return DriverRun.from_json(json.loads(done.stdout))


def run_task(
    xml_text: str,
    task: Task,
    *,
    domain: Domain | None = None,
    max_ticks: int = 500,
    btlog: str | Path | None = None,
    one_action_per_tick: bool = False,
    **world_options: Any,
) -> DriverRun:
    """:func:`run_driver` over the world :func:`world_json` writes for ``task``."""
    world = world_json(read_btcpp(xml_text), task, domain=domain, **world_options)
    return run_driver(xml_text, world, max_ticks=max_ticks, btlog=btlog, one_action_per_tick=one_action_per_tick)
