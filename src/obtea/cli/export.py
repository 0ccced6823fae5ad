"""``obtea export``: plan a goal (or read a saved tree) and write the tree in another format."""

from __future__ import annotations

import argparse
import sys

from ..bt import tree_size
from ..bt.export import FORMATS, export_tree, format_for_path, get_format, read_tree, write_tree
from ..bt.export.btcpp_nodes import to_btcpp_domain_header
from ..errors import ObteaError
from ..fileio import atomic_write_bytes
from .commands import COMMANDS
from .common import add_command, add_problem_arguments, load_task, output_path
from .export_options import add_retries_argument, check_retries, retries_of
from .plan import add_planner_arguments, run_planner


def register(subparsers: argparse._SubParsersAction) -> None:
    formats = "\n".join(f"  {f.name:<11} {f.description}" for f in FORMATS.values())
    parser = add_command(
        subparsers,
        "export",
        handle,
        help=COMMANDS["export"],
        description=(
            "Plan the goal (or read --tree) and write the behavior tree in another format.\n"
            "Without --format the format follows the extension of --out "
            "(.xml .hpp .py .dot .svg .png .txt .json).\n\n"
            f"formats:\n{formats}\n\n"
            "examples:\n"
            "  obtea export --problem examples/coffee.json --out tree.xml\n"
            '  obtea export --domain cafe --goal "On(Coffee,Table1)" --format svg --out coffee.svg\n'
            "  obtea export --problem examples/coffee.json --format text --out -\n"
            "  obtea export --problem examples/coffee.json --retries 0 --out tree.xml   # no failure policy\n"
            "  obtea export --domain cafe --format btcpp-nodes --out cafe_nodes.hpp   # no goal: the domain's node library"
        ),
    )
    add_problem_arguments(parser)
    add_planner_arguments(parser)
    parser.add_argument("--tree", metavar="FILE",
                        help="export this saved tree (.json or .txt, over the same task) instead of planning")
    parser.add_argument("--format", choices=list(FORMATS), help="output format (default: from the extension of --out)")
    parser.add_argument("--out", metavar="PATH", type=output_path, required=True, help="output file, or - for standard output")
    parser.add_argument("--plain", action="store_true",
                        help="BehaviorTree.CPP: obtea's one-action-per-tick form (plain Fallback/Sequence, "
                             "no goal guard) for a driver that halts the tree after every RUNNING tick")
    parser.add_argument("--flat", action="store_true",
                        help="BehaviorTree.CPP: one inlined MainTree, without a SubTree per DNF alternative")
    add_retries_argument(parser)
    parser.add_argument("--nodes", choices=("domain", "tree"),
                        help="btcpp-nodes: register every node type of the domain (the default with --domain; "
                             "no goal needed; one compiled program runs every tree of the domain) or only "
                             "those of this tree (the default for a --problem file)")


def handle(args: argparse.Namespace) -> int:
    if args.out == "-" and args.format is None:
        raise ObteaError("--out - (standard output) needs --format")
    name = args.format or format_for_path(args.out)
    if args.out == "-" and get_format(name).binary:
        raise ObteaError(f"{name} is a binary format; write it to a file (--out tree.{name})")
    if args.nodes is not None and name != "btcpp-nodes":
        raise ObteaError(f"--nodes is for --format btcpp-nodes, not {name}")
    if name == "btcpp-nodes" and args.nodes != "tree" and args.domain is not None:
        return _write_domain_header(args)
    check_retries(args, name)
    if args.nodes == "domain":
        raise ObteaError("--nodes domain needs --domain NAME|FILE (a problem file has no domain)")
    task, domain = load_task(args)
    tree = read_tree(args.tree, task) if args.tree else run_planner(task, args).tree
    if args.out == "-":
        data = export_tree(tree, task, name, domain, plain=args.plain, subtrees=not args.flat,
                           retries=retries_of(args))
        sys.stdout.write(data if isinstance(data, str) else data.decode("utf-8"))
        return 0
    write_tree(tree, task, args.out, name, domain, plain=args.plain, subtrees=not args.flat,
               retries=retries_of(args))
    print(f"wrote {args.out} ({name}, {tree_size(tree).nodes} nodes)")
    return 0


def _write_domain_header(args: argparse.Namespace) -> int:
    """``--format btcpp-nodes`` with a domain: the header of every node type of the domain."""
    from ..domain import load_domain

    if args.tree is not None:
        raise ObteaError("--tree is not used for the domain's node library; add --nodes tree for the tree's own")
    header = to_btcpp_domain_header(load_domain(args.domain, args.problem))
    if args.out == "-":
        sys.stdout.write(header)
        return 0
    atomic_write_bytes(args.out, header.encode("utf-8"))
    print(f"wrote {args.out} (btcpp-nodes, every node type of domain {args.domain})")
    return 0
