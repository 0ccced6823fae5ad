"""Exported trees run in BehaviorTree.CPP 4.10 (``scripts/build-btcpp.sh``) over a simulated robot:
per goal, a run with multi-tick actions, one with a transient failure of the plan's second
action, and one where the first action is undone during the second; the root status, ticks,
and the actions the tree halted (pre-empted) or started with nothing to do.

    .venv/bin/python benchmarks/btcpp_runs.py
    .venv/bin/python benchmarks/btcpp_runs.py --format btcpp-flat --seed 3
    .venv/bin/python benchmarks/btcpp_runs.py --retries 0      # the contract form without the failure policy
"""

from __future__ import annotations

import argparse
import random
import sys
from pathlib import Path

from obtea.bt.btcpp_driver import Perturbation, PlannedFailure, driver_path, run_task
from obtea.bt.export import export_tree
from obtea.bt.robot_runtime import RETRY_ATTEMPTS
from obtea.domain import ground, load_domain
from obtea.domain.cafe import cafe_task, load_cafe_domain
from obtea.planning import plan

PDDL = Path(__file__).resolve().parent.parent / "examples" / "pddl"
CAFE_GOALS = ("On(Coffee,Table2)", "On(Coffee,Table1) | On(Water,Table2)", "IsClean_Table1",
              "Active_AC & On_Yogurt_Bar")
PDDL_PROBLEMS = (("blocksworld", "p01"), ("blocksworld", "p03"), ("gripper", "p01"))


def cases():
    """(name, task, domain) of the café goals and the PDDL problems."""
    cafe = load_cafe_domain()
    for goal in CAFE_GOALS:
        yield f"cafe {goal}", cafe_task(goal=goal), cafe
    for name, problem in PDDL_PROBLEMS:
        domain = load_domain(PDDL / name / "domain.pddl", PDDL / name / f"{problem}.pddl")
        yield f"{name} {problem}", ground(domain), domain


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--format", default="btcpp", choices=("btcpp", "btcpp-flat"), help="export form (default btcpp)")
    parser.add_argument("--seed", type=int, default=0, help="seed of the action durations, 1-3 ticks (default 0)")
    parser.add_argument("--retries", type=int, default=RETRY_ATTEMPTS,
                        help=f"the export's failure policy, as obtea export --retries (default {RETRY_ATTEMPTS}; 0: none)")
    args = parser.parse_args(argv)
    if args.retries < 0:
        parser.error("--retries cannot be negative")
    if driver_path() is None:
        print("BehaviorTree.CPP 4.10 is not built: run scripts/build-btcpp.sh", file=sys.stderr)
        return 1
    totals: dict[str, list[int]] = {}
    print(f"{'case':<42} {'run':<8} {'root':<8} {'ticks':>5} {'halted':>6} {'spurious':>8}")
    for name, task, domain in cases():
        result = plan(task)
        xml_text = export_tree(result.tree, task, args.format, domain, retries=args.retries)
        rng = random.Random(args.seed)
        ticks = {action.name: rng.randint(1, 3) for action in task.actions}
        actions = {action.name: action for action in task.actions}
        first = actions[result.plan[0]]
        undone = Perturbation(ticks[first.name] + 2, add=tuple(task.atoms.name(a) for a in first.delete),
                              delete=tuple(task.atoms.name(a) for a in first.add))
        runs = {"multi": {}, "failure": {"failures": [PlannedFailure(result.plan[min(1, len(result.plan) - 1)])]},
                "undone": {"perturbations": [undone]}}
        for label, options in runs.items():
            run = run_task(xml_text, task, domain=domain, ticks=lambda action, ticks=ticks: ticks[action.name],
                           **options)
            print(f"{name:<42} {label:<8} {run.status:<8} {run.ticks:>5} {len(run.halted):>6} {len(run.spurious):>8}")
            total = totals.setdefault(label, [0, 0, 0, 0])
            total[0] += 1
            total[1] += run.status == "SUCCESS" and run.goal_reached
            total[2] += len(run.halted)
            total[3] += len(run.spurious)
    for label, (count, reached, halted, spurious) in totals.items():
        print(f"{label}: goal reached {reached}/{count}, halted {halted}, spurious {spurious}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
