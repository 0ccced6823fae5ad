"""Planned trees on a robot whose actions take 1-3 ticks and fail at random: the table of
docs/EXPORTS.md, "Failures".

For each domain (the café, blocksworld, the hospital of examples/pddl/hospital) ``--runs``
runs are spread over its goals. In every run each action takes 1 to 3 ticks (drawn once per
action and run), every attempt of an action fails with probability ``--fail`` (no effects,
no cost: a transient failure), and in the second scenario, before every tick, an atom the
tree's conditions read flips with probability ``--perturb`` (made true, it pushes the other
atoms of its mutex groups out). Two runtimes tick the same planned tree under the same
random streams:

* ``obtea``: :func:`obtea.bt.robot_runtime.run_on_robot`, the failure policy (bounded retry,
  no start of an action whose effect holds, replanning when no branch applies, FAILURE only
  when the goal is unreachable);
* ``btcpp-4.8``: the contract export (``obtea export --format btcpp``) ticked in
  BehaviorTree.CPP 4.8 (``behaviortreepy``) the ordinary way, over the same simulated robot;
* ``btcpp-4.8 policy``: the same with the failure policy written into the XML
  (``to_btcpp_xml(..., retries=RETRY_ATTEMPTS)``: guard and ``RetryUntilSuccessful`` around
  each action); it cannot replan, so a state no branch covers ends in FAILURE;
* ``btcpp-4.10`` and ``btcpp-4.10 policy``: the same two XML forms in BehaviorTree.CPP 4.10
  through the compiled driver (:mod:`obtea.bt.btcpp_driver`, built by
  ``scripts/build-btcpp.sh``; left out when it is absent), failures only: the driver's
  random failures (every attempt fails with ``--fail`` at a random tick of its run, its own
  random stream) and durations drawn as above. Its spurious starts are those whose add
  effects all hold and delete effects all do not.

Per domain, runtime and scenario it prints: runs, goal reached, runs whose goal was still
reachable from the state they ended in, reached among those (the ≥ 99 % target), spurious
starts (an action started whose effect already held), halts, failed attempts, replans, and
the mean and largest executed cost over the optimum from the initial state (runs that
reached the goal; perturbations can make that negative).

    .venv/bin/python benchmarks/robot_failures.py
    .venv/bin/python benchmarks/robot_failures.py --runs 50 --fail 0.3 --runtime obtea
"""

from __future__ import annotations

import argparse
import random
import sys
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

from obtea.bt import Condition, Node, Status, walk
from obtea.bt.robot_runtime import RETRY_ATTEMPTS, run_on_robot, spurious_starts
from obtea.bt.simulation import SimulatedWorld
from obtea.domain import ground, load_domain
from obtea.errors import ObteaError
from obtea.planning import plan
from obtea.strips import State, Task

ROOT = Path(__file__).resolve().parent.parent
PDDL = ROOT / "examples" / "pddl"
CAFE_GOALS = ("On(Coffee,Table2)", "On(Water,Table1) & Active(AC)", "IsClean(Floor) & On(Dessert,Table3)",
              "Holding(Coffee) & RobotNear(Bar)")
DOMAINS: dict[str, list[tuple[str, str | None, str | None]]] = {
    "cafe": [("cafe", None, goal) for goal in CAFE_GOALS],
    "blocksworld": [(str(PDDL / "blocksworld" / "domain.pddl"), str(PDDL / "blocksworld" / f"p0{n}.pddl"), None)
                    for n in (1, 2)],
    "hospital (doors)": [(str(PDDL / "hospital" / "domain.pddl"), str(PDDL / "hospital" / f"p0{n}.pddl"), None)
                         for n in (1, 2, 3)],
}
TICK_LIMIT = 500


@dataclass
class Problem:
    """One goal of a domain, planned once."""

    domain: object
    task: Task
    tree: Node
    optimum: float
    flippable: list[int]
    groups_of: dict[int, list[frozenset[int]]]
    xml: dict[str, str] = field(default_factory=dict)


@dataclass
class Tally:
    """The outcomes of one domain, runtime and scenario."""

    runs: int = 0
    reached: int = 0
    reachable: int = 0
    reached_where_reachable: int = 0
    spurious: int = 0
    halts: int = 0
    failed_attempts: int = 0
    replans: int = 0
    over: list[float] = field(default_factory=list)


def load(spec: tuple[str, str | None, str | None]) -> Problem:
    domain = load_domain(spec[0], spec[1])
    task = ground(domain, goal=spec[2])
    result = plan(task)
    atoms = sorted({lit >> 1 for node in walk(result.tree) if isinstance(node, Condition) for lit in node.literals})
    groups_of: dict[int, list[frozenset[int]]] = {}
    for group in task.mutex_groups:
        for atom in group:
            groups_of.setdefault(atom, []).append(group)
    return Problem(domain, task, result.tree, result.cost, atoms, groups_of)


def flip(state: State, atom: int, groups_of: dict[int, list[frozenset[int]]]) -> State:
    """``state`` with ``atom`` flipped; made true, it pushes the rest of its mutex groups out."""
    if atom in state:
        return state - {atom}
    return (state - frozenset().union(*groups_of.get(atom, ()))) | {atom}


def world_for(problem: Problem, rng: random.Random, fail: float) -> SimulatedWorld:
    durations: dict[str, int] = {}

    def duration(action) -> int:
        return durations.setdefault(action.name, rng.randint(1, 3))

    return SimulatedWorld(problem.task, duration=duration, flaky=lambda _action: rng.random() < fail)


def perturbing(problem: Problem, rng: random.Random, p: float) -> Callable[[int, SimulatedWorld], None] | None:
    if not p or not problem.flippable:
        return None

    def between(_ticks: int, world: SimulatedWorld) -> None:
        if rng.random() < p:
            world.state = flip(world.state, rng.choice(problem.flippable), problem.groups_of)
    return between


def reachable_from(task: Task, state: State) -> bool:
    here = Task(task.atoms, task.actions, state, task.goal, task.mutex_groups, name=task.name)
    try:
        plan(here)
    except ObteaError:  # unreachable, or a perturbed state that breaks the mutex groups
        return False
    return True


def run_once(problem: Problem, runtime: str, seed: int, fail: float, perturb: float, tally: Tally) -> None:
    rng = random.Random(seed)
    world = world_for(problem, rng, fail)
    between = perturbing(problem, rng, perturb)
    replans = 0
    if runtime == "obtea":
        run = run_on_robot(problem.tree, world, tick_limit=TICK_LIMIT, between_ticks=between,
                           replan=lambda task: plan(task).tree)
        status, replans = run.status, run.replans
    else:
        from obtea.bt.btcpp_sim import simulate
        from obtea.bt.btcpp_xml import read_btcpp
        from obtea.bt.export.btcpp import to_btcpp_xml

        if runtime not in problem.xml:
            retries = RETRY_ATTEMPTS if runtime.endswith("policy") else 0
            problem.xml[runtime] = to_btcpp_xml(problem.tree, problem.task, problem.domain, retries=retries)
        status = simulate(read_btcpp(problem.xml[runtime]), world, domain=problem.domain, tick_limit=TICK_LIMIT,
                          between_ticks=between).status
    reached = status is Status.SUCCESS and world.goal_holds()
    reachable = reached or reachable_from(problem.task, world.state)
    tally.runs += 1
    tally.reached += reached
    tally.reachable += reachable
    tally.reached_where_reachable += reached and reachable
    tally.spurious += spurious_starts(world)
    tally.halts += sum(kind == "halt" for kind, _ in world.events)
    tally.failed_attempts += sum(kind == "fail" for kind, _ in world.events)
    tally.replans += replans
    if reached:
        tally.over.append(world.metrics.cost - problem.optimum)


def run_in_driver(problem: Problem, runtime: str, seed: int, fail: float, tally: Tally) -> None:
    """One run in BehaviorTree.CPP 4.10 through the compiled driver."""
    from obtea.bt.btcpp_driver import run_driver, world_json
    from obtea.bt.btcpp_xml import read_btcpp
    from obtea.bt.export.btcpp import to_btcpp_xml

    if runtime not in problem.xml:
        retries = RETRY_ATTEMPTS if runtime.endswith("policy") else 0
        problem.xml[runtime] = to_btcpp_xml(problem.tree, problem.task, problem.domain, retries=retries)
    rng = random.Random(seed)
    durations: dict[str, int] = {}
    xml = problem.xml[runtime]
    world = world_json(read_btcpp(xml), problem.task, domain=problem.domain,
                       ticks=lambda action: durations.setdefault(action.name, rng.randint(1, 3)),
                       random_failures=(fail, seed))
    run = run_driver(xml, world, max_ticks=TICK_LIMIT)
    atoms = problem.task.atoms
    state = frozenset(atoms.id(name) for name in run.state)
    reached = run.status == "SUCCESS" and run.goal_reached
    reachable = reached or reachable_from(problem.task, state)
    tally.runs += 1
    tally.reached += reached
    tally.reachable += reachable
    tally.reached_where_reachable += reached and reachable
    tally.spurious += len(run.spurious)
    tally.halts += len(run.halted)
    tally.failed_attempts += len(run.failed)
    if reached:
        tally.over.append(run.cost - problem.optimum)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=200, help="runs per domain, runtime and scenario (default 200)")
    parser.add_argument("--fail", type=float, default=0.2, help="probability that an attempt fails (default 0.2)")
    parser.add_argument("--perturb", type=float, default=0.05,
                        help="probability per tick of an atom flip, second scenario (default 0.05)")
    parser.add_argument("--seed", type=int, default=1, help="first run's seed (default 1)")
    parser.add_argument("--runtime", choices=("obtea", "btcpp", "btcpp-policy", "btcpp-4.10", "all"), default="all",
                        help="btcpp-4.10: both XML forms in BehaviorTree.CPP 4.10 (the compiled driver)")
    args = parser.parse_args(argv)
    if args.runs < 1 or not 0 <= args.fail < 1 or not 0 <= args.perturb <= 1:
        parser.error("--runs must be at least 1, --fail in [0, 1), --perturb in [0, 1]")
    from obtea.bt.btcpp_driver import driver_path

    names = {"obtea": ["obtea"], "btcpp": ["btcpp-4.8"], "btcpp-policy": ["btcpp-4.8 policy"],
             "btcpp-4.10": ["btcpp-4.10", "btcpp-4.10 policy"]}
    if args.runtime == "all":
        runtimes = names["obtea"] + names["btcpp"] + names["btcpp-policy"] + (
            names["btcpp-4.10"] if driver_path() is not None else [])
    else:
        runtimes = names[args.runtime]
    scenarios = [("failures", 0.0), ("failures + perturbations", args.perturb)]
    print(f"{args.runs} runs per row; actions take 1-3 ticks; an attempt fails with p = {args.fail:g}; "
          f"seeds {args.seed}..{args.seed + args.runs - 1}")
    print("| domain | runtime | scenario | reached | goal still reachable | reached where reachable "
          "| spurious starts | halts | failed attempts | replans | cost over optimum (mean, max) |")
    print("|---|---|---|---:|---:|---:|---:|---:|---:|---:|---|")
    for name, specs in DOMAINS.items():
        problems = [load(spec) for spec in specs]
        for scenario, perturb in scenarios:
            for runtime in runtimes:
                if "4.10" in runtime and perturb:
                    continue  # the driver perturbs on a schedule, not at random: failures only
                tally = Tally()
                for number in range(args.runs):
                    problem = problems[number % len(problems)]
                    if "4.10" in runtime:
                        run_in_driver(problem, runtime, args.seed + number, args.fail, tally)
                    else:
                        run_once(problem, runtime, args.seed + number, args.fail, perturb, tally)
                share = tally.reached_where_reachable / tally.reachable if tally.reachable else float("nan")
                over = (f"{sum(tally.over) / len(tally.over):.2f}, {max(tally.over):g}" if tally.over else "-")
                print(f"| {name} | {runtime} | {scenario} | {tally.reached} | {tally.reachable} | {share:.1%} "
                      f"| {tally.spurious} | {tally.halts} | {tally.failed_attempts} | {tally.replans} | {over} |")
                sys.stdout.flush()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
