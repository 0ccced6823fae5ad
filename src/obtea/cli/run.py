"""``obtea run``: execute a planned (or saved) behavior tree and print the metrics (DESIGN §6)."""

from __future__ import annotations

import argparse
import logging
import sys

from ..bt import Execution, Node, execute, from_json
from ..domain.model import Domain
from ..domain.state import check_invariants
from ..errors import ObteaError, UnknownNameError
from ..fileio import parse_json, read_text_file
from ..strips import State, Task
from ..strips.task import condition_holds
from ..suggest import closest_names
from .commands import COMMANDS
from .common import add_command, add_problem_arguments, load_task, output_path, print_json
from .plan import add_planner_arguments, run_planner

log = logging.getLogger(__name__)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers,
        "run",
        handle,
        help=COMMANDS["run"],
        description=(
            "Tick the planned behavior tree (or a saved one, --tree) against a simulated world\n"
            "from the initial state and report cost, condition ticks, literal checks and steps.\n"
            "Exit code 3 when the tree does not reach the goal.\n"
            "--log FILE.btlog writes BehaviorTree.CPP's FileLogger2 log of the run (Groot2 replays it);\n"
            "--log FILE.jsonl writes JSON lines: every node status, action and state change per tick.\n"
            "--runs, --perturb, --from-state random and --replan measure robustness instead: success\n"
            "rate, cost and ticks over many runs from other states, with random atom flips and\n"
            "action failures (docs/ERRORS.md, 'Robustness').\n"
            "--robot P runs on a simulated robot instead: actions take 1-3 ticks and each attempt fails\n"
            "with probability P, under the failure policy (retry, no start of an action whose effect\n"
            "holds, replanning when no branch applies; docs/EXPORTS.md, 'Failures').\n\n"
            "examples:\n"
            "  obtea run --problem examples/coffee.json --json\n"
            "  obtea run --problem examples/coffee.json --log run.btlog\n"
            '  obtea run --problem examples/coffee.json --from-state "RobotNear(Bar) HandEmpty"\n'
            "  obtea run --problem examples/coffee.json --perturb 0.1 --runs 200 --run-seed 1 --replan\n"
            "  obtea run --domain cafe --goal \"On(Coffee,Table2)\" --robot 0.2 --run-seed 3"
        ),
    )
    add_problem_arguments(parser)
    add_planner_arguments(parser)
    parser.add_argument("--tree", metavar="FILE", help="run this behavior tree (JSON, DESIGN §5) instead of planning")
    parser.add_argument("--step-limit", type=int, default=500, metavar="N", help="stop after N ticks (default 500)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    parser.add_argument("--log", metavar="FILE", type=output_path, action="append", default=[],
                        help="write the execution log: FILE.btlog (BehaviorTree.CPP, Groot2) or FILE.jsonl "
                             "(JSON lines); may be given twice")
    robust = parser.add_argument_group("robustness (a summary over --runs runs)")
    robust.add_argument("--from-state", metavar="ATOMS|random",
                        help="start from these true atoms (separated by spaces or ';', every other atom "
                             "false) instead of the initial state; random: a random reachable state per run")
    robust.add_argument("--perturb", type=float, default=0.0, metavar="P",
                        help="probability per tick that an atom of the tree's conditions flips, and per "
                             "executed action that it fails (no effects) (default 0)")
    robust.add_argument("--runs", type=int, default=1, metavar="N", help="runs to measure (default 1)")
    robust.add_argument("--run-seed", type=int, default=1, metavar="S",
                        help="seed of the random start states and perturbations (default 1)")
    robust.add_argument("--replan", action="store_true",
                        help="when the tree returns FAILURE, plan again from the current state and go on")
    parser.add_argument("--robot", type=float, metavar="P",
                        help="run once on a simulated robot whose actions take 1-3 ticks (drawn with --run-seed) "
                             "and fail with probability P per attempt, under the failure policy")


def handle(args: argparse.Namespace) -> int:
    if args.step_limit < 1:
        raise ObteaError(f"--step-limit must be at least 1, not {args.step_limit}")
    robustness = args.runs != 1 or args.perturb or args.replan or args.from_state == "random"
    if robustness and args.log:
        raise ObteaError("--log records one run; leave out --runs, --perturb, --replan and --from-state random")
    if args.robot is not None and (robustness or args.log):
        raise ObteaError("--robot is one run of its own; leave out --runs, --perturb, --replan, --from-state random "
                         "and --log")
    task, domain = load_task(args)
    tree = tree_to_run(args, task)
    start = _start_state(args.from_state, task)
    if args.robot is not None:
        return _run_on_robot(task.with_init(start) if start is not None else task, tree, args)
    if robustness:
        return _measure(task, tree, start, args)
    if start is not None:
        task = task.with_init(start)
    if args.log:
        run = _run_logged(tree, task, domain, args)
    else:
        run = execute(tree, task.init, args.step_limit)
    reached = run.reached and goal_holds(task, run.state)
    if run.reached and not reached:
        log.warning("the tree returned SUCCESS but the goal does not hold in the state it ends in")
    report = {"status": run.status.value, "reached": reached, **run.metrics.as_dict()}
    if args.json:
        print_json(report)
    else:
        for key, value in report.items():
            shown = ", ".join(value) if isinstance(value, list) else value
            sys.stdout.write(f"{key}: {shown}\n")
    return 0 if reached else 3


def goal_holds(task: Task, state: State) -> bool:
    """Whether ``task``'s goal holds in ``state`` (a root's SUCCESS alone does not say so: a
    saved tree can succeed without reaching anything)."""
    return any(condition_holds(term, state) for term in task.goal_terms())


def tree_to_run(args: argparse.Namespace, task: Task) -> Node:
    """The saved tree of ``--tree``, else the planned one."""
    return from_json(_read_json(args.tree), task, args.tree) if args.tree else run_planner(task, args).tree


def _start_state(text: str | None, task: Task) -> State | str | None:
    """The state ``--from-state`` names: ``None`` (the initial state), ``"random"``, or atoms."""
    if text is None or text == "random":
        return text
    state = set()
    for name in text.replace(";", " ").split():
        atom = task.atoms.id(name)
        if atom is None:
            raise UnknownNameError("atom", name, closest_names(name, task.atoms.names()))
        state.add(atom)
    check_invariants(task, state, "--from-state")
    return frozenset(state)


def _measure(task: Task, tree: Node, start: State | str | None, args: argparse.Namespace) -> int:
    """``--runs``/``--perturb``/``--replan``: run many times and print the summary."""
    from ..bench.robustness import measure_robustness

    if args.runs < 1:
        raise ObteaError(f"--runs must be at least 1, not {args.runs}")
    if not 0 <= args.perturb <= 1:
        raise ObteaError(f"--perturb is a probability between 0 and 1, not {args.perturb:g}")
    replan = (lambda current: run_planner(current, args).tree) if args.replan else None
    summary = measure_robustness(task, tree, runs=args.runs, perturbation=args.perturb, seed=args.run_seed,
                                 start="init" if start is None else start, replan=replan,
                                 step_limit=args.step_limit)
    report = summary.to_json()
    if args.json:
        print_json(report)
    else:
        for key, value in report.items():
            shown = f"{value:.4g}" if isinstance(value, float) else ("-" if value is None else value)
            sys.stdout.write(f"{key}: {shown}\n")
    return 0 if summary.reached == summary.runs else 3


def _run_on_robot(task: Task, tree: Node, args: argparse.Namespace) -> int:
    """``--robot P``: one run of :func:`~obtea.bt.robot_runtime.run_on_robot`, and its summary."""
    import random

    from ..bt.robot_runtime import run_on_robot
    from ..bt.simulation import SimulatedWorld

    if not 0 <= args.robot < 1:
        raise ObteaError(f"--robot is a failure probability in [0, 1), not {args.robot:g}")
    rng = random.Random(args.run_seed)
    durations: dict[str, int] = {}
    world = SimulatedWorld(task, duration=lambda action: durations.setdefault(action.name, rng.randint(1, 3)),
                           flaky=lambda _action: rng.random() < args.robot)
    run = run_on_robot(tree, world, tick_limit=args.step_limit, replan=lambda here: run_planner(here, args).tree)
    report = {
        "status": run.status.value, "reached": run.reached, "reason": run.reason, "ticks": run.ticks,
        "cost": world.metrics.cost, "actions": list(world.metrics.actions), "failed_attempts": run.failed_attempts,
        "halts": run.halts, "spurious_starts": run.spurious_starts, "replans": run.replans, "given_up": run.given_up,
    }
    if args.json:
        print_json(report)
    else:
        for key, value in report.items():
            shown = ", ".join(value) if isinstance(value, list) else ("-" if value is None else value)
            sys.stdout.write(f"{key}: {shown}\n")
    return 0 if run.reached else 3


def _run_logged(tree: Node, task: Task, domain: Domain | None, args: argparse.Namespace) -> Execution:
    """Execute while recording every tick, and write each ``--log`` file."""
    from ..bt.runlog import LOG_EXTENSIONS, record_run, write_log

    for path in args.log:
        if not path.lower().endswith(LOG_EXTENSIONS):
            raise ObteaError(f"{path}: a log file ends in .btlog (BehaviorTree.CPP, Groot2) or .jsonl (JSON lines)")
    trace = record_run(tree, task, step_limit=args.step_limit)
    for path in args.log:
        write_log(path, trace, domain=domain, step_limit=args.step_limit)
    return trace.execution


def _read_json(path: str):
    """The tree of a tree file or of a ``plan --json`` output (its ``bt``)."""
    data = parse_json(read_text_file(path, "the tree"), path)
    return data.get("bt", data) if isinstance(data, dict) else data
