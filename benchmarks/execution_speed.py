"""Ticking planned café trees: obtea's runtime, BehaviorTree.CPP (behaviortreepy) and py_trees.

For every ``--every``-th goal of the café dataset the OBTEA tree is planned once, then
executed from the initial state by obtea's own runtime (``obtea run``), exported to the
contract XML and ticked in BehaviorTree.CPP over the simulated robot (binding the leaves and
building the tree included; grounding the leaves in the task, done once per tree, is timed
apart), and built as a live py_trees contract tree and ticked. Every action takes one tick,
so all three take the same ticks and execute the same actions (asserted). The script prints
the CPU time (``time.process_time``, robust to a busy machine) of each and the ratios, all
measured in this one process, and the time ``obtea check`` takes per start state.

    .venv/bin/python benchmarks/execution_speed.py
    .venv/bin/python benchmarks/execution_speed.py --every 2 --repeat 5
"""

from __future__ import annotations

import argparse
import time

from obtea.bt import execute
from obtea.bt.btcpp_sim import ground_leaves, simulate
from obtea.bt.btcpp_xml import read_btcpp
from obtea.bt.export.btcpp import to_btcpp_xml
from obtea.bt.export.pytrees import build_contract_tree, tick_contract
from obtea.bt.simulation import SimulatedWorld
from obtea.check import check_tree
from obtea.domain.cafe import cafe_task, load_cafe_domain
from obtea.intent.dataset import cafe_instructions
from obtea.planning import plan


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--every", type=int, default=5, help="take every N-th café goal (default 5)")
    parser.add_argument("--repeat", type=int, default=3, help="runs of each tree per runtime (default 3)")
    parser.add_argument("--samples", type=int, default=5, help="start states per obtea check (default 5)")
    args = parser.parse_args(argv)
    if args.every < 1 or args.repeat < 1 or args.samples < 0:
        parser.error("--every and --repeat must be at least 1, --samples at least 0")

    domain = load_cafe_domain()
    seconds = {"obtea": 0.0, "btcpp": 0.0, "py_trees": 0.0}
    ticks = goals = 0
    check_seconds = grounding = 0.0
    check_states = 0
    for example in cafe_instructions()[:: args.every]:
        task = cafe_task(goal=example.goal)
        result = plan(task)
        document = read_btcpp(to_btcpp_xml(result.tree, task, domain))
        started = time.process_time()
        groundings = ground_leaves(document, task, domain)
        grounding += time.process_time() - started
        for _ in range(args.repeat):
            started = time.process_time()
            reference = execute(result.tree, task.init)
            seconds["obtea"] += time.process_time() - started

            world = SimulatedWorld(task)
            started = time.process_time()
            run = simulate(document, world, groundings=groundings)
            seconds["btcpp"] += time.process_time() - started
            assert world.metrics.actions == reference.metrics.actions and run.ticks == reference.metrics.steps

            world = SimulatedWorld(task)
            started = time.process_time()
            run = tick_contract(build_contract_tree(result.tree, world), world)
            seconds["py_trees"] += time.process_time() - started
            assert world.metrics.actions == reference.metrics.actions and run.ticks == reference.metrics.steps
            ticks += run.ticks
        goals += 1
        started = time.process_time()
        report = check_tree(document, task, domain, samples=args.samples)
        check_seconds += time.process_time() - started
        check_states += 1 + len(report.samples)

    print(f"{goals} café goals, {args.repeat} runs each, {ticks} ticks per runtime")
    for name, total in seconds.items():
        print(f"{name:9} {total:8.3f} s  {1e6 * total / ticks:9.1f} µs/tick  "
              f"{total / seconds['obtea']:7.1f}x obtea's runtime")
    print(f"grounding the leaves: {grounding:.3f} s for {goals} trees ({1e3 * grounding / goals:.1f} ms each)")
    print(f"obtea check: {check_seconds:.2f} s for {check_states} start states "
          f"({1e3 * check_seconds / check_states:.1f} ms each, planning the optimum included)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
