"""``obtea view``: one self-contained HTML page to explore a tree and replay its run."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from ..bt import Node
from ..errors import ObteaError
from ..fileio import atomic_write_text
from ..strips import Task
from .commands import COMMANDS
from .common import add_command, add_problem_arguments, load_task, output_path
from .plan import add_planner_arguments


def register(subparsers: argparse._SubParsersAction) -> None:
    parser = add_command(
        subparsers,
        "view",
        handle,
        help=COMMANDS["view"],
        description=(
            "Plan the goal (or read --tree), run it in simulation and write one self-contained HTML\n"
            "page: the instruction, the goal and its DNF, the tree (folded sub-trees, search) and a\n"
            "tick-by-tick replay with node statuses, world state, actions and cost so far. The page\n"
            "needs no network. --log shows a recorded run instead: a .jsonl log of `obtea run`, or a\n"
            ".btlog (obtea's or BehaviorTree.CPP's FileLogger2; no world state or costs then).\n\n"
            "examples:\n"
            "  obtea view --problem examples/coffee.json --out coffee.html\n"
            '  obtea view --domain cafe --goal "On(Coffee,Table1) & Active(AC)" --serve\n'
            "  obtea view --log run.jsonl --out run.html"
        ),
    )
    add_problem_arguments(parser)
    add_planner_arguments(parser)
    parser.add_argument("--tree", metavar="FILE", help="view this behavior tree (JSON, DESIGN §5) instead of planning")
    parser.add_argument("--log", metavar="FILE", help="view a recorded run (.jsonl or .btlog) instead of running")
    parser.add_argument("--instruction", metavar="TEXT", help="the instruction the goal came from, shown on the page")
    parser.add_argument("--step-limit", type=int, default=500, metavar="N", help="stop the run after N ticks (default 500)")
    parser.add_argument("--out", metavar="FILE.html", type=output_path, help="the page to write (default view.html unless --serve)")
    parser.add_argument("--serve", action="store_true", help="serve the page on http://127.0.0.1:PORT until Ctrl-C")
    parser.add_argument("--port", type=int, default=8765, help="port for --serve (default 8765; 0: any free port)")


def handle(args: argparse.Namespace) -> int:
    from ..viewer import make_server, render_page

    if args.step_limit < 1:
        raise ObteaError(f"--step-limit must be at least 1, not {args.step_limit}")
    if not 0 <= args.port <= 65535:
        raise ObteaError(f"--port must be 0 to 65535, not {args.port}")
    page = render_page(_view(args))
    out = args.out or (None if args.serve else "view.html")
    if out:
        atomic_write_text(out, page)
        print(f"wrote {out} ({len(page.encode('utf-8')) // 1024 + 1} KiB)")
    if args.serve:
        server = make_server(page, args.port)
        print(f"serving on http://127.0.0.1:{server.server_address[1]}/ (Ctrl-C stops)", flush=True)
        try:
            server.serve_forever()
        finally:
            server.server_close()
    return 0


def _view(args: argparse.Namespace) -> dict:
    from ..bt.runlog import read_btlog, read_jsonl
    from ..viewer import view_from_btlog, view_from_runlog

    if args.log:
        if args.tree or args.problem or args.domain:
            raise ObteaError("--log shows a recorded run; it takes no --tree, --problem or --domain")
        suffix = Path(args.log).suffix.lower()
        if suffix == ".btlog":
            btlog = read_btlog(args.log)
            try:
                return view_from_btlog(btlog, title=Path(args.log).name)
            except ObteaError as err:  # what the log's XML or transitions get wrong
                raise ObteaError(f"{args.log}: {err}") from None
        if suffix == ".jsonl":
            log = read_jsonl(args.log)
            if args.instruction:
                log.header["instruction"] = args.instruction
            return view_from_runlog(log)
        raise ObteaError(f"{args.log}: a log file ends in .btlog or .jsonl")
    from .run import tree_to_run

    task = load_task(args).task
    return run_view(tree_to_run(args, task), task, args.instruction, args.step_limit)


def run_view(tree: Node, task: Task, instruction: str | None, step_limit: int = 500) -> dict:
    """The page data of a fresh run of ``tree`` (also used by ``obtea solve --view``)."""
    from ..bt.runlog import record_run, run_log
    from ..viewer import view_from_runlog

    trace = record_run(tree, task, step_limit=step_limit)
    if not trace.execution.reached:
        print(f"note: the run ends with {trace.execution.status.value} after {trace.execution.metrics.steps} "
              "tick(s); the page shows how", file=sys.stderr)
    return view_from_runlog(run_log(trace, instruction, step_limit))
