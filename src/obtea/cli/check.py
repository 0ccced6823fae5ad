"""``obtea check``: score a BehaviorTree.CPP tree written by anyone against a domain and goal."""

from __future__ import annotations

import argparse
import sys

from ..bt.btcpp_xml import read_btcpp_file
from ..check import CheckReport, check_tree
from ..check.bounds import check_file_size
from ..check.scoring import VERDICTS
from ..errors import ObteaError
from .commands import COMMANDS
from .common import (
    add_command,
    add_limit_arguments,
    add_problem_arguments,
    apply_limits,
    load_task,
    print_json,
)


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers,
        "check",
        handle,
        help=COMMANDS["check"],
        description=(
            "Read a BehaviorTree.CPP v4 XML tree (written by obtea, a person or an LLM), map its\n"
            "leaves to the domain's conditions and actions (node type and ports), tick it in\n"
            "BehaviorTree.CPP over the simulated world from the initial state and from sampled\n"
            "reachable start states, with actions taking 1, 2, 3 and 1-3 ticks, and report: valid,\n"
            "grounded, reaches the goal, executed cost against the OBTEA optimum, ticks, coverage.\n"
            "Exit code (docs/ERRORS.md): 0 reaches the goal at the optimal cost, 5 reaches it at a\n"
            "higher cost, 3 does not reach it from the initial state (under some duration), 6 the\n"
            "tree is invalid: refused by BehaviorTree.CPP, a leaf grounds to nothing or reads the\n"
            "blackboard, or an action is started while its precondition is false.\n\n"
            "examples:\n"
            '  obtea check tree.xml --domain cafe --goal "On(Coffee,Table1)"\n'
            "  obtea check tree.xml --problem examples/coffee.json --json"
        ),
    )
    parser.add_argument("tree", metavar="TREE.xml", help="the BehaviorTree.CPP v4 XML file (or py_trees' XML)")
    parser.add_argument("--dialect", choices=("auto", "btcpp", "pytrees"), default="auto",
                        help="BehaviorTree.CPP v4 XML, ticked in BehaviorTree.CPP, or py_trees 2.6's XML, "
                             "built by its parser and ticked in py_trees (default: auto, py_trees when the "
                             "file has no BTCPP_format and uses Selector, memory= or a py_trees decorator)")
    add_problem_arguments(parser)
    parser.add_argument("--samples", type=int, default=20, metavar="N",
                        help="reachable start states to sample besides the initial one (default 20)")
    parser.add_argument("--sample-seed", type=int, default=0, metavar="S",
                        help="seed of the sampled start states (default 0)")
    parser.add_argument("--tick-limit", type=int, default=500, metavar="N",
                        help="stop a run after N ticks (default 500)")
    parser.add_argument("--json", action="store_true", help="print one JSON object")
    add_limit_arguments(parser, time_help="stop the whole check (its runs and the optima it plans) after SECONDS")


def handle(args: argparse.Namespace) -> int:
    if args.tick_limit < 1 or args.samples < 0:
        raise ObteaError("--tick-limit must be at least 1 and --samples at least 0")
    limits = apply_limits(args)
    check_file_size(args.tree)
    document = read_btcpp_file(args.tree, args.dialect)
    task, domain = load_task(args)
    report = check_tree(document, task, domain, samples=args.samples,
                        seed=args.sample_seed, tick_limit=args.tick_limit, limits=limits)
    report.source = args.tree
    if args.json:
        print_json(report.to_json())
    else:
        sys.stdout.write(render(report))
    return VERDICTS[report.verdict]


def render(report: CheckReport) -> str:
    """The report for people, one finding a line."""
    lines = [f"tree: {report.source}" + (" (py_trees XML)" if report.dialect == "pytrees" else "")]
    lines.append("valid: yes" if report.valid else "valid: no")
    lines += [f"  {problem}" for problem in report.problems]
    if report.grounded:
        lines.append(f"grounded: yes ({report.leaves} leaves)")
    elif report.ungrounded:
        lines.append(f"grounded: no ({len(report.ungrounded)} of {report.leaves} leaves ground to nothing)")
    else:
        lines.append(f"grounded: no ({report.leaves} leaves, some read the blackboard)")
    lines += [f"  {report.source}:{u['line']}: {u['reason']}" for u in report.ungrounded]
    if report.unsupported:
        lines.append(f"  {report.unsupported}")
    if report.unsafe:
        lines.append(f"unsafe: {len(report.unsafe)} action{'s' if len(report.unsafe) > 1 else ''} started while "
                     "the precondition is false")
        lines += [f"  {line}" for line in report.unsafe]
    start = report.initial
    if start is not None:
        optimum = "unreachable" if start.optimum is None else f"{start.optimum:g}"
        ticks = f"{start.ticks} tick{'s' if start.ticks != 1 else ''}"
        lines.append(f"reaches the goal: {'yes' if start.reached else 'no'} (root {start.status.upper()} after "
                     f"{ticks}, actions of {start.durations}; tried {', '.join(report.durations)})")
        lines.append(f"cost: {start.cost:g} (OBTEA optimum {optimum}{', optimal' if start.optimal else ''})")
        lines.append(f"actions: {', '.join(start.actions) or '(none)'}")
        c = report.coverage()
        if c["states"]:
            lines.append(
                f"coverage: {c['reached']} of {c['states']} sampled start states ({c['coverage']:.0%}), "
                f"optimal in {c['optimal']}; obtea's tree covers {c['obtea_covers']}: this tree reaches "
                f"the goal from {c['reached_where_obtea_covers']} of them, "
                f"{c['same_cost_as_obtea_tree']} at obtea's cost"
            )
    lines.append(f"verdict: {report.verdict}")
    return "\n".join(lines) + "\n"
