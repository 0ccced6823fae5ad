"""``obtea solve`` (also plain ``obtea "instruction"``): the whole pipeline.

Instruction → goal (language model, checkers, feedback) → DNF → optimal behavior tree, its
plan and cost; optionally the tree written to a file. Exit code 1 when no valid goal came
out of the model, 2 when the goal is unreachable from the initial state.
"""

from __future__ import annotations

import argparse
import sys

from ..bt.export import write_tree
from ..domain import Domain, ground
from ..domain.cafe import cafe_task
from ..errors import LimitExceededError, ObteaError, UnreachableGoalError
from ..fileio import atomic_write_text
from ..intent.interpreter import Interpretation
from ..intent.wording import goal_words
from ..logic import Formula, to_text
from ..strips import Task
from .commands import COMMANDS
from .common import add_command, add_init_argument, apply_init, init_atoms, output_path, print_json
from .export_options import add_retries_argument, check_out_retries, retries_of
from .interpret import (
    InvalidInterpretation,
    add_backend_arguments,
    add_domain_arguments,
    add_prompt_arguments,
    domain_from_args,
    interpret_from_args,
)
from .plan import add_planner_arguments, print_result, run_planner


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers, "solve", handle,
        help=COMMANDS["solve"],
        description=(
            "Interpret an instruction as a goal, say it in plain words, then plan the behavior tree\n"
            "that reaches it at minimal cost. `obtea \"...\"` is short for `obtea solve \"...\"`.\n"
            "When the reading is uncertain or names something the domain lacks, it asks first on a\n"
            "terminal; elsewhere it stops with exit code 1 and the reason (--yes plans anyway).\n"
            "Exit code 1 when no valid goal came out, 2 when the goal is unreachable.\n\n"
            "examples:\n"
            '  obtea "Could you please bring me a coffee at table one?"\n'
            '  obtea "Turn on the AC and close the curtains" --out tree.xml\n'
            '  obtea solve "Bring water to table 2" --json'
        ),
    )
    parser.add_argument("instruction", help="what the person asks, in their words")
    add_domain_arguments(parser)
    add_init_argument(parser)
    add_backend_arguments(parser)
    add_prompt_arguments(parser)
    add_planner_arguments(parser)
    parser.add_argument("--out", metavar="PATH", type=output_path,
                        help="also write the tree; the format follows the extension (.xml .dot .svg .png .txt .json)")
    add_retries_argument(parser)
    parser.add_argument("--view", metavar="PAGE.html", type=output_path,
                        help="also write the viewer page: instruction, goal, tree and the replay of its run")
    parser.add_argument("--json", action="store_true",
                        help="print one JSON object: the interpretation (goal, dnf, valid, attempts, "
                             "anchors, confidence, ungrounded, warnings) and the plan (goal_dnf, cost, "
                             "plan, bt, stats)")
    parser.add_argument("-y", "--yes", action="store_true",
                        help="plan an uncertain reading without asking")


def task_for_goal(spec: str, domain: Domain, goal: Formula) -> Task:
    """The ground task of the domain with ``goal`` (the café's ground task is cached)."""
    if spec == "cafe":
        return cafe_task(goal=goal)
    return ground(domain, goal=goal)


def confirm(result: Interpretation, args: argparse.Namespace) -> None:
    """Ask before planning an uncertain reading; stop with the reason where nobody can answer."""
    if not result.needs_confirmation or args.yes:
        return
    reasons = result.warnings or [f"confidence {result.confidence:.2f}"]
    reason = "; ".join(reasons)
    interactive = not args.json and sys.stdin.isatty() and sys.stdout.isatty()
    if interactive:
        sys.stdout.write(f"uncertain: {reason}\n")
        sys.stdout.flush()
        try:
            answer = input("Plan this goal? [y/N] ").strip().lower()
        except EOFError:
            answer = ""
        if answer in ("y", "yes"):
            return
        raise ObteaError("not planned: the reading was not confirmed")
    raise ObteaError(f"not planning an uncertain reading of {result.instruction!r} "
                     f"(goal {to_text(result.goal)}): {reason}; pass --yes to plan it anyway")


def handle(args: argparse.Namespace) -> int:
    check_out_retries(args)
    atoms = init_atoms(args)
    domain = domain_from_args(args)
    result = interpret_from_args(args.instruction, domain, args)
    output = result.to_json()
    if not result.valid:
        if args.json:
            print_json(output)
        raise InvalidInterpretation(result)
    if not args.json:
        sys.stdout.write(f"instruction: {args.instruction}\n")
        sys.stdout.write(f"goal: {to_text(result.goal)}\n")
        sys.stdout.write(f"meaning: {goal_words(result.goal, domain)}\n")
        if len(result.attempts) > 1:
            sys.stdout.write(f"(valid after {len(result.attempts) - 1} feedback round(s))\n")
    elif result.needs_confirmation and not args.yes:
        print_json(output)
    confirm(result, args)
    task = apply_init(task_for_goal(args.domain, domain, result.goal), atoms, domain)
    try:
        planned = run_planner(task, args)
    except (UnreachableGoalError, LimitExceededError):
        if args.json:
            print_json({**output, "goal_dnf": output["dnf"], "cost": None, "plan": None, "bt": None,
                        "stats": None})
        raise
    if args.out:
        write_tree(planned.tree, task, args.out, domain=domain, retries=retries_of(args))
    if args.view:
        from ..viewer import render_page
        from .view import run_view

        atomic_write_text(args.view, render_page(run_view(planned.tree, task, args.instruction)))
    if args.json:
        print_json({**output, **planned.to_json()})
        return 0
    print_result(planned)
    if args.out:
        sys.stdout.write(f"tree written to {args.out}\n")
    if args.view:
        sys.stdout.write(f"viewer page written to {args.view}\n")
    return 0
