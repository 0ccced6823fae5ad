"""``obtea bench eai``: EAI goal interpretation (VirtualHome, BEHAVIOR) scored offline.

Registered by ``obtea bench`` (:mod:`obtea.cli.bench`) through :func:`register`; the data,
the scoring and the jobs are :mod:`obtea.bench.eai_bench`.
"""

from __future__ import annotations

import argparse
import sys

from ..bench import eai_bench
from ..bench.runner import default_jobs, run_jobs
from ..errors import ObteaError
from ..intent.interpreter import DEFAULT_PIPELINE, Pipeline
from .commands import BENCHES
from .common import add_command, print_json
from .interpret import add_backend_arguments


def register(benches: argparse._SubParsersAction) -> None:
    parser = add_command(
        benches, "eai", handle,
        help=BENCHES["eai"],
        description=(
            "Interpret every task of EAI's goal-interpretation development sets with the task's own\n"
            "PDDL domain and problem, and score the answer's literals against the gold goal with\n"
            "EAI's micro precision / recall / F1, split into state literals (one object), relation\n"
            "literals (two or more) and overall; exact = the answer is the gold goal. VirtualHome's\n"
            "input is the task's name and description, BEHAVIOR's the instruction; BEHAVIOR scores\n"
            "each condition by the grounding that overlaps the answer most.\n\n"
            "examples:\n"
            "  obtea bench eai --suite virtualhome --jobs 1 --results vh.jsonl\n"
            "  obtea bench eai --suite behavior --pipeline structure --tasks\n"
            "  obtea bench eai --data ~/data/eai --json"
        ),
    )
    parser.add_argument("--suite", choices=eai_bench.SUITES, action="append",
                        help="the suite to run (repeatable; default both)")
    parser.add_argument("--set", dest="task_set", default="dev", metavar="NAME",
                        help="the task set: goal_interpretation/<suite>_<NAME>.jsonl in the data folder "
                             "(default dev, the development sets)")
    parser.add_argument("--data", metavar="DIR",
                        help=f"the EAI data folder (goal_interpretation/, virtualhome/, behavior/); "
                             f"default ${eai_bench.DATA_ENVIRONMENT}, else ../{eai_bench.DATA_RELATIVE} "
                             "beside the repository or a folder above it")
    parser.add_argument("--pipeline", choices=[p.value for p in Pipeline], default=DEFAULT_PIPELINE.value,
                        help=f"the interpreter's stages, as obtea interpret (default {DEFAULT_PIPELINE.value})")
    add_backend_arguments(parser)
    parser.add_argument("--limit", type=int, metavar="N", help="only the first N tasks of each suite")
    parser.add_argument("--jobs", type=int, default=default_jobs(), metavar="N",
                        help="worker processes (default: all cores, here %(default)s)")
    parser.add_argument("--results", metavar="FILE",
                        help="JSON-lines file of per-task rows, written as they finish; a rerun "
                             "skips the tasks already in it")
    parser.add_argument("--tasks", action="store_true", help="after the table, one line per task")
    parser.add_argument("--json", action="store_true",
                        help='print one JSON object {"rows": [...], "tasks": [...]}')
    parser.add_argument("--no-progress", action="store_true", help="no progress bar on stderr")


def handle(args: argparse.Namespace) -> int:
    if args.limit is not None and args.limit < 1:
        raise ObteaError("--limit must be at least 1")
    if args.backend == "replay" and not args.transcript:
        raise ObteaError("--backend replay needs --transcript FILE (a recorded JSONL transcript)")
    if args.timeout is not None and args.backend != "openai":
        raise ObteaError("--timeout applies to --backend openai")
    data = eai_bench.resolve_data_dir(args.data)
    suites = list(dict.fromkeys(args.suite or eai_bench.SUITES))
    tasks = []
    for suite in suites:
        chosen = eai_bench.read_tasks(data, suite, args.task_set)
        tasks.extend(chosen[: args.limit] if args.limit else chosen)
    settings = eai_bench.InterpreterSettings(
        args.pipeline, backend=args.backend, model=args.model, base_url=args.base_url,
        transcript=args.transcript, timeout=args.timeout,
    )
    rows = run_jobs(eai_bench.eai_jobs(tasks, data, settings), workers=args.jobs, results=args.results,
                    progress=not args.no_progress, description="eai", total=len(tasks))
    summary = eai_bench.summarize(rows)
    if args.json:
        print_json({"rows": summary, "tasks": rows})
        return 0
    out = sys.stdout
    out.write(f"EAI goal interpretation ({', '.join(suites)}), pipeline {args.pipeline}\n\n")
    out.write(eai_bench.table(summary) if summary else "(no results)\n")
    if args.tasks:
        out.write("\n" + eai_bench.task_table(rows))
    return 0
